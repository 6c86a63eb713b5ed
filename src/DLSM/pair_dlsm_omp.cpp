/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   pair_style dlsm/omp: pair_style dlsm with OpenMP threads (LAMMPS's
   OPENMP package: package omp, -sf omp). Each thread takes a contiguous
   range of owned atoms in both passes, with the same per-atom and per-bond
   code as dlsm:
   - strain pass: an atom writes only its own strain, fit index and bond
     states; the shared table of fit inverses is only read by the threads:
     the atoms that need a new entry (after reneighboring or a break) are
     deferred, their entries made on one thread, and their strains then
     computed on their threads again;
   - force pass: forces go to the thread's force array (fix omp reduces
     them); of a bond that breaks, the changes at its owned partner (which
     may be in another thread's range) are logged and made after the loop.
------------------------------------------------------------------------- */

#include "pair_dlsm_omp.h"

#include "atom.h"
#include "comm.h"
#include "dlsm_fit_table.h"
#include "domain.h"
#include "fix_omp.h"
#include "suffix.h"
#include "thr_data.h"
#include "timer.h"
#include "update.h"

#include "omp_compat.h"

using namespace LAMMPS_NS;

static constexpr size_t KEEP_DEFERRED = 4096;    // deferred fits kept allocated, per thread

/* ---------------------------------------------------------------------- */

PairDLSMOMP::PairDLSMOMP(LAMMPS *lmp) : PairDLSM(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
}

/* ---------------------------------------------------------------------- */

void PairDLSMOMP::compute(int eflag, int vflag)
{
  begin_compute(eflag, vflag);

  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  if ((int) partner_breaks.size() < nthreads) partner_breaks.resize(nthreads);
  bigint nbreak = 0;
  double erel = 0.0;

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag) reduction(+ : nbreak, erel)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, nlocal, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);

    BondTally tally;
    partner_breaks[tid].clear();
    force_range(ifrom, ito, thr->get_f()[0], tally, &partner_breaks[tid], thr);
    nbreak += tally.nbreak;
    erel += tally.ereleased;

    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }

  for (int t = 0; t < nthreads; t++)
    for (const auto &b : partner_breaks[t]) apply_partner_break(b);
  BondTally total;
  total.nbreak = nbreak;
  total.ereleased = erel;
  finish_force_pass(total);
}

/* ---------------------------------------------------------------------- */

void PairDLSMOMP::compute_strain()
{
  const StrainMode mode = next_strain_mode();
  const int nlocal = atom->nlocal;
  const int dim = domain->dimension;
  const int nthreads = comm->nthreads;
  if ((int) deferred.size() < nthreads) {
    deferred.resize(nthreads);
    revisit.resize(nthreads);
  }
  bigint nsing = 0;

  // 1. every atom on its thread; those that need a new entry of the shared table are deferred
#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(mode) reduction(+ : nsing)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, nlocal, nthreads);
    deferred[tid].clear();
    nsing += strain_range(mode, ifrom, ito, nullptr, &deferred[tid]);
  }

  // 2. their entries, one thread (neighbours mostly share one: a hash look-up each)
  bool any = false;
  for (int t = 0; t < nthreads; t++) {
    revisit[t].clear();
    for (const auto &d : deferred[t]) {
      fitid[d.i] = fits->find_or_add(d.A, d.nbond, dim);
      revisit[t].push_back(d.i);
    }
    any = any || !revisit[t].empty();
  }

  // 3. their strains, each on its thread again (the table is only read)
  if (any) {
#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(mode) reduction(+ : nsing)
#endif
    {
      int ifrom, ito, tid;
      loop_setup_thr(ifrom, ito, tid, 0, nthreads);    // (only the thread id)
      deferred[tid].clear();
      nsing +=
          strain_range(mode, 0, (int) revisit[tid].size(), revisit[tid].data(), &deferred[tid]);
    }
    // a fit made in step 2 is kept, so none is deferred again; should one be, it is made here
    for (int t = 0; t < nthreads; t++)
      for (const auto &d : deferred[t]) nsing += strain_range(mode, 0, 1, &d.i, nullptr);
    // reneighboring defers every atom (68 B each): such buffers are given back
    for (int t = 0; t < nthreads; t++)
      if (revisit[t].capacity() > KEEP_DEFERRED) {
        std::vector<DeferredFit>().swap(deferred[t]);
        std::vector<int>().swap(revisit[t]);
      }
  }
  nsingular = nsing;
  strain_step = update->ntimestep;
}

/* ---------------------------------------------------------------------- */

bigint PairDLSMOMP::cache_atoms()
{
  const int nlocal = atom->nlocal;
  const int nthreads = comm->nthreads;
  bigint nmissing = 0;
#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE reduction(+ : nmissing)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, nlocal, nthreads);
    nmissing += partners.build_range(bonds, ifrom, ito);
  }
  return nmissing;
}

/* ---------------------------------------------------------------------- */

void PairDLSMOMP::tally_bond_thr(int i, int j, int nlocal, double energy, const double *F,
                                 const double *del, ThrData *thr)
{
  ev_tally_xyz_thr(this, i, j, nlocal, 0, energy, 0.0, F[0], F[1], F[2], del[0], del[1], del[2],
                   thr);
}

/* ---------------------------------------------------------------------- */

double PairDLSMOMP::memory_usage()
{
  double bytes = PairDLSM::memory_usage() + memory_usage_thr();
  for (const auto &d : deferred) bytes += d.capacity() * sizeof(DeferredFit);
  for (const auto &r : revisit) bytes += r.capacity() * sizeof(int);
  for (const auto &b : partner_breaks) bytes += b.capacity() * sizeof(PartnerBreak);
  return bytes;
}
