"""examples/toughness (paper Section 3.2, Table 1): the geometry factors that turn peak loads into
K_Ic, and the specimens' inputs, on reduced versions (coarse FE meshes, 2 mm particles).

Facts asserted:
- fe_crack.py's energy release rate is Griffith's: the central crack in a strip against
  Feddersen's width correction, after the h -> 0 extrapolation;
- its cracked Brazilian disc tends to Atkinson's small-crack limit (N_I -> 1: the crack sees
  the centre's uniform tension 2P / (pi D B));
- its SCB factor agrees with the ISRM formula (a fit to finite elements);
- in.cnbd's chevron notch cuts exactly the bonds whose segments cross the chevron (counted
  here from the lattice), and refuses the settings it does not support;
- the critical loads are quasi-static: a quarter of the loading speed moves the SCB's and the
  CSTBD's by less than 1 %.
"""
import math
import sys

import numpy as np
import pytest

from lmp import ROOT, run, run_ok

EXAMPLE = ROOT / "examples" / "toughness"
sys.path.insert(0, str(EXAMPLE))
import fe_crack  # noqa: E402
import run_toughness  # noqa: E402


def test_fe_griffith_crack():
    # strip 20 wide, 40 high, crack 2a = 4: Feddersen's sqrt(sec(pi a / W)) = 1.0254, within
    # 0.3 % of the exact long-strip factor at 2a/W = 0.2; the strip's finite height (H = 2 W)
    # changes it by less than 0.1 %. Meshes of a/8 and a/16 cells, extrapolated.
    y, change = fe_crack.extrapolated(lambda h: fe_crack.y_griffith(20.0, 40.0, h, 2.0), 0.25)
    ref = fe_crack.feddersen(2.0, 20.0)
    assert change < 0.03 * ref                    # the meshes are in the converging range
    assert y == pytest.approx(ref, rel=5e-3)


def test_fe_cracked_disc_small_crack_limit():
    # a / R = 0.1: Atkinson's N_I = 1 + O((a/R)^2), the correction about 0.5 % (the series'
    # second coefficient, 0.5, times 0.01); bound 2 %
    R, a = 15.0, 1.5
    y, _ = fe_crack.extrapolated(lambda h: fe_crack.y_brazilian(R, h, a), 0.1875)
    n_i = y / math.sqrt(2 * (a / R) / math.pi)
    assert n_i == pytest.approx(1.0, abs=0.02)


def test_fe_scb_against_isrm():
    # the ISRM polynomial (Kuruppu et al. 2014) fits finite-element factors over s/2R 0.5-0.8,
    # a/R 0.2-0.6; the toughness SCB (a/R 0.5, s/2R 0.8) is at the corner of that range: 3 %
    y, _ = fe_crack.extrapolated(lambda h: fe_crack.y_scb(15.0, h, 7.5, 24.0), 0.375)
    assert y == pytest.approx(run_toughness.fe_crack_isrm(), rel=0.03)


def test_fe_mixity_against_the_energy_split():
    """fe_crack.mixity reads phi = atan2(K_II, K_I) from the faces' displacements; checked by
    energies alone. A central crack (a 2) in a square plate (10) under uniform sigma_xx
    (symmetric about the crack on the mirrored mesh: K_II = 0) and sigma_xy (antisymmetric:
    K_I = 0): each case's compliance gives its K, their sum has G_A + G_B (no cross term),
    and its faces must give phi = atan2(sqrt(G_B), sqrt(G_A)) within mixity's own bound. The
    plate is small (a / W 0.4) so that phi turns along the faces as in the SCB; cells of a / 64
    and a / 128, as for the SCB's factors (a / 66 and a / 132)."""
    a, h = 2.0, 0.03125

    def plate(tension, shear):
        return lambda hh: fe_crack.strip(5.0, 5.0, hh, tension, shear, mirrored=True)
    g = {}
    for case, load in (("A", (1.0, 0.0)), ("B", (0.0, -1.0))):
        g[case] = fe_crack.extrapolated(
            lambda hh, load=load: fe_crack.energy_release(plate(*load)(hh), a, hh, 2), h)[0]
    ref = math.atan2(math.sqrt(g["B"]), math.sqrt(g["A"]))
    phi, bound = fe_crack.mixity(plate(1.0, -1.0), a, h, (0.05 * a, 0.25 * a))
    print(f"phi {math.degrees(phi):.3f} energies {math.degrees(ref):.3f} "
          f"bound {math.degrees(bound):.3f} degrees")
    assert 0 < bound < math.radians(1.0)              # the profile has converged to a degree
    assert abs(phi - ref) <= bound


