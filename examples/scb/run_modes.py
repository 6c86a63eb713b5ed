"""SCB in mode I, mixed mode and mode II: every specimen of the paper's Table 3 (Lim et al.
1994a,b: Johnstone, s/R = 0.5, notch angle beta 0, 30 and 54 degrees from the load line), each
with its own a, D and t, the one Un calibrated in mode I (nothing re-fitted per angle).

    /usr/bin/python3 run_modes.py [--np 2] [--d 0.002] [--ensemble 2] [--material johnstone]
                                  [--potfile ../../potentials/rock.dlsm] [--nu 0.25]
                                  [--wsup W] [--wpin W] [--rows 0 4 8] [--keep DIR]
                                  [--figure scb_modes.png] [--var NAME VALUE ...]
    /usr/bin/python3 run_modes.py --replot DIR [--d 0.002] [--figure scb_modes.png]

For each specimen the mean peak load of an ensemble of runs whose particles are moved randomly
by up to 1e-9 d (in.scb's seed; the 2 mm peak is bimodal under such perturbations, README.md);
then per angle the mean and range of the specimens' means beside the experiments', and the
ratios P30/P0 and P54/P0 of the angle means. --nu must be the material's Poisson's ratio (it sets
the time step through the P-wave speed, as in in.scb). --wsup and --wpin are the widths of the
supports' and the pin's contacts (in.scb; default one particle column and 3.2 d; at 1 mm and
below give 0.004 and 0.0064, README.md).

The crack path of each run (the paper's Fig. 8) from its damage dumps (tools/dlsm_pattern.py):
where cracking starts (the centroid of the particles whose damage grew first, in spacings from
the notch tip, and their spread), and the kink: the median direction of the cracked particles
(grown damage >= 0.25 at the end) 2 to 6 spacings from the tip, and 5 to 15 for the path
beyond, from the notch's direction (counter-clockwise, toward the load line, positive); beside
the maximum tangential stress criterion's angle for this geometry's K_II/K_I
(factors_mixed.json, written by sif_scb.py --fe).

The figure (--figure) shows, for the first run of each angle, the load-displacement curve and
the crack pattern (damage, the largest over the thickness) at the dump nearest the peak and at
the end. --rows runs only those rows of Table 3 (0-based; 0 4 8: the first of each angle);
--keep keeps each run's directory (DIR/beta<b>_row<i>_seed<s>), and --replot DIR redraws the
figure from kept runs without running anything. --var NAME VALUE passes an in.scb variable to
every run (e.g. --var adapt yes --var ustatic 0.9: the static start, README).

--packing cuts every specimen from copies of a 3d random tile instead of the sc lattice
(tools/dlsm_packing.py: a cube of PACKING["size"] spacings, seed --packing-seed, bonds to
PACKING["rbond"] d, made and measured once into --packing-dir; in.scb -var lattice packing), so
that the crack paths owe nothing to lattice directions (README, "On a random packing").
"""
import argparse
import json
import math
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("numpy", "matplotlib")

import numpy as np  # noqa: E402

from calibrate import HERE, run_scb

sys.path.insert(0, str(HERE / "../../tools"))
import dlsm_packing  # noqa: E402
import dlsm_pattern  # noqa: E402
import dlsm_sif  # noqa: E402

# Table 3 of the paper: beta (degrees), a (mm), D (mm), t (mm), F_peak (kN)
TABLE3 = [(0, 16.4, 95.0, 19.8, 0.187), (0, 16.4, 95.9, 20.3, 0.193), (0, 16.7, 95.1, 19.7, 0.183),
          (0, 16.9, 95.9, 20.4, 0.235), (30, 16.3, 95.9, 20.6, 0.268), (30, 17.7, 95.8, 20.0, 0.236),
          (30, 16.5, 95.9, 19.8, 0.211), (30, 16.7, 95.9, 19.9, 0.212), (54, 16.6, 95.8, 18.5, 0.346),
          (54, 16.9, 96.0, 19.3, 0.384)]


# the random tile of --packing: cube side (spacings), seed, bond distance (spacings)
PACKING = {"size": 12, "seed": 1, "rbond": 1.8}


def packing_variables(lmp, folder, d, nu, seed=PACKING["seed"]):
    """in.scb's -var settings for a specimen cut from the tile of this seed (made and measured
    once into folder: dlsm_packing.prepared), at spacing d (m) and the material's nu."""
    m = dlsm_packing.prepared(Path(lmp).resolve(), folder, PACKING["size"], seed, d,
                              PACKING["rbond"] * d, nu, 1.0, dim=3)
    return {"lattice": "packing", "packing": m["data"], "vp": m["volume_per_particle"],
            "alpha": m["alpha_relaxed"], "rbond": PACKING["rbond"] * d}


