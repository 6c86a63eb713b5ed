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

#include "error.h"
#include "lammps.h"
#include "library.h"
#include "version.h"

#include "compute_dlsm_bond_local.h"
#include "compute_dlsm_damage.h"
#include "compute_dlsm_strain.h"
#include "dlsm_crack.h"
#include "fix_dlsm_bonds.h"
#include "fix_dlsm_broken.h"
#include "fix_dlsm_damp.h"
#include "pair_dlsm.h"
// the threaded variants only where the host LAMMPS has the OPENMP package (the sanitizer build,
// for lmp_plain); the plugin itself leaves them out, so that it also loads into a LAMMPS without
// that package
#ifdef DLSM_PLUGIN_OMP
#include "fix_dlsm_damp_omp.h"
#include "pair_dlsm_omp.h"
#endif

#include <cstdio>
#include <cstring>
#include <initializer_list>

using namespace LAMMPS_NS;

// the LAMMPS version the plugin is compiled against; the build of the version-mismatch test
// fixture overrides it
#ifndef DLSM_PLUGIN_BUILT_FOR
#define DLSM_PLUGIN_BUILT_FOR LAMMPS_VERSION
#endif

// a LAMMPS release date "4 Feb 2025" as the number 20250204 (lammps_version()'s form)
static int version_number(const char *date)
{
  static const char *months[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                 "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  int day = 0, year = 0;
  char month[4] = "";
  if (std::sscanf(date, "%d %3s %d", &day, month, &year) != 3) return -1;
  for (int m = 0; m < 12; m++)
    if (std::strcmp(month, months[m]) == 0) return 10000 * year + 100 * (m + 1) + day;
  return -1;
}

static Pair *pair_dlsm_creator(LAMMPS *lmp)
{
  return new PairDLSM(lmp);
}

#ifdef DLSM_PLUGIN_OMP
static Pair *pair_dlsm_omp_creator(LAMMPS *lmp)
{
  return new PairDLSMOMP(lmp);
}
#endif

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
  // the styles use LAMMPS's classes directly, whose layout changes between versions: refuse
  // any LAMMPS but the one the plugin was compiled against (LAMMPS itself only logs a
  // mismatch). The version comes through the C library interface; the error through the
  // LAMMPS class's leading members, which have kept their place across versions.
  const int built = version_number(DLSM_PLUGIN_BUILT_FOR);
  const int host = lammps_version(lmp);
  if (built != host)
    ((LAMMPS *) lmp)
        ->error->all(FLERR,
                     "DLSM plugin was compiled for LAMMPS version {} ({}) but loaded into LAMMPS "
                     "version {}: rebuild it against this LAMMPS (cmake/setup.sh --lammps DIR)",
                     DLSM_PLUGIN_BUILT_FOR, built, host);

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
#ifdef DLSM_PLUGIN_OMP
  plugin.name = "dlsm/omp";
  plugin.info = "distinct lattice spring model pair style, OpenMP threads";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_dlsm_omp_creator;
  (*register_plugin)(&plugin, lmp);
#endif

  plugin.style = "fix";
  plugin.name = "dlsm/damp";
  plugin.info = "DLSM local non-viscous damping";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_creator<FixDLSMDamp>;
  (*register_plugin)(&plugin, lmp);
#ifdef DLSM_PLUGIN_OMP
  plugin.name = "dlsm/damp/omp";
  plugin.info = "DLSM local non-viscous damping, OpenMP threads";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_creator<FixDLSMDampOMP>;
  (*register_plugin)(&plugin, lmp);
#endif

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
