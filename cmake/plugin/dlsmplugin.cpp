/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

// The DLSM plugin's loader, for a LAMMPS built with the PLUGIN package:
//   plugin load dlsmplugin.so
// The styles use LAMMPS's classes directly, whose layout and symbols depend on the LAMMPS
// version, the integer sizes (LAMMPS_SIZES) and OpenMP; a plugin of styles built for another
// LAMMPS either fails to open (a missing symbol, which LAMMPS only logs, and then "Unrecognized
// pair style") or misreads the classes. So this file holds no style: it uses only LAMMPS's C
// library interface, the plugin loader and one platform function, whose symbols do not depend
// on those settings, checks all three against the host, stops with an error naming the build
// option to change, and only then loads the styles from the files beside it:
//   dlsmplugin_styles.so   every style but the threaded ones
//   dlsmplugin_omp.so      dlsm/omp and dlsm/damp/omp, where the host has the OPENMP package
//                          (they call into it: a LAMMPS without it could not open the file)
// (the names: this file's own with ".so" replaced by "_styles.so" and "_omp.so").

#include "lammpsplugin.h"

#include "library.h"
#include "lmptype.h"
#include "platform.h"
#include "plugin.h"
#include "version.h"

#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <string>
#if !defined(_WIN32)
#include <dlfcn.h>
#endif

using namespace LAMMPS_NS;

// the LAMMPS version the plugin is compiled against; the build of the version-mismatch test
// fixture overrides it
#ifndef DLSM_PLUGIN_BUILT_FOR
#define DLSM_PLUGIN_BUILT_FOR LAMMPS_VERSION
#endif
// whether the plugin is compiled with OpenMP (LAMMPS's headers differ with it: MyPage pads its
// pages for threads); the test fixture of a mismatch overrides it
#ifndef DLSM_PLUGIN_OPENMP
#if defined(_OPENMP)
#define DLSM_PLUGIN_OPENMP 1
#else
#define DLSM_PLUGIN_OPENMP 0
#endif
#endif

// message with each {} replaced by the next value (the loader links no formatting library of
// LAMMPS's: its symbols change between versions)
static std::string fill(const char *format, std::initializer_list<std::string> values)
{
  std::string out = format;
  std::size_t at = 0;
  for (const std::string &v : values) {
    at = out.find("{}", at);
    if (at == std::string::npos) break;
    out.replace(at, 2, v);
    at += v.size();
  }
  return out;
}

// stop the run on all ranks with this message (LAMMPS's ERROR line)
static void plugin_error(void *lmp, const char *format, std::initializer_list<std::string> values)
{
  lammps_error(lmp, LMP_ERROR_ALL, fill(format, values).c_str());
}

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

// LAMMPS's name (-D LAMMPS_SIZES=...) of a combination of integer sizes in bytes
static std::string sizes_name(int tagint_size, int bigint_size, int imageint_size)
{
  if (tagint_size == 4 && bigint_size == 8 && imageint_size == 4) return "smallbig";
  if (tagint_size == 8 && bigint_size == 8 && imageint_size == 8) return "bigbig";
  if (tagint_size == 4 && bigint_size == 4 && imageint_size == 4) return "smallsmall";
  return fill(
      "tagint {} bytes, bigint {}, imageint {}",
      {std::to_string(tagint_size), std::to_string(bigint_size), std::to_string(imageint_size)});
}

