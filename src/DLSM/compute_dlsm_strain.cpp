/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   compute dlsm/strain: per-atom least-squares strain (xx yy zz xy xz yz)
   of pair_style dlsm, the same tensor its shear springs use. Computed by
   the pair only when this compute is invoked (or shear springs need it).
------------------------------------------------------------------------- */

#include "compute_dlsm_strain.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair_dlsm.h"
#include "update.h"

using namespace LAMMPS_NS;

static constexpr int NCOL = 6;

/* ---------------------------------------------------------------------- */

ComputeDLSMStrain::ComputeDLSMStrain(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), strain(nullptr), pair(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal compute {} command: takes no arguments", style);
  peratom_flag = 1;
  size_peratom_cols = NCOL;
}

/* ---------------------------------------------------------------------- */

ComputeDLSMStrain::~ComputeDLSMStrain()
{
  memory->destroy(strain);
}

/* ---------------------------------------------------------------------- */

void ComputeDLSMStrain::init()
{
  pair = dynamic_cast<PairDLSM *>(force->pair_match("^dlsm", 0));
  if (!pair) error->all(FLERR, "Compute {} requires pair_style dlsm", style);
}

/* ---------------------------------------------------------------------- */

void ComputeDLSMStrain::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(strain);
    nmax = atom->nmax;
    memory->create(strain, nmax, NCOL, "dlsm/strain:strain");
    array_atom = strain;
  }

  const double *eps = pair->strain_of_owned();
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < NCOL; k++) strain[i][k] = (mask[i] & groupbit) ? eps[NCOL * i + k] : 0.0;
}

/* ---------------------------------------------------------------------- */

double ComputeDLSMStrain::memory_usage()
{
  return (double) nmax * NCOL * sizeof(double);
}
