"""Issue 17 goal 4's Pareto figure: the 1 mm SCB's loading schemes, run time against the error
of the ensemble mean peak, from the results that examples/scb/run_loading.py wrote to
bench/results (no runs here).

    python3 bench/loading_pareto.py [--out bench/results/loading_pareto_1mm]

Each point is one scheme's six-seed ensemble (1 rank per run, AVX2 path) in a call of
run_loading.py; its error is against the calibrated ensemble (the constant 0.00125 m/s, six
seeds: the reference goal 4 names), its time the run's wall time over that reference's, and its
bar the standard error of its mean. The slower constant speeds (loading_rate_1mm.md) show how
far the reference itself moves; the box is the goal: within 1 % in a tenth of the time.
Writes OUT.png and OUT.md.
"""
import argparse
import re
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("matplotlib")

RESULTS = Path(__file__).resolve().parent / "results"
# the calls of run_loading.py on the AVX2 path at 1 mm with six seeds whose reference is the
# constant-speed ensemble (the first scheme of the call), and the separate call of the static
# start with the default speeds, timed against the reference of loading_static_1mm.md
SERIES = ["loading_dt_1mm.md", "loading_static_1mm.md"]
ALONE = ("loading_static_default_1mm.md", "loading_static_1mm.md")


def read_call(path):
    """A run_loading.py result file: {scheme: (peaks, wall per run)}, in the table's order."""
    text = path.read_text()
    peaks = {}
    for part in re.search(r"^peaks: (.*)$", text, re.M).group(1).split(";"):
        name, *values = part.split()
        peaks[name] = [float(v) for v in values]
    out = {}
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 9 and cells[0] in peaks:
            out[cells[0]] = (peaks[cells[0]], float(cells[7]))
    return out


def constant_speeds(path):
    """loading_rate_1mm.md: (speed, peaks, wall per run) of each constant pin speed."""
    rows = []
    for line in path.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 7 and re.match(r"^\d\.\d+", cells[0]):
            speed = float(cells[0].split()[0])
            peaks = [float(v) for v in cells[2].split(",")]
            wall = float(re.match(r"[\d.]+", cells[6].replace(",", "")).group(0))
            rows.append((speed, peaks, wall))
    return rows


def points():
    """(label, time / reference, error %, standard error %) of every scheme, and the
    reference's mean (N)."""
    pts = []
    ref_peaks = ref_wall = None
    for name in SERIES:
        call = read_call(RESULTS / name)
        (ref_name, (peaks, wall)), *schemes = call.items()
        if ref_peaks is None:
            ref_peaks, ref_wall = peaks, wall
        # every series' reference is the same six seeds at 0.00125 m/s on this path
        assert peaks == ref_peaks, (name, ref_name)
        for scheme, (p, w) in schemes:
            pts.append((scheme, w / wall, p, None))
    alone, timed_by = ALONE
    (scheme, (p, w)), = read_call(RESULTS / alone).items()
    pts.append((scheme + " (default)", w / read_call(RESULTS / timed_by)["slow"][1], p, None))
    for speed, p, w in constant_speeds(RESULTS / "loading_rate_1mm.md"):
        if p == ref_peaks:
            pts.append((f"constant {speed:g} m/s (reference)", 1.0, p, None))
        else:
            pts.append((f"constant {speed:g} m/s", w / ref_wall, p, None))
    ref = statistics.mean(ref_peaks)
    out = []
    for label, t, p, _ in pts:
        se = statistics.stdev(p) / len(p) ** 0.5 if len(p) > 1 else 0.0
        out.append((label, t, 100 * (statistics.mean(p) / ref - 1), 100 * se / ref, len(p)))
    return out, ref


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--out", default=str(RESULTS / "loading_pareto_1mm"))
    args = ap.parse_args()
    pts, ref = points()
    lines = [f"1 mm SCB, error of the mean peak against the calibrated ensemble ({ref:.2f} N, "
             "constant 0.00125 m/s, six seeds), time against its run (bench/loading_pareto.py, "
             "from the result files named in its SERIES)", "",
             "| scheme | runs | time / reference | error of the mean | standard error |",
             "|---|---|---|---|---|"]
    lines += [f"| {lab} | {n} | {t:.3f} | {e:+.1f} % | {se:.1f} % |" for lab, t, e, se, n in pts]
    Path(args.out + ".md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    ax.add_patch(plt.Rectangle((0.01, -1), 0.1 - 0.01, 2, color="tab:green", alpha=0.15,
                               label="goal 4: within 1 % in a tenth of the time"))
    ax.axhline(0, color="k", lw=0.8)
    for lab, t, e, se, n in pts:
        marker = "s" if lab.startswith("constant") else "o"
        ax.errorbar(t, e, yerr=se, fmt=marker, capsize=3)
        ax.annotate(lab, (t, e), textcoords="offset points", xytext=(5, 4), fontsize=7)
    ax.set_xscale("log")
    ax.set_xlim(0.05, 6)
    ax.set_xlabel("wall time / constant 0.00125 m/s run's")
    ax.set_ylabel("error of the mean peak (%)")
    ax.set_title("SCB at 1 mm: loading schemes (bars: standard error of the mean)")
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out + ".png", dpi=120)


if __name__ == "__main__":
    main()
