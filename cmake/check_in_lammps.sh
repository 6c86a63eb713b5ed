#!/usr/bin/env bash
# The package inside LAMMPS's own build, as an upstream submission would put it there: a copy
# of the pinned LAMMPS tree with src/DLSM and cmake/Modules/Packages/DLSM.cmake added and DLSM
# named in the package lists of cmake/CMakeLists.txt (and, for the make route, in
# src/Depend.sh under OPENMP). Not part of the default tests (one LAMMPS build: about 8 minutes
# on 2 cores; a second run reuses it from the cache).
#
#   bash cmake/check_in_lammps.sh
#
# Checks, each printed with ok or FAILED:
# - CMake, -D PKG_DLSM=on with OPENMP: builds; the breaking scene of tests/same_results on 1
#   and 2 ranks and on 2 threads (dlsm/omp) agrees with build/lmp's (the package built beside
#   LAMMPS by cmake/CMakeLists.txt) to 1e-10 relative in every thermo value, with the same bonds
#   broken (the same sources and flags: the measured difference is printed, 0 where bit for bit);
# - CMake without OPENMP: configures, and the generated style headers list dlsm but not dlsm/omp;
# - make: make yes-dlsm copies the package without its /omp files, with OPENMP installed also
#   those, adds Eigen's include flags to Makefile.package; make no-dlsm removes all of it.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=${DLSM_CACHE:-$HOME/.cache/dlsm}
[ -x "$repo/build/lmp" ] || { echo "check_in_lammps.sh: build/lmp missing: run cmake/setup.sh --build-only" >&2; exit 1; }
pinned=$(bash "$repo/cmake/lammps_source.sh" 20250204 "$cache")
tree=$cache/intree/lammps
build=$cache/intree/build
fail=0
report() { echo "check_in_lammps.sh: $1: $2"; [ "$2" = ok ] || fail=1; }

# ---- the tree: a copy of the pinned one (kept between runs), the package files refreshed
if [ ! -f "$tree/cmake/CMakeLists.txt" ]; then
  mkdir -p "$cache/intree"
  cp -a "$pinned" "$tree.part" && mv "$tree.part" "$tree"
  # the package lists (what a submission adds to LAMMPS's own files)
  sed -i -e 's/^set(STANDARD_PACKAGES$/&\n  DLSM/' \
    -e 's/^foreach(PKG_WITH_INCL CORESHELL /foreach(PKG_WITH_INCL CORESHELL DLSM /' "$tree/cmake/CMakeLists.txt"
  sed -i -e 's/^if (test \$1 = "COLLOID") then$/if (test $1 = "OPENMP") then\n  depend DLSM\nfi\n\n&/' \
    "$tree/src/Depend.sh"
fi
grep -q "^  DLSM$" "$tree/cmake/CMakeLists.txt" && grep -q "CORESHELL DLSM" "$tree/cmake/CMakeLists.txt" \
  && grep -q "depend DLSM" "$tree/src/Depend.sh" || { echo "check_in_lammps.sh: patching the lists failed" >&2; exit 1; }
