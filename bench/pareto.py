#!/usr/bin/python3
"""Run time against error (issue 4): three Pareto sets a user can choose settings from.

    /usr/bin/python3 bench/pareto.py [--parts a,b,c] [--np 1] [--out bench/results]

(a) Centre crack (examples/central_crack, 2a/W = 0.5): error of K_I against Tada's handbook
    value (0.1 % accurate) over particle sizes 2, 1 and 0.5 mm; time of the cg minimisation.
(b) Quasi-static SCB (examples/scb, 2 mm particles, --np ranks): error of the mean peak load
    against that of the slowest loading, over the pin speed at chi = 0.7 and over chi at the
    default speed. The peak of one run is bimodal under round-off-sized perturbations
    (examples/scb/README.md), so each setting is an ensemble of --seeds perturbed runs.
(c) Undamped elastic vibration (periodic 10^3 simple cubic lattice, thermal start): largest
    deviation of the total energy from its initial value over a fixed simulated time (2000
    critical steps), against the time step as a fraction of the critical step the pair style
    measures; with shear springs (nu = 0.19) and with normal springs only (nu = 0.25, k_s = 0).
Wall times are LAMMPS's loop times on this machine, measured in one run of this script; only
their ratios mean something elsewhere. Results: OUT/pareto.json, OUT/pareto.md, OUT/pareto.png.
"""
import argparse
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LMP = ROOT / "build" / "lmp"
sys.path.insert(0, str(ROOT / "examples" / "central_crack"))
sys.path.insert(0, str(ROOT / "examples" / "scb"))
from run_sweep import run_case, tada, NU as CC_NU  # noqa: E402
from calibrate import run_scb  # noqa: E402


def loop_time(log):
    """Sum of the loop times of all runs and minimisations in a LAMMPS log (s)."""
    return sum(float(t) for t in re.findall(r"^Loop time of (\S+) on", log, re.M))


# ----------------------------------------------------------------------------- (a)

def part_a():
    rows = []
    for d in (0.002, 0.001, 0.0005):
        with tempfile.TemporaryDirectory() as work:
            res = run_case(LMP, "in.central_crack", {"d": d, "a2W": 0.5}, CC_NU, d, work)
            t = loop_time((Path(work) / "log.lammps").read_text())
        err = res["KI"] / tada(0.5) - 1
        rows.append({"d_mm": d * 1e3, "KI": res["KI"], "error": err, "time_s": t})
        print(f"(a) d {d * 1e3:g} mm: K_I error {100 * err:+.2f} %, {t:.1f} s", flush=True)
    return rows


# ----------------------------------------------------------------------------- (b)

SCB_DEFAULT_V, SCB_DEFAULT_CHI = 0.00125, 0.7


def scb_run(vload, chi, np_=2, seed=0):
    with tempfile.TemporaryDirectory() as work:
        peak, log = run_scb(LMP, np_, {"vload": vload, "chi": chi, "seed": seed,
                                       "potfile": ROOT / "potentials" / "rock.dlsm"}, work)
    return peak, loop_time(log)


def part_b(np_=1, nseeds=3):
    cases = [(v, SCB_DEFAULT_CHI) for v in (0.005, 0.0025, SCB_DEFAULT_V, SCB_DEFAULT_V / 2)]
    cases += [(SCB_DEFAULT_V, chi) for chi in (0.5, 0.9)]
    rows = []
    for v, chi in cases:
        runs = [scb_run(v, chi, np_, seed) for seed in range(1, nseeds + 1)]
        peaks = [p for p, _ in runs]
        t = sum(t for _, t in runs) / len(runs)
        rows.append({"vload": v, "chi": chi, "peak_N": sum(peaks) / len(peaks), "peaks_N": peaks,
                     "time_s": t, "ranks": np_})
        print(f"(b) vload {v:g} m/s chi {chi}: peaks " + " ".join(f"{p:.1f}" for p in peaks) +
              f" N, {t:.1f} s per run", flush=True)
    ref = min(rows, key=lambda r: r["vload"])    # the slowest loading
    for r in rows:
        r["error"] = r["peak_N"] / ref["peak_N"] - 1
    return rows


# ----------------------------------------------------------------------------- (c)

VIB = """
units lj
atom_modify map array
boundary p p p
lattice sc 1.0
region box block 0 {n} 0 {n} 0 {n}
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * 2.5 {nu} none
thermo_modify norm no
velocity all create 1.0e-4 87287 mom yes rot no
fix 1 all nve
"""
VIB_TIME_IN_CRITICAL_STEPS = 2000    # simulated time: 2000 critical steps (many periods)


def part_c():
    return [r for nu in (0.19, 0.25) for r in vibration(10, nu)]