static void check_host(void *lmp)
{
  const int built = version_number(DLSM_PLUGIN_BUILT_FOR);
  const int host = lammps_version(lmp);
  if (built != host)
    plugin_error(lmp,
                 "DLSM plugin was compiled for LAMMPS version {} ({}) but loaded into LAMMPS "
                 "version {}: rebuild it against this LAMMPS's source tree (cmake -S "
                 "cmake/plugin -D LAMMPS_SOURCE_DIR=DIR)",
                 {DLSM_PLUGIN_BUILT_FOR, std::to_string(built), std::to_string(host)});

  const std::string sizes_plugin = sizes_name(sizeof(tagint), sizeof(bigint), sizeof(imageint));
  const std::string sizes_host =
      sizes_name(lammps_extract_setting(lmp, "tagint"), lammps_extract_setting(lmp, "bigint"),
                 lammps_extract_setting(lmp, "imageint"));
  if (sizes_plugin != sizes_host)
    plugin_error(lmp,
                 "DLSM plugin was compiled with LAMMPS_SIZES {} but loaded into a LAMMPS built "
                 "with {}: rebuild it with -D LAMMPS_SIZES={}",
                 {sizes_plugin, sizes_host, sizes_host});

  const bool host_openmp = platform::openmp_standard() != "OpenMP not enabled";
  if (host_openmp != (DLSM_PLUGIN_OPENMP != 0))
    plugin_error(lmp,
                 "DLSM plugin was compiled {} OpenMP but loaded into a LAMMPS built {} it: "
                 "rebuild it with -D BUILD_OMP={}",
                 {DLSM_PLUGIN_OPENMP ? "with" : "without", host_openmp ? "with" : "without",
                  host_openmp ? "on" : "off"});
}

// a file beside this one: this file's path with ".so" replaced by "<suffix>.so" (empty where
// the path cannot be found)
static std::string beside(const char *suffix)
{
#if !defined(_WIN32)
  Dl_info info;
  if (dladdr((void *) &version_number, &info) && info.dli_fname) {
    std::string path = info.dli_fname;
    if (path.size() > 3 && path.compare(path.size() - 3, 3, ".so") == 0)
      return path.substr(0, path.size() - 3) + suffix + ".so";
  }
#endif
  return "";
}

// why the threaded styles are not available, for their stand-ins' error
static std::string omp_unavailable_reason;

static void *pair_dlsm_omp_unavailable(void *lmp)
{
  plugin_error(lmp, "Pair style dlsm/omp is not available: {}", {omp_unavailable_reason});
  return nullptr;
}

static void *fix_dlsm_damp_omp_unavailable(void *lmp, int, char **)
{
  plugin_error(lmp, "Fix dlsm/damp/omp is not available: {}", {omp_unavailable_reason});
  return nullptr;
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  check_host(lmp);

  const std::string styles = beside("_styles");
  if (styles.empty() || !platform::file_is_readable(styles))
    plugin_error(lmp,
                 "DLSM plugin: the file of its styles ({}) is missing: keep the plugin's files "
                 "together",
                 {styles.empty() ? "dlsmplugin_styles.so" : styles});
  if (!plugin_load(styles.c_str(), (LAMMPS *) lmp))
    plugin_error(lmp, "DLSM plugin: {} did not load (see the message above)", {styles});

  // the threaded styles: from their file where this LAMMPS has the OPENMP package; else
  // stand-ins that say why they are missing (instead of LAMMPS's "Unrecognized pair style")
  const std::string omp = beside("_omp");
  if (!lammps_config_has_package("OPENMP"))
    omp_unavailable_reason = "this LAMMPS has no OPENMP package (use the style without /omp, or "
                             "a LAMMPS built with -D PKG_OPENMP=on)";
  else if (omp.empty() || !platform::file_is_readable(omp))
    omp_unavailable_reason = fill("the DLSM plugin's threaded styles ({}) are missing",
                                  {omp.empty() ? "dlsmplugin_omp.so" : omp});
  else if (!plugin_load(omp.c_str(), (LAMMPS *) lmp))
    omp_unavailable_reason = fill("{} did not load (see the message above)", {omp});
  else
    return;

  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "DLSM package developers";
  plugin.handle = handle;    // (the stand-ins live in this file)
  plugin.style = "pair";
  plugin.name = "dlsm/omp";
  plugin.info = "stand-in for the threaded DLSM pair style (not available here)";
  plugin.creator.v1 = &pair_dlsm_omp_unavailable;
  (*register_plugin)(&plugin, lmp);
  plugin.style = "fix";
  plugin.name = "dlsm/damp/omp";
  plugin.info = "stand-in for the threaded DLSM damping (not available here)";
  plugin.creator.v2 = &fix_dlsm_damp_omp_unavailable;
  (*register_plugin)(&plugin, lmp);
}
