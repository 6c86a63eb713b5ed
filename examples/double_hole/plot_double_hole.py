"""Figure and numbers of in.double_hole runs: load against opening, and the crack pattern with
the LEFM reference paths (reference_paths.json) drawn over it.

    /usr/bin/python3 plot_double_hole.py OUT.png NAME [NAME ...] [--d SPACING ...]

NAME is a run's name (double_hole_NAME.txt and dump.NAME in this folder); --d gives each run's
spacing (default 3.125e-5 m). Prints each run's peak load, where its first bonds broke and how
far the reference paths lie from its cracks: for each reference point beyond the edge cracks,
the distance to the nearest cracked particle (damage >= 0.15), median and largest, in mm.
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "../../tools"))
from dlsm_pattern import damage_map, draw, snapshots  # noqa: E402

CRACKED = 0.15


def reference():
    ref = json.loads((HERE / "reference_paths.json").read_text())
    return {k: np.array(ref[k]) * 1e-3 for k in ("left", "right")}


def analyse(name, d):
    o, load, broken = np.loadtxt(HERE / f"double_hole_{name}.txt", unpack=True)
    last = None
    for step, cols, rows in snapshots(str(HERE / f"dump.{name}")):
        last = (cols, rows)
    x, y, v = damage_map(last[1], last[0], spacing=d)
    c = v >= CRACKED
    dist = {}
    for side, path in reference().items():
        pts = path[2:]                   # beyond the edge crack's tip
        dd = [np.min(np.hypot(x[c] - px, y[c] - py)) for px, py in pts] if c.any() else [np.inf]
        dist[side] = (float(np.median(dd)), float(np.max(dd)))
    i = int(np.argmax(load))
    return {"name": name, "d": d, "peak_N": float(load[i]), "peak_opening_m": float(o[i]),
            "first_break_opening_m": float(o[np.argmax(broken > 0)]) if broken.max() > 0 else None,
            "path_distance_mm": {k: (a * 1e3, b * 1e3) for k, (a, b) in dist.items()},
            "curve": (o, load), "map": (x, y, v)}


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("png")
    ap.add_argument("names", nargs="+")
    ap.add_argument("--d", type=float, nargs="*", default=None)
    args = ap.parse_args()
    ds = args.d or [3.125e-5] * len(args.names)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1 + len(args.names), 1, figsize=(6.5, 3.0 * (1 + len(args.names))))
    ref = reference()
    for k, (name, d) in enumerate(zip(args.names, ds)):
        r = analyse(name, d)
        o, load = r["curve"]
        axes[0].plot(o * 1e6, load, label=f"{name} (d {d * 1e3:g} mm)")
        x, y, v = r["map"]
        ax = axes[1 + k]
        draw(ax, x * 1e3, y * 1e3, v, d * 1e3, vmax=1.0)
        for cx, cy in ((3, 7), (17, 3)):
            ax.add_patch(plt.Circle((cx, cy), 2, fill=False, lw=0.6))
        ax.add_patch(plt.Rectangle((0, 0), 20, 10, fill=False, lw=0.6))
        for side, path in ref.items():
            ax.plot(path[:, 0] * 1e3, path[:, 1] * 1e3, "c.-", lw=0.8, ms=3,
                    label="XFEM (MSolve)" if side == "left" else None)
        ax.set_xlim(-0.2, 20.2)
        ax.set_ylim(-0.2, 10.2)
        ax.set_aspect("equal")
        ax.set_title(f"{name}: d {d * 1e3:g} mm, peak {r['peak_N']:.3g} N", fontsize=8)
        ax.legend(fontsize=7, loc="upper center")
        dist = r["path_distance_mm"]
        print(f"{name}: peak {r['peak_N']:.4g} N at opening {r['peak_opening_m'] * 1e6:.3g} um; "
              f"first break at {r['first_break_opening_m'] * 1e6:.3g} um; reference path to our "
              f"cracks, median/largest: left {dist['left'][0]:.2f}/{dist['left'][1]:.2f} mm, "
              f"right {dist['right'][0]:.2f}/{dist['right'][1]:.2f} mm")
    axes[0].set_xlabel("opening (um)")
    axes[0].set_ylabel("load (N per mm of thickness)")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.png, dpi=110)


if __name__ == "__main__":
    main()
