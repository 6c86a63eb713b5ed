#!/bin/sh
# Every figure and table of this example with one command (1 mm particles: about 2.5 minutes on
# one core; --d 0.0005 for 0.5 mm: about 15 minutes for the sweep, and for Fig. 3 more cg
# iterations than in.fig3 allows: see README.md):
#   sh make_figures.sh [--d 0.0005]
# writes sweep_<d>.txt/.png, fig3_<d>_grip.txt/.png, fig3_<d>_traction.txt/.png and
# crack_opening.png (the default input's crack); PYTHON (default python3) needs numpy and matplotlib
set -e
cd "$(dirname "$0")"
py=${PYTHON:-python3}
$py run_sweep.py "$@"
$py run_fig3.py --load grip "$@"
$py run_fig3.py --load traction "$@"
../../build/lmp -in in.central_crack -screen none -log none
$py plot_opening.py central_crack.dump crack_opening.png
