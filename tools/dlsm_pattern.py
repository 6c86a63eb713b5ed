"""Crack patterns from LAMMPS dumps of DLSM runs: damaged particles coloured by their damage.

    /usr/bin/python3 dlsm_pattern.py DUMP OUT.png [--steps S1 S2 ...] [--column c_dmg]
                                     [--d SPACING] [--title TEXT]

DUMP is a LAMMPS text dump (`dump custom ... id x y z c_dmg`) with one or more snapshots, in
one file or as a wildcard pattern (dump.scb.*); it may hold only the damaged particles
(`dump_modify thresh c_dmg > 0`). Each panel shows one snapshot in the x-y plane: for a body
several particles thick, a column of particles is drawn with the largest damage along z.
Without --steps the last snapshot is drawn.

As a module: `snapshots(path)` yields (step, columns, rows) (`snapshot_steps(path)` lists
the steps without parsing them, `snapshots(path, steps)` parses only those) and
`damage_map(rows, columns)` gives x, y and the damage of the particles, reduced over z;
`crack_start(path, tip)` finds where the damage first grew and `kink_angle(x, y, v, tip,
direction, d)` the direction in which a crack leaves a notch's tip.
"""
import argparse
import glob

from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("numpy", "matplotlib", "scipy")

import numpy as np  # noqa: E402

from dlsm_sif import SIFError, dump_steps, read_dump_frames


def _open_all(path):
    files = sorted(glob.glob(path), key=lambda p: (len(p), p)) if any(c in path for c in "*?[") \
        else [path]
    if not files:
        raise SystemExit(f"dlsm_pattern: no dump file matches {path}")
    return files


def snapshots(path, steps=None):
    """Yield (step, column names, rows as a 2-D float array) for every snapshot of a LAMMPS
    text dump (or of the files a wildcard pattern names, in step order); read by
    dlsm_sif.read_dump_frames. With steps (a set of steps), only those snapshots are parsed
    and yielded (see snapshot_steps)."""
    for name in _open_all(path):
        for step, cols in read_dump_frames(name, steps):
            names = list(cols)
            rows = np.column_stack([np.asarray(cols[c], dtype=float) for c in names]) \
                if names else np.zeros((0, 0))
            yield step, names, rows.reshape(-1, len(names))


def snapshot_steps(path):
    """The steps of the snapshots `snapshots(path)` yields, in its order, without parsing
    them: to pick a few snapshots of a large run and parse only those."""
    return [s for name in _open_all(path) for s in dump_steps(name)]


def damage_map(rows, columns, column="c_dmg", spacing=None):
    """x, y and damage of the particles of one snapshot, the largest damage of each column of
    particles along z (particles whose x and y agree to a quarter of the spacing)."""
    try:
        ix, iy, iv = (columns.index(c) for c in ("x", "y", column))
    except ValueError:
        raise SystemExit(f"dlsm_pattern: the dump needs columns x, y and {column} "
                         f"(it has {' '.join(columns)})")
    if len(rows) == 0:
        return np.zeros(0), np.zeros(0), np.zeros(0)
    x, y, v = rows[:, ix], rows[:, iy], rows[:, iv]
    if spacing is None:
        return x, y, v
    key = np.round(np.c_[x, y] / (0.25 * spacing)).astype(np.int64)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.ravel()
    vmax = np.full(len(first), -np.inf)
    np.maximum.at(vmax, inverse, v)
    return x[first], y[first], vmax


def damage_growth(path, column="c_dmg"):
    """Yield (step, x, y, growth) for every snapshot of `path` (a dump or a wildcard pattern,
    as `snapshots`, or a list of snapshots already read by it) after the first: each particle's
    damage minus its damage in the first snapshot, matched by id (the bonds a run's set-up cut,
    such as a notch's, do not count as cracking)."""
    first = None
    for step, columns, rows in (snapshots(path) if isinstance(path, str) else path):
        try:
            ii, ix, iy, iv = (columns.index(c) for c in ("id", "x", "y", column))
        except ValueError:
            raise SystemExit(f"dlsm_pattern: the dump needs columns id, x, y and {column} "
                             f"(it has {' '.join(columns)})")
        ids = rows[:, ii].astype(np.int64)
        if first is None:
            first = dict(zip(ids, rows[:, iv]))
            continue
        ref = np.array([first.get(i, 0.0) for i in ids])
        yield step, rows[:, ix], rows[:, iy], rows[:, iv] - ref


