/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   pair_style dlsm: the distinct lattice spring model. Every pair of
   particles closer than rbond when the first run starts is linked by a
   normal spring and a multi-body shear spring; bonds are persistent
   (fix DLSM/BONDS) and break irreversibly. Each step has two passes:
   the least-squares particle strain (only with shear springs), then the
   spring forces.
------------------------------------------------------------------------- */

#include "pair_dlsm.h"

#include "atom.h"
#include "comm.h"
#include "dlsm_bond_law.h"
#include "dlsm_checksum.h"
#include "dlsm_kernel.h"
#include "dlsm_params.h"
#include "dlsm_physics.h"
#include "dlsm_timestep.h"
#include "domain.h"
#include "error.h"
#include "fix_dlsm_bonds.h"
#include "fix_dlsm_broken.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

using namespace LAMMPS_NS;

static const char *const FIX_ID = FixDLSMBonds::ID;

/* ---------------------------------------------------------------------- */

PairDLSM::PairDLSM(LAMMPS *lmp) :
    Pair(lmp), par(lmp), exclude_bit(0), alpha(0.0), nbond_lattice(0), dsize(0.0), strain_needed(0),
    break_active(0), ereleased(0.0), bonds(nullptr), list(nullptr), partners(lmp),
    strains(lmp, par, partners), first_setup(1), dtcrit_bound(0.0), dtcrit_measured(0.0),
    dtcrit_signature(0), measuring_dt(false), normal_break_active(0), ghost_strain_pass(-1),
    nentries(0), nnotintact(0)
{
  single_enable = 0;
  restartinfo = 1;
  manybody_flag = 1;
  no_virial_fdotr_compute = 1;    // forces on owned atoms only: tally explicitly
  one_coeff = 0;
  comm_forward = MAX(MAX(NSTRAIN, DIRWORDS), NMAT3);

  // compute pair's values: intact and broken bonds, singular strain fits, energy released by
  // broken bonds, the measured critical time step, the load ratio (compute pair sums them
  // over the ranks: rank 0 holds the time step and the ratio)
  nextra = 6;
  pvector = new double[nextra];
  for (int i = 0; i < nextra; i++) pvector[i] = 0.0;
}

/* ---------------------------------------------------------------------- */

PairDLSM::~PairDLSM()
{
  delete[] pvector;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
  // the bond store (fix DLSM_BONDS) is the state of the material: it outlives a redefinition
  // of the pair style (e.g. to switch shear springs off); unfix DLSM_BONDS starts afresh
}

/* ----------------------------------------------------------------------
   the settings and the material table (DLSMParams); the pair's own setflag and cutsq
------------------------------------------------------------------------- */

void PairDLSM::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  for (int i = 1; i < n; i++)
    for (int j = i; j < n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n, n, "pair:cutsq");
  par.allocate();
}

void PairDLSM::settings(int narg, char **arg)
{
  par.settings(narg, arg);
}

void PairDLSM::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  par.coeff(narg, arg, setflag);
}

/* ---------------------------------------------------------------------- */

// a neighbor skin beyond this many rbond is warned of (init_style), and the skin suggested
static constexpr double SKIN_WARN_RATIO = 2.0;
static constexpr double SKIN_SUGGESTED_RATIO = 0.5;