def test_fe_inclined_scb_at_beta_zero_is_the_scb():
    """The turned-grid SCB with its supports as statically balanced loads, at beta = 0: the
    mirrored mesh makes the problem symmetric (Y_II = 0 to round-off) and Y_I is y_scb's
    (supports held, unmirrored mesh) within the extrapolations' bounds."""
    yi, yii, bound = fe_crack.y_scb_mixed(15.0, 0.375, 7.5, 24.0, 0.0)
    y, change = fe_crack.extrapolated(lambda h: fe_crack.y_scb(15.0, h, 7.5, 24.0), 0.375)
    assert abs(yii) < 1e-9 * yi
    assert abs(yi - y) <= bound + change


def chevron_bonds(d, R, t, xoff, a0, a1):
    """The bonds of the 18-neighbour sc lattice (sites at (i + 1/2) d inside the disc of radius
    R, z in (0, t)) whose segments cross the plane x = xoff inside the chevron |y| < a(z),
    a = a1 at the faces and a0 at mid-thickness, linear between."""
    n = int(R / d) + 2
    ax = (np.arange(-n, n) + 0.5) * d
    zs = (np.arange(int(round(t / d))) + 0.5) * d
    sites = {(i, j, k) for i in range(2 * n) for j in range(2 * n) for k in range(len(zs))
             if ax[i] ** 2 + ax[j] ** 2 < R * R}
    count = 0
    for (i, j, k) in sites:
        if not ax[i] < xoff < ax[i] + d:
            continue
        for dj in (-1, 0, 1):
            for dk in (-1, 0, 1):
                if dj and dk:
                    continue                          # (1, 1, 1) is beyond the bond distance
                if (i + 1, j + dj, k + dk) not in sites:
                    continue
                s = (xoff - ax[i]) / d
                y = ax[j] + s * dj * d
                z = zs[k] + s * dk * d
                half = a0 + (a1 - a0) * abs(2 * z / t - 1)
                count += abs(y) < half
    return count


def test_chevron_notch_cuts_the_chevron(tmp_path):
    d, layers = 0.002, 6
    _, var = run_toughness.variables("CCNBD", d)
    var = {**var, "maxdisp": 1e-6}
    head = "".join(f"variable {k} index {v}\n" for k, v in var.items())
    out = run_ok(head + (ROOT / "examples/cnbd/in.cnbd").read_text(), np=2,
                 workdir=tmp_path).output
    cut = int(out.split("dlsm_crack polygon: ")[1].split()[0])
    expect = chevron_bonds(d, 0.5 * var["D"], layers * d, 0.1 * d, var["a0"], 0.5 * var["a2"])
    assert expect > 0
    assert cut == expect


@pytest.mark.parametrize("bad, message", [
    ({"lattice": "hex"}, "needs lattice sc"),
    ({"beta": 30}, "needs cracks 1, beta 0"),
    ({"a0": 0.009}, "needs cracks 1, beta 0 and a0 < a2/2"),
    ({"a0": -0.001}, "need layers >= 1, hole >= 0, a0 >= 0"),
    ({"hole": -0.001}, "need layers >= 1, hole >= 0, a0 >= 0"),
])
def test_chevron_refuses_what_it_does_not_support(tmp_path, bad, message):
    _, var = run_toughness.variables("CCNBD", 0.002)
    var = {**var, "maxdisp": 1e-6, **bad}
    head = "".join(f"variable {k} index {v}\n" for k, v in var.items())
    r = run(head + (ROOT / "examples/cnbd/in.cnbd").read_text(), np=1, workdir=tmp_path)
    assert r.rc != 0
    assert message in r.output


@pytest.mark.parametrize("test", ["SCB", "CSTBD"])
def test_critical_load_is_quasi_static(tmp_path, test):
    # at 2 mm: the critical load (the largest quasi-static load before the first fall) at the
    # example's speed and at a quarter of it; measured 0.1 % apart, bound 1 %. (The raw
    # maximum of the SCB's pin load is not: its first break's transient adds 8 % at 0.04 m/s
    # and 1.6 % at 0.01.)
    d = 0.002
    loads = []
    for scale in (1, 0.25):
        script, var = run_toughness.variables(test, d)
        var = {**var, "vload": run_toughness.VLOAD * scale, "maxdisp": 6e-4}
        if script == "cnbd":
            var["every"] = 100000                        # few damage snapshots
        work = tmp_path / f"v{scale}"
        work.mkdir()
        head = "".join(f"variable {k} index {v}\n" for k, v in var.items())
        text = (ROOT / f"examples/{script}/in.{script}").read_text()
        run_ok(head + text, np=2, workdir=work, timeout=600)
        x, load, broken = run_toughness.curve_of(test, work)
        window = run_toughness.window_of(test, x, d, var["vload"])
        k, fell, _ = run_toughness.critical_load(x, load, broken, window)
        assert fell
        loads.append(load[k])
    assert loads[1] == pytest.approx(loads[0], rel=0.01)
