"""Cracks around holes in DLSM damage dumps: how many leave each hole, how far they reach,
whether they branch, and whether they link the holes.

    /usr/bin/python3 dlsm_cracks.py DUMP --hole X Y R [--hole X Y R ...] [--step S]
                                   [--d SPACING] [--threshold 0.25] [--json]

DUMP is a LAMMPS text dump with columns x, y and c_dmg (compute dlsm/damage); it may hold only
the damaged particles (`dump_modify thresh c_dmg > 0`). The last snapshot is read unless --step
is given. Positions are used as they are in the dump (current positions: crack openings are a
small fraction of the spacing until the pieces fly apart).

Definitions (d the particle spacing, estimated from the snapshot when --d is not given):
  crack particles  damage >= --threshold (default 0.15: at least one of the six bonds of the
                   2d triangular lattice broken; on the simple cubic lattice a crack face's
                   particles have lost 5 of 18 bonds, 0.28)
  clusters         crack particles linked by distances <= 1.5 d
  a hole's cracks  the clusters with a particle within R + 2 d of the hole's centre; the part
                   of them farther than the core radius rc (default 3 R) from the centre, and
                   nearer to it than to any other hole's centre, falls into connected pieces:
                   each piece that reaches beyond rc + 3 d is one crack system leaving the
                   hole (cracks that branch and join again are one)
  count            the arcs in which a hole's cracks (in its part of the plate, as above)
                   cross the circle of radius rc (the cracks leaving the core), and
                   `crossings`: the same at rc, 2 rc and 4 rc
  reach            a crack's largest distance from the hole's centre, minus R (m)
  branched         a crack crosses some circle about the hole's centre more than once (its
                   particles on that circle fall into separate arcs)
  linked           two holes whose cracks share a cluster

As a module: `analyse(x, y, damage, holes, d, threshold, core)` returns a dict per hole and
the list of linked pairs; `arcs(x, y, centre, radius, d)` counts the arcs in which points
cross a circle and `arc_angles(x, y, damage, centre, radius, d)` gives the crack arcs'
directions; `components(points, link)` labels the clusters of points in any dimension.
"""
import argparse
import json

from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("numpy", "scipy")

import numpy as np  # noqa: E402

LINK = 1.5      # neighbour distance of crack particles, in spacings
WALL = 2.0      # a cluster touches a hole within R + WALL d of its centre
MIN_REACH = 3.0  # a crack reaches beyond the core radius by more than this many spacings


def components(points, link):
    """Connected components of points (n x dim) linked by distances <= link: labels, count."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree
    n = len(points)
    if n == 0:
        return np.zeros(0, dtype=int), 0
    pairs = cKDTree(points).query_pairs(link, output_type="ndarray")
    g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    count, labels = connected_components(g, directed=False)
    return labels, count


def _components(x, y, link):
    return components(np.c_[x, y], link)


def _arc_groups(x, y, centre, radius, d):
    """The angles (radians, sorted) of the points within d of the circle, split into arcs at
    angular gaps wider than LINK d / radius (the last arc continues into the first when no
    gap closes the circle)."""
    r = np.hypot(x - centre[0], y - centre[1])
    sel = np.abs(r - radius) <= d
    if not np.any(sel):
        return []
    a = np.sort(np.arctan2(y[sel] - centre[1], x[sel] - centre[0]))
    gaps = np.diff(np.r_[a, a[0] + 2 * np.pi])
    cut = np.flatnonzero(gaps > LINK * d / radius)
    if len(cut) == 0:
        return [a]      # one arc all round
    a = np.roll(a, -(cut[-1] + 1))     # start after the last gap: no arc straddles the ends
    starts = (cut - cut[-1]) % len(a)
    return np.split(a, np.sort(starts)[1:])


def arcs(x, y, centre, radius, d):
    """Number of separate arcs in which the points within d of the circle (centre, radius)
    lie on it: angular gaps wider than LINK d / radius separate two arcs."""
    return len(_arc_groups(x, y, centre, radius, d))


def arc_angles(x, y, damage, centre, radius, d, threshold=0.15):
    """The direction (radians, -pi to pi) of each arc in which the crack particles (damage >=
    threshold) cross the circle (centre, radius): the circular mean of the arc's points."""
    x, y, damage = (np.asarray(q, dtype=float) for q in (x, y, damage))
    crack = damage >= threshold
    return [float(np.angle(np.mean(np.exp(1j * g))))
            for g in _arc_groups(x[crack], y[crack], centre, radius, d)]