void PairDLSM::init_style()
{
  if (!atom->tag_enable) error->all(FLERR, "Pair style dlsm requires atom IDs");
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR, "Pair style dlsm requires an atom map (atom_modify map array or hash)");
  if (domain->dimension == 3 && par.model != DLSM::SOLID3D)
    error->all(FLERR, "Pair style dlsm: plane stress/strain requires dimension 2");
  if (domain->dimension == 2 && par.model == DLSM::SOLID3D)
    error->all(FLERR, "Pair style dlsm: pair_style was defined before dimension 2; redefine it");

  // the bond store, created once and kept across runs

  Fix *store = modify->get_fix_by_id(FIX_ID);
  if (!store) store = modify->add_fix(fmt::format("{} all DLSM/BONDS", FIX_ID));
  bonds = dynamic_cast<FixDLSMBonds *>(store);
  if (!bonds)
    error->all(FLERR,
               "Pair style dlsm: fix ID {} is taken by a fix of style {}; the pair style "
               "keeps its bonds in a fix of that ID: rename the other fix",
               FIX_ID, store->style);
  strains.bind(bonds);
  choose_kernel();
  // (before LAMMPS checks that every type has a mass: atom->init() follows force->init())
  masses_from_density();
  recorders.clear();
  for (Fix *f : modify->get_fix_by_style("^dlsm/broken$"))
    recorders.push_back(dynamic_cast<FixDLSMBroken *>(f));

  // full list, built only once, when the bonds are made

  neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL);
  partners.invalidate();
  // a skin much longer than rbond (LAMMPS's default 0.001 m in units si, with particles far
  // smaller than a millimetre) makes that list and the ghost atoms grow like (1 + skin /
  // rbond)^dim, and overflows the list's pages; said once, at the first run
  if (first_setup && comm->me == 0 && neighbor->skin > SKIN_WARN_RATIO * par.rbond)
    error->warning(
        FLERR,
        "Pair style dlsm: neighbor skin {} is {:.3g} times rbond {}: the bond set-up's "
        "neighbor list and the ghost atoms grow like (1 + skin / rbond)^{}, {:.3g} "
        "times those of a skin of rbond / 2; set one with the neighbor command (LAMMPS's "
        "default skin in units si is 0.001 m)",
        neighbor->skin, neighbor->skin / par.rbond, par.rbond, domain->dimension,
        std::pow((1.0 + neighbor->skin / par.rbond) / (1.0 + SKIN_SUGGESTED_RATIO),
                 domain->dimension));

  // the particles of loaded faces, which surface mirror weighs as the body's boundary
  exclude_bit = 0;
  if (!par.surface_exclude.empty()) {
    const int igroup = group->find(par.surface_exclude);
    if (igroup < 0)
      error->all(FLERR, "Pair style dlsm: surface/exclude group {} does not exist",
                 par.surface_exclude);
    exclude_bit = group->bitmask[igroup];
  }
}

/* ---------------------------------------------------------------------- */

void PairDLSM::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ---------------------------------------------------------------------- */

double PairDLSM::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "Pair style dlsm: no pair_coeff for types {} {} (no mixing)", i, j);
  par.symmetrize(i, j);
  return par.rbond;
}

/* ----------------------------------------------------------------------
   make the bonds (first run only), derive the spring constants, check the
   time step, and index the partners. Runs before the first force call.
------------------------------------------------------------------------- */

void PairDLSM::setup()
{
  // the force pass indexes the per-type arrays by atom type: a type out of range (a flipped
  // byte in LAMMPS's own atom data of a restart file) stops here instead of reading beyond them
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->type[i] < 1 || atom->type[i] > atom->ntypes)
      error->one(FLERR,
                 "Pair style dlsm: atom {} has type {}, not in 1..{} (a corrupted restart "
                 "file?)",
                 atom->tag[i], atom->type[i], atom->ntypes);
  if (!bonds->created) build_bonds();
  partners.invalidate();
  update_cache();    // (the partners' local indices, for the surface codes)
  derive_constants();
  // a model without the strain pass (shear off now) never turns JUST_BROKEN into BROKEN
  if (!strain_needed) bonds->settle_just_broken();

  // the stable time step of the actual lattice, measured again only when what it depends on
  // changed since (a new pair_coeff, pair_style, mass, atom types or masses set between runs)
  const std::uint64_t signature = DLSMTimestep::signature(lmp, par, strain_needed, exclude_bit);
  if (dtcrit_measured <= 0.0 || signature != dtcrit_signature) {
    dtcrit_measured = measure_critical_timestep();
    dtcrit_signature = signature;
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "pair dlsm: critical time step {:.6g} (highest lattice frequency, power "
                     "iteration; the Gershgorin bounds above are {:.3g} of it)\n",
                     dtcrit_measured, dtcrit_bound / dtcrit_measured);
  }
  if (update->dt > dtcrit_measured)
    error->all(
        FLERR,
        "Pair style dlsm: timestep {} is above the critical time step {:.6g} of the springs; "
        "reduce it (timestep command)",
        update->dt, dtcrit_measured);
}