def crack_path(frames, beta, a, d):
    """(distance of the cracking's start from the notch tip in spacings, the grown particles'
    spread there in spacings, the kink angles 2-6 and 5-15 spacings from the tip in degrees, or
    None) of a run's dump snapshots (dlsm_pattern.snapshots); a and d in m. Damage is counted as
    grown from the first snapshot (the notch's cut bonds are not cracking)."""
    b = math.radians(beta)
    tip = (a * math.sin(b), a * math.cos(b))
    start = dlsm_pattern.crack_start(frames, tip)
    if start is None:
        return None, None, None, None
    *_, (_, x, y, grown) = dlsm_pattern.damage_growth(frames)
    near, far = (dlsm_pattern.kink_angle(x, y, grown, tip, 90.0 - beta, d, ring)[0]
                 for ring in ((2.0, 6.0), (5.0, 15.0)))
    return start[2] / d, start[4] / d, near, far


def read_frames(workdir):
    """The damage dumps of the run in workdir (in.scb's dump.scb.*), read once."""
    return list(dlsm_pattern.snapshots(str(Path(workdir) / "dump.scb.*")))


def run_dir_name(beta, row, seed):
    return f"beta{beta}_row{row}_seed{seed}"


def pattern_panels(workdir, frames, d):
    """(displacement, load, [(step, x, y, damage) near the peak, at the end]) of the run in
    workdir, whose dumps are `frames`."""
    disp, load, _ = np.loadtxt(Path(workdir) / "scb_load.txt", unpack=True)
    peak_step = 20 * int(np.argmax(load))             # in.scb prints every 20 steps
    steps = np.array([f[0] for f in frames])
    panels = []
    for i in (int(np.argmin(np.abs(steps - peak_step))), len(frames) - 1):
        step, columns, rows = frames[i]
        panels.append((step, *dlsm_pattern.damage_map(rows, columns, spacing=d)))
    return disp, load, panels


