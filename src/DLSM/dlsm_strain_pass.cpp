/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

#include "dlsm_strain_pass.h"

#include "atom.h"
#include "dlsm_bond_law.h"
#include "dlsm_fit_table.h"
#include "dlsm_kernel.h"
#include "dlsm_params.h"
#include "dlsm_partner_index.h"
#include "dlsm_physics.h"
#include "domain.h"
#include "fix_dlsm_bonds.h"
#include "memory.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

static constexpr int ABSENT = DLSMPartnerIndex::ABSENT;
static constexpr int SKIP_BIT = DLSMPartnerIndex::SKIP_BIT;
static constexpr size_t KEEP_DEFERRED = 4096;    // deferred fits kept allocated, per thread

static_assert(DLSMStrainPass::NSTRAIN == DLSM::NVOIGT, "a strain is stored in Voigt order");

/* ---------------------------------------------------------------------- */

DLSMStrainPass::DLSMStrainPass(LAMMPS *lmp, const DLSMParams &p, const DLSMPartnerIndex &pi) :
    Pointers(lmp), strain(nullptr), qmat(nullptr), par(p), partners(pi), bonds(nullptr), nmax(0),
    fgrad(nullptr), fitid(nullptr), nfit_rows(0), fits(new DLSM::FitTable), setup_fits(true),
    step(-1), nsing_last(0)
{
}

DLSMStrainPass::~DLSMStrainPass()
{
  memory->destroy(strain);
  memory->destroy(fgrad);
  memory->destroy(qmat);
  memory->destroy(fitid);
  delete fits;
}

/* ---------------------------------------------------------------------- */

void DLSMStrainPass::grow(bool conservative)
{
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(strain);
    memory->create(strain, nmax * NSTRAIN, "dlsm:strain");
    memory->destroy(fgrad);    // (made again below, at the new size)
    memory->destroy(qmat);
    step = -1;
  }
  if (conservative && !qmat) {
    memory->create(fgrad, nmax * NMAT3, "dlsm:fgrad");
    memory->create(qmat, nmax * NMAT3, "dlsm:qmat");
    step = -1;
  }
}

void DLSMStrainPass::grow_fits(int nrows)
{
  nfit_rows = nrows;
  memory->destroy(fitid);
  memory->create(fitid, nfit_rows, "dlsm:fitid");
  step = -1;
}

void DLSMStrainPass::forget_fits()
{
  for (int i = 0; i < atom->nlocal; i++) fitid[i] = FIT_STALE;
  fits->clear();
  step = -1;
}

bool DLSMStrainPass::current() const
{
  return step == update->ntimestep;
}

void DLSMStrainPass::done(bigint nsing)
{
  nsing_last = nsing;
  step = update->ntimestep;
  npass++;
}

double DLSMStrainPass::memory_usage() const
{
  double bytes = (double) nmax * NSTRAIN * sizeof(double) + (double) nfit_rows * sizeof(int);
  bytes += fits->memory_usage();
  if (qmat) bytes += 2.0 * nmax * NMAT3 * sizeof(double) + gwork.capacity() * sizeof(double);
  for (const auto &d : deferred) bytes += d.capacity() * sizeof(DeferredFit);
  for (const auto &r : revisit) bytes += r.capacity() * sizeof(int);
  return bytes;
}

/* ----------------------------------------------------------------------
   the strains of the owned atoms, on one thread
------------------------------------------------------------------------- */

void DLSMStrainPass::run(const Mode &mode)
{
  done(range(mode, 0, atom->nlocal, nullptr, nullptr));
}