/* ----------------------------------------------------------------------
   local indices of the partners of owned atoms, after each reneighboring
   (atoms migrate and are sorted only then)
------------------------------------------------------------------------- */

void PairDLSM::grow_work()
{
  strains.grow(par.shear == DLSM::SHEAR_CONSERVATIVE);
  // the partner indices and fit entries are only needed for owned atoms, and are rebuilt
  // whenever the owned atoms change (update_cache)
  if (partners.grow(bonds)) strains.grow_fits(partners.capacity());
}

void PairDLSM::update_cache()
{
  grow_work();
  if (partners.current(bonds)) return;
  const bigint nmissing = cache_atoms();
  bigint nmissing_all = 0;
  MPI_Allreduce(&nmissing, &nmissing_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nmissing_all) partners.missing_partner_error(bonds);
  partners.built(bonds);
  // atoms were reordered, or bonds cut by a command: the kept fits are stale
  strains.forget_fits();
  const int nlocal = atom->nlocal;

  // the released energy and the bond entries of the atoms this rank owns now: every bond has
  // an entry at each end, so half the entries count the bonds on any number of ranks and
  // whichever periodic images the ends see of each other
  ereleased = 0.0;
  nentries = nnotintact = 0;
  for (int i = 0; i < nlocal; i++) {
    ereleased += bonds->erel[i];
    nentries += bonds->npartner[i];
    for (int m = 0; m < bonds->npartner[i]; m++)
      if (bonds->state[i][m] != FixDLSMBonds::INTACT) nnotintact++;
  }
}

bigint PairDLSM::cache_atoms()
{
  return partners.build_range(bonds, 0, atom->nlocal);
}
/* ---------------------------------------------------------------------- */

void PairDLSM::compute(int eflag, int vflag)
{
  begin_compute(eflag, vflag);
  BondTally tally;
  if (!recorders.empty()) {
    events.clear();
    tally.events = &events;
  }
  force_range(0, atom->nlocal, atom->f[0], tally, nullptr, nullptr);
  finish_force_pass(tally);
  if (!recorders.empty()) record_breaks(events);
}

// what a force computation does before the force pass: the tallies' set-up, the partner
// indices after reneighboring, and with shear springs the strain pass and the ghosts' strains
void PairDLSM::begin_compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  update_cache();
  if (strain_needed) {
    compute_strain();
    comm->forward_comm(this);
    ghost_strain_pass = strains.passes();
    if (par.shear == DLSM::SHEAR_CONSERVATIVE) {
      strains.gradients(break_active && !measuring_dt);
      comm_what = COMM_QMAT;
      comm->forward_comm(this);
      comm_what = COMM_STRAIN;
    }
  }
}

/* ----------------------------------------------------------------------
   pass 1: the least-squares strain of each owned atom from its intact bonds (DLSMStrainPass)
------------------------------------------------------------------------- */

void PairDLSM::compute_strain()
{
  strains.run(strains.next_mode(strain_break_first()));
}

// over-stretched bonds are dropped from the fits of set-up passes (DLSMStrainPass::Mode), not
// under the small displacements of the time-step measurement
bool PairDLSM::strain_break_first() const
{
  return normal_break_active && !measuring_dt;
}

const double *PairDLSM::strain_of_owned()
{
  if (!bonds || !bonds->created)
    error->all(FLERR, "Pair dlsm strain requested before the first run");
  update_cache();
  if (!strains.current()) compute_strain();
  return strains.strain;
}

// calls fn(std::integral_constant<int, v>()) for a run-time v in [0, N): one compiled variant
// of a kernel per value
template <int N> struct CompiledFor {
  template <typename Fn> static void call(int v, Fn &&fn)
  {
    if (v == N - 1)
      fn(std::integral_constant<int, N - 1>());
    else
      CompiledFor<N - 1>::call(v, fn);
  }
};
template <> struct CompiledFor<1> {
  template <typename Fn> static void call(int, Fn &&fn) { fn(std::integral_constant<int, 0>()); }
};

