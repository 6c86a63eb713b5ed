"""Regressions of examples/central_crack.

1. in.central_crack at 1 mm, 2a/W = 0.5: K_I from the spring displacements (tools/dlsm_sif.py,
   the paper's 10th/15th-particle extrapolation, tip at the first intact bond) against Tada's
   handbook factor (0.1 % accurate). Bound 3 %, the target of the validation (measured +2.0 %
   here; +1.8..2.8 % over 2a/W = 0.4..0.8 at 1 mm, +0.7..0.9 % at 0.5 mm, run_sweep.py). K_II
   vanishes by symmetry up to the glide symmetry of the triangular lattice's face rows
   (measured 2.4 % of K_I, bounded by 5 %).
2. in.fig3, the paper's Fig. 3 set-up with the top displaced (grip): K_I and U_cod-tip
   normalised by their 80 mm values against Table A2. The paper's own DLSM values lie within
   2 % of its ANSYS ones; the same 2 % bound here (measured within 1.1 %).
3. in.fig3 under the tension its text describes (traction), in absolute numbers: K_I of the
   two-layer plate with surface mirror against plane-stress finite elements of the same plate
   (fe_reference.py, independent of the package), both through the paper's 10th/15th-point
   extrapolation, so that its bias on this geometry (+1.6 % at 2a = 40 mm against the FE
   energy release rate) is in both. Bound 3 %, the issue's target at 1 mm (measured +2.4 %
   against FE at h = 0.5 mm, the mesh of this test, +1.8 % at h = 0.25 mm, which is 0.6 %
   higher). Without the correction the plate is off by more than 10 %.
4. fe_reference.py itself, on a case with a handbook value: the long strip of the handbook case
   (W = 100 mm, H = 300 mm, 2a/W = 0.5) at h = 1 mm gives Tada's K_I to -0.78 % (-0.38 % at
   h = 0.5 mm); bound 1.5 %."""
import sys
import tempfile

from lmp import LMP, ROOT

sys.path.insert(0, str(ROOT / "examples" / "central_crack"))
from run_fig3 import normalised_table, run_fig3  # noqa: E402
from run_sweep import run_one, tada  # noqa: E402
import fe_reference  # noqa: E402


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


def test_fig3_traction_in_absolute_numbers():
    d, a2 = 0.001, 0.04
    _, r, V = fe_reference.solve(0.1, 0.1 - d, 0.5e-3, a2)
    k_fe = fe_reference.extrapolated(r, V, d)
    (_, k_mirror, _), = run_fig3(LMP, d, "traction", cracks=(a2,), surface="mirror")
    (_, k_none, _), = run_fig3(LMP, d, "traction", cracks=(a2,))
    assert abs(k_mirror / k_fe - 1) < 0.03, (k_mirror, k_fe)
    assert abs(k_none / k_fe - 1) > 0.10, (k_none, k_fe)


def test_fe_reference_against_handbook():
    # the strip is fixed at its bottom instead of pulled at both ends: 150 mm from the crack,
    # the far field is the uniform tension of Tada's infinitely long strip
    a2w = 0.5
    k, _, _ = fe_reference.sif(0.1, 0.3, 1e-3, a2w * 0.1)
    assert abs(k / tada(a2w) - 1) < 0.015, (k, tada(a2w))
