#!/usr/bin/env bash
# The examples' reference logs, as LAMMPS ships them beside its examples: each input's default
# run (lmp -in in.<name>, nothing else) on 1 and on 2 MPI ranks, its log written as
# log.<ddMonyy>.<name>.g++.1 and .g++.2 beside the input. Each run is made in a copy of its
# folder (the outputs stay out of the tree).
#
#   bash examples/make_reference_logs.sh NAME ...      e.g. scb/in.scb crack_arrest/in.crack_arrest
#
# tests/test_reference_logs.py checks that each committed log is of its input as it is.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[ $# -gt 0 ] || { echo "usage: make_reference_logs.sh <example>/in.<name> ..." >&2; exit 2; }
mpiflags=""
[ "$(id -u)" -eq 0 ] && mpiflags="--allow-run-as-root"
date=$(date +%d%b%y)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ln -s "$repo/potentials" "$work/potentials"
ln -s "$repo/tools" "$work/tools"
for input in "$@"; do
  folder=$(dirname "$input")
  name=$(basename "$input")
  name=${name#in.}
  [ -f "$repo/examples/$input" ] || { echo "make_reference_logs.sh: no examples/$input" >&2; exit 1; }
  for np in 1 2; do
    rm -rf "$work/examples"
    mkdir -p "$work/examples"
    cp -r "$repo/examples/$folder" "$work/examples/$folder"
    rm -f "$work/examples/$folder"/log.*
    start=$(date +%s)
    (cd "$work/examples/$folder" && mpirun $mpiflags --oversubscribe -np $np "$repo/build/lmp" \
      -in "in.$name" -log "log.$date.$name.g++.$np" -screen none)
    rm -f "$repo/examples/$folder"/log.*."$name".g++.$np
    cp "$work/examples/$folder/log.$date.$name.g++.$np" "$repo/examples/$folder/"
    echo "make_reference_logs.sh: examples/$folder/log.$date.$name.g++.$np ($(( $(date +%s) - start )) s)"
  done
done
