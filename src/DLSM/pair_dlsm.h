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
#include "dlsm_strain_pass.h"
#include "pair.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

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
  static constexpr int NSTRAIN = DLSMStrainPass::NSTRAIN;
  const double *strain_of_owned();
  // one bond as compute dlsm/bond/local reports it: bond m of owned atom i, its partner's local
  // index j (the closest image; -1 where a broken bond's partner is farther than rbond, beyond
  // the ghost atoms of another rank: the geometric values are then NaN), x_j - x_i, its length, reference length, normal and shear
  // deformations (distance; the shear one also of a broken bond is 0), its ultimate ones with
  // its strength factor applied (UNBREAKABLE: never), the factor, and its energy (intact
  // springs or a broken pair's contact)
  struct BondReport {
    int j;
    bool intact;
    double dx[3], r, l0, un, us, unmax, usmax, strength, energy;
  };
  // collective, before report_bond(): the strains of the owned and ghost atoms and the partner
  // indices of the current positions
  void prepare_reports();
  BondReport report_bond(int i, int m) const;
  // a bond that broke in a force computation, for fix dlsm/broken: owned atom i, its partner's
  // local index j (the closest image), the deformations (distance) and whether the normal
  // criterion was met (else the shear one), the energy the break released (energy units)
  struct BreakEvent {
    int i, j;
    bool normal;
    double un, us, erel;
  };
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
  double ereleased;           // energy released by bonds broken so far (this rank's share)

  class FixDLSMBonds *bonds;
  class NeighList *list;

  // the local index of each partner of the owned atoms (DLSMPartnerIndex::ABSENT, SKIP_BIT)
  DLSMPartnerIndex partners;
  // pass 1: the strains, their fits and (shear conservative) the fit gradients
  DLSMStrainPass strains;
  int first_setup;                   // 1 until the set-up summary was printed
  double dtcrit_bound;               // Gershgorin lower bound of the critical time step (time)
  double dtcrit_measured;            // critical time step from the highest lattice frequency (time)
  std::uint64_t dtcrit_signature;    // DLSMTimestep::signature() when it was measured
  bool measuring_dt;                 // in measure_critical_timestep(): no bond breaks
  bigint ghost_strain_pass;          // the strain pass whose strains the ghosts hold (-1: none)
  // bond entries of the owned atoms (each bond has one at each end), and those not intact
  bigint nentries, nnotintact;

  void allocate();
  void grow_work();
  void build_bonds();
  double shortest_pair() const;
  void derive_constants();
  void volume_per_particle();
  void masses_from_density();
  // a particle's mass of type i by its material: density * volume per particle (mass units)
  double material_mass(int i) const { return par.density[i] * par.vpart; }
  std::vector<double> mass_from_density;    // per type: the mass this style set (0: none)
  // what coordination() finds: the most bonds of a particle, the model's bond entries, and
  // whether no particle has all the lattice's bonds (a plate of few layers)
  struct Coordination {
    int nbfull = 0;
    bigint nbond_all = 0;
    bigint nfull = 0;    // particles with nbfull bonds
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

  static constexpr int NMAT3 = DLSMStrainPass::NMAT3;
  double weibull_strength(const double *, const double *) const;
  void update_cache();
  // the partner indices of the owned atoms (update_cache; over threads in /omp): the number
  // of intact bonds whose partner is out of reach
  virtual bigint cache_atoms();
  double measure_critical_timestep();

  // pass 1, the strains (over threads in /omp)
  virtual void compute_strain();
  // whether a strain pass now drops over-stretched bonds from the fits (in set-up passes)
  bool strain_break_first() const;

  void begin_compute(int eflag, int vflag);

  // pass 2, the forces. Totals of a pass over some owned atoms, and the bonds that broke in it
  // where a fix dlsm/broken records them (each bond from its end of lower atom ID)
  struct BondTally {
    bigint nbreak = 0;    // bond entries of these atoms that broke
    double ereleased = 0.0;
    double load_ratio = 0.0;    // on energy steps: the largest of the intact bonds' (BondLaw)
    std::vector<BreakEvent> *events = nullptr;    // null: none recorded
  };
  // a bond broken from atom i's end: what changes at its owned partner j
  struct PartnerBreak {
    int j;
    tagint itag;
    signed char state;
    double erel;    // j's share of the released energy
  };
  // the kernels' path (dlsm_kernel.h), kept by the strain pass (strains.kernel) for both passes
  void choose_kernel();
  void force_range(int from, int to, double *f, BondTally &, std::vector<PartnerBreak> *log,
                   ThrData *thr);
  // the fixes dlsm/broken (init_style); the events of this force computation go to them
  std::vector<class FixDLSMBroken *> recorders;
  std::vector<BreakEvent> events;
  void record_breaks(const std::vector<BreakEvent> &);
  double break_bond(int i, int m, int j, bool jowned, int state, double e,
                    std::vector<PartnerBreak> *log);
  void apply_partner_break(const PartnerBreak &);
  void finish_force_pass(const BondTally &);
  // the tallies of one bond (dx = x_j - x_i); with thr, the thread's (tally_bond_thr)
  void tally_bond(int i, int j, int nlocal, double energy, const double *F, const double *dx,
                  ThrData *thr);
  virtual void tally_bond_thr(int, int, int, double, const double *, const double *, ThrData *) {}
  // an energy step that needs only the total energy (compute pair, thermo pe: no virial, no
  // per-atom tallies) sums the bonds' energies in the kernel and adds the sum once
  bool energy_sum_only() const { return eflag_global && !eflag_atom && !vflag_either; }
  void tally_energy_sum(double energy, ThrData *thr);
  virtual void tally_energy_sum_thr(double, ThrData *) {}
  bool in_strain_fit(int i, int m, int s, double r, double l0, double Un,
                     bool drop_overstretched) const;
  [[noreturn]] void non_finite_force_error(int i);
  template <int EVFLAG, int SHEAR, int BREAK, int COMPACT>
  void eval(int from, int to, double *f, BondTally &, std::vector<PartnerBreak> *, ThrData *);
  // the same compiled for AVX2 with FMA (dlsm_kernel.h)
  template <int EVFLAG, int SHEAR, int BREAK, int COMPACT>
  void eval_avx2(int from, int to, double *f, BondTally &, std::vector<PartnerBreak> *, ThrData *);
};

}    // namespace LAMMPS_NS

#endif
#endif
