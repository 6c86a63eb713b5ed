"""Regression of examples/central_crack at 1 mm, 2a/W = 0.5: K_I from the spring displacements
(tools/dlsm_sif.py, the paper's 10th/15th-particle extrapolation) against Tada's handbook
factor (0.1 % accurate). The paper bounds the error of this extrapolation on a lattice by 5 %
(its Appendix); measured +3.7 % here. K_II vanishes by symmetry up to the stagger of the
triangular lattice's face rows (measured 2.4 % of K_I, bounded by 5 %)."""
import sys
import tempfile

from lmp import LMP, ROOT

sys.path.insert(0, str(ROOT / "examples" / "central_crack"))
from run_sweep import run_one, tada  # noqa: E402


def test_mode_one_sif_against_handbook():
    with tempfile.TemporaryDirectory() as work:
        ki, kii = run_one(LMP, 0.001, 0.5, work)
    assert abs(ki / tada(0.5) - 1) < 0.05, (ki, tada(0.5))
    assert abs(kii) < 0.05 * ki