def crack_start(path, tip, column="c_dmg"):
    """Where a run's cracking started: in the first snapshot of `path` (as damage_growth's,
    the first snapshot being the reference) where some particle's
    damage has grown (damage_growth), the centroid of those particles in x-y. Returns (step,
    centroid, its distance from `tip`, the number of those particles, their largest distance
    from the centroid), or None if the damage never grows. The snapshots' interval bounds how
    early the start is seen: a start that spread before the snapshot shows as a large spread."""
    tip = np.asarray(tip, dtype=float)
    for step, x, y, grown in damage_growth(path, column):
        hit = grown > 0
        if hit.any():
            pts = np.c_[x[hit], y[hit]]
            centre = pts.mean(axis=0)
            return (step, centre, float(np.hypot(*(centre - tip))), int(hit.sum()),
                    float(np.max(np.hypot(*(pts - centre).T))))
    return None


def kink_angle(x, y, v, tip, direction, d, ring=(2.0, 6.0), threshold=0.25):
    """The direction in which a crack leaves a notch: the median direction, seen from the tip,
    of the particles with damage >= threshold whose distance from `tip` lies in `ring` (in
    spacings d), minus the notch's own direction `direction` (degrees in the x-y plane, from its
    mouth to its tip). Degrees in [-180, 180), counter-clockwise positive, as mts_angle in
    dlsm_sif measures it in the frame of the crack. Returns (angle, particles in the ring); the
    angle is None when the ring has no damaged particle. The lattice draws a crack as a band
    a few particles wide, so one reading is good to some 10 degrees (its particles' spread)."""
    tip = np.asarray(tip, dtype=float)
    dx, dy = np.asarray(x) - tip[0], np.asarray(y) - tip[1]
    r = np.hypot(dx, dy)
    sel = (np.asarray(v) >= threshold) & (r >= ring[0] * d) & (r <= ring[1] * d)
    if not sel.any():
        return None, 0
    rel = np.degrees(np.arctan2(dy[sel], dx[sel])) - direction
    rel = (rel + 180.0) % 360.0 - 180.0        # relative to the notch, in [-180, 180)
    return float(np.median(rel)), int(sel.sum())


def draw(ax, x, y, v, spacing, vmax=None, cmap="inferno_r"):
    """Particles as squares of side `spacing` (in data units), coloured by v."""
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Rectangle
    patches = [Rectangle((xi - 0.5 * spacing, yi - 0.5 * spacing), spacing, spacing)
               for xi, yi in zip(x, y)]
    pc = PatchCollection(patches, cmap=plt.get_cmap(cmap), linewidths=0)
    pc.set_array(np.asarray(v))
    pc.set_clim(0, vmax if vmax else max(float(np.max(v)) if len(v) else 1.0, 1e-12))
    ax.add_collection(pc)
    ax.set_aspect("equal")
    return pc


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dump")
    ap.add_argument("png")
    ap.add_argument("--steps", type=int, nargs="*", help="snapshots to draw (default: last)")
    ap.add_argument("--column", default="c_dmg")
    ap.add_argument("--d", type=float, default=None,
                    help="particle spacing (default: from the snapshot's nearest neighbours)")
    ap.add_argument("--title", default="")
    args = ap.parse_args()

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    try:
        want = args.steps
        if want is None:
            found = snapshot_steps(args.dump)
            if not found:
                raise SystemExit(f"dlsm_pattern: no snapshot in {args.dump}")
            want = [found[-1]]
        frames = {step: (columns, rows) for step, columns, rows in snapshots(args.dump, set(want))}
    except SIFError as e:
        raise SystemExit(f"dlsm_pattern: {e}")
    missing = sorted(set(args.steps or []) - set(frames))
    if missing:
        raise SystemExit(f"dlsm_pattern: no snapshot of step(s) {missing} in {args.dump}")
    fig, axes = plt.subplots(1, len(frames), figsize=(4 * len(frames), 4), squeeze=False)
    for ax, (step, (columns, rows)) in zip(axes[0], sorted(frames.items())):
        d = args.d or nearest_spacing(rows, columns)
        x, y, v = damage_map(rows, columns, args.column, d)
        pc = draw(ax, x, y, v, d, vmax=1.0)
        ax.autoscale_view()
        ax.set_title(f"{args.title} step {step}".strip(), fontsize=9)
    fig.colorbar(pc, ax=axes[0].tolist(), shrink=0.8, label=args.column)
    fig.savefig(args.png, dpi=120, bbox_inches="tight")
    print(f"dlsm_pattern: {len(frames)} snapshot(s) -> {args.png}")


def nearest_spacing(rows, columns):
    """The median distance from a particle to its nearest neighbour in x-y (a guess of the
    lattice spacing when it is not given)."""
    from scipy.spatial import cKDTree
    ix, iy = columns.index("x"), columns.index("y")
    pts = rows[:, [ix, iy]]
    if len(pts) < 2:
        return 1.0
    dist, _ = cKDTree(pts).query(pts, k=2)
    return float(np.median(dist[:, 1][dist[:, 1] > 0]))


if __name__ == "__main__":
    main()