# (files a failed earlier run of the make checks left in src/ would stop CMake)
(cd "$tree/src" && make -s no-dlsm no-openmp > /dev/null 2>&1 || true)
rm -rf "$tree/src/DLSM"
mkdir -p "$tree/src/DLSM"
cp "$repo"/src/DLSM/*.cpp "$repo"/src/DLSM/*.h "$repo/src/DLSM/Install.sh" "$repo/src/DLSM/README" "$tree/src/DLSM/"
cp "$repo/cmake/Modules/Packages/DLSM.cmake" "$tree/cmake/Modules/Packages/DLSM.cmake"

# ---- CMake with OPENMP: build and compare
start=$(date +%s)
cmake -S "$tree/cmake" -B "$build" -D BUILD_MPI=on -D BUILD_OMP=on -D PKG_DLSM=on -D PKG_OPENMP=on \
  -D CMAKE_BUILD_TYPE=RelWithDebInfo > "$build.configure.log" || { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j "$(nproc)" > "$build.build.log" 2>&1 || { tail -n 40 "$build.build.log"; exit 1; }
echo "check_in_lammps.sh: LAMMPS with -D PKG_DLSM=on built in $(( $(date +%s) - start )) s"
grep -q '"DLSM"' "$build/styles/lmpinstalledpkgs.h" && report "DLSM among the installed packages" ok \
  || report "DLSM among the installed packages" FAILED

mpiflags=""
[ "$(id -u)" -eq 0 ] && mpiflags="--allow-run-as-root"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run_case() {
  local name=$1 np=$2 head=$3 launch=""
  [ "$np" -gt 1 ] && launch="mpirun $mpiflags --oversubscribe -np $np"
  for who in package intree; do
    mkdir -p "$work/$name-$who"
    { printf '%b' "$head"; echo "variable steps index 100"; cat "$repo/tests/same_results/in.scene"; } \
      > "$work/$name-$who/in.scene"
    local binary=$repo/build/lmp
    [ $who = intree ] && binary=$build/lmp
    (cd "$work/$name-$who" && $launch "$binary" -in in.scene -nocite -log log.lammps > out.txt 2>&1) \
      || { tail -n 20 "$work/$name-$who/out.txt"; report "$name on the $who build" FAILED; return; }
  done
  /usr/bin/env python3 - "$work/$name-package/log.lammps" "$work/$name-intree/log.lammps" <<'PY' \
    && report "$name" ok || report "$name" FAILED
import re, sys
def thermo(path):
    return [list(map(float, l.split())) for l in open(path) if re.match(r"^\s+\d+\s+-?\d", l)]
a, b = thermo(sys.argv[1]), thermo(sys.argv[2])
worst = max(abs(x - y) / max(abs(x), abs(y), 1e-300) for ra, rb in zip(a, b) for x, y in zip(ra, rb))
same = [r[5] for r in a] == [r[5] for r in b]
print(f"  {len(b)} thermo rows, largest relative difference {worst:.1e}, broken bonds "
      f"{'the same' if same else 'DIFFERENT'} ({b[-1][5]:.4f} per atom)")
sys.exit(0 if len(a) == len(b) > 0 and worst < 1e-10 and same and a[-1][5] > 0 else 1)
PY
}
run_case "1 rank" 1 ""
run_case "2 ranks" 2 ""
run_case "2 threads" 1 "package omp 2\nsuffix omp\n"
grep -q "(1) pair dlsm/omp" "$work/2 threads-intree/out.txt" && report "dlsm/omp in use" ok \
  || report "dlsm/omp in use" FAILED

# ---- CMake without OPENMP: the /omp styles left out
cmake -S "$tree/cmake" -B "$build-noomp" -D BUILD_MPI=on -D PKG_DLSM=on -D PKG_OPENMP=off \
  > "$build-noomp.configure.log" || { cat "$build-noomp.configure.log"; exit 1; }
styles=("$build-noomp/styles/style_pair.h" "$build-noomp/styles/style_fix.h")
if grep -q '"pair_dlsm.h"' "${styles[@]}" && grep -q '"fix_dlsm_damp.h"' "${styles[@]}" \
   && ! grep -q 'dlsm[a-z_]*_omp\.h' "${styles[@]}" \
   && ! grep -rq "pair_dlsm_omp.cpp" "$build-noomp/CMakeFiles/lammps.dir/build.make"; then
  report "without OPENMP: dlsm styles without the /omp ones" ok
else
  report "without OPENMP: dlsm styles without the /omp ones" FAILED
fi

# ---- make: yes-dlsm / yes-openmp / no-dlsm (file copies only; the tree's src/ is restored)
(
  cd "$tree/src"
  make -s no-dlsm no-openmp > /dev/null 2>&1 || true
  make -s yes-dlsm > "$work/make.log" 2>&1
  [ -e pair_dlsm.cpp ] && [ ! -e pair_dlsm_omp.cpp ] && grep -q "eigen3" Makefile.package \
    && echo ok > "$work/make1" || echo FAILED > "$work/make1"
  make -s yes-openmp >> "$work/make.log" 2>&1
  [ -e pair_dlsm_omp.cpp ] && [ -e fix_dlsm_damp_omp.h ] && echo ok > "$work/make2" || echo FAILED > "$work/make2"
  make -s no-dlsm no-openmp >> "$work/make.log" 2>&1
  ! ls *dlsm* > /dev/null 2>&1 && ! grep -q "eigen3" Makefile.package \
    && echo ok > "$work/make3" || echo FAILED > "$work/make3"
  rm -f Makefile.package Makefile.package.settings
)
report "make yes-dlsm: package without /omp files, Eigen flags" "$(cat "$work/make1")"
report "make yes-openmp after it: the /omp files added (Depend.sh)" "$(cat "$work/make2")"
report "make no-dlsm: all removed" "$(cat "$work/make3")"

[ $fail -eq 0 ] && echo "check_in_lammps.sh: passed"
exit $fail
