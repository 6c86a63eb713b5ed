"""Run in.crack_arrest for the stage-2 loadings and plot crack length against time.

    python3 run_all.py [--lmp ../../build/lmp] [--np 1]

Writes crack_arrest.png (crack half-length against time), crack_arrest_patterns.png (the
damage at the end of four cases) and prints the final crack half-length of each case.
"""
import argparse
import os
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("numpy", "matplotlib")

import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
CASES = [("load", "0.5", "(1) keep loading"), ("hold", "0.5", "(2) hold"),
         ("unload", "0.1", "(3) unload at 0.1 m/s"), ("unload", "0.5", "(3) unload at 0.5 m/s"),
         ("unload", "2.0", "(3) unload at 2 m/s"),
         ("unload", "5.0", "(3) unload at 5 m/s")]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", default=str(HERE / "../../build/lmp"))
    ap.add_argument("--np", type=int, default=1)
    args = ap.parse_args()
    launcher = []
    if args.np > 1:
        launcher = ["mpirun", "-np", str(args.np)] + (["--allow-run-as-root"] if os.geteuid() == 0 else [])
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    for mode, vback, label in CASES:
        subprocess.run(launcher + [args.lmp, "-in", "in.crack_arrest", "-var", "mode", mode,
                                   "-var", "vback", vback, "-log", f"log.{mode}{vback}",
                                   "-screen", "none"], cwd=HERE, check=True)
        t, u, half, broken = np.loadtxt(HERE / f"crack_{mode}{vback}.txt", unpack=True)
        print(f"{label}: final crack half-length {half[-1] * 1e3:.1f} mm")
        ax.plot(t * 1e6, half * 1e3, label=label)
    ax.axhline(50, color="0.6", lw=0.8, ls=":")
    ax.set_xlabel("time (us)")
    ax.set_ylabel("crack half-length (mm)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(HERE / "crack_arrest.png", dpi=110)
    patterns(plt)


def patterns(plt):
    """crack_arrest_patterns.png: the damage at the end of four cases side by side (through
    the plate under loading, hold and too slow an unloading; arrested under unloading)."""
    sys.path.insert(0, str(HERE.parents[1] / "tools"))
    import dlsm_pattern
    shown = CASES[:4]
    fig, axes = plt.subplots(1, len(shown), figsize=(3.6 * len(shown), 3.6), squeeze=False)
    for ax, (mode, vback, label) in zip(axes[0], shown):
        _, columns, rows = list(dlsm_pattern.snapshots(str(HERE / f"dump.crack_arrest.{mode}{vback}")))[-1]
        x, y, v = dlsm_pattern.damage_map(rows, columns)
        pc = dlsm_pattern.draw(ax, x * 1e3, y * 1e3, v, 1.0, vmax=0.5)
        ax.autoscale_view()
        ax.set_title(label, fontsize=9)
        ax.set_xlabel("x (mm)")
    axes[0][0].set_ylabel("y (mm)")
    fig.colorbar(pc, ax=axes[0].tolist(), shrink=0.8, label="damage")
    fig.savefig(HERE / "crack_arrest_patterns.png", dpi=110, bbox_inches="tight")


if __name__ == "__main__":
    main()