// the force pass over the owned atoms [from, to), adding to f (3 per atom); with log, the
// state changes of owned partners of bonds that break are appended to it instead of made
// (apply_partner_break); thr: the thread's tallies (/omp), or none. Each combination of the
// flags is compiled apart (chosen here, once per call), so that a model pays only for what it
// uses: energy and virial tallies; the shear spring (0 none, 1 the paper's, 2 conservative);
// breaking; the storage (0 per-bond vectors, 1 the direction table, 2 the table with the
// surface correction's factors, 3 the table in a model of one atom type, whose bonds all have
// the law read once per call instead of once per bond)
void PairDLSM::force_range(int from, int to, double *f, BondTally &tally,
                           std::vector<PartnerBreak> *log, ThrData *thr)
{
  const int shear = !strain_needed ? 0 : par.shear == DLSM::SHEAR_CONSERVATIVE ? 2 : 1;
  // bonds break in set-up force computations too (a bond stretched beyond its ultimate value
  // between runs acts as broken from the first force on), but never under the small
  // displacements of the time-step measurement
  const int brk = break_active && !measuring_dt;
  const int storage = !bonds->compact       ? 0
      : par.surface == DLSM::SURFACE_MIRROR ? 2
      : atom->ntypes == 1                   ? 3
                                            : 1;
  CompiledFor<2>::call(evflag ? 1 : 0, [&](auto ev) {
    CompiledFor<3>::call(shear, [&](auto sh) {
      CompiledFor<2>::call(brk, [&](auto bk) {
        CompiledFor<4>::call(storage, [&](auto st) {
          constexpr int EV = decltype(ev)::value, SH = decltype(sh)::value;
          constexpr int BK = decltype(bk)::value, ST = decltype(st)::value;
          if (DLSM_HAVE_AVX2_PATH && strains.kernel == DLSM::KERNEL_AVX2)
            eval_avx2<EV, SH, BK, ST>(from, to, f, tally, log, thr);
          else
            eval<EV, SH, BK, ST>(from, to, f, tally, log, thr);
        });
      });
    });
  });
}

/* bond m of owned atom i (partner j, owned here: jowned) breaks into state, releasing the energy
   e: half of it is booked on each end (the other half of a bond to a ghost on the other rank),
   and the fits of both ends are stale. The changes at an owned partner are made now, or
   appended to log (a thread's partner may be in another thread's range). Returns the energy
   released on this rank.                                                                   */

double PairDLSM::break_bond(int i, int m, int j, bool jowned, int state, double e,
                            std::vector<PartnerBreak> *log)
{
  bonds->break_entry(i, m, state, 0.5 * e);
  strains.mark_stale(i);
  if (jowned) {
    const PartnerBreak b = {j, atom->tag[i], static_cast<signed char>(state), 0.5 * e};
    if (log)
      log->push_back(b);
    else
      apply_partner_break(b);
  }
  const int share = jowned ? 2 : 1;    // halves of this bond owned here
  return 0.5 * share * e;
}

// the other end of a bond that broke: its entry, its fit and its share of the released energy
void PairDLSM::apply_partner_break(const PartnerBreak &b)
{
  if (bonds->break_partner_entry(b.j, b.itag, b.state, b.erel)) nnotintact++;
  strains.mark_stale(b.j);
}

void PairDLSM::finish_force_pass(const BondTally &tally)
{
  ereleased += tally.ereleased;
  nnotintact += tally.nbreak;
  pvector[0] = 0.5 * (nentries - nnotintact);
  pvector[1] = 0.5 * nnotintact;
  pvector[2] = strains.nsingular();
  pvector[3] = ereleased;
  pvector[4] = comm->me == 0 ? dtcrit_measured : 0.0;
  // the largest over the ranks, on the energy steps that compute pair reads (rank 0's again)
  if (eflag_global) {
    double lr = tally.load_ratio;
    MPI_Allreduce(&tally.load_ratio, &lr, 1, MPI_DOUBLE, MPI_MAX, world);
    pvector[5] = comm->me == 0 ? lr : 0.0;
  }
}

/* ----------------------------------------------------------------------
   pass 2: spring forces. A bond between two owned atoms is computed once
   (from the lower tag) and acts on both; a bond to a ghost acts on the
   owned atom only and is computed on both ranks, so no reverse
   communication is needed. Broken pairs keep a compression-only contact.
------------------------------------------------------------------------- */

