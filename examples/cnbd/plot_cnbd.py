"""Figures and numbers of one in.cnbd run: load curve, crack pattern at the peak and at the end.

    /usr/bin/python3 plot_cnbd.py [RUN_DIR] [OUT.png]

RUN_DIR holds cnbd_case.txt, cnbd_load.txt and dump.cnbd of one run (default: .). Prints the
first peak (the largest load before the load first falls 5 % below its running maximum: the
load at which the first crack runs), the largest load of the run, and where the first new
bonds broke (dump.cnbd_first's first snapshot: the particles whose damage grew, the one
nearest the disc centre, and their distance from the nearest pre-existing crack tip).
"""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("numpy", "matplotlib")

import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "../../tools"))
from dlsm_pattern import damage_map, draw, snapshots  # noqa: E402

DROP = 0.05      # a fall of 5 % below the running maximum ends the first peak


def read_case(run):
    words = (Path(run) / "cnbd_case.txt").read_text().split()
    case = dict(zip(words[::2], words[1::2]))
    for k, v in case.items():
        try:
            case[k] = float(v)
        except ValueError:
            pass
    return case


def crack_segments(case):
    """End points (m) of the pre-existing cracks, as in.cnbd cuts them."""
    n = int(case["cracks"])
    sb, cb = math.sin(math.radians(case["beta"])), math.cos(math.radians(case["beta"]))
    segs = []
    for k in range(1, n + 1):
        off = (k - 0.5 * (n + 1)) * case["spacing"] + 0.1 * case["d"]
        cx, cy = off * cb, -off * sb
        h = 0.5 * case["a2"]
        segs.append(((cx - h * sb, cy - h * cb), (cx + h * sb, cy + h * cb)))
    return segs


def first_peak(load):
    """(index, dropped): the first peak, the running maximum just before the load first falls
    DROP below it (the largest load if it never does), and whether it fell."""
    running = np.maximum.accumulate(load)
    fall = np.nonzero(load < (1 - DROP) * running)[0]
    end = fall[0] if len(fall) else len(load) - 1
    return int(np.argmax(load[:end + 1])), bool(len(fall))


def analyse(run):
    """Numbers of one run: dict with case, curve, peaks, initiation, snapshots to draw."""
    run = Path(run)
    case = read_case(run)
    curve = np.loadtxt(run / "cnbd_load.txt", comments="#", ndmin=2)
    step, load, stress = curve[:, 0], curve[:, 2], curve[:, 3]
    k, dropped = first_peak(load)
    res = {"case": case, "curve": curve, "first_peak_N": load[k], "first_peak_index": k,
           "first_peak_MPa": stress[k] / 1e6, "first_peak_step": int(step[k]),
           "max_N": load.max(), "max_MPa": stress.max() / 1e6, "dropped": dropped}
    frames = {s: (columns, rows) for s, columns, rows in snapshots(str(run / "dump.cnbd"))}
    res["frames"] = frames
    first = next((f for f in snapshots(str(run / "dump.cnbd_first")) if len(f[2])), None) \
        if (run / "dump.cnbd_first").exists() else None
    if first is not None:
        s, columns, rows = first
        xy = rows[:, [columns.index("x"), columns.index("y")]]
        res["init_step"] = s
        res["init_MPa"] = float(np.interp(s, step, stress)) / 1e6
        res["init_xy_mm"] = xy * 1e3
        tips = [p for seg in crack_segments(case) for p in seg]
        if tips:
            dist = np.min(np.linalg.norm(xy[:, None, :] - np.array(tips)[None], axis=2), axis=1)
            res["init_tip_distance_d"] = float(dist.min() / case["d"])
        res["init_rho"] = float(np.linalg.norm(xy, axis=1).min() / (0.5 * case["D"]))
    steps = sorted(frames)
    res["peak_frame"] = min((s for s in steps if s >= res["first_peak_step"]), default=steps[-1])
    res["end_frame"] = steps[-1]
    return res


def summary(res):
    c = res["case"]
    what = "intact" if c["cracks"] == 0 else f"{int(c['cracks'])} crack(s) at {c['beta']:g} deg"
    first = (f"first peak {res['first_peak_N']:.4g} N ({res['first_peak_MPa']:.3f} MPa)"
             if res["dropped"] else "no 5 % drop")
    text = (f"{what}, {c['lattice']} d = {c['d'] * 1e3:g} mm tilt {c['tilt']:g}: {first}, max "
            f"{res['max_N']:.4g} N ({res['max_MPa']:.3f} MPa)")
    if "init_step" in res:
        x, y = res["init_xy_mm"][np.argmin(np.linalg.norm(res["init_xy_mm"], axis=1))]
        text += f"; first break at step {res['init_step']} ({res['init_MPa']:.3f} MPa), " \
                f"{len(res['init_xy_mm'])} particles, nearest the centre at ({x:.1f}, {y:.1f})" \
                f" mm (r/R {res['init_rho']:.2f})"
        if "init_tip_distance_d" in res:
            text += f", {res['init_tip_distance_d']:.2f} d from a crack tip"
    return text


def plot(res, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    c = res["case"]
    R, d = 0.5 * c["D"], c["d"]
    fig, axes = plt.subplots(1, 3, figsize=(12, 4))
    curve, k = res["curve"], res["first_peak_index"]
    axes[0].plot(curve[:, 1] * 1e3, curve[:, 3] / 1e6, lw=1.2)
    axes[0].plot(curve[k, 1] * 1e3, curve[k, 3] / 1e6, "o",
                 label=f"first peak {curve[k, 3] / 1e6:.2f} MPa")
    axes[0].set_xlabel("platen approach (mm)")
    axes[0].set_ylabel("2P / (pi D t) (MPa)")
    axes[0].legend(fontsize=8, loc="lower right")
    for ax, s, title in ((axes[1], res["peak_frame"], "at the first peak"),
                         (axes[2], res["end_frame"], "at the end")):
        columns, rows = res["frames"][s]
        x, y, v = damage_map(rows, columns, "c_dmg", d)
        pc = draw(ax, x * 1e3, y * 1e3, v, d * 1e3, vmax=1.0)
        ax.add_patch(plt.Circle((0, 0), R * 1e3, fill=False, lw=0.6))
        for (x1, y1), (x2, y2) in crack_segments(c):
            ax.plot([x1 * 1e3, x2 * 1e3], [y1 * 1e3, y2 * 1e3], "b-", lw=0.8)
        ax.set_xlim(-1.05 * R * 1e3, 1.05 * R * 1e3)
        ax.set_ylim(-1.05 * R * 1e3, 1.05 * R * 1e3)
        ax.set_title(f"damage {title} (step {s})", fontsize=9)
        ax.set_xlabel("x (mm)")
    fig.colorbar(pc, ax=axes[2], shrink=0.8, label="damage")
    fig.suptitle(summary(res).split(":")[0], fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def main(run=".", png=None):
    res = analyse(run)
    png = png or str(Path(run) / "cnbd.png")
    plot(res, png)
    print("plot_cnbd: " + summary(res) + f" -> {png}")


if __name__ == "__main__":
    main(*sys.argv[1:])