// the settings of one strain pass: called once per pass
DLSMStrainPass::Mode DLSMStrainPass::next_mode(bool break_first)
{
  Mode mode;
  // bonds that broke in the last force computation still count in a set-up fit (at the step
  // they broke: see FixDLSMBonds::JUST_BROKEN); any other fit drops them for good
  mode.keep_just_broken = update->setupflag;
  // an atom whose kept fit counts all its bonds has none broken (a bond that breaks makes its
  // atoms' fits stale), so it needs no state checks; except after a set-up pass, whose fits
  // may count JUST_BROKEN bonds that must now become BROKEN
  mode.trust_kept = !mode.keep_just_broken && !setup_fits;
  setup_fits = mode.keep_just_broken;
  // (set-up passes only: see BREAK_FIRST below)
  mode.break_first = break_first && update->setupflag;
  return mode;
}

bigint DLSMStrainPass::range(const Mode &mode, int from, int to, const int *ids,
                             std::vector<DeferredFit> *defer)
{
  if (bonds->compact)
    return mode.break_first ? range_on_path<1, 1>(mode, from, to, ids, defer)
                            : range_on_path<1, 0>(mode, from, to, ids, defer);
  return mode.break_first ? range_on_path<0, 1>(mode, from, to, ids, defer)
                          : range_on_path<0, 0>(mode, from, to, ids, defer);
}

template <int COMPACT, int BREAK_FIRST>
bigint DLSMStrainPass::range_on_path(const Mode &mode, int from, int to, const int *ids,
                                     std::vector<DeferredFit> *defer)
{
  if (DLSM_HAVE_AVX2_PATH && kernel == DLSM::KERNEL_AVX2)
    return range_avx2<COMPACT, BREAK_FIRST>(mode, from, to, ids, defer);
  return range<COMPACT, BREAK_FIRST, DLSM::KERNEL_SCALAR>(mode, from, to, ids, defer);
}

// the AVX2 path: range's body compiled for AVX2 with FMA (dlsm_kernel.h)
template <int COMPACT, int BREAK_FIRST>
DLSM_TARGET_AVX2 bigint DLSMStrainPass::range_avx2(const Mode &mode, int from, int to,
                                                   const int *ids, std::vector<DeferredFit> *defer)
{
  return range<COMPACT, BREAK_FIRST, DLSM::KERNEL_AVX2>(mode, from, to, ids, defer);
}