// shear conservative: whether bond m of owned atom i (state s) is in the fits of this
// computation, those of the strain pass: intact, less those a set-up pass left out as
// over-stretched (drop_overstretched), plus the JUST_BROKEN ones a set-up pass keeps (inline:
// a call per bond would spill the kernel's registers)
inline bool PairDLSM::in_strain_fit(int i, int m, int s, double r, double l0, double Un,
                                    bool drop_overstretched) const
{
  if (s == FixDLSMBonds::INTACT)
    return !(drop_overstretched && DLSM::normal_fails(r, l0, bonds->strength_of(i, m) * Un));
  return update->setupflag && s == FixDLSMBonds::JUST_BROKEN;
}

// (the body of both paths: see eval_avx2)
template <int EVFLAG, int SHEAR, int BREAK, int COMPACT>
DLSM_ALWAYS_INLINE void PairDLSM::eval(int from, int to, double *_noalias const f, BondTally &tally,
                                       std::vector<PartnerBreak> *log, ThrData *thr)
{
  // per-atom rows of LAMMPS's arrays are contiguous: flat views, one load less per partner
  const double *_noalias const x = atom->x[0];
  const double *_noalias const eps = strains.strain;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const double *tab = bonds->dirtab.data();
  constexpr bool mirror = COMPACT == 2;     // (the surface correction: see force_range)
  constexpr bool one_law = COMPACT == 3;    // (one atom type: see force_range)
  // its law (read here each call: fix adapt may change it between steps; unread otherwise)
  const DLSM::BondLaw law1 = one_law ? par.law_rows(1).law<SHEAR != 0, false>(1, 0)
                                     : DLSM::BondLaw{};
  constexpr auto shear = static_cast<DLSM::Shear>(SHEAR);
  // shear conservative: the fit term (Q_i + Q_j) dX of every bond in the fits of this
  // computation (those of the strain pass: in_strain_fit)
  const double *_noalias const q = (SHEAR == 2) ? strains.qmat : nullptr;
  const bool fit_drops_overstretched = strain_break_first() && update->setupflag;
  bigint nbreak = 0;    // entries of the atoms [from, to) that broke
  double erel = 0.0;
  double lratio = 0.0;    // energy steps: the largest load ratio of the bonds left intact
  // energy steps that need only the total energy: this rank's share summed here (a bond to
  // a ghost counts half, as ev_tally_xyz with newton_pair 0 counts it), not a call per bond
  const bool esum_only = EVFLAG && energy_sum_only();
  double esum = 0.0;

  for (int i = from; i < to; i++) {
    const DLSM::LawRows rows = par.law_rows(type[i]);
    const double xi0 = x[3 * i], xi1 = x[3 * i + 1], xi2 = x[3 * i + 2];
    const double *epsi = SHEAR ? &eps[NSTRAIN * i] : nullptr;
    const double *refi = COMPACT ? nullptr : bonds->ref[i];
    const unsigned char *diri = COMPACT ? bonds->dir[i] : nullptr;
    const unsigned char *surfi = mirror ? bonds->surf[i] : nullptr;
    const int *jl = partners.row(i);
    const signed char *st = bonds->state[i];
    // the entries after mend are all computed from the other end
    const int mend = partners.end(i, bonds->npartner[i]);
    double fi[3] = {0.0, 0.0, 0.0};

    for (int m = 0; m < mend; m++) {
      const int j = jl[m];
      if (j < 0) continue;    // computed from the other end (SKIP_BIT), or a broken partner away
      const bool jowned = j < nlocal;
      // (through a pointer: one address per partner, not one per component)
      const double *xj = &x[3 * j];
      const DLSM::BondVector v = DLSM::bond_vector(xj[0] - xi0, xj[1] - xi1, xj[2] - xi2);
      const double r = v.r;
      // the table holds each entry's length; full vectors give it by a square root
      const double *dX = COMPACT ? &tab[4 * diri[m]] : &refi[3 * m];
      const double l0 = COMPACT ? dX[3] : std::sqrt(dX[0] * dX[0] + dX[1] * dX[1] + dX[2] * dX[2]);
      // its failure test scales Un and Us by the bond's strength factor
      const DLSM::BondLaw law =
          one_law ? law1 : rows.law<SHEAR != 0, mirror>(type[j], mirror ? surfi[m] : 0);
      const double un = DLSM::normal_deformation(r, l0);
      const double *epsj = SHEAR ? &eps[NSTRAIN * j] : nullptr;
      bool intact = st[m] == FixDLSMBonds::INTACT;
      const bool in_fit =
          SHEAR == 2 && in_strain_fit(i, m, st[m], r, l0, law.Un, fit_drops_overstretched);
      // shear spring: Tu = (eps_i + eps_j) dx and Tnu = dx.Tu, r and r^2 times the T and Tn
      // that give us (DLSM::shear_from_traction)
      double Tu[3] = {0.0, 0.0, 0.0}, Tnu = 0.0;
      if (SHEAR && intact) Tnu = DLSM::bond_traction(epsi, epsj, v.dx, Tu);
      // |us|^2, only where a failure check or the energy needs it
      auto shear2 = [&]() {
        double n[3], T[3];
        const double Tn = DLSM::traction_of_unit(v, Tu, Tnu, n, T);
        return DLSM::shear2_from_traction(T, Tn, n, l0);
      };
      if (BREAK && intact) {
        const double us2 = SHEAR ? shear2() : 0.0;
        const double lambda = bonds->strength_of(i, m);
        if (law.fails(un, us2, lambda)) {
          intact = false;
          const double e = law.released_energy(un, us2);
          // with shear springs the strain fit of this step counted the bond (JUST_BROKEN);
          // without, no force depends on a fit
          erel += break_bond(i, m, j, jowned,
                             SHEAR ? FixDLSMBonds::JUST_BROKEN : FixDLSMBonds::BROKEN, e, log);
          nbreak++;
          // (fails() tests the normal criterion first)
          if (tally.events && tag[i] < tag[j])
            tally.events->push_back({i, j, un > lambda * law.Un, un, std::sqrt(us2), e});
        } else if (EVFLAG)
          lratio = std::max(lratio, law.load_ratio(un, us2, lambda));
      }
      double F[3];
      law.force<shear>(intact, un, v, l0, epsi, epsj, Tu, Tnu, F);
      double energy = 0.0;
      if (EVFLAG && eflag_either) energy = law.energy(intact, un, SHEAR && intact ? shear2() : 0.0);
      if (SHEAR == 2 && in_fit) DLSM::add_fit_force(&q[NMAT3 * i], &q[NMAT3 * j], dX, F);
      for (int k = 0; k < 3; k++) fi[k] += F[k];
      if (jowned) {
        double *fj = &f[3 * j];
        for (int k = 0; k < 3; k++) fj[k] -= F[k];
      }
      if (EVFLAG) {
        if (esum_only)
          esum += jowned ? energy : 0.5 * energy;
        else
          tally_bond(i, j, nlocal, energy, F, v.dx, thr);
      }
    }
    // stop at the first non-finite force instead of propagating it (one test per atom)
    if (!std::isfinite(fi[0] + fi[1] + fi[2])) non_finite_force_error(i);
    for (int k = 0; k < 3; k++) f[3 * i + k] += fi[k];
  }

  if (esum_only) tally_energy_sum(esum, thr);
  tally.nbreak += nbreak;
  tally.ereleased += erel;
  tally.load_ratio = std::max(tally.load_ratio, lratio);
}

