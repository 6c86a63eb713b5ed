#!/usr/bin/env bash
# The LAMMPS tests with the package under AddressSanitizer and UndefinedBehaviorSanitizer:
# every run uses lmp_plain with build/dlsmplugin_asan.so (GCC's sanitizer runtimes preloaded)
# and fails on any sanitizer report. Leaks are not checked: LAMMPS exits without freeing after
# an error and Open MPI keeps its allocations to exit.
#   bash tests/run_sanitized.sh [pytest arguments]     (default: the tests of small runs)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$repo/cmake/setup.sh" --build-only
cd "$repo/tests"
[ $# -gt 0 ] || set -- test_elastic.py test_mechanics.py test_input_errors.py test_crack.py \
  test_heterogeneity.py test_energy.py test_timestep.py test_extreme.py test_parallel_restart.py \
  test_robustness.py test_restart_checks.py
DLSM_SANITIZE=1 exec /usr/bin/python3 -m pytest -q -p no:cacheprovider "$@"
