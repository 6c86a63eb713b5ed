/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   fix dlsm/damp/omp: fix dlsm/damp with OpenMP threads (-sf omp): each
   thread damps a contiguous range of the owned atoms (the forces are the
   reduced ones: fix omp sums the threads' forces before post_force)
------------------------------------------------------------------------- */

#include "fix_dlsm_damp_omp.h"

#include "atom.h"
#include "comm.h"
#include "thr_omp.h"

#include "omp_compat.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void FixDLSMDampOMP::post_force(int /*vflag*/)
{
  const int nlocal = atom->nlocal;
  const int nthreads = comm->nthreads;
  double power = 0.0;
#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE reduction(+ : power)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, nlocal, nthreads);
    power += damp_range(ifrom, ito, RECORD);
  }
  end_post_force(power);
}
