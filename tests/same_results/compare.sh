#!/usr/bin/env bash
# Do two LAMMPS binaries give the same results, byte for byte? For refactoring steps that must
# not change behaviour (issue 15): run a set of scenes with each binary and compare their dumps
# (forces, damage, strain at %.17g) and thermo output (%.17g) and set-up summaries.
#   bash tests/same_results/compare.sh OLD_LMP NEW_LMP [WORKDIR]
# Scenes: a 3D sc block of 2 types with Weibull strengths pulled apart until bonds break, with
# shear paper / conservative / off, failure normal/shear, a dlsm_crack rect, per-bond storage
# (a jittered packing); 2D hex with and without surface mirror; 2 ranks; 2 OpenMP threads;
# restarts continued, and the old binary's restart file continued by the new one.
# Exit status 1 if any file differs. About 1 minute on 2 cores.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
old=$(realpath "$1"); new=$(realpath "$2")
work=${3:-$(mktemp -d)}
mpi="mpirun --oversubscribe -np"
[ "$(id -u)" = 0 ] && mpi="mpirun --allow-run-as-root --oversubscribe -np"

run_all() {    # run_all LMP DIR
  local lmp=$1 out=$2
  rm -rf "$out"; mkdir -p "$out"
  scene() {    # scene NAME COMMAND...: its output files, and the log lines that must agree
    local name=$1; shift
    mkdir -p "$out/$name"
    (cd "$out/$name" && "$@" > log.txt 2>&1 || true
     grep -E '^ +[0-9]+ |^pair dlsm|^WARNING|^ERROR|^  types|dlsm_crack|bonds' log.txt \
       | sed -E 's/\(src\/DLSM\/[a-z_]+\.cpp:[0-9]+\)/(a source line)/' > log.cmp || true)
  }
  local in=$here/in.scene cont=$here/in.cont
  scene paper $lmp -in $in -log none
  scene cons $lmp -in $in -var shear conservative -log none
  scene noshear $lmp -in $in -var shear no -log none
  scene nsfail $lmp -in $in -var failure ns -log none
  scene mirror2d $lmp -in $in -var dim 2 -var surface mirror -log none
  scene hex2d $lmp -in $in -var dim 2 -log none
  scene ranks2 $mpi 2 $lmp -in $in -log none
  scene omp2 env OMP_NUM_THREADS=2 $lmp -sf omp -pk omp 2 -in $in -log none
  scene ompcons env OMP_NUM_THREADS=2 $lmp -sf omp -pk omp 2 -in $in -var shear conservative -log none
  scene crack $lmp -in $in -var crack 1 -log none
  scene jitter $lmp -in $in -var jitter 0.03 -log none
  scene jitter2 $mpi 2 $lmp -in $in -var jitter 0.03 -log none
  scene cont $lmp -in $cont -var rfile ../paper/restart.bin -log none
  scene contcons $lmp -in $cont -var rfile ../cons/restart.bin -log none
  scene xcont $lmp -in $cont -var rfile "$work/old/paper/restart.bin" -log none
}

run_all "$old" "$work/old"
run_all "$new" "$work/new"
bad=0 n=0
for f in "$work"/old/*/*; do
  b=$(basename "$f")
  case $b in log.txt|restart.bin) continue ;; esac
  n=$((n + 1))
  g=$work/new/${f#"$work"/old/}
  cmp -s "$f" "$g" || { echo "differs: ${f#"$work"/old/}"; bad=1; }
done
if [ "$(grep -l 'dlsm_crack rect' "$work"/old/crack/log.cmp)" = "" ]; then echo "the crack scene cut nothing"; bad=1; fi
[ $bad = 0 ] && echo "same results: $n files identical ($work)"
exit $bad
