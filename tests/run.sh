#!/usr/bin/env bash
# The whole test suite: builds (cached, seconds when nothing changed), then runs the physics unit
# tests (GoogleTest, no LAMMPS) and the LAMMPS tests (pytest driving build/lmp under mpirun).
#   bash tests/run.sh [pytest arguments]
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$repo/cmake/setup.sh" --build-only
[ -x "$repo/build/test_dlsm_physics" ] \
  || { echo "tests/run.sh: build/test_dlsm_physics missing: the unit tests need GoogleTest (libgtest-dev)" >&2; exit 1; }
"$repo/build/test_dlsm_physics"
cd "$repo/tests"
# Debian's python3 (with its numpy and pytest), not whatever python3 is first on PATH
exec /usr/bin/python3 -m pytest -q -p no:cacheprovider "$@"
