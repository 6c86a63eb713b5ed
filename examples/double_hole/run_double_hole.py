"""The double-hole plate with two edge cracks (the paper's Figs. 18-19): runs in.double_hole on
the triangular lattice as LAMMPS makes it (rows along x) and turned 90 degrees (rows along y),
and draws the load against the opening, the crack pattern over the opening beside the LEFM
reference paths (reference_paths.json), and a table: peak load, where the first bonds broke,
the direction and reach of each pre-cut crack's growth, the distance of the reference paths
from our cracks.

    /usr/bin/python3 run_double_hole.py [--d 3.125e-5] [--rate 0.625] [--strain 3e-4]
                                        [--cases regular turned] [--np 1] [--threads 1]
                                        [--jobs 2] [--packing]
                                        [--lmp ../../build/lmp] [--out runs] [--replot]

Each case runs in OUT/NAME (double_hole_NAME.txt, dump.NAME, log.lammps); figures
OUT/double_hole.png (load curves and final patterns) and OUT/sequence.png (patterns at four
openings); OUT/results.json and OUT/table.md hold the numbers. At the paper's spacing
(the default, 207,076 particles) both cases take about 50 minutes side by side on 2 cores;
--d 6.25e-5 about 4 minutes, --d 1.25e-4 one.
"""
import argparse
import json
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("numpy", "matplotlib")

import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "../../tools"))
import dlsm_packing  # noqa: E402
from dlsm_cracks import components  # noqa: E402
from dlsm_pattern import damage_map, draw, snapshots  # noqa: E402

CASES = {"regular": {"turn": 0}, "turned": {"turn": 1}}
# --packing: the plate cut from copies of a random tile (tools/dlsm_packing.py; issue 16,
# section 5) of 60 d, seed 7, rbond 2.5 d, its alpha_relaxed for nu 0.3 and thickness 1 mm
PACKING = {"size": 60, "seed": 7, "rbond": 2.5}
THICKNESS = 0.001    # in.double_hole's t (m)
HOLES = ((3.0, 7.0), (17.0, 3.0))            # in.double_hole's holes (mm), radius 2 mm
RH = 2.0
TIPS = {"left": ((1.0, 2.85), 1.0), "right": ((19.0, 7.15), -1.0)}   # tip (mm), growth sense
CRACKED = 0.15       # damage of a cracked particle (one of a triangular site's 6 bonds: 0.17)
LINK = 1.5           # cracked particles within 1.5 d belong to one crack
KINK_RADIUS = 1.0    # mm: a pre-cut crack's growth direction from its particles this near
SEQUENCE = 4         # snapshots in sequence.png
NEAR_TIP = 3.0       # mm: the reference path's first part, from the pre-cut tip


def launcher(np_):
    if np_ == 1:
        return []
    return ["mpirun", "-np", str(np_), "--oversubscribe"] + \
        (["--allow-run-as-root"] if os.geteuid() == 0 else [])


def run_case(args, name):
    work = args.out / name
    work.mkdir(parents=True, exist_ok=True)
    cmd = launcher(args.np) + [str(args.lmp), "-in", str(HERE / "in.double_hole"),
                               "-var", "name", name, "-var", "d", str(args.d),
                               "-var", "rate", str(args.rate), "-var", "strain", str(args.strain),
                               "-var", "potfile", str(HERE / "../../potentials/rock.dlsm")]
    for k, v in CASES[name].items():
        cmd += ["-var", k, str(v)]
    if args.threads > 1:
        cmd += ["-sf", "omp", "-pk", "omp", str(args.threads)]
    subprocess.run(cmd + ["-log", "log.lammps", "-screen", "none"], cwd=work, check=True)


def packing_case(args):
    """The packing case's variables (the tile made and measured once, in OUT)."""
    m = dlsm_packing.prepared(args.lmp, args.out, PACKING["size"], PACKING["seed"], args.d,
                              PACKING["rbond"] * args.d, 0.3, THICKNESS)
    return {"packing": m["data"], "vp": m["volume_per_particle"] / THICKNESS,
            "alpha": m["alpha_relaxed"], "rbond": PACKING["rbond"] * args.d, "surface": "none",
            "grip": 1.0}


def reference():
    ref = json.loads((HERE / "reference_paths.json").read_text())
    return {k: np.array(ref[k]) for k in ("left", "right")}


def lefm_kink():
    """The reference path's first growth step from each tip (degrees from the crack's line,
    positive: up for the left crack, down for the right one, the same by the plate's
    symmetry)."""
    out = {}
    for side, path in reference().items():
        (tx, ty), sense = TIPS[side]
        dx, dy = (path[2] - path[1]) * sense
        out[side] = float(np.degrees(np.arctan2(dy, dx)))
    return out


