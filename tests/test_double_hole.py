"""Regression of examples/double_hole (the paper's Figs. 18-19) at reduced spacings: the plate's
elastic stiffness does not depend on how the triangular lattice is turned (plane-stress
isotropy), is the same on 1 and 2 ranks, and at 0.0625 mm the first bonds to break are at the
tips of the pre-cut edge cracks, not at the holes."""
import re
import sys

import numpy as np
import pytest

from lmp import ROOT, run_example

sys.path.insert(0, str(ROOT / "tools"))
from dlsm_pattern import snapshots  # noqa: E402

EXAMPLE = ROOT / "examples" / "double_hole" / "in.double_hole"
POT = ROOT / "potentials" / "rock.dlsm"
CRACK_TIPS = ((0.001, 0.00285), (0.019, 0.00715))   # in.double_hole's edge cracks (m)

# after the pull, the grips held where they are and the plate relaxed by fix dlsm/damp to
# its static state (3000 steps: the load then changes by 1e-5 per 200 steps)
HOLD = """
print "OPENING $(v_opening)"
fix pullt top move linear NULL 0 NULL units box
fix pullb bot move linear NULL 0 NULL units box
run 3000
print "STATIC $(v_load) $(bound(top,ymin)) $(bound(bot,ymax))"
"""


def static(np_=1, **variables):
    """Static load (N per mm of thickness) at an opening of 0.8 um, below the first break
    (1.25 um at 0.125 mm), the opening and the grips' distance (m)."""
    r = run_example(EXAMPLE, np_, HOLD, **{"d": 1.25e-4, "rate": 2.5, "strain": 8e-5,
                                          "potfile": POT, "name": "t", **variables})
    opening = float(re.search(r"^OPENING (\S+)", r.output, re.M).group(1))
    load, top, bot = map(float, re.search(r"^STATIC (\S+) (\S+) (\S+)", r.output, re.M).groups())
    o, _, broken = np.loadtxt(r.workdir / "double_hole_t.txt", unpack=True)
    assert broken[-1] == 0
    return load, opening, top - bot


@pytest.fixture(scope="module")
def regular():
    return [static(np_) for np_ in (1, 2)]


def test_stiffness_does_not_depend_on_the_lattice_turn(regular):
    """Plane-stress elasticity of the triangular lattice is isotropic (6-fold symmetry), so
    the lattice turned 90 degrees is the same plate: its stiffness load x (grip distance) /
    opening agrees within 1 % (measured 0.3 %; the rest is how the lattice's rows meet the
    edges and holes, O(d / L)). The grip distance is corrected for: the rows of the two lattices
    end 9.85 and 9.94 mm apart in this 10 mm plate, a 0.9 % difference of the raw loads."""
    k = [load * length / opening for load, opening, length in (regular[0], static(turn=1))]
    assert abs(k[1] / k[0] - 1) < 0.01, k


def test_elastic_plate_same_static_state_on_two_ranks(regular):
    """The static state is unique (linear elasticity), so 1 and 2 ranks reach the same load;
    not bit for bit: fix dlsm/damp's sgn(v) turns the other order of force sums (round-off)
    into differences of 1e-3 of the load within 600 steps of the pull, which fade as the plate
    comes to rest (measured 1e-4 at the end of the hold, where the load still changes by 1.5e-4
    per 1000 steps). Asserted: 5e-4, three times the unconverged rest."""
    one, two = regular
    assert one[0] == pytest.approx(two[0], rel=5e-4)


def test_pre_cut_cracks_break_first():
    """A crack tip on the lattice concentrates the stress by about 1.12 sqrt(a / d) (an edge
    crack's K over the stress half a spacing from its tip): 4.5 for these 1 mm cracks at
    d = 0.0625 mm, above the holes' concentration of about 3, so the first bonds to break lie
    at the two tips (within 3 spacings), at an opening of 0.9 um (the holes' sides break at
    1.25 um). Run to 1.0 um."""
    d = 6.25e-5
    r = run_example(EXAMPLE, 1, "", d=d, rate=2.5, strain=1.0e-4, every=100, potfile=POT,
                    name="t")
    o, load, broken = np.loadtxt(r.workdir / "double_hole_t.txt", unpack=True)
    assert broken[-1] > 0
    frames = [(cols, rows) for _, cols, rows in snapshots(str(r.workdir / "dump.t"))]
    cols = frames[0][0]
    ids, x, y, dmg = (cols.index(c) for c in ("id", "x", "y", "c_dmg"))
    before = dict(zip(frames[0][1][:, ids], frames[0][1][:, dmg]))    # the pre-cut cracks
    # the first snapshot in which a particle's damage grew: where are those particles?
    for _, rows in frames[1:]:
        grew = np.array([dmg_ > before.get(i, 0.0) for i, dmg_ in zip(rows[:, ids], rows[:, dmg])])
        if grew.any():
            break
    assert grew.any()
    xy = rows[grew][:, [x, y]]
    near = np.min([np.hypot(xy[:, 0] - cx, xy[:, 1] - cy) for cx, cy in CRACK_TIPS], axis=0)
    assert np.all(near < 3 * d), near.max() / d
    for cx, cy in CRACK_TIPS:          # both tips
        assert np.any(np.hypot(xy[:, 0] - cx, xy[:, 1] - cy) < 3 * d)