def vibration(n, nu):
    vib = VIB.format(n=n, nu=nu)
    with tempfile.TemporaryDirectory() as work:
        (Path(work) / "in.probe").write_text(vib + "timestep 1e-6\nrun 0\n")
        subprocess.run([str(LMP), "-in", "in.probe", "-log", "log.lammps", "-screen", "none"],
                       cwd=work, check=True)
        dtc = float(re.findall(r"critical time step (\S+)",
                               (Path(work) / "log.lammps").read_text())[-1])
    rows = []
    for frac in (0.05, 0.1, 0.2, 0.4, 0.8):
        dt = frac * dtc
        steps = int(round(VIB_TIME_IN_CRITICAL_STEPS / frac))
        every = max(1, steps // 400)
        with tempfile.TemporaryDirectory() as work:
            (Path(work) / "in.vib").write_text(vib + f"""
timestep {dt:.10g}
thermo_style custom step etotal
run 0
variable e0 equal $(etotal:%.16e)
variable dev equal abs(etotal-v_e0)/v_e0
fix keep all vector {every} v_dev
run {steps}
print "RESULT devmax $(max(f_keep):%.6e)"
""")
            subprocess.run([str(LMP), "-in", "in.vib", "-log", "log.lammps", "-screen", "none"],
                           cwd=work, check=True)
            log = (Path(work) / "log.lammps").read_text()
        dev = float(re.findall(r"^RESULT devmax (\S+)", log, re.M)[-1])
        rows.append({"nu": nu, "dt_over_dtcrit": frac, "energy_error": dev,
                     "time_s": loop_time(log), "steps": steps})
        print(f"(c) nu {nu} dt {frac} dt_crit: energy error {dev:.2e}, "
              f"{rows[-1]['time_s']:.2f} s", flush=True)
    return rows


# ----------------------------------------------------------------------------- output

def write(out, res):
    out.mkdir(parents=True, exist_ok=True)
    (out / "pareto.json").write_text(json.dumps(res, indent=1))
    lines = ["# Run time against error (bench/pareto.py)", ""]
    if "a" in res:
        lines += ["(a) centre crack, 2a/W = 0.5, K_I against Tada:", "",
                  "| particle size | K_I error | time (s) |", "|---|---|---|"]
        lines += [f"| {r['d_mm']:g} mm | {100 * r['error']:+.2f} % | {r['time_s']:.1f} |"
                  for r in res["a"]]
        lines.append("")
    if "b" in res:
        lines += [f"(b) SCB, 2 mm, {res['b'][0]['ranks']} rank(s), mean peak load of "
                  f"{len(res['b'][0]['peaks_N'])} perturbed runs against that of the slowest loading:", "",
                  "| pin speed (m/s) | chi | peaks (N) | mean (N) | error of the mean | time per run (s) |",
                  "|---|---|---|---|---|---|"]
        lines += [f"| {r['vload']:g} | {r['chi']} | " + ", ".join(f"{p:.1f}" for p in r["peaks_N"]) +
                  f" | {r['peak_N']:.1f} | {100 * r['error']:+.2f} % | {r['time_s']:.1f} |" for r in res["b"]]
        lines.append("")
    if "c" in res:
        lines += ["(c) undamped vibration, 10^3 sc, energy deviation over 2000 critical steps:", "",
                  "| nu | dt / dt_crit | max abs(E - E0) / E0 | steps | time (s) |",
                  "|---|---|---|---|---|"]
        lines += [f"| {r['nu']} | {r['dt_over_dtcrit']:g} | {r['energy_error']:.2e} | {r['steps']} | "
                  f"{r['time_s']:.2f} |" for r in res["c"]]
        lines.append("")
    (out / "pareto.md").write_text("\n".join(lines))
    print("\n".join(lines))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    parts = [p for p in "abc" if p in res]
    fig, axes = plt.subplots(1, len(parts), figsize=(4.2 * len(parts), 3.4), squeeze=False)
    for ax, p in zip(axes[0], parts):
        rows = res[p]
        if p == "a":
            ax.loglog([r["time_s"] for r in rows], [abs(r["error"]) for r in rows], "o-")
            for r in rows:
                ax.annotate(f"{r['d_mm']:g} mm", (r["time_s"], abs(r["error"])), fontsize=7)
            ax.set_ylabel("|K_I error|")
            ax.set_title("(a) centre crack")
        elif p == "b":
            for chi in sorted({r["chi"] for r in rows}):
                sel = [r for r in rows if r["chi"] == chi and r["vload"] != min(q["vload"] for q in rows)]
                ax.loglog([r["time_s"] for r in sel], [max(abs(r["error"]), 1e-4) for r in sel], "o-" if chi == SCB_DEFAULT_CHI else "s",
                          label=f"chi {chi}")
                for r in sel:
                    ax.annotate(f"{r['vload'] * 1e3:g} mm/s", (r["time_s"], max(abs(r["error"]), 1e-4)), fontsize=7)
            ax.set_ylabel("|peak error| vs slowest")
            ax.set_title("(b) SCB peak load")
            ax.legend(fontsize=7)
        else:
            for nu, lab in ((0.19, "shear springs (nu 0.19)"), (0.25, "normal only (nu 0.25)")):
                sel = [r for r in rows if r["nu"] == nu]
                ax.loglog([r["time_s"] for r in sel], [r["energy_error"] for r in sel], "o-", label=lab)
                for r in sel:
                    ax.annotate(f"{r['dt_over_dtcrit']:g}", (r["time_s"], r["energy_error"]), fontsize=7)
            ax.legend(fontsize=7)
            ax.set_ylabel("max |E - E0| / E0")
            ax.set_title("(c) energy vs dt / dt_crit")
        ax.set_xlabel("wall time (s)")
    fig.tight_layout()
    fig.savefig(out / "pareto.png", dpi=110)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--parts", default="a,b,c")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks of the SCB runs (b)")
    ap.add_argument("--seeds", type=int, default=3, help="perturbed SCB runs per setting (b)")
    ap.add_argument("--out", default=str(ROOT / "bench" / "results"))
    args = ap.parse_args()
    res = {}
    for p in args.parts.split(","):
        res[p] = {"a": part_a, "b": lambda: part_b(args.np, args.seeds), "c": part_c}[p]()
    write(Path(args.out), res)


if __name__ == "__main__":
    main()
