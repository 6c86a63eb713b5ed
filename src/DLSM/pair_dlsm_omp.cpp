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
     computed on their threads again (DLSMStrainPass::thread_range etc.);
   - force pass: forces go to the thread's force array (fix omp reduces
     them); of a bond that breaks, the changes at its owned partner (which
     may be in another thread's range) are logged and made after the loop.
------------------------------------------------------------------------- */

#include "pair_dlsm_omp.h"

#include "atom.h"
#include "comm.h"
#include "fix_omp.h"
#include "suffix.h"
#include "thr_data.h"
#include "timer.h"

#include "omp_compat.h"

#include <algorithm>

using namespace LAMMPS_NS;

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
  if ((int) thread_events.size() < nthreads) thread_events.resize(nthreads);
  const bool record = !recorders.empty();
  bigint nbreak = 0;
  double erel = 0.0, lratio = 0.0;

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag, record) reduction(+ : nbreak, erel) reduction(max : lratio)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, nlocal, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);

    BondTally tally;
    partner_breaks[tid].clear();
    if (record) {
      thread_events[tid].clear();
      tally.events = &thread_events[tid];
    }
    force_range(ifrom, ito, thr->get_f()[0], tally, &partner_breaks[tid], thr);
    nbreak += tally.nbreak;
    erel += tally.ereleased;
    lratio = std::max(lratio, tally.load_ratio);

    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }

  for (int t = 0; t < nthreads; t++)
    for (const auto &b : partner_breaks[t]) apply_partner_break(b);
  BondTally total;
  total.nbreak = nbreak;
  total.ereleased = erel;
  total.load_ratio = lratio;
  finish_force_pass(total);
  if (record) {    // in the order of the atoms, as one thread would have them
    events.clear();
    for (int t = 0; t < nthreads; t++)
      events.insert(events.end(), thread_events[t].begin(), thread_events[t].end());
    record_breaks(events);
  }
}

/* ---------------------------------------------------------------------- */

void PairDLSMOMP::compute_strain()
{
  const DLSMStrainPass::Mode mode = strains.next_mode(strain_break_first());
  const int nlocal = atom->nlocal;
  const int nthreads = comm->nthreads;
  strains.begin_threads(nthreads);
  bigint nsing = 0;

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(mode) reduction(+ : nsing)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, nlocal, nthreads);
    nsing += strains.thread_range(mode, tid, ifrom, ito);
  }
  if (strains.make_deferred()) {
#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(mode) reduction(+ : nsing)
#endif
    {
      int ifrom, ito, tid;
      loop_setup_thr(ifrom, ito, tid, 0, nthreads);    // (only the thread id)
      nsing += strains.thread_revisit(mode, tid);
    }
  }
  strains.finish_threads(mode, nsing);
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

// a thread's sum of its bonds' energies (energy_sum_only steps), each already the share of
// this rank (newton_pair 1: added as it is)
void PairDLSMOMP::tally_energy_sum_thr(double energy, ThrData *thr)
{
  e_tally_thr(this, 0, 0, atom->nlocal, 1, energy, 0.0, thr);
}

/* ---------------------------------------------------------------------- */

double PairDLSMOMP::memory_usage()
{
  double bytes = PairDLSM::memory_usage() + memory_usage_thr();
  for (const auto &b : partner_breaks) bytes += b.capacity() * sizeof(PartnerBreak);
  return bytes;
}
