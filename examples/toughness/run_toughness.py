"""Mode I fracture toughness from four standard tests at several particle sizes (paper Section
3.2, Table 1, Fig. 6): SCB, CSTBD, CCNBD and HCFBD on the same homogeneous material (E 4.1 GPa,
nu 0.19, Un* 11.708e-3 mm at 1 mm, proportional to d), each run as a 3d simple cubic specimen
of the paper's size (D 30 mm, B 12 mm), K_Ic from its peak load by its standard formula.

    /usr/bin/python3 run_toughness.py                    # 1 mm, the four tests (~15 min, 2 cores)
    /usr/bin/python3 run_toughness.py --d 0.0005         # adds 0.5 mm (long: see README)
    /usr/bin/python3 run_toughness.py --replot           # table and figures from the runs kept

    /usr/bin/python3 run_toughness.py --d 0.00025 --tests SCB --np 2 --jobs 1
                                                         # one 0.25 mm test (0.5-1.2 h, 2 cores)

The SCB runs examples/scb/in.scb, the discs examples/cnbd/in.cnbd (flat platens). Each size's
runs go to runs/<d>mm/<test>/ (not kept: 50-200 MB each at 0.25 mm); what the figures need
of each run (its load curve, its damage from the critical load on and at the end) goes to
kept/<d>mm/<test>.npz, 40-100 kB, so that runs made at different times (the 0.25 mm tests
take more than one sitting) make one figure; results.json keeps every size and test run so
far; table.md and toughness_<d>mm.png (load curves and damage at the peak and at the end) are
rewritten.
"""
import argparse
import importlib.util
import json
import math
import statistics
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("numpy", "matplotlib")

import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
ROOT = HERE / "../.."
sys.path.insert(0, str(ROOT / "tools"))
import dlsm_pattern  # noqa: E402