def analyse(x, y, damage, holes, d, threshold=0.15, core=3.0):
    """Cracks of each hole (centre x, centre y, radius) in a damage field: a list of dicts
    (count, crossings, reaches of the crack systems in m, longest, branched) and the linked
    pairs of hole indices."""
    x, y, damage = (np.asarray(a, dtype=float) for a in (x, y, damage))
    crack = damage >= threshold
    cx, cy = x[crack], y[crack]
    labels, _ = _components(cx, cy, LINK * d)
    result, touching = [], []
    for hx, hy, hr in holes:
        r = np.hypot(cx - hx, cy - hy)
        mine = np.unique(labels[r <= hr + WALL * d])
        touching.append(set(mine.tolist()))
        rc = core * hr
        # (crossings, crack systems and reaches: in this hole's part of the plate, the points
        # nearer its centre than any other hole's, so that cracks linking two holes are not
        # counted as reaching through the other one)
        nearest = np.ones(len(cx), bool)
        for ox_, oy_, _ in holes:
            if (ox_, oy_) != (hx, hy):
                nearest &= np.hypot(cx - ox_, cy - oy_) > r
        own = np.isin(labels, mine) & nearest
        crossings = {f"{f * rc:.6g}": arcs(cx[own], cy[own], (hx, hy), f * rc, d)
                     for f in (1, 2, 4)}
        out = own & (r > rc)
        ox, oy, orr = cx[out], cy[out], r[out]
        sub, nsub = _components(ox, oy, LINK * d)
        reaches, branched = [], 0
        for k in range(nsub):
            part = sub == k
            far = orr[part].max()
            if orr[part].min() > rc + LINK * d or far <= rc + MIN_REACH * d:
                continue    # not leaving the core, or too short to count
            reaches.append(far - hr)
            radii = np.arange(rc + 2 * d, far - d, d)
            if any(arcs(ox[part], oy[part], (hx, hy), rho, d) > 1 for rho in radii):
                branched += 1
        reaches.sort(reverse=True)
        result.append({"centre": [hx, hy], "radius": hr, "count": crossings[f"{rc:.6g}"],
                       "crossings": crossings,
                       "reaches": reaches, "longest": reaches[0] if reaches else 0.0,
                       "branched": branched})
    linked = [(i, j) for i in range(len(holes)) for j in range(i + 1, len(holes))
              if touching[i] & touching[j]]
    return result, linked


def main():
    from dlsm_pattern import damage_map, snapshots
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dump")
    ap.add_argument("--hole", nargs=3, type=float, action="append", required=True,
                    metavar=("X", "Y", "R"))
    ap.add_argument("--step", type=int)
    ap.add_argument("--d", type=float, required=True, help="particle spacing")
    ap.add_argument("--threshold", type=float, default=0.15)
    ap.add_argument("--core", type=float, default=3.0, help="core radius / hole radius")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    chosen = None
    for step, cols, rows in snapshots(args.dump):
        if args.step is None or step == args.step:
            chosen = (step, cols, rows)
    if chosen is None:
        raise SystemExit(f"dlsm_cracks: no snapshot {args.step} in {args.dump}")
    step, cols, rows = chosen
    x, y, v = damage_map(rows, cols, spacing=args.d)
    holes, linked = analyse(x, y, v, args.hole, args.d, args.threshold, args.core)
    if args.json:
        print(json.dumps({"step": step, "holes": holes, "linked": linked}))
        return
    for i, h in enumerate(holes):
        print(f"hole {i} at ({h['centre'][0]:g}, {h['centre'][1]:g}): {h['count']} cracks "
              "leave the core; crossings " + " ".join(f"{n} at r = {r}" for r, n in
                                                      h["crossings"].items())
              + f"; longest reach {h['longest']:.4g} m; {len(h['reaches'])} crack systems, "
              f"{h['branched']} branched")
    print("linked: " + (" ".join(f"{i}-{j}" for i, j in linked) if linked else "none"))


if __name__ == "__main__":
    main()
