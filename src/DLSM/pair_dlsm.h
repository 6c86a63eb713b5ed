/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(dlsm,PairDLSM);
// clang-format on
#else

#ifndef LMP_PAIR_DLSM_H
#define LMP_PAIR_DLSM_H

#include "dlsm_params.h"
#include "dlsm_partner_index.h"
#include "pair.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace DLSM {
class FitTable;
}

namespace LAMMPS_NS {

class ThrData;

class PairDLSM : public Pair {
 public:
  PairDLSM(class LAMMPS *);
  ~PairDLSM() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  void init_list(int, class NeighList *) override;
  double init_one(int, int) override;
  void setup() override;

  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;

  // forward communication of the strains, the bond directions present (surface_codes) or the
  // fit gradients Q (shear conservative), as comm_what says
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

  void *extract(const char *, int &) override;
  double memory_usage() override;

  // per-atom strain (xx yy zz xy xz yz) of the owned atoms at the current step,
  // computed on demand when the force pass did not need it
  // (NSTRAIN = 6 values per atom, in local atom order)
  static constexpr int NSTRAIN = 6;
  const double *strain_of_owned();
  // the restart file the model was read from, if any (for messages)
  const std::string &restart_file() const { return par.restart_file; }
  // the same for the package's fixes: the one pair_style dlsm recorded, if any
  static std::string restart_file_of(class LAMMPS *);

 protected:
  DLSMParams par;     // the settings and the material table
  int exclude_bit;    // the surface/exclude group's bitmask (init_style), 0 for none

  // derived at set-up
  double alpha;         // geometry coefficient sum(l0^2) / V (1/distance)
  int nbond_lattice;    // bonds per site of the lattice within rbond, 0 without a lattice
  double dsize;         // particle size: the shortest reference bond (distance)
  // the strain pass runs: some shear spring (ks != 0), or the shear failure criterion
  int strain_needed;
  int break_active;           // some pair can break
  int normal_break_active;    // some pair can break by its normal deformation (finite Un)
  bigint nsingular;           // # of owned particles whose strain fit was singular (last pass)
  double ereleased;           // energy released by bonds broken so far (this rank's share)

  class FixDLSMBonds *bonds;
  class NeighList *list;

  // per-atom work arrays
  int nmax;          // rows of strain (owned and ghost atoms)
  double *strain;    // 6 components per atom, owned and ghost (one block)
  // the local index of each partner of the owned atoms (DLSMPartnerIndex::ABSENT, SKIP_BIT)
  DLSMPartnerIndex partners;
  // the reference part A^-1 of each owned atom's strain fit, kept until one of its bonds
  // breaks or atoms are reordered: an entry of the shared table fits, FIT_STALE (recompute)
  // or DLSM::FitTable::SINGULAR (no strain)
  int *fitid;
  static constexpr int FIT_STALE = -1;
  DLSM::FitTable *fits;
  int setup_fits;    // 1 if the last strain pass was a set-up one (see next_strain_mode)
  int nfit_rows;    // rows of fitid
  bigint strain_step;                // timestep of the last strain pass
  int first_setup;                   // 1 until the set-up summary was printed
  double dtcrit_bound;               // Gershgorin lower bound of the critical time step (time)
  double dtcrit_measured;            // critical time step from the highest lattice frequency (time)
  std::uint64_t dtcrit_signature;    // DLSMTimestep::signature() when it was measured
  bool measuring_dt;                 // in measure_critical_timestep(): no bond breaks
  // bond entries of the owned atoms (each bond has one at each end), and those not intact
  bigint nentries, nnotintact;