def figure(runs, d, png):
    """runs: [(beta, peak load, pattern_panels(...))], one row of three panels each."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(runs), 3, figsize=(12, 3.2 * len(runs)), squeeze=False,
                             layout="constrained")
    for row, (beta, peak, (disp, load, panels)) in zip(axes, runs):
        row[0].plot(disp * 1e3, load, lw=1.1)
        row[0].set_xlabel("pin displacement (mm)")
        row[0].set_ylabel("load (N)")
        row[0].set_title(f"beta {beta}: peak {peak:.1f} N", fontsize=9)
        for ax, (step, x, y, v), what in zip(row[1:], panels, ("near the peak", "at the end")):
            pc = dlsm_pattern.draw(ax, x * 1e3, y * 1e3, v, d * 1e3, vmax=1.0)
            ax.autoscale_view()
            ax.set_title(f"beta {beta}, step {step} ({what})", fontsize=9)
    fig.colorbar(pc, ax=axes[:, 1:].ravel().tolist(), shrink=0.8, label="damage")
    fig.savefig(png, dpi=110)
    print(f"# figure -> {png}")


def replot(keep, d, png):
    runs = []
    for beta in sorted({b for b, *_ in TABLE3}):
        found = sorted(Path(keep).glob(f"beta{beta}_row*_seed*"))
        if found:
            disp, load, panels = pattern_panels(found[0], read_frames(found[0]), d)
            runs.append((beta, float(load.max()), (disp, load, panels)))
    if not runs:
        raise SystemExit(f"run_modes: no kept runs (beta<b>_row<i>_seed<s>) in {keep}")
    figure(runs, d, png)


def _deg(angle):
    return "-" if angle is None else f"{round(angle):d}"


def mts_angles(path=HERE / "factors_mixed.json"):
    """{beta: the MTS kink angle (degrees)} from the FE factors, {} without the file."""
    if not Path(path).exists():
        return {}
    return {int(b): dlsm_sif.mts_angle(f["Y_I"], f["Y_II"])
            for b, f in json.loads(Path(path).read_text()).items() if f["Y_I"] > 0}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--d", type=float, default=0.002, help="particle size (m)")
    ap.add_argument("--ensemble", type=int, default=2, help="perturbed runs per specimen")
    ap.add_argument("--material", default="johnstone")
    ap.add_argument("--potfile", default=str(HERE / "../../potentials/rock.dlsm"))
    ap.add_argument("--nu", type=float, default=0.25, help="the material's Poisson's ratio")
    ap.add_argument("--wsup", type=float, default=None,
                    help="each support's contact width (m; default one particle column)")
    ap.add_argument("--wpin", type=float, default=None,
                    help="the pin's contact width (m; default 3.2 d)")
    ap.add_argument("--rows", type=int, nargs="+", default=None,
                    help="rows of Table 3 to run (0-based; default all)")
    ap.add_argument("--keep", default=None, help="keep the runs' directories under this one")
    ap.add_argument("--figure", default="scb_modes.png", help="load curves and crack patterns")
    ap.add_argument("--replot", default=None, help="redraw the figure from the kept runs here")
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                    help="an in.scb variable for every run (e.g. --var adapt yes)")
    ap.add_argument("--packing", action="store_true",
                    help="cut the specimens from a 3d random tile instead of the sc lattice")
    ap.add_argument("--packing-dir", default=str(HERE / "runs" / "packing"),
                    help="--packing: where the tile is made once (a subfolder per d and seed)")
    ap.add_argument("--packing-seed", type=int, default=PACKING["seed"],
                    help="--packing: the tile's seed (another seed, another realisation)")
    ap.add_argument("--lmp", default=str(HERE / "../../build/lmp"))
    args = ap.parse_args()
    if args.replot:
        return replot(args.replot, args.d, args.figure)
    if args.ensemble < 1:
        raise SystemExit("--ensemble must be 1 or more")
    rows = list(range(len(TABLE3))) if args.rows is None else args.rows
    if not rows or any(not 0 <= r < len(TABLE3) for r in rows):
        raise SystemExit(f"--rows must be among 0 ... {len(TABLE3) - 1}")
    seeds = list(range(1, args.ensemble + 1))
    packing = packing_variables(
        args.lmp, Path(args.packing_dir) / f"{args.d * 1e3:g}mm_seed{args.packing_seed}", args.d,
        args.nu, args.packing_seed) if args.packing else {}
    print(f"# SCB, Table 3 specimens: d {args.d} m, {args.material} ({args.potfile}), "
          f"{args.ensemble} perturbed runs each; loads in N"
          + (f"; on a random packing ({packing['packing']})" if packing else ""))
    mts = mts_angles()
    print("# beta a(mm) D(mm) t(mm) experiment simulation(mean) runs; per run: start (d from the "
          "tip, spread d), kink 2-6 d / 5-15 d (degrees; MTS)")
    means, drawn = {}, {}
    for row in rows:
        beta, a, D, t, f_kn = TABLE3[row]
        peaks, paths = [], []
        for seed in seeds:
            with tempfile.TemporaryDirectory() as tmp:
                work = Path(args.keep) / run_dir_name(beta, row, seed) if args.keep else Path(tmp)
                work.mkdir(parents=True, exist_ok=True)
                vars_ = {"d": args.d, "beta": beta, "a": a * 1e-3, "D": D * 1e-3, "t": t * 1e-3,
                         "seed": seed, "potfile": args.potfile, "material": args.material,
                         "nu": args.nu}
                vars_.update({k: v for k, v in (("wsup", args.wsup), ("wpin", args.wpin))
                              if v is not None})
                vars_.update(packing)
                vars_.update(dict(args.var))
                peaks.append(run_scb(args.lmp, args.np, vars_, work)[0])
                frames = read_frames(work)
                paths.append(crack_path(frames, beta, a * 1e-3, args.d))
                if beta not in drawn:
                    drawn[beta] = (beta, peaks[-1], pattern_panels(work, frames, args.d))
        means.setdefault(beta, []).append((1e3 * f_kn, statistics.mean(peaks)))
        path_text = "  ".join("start -" if r is None else
                              f"start {r:.1f} ({spread:.1f}) kink {_deg(near)} / {_deg(far)}"
                              for r, spread, near, far in paths)
        print(f"{beta:2d} {a:5.1f} {D:5.1f} {t:5.1f} {1e3 * f_kn:6.1f} {statistics.mean(peaks):7.1f} "
              + " ".join(f"{p:.1f}" for p in peaks) + f"  {path_text}"
              + (f" (MTS {round(mts[beta]):d})" if beta in mts else ""), flush=True)
    print("# beta experiment: mean [min, max]  simulation: mean [min, max]")
    angle = {}
    for beta, specimens in means.items():
        exp, sim = [r[0] for r in specimens], [r[1] for r in specimens]
        angle[beta] = (statistics.mean(exp), statistics.mean(sim))
        print(f"# {beta:2d}  {angle[beta][0]:6.1f} [{min(exp):.1f}, {max(exp):.1f}]  "
              f"{angle[beta][1]:6.1f} [{min(sim):.1f}, {max(sim):.1f}]")
    for beta in (30, 54):
        if beta in angle and 0 in angle:
            print(f"# P{beta}/P0: experiment {angle[beta][0] / angle[0][0]:.3f}, "
                  f"simulation {angle[beta][1] / angle[0][1]:.3f}")
    if args.figure:
        figure(list(drawn.values()), args.d, args.figure)


if __name__ == "__main__":
    main()
