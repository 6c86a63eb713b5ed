/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   fix dlsm/broken: a record of the bonds of pair_style dlsm that break by
   its failure law, one row per bond as it breaks (IDs, step, time,
   midpoint, mode, energy released, deformations), published every N
   steps as a local array for dump local: the rows of the bonds broken
   since the last publication.
------------------------------------------------------------------------- */

#include "fix_dlsm_broken.h"

#include "atom.h"
#include "dlsm_keywords.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr int DELTA = 1024;    // rows added at a time
// the value keywords, in the order of FixDLSMBroken::Value
static const char *const KEYWORDS[] = {"batom1", "batom2", "step", "time", "x", "y",
                                       "z",      "mode",   "erel", "un",   "us"};
static_assert(sizeof(KEYWORDS) / sizeof(KEYWORDS[0]) == FixDLSMBroken::NVALUE_KINDS,
              "one keyword per value");

/* ---------------------------------------------------------------------- */

FixDLSMBroken::FixDLSMBroken(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), published_step(-1), nmax(0), vlocal(nullptr), alocal(nullptr)
{
  const std::string allowed = DLSM::keyword_list(KEYWORDS);
  if (narg < 5)
    error->all(
        FLERR,
        "Illegal fix dlsm/broken command: expected fix ID group dlsm/broken N value ... ({})",
        allowed);
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery <= 0) error->all(FLERR, "Fix dlsm/broken: N must be > 0, got {}", arg[3]);
  for (int iarg = 4; iarg < narg; iarg++) {
    const int v = DLSM::keyword_index(KEYWORDS, arg[iarg]);
    if (v < 0)
      error->all(FLERR, "Fix dlsm/broken: unknown value {} (allowed: {})", arg[iarg], allowed);
    values.push_back(v);
  }
  local_flag = 1;
  local_freq = nevery;
  size_local_cols = values.size() == 1 ? 0 : (int) values.size();
  size_local_rows = 0;
}

/* ---------------------------------------------------------------------- */

FixDLSMBroken::~FixDLSMBroken()
{
  memory->destroy(vlocal);
  memory->destroy(alocal);
}

/* ---------------------------------------------------------------------- */

int FixDLSMBroken::setmask()
{
  return END_OF_STEP | MIN_POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixDLSMBroken::init()
{
  // pair_style dlsm finds this fix in its init_style (it records the breaks)
  if (!force->pair_match("^dlsm", 0)) error->all(FLERR, "Fix dlsm/broken requires pair_style dlsm");
}

/* the set-up force computation's breaks are published at once where its step is one of the
   fix's and nothing was published at it yet (a run continued at a step of the last one keeps
   them for the next publication)                                                         */

void FixDLSMBroken::setup(int)
{
  if (update->ntimestep % nevery == 0 && published_step != update->ntimestep) publish();
}

void FixDLSMBroken::end_of_step()
{
  publish();
}

void FixDLSMBroken::min_post_force(int)
{
  if (update->ntimestep % nevery == 0 && published_step != update->ntimestep) publish();
}

/* ---------------------------------------------------------------------- */

void FixDLSMBroken::add(const std::vector<PairDLSM::BreakEvent> &events)
{
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  double **x = atom->x;
  const double time = update->atime + (update->ntimestep - update->atimestep) * update->dt;
  for (const auto &e : events) {
    if (!(mask[e.i] & groupbit) || !(mask[e.j] & groupbit)) continue;
    for (int v : values) {
      double d = 0.0;
      switch (v) {
        case BATOM1:
          d = tag[e.i];
          break;    // (the lower ID: PairDLSM records from that end)
        case BATOM2:
          d = tag[e.j];
          break;
        case STEP:
          d = update->ntimestep;
          break;
        case TIME:
          d = time;
          break;
        case X:
        case Y:
        case Z:
          d = 0.5 * (x[e.i][v - X] + x[e.j][v - X]);
          break;    // (j: the closest image)
        case MODE:
          d = e.normal ? NORMAL : SHEAR;
          break;
        case EREL:
          d = e.erel;
          break;
        case UN:
          d = e.un;
          break;
        case US:
          d = e.us;
          break;
      }
      pending.push_back(d);
    }
  }
}

// the rows recorded since the last publication become the local array, and recording starts anew
void FixDLSMBroken::publish()
{
  const int nvalues = values.size();
  const int n = pending.size() / nvalues;
  if (n > nmax) {
    while (nmax < n) nmax += DELTA;
    if (nvalues == 1) {
      memory->destroy(vlocal);
      memory->create(vlocal, nmax, "dlsm/broken:vector_local");
      vector_local = vlocal;
    } else {
      memory->destroy(alocal);
      memory->create(alocal, nmax, nvalues, "dlsm/broken:array_local");
      array_local = alocal;
    }
  }
  for (int r = 0; r < n; r++)
    for (int c = 0; c < nvalues; c++) {
      const double d = pending[(size_t) r * nvalues + c];
      if (nvalues == 1)
        vlocal[r] = d;
      else
        alocal[r][c] = d;
    }
  size_local_rows = n;
  pending.clear();
  published_step = update->ntimestep;
}

/* ---------------------------------------------------------------------- */

double FixDLSMBroken::memory_usage()
{
  return ((double) nmax * values.size() + pending.capacity()) * sizeof(double);
}