  void allocate();
  void grow_work();
  void build_bonds();
  void derive_constants();
  void volume_per_particle();
  // what coordination() finds: the most bonds of a particle, the model's bond entries, and
  // whether no particle has all the lattice's bonds (a plate of few layers)
  struct Coordination {
    int nbfull = 0;
    bigint nbond_all = 0;
    bool thin = false;
  };
  Coordination coordination();
  std::string spring_constants(int &shear_springs);
  void print_summary(const Coordination &, int shear_springs, const std::string &pairs);
  int lattice_bonds(double &suml2) const;
  void surface_codes();
  void loaded_face_images();
  // whether owned or ghost atom i is in the surface/exclude group (LAMMPS communicates the mask
  // of ghosts: that of a bond partner is known)
  bool excluded(int i) const;
  std::vector<std::uint32_t> dirmask;    // per atom (owned and ghost) DIRWORDS words
  static constexpr int DIRWORDS = 8;     // 32 directions per word, FixDLSMBonds::MAXDIR in all
  // what forward_comm(this) sends: the strains, the direction masks, or the fit gradients
  enum CommWhat { COMM_STRAIN, COMM_DIRMASK, COMM_QMAT };
  CommWhat comm_what = COMM_STRAIN;

  // shear conservative: the deformation gradient of each owned atom's fit (9 per atom,
  // row-major; zero where the fit gave no strain) and Q of DLSM::fit_gradient_matrix for
  // owned and ghost atoms (9 per atom), both nmax rows; and G, the strain work (6 per owned atom)
  static constexpr int NMAT3 = 9;    // values of a 3x3 matrix, row-major
  double *fgrad, *qmat;
  std::vector<double> gwork;
  void strain_gradient_pass();
  template <int COMPACT> void strain_work_range(int from, int to);
  double weibull_strength(const double *, const double *) const;
  void update_cache();
  // the partner indices of the owned atoms (update_cache; over threads in /omp): the number
  // of intact bonds whose partner is out of reach
  virtual bigint cache_atoms();
  double measure_critical_timestep();

  // pass 1, the strains. The settings of one pass (next_strain_mode(): once per pass)
  struct StrainMode {
    bool keep_just_broken;    // set-up: bonds broken at the last force pass still count
    bool trust_kept;          // a kept fit that counts all bonds needs no state checks
  };
  virtual void compute_strain();
  StrainMode next_strain_mode();
  // an atom whose fit needs a new entry of the shared table: its fit matrix (Voigt order)
  struct DeferredFit {
    int i;
    int nbond;
    double A[6];
  };
  // the strains of the owned atoms k in [from, to) (atom ids[k], or k without ids); returns
  // the number of singular fits. With defer, an atom whose fit needs a new table entry is
  // appended to it, without a strain (the table is not changed: threads may share it);
  // once its entry is made, a second visit gives the strain
  bigint strain_range(const StrainMode &, int from, int to, const int *ids,
                      std::vector<DeferredFit> *defer);
  template <int COMPACT, int BREAK_FIRST>
  bigint strain_range(const StrainMode &, int from, int to, const int *ids,
                      std::vector<DeferredFit> *defer);

  void begin_compute(int eflag, int vflag);

  // pass 2, the forces. Totals of a pass over some owned atoms
  struct BondTally {
    bigint nbreak = 0;    // bond entries of these atoms that broke
    double ereleased = 0.0;
  };
  // a bond broken from atom i's end: what changes at its owned partner j
  struct PartnerBreak {
    int j;
    tagint itag;
    signed char state;
    double erel;    // j's share of the released energy
  };
  void force_range(int from, int to, double *f, BondTally &, std::vector<PartnerBreak> *log,
                   ThrData *thr);
  double break_bond(int i, int m, int j, bool jowned, int state, double e,
                    std::vector<PartnerBreak> *log);
  void apply_partner_break(const PartnerBreak &);
  void finish_force_pass(const BondTally &);
  virtual void tally_bond_thr(int i, int j, int nlocal, double energy, const double *F,
                              const double *del, ThrData *thr);
  template <int COMPACT>
  void eval_flags(int from, int to, double *f, BondTally &, std::vector<PartnerBreak> *, ThrData *);
  template <int EVFLAG, int SHEAR, int BREAK, int COMPACT>
  void eval(int from, int to, double *f, BondTally &, std::vector<PartnerBreak> *, ThrData *);
};

}    // namespace LAMMPS_NS

#endif
#endif
