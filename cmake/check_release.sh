#!/usr/bin/env bash
# The plugin route against another LAMMPS release than the pinned one: builds that release's
# LAMMPS (MPI, OpenMP, the PLUGIN and OPENMP packages; nothing else), builds the plugin against
# its source tree alone (cmake/plugin), and runs the breaking scene of tests/same_results on the
# new host on 1 and 2 ranks and on 2 threads (dlsm/omp), each against the same run of build/lmp
# (the package built into the pinned LAMMPS). Not part of the default tests (a LAMMPS build takes
# about 6 minutes on 2 cores; later runs reuse it from the cache).
#
#   bash cmake/check_release.sh [RELEASE]     RELEASE: 20260704 (default), see lammps_source.sh
#
# Also: each version's plugin, loaded into the other LAMMPS, stops with the loader's error.
# Passes when every run agrees with build/lmp's to 1e-10 relative in each thermo value and
# breaks the same number of bonds: the releases may order neighbours or sums differently, which
# changes the last bits (as the kernels' paths do: tests/test_kernel_paths.py measured 1e-13 after
# these 100 steps), never more.
set -euo pipefail

release=${1:-20260704}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=${DLSM_CACHE:-$HOME/.cache/dlsm}
[ -x "$repo/build/lmp" ] || { echo "check_release.sh: build/lmp missing: run cmake/setup.sh --build-only" >&2; exit 1; }
tree=$(bash "$repo/cmake/lammps_source.sh" "$release" "$cache")
host=$cache/host-$release
plugin=$cache/plugin-$release

start=$(date +%s)
cmake -S "$tree/cmake" -B "$host" -D BUILD_MPI=on -D BUILD_OMP=on -D PKG_PLUGIN=on -D PKG_OPENMP=on \
  -D CMAKE_BUILD_TYPE=RelWithDebInfo > "$host.configure.log" || { cat "$host.configure.log"; exit 1; }
cmake --build "$host" -j "$(nproc)" > "$host.build.log" 2>&1 || { tail -n 40 "$host.build.log"; exit 1; }
lammps_built=$(date +%s)
rm -rf "$plugin"
cmake -S "$repo/cmake/plugin" -B "$plugin" -D LAMMPS_SOURCE_DIR="$tree" > "$plugin.configure.log" \
  || { cat "$plugin.configure.log"; exit 1; }
cmake --build "$plugin" -j "$(nproc)" > "$plugin.build.log" 2>&1 || { tail -n 40 "$plugin.build.log"; exit 1; }
plugin_built=$(date +%s)
echo "check_release.sh: LAMMPS $release built in $((lammps_built - start)) s, the plugin in" \
  "$((plugin_built - lammps_built)) s"

mpiflags=""
[ "$(id -u)" -eq 0 ] && mpiflags="--allow-run-as-root"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
# one case: a name, the number of ranks, and the lines before the scene
run_case() {
  local name=$1 np=$2 head=$3
  local launch=""
  [ "$np" -gt 1 ] && launch="mpirun $mpiflags --oversubscribe -np $np"
  for who in pinned new; do
    mkdir -p "$work/$name-$who"
    {
      [ $who = new ] && echo "plugin load $plugin/dlsmplugin.so"
      printf '%b' "$head"
      echo "variable steps index 100"
      cat "$repo/tests/same_results/in.scene"
    } > "$work/$name-$who/in.scene"
    local binary=$repo/build/lmp
    [ $who = new ] && binary=$host/lmp
    (cd "$work/$name-$who" && $launch "$binary" -in in.scene -nocite -log log.lammps > out.txt 2>&1) \
      || { echo "check_release.sh: $name on the $who LAMMPS failed:"; tail -n 20 "$work/$name-$who/out.txt"; fail=1; return; }
  done
  /usr/bin/env python3 - "$work/$name-pinned/log.lammps" "$work/$name-new/log.lammps" "$name" <<'PY' || fail=1
import re, sys
def thermo(path):
    rows = [l.split() for l in open(path) if re.match(r"^\s+\d+\s+-?\d", l)]
    return [list(map(float, r)) for r in rows]
a, b, name = thermo(sys.argv[1]), thermo(sys.argv[2]), sys.argv[3]
worst = max(abs(x - y) / max(abs(x), abs(y), 1e-300) for ra, rb in zip(a, b) for x, y in zip(ra, rb))
same_broken = [r[5] for r in a] == [r[5] for r in b]
ok = len(a) == len(b) > 0 and worst < 1e-10 and same_broken and a[-1][5] > 0
print(f"check_release.sh: {name}: {len(b)} thermo rows, largest relative difference {worst:.1e}, "
      f"broken bonds {b[-1][5]:.4g} per atom ({'same' if same_broken else 'DIFFERENT'}): {'ok' if ok else 'FAILED'}")
sys.exit(0 if ok else 1)
PY
}
run_case serial 1 ""
run_case ranks2 2 ""
run_case threads2 1 "package omp 2\nsuffix omp\n"
grep -q "OpenMP threads" "$work/threads2-new/out.txt" \
  || { echo "check_release.sh: dlsm/omp did not come from the plugin's companion"; fail=1; }
# each version's plugin refuses the other LAMMPS with the loader's error (a plugin of styles
# alone would fail to open on a missing symbol, which LAMMPS only logs)
cross() {
  local binary=$1 plugin_file=$2 expect=$3
  echo "plugin load $plugin_file" > "$work/in.cross"
  local out
  out=$(cd "$work" && "$binary" -in in.cross -nocite 2>&1 || true)
  if grep -q "ERROR: DLSM plugin was compiled for LAMMPS version $expect" <<< "$out"; then
    echo "check_release.sh: the plugin for $expect refused by the other LAMMPS: ok"
  else
    echo "check_release.sh: the plugin for $expect refused by the other LAMMPS: FAILED"; fail=1
  fi
}
cross "$host/lmp" "$repo/build/dlsmplugin.so" "$(sed -n 's/^#define LAMMPS_VERSION "\(.*\)"$/\1/p' "$(cat "$repo/build/lammps-source")/src/version.h")"
cross "$repo/build/lmp_plain" "$plugin/dlsmplugin.so" "$(sed -n 's/^#define LAMMPS_VERSION "\(.*\)"$/\1/p' "$tree/src/version.h")"
[ $fail -eq 0 ] && echo "check_release.sh: LAMMPS $release with the DLSM plugin: passed"
exit $fail
