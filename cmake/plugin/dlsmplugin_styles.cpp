/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

// the DLSM styles but the threaded ones, registered with LAMMPS; loaded by dlsmplugin.so (the
// loader, which first checks that this LAMMPS is the one the styles were compiled for). Load
// dlsmplugin.so, not this.

#include "lammpsplugin.h"

#include "version.h"

#include "compute_dlsm_bond_local.h"
#include "compute_dlsm_damage.h"
#include "compute_dlsm_strain.h"
#include "dlsm_crack.h"
#include "fix_dlsm_bonds.h"
#include "fix_dlsm_broken.h"
#include "fix_dlsm_damp.h"
#include "pair_dlsm.h"

#include <initializer_list>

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

  plugin.name = "dlsm/broken";
  plugin.info = "DLSM record of the bonds broken, for dump local";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_creator<FixDLSMBroken>;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "DLSM/BONDS";
  plugin.info = "DLSM persistent bond store (internal)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_creator<FixDLSMBonds>;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  // the per-atom computes by their LAMMPS names, and by the names they had before (aliases)
  for (const char *name : {"dlsm/strain/atom", "dlsm/strain"}) {
    plugin.name = name;
    plugin.info = "DLSM per-atom strain";
    plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_creator<ComputeDLSMStrain>;
    (*register_plugin)(&plugin, lmp);
  }
  for (const char *name : {"dlsm/damage/atom", "dlsm/damage"}) {
    plugin.name = name;
    plugin.info = "DLSM per-atom damage";
    plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_creator<ComputeDLSMDamage>;
    (*register_plugin)(&plugin, lmp);
  }

  plugin.name = "dlsm/bond/local";
  plugin.info = "DLSM per-bond state, deformations and strength for dump local";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_creator<ComputeDLSMBondLocal>;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "command";
  plugin.name = "dlsm_crack";
  plugin.info = "DLSM pre-existing crack: cut the bonds crossing a segment or rectangle";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &dlsm_crack_creator;
  (*register_plugin)(&plugin, lmp);
}
