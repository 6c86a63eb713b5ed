"""tools/dlsm_cracks.py's readings on synthetic damage maps (no LAMMPS): the cracks that leave a
hole, their reach, branching and whether they link two holes, as examples/blast_plate reads
them for the paper's Figs. 16-17. Each map is a square grid of spacing D with damage 1/3 (two
of the triangular lattice's six bonds broken, a crack face) on the particles within 0.75 D of
drawn crack lines, 0 elsewhere; the expected numbers are those of the drawing."""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
import dlsm_cracks  # noqa: E402

D = 1.0e-3
R = 5.0e-3          # hole radius
FACE = 1.0 / 3.0    # damage of a crack face's particles


def grid(half=0.12):
    g = np.arange(-round(half / D), round(half / D) + 1) * D
    X, Y = np.meshgrid(g, g)
    return X.ravel(), Y.ravel()


def segment(X, Y, a, b):
    """Particles within 0.75 D of the segment from a to b."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    u = b - a
    s = np.clip(((X - a[0]) * u[0] + (Y - a[1]) * u[1]) / (u @ u), 0.0, 1.0)
    return np.hypot(X - a[0] - s * u[0], Y - a[1] - s * u[1]) <= 0.75 * D


def hole_map(centre, rays, X, Y, v):
    """Rays (angle in degrees, length from the wall) drawn from the wall of a hole at centre;
    the hole's particles removed afterwards by the caller's mask."""
    for angle, length in rays:
        e = np.array([math.cos(math.radians(angle)), math.sin(math.radians(angle))])
        v[segment(X, Y, np.add(centre, R * e), np.add(centre, (R + length) * e))] = FACE
    return v


def outside(X, Y, centres):
    keep = np.ones(len(X), bool)
    for c in centres:
        keep &= np.hypot(X - c[0], Y - c[1]) > R
    return keep


def test_rays_counted_with_their_reach():
    """Six rays of different lengths (the star of a homogeneous triangular lattice): six
    cracks, each reach within a spacing of the drawn length, none branched."""
    X, Y = grid()
    lengths = [0.03, 0.045, 0.06, 0.035, 0.05, 0.07]
    v = hole_map((0, 0), zip(range(0, 360, 60), lengths), X, Y, np.zeros(len(X)))
    keep = outside(X, Y, [(0, 0)])
    (hole,), linked = dlsm_cracks.analyse(X[keep], Y[keep], v[keep], [(0, 0, R)], D, core=3.0)
    assert hole["count"] == 6
    assert len(hole["reaches"]) == 6 and hole["branched"] == 0
    assert np.allclose(sorted(hole["reaches"]), sorted(lengths), atol=D)
    assert linked == []
    # the arcs' directions at 20 mm: the drawn angles, within the digital line's half width
    # seen from 20 mm, atan(0.75 D / 20 mm) = 2.1 degrees
    angles = sorted(math.degrees(a) % 360 for a in
                    dlsm_cracks.arc_angles(X[keep], Y[keep], v[keep], (0, 0), 0.02, D))
    assert np.allclose(angles, range(0, 360, 60), atol=2.2)


def test_short_rays_and_stray_breaks_are_not_cracks():
    """A ray that ends inside the core (3 R) and isolated single broken bonds (damage 1/6,
    below the threshold) are not counted."""
    X, Y = grid()
    v = hole_map((0, 0), [(0, 0.04), (90, 0.008)], X, Y, np.zeros(len(X)))
    rng = np.random.default_rng(3)
    stray = rng.choice(np.flatnonzero(v == 0), 300, replace=False)
    v[stray] = 1.0 / 6.0
    keep = outside(X, Y, [(0, 0)])
    (hole,), _ = dlsm_cracks.analyse(X[keep], Y[keep], v[keep], [(0, 0, R)], D, core=3.0)
    assert hole["count"] == 1 and len(hole["reaches"]) == 1
    assert abs(hole["reaches"][0] - 0.04) <= D


def test_a_fork_is_branched_and_crossings_grow():
    """One ray that forks 20 mm from the wall into two arms 60 degrees apart: one crack system,
    branched; one crossing at the core radius, two beyond the fork."""
    X, Y = grid()
    v = np.zeros(len(X))
    fork = (R + 0.02, 0.0)
    v[segment(X, Y, (R, 0), fork)] = FACE
    for a in (30, -30):
        e = (math.cos(math.radians(a)), math.sin(math.radians(a)))
        v[segment(X, Y, fork, (fork[0] + 0.04 * e[0], fork[1] + 0.04 * e[1]))] = FACE
    keep = outside(X, Y, [(0, 0)])
    (hole,), _ = dlsm_cracks.analyse(X[keep], Y[keep], v[keep], [(0, 0, R)], D, core=3.0)
    assert hole["count"] == 1 and hole["branched"] == 1
    assert list(hole["crossings"].values()) == [1, 2, 2]


def test_linked_holes():
    """Two holes 100 mm apart: linked when a crack runs from one wall to the other, not when
    the same crack stops 3 spacings short of the second wall; either way each hole's crack
    reaches only to the midline (its part of the plate: 45 mm from the wall)."""
    X, Y = grid()
    centres = [(-0.05, 0.0), (0.05, 0.0)]
    keep = outside(X, Y, centres)
    holes = [(cx, cy, R) for cx, cy in centres]
    for gap, expect in ((0.0, [(0, 1)]), (3 * D, [])):
        v = np.zeros(len(X))
        v[segment(X, Y, (-0.05 + R, 0.0), (0.05 - R - gap, 0.0))] = FACE
        result, linked = dlsm_cracks.analyse(X[keep], Y[keep], v[keep], holes, D, core=3.0)
        assert linked == expect
        assert result[0]["count"] == 1
        assert abs(result[0]["longest"] - 0.045) <= D
