"""Regressions of examples/central_crack.

1. in.central_crack at 1 mm, 2a/W = 0.5: K_I from the spring displacements (tools/dlsm_sif.py,
   the paper's 10th/15th-particle extrapolation, tip at the first intact bond) against Tada's
   handbook factor (0.1 % accurate). Bound 3 %, the target of the validation (measured +2.0 %
   here; +1.8..2.8 % over 2a/W = 0.4..0.8 at 1 mm, +0.7..0.9 % at 0.5 mm, run_sweep.py). K_II
   vanishes by symmetry up to the glide symmetry of the triangular lattice's face rows
   (measured 2.4 % of K_I, bounded by 5 %).
2. in.fig3, the paper's Fig. 3 set-up with the top displaced (grip): K_I and U_cod-tip
   normalised by their 80 mm values against Table A2. The paper's own DLSM values lie within
   2 % of its ANSYS ones; the same 2 % bound here (measured within 1.1 %)."""
import sys
import tempfile

from lmp import LMP, ROOT

sys.path.insert(0, str(ROOT / "examples" / "central_crack"))
from run_fig3 import normalised_table, run_fig3  # noqa: E402
from run_sweep import run_one, tada  # noqa: E402


def test_mode_one_sif_against_handbook():
    with tempfile.TemporaryDirectory() as work:
        ki, kii = run_one(LMP, 0.001, 0.5, work)
    assert abs(ki / tada(0.5) - 1) < 0.03, (ki, tada(0.5))
    assert abs(kii) < 0.05 * ki


def test_fig3_trend_against_table_a2():
    rows = run_fig3(LMP, 0.001, "grip", cracks=(0.04, 0.06, 0.08))
    ref = normalised_table(1.0)
    k80, u80 = rows[-1][1], rows[-1][2]
    for a2, ki, u in rows[:-1]:
        k_ansys, _, u_dlsm = ref[round(a2 * 1e3)]
        assert abs(ki / k80 / k_ansys - 1) < 0.02, (a2, ki / k80, k_ansys)
        assert abs(u / u80 / u_dlsm - 1) < 0.02, (a2, u / u80, u_dlsm)