// the force pass's AVX2 path: eval's body compiled for AVX2 with FMA (dlsm_kernel.h)
template <int EVFLAG, int SHEAR, int BREAK, int COMPACT>
DLSM_TARGET_AVX2 void PairDLSM::eval_avx2(int from, int to, double *_noalias const f,
                                          BondTally &tally, std::vector<PartnerBreak> *log,
                                          ThrData *thr)
{
  eval<EVFLAG, SHEAR, BREAK, COMPACT>(from, to, f, tally, log, thr);
}

// the energy and virial of one bond (dx = x_j - x_i): a thread's tallies (/omp), or this
// class's
void PairDLSM::tally_bond(int i, int j, int nlocal, double energy, const double *F,
                          const double *dx, ThrData *thr)
{
  const double del[3] = {-dx[0], -dx[1], -dx[2]};
  if (thr)
    tally_bond_thr(i, j, nlocal, energy, F, del, thr);
  else
    ev_tally_xyz(i, j, nlocal, 0, energy, 0.0, F[0], F[1], F[2], del[0], del[1], del[2]);
}

// (energy_sum_only steps) the sum of a range's bonds' energies: a thread's tally, or this
// class's
void PairDLSM::tally_energy_sum(double energy, ThrData *thr)
{
  if (thr)
    tally_energy_sum_thr(energy, thr);
  else
    eng_vdwl += energy;
}

