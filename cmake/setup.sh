#!/usr/bin/env bash
# Set-up for the DLSM package: system packages, the pinned LAMMPS source, the build, and (unless
# --build-only) the main example examples/scb/in.scb under mpirun -np 2.
#
#   bash cmake/setup.sh [--build-only] [--bigbig] [--lammps DIR]
#
#   --build-only  install and build, do not run the example
#   --bigbig      build LAMMPS and the package with -DLAMMPS_BIGBIG (64-bit tags)
#   --lammps DIR  use your own LAMMPS source tree (top directory) instead of the pinned release;
#                 same as the CMake variable LAMMPS_SOURCE_DIR
#
# Outputs: build/lmp, build/dlsmplugin.so (the plugin's loader, with dlsmplugin_styles.so and
# dlsmplugin_omp.so), build/lmp_plain, build/test_dlsm_physics, and for the tests
# build/dlsmplugin_asan*.so (sanitizer build), build/dlsmplugin_mismatch.so, dlsmplugin_noomp.so
# and dlsmplugin_bigbig.so (loaders claiming another LAMMPS version, no OpenMP, 64-bit IDs),
# build/python/lammps (LAMMPS's Python module with liblammps.so, the LAMMPS of lmp_plain) and
# build/lammps-source (the LAMMPS tree's path).
# The tarball and the build tree are cached in $DLSM_CACHE (default ~/.cache/dlsm), so a second
# set-up, also from another clone, only recompiles the package.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=${DLSM_CACHE:-$HOME/.cache/dlsm}
build_only=0
bigbig=0
lammps_dir=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build-only) build_only=1 ;;
    --bigbig) bigbig=1 ;;
    --lammps) lammps_dir=$(cd "$2" && pwd); shift ;;
    *) echo "setup.sh: unknown option '$1' (allowed: --build-only --bigbig --lammps DIR)" >&2; exit 2 ;;
  esac
  shift
done

# ---- system packages, checked by dpkg; installed with apt-get only when missing and only as
# root: another user is told what is missing and how to install it (no sudo from here)
needed="g++ cmake make libopenmpi-dev openmpi-bin libeigen3-dev curl xz-utils"
for_tests="libgtest-dev python3 python3-numpy python3-pytest python3-matplotlib python3-scipy"
if command -v dpkg-query > /dev/null; then
  missing=""
  missing_tests=""
  for p in $needed; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing="$missing $p"
  done
  for p in $for_tests; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing_tests="$missing_tests $p"
  done
  if [ -n "$missing$missing_tests" ]; then
    if [ "$(id -u)" -eq 0 ]; then
      echo "setup.sh: installing$missing$missing_tests"
      apt-get update -qq
      DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing $missing_tests
    elif [ -n "$missing" ]; then
      echo "setup.sh: missing packages:$missing$missing_tests" >&2
      echo "  install them first (as root: apt-get install$missing$missing_tests), then run this again" >&2
      exit 1
    else
      echo "setup.sh: the build needs nothing more; the tests need:$missing_tests" \
        "(as root: apt-get install$missing_tests); building without them" >&2
    fi
  fi
else
  echo "setup.sh: no dpkg here: not a Debian-derived system; make sure a C++17 compiler, CMake," \
    "MPI with its compiler wrappers, Eigen 3, curl and xz are installed (and GoogleTest, Python 3" \
    "with numpy, pytest, matplotlib and scipy for the tests)" >&2
fi

# ---- the pinned LAMMPS release (Debian's orig tarball of LAMMPS 4 Feb 2025), from the archives
# of this machine's apt sources (cmake/lammps_source.sh)
mkdir -p "$cache"
if [ -z "$lammps_dir" ]; then
  lammps_dir=$(bash "$repo/cmake/lammps_source.sh" 20250204 "$cache")
fi

# ---- configure and build in the cache; the CMake project is copied to a fixed place so that
# every clone shares one build tree
variant=20250204-omp    # the build configuration (OPENMP) is part of the cache key
[ $bigbig -eq 1 ] && variant=${variant}-bigbig
[ "$lammps_dir" = "$cache/lammps-4Feb2025" ] || variant=${variant}-$(echo "$lammps_dir" | sha256sum | cut -c1-8)
project=$cache/project
bdir=$cache/build-$variant
mkdir -p "$project" "$bdir"
cmake -E copy_if_different "$repo/cmake/CMakeLists.txt" "$project/CMakeLists.txt"
sizes=smallbig
[ $bigbig -eq 1 ] && sizes=bigbig
cmake -S "$project" -B "$bdir" -DLAMMPS_SOURCE_DIR="$lammps_dir" -DDLSM_SOURCE_DIR="$repo/src/DLSM" \
  -DDLSM_PLUGIN_DIR="$repo/cmake/plugin" -DDLSM_TESTS_DIR="$repo/tests/unit" -DLAMMPS_SIZES=$sizes > "$bdir/configure.log" \
  || { cat "$bdir/configure.log"; exit 1; }
cmake --build "$bdir" -j "$(nproc)" -- --no-print-directory > "$bdir/build.log" 2>&1 \
  || { tail -n 60 "$bdir/build.log"; exit 1; }

mkdir -p "$repo/build"
for f in lmp lmp_plain dlsmplugin.so dlsmplugin_styles.so dlsmplugin_omp.so test_dlsm_physics \
  dlsmplugin_asan.so dlsmplugin_asan_styles.so dlsmplugin_asan_omp.so dlsmplugin_mismatch.so \
  dlsmplugin_noomp.so dlsmplugin_bigbig.so; do
  # (test_dlsm_physics needs GoogleTest)
  [ -e "$bdir/$f" ] || [ $f = test_dlsm_physics ] || { echo "setup.sh: $bdir/$f was not built" >&2; exit 1; }
  [ -e "$bdir/$f" ] || continue
  # copy, then rename: a running binary (text file busy) is replaced, not overwritten
  cp -p "$bdir/$f" "$repo/build/$f.new" && mv -f "$repo/build/$f.new" "$repo/build/$f"
done
# LAMMPS's Python module with the shared library beside it (where the module looks first):
# PYTHONPATH=build/python python3 ... (examples/python)
rm -rf "$repo/build/python.new"
mkdir -p "$repo/build/python.new"
cp -r "$lammps_dir/python/lammps" "$repo/build/python.new/lammps"
cp -p "$bdir/liblammps.so" "$repo/build/python.new/lammps/liblammps.so"
rm -rf "$repo/build/python" && mv "$repo/build/python.new" "$repo/build/python"
echo "$lammps_dir" > "$repo/build/lammps-source"
echo "setup.sh: built $repo/build/lmp, dlsmplugin.so, lmp_plain (LAMMPS from $lammps_dir, $sizes)"

[ $build_only -eq 1 ] && exit 0

# ---- the main example
mpiflags=""
[ "$(id -u)" -eq 0 ] && mpiflags="--allow-run-as-root"
cd "$repo/examples/scb"
mpirun $mpiflags --oversubscribe -np 2 "$repo/build/lmp" -in in.scb
# the plot needs matplotlib: Debian's python3, which this script checked for
/usr/bin/python3 plot_scb.py scb_load.txt scb_load.png
