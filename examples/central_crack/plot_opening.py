"""The crack of in.central_crack: the particles around the crack coloured by their vertical
displacement, drawn on the deformed positions magnified (the opening made visible).

    python3 plot_opening.py [central_crack.dump] [crack_opening.png] [--magnify 200]
"""
import argparse
import sys
from pathlib import Path

try:
    import matplotlib
    import numpy as np
except ImportError as missing:
    sys.exit(f"plot_opening.py needs numpy and matplotlib ({missing}): install python3-numpy "
             "and python3-matplotlib (Debian)")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
import dlsm_pattern  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dump", nargs="?", default="central_crack.dump")
    ap.add_argument("png", nargs="?", default="crack_opening.png")
    ap.add_argument("--magnify", type=float, default=200.0)
    args = ap.parse_args()
    _, columns, rows = list(dlsm_pattern.snapshots(args.dump))[-1]
    col = {c: rows[:, k] for k, c in enumerate(columns)}
    x, y, uy = col["x"], col["y"], col["c_disp[2]"]
    ux = col["c_disp[1]"]
    d = dlsm_pattern.nearest_spacing(rows, columns)
    near = (np.abs(y) < 0.02) & (np.abs(x) < 0.045)
    xs = (x + (args.magnify - 1) * ux)[near] * 1e3
    ys = (y + (args.magnify - 1) * uy)[near] * 1e3
    fig, ax = plt.subplots(figsize=(7, 3.6))
    sc = ax.scatter(xs, ys, c=uy[near] * 1e6, s=4, cmap="coolwarm", marker="h", linewidths=0)
    fig.colorbar(sc, ax=ax, label="vertical displacement (um)")
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title(f"{args.dump}: displacements x {args.magnify:g} (d = {d * 1e3:.2g} mm)",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(args.png, dpi=130)
    print(f"plot_opening: {near.sum()} particles -> {args.png}")


if __name__ == "__main__":
    main()