def growth(x, y, v, d_mm):
    """Each pre-cut crack's growth: direction (degrees, as lefm_kink) of the cracked particles
    within KINK_RADIUS of its tip ahead of it, and reach (mm) of the crack joined to them."""
    c = v >= CRACKED
    px, py = x[c], y[c]
    labels, _ = components(np.c_[px, py], LINK * d_mm)
    out = {}
    for side, ((tx, ty), sense) in TIPS.items():
        ax, ay = (px - tx) * sense, (py - ty) * sense     # the tip's frame, growth toward +x
        r = np.hypot(ax, ay)
        ahead = (ax > 0.5 * d_mm) & (r < KINK_RADIUS)
        if not ahead.any():
            out[side] = {"angle_deg": None, "reach_mm": 0.0}
            continue
        angle = float(np.degrees(np.arctan2(ay[ahead].mean(), ax[ahead].mean())))
        mine = np.isin(labels, np.unique(labels[ahead])) & (ax > 0)
        out[side] = {"angle_deg": angle, "reach_mm": float(r[mine].max())}
    return out


def path_distance(x, y, v):
    """For each reference point beyond the edge cracks, the distance (mm) to the nearest
    cracked particle: median and largest per side, and the largest over the points within
    NEAR_TIP of the tip (does the pre-cut crack start along the reference path?)."""
    c = v >= CRACKED
    out = {}
    for side, path in reference().items():
        pts = path[2:]
        dd = np.array([np.min(np.hypot(x[c] - px, y[c] - py)) for px, py in pts]) \
            if c.any() else np.full(len(pts), np.inf)
        near = np.hypot(*(pts - path[1]).T) <= NEAR_TIP
        out[side] = (float(np.median(dd)), float(np.max(dd)), float(np.max(dd[near])))
    return out


def frames(work, name, d_mm):
    """[(step, x, y, damage)] of the dump, in mm."""
    result = []
    for step, cols, rows in snapshots(str(work / f"dump.{name}")):
        x, y, v = damage_map(rows, cols, spacing=d_mm * 1e-3)
        result.append((step, x * 1e3, y * 1e3, v))
    return result


def analyse(args, name):
    work = args.out / name
    o, load, broken = np.loadtxt(work / f"double_hole_{name}.txt", unpack=True)
    o = o * 1e6                                           # um
    d_mm = args.d * 1e3
    fr = frames(work, name, d_mm)
    ipk = int(np.argmax(load))
    first = o[np.argmax(broken > 0)] if broken.max() > 0 else None
    _, x, y, v = fr[-1]
    dt_open = o[-1] / max(fr[-1][0], 1)                   # um per step (the opening is linear)
    log = (work / "log.lammps").read_text()
    particles = int(re.findall(r"new total = (\d+)", log)[-1])
    grid = re.search(r"(\d+) by (\d+) by (\d+) MPI processor grid", log)
    ranks = int(np.prod([int(g) for g in grid.groups()]))
    omp = re.findall(r"(?:using|set) (\d+) OpenMP thread", log)   # the last: after -pk omp
    threads = int(omp[-1]) if omp else 1
    h, m, sec = map(int, re.findall(r"Total wall time: (\d+):(\d+):(\d+)", log)[-1])
    return {"name": name, "d_mm": d_mm, "rate": args.rate, "particles": particles,
            "wall_s": 3600 * h + 60 * m + sec, "ranks": ranks, "threads": threads,
            "peak_N_per_mm": float(load[ipk]), "peak_opening_um": float(o[ipk]),
            "first_break_opening_um": None if first is None else float(first),
            "broken_end": int(broken[-1]), "growth_end": growth(x, y, v, d_mm),
            "path_distance_mm": path_distance(x, y, v),
            "curve": (o, load, broken), "frames": fr, "um_per_step": dt_open}


