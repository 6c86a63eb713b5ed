/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   compute dlsm/damage: per-atom damage of pair_style dlsm, the fraction
   of the atom's bonds (as made at the first run) that are broken:
   0 intact, 1 detached. Atoms without bonds have damage 0.
------------------------------------------------------------------------- */

#include "compute_dlsm_damage.h"

#include "atom.h"
#include "error.h"
#include "fix_dlsm_bonds.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeDLSMDamage::ComputeDLSMDamage(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), damage(nullptr), fix(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal compute {} command: takes no arguments", style);
  peratom_flag = 1;
  size_peratom_cols = 0;
}

/* ---------------------------------------------------------------------- */

ComputeDLSMDamage::~ComputeDLSMDamage()
{
  memory->destroy(damage);
}

/* ---------------------------------------------------------------------- */

void ComputeDLSMDamage::init()
{
  fix = dynamic_cast<FixDLSMBonds *>(modify->get_fix_by_id(FixDLSMBonds::ID));
  if (!fix) error->all(FLERR, "Compute {} requires pair_style dlsm", style);
}

/* ---------------------------------------------------------------------- */

void ComputeDLSMDamage::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(damage);
    nmax = atom->nmax;
    memory->create(damage, nmax, "dlsm/damage:damage");
    vector_atom = damage;
  }

  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    damage[i] = 0.0;
    const int n = fix->npartner[i];
    if (!(mask[i] & groupbit) || n == 0) continue;
    int nbroken = 0;
    for (int m = 0; m < n; m++)
      if (fix->state[i][m] != FixDLSMBonds::INTACT) nbroken++;
    damage[i] = (double) nbroken / n;
  }
}

/* ---------------------------------------------------------------------- */

double ComputeDLSMDamage::memory_usage()
{
  return (double) nmax * sizeof(double);
}