// COMPACT: reference vectors are entries of the shared direction table, else full per bond.
// BREAK_FIRST (set-up computations): an intact bond whose normal deformation is beyond its
// ultimate value counts in no fit; the force pass of the same computation breaks it by the
// same test (DLSM::normal_fails), so the surviving springs' shear forces do not carry its
// deformation. Such a bond comes from a change between runs (displace_atoms, set, change_box),
// by any amount. Within a run a bond passes its limit by at most one step's increment and,
// as in the paper's steps, counts in the fit of the step in which it breaks; that is also
// what a continued run's set-up recomputes (the step's JUST_BROKEN bonds are not tested again,
// its intact ones passed the test at the same positions). PATH: the kernel path whose copy this
// is (the AVX2 path sums D by rows, DLSM::CurrentSumRows, with either storage of the reference
// vectors and the same numbers; the scalar path by entries)
template <int COMPACT, int BREAK_FIRST, int PATH>
DLSM_ALWAYS_INLINE bigint DLSMStrainPass::range(const Mode &mode, int from, int to, const int *ids,
                                                std::vector<DeferredFit> *defer)
{
  // per-atom rows of LAMMPS's arrays are contiguous: flat views, one load less per partner
  const double *_noalias const x = atom->x[0];
  const int dim = domain->dimension;
  const int *npartner = bonds->npartner;
  const auto &state = bonds->state;
  const auto &ref = bonds->ref;
  const auto &dir = bonds->dir;
  const double *tab = bonds->dirtab.data();
  const int *type = atom->type;
  const bool keep_just_broken = mode.keep_just_broken;
  const bool trust_kept = mode.trust_kept;
  constexpr bool by_rows = DLSM_HAVE_VECTOR_TYPES && PATH == DLSM::KERNEL_AVX2;
  bigint nsing = 0;

  for (int k = from; k < to; k++) {
    const int i = ids ? ids[k] : k;
    const int np = npartner[i];
    double *eps = &strain[NSTRAIN * i];
    double *Fi = fgrad ? &fgrad[NMAT3 * i] : nullptr;    // (shear conservative)
    if (Fi)
      for (int c = 0; c < NMAT3; c++) Fi[c] = 0.0;
    if (trust_kept && fitid[i] == DLSM::FitTable::SINGULAR) {    // a kept singular fit: no strain
      for (int c = 0; c < NSTRAIN; c++) eps[c] = 0.0;
      if (np > 0) nsing++;
      continue;
    }
    const double xi0 = x[3 * i], xi1 = x[3 * i + 1], xi2 = x[3 * i + 2];
    const double *refi = COMPACT ? nullptr : ref[i];
    const unsigned char *diri = COMPACT ? dir[i] : nullptr;
    const int *jl = partners.row(i);
    const signed char *st = state[i];
    // D = sum dx (x) dX, row-major (by_rows: summed in rows, then D)
    double D[9] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    DLSM::CurrentSumRows rows;
    // bond m's partner (its index without the SKIP_BIT), its position and reference vector
    auto jof = [&](int m) {
      return jl[m] & ~SKIP_BIT;
    };
    auto xj = [&](int m) {
      return &x[3 * jof(m)];
    };
    auto dXof = [&](int m) {
      return COMPACT ? &tab[4 * diri[m]] : &refi[3 * m];
    };
    // bond m's current vector dx; returns its reference vector
    auto current = [&](int m, double *dx) -> const double * {
      const double *p = xj(m);
      dx[0] = p[0] - xi0;
      dx[1] = p[1] - xi1;
      dx[2] = p[2] - xi2;
      return dXof(m);
    };
    // adds bond m to D and returns its reference vector; none if it fails the test (test:
    // BREAK_FIRST and the bond intact)
    auto add_bond = [&](int m, bool test) -> const double * {
      double dx[3];
      const double *dX = current(m, dx);
      if (BREAK_FIRST && test) {
        const int j = jof(m);
        const double l0 = COMPACT ? dX[3] : std::sqrt(DLSM::length2(dX));
        const double u = bonds->strength_of(i, m) * par.Un[type[i]][type[j]];
        if (DLSM::normal_fails(std::sqrt(DLSM::length2(dx)), l0, u)) return nullptr;
      }
      if (by_rows)
        rows.add<COMPACT>(dx, dX);
      else
        DLSM::add_current(D, dx, dX);
      return dX;
    };

    // (never in a set-up pass, so never with BREAK_FIRST)
    if (trust_kept && fitid[i] >= 0 && fits->nbond(fitid[i]) == np) {
      // all bonds intact, A^-1 kept
      int m = 0;
      if (by_rows) {    // the even and odd bonds' sums in turn, without a test of which
        DLSM::CurrentSumRows::v4d xiv[3];
        DLSM::CurrentSumRows::broadcast(&x[3 * i], xiv);
        for (; m + 1 < np; m += 2) {
          rows.add_from<0, COMPACT>(xj(m), xiv, dXof(m));
          rows.add_from<1, COMPACT>(xj(m + 1), xiv, dXof(m + 1));
        }
      }
      for (; m < np; m++) add_bond(m, false);
    } else {
      // A = sum dX (x) dX changes only when a bond breaks: accumulated only when stale
      bool stale = fitid[i] == FIT_STALE;
      double A[NSTRAIN] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
      int nbond = 0;
      // the kept A holds a bond that no longer counts: start the atom again, with a new A
      auto restart_stale = [&](int &m) {
        stale = true;
        for (double &v : A) v = 0.0;
        for (double &v : D) v = 0.0;
        rows = DLSM::CurrentSumRows();
        nbond = 0;
        m = -1;
      };
      for (int m = 0; m < np; m++) {
        const int s = st[m];
        if (s != FixDLSMBonds::INTACT) {
          if (s == FixDLSMBonds::BROKEN) continue;
          if (!keep_just_broken) {    // JUST_BROKEN, a step ago: now BROKEN
            bonds->settle(i, m);
            if (!stale) restart_stale(m);
            continue;
          }
          if (jl[m] == ABSENT) continue;    // a just-broken partner already out of reach
        }
        const double *dX = add_bond(m, s == FixDLSMBonds::INTACT);
        if (!dX) {    // (BREAK_FIRST) fails in this computation
          if (!stale) restart_stale(m);
          continue;
        }
        if (stale) {
          DLSM::add_reference(A, dX);
          nbond++;
        }
      }
      if (stale) {
        // the table is shared: where others read it at the same time, the entry is made later
        // (the states above are final for this pass: a second visit finds the same bonds)
        if (defer) {
          fitid[i] = FIT_STALE;
          DeferredFit d;
          d.i = i;
          d.nbond = nbond;
          std::memcpy(d.A, A, sizeof(A));
          defer->push_back(d);
          continue;
        }
        fitid[i] = fits->find_or_add(A, nbond, dim);
      }
    }
    if (by_rows) rows.sum(D);
    bool ok = false;
    if (fitid[i] >= 0) {
      ok = DLSM::strain_from_fit(fits->inverse(fitid[i]), D, dim, eps, Fi);
      if (!ok && Fi)
        for (int c = 0; c < NMAT3; c++) Fi[c] = 0.0;
    } else
      for (int c = 0; c < NSTRAIN; c++) eps[c] = 0.0;
    if (!ok && np > 0) nsing++;
  }
  return nsing;
}