def sequence_indices(r):
    """Four snapshots: the first with grown damage, two between it and the peak's, the last."""
    fr = r["frames"]
    steps = np.array([f[0] for f in fr])
    opening = steps * r["um_per_step"]
    first = r["first_break_opening_um"] or 0.0
    grown = int(np.argmax(opening >= first)) if first else 0
    peak = int(np.argmin(np.abs(opening - r["peak_opening_um"])))
    picks = [grown, (grown + peak) // 2, peak, len(fr) - 1]
    return sorted(set(min(max(i, 0), len(fr) - 1) for i in picks))


def panel(ax, x, y, v, d_mm, title):
    import matplotlib.pyplot as plt
    draw(ax, x, y, v, d_mm, vmax=1.0)
    for cx, cy in HOLES:
        ax.add_patch(plt.Circle((cx, cy), RH, fill=False, lw=0.6))
    ax.add_patch(plt.Rectangle((0, 0), 20, 10, fill=False, lw=0.6))
    for side, path in reference().items():
        ax.plot(path[:, 0], path[:, 1], "c.-", lw=0.8, ms=3,
                label="LEFM (XFEM, MSolve)" if side == "left" else None)
    ax.set_xlim(-0.2, 20.2)
    ax.set_ylim(-0.2, 10.2)
    ax.set_aspect("equal")
    ax.set_xticks([0, 5, 10, 15, 20])
    ax.set_yticks([0, 5, 10])
    ax.set_title(title, fontsize=8)


def figures(results, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = len(results)
    fig, axes = plt.subplots(1 + n, 1, figsize=(6.5, 3.0 * (1 + n)))
    for k, r in enumerate(results):
        o, load, _ = r["curve"]
        axes[0].plot(o, load, label=f"{r['name']} (d {r['d_mm']:g} mm)")
        _, x, y, v = r["frames"][-1]
        panel(axes[1 + k], x, y, v, r["d_mm"],
              f"{r['name']}: end, opening {o[-1]:.2f} um (peak "
              f"{r['peak_N_per_mm']:.3g} N/mm at {r['peak_opening_um']:.2f} um)")
        axes[1 + k].legend(fontsize=7, loc="upper center")
    axes[0].set_xlabel("opening (um)")
    axes[0].set_ylabel("load (N per mm of thickness)")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "double_hole.png", dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(n, SEQUENCE, figsize=(4.0 * SEQUENCE, 2.3 * n), squeeze=False)
    for k, r in enumerate(results):
        picks = sequence_indices(r)
        for j in range(SEQUENCE):
            ax = axes[k, j]
            if j >= len(picks):
                ax.axis("off")
                continue
            step, x, y, v = r["frames"][picks[j]]
            panel(ax, x, y, v, r["d_mm"],
                  f"{r['name']}: opening {step * r['um_per_step']:.2f} um")
    fig.tight_layout()
    fig.savefig(out / "sequence.png", dpi=130)
    plt.close(fig)


def table(results):
    kink = lefm_kink()
    lines = ["| lattice | d (mm) | first break (um) | peak (N/mm) at (um) | pre-cut growth: "
             "angle (deg), reach (mm), left / right | reference path from our cracks: median "
             "(mm), left / right | its first 3 mm from our cracks: largest (mm), left / right |",
             "|---|---|---|---|---|---|---|"]
    for r in results:
        g, p = r["growth_end"], r["path_distance_mm"]
        ang = " / ".join("-" if g[s]["angle_deg"] is None else
                         f"{g[s]['angle_deg']:.0f}, {g[s]['reach_mm']:.1f}" for s in ("left", "right"))
        lines.append(f"| {r['name']} | {r['d_mm']:g} | {r['first_break_opening_um']:.3g} | "
                     f"{r['peak_N_per_mm']:.3g} at {r['peak_opening_um']:.2f} | {ang} | "
                     f"{p['left'][0]:.2f} / {p['right'][0]:.2f} | "
                     f"{p['left'][2]:.2f} / {p['right'][2]:.2f} |")
    lines.append(f"| LEFM (XFEM, MSolve) | - | - | - | {kink['left']:.0f} / {kink['right']:.0f} "
                 "(first step) | 0 | 0 |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--d", type=float, default=3.125e-5, help="particle spacing (m)")
    ap.add_argument("--rate", type=float, default=0.625, help="strain rate (1/s)")
    ap.add_argument("--strain", type=float, default=3e-4, help="largest strain")
    ap.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    ap.add_argument("--np", type=int, default=1, help="ranks per case")
    ap.add_argument("--threads", type=int, default=1, help="OpenMP threads per rank (-sf omp)")
    ap.add_argument("--jobs", type=int, default=2, help="cases run side by side")
    ap.add_argument("--lmp", type=Path, default=HERE / "../../build/lmp")
    ap.add_argument("--out", type=Path, default=HERE / "runs")
    ap.add_argument("--replot", action="store_true", help="figures from the runs in OUT")
    ap.add_argument("--packing", action="store_true", help="also the plate on a random packing")
    args = ap.parse_args()
    args.out = args.out.resolve()
    args.lmp = args.lmp.resolve()
    if args.packing:
        CASES["packing"] = packing_case(args)
        args.cases = list(args.cases) + ["packing"]
    if not args.replot:
        with ThreadPoolExecutor(args.jobs) as pool:
            list(pool.map(lambda name: run_case(args, name), args.cases))
    results = [analyse(args, name) for name in args.cases]
    figures(results, args.out)
    text = table(results)
    (args.out / "table.md").write_text(text)
    (args.out / "results.json").write_text(json.dumps(
        [{k: v for k, v in r.items() if k not in ("curve", "frames")} for r in results],
        indent=1))
    print(text)


if __name__ == "__main__":
    main()
