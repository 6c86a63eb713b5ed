/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   fix dlsm/damp: local non-viscous damping (paper Eq. 12),
   f_k <- f_k - chi |f_k| sgn(v_k) per component, with v the half-step
   velocity of velocity Verlet at post_force time; sgn(0) = 0.
------------------------------------------------------------------------- */

#include "fix_dlsm_damp.h"

#include "atom.h"
#include "dlsm_physics.h"
#include "error.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixDLSMDamp::FixDLSMDamp(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), chi(0.0), work(0.0), ilevel_respa(0)
{
  if (narg != 4) error->all(FLERR, "Illegal fix dlsm/damp command: expected fix ID group dlsm/damp chi");
  chi = utils::numeric(FLERR, arg[3], false, lmp);
  if (!(chi >= 0.0 && chi < 1.0))
    error->all(FLERR, "Fix dlsm/damp: chi must satisfy 0 <= chi < 1, got {}", arg[3]);

  scalar_flag = 1;
  global_freq = 1;
  extscalar = 1;
  energy_global_flag = 0;
  dynamic_group_allow = 1;
}

/* ---------------------------------------------------------------------- */

int FixDLSMDamp::setmask()
{
  return POST_FORCE | MIN_POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixDLSMDamp::setup(int vflag)
{
  post_force(vflag);
}

void FixDLSMDamp::min_setup(int vflag)
{
  post_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixDLSMDamp::post_force(int /*vflag*/)
{
  add_work(damp_range(0, atom->nlocal));
}

// damps the owned atoms [from, to) of the group; returns the power of the damping forces
double FixDLSMDamp::damp_range(int from, int to)
{
  double **f = atom->f;
  double **v = atom->v;
  const int *mask = atom->mask;
  double power = 0.0;

  for (int i = from; i < to; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; k++) {
      const double fd = DLSM::damping_force(f[i][k], v[i][k], chi);
      f[i][k] += fd;
      power += fd * v[i][k];
    }
  }
  return power;
}

void FixDLSMDamp::add_work(double power)
{
  // the damping forces do work -chi |f| |v| <= 0 on the particles
  if (!update->setupflag) work -= power * update->dt;
}

void FixDLSMDamp::min_post_force(int vflag)
{
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   energy removed by damping since the fix was defined (energy units)
------------------------------------------------------------------------- */

double FixDLSMDamp::compute_scalar()
{
  double all = 0.0;
  MPI_Allreduce(&work, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}
