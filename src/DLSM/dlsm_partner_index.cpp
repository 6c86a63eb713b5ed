/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

#include "dlsm_partner_index.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_dlsm_bonds.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;

static constexpr double OWNED_HEADROOM = 0.02;    // spare rows, for atoms migrating in

/* ---------------------------------------------------------------------- */

DLSMPartnerIndex::DLSMPartnerIndex(LAMMPS *lmp) :
    Pointers(lmp), index(nullptr), nend(nullptr), nrows(0), stride(0), ncalls(-1), version(-1)
{
}

DLSMPartnerIndex::~DLSMPartnerIndex()
{
  memory->sfree(index);
  memory->destroy(nend);
}

/* ---------------------------------------------------------------------- */

bool DLSMPartnerIndex::grow(const FixDLSMBonds *bonds)
{
  if (atom->nlocal <= nrows && bonds->maxpartner == stride) return false;
  nrows = atom->nlocal + static_cast<int>(OWNED_HEADROOM * atom->nlocal);
  stride = bonds->maxpartner;
  memory->sfree(index);
  memory->destroy(nend);
  memory->create(nend, nrows, "dlsm:nend");
  index = (int *) memory->smalloc(sizeof(int) * (bigint) nrows * stride, "dlsm:partner_index");
  ncalls = -1;
  return true;
}

bool DLSMPartnerIndex::current(const FixDLSMBonds *bonds) const
{
  return ncalls == neighbor->ncalls && version == bonds->version;
}

void DLSMPartnerIndex::built(const FixDLSMBonds *bonds)
{
  ncalls = neighbor->ncalls;
  version = bonds->version;
}

/* ---------------------------------------------------------------------- */

bigint DLSMPartnerIndex::build_range(const FixDLSMBonds *bonds, int from, int to)
{
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  const double *x = atom->x[0];
  const double cutsq_neigh = neighbor->cutneighmax * neighbor->cutneighmax;
  bigint nmissing = 0;
  for (int i = from; i < to; i++) {
    if (bonds->npartner[i] > 0 && bonds->selftag[i] != tag[i])
      error->one(FLERR,
                 "Pair style dlsm: atom IDs changed after the bonds were made (atom {} is now {}): "
                 "use delete_atoms ... compress no, and no reset_atoms id, once fix {} has bonds",
                 bonds->selftag[i], tag[i], FixDLSMBonds::ID);
    int *ji = row_to_build(i);
    nend[i] = 0;
    for (int m = 0; m < bonds->npartner[i]; m++) {
      int j = atom->map(bonds->partner[i][m]);
      if (j >= 0) j = domain->closest_image(i, j);
      if (j < 0) j = ABSENT;
      const bool intact = bonds->state[i][m] == FixDLSMBonds::INTACT;
      if (j == ABSENT && intact) nmissing++;
      // two owned ends must see each other (one computes the bond for both): they may not
      // where the nearest image is beyond the ghost cutoff and so only one end has it
      if (intact && j >= 0 && j < nlocal) {
        const double dx = x[3 * j] - x[3 * i], dy = x[3 * j + 1] - x[3 * i + 1],
                     dz = x[3 * j + 2] - x[3 * i + 2];
        if (dx * dx + dy * dy + dz * dz >= cutsq_neigh && domain->closest_image(j, i) != i)
          error->one(FLERR,
                     "Pair style dlsm: intact bond of atoms {} and {} is longer than the ghost "
                     "cutoff across a periodic boundary (its ends see different images)",
                     tag[i], tag[j]);
      }
      // a bond of two owned atoms is computed once, from the lower tag: the other end's
      // entry is marked, so the force pass skips it without looking at tags
      if (j >= 0 && j < nlocal && tag[j] < tag[i]) j |= SKIP_BIT;
      ji[m] = j;
      if (j >= 0 || j == ABSENT) nend[i] = MIN(m + 1, NEND_ALL);
    }
  }
  return nmissing;
}

/* ---------------------------------------------------------------------- */

void DLSMPartnerIndex::missing_partner_error(const FixDLSMBonds *bonds)
{
  tagint mine[2] = {MAXTAGINT, MAXTAGINT}, first[2];
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < bonds->npartner[i]; m++)
      if (row(i)[m] == ABSENT && bonds->state[i][m] == FixDLSMBonds::INTACT &&
          atom->tag[i] < mine[0]) {
        mine[0] = atom->tag[i];
        mine[1] = bonds->partner[i][m];
      }
  MPI_Allreduce(&mine[0], &first[0], 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (mine[0] != first[0]) mine[1] = MAXTAGINT;
  MPI_Allreduce(&mine[1], &first[1], 1, MPI_LMP_TAGINT, MPI_MIN, world);
  bigint nlocal = atom->nlocal, nall = 0;
  MPI_Allreduce(&nlocal, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nall < atom->natoms)
    error->all(FLERR,
               "Pair style dlsm: intact bond partner {} of atom {} is lost: {} of {} atoms are "
               "gone (through a non-periodic 'f' boundary?); use boundary s or m, or a larger box",
               first[1], first[0], atom->natoms - nall, atom->natoms);
  // the partner exists (owned by some rank): the bond is longer than the ghost cutoff
  const int jown = atom->map(first[1]);
  int mine_exists = (jown >= 0 && jown < atom->nlocal) ? 1 : 0, exists = 0;
  MPI_Allreduce(&mine_exists, &exists, 1, MPI_INT, MPI_MAX, world);
  if (!exists)
    error->all(FLERR,
               "Pair style dlsm: intact bond partner {} of atom {} does not exist any more "
               "(deleted by delete_atoms?); fix {} keeps the bonds of every atom",
               first[1], first[0], FixDLSMBonds::ID);
  // under minimize the likely cause is a line-search step longer than the bonds
  if (update->whichflag == 2)
    error->all(FLERR,
               "Pair style dlsm: intact bond of atoms {} and {} is longer than the ghost cutoff "
               "{} during minimize: the minimizer moved atoms farther than a bond in one step; "
               "limit its steps with min_modify dmax, a fraction of the particle size "
               "(LAMMPS's default 0.1 distance units is 0.1 m in units si)",
               first[0], first[1], neighbor->cutneighmax);
  error->all(FLERR,
             "Pair style dlsm: intact bond of atoms {} and {} is longer than the ghost cutoff "
             "{}: for an unbreakable bond stretched that far, increase it with comm_modify "
             "cutoff; else the run is unstable (check the time step, the loading and the "
             "kinetic energy)",
             first[0], first[1], neighbor->cutneighmax);
}

/* ---------------------------------------------------------------------- */

double DLSMPartnerIndex::memory_usage() const
{
  return (double) nrows * (stride * sizeof(int) + sizeof(std::uint16_t));
}