/* ----------------------------------------------------------------------
   shear conservative, between the strain pass and the force pass: each owned atom's strain
   work G = dU_shear / d(eps) from the shear springs that stay intact in this computation
   (the force pass's failure test, made here without changing states), then its fit's Q
   (DLSM::fit_gradient_matrix), which the ghosts receive
------------------------------------------------------------------------- */

void DLSMStrainPass::gradients(bool brk)
{
  const int nlocal = atom->nlocal;
  gwork.assign((size_t) NSTRAIN * nlocal, 0.0);
  // the storage kinds of the force pass: 0 per-bond vectors, 1 the table, 2 with the surface
  // correction
  if (!bonds->compact)
    strain_work_range<0>(brk, 0, nlocal);
  else if (par.surface == DLSM::SURFACE_MIRROR)
    strain_work_range<2>(brk, 0, nlocal);
  else
    strain_work_range<1>(brk, 0, nlocal);
  for (int i = 0; i < nlocal; i++) {
    double *Q = &qmat[NMAT3 * i];
    const double *F = &fgrad[NMAT3 * i];
    // no strain (a singular or inverted fit): the energy does not depend on this fit
    if (fitid[i] < 0 || (F[0] == 0.0 && F[4] == 0.0 && F[8] == 0.0)) {
      for (int k = 0; k < NMAT3; k++) Q[k] = 0.0;
      continue;
    }
    DLSM::fit_gradient_matrix(&strain[NSTRAIN * i], F, fits->inverse(fitid[i]), &gwork[NSTRAIN * i],
                              Q);
  }
}

