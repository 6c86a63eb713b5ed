"""Time to the answer: the SCB peak load under constant slow loading and under adaptive loading
(in.scb -var adapt yes), each as an ensemble of perturbed runs, with the wall time of each;
with --example cnbd the same for the Brazilian disc (../cnbd/in.cnbd, its intact disc by
default; one run per scheme: the disc has no perturbation seed).

    python3 run_loading.py [--example scb|cnbd] [--d 0.002] [--seeds 1 2 3 4 5 6] [--jobs 2]
        [--np 1] [--material johnstone] [--wsup W --wpin W] [--schemes NAME:var=value,... ...]
        [--out loading_2mm]

A scheme is a name and in.scb variables, e.g. `slow:` (none: the constant speed that
calibrate.run_scb asks for, the pin at vload throughout),
`adaptive:adapt=yes,vfast=0.01,vnear=0.0025` (without the static start) or
`static:adapt=yes,ustatic=0.9` (in.scb's default). The reference is the first
scheme's ensemble mean. For each scheme the script prints and writes (OUT.md) the mean peak,
its spread and its error against the reference, the load at the first break (the end of the
elastic response, which loading must not change), the steps and the wall time per run, and
draws OUT.png (wall time against the error of the mean peak). Runs go `--jobs` at a time,
each on `--np` ranks; compare wall times only within one call (the runs share the machine).
"""
import argparse
import re
import shutil
import statistics
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import sys

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("numpy", "matplotlib")

import numpy as np  # noqa: E402

from calibrate import run_scb

HERE = Path(__file__).resolve().parent
DEFAULT_SCHEMES = ["slow:", "adaptive:adapt=yes,vfast=0.01,vnear=0.0025",
                   "adaptive-4x:adapt=yes,vfast=0.02,vnear=0.005"]
# per example: its input, its load record and that record's load and broken-bond columns, the
# material by default, and whether it takes a perturbation seed
EXAMPLES = {"scb": (HERE / "in.scb", "scb_load.txt", 1, 2, "johnstone", True),
            "cnbd": (HERE / "../cnbd/in.cnbd", "cnbd_load.txt", 2, 4, "mortar", False)}


def parse_scheme(text):
    name, _, rest = text.partition(":")
    pairs = [kv.split("=", 1) for kv in rest.split(",") if kv]
    return name, {k: v for k, v in pairs}


def one_run(lmp, np_, variables, seed, script, example="scb"):
    """One run of the example: its peak, first-break load (N), steps and wall time (s)."""
    _, record, iload, ibroken, _, seeded = EXAMPLES[example]
    with tempfile.TemporaryDirectory() as work:
        t0 = time.perf_counter()
        peak, log = run_scb(lmp, np_, dict(variables, seed=seed) if seeded else variables, work,
                            script=script)
        wall = time.perf_counter() - t0
        columns = np.loadtxt(Path(work) / record, unpack=True)
        load, broken = columns[iload], columns[ibroken]
        first = load[np.argmax(broken > 0)] if (broken > 0).any() else float("nan")
    steps = sum(int(n) for n in re.findall(r"^Loop time of \S+ on \d+ procs for (\d+) steps", log, re.M))
    return {"peak": peak, "first": first, "steps": steps, "wall": wall}


def summary(name, runs, ref):
    peaks = [r["peak"] for r in runs]
    mean = statistics.fmean(peaks)
    return {"scheme": name, "mean": mean, "min": min(peaks), "max": max(peaks),
            "error": mean / ref - 1 if ref else 0.0,
            "first": statistics.fmean(r["first"] for r in runs),
            "steps": statistics.fmean(r["steps"] for r in runs),
            "wall": statistics.fmean(r["wall"] for r in runs), "peaks": peaks}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--example", choices=sorted(EXAMPLES), default="scb")
    ap.add_argument("--d", type=float, default=0.002)
    ap.add_argument("--material", help="default: johnstone (scb), mortar (cnbd)")
    ap.add_argument("--wsup", type=float)
    ap.add_argument("--wpin", type=float)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5, 6])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--schemes", nargs="+", default=DEFAULT_SCHEMES)
    ap.add_argument("--lmp", default=str(HERE / "../../build/lmp"))
    ap.add_argument("--out", default="loading")
    args = ap.parse_args()
    source, *_, default_material, seeded = EXAMPLES[args.example]
    args.material = args.material or default_material
    if not seeded:
        args.seeds = [0]
    base = {"d": args.d, "material": args.material,
            "potfile": (HERE / "../../potentials/rock.dlsm").resolve()}
    for k in ("wsup", "wpin"):
        if getattr(args, k) is not None:
            base[k] = getattr(args, k)
    schemes = [parse_scheme(s) for s in args.schemes]
    jobs = [(name, seed, dict(base, **v)) for name, v in schemes for seed in args.seeds]
    # LAMMPS reads its input as it runs: the runs read a copy, so the input may be edited meanwhile
    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(args.jobs) as pool:
        script = Path(tmp) / source.name
        shutil.copy(source, script)
        results = list(pool.map(lambda j: one_run(args.lmp, args.np, j[2], j[1], script,
                                                  args.example), jobs))
    by = {name: [r for (n, _, _), r in zip(jobs, results) if n == name] for name, _ in schemes}
    ref = statistics.fmean(r["peak"] for r in by[schemes[0][0]])
    rows = [summary(name, by[name], ref) for name, _ in schemes]
    lines = [f"d = {args.d} m, material {args.material}, seeds {args.seeds}, {args.np} rank(s) "
             f"per run, {args.jobs} at a time; reference: {schemes[0][0]}'s mean",
             "", "| scheme | variables | mean peak (N) | range (N) | error of the mean | first break (N) "
             "| steps | wall per run (s) | time / reference |", "|---|---|---|---|---|---|---|---|---|"]
    for (name, v), r in zip(schemes, rows):
        lines.append(f"| {name} | {' '.join(f'{k}={x}' for k, x in v.items()) or '(defaults)'} "
                     f"| {r['mean']:.1f} | {r['min']:.1f} - {r['max']:.1f} | {100 * r['error']:+.1f} % "
                     f"| {r['first']:.1f} | {r['steps']:.0f} | {r['wall']:.1f} "
                     f"| {r['wall'] / rows[0]['wall']:.3f} |")
    lines += ["", "peaks: " + "; ".join(f"{r['scheme']} " + " ".join(f"{p:.1f}" for p in r["peaks"])
                                        for r in rows)]
    text = "\n".join(lines) + "\n"
    print(text)
    Path(args.out + ".md").write_text(text)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for r in rows:
        ax.errorbar(r["wall"], 100 * r["error"], yerr=[[100 * (r["mean"] - r["min"]) / ref],
                                                      [100 * (r["max"] - r["mean"]) / ref]],
                    fmt="o", capsize=3, label=r["scheme"])
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlabel("wall time per run (s)")
    ax.set_ylabel("mean peak against the reference (%)\n(bars: range of the ensemble)")
    ax.set_xscale("log")
    ax.legend(fontsize=8)
    ax.set_title(f"{'SCB' if args.example == 'scb' else 'Brazilian disc'}, d = {1e3 * args.d:g} mm: "
                 "time to the peak load")
    fig.tight_layout()
    fig.savefig(args.out + ".png", dpi=120)


if __name__ == "__main__":
    main()
