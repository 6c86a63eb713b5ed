/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

#ifndef LMP_DLSM_PARAMS_H
#define LMP_DLSM_PARAMS_H

#include "dlsm_bond_law.h"
#include "dlsm_options.h"
#include "pointers.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

/* ----------------------------------------------------------------------
   What pair_style dlsm is given: the keywords of pair_style, the material
   of each type pair (pair_coeff by numbers, or a potential file whose
   materials are mixed for the cross pairs), and their restart record.
   The spring constants are derived from it at set-up (PairDLSM), and
   stored here beside the moduli they come from.
------------------------------------------------------------------------- */

class DLSMParams : protected Pointers {
 public:
  explicit DLSMParams(LAMMPS *);
  ~DLSMParams() override;

  // the per-type-pair tables for atom->ntypes types (afresh)
  void allocate();
  // pair_style dlsm rbond keyword value ...
  void settings(int narg, char **arg);
  // pair_coeff I J E nu Un [Us], or pair_coeff * * file name1 ... nameN; sets setflag[i][j]
  void coeff(int narg, char **arg, int **setflag);
  // init_one(i, j): [j][i] from [i][j]
  void symmetrize(int i, int j);

  // restart record: the settings, then the coefficients of the pairs setflag marks, then the
  // checksum h of both (DLSM::fnv1a, from DLSM::FNV_OFFSET); what is read is checked like the
  // commands' arguments, and a corrupted file stops with an error naming it (restart_file)
  void write_restart_settings(FILE *, std::uint64_t &h);
  void read_restart_settings(FILE *, std::uint64_t &h);
  void write_restart_coeffs(FILE *, int **setflag, std::uint64_t &h);
  void read_restart_coeffs(FILE *, int **setflag, std::uint64_t &h);
  std::string restart_file;    // the restart file the settings were read from, if any

  // settings
  double rbond = 0.0;    // bond distance at set-up (distance)
  DLSM::Shear shear = DLSM::SHEAR_PAPER;
  DLSM::Failure failure = DLSM::FAIL_NORMAL;
  DLSM::Model model = DLSM::SOLID3D;
  double thick = 1.0;        // thickness of a 2D model (distance)
  double vuser = 0.0;        // volume (3D) or area (2D) per particle given by the user, 0 if none
  double auser = 0.0;        // geometry coefficient alpha given by the user (1/distance), 0 if none
  double weibull_m = 0.0;    // Weibull shape of the bond strengths, 0 = homogeneous
  int weibull_seed = 0;      // seed of the bond strengths
  DLSM::Ultimate ultimate = DLSM::ULTIMATE_DEFORMATION;    // the bonds' ultimate deformations
  DLSM::Surface surface = DLSM::SURFACE_NONE;              // the correction of free surfaces
  std::string surface_exclude;    // the group ID of the particles it leaves out ("": none)
  // the longest such ID (a bound for reading restart files, whose length field may be corrupt)
  static constexpr std::size_t MAX_GROUP_ID = 4096;
  // volume per particle (distance^3): from the lattice when the bonds are made, then kept
  // (and written to restart files) like the bonds
  double vpart = 0.0;

  // per type pair
  double **E = nullptr, **nu = nullptr;    // Young's modulus (pressure), Poisson's ratio
  // ultimate normal / shear deformations (distance), DLSM::UNBREAKABLE: unbreakable
  double **Un = nullptr, **Us = nullptr;
  // a potential file's size-scaled Un: Un at the particle size dref (distance) and the law
  // (DLSM::UnScaling) by which it scales to the model's size; dref 0: Un is absolute
  double **Unref = nullptr, **dref = nullptr;
  DLSM::UnScaling **Unscaling = nullptr;
  // spring stiffnesses (force/distance), derived at set-up
  double **kn = nullptr, **ks = nullptr;
  // the same times DLSM::surface_factor(c), at [i][NSURFACE_CODES * j + c] (surface mirror)
  double **knsurf = nullptr, **kssurf = nullptr;
  double *density = nullptr;    // per type, from a potential file (mass/volume), 0 if not given
  // the rows of type itype, for the laws of its bonds (surface mirror: the scaled springs)
  DLSM::LawRows law_rows(int itype) const
  {
    const bool mirror = surface == DLSM::SURFACE_MIRROR;
    return {kn[itype],
            ks[itype],
            Un[itype],
            Us[itype],
            mirror ? knsurf[itype] : nullptr,
            mirror ? kssurf[itype] : nullptr,
            failure};
  }

 private:
  bool allocated = false;
  void destroy();
  void default_settings(int dim);
  bool choice_keyword(const std::string &key, const std::string &val, int dim);
  int coeff_numbers(int narg, char **arg, int ilo, int ihi, int jlo, int jhi, int **setflag);
  int coeff_file(char **arg, int **setflag);
  // the settings in their restart order: their addresses and sizes (one list for write and read)
  std::vector<std::pair<void *, size_t>> restart_settings();
  void check_restart_values(int **setflag) const;
};

}    // namespace LAMMPS_NS

#endif