def _load(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


scb_calibrate = _load("scb_calibrate", HERE / "../scb/calibrate.py")
fe_crack = _load("fe_crack", HERE / "fe_crack.py")

MATERIAL = "toughness"
POTFILE = ROOT / "potentials/rock.dlsm"
D_MM, B_MM = 30.0, 12.0                    # Table 1: every specimen D 30, t 12 (mm)
# Table 1's geometries (mm): SCB a 7.5, span 24; CSTBD 2a 13.5; CCNBD a0 2.6775, a1 8.8875;
# HCFBD 2a 15, hole r 3 (flats: Wang et al. 2010 load on flats of 20 degrees, half-angle 10)
SCB_A, SCB_SPAN = 7.5, 24.0
CSTBD_A = 6.75
CCNBD_A0, CCNBD_A1 = 2.6775, 8.8875
HCFBD_A, HCFBD_HOLE, HCFBD_FLAT = 7.5, 3.0, 10.0
# Table 1's K_Ic (MPa m^0.5) at 1, 0.5 and 0.25 mm
PAPER = {"SCB": (2.00, 1.30, 1.15), "CSTBD": (2.67, 1.62, 1.01),
         "CCNBD": (2.73, 1.55, 1.13), "HCFBD": (2.22, 1.40, 1.14)}
PAPER_D = (0.001, 0.0005, 0.00025)
TESTS = ("SCB", "CSTBD", "CCNBD", "HCFBD")
# the critical load P_Q: the largest quasi-static load before the curve falls below ASTM
# E399's 5 % secant offset line (a crack grown enough to soften the specimen by 5 %: the
# chevron's stable growth) or 1 % below its running maximum (an unstable jump, a pop-in);
# the halves of a split disc reloading against the platens do not count. Quasi-static: not
# above the elastic line (a break's stress waves reach the loading points and ring there: at
# the SCB's first break the pin's load jumps 15 % above the line for a few transit times)
SECANT_OFFSET = 0.05
PEAK_DROP = 0.01
START_TRANSITS = 4                         # the loading's start-up transient (transit times)
SCB_EVERY = 20                             # in.scb's steps between rows of scb_load.txt
# pin and platen speed (m/s): the critical load moves 0.2 % between 0.04 and 0.0025 (SCB) or
# 0.01 (CSTBD) at 2 mm, up to 7 % (CCNBD, 0.01-0.04 at 1 mm); the platens stop at 0.6 mm
# (scaled like the critical load with d), 1.4 times the critical approach at 1 mm
VLOAD = 0.04
FE_H = 0.1875                              # FE cells (mm): factors from h and h/2, extrapolated


def variables(test, d, material=MATERIAL):
    """in.scb / in.cnbd -var settings of a test at particle size d (m)."""
    line = scb_calibrate.material_line(POTFILE, material)
    E, nu, rho = line[1:4]
    # the critical load goes like sqrt(d) with Un ~ d (strain), like d^0 with Un ~ sqrt(d)
    stop = 0.6e-3 * (math.sqrt(d / 0.001) if line[6:7] != ["energy"] else 1.0)
    common = {"d": d, "material": material, "potfile": POTFILE, "E": E, "nu": nu, "rho": rho,
              "D": D_MM * 1e-3}
    if test == "SCB":
        # (constant speed: in.scb's default loading is the static start)
        return "scb", {**common, "t": B_MM * 1e-3, "a": SCB_A * 1e-3, "sR": SCB_SPAN / D_MM,
                       "vload": VLOAD, "adapt": "no"}
    disc = {**common, "lattice": "sc", "layers": round(B_MM * 1e-3 / d), "cracks": 1, "beta": 0,
            "vload": VLOAD, "maxdisp": stop}
    if test == "CSTBD":
        return "cnbd", {**disc, "a2": 2 * CSTBD_A * 1e-3}
    if test == "CCNBD":
        return "cnbd", {**disc, "a2": 2 * CCNBD_A1 * 1e-3, "a0": CCNBD_A0 * 1e-3}
    return "cnbd", {**disc, "a2": 2 * HCFBD_A * 1e-3, "hole": HCFBD_HOLE * 1e-3,
                    "flat": HCFBD_FLAT}


def run(lmp, np_, test, d, workdir, material=MATERIAL):
    """Run a test in workdir through examples/scb/calibrate.py's run_scb."""
    script, var = variables(test, d, material)
    workdir.mkdir(parents=True, exist_ok=True)
    scb_calibrate.run_scb(lmp, np_, var, workdir, script=HERE / f"../{script}/in.{script}")


def curve_of(test, workdir):
    """(pin displacement or platen approach (m), load (N), broken bonds) of a run."""
    if test == "SCB":
        c = np.loadtxt(workdir / "scb_load.txt", comments="#", ndmin=2)
        return c[:, 0], c[:, 1], c[:, 2]
    c = np.loadtxt(workdir / "cnbd_load.txt", comments="#", ndmin=2)
    return c[:, 1], c[:, 2], c[:, 4]


def factors(cache):
    """The geometry factors (FE, dimensionless), computed once into cache."""
    if cache.exists():
        return json.loads(cache.read_text())
    R = 0.5 * D_MM
    ext = fe_crack.extrapolated
    f = {"SCB_fe": ext(lambda h: fe_crack.y_scb(R, h, SCB_A, SCB_SPAN), FE_H),
         "SCB_isrm": (fe_crack_isrm(), 0.0),
         "CSTBD": ext(lambda h: fe_crack.y_brazilian(R, h, CSTBD_A), FE_H),
         "HCFBD": ext(lambda h: fe_crack.y_brazilian(R, h, HCFBD_A, HCFBD_FLAT, HCFBD_HOLE), FE_H)}
    coarse, fine = (fe_crack.y_chevron(R, h, CCNBD_A0, CCNBD_A1) for h in (FE_H, 0.5 * FE_H))
    f["CCNBD"] = fe_crack.richardson(coarse[0], fine[0])
    f["CCNBD_am_mm"] = fine[1]
    cache.write_text(json.dumps(f, indent=1))
    return f


def fe_crack_isrm():
    """ISRM SCB Y' (Kuruppu et al. 2014) for the toughness SCB."""
    sys.path.insert(0, str(HERE / "../scb"))            # sif_scb imports its neighbours
    sif_scb_y = _load("sif_scb", HERE / "../scb/sif_scb.py").isrm_y
    return sif_scb_y(SCB_A / (0.5 * D_MM), SCB_SPAN / D_MM)


def toughness(test, peak_n, d, f):
    """K_Ic (Pa m^0.5) from the peak load by the test's standard formula: SCB (ISRM, Kuruppu et
    al. 2014) K = Y' P sqrt(pi a) / (2 R B); the discs K = P Y / (B sqrt(D)) (Atkinson et al.
    1982 for the CSTBD, Fowell 1995 for the CCNBD with Y*_min, Wang et al. 2010 for the HCFBD),
    Y from fe_crack; B the lattice's thickness (layers times d)."""
    R, D = 0.5 * D_MM * 1e-3, D_MM * 1e-3
    B = round(B_MM * 1e-3 / d) * d
    if test == "SCB":
        return f["SCB_isrm"][0] * peak_n * math.sqrt(math.pi * SCB_A * 1e-3) / (2 * R * B)
    return peak_n * f[test][0] / (B * math.sqrt(D))


def critical_load(x, load, broken, window, offset=SECANT_OFFSET, drop=PEAK_DROP):
    """(index, ended, index of the maximum) of the critical load P_Q on a loading curve
    sampled at equal intervals, and of the largest quasi-static load of the whole curve.
    The elastic line: the least-squares line of the samples before the first break with loads
    between 25 and 75 % of the load there (none of the first window samples: the start's
    transient). P_Q is the largest load up to where the curve, after the first break, first
    falls below that line with its slope lowered by offset (ASTM E399's secant) or a fraction
    drop below its running maximum, counting only samples on or below the elastic line (plus
    the fit's largest residual, the ringing of the elastic loading): a cracking specimen only
    softens, so a load above it is a break's dynamic overshoot. ended: whether the curve fell."""
    idx = np.arange(len(load))
    first = int(np.argmax(broken > broken[0])) if np.any(broken > broken[0]) else len(load) - 1
    pre = load[max(first - 1, 0)]
    elastic = (idx >= window) & (idx < first) & (load > 0.25 * pre) & (load < 0.75 * pre)
    if elastic.sum() < 3:
        raise SystemExit("run_toughness: too few elastic samples before the first break")
    slope, x0 = np.polyfit(x[elastic], load[elastic], 1)
    line = slope * x + x0
    ringing = np.abs(load[elastic] - line[elastic]).max()
    running = np.maximum.accumulate(np.where(idx < window, 0.0, load))
    below = np.flatnonzero((idx >= first) & ((load < (1 - offset) * line)
                                             | (load < (1 - drop) * running)))
    end = below[0] if len(below) else len(load) - 1
    quasi = (idx >= window) & (load <= line + ringing)
    candidates = np.flatnonzero(quasi & (idx <= end))
    overall = np.flatnonzero(quasi)
    return (int(candidates[np.argmax(load[candidates])]), bool(len(below)),
            int(overall[np.argmax(load[overall])]))


def window_of(test, x, d, vload=VLOAD):
    """The start-up transient, START_TRANSITS transit times D / c_p, in samples of the curve
    (x: pin displacement or platen approach, moving at vload or 2 vload)."""
    var = variables(test, d)[1]
    E, nu, rho = float(var["E"]), float(var["nu"]), float(var["rho"])
    cp = math.sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho))    # P-wave speed (m/s)
    rate = vload * (1 if test == "SCB" else 2)                          # of x (m/s)
    sample = (x[2] - x[1]) / rate                                      # time per sample (s)
    return math.ceil(START_TRANSITS * D_MM * 1e-3 / (cp * sample))


