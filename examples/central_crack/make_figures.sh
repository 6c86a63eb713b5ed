#!/bin/sh
# Every figure and table of this example with one command (1 mm particles: about 2.5 minutes on
# one core; --d 0.0005 for 0.5 mm: about 15 minutes for the sweep, and for Fig. 3 more cg
# iterations than in.fig3 allows: see README.md):
#   sh make_figures.sh [--d 0.0005]
# writes sweep_<d>.txt/.png, fig3_<d>_grip.txt/.png and fig3_<d>_traction.txt/.png
set -e
cd "$(dirname "$0")"
/usr/bin/python3 run_sweep.py "$@"
/usr/bin/python3 run_fig3.py --load grip "$@"
/usr/bin/python3 run_fig3.py --load traction "$@"
