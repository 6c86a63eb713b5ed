/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Pass 1 of pair_style dlsm: the least-squares strain of each owned atom
   from its bonds (DLSM::strain_from_fit), with the reference part A^-1 of
   each fit kept in a shared table (DLSM::FitTable) until a bond of the
   atom breaks or atoms are reordered; and for shear conservative the
   strain work and fit gradients Q the force pass needs. It owns the
   per-atom strains (owned and ghost rows; the pair communicates them),
   the fit entries and the table. On threads (pair_style dlsm/omp) the
   table is only read: the atoms that need a new entry are deferred, their
   entries made on one thread, and their strains computed on their threads
   again (the thread_* methods).
------------------------------------------------------------------------- */

#ifndef LMP_DLSM_STRAIN_PASS_H
#define LMP_DLSM_STRAIN_PASS_H

#include "pointers.h"

#include <vector>

namespace DLSM {
class FitTable;
}

namespace LAMMPS_NS {

class DLSMParams;
class DLSMPartnerIndex;
class FixDLSMBonds;

class DLSMStrainPass : protected Pointers {
 public:
  static constexpr int NSTRAIN = 6;    // values of a strain: xx yy zz xy xz yz (tensor)
  static constexpr int NMAT3 = 9;      // values of a 3x3 matrix, row-major
  // a fit entry: one of the shared table, FIT_STALE (to be made) or DLSM::FitTable::SINGULAR
  static constexpr int FIT_STALE = -1;

  DLSMStrainPass(class LAMMPS *, const DLSMParams &, const DLSMPartnerIndex &);
  ~DLSMStrainPass() override;
  void bind(FixDLSMBonds *b) { bonds = b; }

  // rows for atom->nmax atoms (and the gradients for shear conservative); rows for the fit
  // entries of nrows owned atoms. Either forgets the strains of this step (current())
  void grow(bool conservative);
  void grow_fits(int nrows);
  // the atoms were reordered or bonds changed: every fit is made again
  void forget_fits();
  // a bond of owned atom i broke: its fit is made again
  void mark_stale(int i) { fitid[i] = FIT_STALE; }
  // whether the strains are those of this step; invalidate(): they are not
  bool current() const;
  void invalidate() { step = -1; }
  // strain passes made so far (whether the ghosts' strains are those of the last one)
  bigint passes() const { return npass; }

  // the settings of one pass, made by next_mode() once per pass. break_first: an intact bond
  // whose normal deformation is beyond its ultimate value counts in no fit (set-up passes of
  // a breakable model, see dlsm_strain_pass.cpp)
  struct Mode {
    bool keep_just_broken;    // set-up: bonds broken at the last force pass still count
    bool trust_kept;          // a kept fit that counts all bonds needs no state checks
    bool break_first;
  };
  Mode next_mode(bool break_first);
  // the strains of the owned atoms [0, nlocal), in one go
  void run(const Mode &);

  // the same over threads: each thread tid runs thread_range() on its atoms [from, to), then
  // (one thread) make_deferred() makes the entries the threads deferred and says whether
  // there were any; if so each thread runs thread_revisit(); then finish_threads()
  void begin_threads(int nthreads);
  bigint thread_range(const Mode &, int tid, int from, int to);
  bool make_deferred();
  bigint thread_revisit(const Mode &, int tid);
  void finish_threads(const Mode &, bigint nsing);

  // shear conservative, after the ghosts received the strains: each owned atom's strain work
  // G from the shear springs that stay intact in this computation (brk: the force pass's
  // failure test, made here without changing states), then its Q, for the ghosts
  void gradients(bool brk);

  int kernel = 0;    // both passes' path (DLSM::KernelPath), chosen by the pair
  double *strain;    // NSTRAIN per atom, owned and ghost rows
  double *qmat;      // shear conservative: Q of each fit, NMAT3 per atom (owned and ghost)
  bigint nsingular() const { return nsing_last; }    // owned atoms without a strain (last pass)
  double memory_usage() const;

 private:
  const DLSMParams &par;
  const DLSMPartnerIndex &partners;
  FixDLSMBonds *bonds;
  int nmax;         // rows of strain (and of fgrad and qmat)
  double *fgrad;    // shear conservative: the deformation gradient of each fit, NMAT3 per atom
  std::vector<double> gwork;    // shear conservative: G, NSTRAIN per owned atom
  int *fitid;                   // the fit entry of each owned atom
  int nfit_rows;
  DLSM::FitTable *fits;
  bool setup_fits;     // the last pass was a set-up one (see next_mode)
  bigint step;         // timestep of the last pass (-1: none valid)
  bigint npass = 0;    // passes made
  bigint nsing_last;

  // an atom whose fit needs a new entry of the shared table: its fit matrix (Voigt order)
  struct DeferredFit {
    int i;
    int nbond;
    double A[6];
  };
  std::vector<std::vector<DeferredFit>> deferred;    // per thread: atoms needing a new fit
  std::vector<std::vector<int>> revisit;             // per thread: their indices

  void done(bigint nsing);
  // the strains of the owned atoms k in [from, to) (atom ids[k], or k without ids); returns
  // the number of singular fits. With defer, an atom whose fit needs a new table entry is
  // appended to it, without a strain (the table is not changed: threads may share it);
  // once its entry is made, a second visit gives the strain
  bigint range(const Mode &, int from, int to, const int *ids, std::vector<DeferredFit> *defer);
  template <int COMPACT, int BREAK_FIRST, int PATH>
  bigint range(const Mode &, int from, int to, const int *ids, std::vector<DeferredFit> *defer);
  // the same compiled for AVX2 with FMA (dlsm_kernel.h)
  template <int COMPACT, int BREAK_FIRST>
  bigint range_avx2(const Mode &, int from, int to, const int *ids,
                    std::vector<DeferredFit> *defer);
  template <int COMPACT, int BREAK_FIRST>
  bigint range_on_path(const Mode &, int from, int to, const int *ids,
                       std::vector<DeferredFit> *defer);
  template <int COMPACT> void strain_work_range(bool brk, int from, int to);
};

}    // namespace LAMMPS_NS

#endif