def analyse(test, d, curve, f):
    """The critical load and K_Ic of a run from its curve (x, load, broken)."""
    x, load, broken = curve
    k, dropped, kmax = critical_load(x, load, broken, window_of(test, x, d))
    return {"test": test, "d": d, "peak_N": float(load[k]), "peak_x_m": float(x[k]),
            "peak_index": k, "max_N": float(load[kmax]),
            "K_max": toughness(test, float(load[kmax]), d, f),
            "dropped": dropped, "K": toughness(test, float(load[k]), d, f),
            "broken_at_peak": int(broken[k] - broken[0])}


def keep(test, d, workdir, res, curve, path):
    """Write what the figure needs of a run to path (.npz): its load curve (curve_of's) and
    its damage (the largest through the thickness) at the first snapshot from the critical
    load on and at the end. 40-100 kB where the run's folder holds 50-200 MB: the 0.25 mm
    runs, an hour each, are kept in git this way (kept/), so that one session's runs and the
    next's make one figure."""
    x, load, broken = curve
    dump = str(workdir / ("dump.scb.*" if test == "SCB" else "dump.cnbd"))
    steps = dlsm_pattern.snapshot_steps(dump)       # only the two snapshots used are parsed
    after = [s for s in steps if s >= peak_step_of(test, workdir, res)]
    picks = (after[0] if after else steps[-1], steps[-1])     # the first from P_Q on, the end
    frames = {s: (columns, rows) for s, columns, rows in dlsm_pattern.snapshots(dump, set(picks))}
    arrays = {"x": x, "load": load, "broken": broken}
    for what, s in zip(("peak", "end"), picks):
        columns, rows = frames[s]
        rows = rows[rows[:, columns.index("c_dmg")] > 0]      # in.scb dumps every particle
        xx, yy, v = dlsm_pattern.damage_map(rows, columns, "c_dmg", d)
        arrays.update({f"{what}_step": s, f"{what}_x": xx, f"{what}_y": yy, f"{what}_v": v})
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, **arrays)


