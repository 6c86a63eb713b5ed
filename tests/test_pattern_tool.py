"""tools/dlsm_pattern.py's crack-path readings on synthetic damage maps (no LAMMPS): where the
damage starts (crack_start) and the direction in which a crack leaves a notch (kink_angle),
as examples/scb/run_modes.py reads them for the paper's Fig. 8."""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
import dlsm_pattern  # noqa: E402

D = 1.0e-3                                   # spacing (m)
HALF_WIDTH = 0.75                            # the drawn crack band's half width (spacings)


def grid(n=40):
    g = np.arange(-n, n + 1) * D
    X, Y = np.meshgrid(g, g)
    return X.ravel(), Y.ravel()


def crack_band(X, Y, tip, angle):
    """Damage 1 on the particles within HALF_WIDTH spacings of the ray from tip at `angle`
    (degrees), 0 elsewhere: a crack as the lattice draws it, a band a particle or two wide."""
    u = np.array([math.cos(math.radians(angle)), math.sin(math.radians(angle))])
    rel = np.c_[X - tip[0], Y - tip[1]]
    along, across = rel @ u, rel @ np.array([-u[1], u[0]])
    return ((along > 0) & (np.abs(across) <= HALF_WIDTH * D)).astype(float)


def test_kink_angle_of_digital_lines():
    """A straight crack drawn as a digital band from a tip anywhere in a lattice cell, at a
    random notch direction and kink (-110 to 110 degrees, both signs: counter-clockwise
    positive, wrapped to [-180, 180)): the reading is within the band's angular half width seen
    from the ring's inner edge, atan(0.75 / 2) = 20.6 degrees, for every line (the median does
    better: measured at most 6.8 degrees over 2000 lines); and the sign is always right."""
    X, Y = grid()
    rng = np.random.default_rng(7)
    bound = math.degrees(math.atan(HALF_WIDTH / 2.0))
    errors = []
    for _ in range(200):
        notch, kink = rng.uniform(-180, 180), rng.uniform(-110, 110)
        tip = rng.uniform(-0.5, 0.5, 2) * D
        v = crack_band(X, Y, tip, notch + kink)
        got, n = dlsm_pattern.kink_angle(X, Y, v, tip, notch, D)
        assert n > 0
        errors.append(abs(got - kink))
        assert abs(kink) < bound or np.sign(got) == np.sign(kink), (notch, kink, got)
    assert max(errors) < bound, max(errors)


def test_kink_angle_without_damage_in_the_ring():
    """Damage only farther than the ring (6 spacings): no reading, not a guess."""
    X, Y = grid()
    v = crack_band(X, Y, (0.0, 0.0), 30.0) * (np.hypot(X, Y) > 7 * D)
    assert dlsm_pattern.kink_angle(X, Y, v, (0.0, 0.0), 0.0, D) == (None, 0)


def write_dump(path, frames):
    """A LAMMPS text dump (id x y z c_dmg) with one snapshot per (step, damage array)."""
    X, Y = grid(10)
    with open(path, "w") as f:
        for step, dmg in frames:
            f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(X)}\n"
                    "ITEM: BOX BOUNDS ss ss ss\n-1 1\n-1 1\n-1 1\nITEM: ATOMS id x y z c_dmg\n")
            for i, (x, y, v) in enumerate(zip(X, Y, dmg)):
                f.write(f"{i + 1} {x:.9g} {y:.9g} 0 {v:.6g}\n")
    return X, Y


def test_crack_start_is_the_first_snapshot_whose_damage_grew(tmp_path):
    """Four snapshots: a notch's cut bonds (damage 0.1 along y = 0, x < 0) from the start,
    unchanged in the second, then three particles around (3 d, 4 d) damaged, then a crack
    through them and elsewhere: the start is the third snapshot, its centroid (3 d, 4 d)
    exactly, 5 d from the origin taken as the tip, spread 1 d (the notch is not cracking);
    with no growth at all, None; and damage_growth is the damage minus the first snapshot's.
    Snapshots read beforehand give the same start as the file."""
    X, Y = grid(10)
    notch = 0.1 * (np.isclose(Y, 0.0) & (X < 0))
    start = (np.isclose(X, 3 * D) & np.isclose(Y, 4 * D)) | \
        (np.isclose(X, 3 * D) & np.isclose(abs(Y - 4 * D), D))
    later = start | np.isclose(Y, -5 * D)
    path = tmp_path / "dump.test"
    write_dump(path, [(0, notch), (50, notch), (100, notch + 0.2 * start),
                      (200, np.maximum(notch, 1.0 * later))])
    step, centre, r, n, spread = dlsm_pattern.crack_start(str(path), (0.0, 0.0))
    assert step == 100 and n == 3
    assert np.allclose(centre, (3 * D, 4 * D), atol=1e-9 * D)
    assert math.isclose(r, 5 * D, rel_tol=1e-9) and math.isclose(spread, D, rel_tol=1e-9)
    read = dlsm_pattern.crack_start(list(dlsm_pattern.snapshots(str(path))), (0.0, 0.0))
    assert read[0] == step and np.array_equal(read[1], centre)    # snapshots read beforehand
    *_, (last, x, y, grown) = dlsm_pattern.damage_growth(str(path))
    assert last == 200 and np.allclose(grown, np.maximum(notch, 1.0 * later) - notch, atol=1e-6)
    none = tmp_path / "dump.none"
    write_dump(none, [(0, notch), (100, notch)])
    assert dlsm_pattern.crack_start(str(none), (0.0, 0.0)) is None


def test_selected_snapshots_are_those_of_the_full_read(tmp_path):
    """Snapshots picked by step (what a figure of a long run reads: two of many) are the full
    read's, value for value, over a wildcard of two files; snapshot_steps lists the steps in
    the order snapshots yields them; a step absent from the dump yields nothing."""
    X, Y = grid(10)
    write_dump(tmp_path / "dump.t.0", [(0, 0.0 * X), (10, 0.1 + 0.0 * X)])
    write_dump(tmp_path / "dump.t.20", [(20, np.abs(X) / D / 10)])
    pattern = str(tmp_path / "dump.t.*")
    full = list(dlsm_pattern.snapshots(pattern))
    assert dlsm_pattern.snapshot_steps(pattern) == [s for s, _, _ in full] == [0, 10, 20]
    picked = list(dlsm_pattern.snapshots(pattern, {10, 20, 30}))
    assert [s for s, _, _ in picked] == [10, 20]
    for (s, columns, rows), (s_full, columns_full, rows_full) in zip(picked, full[1:]):
        assert s == s_full and columns == columns_full and np.array_equal(rows, rows_full)
