/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

// the threaded DLSM styles (dlsm/omp, dlsm/damp/omp) as a companion of dlsmplugin.so, which
// loads this file itself where the host LAMMPS has the OPENMP package (these styles call into
// that package, so a LAMMPS without it cannot open this file). Load dlsmplugin.so, not this.

#include "lammpsplugin.h"

#include "version.h"

#include "fix_dlsm_damp_omp.h"
#include "pair_dlsm_omp.h"

using namespace LAMMPS_NS;

static Pair *pair_dlsm_omp_creator(LAMMPS *lmp)
{
  return new PairDLSMOMP(lmp);
}

static Fix *fix_dlsm_damp_omp_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixDLSMDampOMP(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "DLSM package developers";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "dlsm/omp";
  plugin.info = "distinct lattice spring model pair style, OpenMP threads";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_dlsm_omp_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "dlsm/damp/omp";
  plugin.info = "DLSM local non-viscous damping, OpenMP threads";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_dlsm_damp_omp_creator;
  (*register_plugin)(&plugin, lmp);
}
