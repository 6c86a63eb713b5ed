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
# Outputs: build/lmp, build/dlsmplugin.so, build/lmp_plain, build/test_dlsm_physics, and for the
# tests build/dlsmplugin_asan.so (sanitizer build) and build/dlsmplugin_mismatch.so (a plugin
# that claims another LAMMPS version).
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

# ---- system packages (idempotent: apt runs only when something is missing)
packages="g++ cmake make libopenmpi-dev openmpi-bin libeigen3-dev libgtest-dev python3 python3-numpy
  python3-pytest python3-matplotlib curl xz-utils"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "setup.sh: installing$missing"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd=sudo
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq $missing
fi

# ---- the pinned LAMMPS release (Debian's orig tarball of LAMMPS 4 Feb 2025)
tarball=lammps_20250204+dfsg.1.orig.tar.xz
sha256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
mkdir -p "$cache"
if [ -z "$lammps_dir" ]; then
  lammps_dir=$cache/lammps-4Feb2025
  if [ ! -f "$lammps_dir/cmake/CMakeLists.txt" ]; then
    if ! echo "$sha256  $cache/$tarball" | sha256sum -c --status 2>/dev/null; then
      # the Debian archive this machine's apt uses (URIs: line of the Debian entry)
      archive=$(grep -h '^URIs:' /etc/apt/sources.list.d/*.sources 2>/dev/null \
                  | awk '{print $2}' | grep -i debian | grep -v security | head -n 1)
      if [ -z "$archive" ]; then
        archive=$(grep -h '^deb ' /etc/apt/sources.list 2>/dev/null | awk '{print $2}' \
                    | grep -i debian | grep -v security | head -n 1)
      fi
      [ -n "$archive" ] || { echo "setup.sh: no Debian archive in the apt sources" >&2; exit 1; }
      curl -fsSL -o "$cache/$tarball.part" "$archive/pool/main/l/lammps/$tarball"
      mv "$cache/$tarball.part" "$cache/$tarball"
      echo "$sha256  $cache/$tarball" | sha256sum -c --status \
        || { echo "setup.sh: checksum mismatch for $tarball" >&2; rm -f "$cache/$tarball"; exit 1; }
    fi
    tar -C "$cache" -xf "$cache/$tarball"
  fi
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
  -DDLSM_TESTS_DIR="$repo/tests/unit" -DLAMMPS_SIZES=$sizes > "$bdir/configure.log" \
  || { cat "$bdir/configure.log"; exit 1; }
cmake --build "$bdir" -j "$(nproc)" -- --no-print-directory > "$bdir/build.log" 2>&1 \
  || { tail -n 60 "$bdir/build.log"; exit 1; }

mkdir -p "$repo/build"
for f in lmp lmp_plain dlsmplugin.so test_dlsm_physics dlsmplugin_asan.so dlsmplugin_mismatch.so; do
  # copy, then rename: a running binary (text file busy) is replaced, not overwritten
  cp -p "$bdir/$f" "$repo/build/$f.new" && mv -f "$repo/build/$f.new" "$repo/build/$f"
done
echo "setup.sh: built $repo/build/lmp, dlsmplugin.so, lmp_plain (LAMMPS from $lammps_dir, $sizes)"

[ $build_only -eq 1 ] && exit 0

# ---- the main example
mpiflags=""
[ "$(id -u)" -eq 0 ] && mpiflags="--allow-run-as-root"
cd "$repo/examples/scb"
# the plot needs matplotlib: Debian's python3, which this script installed it for
mpirun $mpiflags --oversubscribe -np 2 "$repo/build/lmp" -in in.scb -var python /usr/bin/python3
