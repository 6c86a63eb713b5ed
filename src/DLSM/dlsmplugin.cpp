/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

// registers the DLSM styles with a LAMMPS built with the PLUGIN package:
//   plugin load dlsmplugin.so

#include "lammpsplugin.h"

#include "version.h"

#include "compute_dlsm_damage.h"
#include "compute_dlsm_strain.h"
#include "dlsm_crack.h"
#include "fix_dlsm_bonds.h"
#include "fix_dlsm_damp.h"
#include "pair_dlsm.h"

using namespace LAMMPS_NS;

static Pair *pair_dlsm_creator(LAMMPS *lmp)
{
  return new PairDLSM(lmp);
}

template <class T> static Fix *fix_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
}

template <class T> static Compute *compute_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
}

static Command *dlsm_crack_creator(LAMMPS *lmp)
{
  return new DLSMCrack(lmp);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "DLSM package developers";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "dlsm";
  plugin.info = "distinct lattice spring model pair style";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_dlsm_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "dlsm/damp";
  plugin.info = "DLSM local non-viscous damping";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_creator<FixDLSMDamp>;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "DLSM/BONDS";
  plugin.info = "DLSM persistent bond store (internal)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_creator<FixDLSMBonds>;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "dlsm/strain";
  plugin.info = "DLSM per-atom strain";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_creator<ComputeDLSMStrain>;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "dlsm/damage";
  plugin.info = "DLSM per-atom damage";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_creator<ComputeDLSMDamage>;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "command";
  plugin.name = "dlsm_crack";
  plugin.info = "DLSM pre-existing crack: cut the bonds crossing a segment or rectangle";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &dlsm_crack_creator;
  (*register_plugin)(&plugin, lmp);
}
