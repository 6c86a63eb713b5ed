"""Regression of examples/crack_arrest: a crack loaded to just below initiation runs through
the plate when the displacement is held or unloaded too slowly, and arrests when it is
unloaded fast enough (paper Fig. 5, points 4 to 7)."""
import numpy as np
import pytest

from lmp import ROOT, run_ok

EXAMPLE = ROOT / "examples" / "crack_arrest" / "in.crack_arrest"
HALF_WIDTH, A0, NSTAR = 0.05, 0.02, 500


def history(mode, vback="0.5"):
    script = EXAMPLE.read_text()
    r = run_ok(f"variable mode index {mode}\nvariable vback index {vback}\n" + script)
    t, u, half, broken = np.loadtxt(r.workdir / f"crack_{mode}{vback}.txt", unpack=True)
    return t, half


@pytest.fixture(scope="module")
def hold():
    return history("hold")


def test_no_growth_before_ustar(hold):
    # stage 1 stops before initiation: the half-length is the cut crack's, 20 mm (up to the
    # particle rows next to the cut tip)
    t, half = hold
    stage1 = half[: NSTAR // 10]
    assert np.all(np.abs(stage1 - A0) < 1.5e-3)


def test_hold_runs_through(hold):
    # no work is done after U*, yet the stored energy drives the crack to the plate's edge
    t, half = hold
    assert half[-1] > HALF_WIDTH - 1.5e-3


def test_unloading_arrests():
    # unloading to zero displacement at 0.5 m/s stops the crack well inside the plate, and it
    # stays there over the last third of the run
    t, half = history("unload", "0.5")
    assert A0 + 5e-3 < half[-1] < HALF_WIDTH - 5e-3
    last = half[2 * len(half) // 3:]
    assert last.max() - last.min() < 1.5e-3


def test_slow_unloading_does_not_arrest():
    # unloading at 0.1 m/s (U* back to zero over all of stage 2) takes energy out too slowly:
    # the crack still reaches the plate's edge (the paper's point 7), where 0.5 m/s stops it
    t, half = history("unload", "0.1")
    assert half[-1] > HALF_WIDTH - 1.5e-3
