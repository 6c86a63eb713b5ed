/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   compute dlsm/bond/local: one row per bond of pair_style dlsm (each bond
   once, from its end with the lower atom ID), for dump local and OVITO:
   the atom IDs, the state, the geometry, the deformations, the strength
   and the energy of the bond, by the law the force pass uses
   (PairDLSM::report_bond).
------------------------------------------------------------------------- */

#include "compute_dlsm_bond_local.h"

#include "atom.h"
#include "dlsm_keywords.h"
#include "error.h"
#include "fix_dlsm_bonds.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair_dlsm.h"
#include "update.h"

#include <cstring>
#include <string>

using namespace LAMMPS_NS;

static constexpr int DELTA = 10000;    // rows added at a time
// the value keywords, in the order of ComputeDLSMBondLocal::Value
static const char *const KEYWORDS[] = {"batom1", "batom2", "state", "dist",     "dx",    "dy",
                                       "dz",     "dx0",    "dy0",   "dz0",      "l0",    "un",
                                       "us",     "unmax",  "usmax", "strength", "engpot"};
static_assert(sizeof(KEYWORDS) / sizeof(KEYWORDS[0]) == ComputeDLSMBondLocal::NVALUE_KINDS,
              "one keyword per value");

/* ---------------------------------------------------------------------- */

ComputeDLSMBondLocal::ComputeDLSMBondLocal(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), which(ALL), nmax(0), vlocal(nullptr), alocal(nullptr), pair(nullptr),
    bonds(nullptr)
{
  int iarg = 3;
  for (; iarg < narg; iarg++) {
    if (strcmp(arg[iarg], "bonds") == 0) break;
    const int v = DLSM::keyword_index(KEYWORDS, arg[iarg]);
    if (v < 0)
      error->all(FLERR, "Compute dlsm/bond/local: unknown value {} (allowed: {}; keyword: bonds)",
                 arg[iarg], DLSM::keyword_list(KEYWORDS));
    values.push_back(v);
  }
  if (values.empty())
    error->all(FLERR, "Illegal compute dlsm/bond/local command: expected at least one value ({})",
               DLSM::keyword_list(KEYWORDS));
  while (iarg < narg) {
    if (strcmp(arg[iarg], "bonds") != 0)
      error->all(FLERR, "Compute dlsm/bond/local: unknown keyword {} (allowed: bonds)", arg[iarg]);
    if (iarg + 1 >= narg)
      error->all(FLERR,
                 "Compute dlsm/bond/local: keyword bonds needs a value (all, intact, broken)");
    const char *w = arg[iarg + 1];
    if (strcmp(w, "all") == 0)
      which = ALL;
    else if (strcmp(w, "intact") == 0)
      which = INTACT;
    else if (strcmp(w, "broken") == 0)
      which = BROKEN;
    else
      error->all(FLERR,
                 "Compute dlsm/bond/local: unknown bonds value {} (allowed: all, intact, broken)",
                 w);
    iarg += 2;
  }

  local_flag = 1;
  size_local_cols = values.size() == 1 ? 0 : (int) values.size();
  size_local_rows = 0;
}

/* ---------------------------------------------------------------------- */

ComputeDLSMBondLocal::~ComputeDLSMBondLocal()
{
  memory->destroy(vlocal);
  memory->destroy(alocal);
}

/* ---------------------------------------------------------------------- */

void ComputeDLSMBondLocal::init()
{
  pair = dynamic_cast<PairDLSM *>(force->pair_match("^dlsm", 0));
  bonds = dynamic_cast<FixDLSMBonds *>(modify->get_fix_by_id(FixDLSMBonds::ID));
  if (!pair || !bonds) error->all(FLERR, "Compute dlsm/bond/local requires pair_style dlsm");
}

/* ---------------------------------------------------------------------- */

void ComputeDLSMBondLocal::compute_local()
{
  invoked_local = update->ntimestep;
  pair->prepare_reports();    // collective
  const int n = count_or_fill(false);
  if (n > nmax) reallocate(n);
  size_local_rows = n;
  count_or_fill(true);
}

/* the bonds listed: of owned atom i, those to a partner of higher ID, both atoms in the group
   (where a broken bond's partner is farther than rbond, the listing atom alone decides), in
   the state asked for; with fill, their rows                                               */

int ComputeDLSMBondLocal::count_or_fill(bool fill)
{
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  const bool one = values.size() == 1;
  int row = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int m = 0; m < bonds->npartner[i]; m++) {
      const tagint jtag = bonds->partner[i][m];
      if (jtag < tag[i]) continue;    // listed from the partner's end
      const bool intact = bonds->state[i][m] == FixDLSMBonds::INTACT;
      if ((which == INTACT && !intact) || (which == BROKEN && intact)) continue;
      const PairDLSM::BondReport b = pair->report_bond(i, m);
      if (b.j >= 0 && !(mask[b.j] & groupbit)) continue;
      if (fill) fill_row(one ? &vlocal[row] : alocal[row], i, m, b);
      row++;
    }
  }
  return row;
}

// the columns of the row of bond m of owned atom i (report b)
void ComputeDLSMBondLocal::fill_row(double *out, int i, int m, const PairDLSM::BondReport &b)
{
  const double *ref = bonds->refvec(i, m);    // partner minus atom, as dx
  for (size_t c = 0; c < values.size(); c++) {
    double v = 0.0;
    switch (values[c]) {
      case BATOM1:
        v = atom->tag[i];
        break;
      case BATOM2:
        v = bonds->partner[i][m];
        break;
      case STATE:
        v = b.intact ? 0.0 : 1.0;
        break;
      case DIST:
        v = b.r;
        break;
      case DX:
        v = b.dx[0];
        break;
      case DY:
        v = b.dx[1];
        break;
      case DZ:
        v = b.dx[2];
        break;
      case DX0:
        v = ref[0];
        break;
      case DY0:
        v = ref[1];
        break;
      case DZ0:
        v = ref[2];
        break;
      case L0:
        v = b.l0;
        break;
      case UN:
        v = b.un;
        break;
      case US:
        v = b.us;
        break;
      case UNMAX:
        v = b.unmax;
        break;
      case USMAX:
        v = b.usmax;
        break;
      case STRENGTH:
        v = b.strength;
        break;
      case ENGPOT:
        v = b.energy;
        break;
    }
    out[c] = v;
  }
}

/* ---------------------------------------------------------------------- */

void ComputeDLSMBondLocal::reallocate(int n)
{
  while (nmax < n) nmax += DELTA;
  if (values.size() == 1) {
    memory->destroy(vlocal);
    memory->create(vlocal, nmax, "dlsm/bond/local:vector_local");
    vector_local = vlocal;
  } else {
    memory->destroy(alocal);
    memory->create(alocal, nmax, (int) values.size(), "dlsm/bond/local:array_local");
    array_local = alocal;
  }
}

/* ---------------------------------------------------------------------- */

double ComputeDLSMBondLocal::memory_usage()
{
  return (double) nmax * values.size() * sizeof(double);
}