def figure(results, d, kept, png):
    """Load curves and damage maps of the tests in results at size d, from their kept files."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(TESTS), 3, figsize=(11, 3.2 * len(TESTS)))
    for row, test in zip(axes, TESTS):
        res = results.get(test)
        if res is None:
            for ax in row:
                ax.set_axis_off()
            continue
        k = np.load(kept / f"{test}.npz")
        row[0].plot(k["x"] * 1e3, k["load"] / 1e3, lw=1.1)
        row[0].plot(res["peak_x_m"] * 1e3, res["peak_N"] / 1e3, "o",
                    label=f"peak {res['peak_N'] / 1e3:.2f} kN, K {res['K'] / 1e6:.2f} MPa m^0.5")
        row[0].set_xlabel("pin displacement (mm)" if test == "SCB" else "platen approach (mm)")
        row[0].set_ylabel("load (kN)")
        row[0].legend(fontsize=7, loc="lower right")
        row[0].set_title(test, fontsize=9)
        for ax, what in zip(row[1:], ("peak", "end")):
            if len(k[f"{what}_v"]):
                dlsm_pattern.draw(ax, k[f"{what}_x"] * 1e3, k[f"{what}_y"] * 1e3, k[f"{what}_v"],
                                  d * 1e3, vmax=1.0)
            R = 0.5 * D_MM
            ax.add_patch(plt.Circle((0, 0), R, fill=False, lw=0.6))
            ax.set_xlim(-1.05 * R, 1.05 * R)
            ax.set_ylim(-0.05 * R if test == "SCB" else -1.05 * R, 1.05 * R)
            ax.set_aspect("equal")
            title = "from the peak on" if what == "peak" else "at the end"
            ax.set_title(f"damage {title} (step {int(k[what + '_step'])})", fontsize=8)
    fig.suptitle(f"toughness tests, d = {d * 1e3:g} mm (damage: largest through the thickness)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    plt.close(fig)


def peak_step_of(test, workdir, res):
    """The time step of the critical load: in.cnbd writes it; in.scb's curve has a row every
    SCB_EVERY steps from step 0."""
    if test == "SCB":
        return SCB_EVERY * res["peak_index"]
    c = np.loadtxt(workdir / "cnbd_load.txt", comments="#", ndmin=2)
    return c[res["peak_index"], 0]


def table(allres, f):
    lines = ["| d (mm) | " + " | ".join(TESTS) + " | mean | SD | RSD (%) | SCB at its maximum |",
             "|---" * (len(TESTS) + 5) + "|"]
    for d in sorted({r["d"] for r in allres.values()}, reverse=True):
        ks = [allres.get(f"{d}:{t}") for t in TESTS]
        got = [r["K"] / 1e6 for r in ks if r]
        cells = [f"{r['K'] / 1e6:.2f}" + ("" if r["dropped"] else " (no drop)") if r else "-"
                 for r in ks]
        stats = ["-", "-", "-"]
        if len(got) == len(TESTS):
            m, sd = statistics.mean(got), statistics.stdev(got)
            stats = [f"{m:.2f}", f"{sd:.2f}", f"{100 * sd / m:.1f}"]
        scb = allres.get(f"{d}:SCB")
        lines.append(f"| {d * 1e3:g} | " + " | ".join(cells + stats) + " | "
                     + (f"{scb['K_max'] / 1e6:.2f}" if scb else "-") + " |")
        if d in PAPER_D:
            i = PAPER_D.index(d)
            paper = [PAPER[t][i] for t in TESTS]
            m, sd = statistics.mean(paper), statistics.stdev(paper)
            lines.append(f"| {d * 1e3:g} (paper) | " + " | ".join(f"{k:.2f}" for k in paper)
                         + f" | {m:.2f} | {sd:.2f} | {100 * sd / m:.1f} | |")
    lines += ["", "Geometry factors (plane-stress FE, fe_crack.py; extrapolated, +- the last "
              "refinement's change):", ""]
    for key in ("SCB_isrm", "SCB_fe", "CSTBD", "CCNBD", "HCFBD"):
        lines.append(f"- {key}: {f[key][0]:.4f} +- {f[key][1]:.4f}")
    lines.append(f"- CCNBD critical crack length a_m: {f['CCNBD_am_mm']:.2f} mm")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--d", type=float, nargs="+", default=[0.001], help="particle sizes (m)")
    ap.add_argument("--tests", nargs="+", default=list(TESTS), choices=TESTS)
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    ap.add_argument("--jobs", type=int, default=2, help="runs at once")
    ap.add_argument("--lmp", default=str(ROOT / "build/lmp"))
    ap.add_argument("--out", default=str(HERE))
    ap.add_argument("--material", default=MATERIAL,
                    help="material in potentials/rock.dlsm (toughness_energy: Un ~ sqrt(d))")
    ap.add_argument("--replot", action="store_true", help="only analyse the runs kept")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    f = factors(out / "factors.json")
    suffix = "" if args.material == MATERIAL else f"_{args.material}"
    store = out / f"results{suffix}.json"
    allres = json.loads(store.read_text()) if store.exists() else {}
    jobs = [(d, t) for d in args.d for t in args.tests]
    runs = {d: out / f"runs{suffix}" / f"{d * 1e3:g}mm" for d in args.d}
    if not args.replot:
        with ThreadPoolExecutor(args.jobs) as pool:
            list(pool.map(lambda j: run(args.lmp, args.np, j[1], j[0], runs[j[0]] / j[1],
                                        args.material), jobs))
    kept = {d: out / f"kept{suffix}" / f"{d * 1e3:g}mm" for d in args.d}
    for d, t in jobs:
        workdir, npz = runs[d] / t, kept[d] / f"{t}.npz"
        if workdir.exists():
            curve = curve_of(t, workdir)
        elif npz.exists():                               # --replot of a kept run
            k = np.load(npz)
            curve = (k["x"], k["load"], k["broken"])
        else:
            raise SystemExit(f"run_toughness: no run of {t} at {d * 1e3:g} mm "
                             f"({workdir} and {npz} are missing)")
        allres[f"{d}:{t}"] = r = analyse(t, d, curve, f)
        if workdir.exists():
            keep(t, d, workdir, r, curve, npz)
        print(f"{t} d {d * 1e3:g} mm: peak {r['peak_N']:.1f} N, K_Ic {r['K'] / 1e6:.3f} MPa m^0.5")
    store.write_text(json.dumps(allres, indent=1))
    for d in args.d:
        figure({t: allres[f"{d}:{t}"] for t in TESTS
                if f"{d}:{t}" in allres and (kept[d] / f"{t}.npz").exists()}, d, kept[d],
               out / f"toughness{suffix}_{d * 1e3:g}mm.png")
    (out / f"table{suffix}.md").write_text(table(allres, f))
    print((out / f"table{suffix}.md").read_text())


if __name__ == "__main__":
    main()