template <int COMPACT> void DLSMStrainPass::strain_work_range(bool brk, int from, int to)
{
  const double *_noalias const x = atom->x[0];
  const double *_noalias const eps = strain;
  double *_noalias const G = gwork.data();
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const double *tab = bonds->dirtab.data();
  constexpr bool mirror = COMPACT == 2;
  for (int i = from; i < to; i++) {
    const int *jl = partners.row(i);
    const signed char *st = bonds->state[i];
    const unsigned char *diri = COMPACT ? bonds->dir[i] : nullptr;
    const double *refi = COMPACT ? nullptr : bonds->ref[i];
    const DLSM::LawRows rows = par.law_rows(type[i]);
    const unsigned char *surfi = mirror ? bonds->surf[i] : nullptr;
    const double *epsi = &eps[NSTRAIN * i];
    const double xi0 = x[3 * i], xi1 = x[3 * i + 1], xi2 = x[3 * i + 2];
    double gi[NSTRAIN] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    const int mend = partners.end(i, bonds->npartner[i]);
    for (int m = 0; m < mend; m++) {
      const int j = jl[m];
      if (j < 0 || st[m] != FixDLSMBonds::INTACT) continue;
      const double dx[3] = {x[3 * j] - xi0, x[3 * j + 1] - xi1, x[3 * j + 2] - xi2};
      const double r = std::sqrt(DLSM::length2(dx));
      const double rinv = 1.0 / r;
      const double n[3] = {dx[0] * rinv, dx[1] * rinv, dx[2] * rinv};
      const double l0 = COMPACT ? tab[4 * diri[m] + 3] : std::sqrt(DLSM::length2(&refi[3 * m]));
      const DLSM::BondLaw law = rows.law<true, mirror>(type[j], mirror ? surfi[m] : 0);
      double us[3];
      DLSM::shear_deformation(epsi, &eps[NSTRAIN * j], n, l0, us);
      // breaks in this computation (the force pass's test): no shear energy
      if (brk &&
          law.fails(DLSM::normal_deformation(r, l0), DLSM::length2(us), bonds->strength_of(i, m)))
        continue;
      DLSM::bond_strain_work(us, n, l0, law.ks, gi);
      if (j < nlocal) DLSM::bond_strain_work(us, n, l0, law.ks, &G[NSTRAIN * j]);
    }
    for (int k = 0; k < NSTRAIN; k++) G[NSTRAIN * i + k] += gi[k];
  }
}

/* ----------------------------------------------------------------------
   threads (pair_style dlsm/omp)
------------------------------------------------------------------------- */

void DLSMStrainPass::begin_threads(int nthreads)
{
  if ((int) deferred.size() < nthreads) {
    deferred.resize(nthreads);
    revisit.resize(nthreads);
  }
}

// 1. every atom on its thread; those that need a new entry of the shared table are deferred
bigint DLSMStrainPass::thread_range(const Mode &mode, int tid, int from, int to)
{
  deferred[tid].clear();
  return range(mode, from, to, nullptr, &deferred[tid]);
}

// 2. their entries, one thread (neighbours mostly share one: a hash look-up each)
bool DLSMStrainPass::make_deferred()
{
  const int dim = domain->dimension;
  bool any = false;
  for (size_t t = 0; t < deferred.size(); t++) {
    revisit[t].clear();
    for (const auto &d : deferred[t]) {
      fitid[d.i] = fits->find_or_add(d.A, d.nbond, dim);
      revisit[t].push_back(d.i);
    }
    any = any || !revisit[t].empty();
  }
  return any;
}

// 3. their strains, each on its thread again (the table is only read)
bigint DLSMStrainPass::thread_revisit(const Mode &mode, int tid)
{
  deferred[tid].clear();
  return range(mode, 0, (int) revisit[tid].size(), revisit[tid].data(), &deferred[tid]);
}

void DLSMStrainPass::finish_threads(const Mode &mode, bigint nsing)
{
  // a fit made in step 2 is kept, so none is deferred again; should one be, it is made here
  for (auto &d : deferred)
    for (const auto &a : d) nsing += range(mode, 0, 1, &a.i, nullptr);
  // reneighboring defers every atom (68 B each): such buffers are given back
  for (size_t t = 0; t < deferred.size(); t++) {
    if (revisit[t].capacity() > KEEP_DEFERRED) {
      std::vector<DeferredFit>().swap(deferred[t]);
      std::vector<int>().swap(revisit[t]);
    } else
      deferred[t].clear();
  }
  done(nsing);
}