void PairDLSM::non_finite_force_error(int i)
{
  error->one(FLERR,
             "Pair style dlsm: non-finite force on atom {} at step {} (coincident particles, "
             "or an unstable run: check the time step and loading)",
             atom->tag[i], update->ntimestep);
}

/* ---------------------------------------------------------------------- */

int PairDLSM::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  if (comm_what == COMM_DIRMASK) {    // 32 bits per value: exact in a double
    for (int ii = 0; ii < n; ii++)
      for (int k = 0; k < DIRWORDS; k++) buf[m++] = dirmask[DIRWORDS * list[ii] + k];
    return m;
  }
  if (comm_what == COMM_QMAT) {
    for (int ii = 0; ii < n; ii++)
      for (int k = 0; k < NMAT3; k++) buf[m++] = strains.qmat[NMAT3 * list[ii] + k];
    return m;
  }
  for (int ii = 0; ii < n; ii++) {
    const double *s = &strains.strain[NSTRAIN * list[ii]];
    for (int k = 0; k < NSTRAIN; k++) buf[m++] = s[k];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void PairDLSM::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_what == COMM_DIRMASK) {
    for (int i = first; i < first + n; i++)
      for (int k = 0; k < DIRWORDS; k++)
        dirmask[DIRWORDS * i + k] = static_cast<std::uint32_t>(buf[m++]);
    return;
  }
  if (comm_what == COMM_QMAT) {
    for (int i = first; i < first + n; i++)
      for (int k = 0; k < NMAT3; k++) strains.qmat[NMAT3 * i + k] = buf[m++];
    return;
  }
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < NSTRAIN; k++) strains.strain[NSTRAIN * i + k] = buf[m++];
}

/* ----------------------------------------------------------------------
   restart: the settings and the coefficients (DLSMParams), with their checksum
------------------------------------------------------------------------- */

void PairDLSM::write_restart_settings(FILE *fp)
{
  std::uint64_t h = DLSM::FNV_OFFSET;
  par.write_restart_settings(fp, h);
}

void PairDLSM::read_restart_settings(FILE *fp)
{
  std::uint64_t h = DLSM::FNV_OFFSET;
  par.read_restart_settings(fp, h);
}

void PairDLSM::write_restart(FILE *fp)
{
  std::uint64_t h = DLSM::FNV_OFFSET;
  par.write_restart_settings(fp, h);
  par.write_restart_coeffs(fp, setflag, h);
}

void PairDLSM::read_restart(FILE *fp)
{
  std::uint64_t h = DLSM::FNV_OFFSET;
  par.read_restart_settings(fp, h);
  allocate();
  par.read_restart_coeffs(fp, setflag, h);
}

std::string PairDLSM::restart_file_of(LAMMPS *lmp)
{
  auto pair = dynamic_cast<PairDLSM *>(lmp->force->pair_match("^dlsm", 0));
  if (pair && !pair->restart_file().empty()) return pair->restart_file();
  return "(read_restart)";
}

/* ---------------------------------------------------------------------- */

void *PairDLSM::extract(const char *name, int &dim)
{
  dim = 2;
  if (strcmp(name, "kn") == 0) return (void *) par.kn;
  if (strcmp(name, "ks") == 0) return (void *) par.ks;
  if (strcmp(name, "E") == 0) return (void *) par.E;
  if (strcmp(name, "nu") == 0) return (void *) par.nu;
  dim = 0;
  if (strcmp(name, "alpha") == 0) return (void *) &alpha;
  if (strcmp(name, "rbond") == 0) return (void *) &par.rbond;
  if (strcmp(name, "dtcrit") == 0) return (void *) &dtcrit_measured;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double PairDLSM::memory_usage()
{
  double bytes = partners.memory_usage() + strains.memory_usage();
  return bytes;
}
