#!/usr/bin/python3
"""Benchmark suite of pair_style dlsm against LAMMPS's own bonded styles, side by side in one
run on one machine (issue 4). One command:

    /usr/bin/python3 bench/run_bench.py [--sizes 1e3,1e4,1e5,1e6] [--ranks 1,2] [--threads 1,2]
                                        [--models M1,M2] [--repeat K] [--out DIR]

Models, all on the same periodic lattice with the same bonds (simple cubic, bond distance
1.5 a: the 18 first and second neighbours, 9 unique bonds per particle), undamped, thermal
initial state, nothing breaks:

  dlsm           pair_style dlsm, shear springs on (build/lmp)
  dlsm-noshear   pair_style dlsm shear no
  dlsm-hex2d     pair_style dlsm on a 2D triangular lattice (6 bonds, 3 unique per particle)
  dlsm-scalar    pair_style dlsm, shear springs on, on the scalar path (DLSM_KERNEL=scalar:
                 the kernels' code without the AVX2+FMA copy that dlsm runs where the CPU has it)
  dlsm-noshear-scalar  the same with shear no
  peri/pmb       pair_style peri/pmb, horizon 1.5 a (build/lmp_plain, PERI package)
  peri/lps       pair_style peri/lps (state-based, a dilatation pass before the forces, any nu)
  bond/harmonic  bond_style harmonic on the same bonds (create_bonds), pair_style zero
  bpm/spring     bond_style bpm/spring on the same bonds, pair_style zero
  bpm/rotational bond_style bpm/rotational on the same bonds (normal, shear, twist and bending
                 springs on particles with rotational degrees of freedom, fix nve/bpm/sphere)
  lj/cut         pair_style lj/cut 2.5 sigma, fcc at reduced density 0.8442: a machine
                 reference (its "bonds" are its neighbour pairs within the cutoff)

The dlsm models also run as pair_style dlsm/omp (-sf omp -pk omp T) on 1 and T threads of one
rank (--threads), at the largest size up to 1e5: the thread speed-up.

The serial runs go in rounds (every model and size once per round, --repeat rounds), and the
fastest run of each is kept, so that a slow spell of the machine falls on all models alike.

For each model and size: particle-steps per second and unique bond-updates per second (per
core: the loop time of the run, times the number of ranks), the share of the loop spent in
communication (LAMMPS's timing breakdown), and the memory per particle as the growth of the
process's peak resident memory between the two largest sizes (so the binary and fixed
buffers drop out). Results go to DIR/bench.json, DIR/bench.md (tables, ratios to dlsm) and
DIR/throughput.png.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LMP = ROOT / "build" / "lmp"
LMP_PLAIN = ROOT / "build" / "lmp_plain"

# the same material everywhere: E 2.5, nu 0.19 (DLSM), stiffnesses of the same order for peers
SC_BOX = """
units lj
boundary p p p
lattice sc 1.0
region box block 0 {n} 0 {n} 0 {n}
"""

# the peridynamic models' particles: unit volume and density
PERI_BOX = SC_BOX + """
atom_style peri
atom_modify map array
create_box 1 box
create_atoms 1 box
set group all volume 1.0
set group all density 1.0
"""

MODELS = {
    "dlsm": dict(binary=LMP, dim=3, unique_bonds=9, script=SC_BOX + """
atom_modify map array
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * 2.5 0.19 none
"""),
    "dlsm-noshear": dict(binary=LMP, dim=3, unique_bonds=9, script=SC_BOX + """
atom_modify map array
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5 shear no
pair_coeff * * 2.5 0.19 none
"""),
    "dlsm-hex2d": dict(binary=LMP, dim=2, unique_bonds=3, script="""
units lj
dimension 2
atom_modify map array
boundary p p p
lattice hex 1.0
region box block 0 {n} 0 {m} -0.5 0.5
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.2 plane stress
pair_coeff * * 2.5 0.19 none
"""),
    "peri/lps": dict(binary=LMP_PLAIN, dim=3, unique_bonds=9, script=PERI_BOX + """
pair_style peri/lps
pair_coeff * * 1.0 1.0 1.5 10.0 0.0
"""),
    "peri/pmb": dict(binary=LMP_PLAIN, dim=3, unique_bonds=9, script=PERI_BOX + """
pair_style peri/pmb
pair_coeff * * 1.0 1.5 10.0 0.0
"""),
    "bond/harmonic": dict(binary=LMP_PLAIN, dim=3, unique_bonds=9, script=SC_BOX + """
atom_style bond
special_bonds lj 0.0 1.0 1.0 coul 0.0 1.0 1.0
create_box 1 box bond/types 2 extra/bond/per/atom 18 extra/special/per/atom 20
create_atoms 1 box
mass 1 1.0
pair_style zero 1.5
pair_coeff * *
bond_style harmonic
bond_coeff 1 0.4 1.0
bond_coeff 2 0.4 1.4142135623730951
create_bonds many all all 1 0.99 1.01
create_bonds many all all 2 1.40 1.43
"""),
    "bpm/spring": dict(binary=LMP_PLAIN, dim=3, unique_bonds=9, script=SC_BOX + """
atom_style bond
newton on off
comm_modify vel yes
special_bonds lj 0.0 1.0 1.0 coul 0.0 1.0 1.0
create_box 1 box bond/types 1 extra/bond/per/atom 18 extra/special/per/atom 20
create_atoms 1 box
mass 1 1.0
pair_style zero 1.5
pair_coeff * *
create_bonds many all all 1 0.5 1.5
special_bonds lj 0.0 1.0 1.0 coul 1.0 1.0 1.0
bond_style bpm/spring
bond_coeff 1 0.4 10.0 0.0
"""),
    "bpm/rotational": dict(binary=LMP_PLAIN, dim=3, unique_bonds=9, integrator="nve/bpm/sphere",
                           script=SC_BOX + """
atom_style bpm/sphere
newton on off
comm_modify vel yes
special_bonds lj 0.0 1.0 1.0 coul 0.0 1.0 1.0
create_box 1 box bond/types 1 extra/bond/per/atom 18 extra/special/per/atom 20
create_atoms 1 box
set group all density 1.0
pair_style zero 1.5
pair_coeff * *
create_bonds many all all 1 0.5 1.5
special_bonds lj 0.0 1.0 1.0 coul 1.0 1.0 1.0
bond_style bpm/rotational
bond_coeff 1 0.4 0.2 0.02 0.02 10.0 10.0 10.0 10.0 0.0 0.0 0.0 0.0
"""),
    "lj/cut": dict(binary=LMP_PLAIN, dim=3, unique_bonds=None, script="""
units lj
boundary p p p
lattice fcc 0.8442
region box block 0 {n4} 0 {n4} 0 {n4}
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style lj/cut 2.5
pair_coeff 1 1 1.0 1.0 2.5
"""),
}

# the dlsm models on the scalar path
for _m in ("dlsm", "dlsm-noshear"):
    MODELS[_m + "-scalar"] = dict(MODELS[_m], env={"DLSM_KERNEL": "scalar"})

RUN = """
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
velocity all create 1.0e-4 12345 mom yes rot no
timestep {dt}
fix 1 all {integrator}
thermo_modify norm no
thermo {steps}
run 0
run {steps}
"""


def lattice_counts(model, N):
    """Lattice repetitions giving about N particles."""
    if model == "dlsm-hex2d":    # 2 particles per a x sqrt(3) a cell
        n = max(4, round((N / 2 / 1.732) ** 0.5 * 1.0))
        m = max(4, round(N / 2 / n))
        return dict(n=n, m=m)
    if model == "lj/cut":        # 4 per fcc cell
        return dict(n4=max(3, round((N / 4) ** (1 / 3))))
    return dict(n=max(4, round(N ** (1 / 3))))


def parse_log(text):
    loop = re.findall(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    t, procs, steps, atoms = loop[-1]
    comm = re.findall(r"^Comm\s*\|.*\|\s*(\S+)\s*$", text, re.M)
    pairs = re.findall(r"Total # of neighbors = (\d+)", text)
    return dict(loop=float(t), procs=int(procs), steps=int(steps), atoms=int(atoms),
                comm_pct=float(comm[-1]) if comm else None,
                neighbors=int(pairs[-1]) if pairs else None)


# the models that have an OpenMP variant (pair_style dlsm/omp)
OMP_MODELS = ("dlsm", "dlsm-noshear", "dlsm-hex2d")


def run_one(model, N, ranks, steps, threads=0):
    """One run; threads > 0: with -sf omp -pk omp threads (the /omp styles)."""
    spec = MODELS[model]
    script = spec["script"].format(**lattice_counts(model, N))
    # a time step well below the critical one of each model (lattice spacing 1, mass 1)
    script += RUN.format(dt=0.005 if model == "lj/cut" else 0.05, steps=steps,
                         integrator=spec.get("integrator", "nve"))
    with tempfile.TemporaryDirectory(prefix="dlsm_bench_") as tmp:
        return measured(spec, script, Path(tmp), model, N, ranks, threads)


def measured(spec, script, work, model, N, ranks, threads):
    """run_one's run in the folder work, and its figures."""
    (work / "in.bench").write_text(script)
    cmd = [str(spec["binary"]), "-in", "in.bench", "-log", "log.lammps", "-screen", "none", "-nocite"]
    if threads:
        cmd += ["-sf", "omp", "-pk", "omp", str(threads)]
    if ranks > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(ranks)] + \
            (["--allow-run-as-root"] if os.geteuid() == 0 else []) + cmd
    # peak resident memory of this run's processes alone: a fresh Python process runs it and
    # reports the largest resident size among its waited-for descendants (kB)
    wrapper = ("import resource, subprocess, sys; rc = subprocess.call(sys.argv[1:]); "
               "print('MAXRSS', resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, file=sys.stderr); "
               "sys.exit(rc)")
    env = dict(os.environ, OMP_NUM_THREADS=str(max(threads, 1)), **spec.get("env", {}))
    p = subprocess.run([sys.executable, "-c", wrapper] + cmd, cwd=work, capture_output=True, text=True, env=env)
    text = (work / "log.lammps").read_text() if (work / "log.lammps").exists() else ""
    if p.returncode != 0:
        sys.exit(f"{model} N={N} np={ranks} failed:\n{p.stdout[-2000:]}{p.stderr[-2000:]}{text[-2000:]}")
    r = parse_log(text)
    r["maxrss_kb"] = int(re.findall(r"MAXRSS (\d+)", p.stderr)[-1])
    r.update(model=model, N_target=N, ranks=ranks, threads=threads)
    ps = r["atoms"] * r["steps"] / r["loop"]
    cores = ranks * max(threads, 1)
    r["particle_steps_per_s_per_core"] = ps / cores
    ub = spec["unique_bonds"]
    if ub is None:    # lj/cut: pairs within the cutoff (half list: each pair once)
        ub = r["neighbors"] / r["atoms"] if r["neighbors"] else None
    r["bond_updates_per_s_per_core"] = ps * ub / cores if ub else None
    return r


def steps_for(N):
    # about 2e7 particle-steps per run (1-10 s), at least 20 steps
    return max(20, int(2e7 / N))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", default="1e3,1e4,1e5,1e6")
    ap.add_argument("--ranks", default="1,2")
    ap.add_argument("--threads", default="1,2",
                    help="OpenMP threads per rank for the dlsm/omp runs ('' for none)")
    ap.add_argument("--models", default=",".join(MODELS))
    ap.add_argument("--repeat", type=int, default=1,
                    help="runs per case; the fastest is kept (this VM's run-to-run noise is ~10 %%)")
    ap.add_argument("--out", default=str(ROOT / "bench" / "results"))
    args = ap.parse_args()
    sizes = [int(float(s)) for s in args.sizes.split(",")]
    ranks = [int(r) for r in args.ranks.split(",")]
    threads = [int(t) for t in args.threads.split(",") if t]
    models = args.models.split(",")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    results = []
    # serial: in rounds over all models and sizes, the fastest of each kept
    serial = {}
    for k in range(args.repeat):
        for model in models:
            for N in sizes:
                r = run_one(model, N, 1, steps_for(N))
                print(f"round {k + 1}: {model:14s} N={r['atoms']:8d} np=1 loop {r['loop']:.3g} s", flush=True)
                if (model, N) not in serial or r["loop"] < serial[model, N]["loop"]:
                    serial[model, N] = r
    for model in models:
        for N in sizes:
            r = serial[model, N]
            results.append(r)
            print(f"{model:14s} N={r['atoms']:8d} np=1 {r['particle_steps_per_s_per_core']:.3g} p-s/s "
                  f"{(r['bond_updates_per_s_per_core'] or 0):.3g} bonds/s maxrss {r['maxrss_kb']} kB", flush=True)
    for model in models:
        # parallel: strong scaling at the largest size up to 1e5, weak scaling at N per rank
        Np = min(max(sizes), 100000)
        for nr in ranks:
            if nr == 1:
                continue
            for kind, N in (("strong", Np), ("weak", Np * nr)):
                r = min((run_one(model, N, nr, steps_for(Np)) for _ in range(args.repeat)),
                        key=lambda r: r["loop"])
                r["scaling"] = kind
                results.append(r)
                print(f"{model:14s} N={r['atoms']:8d} np={nr} ({kind}) "
                      f"{r['particle_steps_per_s_per_core']:.3g} p-s/s/core comm {r['comm_pct']} %", flush=True)
        # threads: dlsm/omp on one rank, the runs of each thread count alternating
        if model in OMP_MODELS and threads:
            runs = {t: [] for t in threads}
            for _ in range(args.repeat):
                for t in threads:
                    runs[t].append(run_one(model, Np, 1, steps_for(Np), threads=t))
            for t in threads:
                r = min(runs[t], key=lambda r: r["loop"])
                results.append(r)
                print(f"{model + '/omp':14s} N={r['atoms']:8d} threads={t} loop {r['loop']:.3g} s", flush=True)

    meta = dict(date=time.strftime("%Y-%m-%d %H:%M"), host=os.uname().nodename, cpus=os.cpu_count(),
                lammps="4 Feb 2025", sizes=sizes, ranks=ranks, threads=threads)
    (out / "bench.json").write_text(json.dumps(dict(meta=meta, results=results), indent=1))
    write_report(out, meta, results)


def memory_per_particle(results, model):
    serial = sorted((r for r in results if r["model"] == model and r["ranks"] == 1 and not r.get("threads")),
                    key=lambda r: r["atoms"])
    if len(serial) < 2:
        return None
    a, b = serial[-2], serial[-1]
    return (b["maxrss_kb"] - a["maxrss_kb"]) * 1024 / (b["atoms"] - a["atoms"])


def write_report(out, meta, results):
    lines = [f"# Benchmark results ({meta['date']}, {meta['cpus']} cores, LAMMPS {meta['lammps']})", "",
             "Per core, serial runs. Ratios are per unique bond-update, relative to dlsm (shear on).", "",
             "| model | N | particle-steps/s | bond-updates/s | dlsm speed / model speed |",
             "|---|---|---|---|---|"]
    serial = [r for r in results if r["ranks"] == 1 and not r.get("threads")]
    ref = {r["N_target"]: r["bond_updates_per_s_per_core"] for r in serial if r["model"] == "dlsm"}
    for r in serial:
        b = r["bond_updates_per_s_per_core"]
        ratio = f"{ref[r['N_target']] / b:.2f}" if b and r["N_target"] in ref else "-"
        lines.append(f"| {r['model']} | {r['atoms']} | {r['particle_steps_per_s_per_core']:.3g} | "
                     f"{b:.3g} | {ratio} |" if b else
                     f"| {r['model']} | {r['atoms']} | {r['particle_steps_per_s_per_core']:.3g} | - | - |")
    lines += ["", "Memory per particle (growth of peak resident memory between the two largest sizes):", "",
              "| model | bytes/particle |", "|---|---|"]
    for model in dict.fromkeys(r["model"] for r in results):
        m = memory_per_particle(results, model)
        lines.append(f"| {model} | {m:.0f} |" if m else f"| {model} | - |")
    par = [r for r in results if r["ranks"] > 1 and not r.get("threads")]
    if par:
        lines += ["", "Parallel (per core; efficiency = per-core throughput / serial throughput at the same "
                  "N per rank):", "", "| model | scaling | ranks | N | particle-steps/s/core | efficiency | comm % |",
                  "|---|---|---|---|---|---|---|"]
        for r in par:
            Nrank = r["atoms"] // r["ranks"] if r["scaling"] == "weak" else r["atoms"]
            base = [s for s in serial if s["model"] == r["model"] and abs(s["atoms"] - Nrank) < 0.2 * Nrank]
            eff = r["particle_steps_per_s_per_core"] / base[0]["particle_steps_per_s_per_core"] \
                if base and r["scaling"] == "weak" else None
            if r["scaling"] == "strong":
                base = [s for s in serial if s["model"] == r["model"] and s["atoms"] == r["atoms"]]
                eff = r["particle_steps_per_s_per_core"] / base[0]["particle_steps_per_s_per_core"] if base else None
            lines.append(f"| {r['model']} | {r['scaling']} | {r['ranks']} | {r['atoms']} | "
                         f"{r['particle_steps_per_s_per_core']:.3g} | {eff:.2f} | {r['comm_pct']} |"
                         if eff else f"| {r['model']} | {r['scaling']} | {r['ranks']} | {r['atoms']} | "
                         f"{r['particle_steps_per_s_per_core']:.3g} | - | {r['comm_pct']} |")
    thr = [r for r in results if r.get("threads")]
    if thr:
        lines += ["", "Threads (pair_style dlsm/omp, -sf omp -pk omp T, one rank; speed-up = loop time of "
                  "dlsm/omp on 1 thread / on T threads; vs dlsm = loop time of dlsm / of dlsm/omp on T threads):",
                  "", "| model | N | threads | loop s | speed-up | vs dlsm |", "|---|---|---|---|---|---|"]
        for r in thr:
            one = [s for s in thr if s["model"] == r["model"] and s["threads"] == 1 and s["atoms"] == r["atoms"]]
            plain = [s for s in serial if s["model"] == r["model"] and s["atoms"] == r["atoms"]]
            lines.append(f"| {r['model']}/omp | {r['atoms']} | {r['threads']} | {r['loop']:.3g} | "
                         + (f"{one[0]['loop'] / r['loop']:.2f}" if one else "-") + " | "
                         + (f"{plain[0]['loop'] / r['loop']:.2f}" if plain else "-") + " |")
    (out / "bench.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    for model in dict.fromkeys(r["model"] for r in serial):
        rs = sorted((r for r in serial if r["model"] == model), key=lambda r: r["atoms"])
        ax.loglog([r["atoms"] for r in rs], [r["particle_steps_per_s_per_core"] for r in rs], "o-", label=model)
    ax.set_xlabel("particles N")
    ax.set_ylabel("particle-steps / s / core")
    ax.set_title("Throughput (flat = cost linear in N)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "throughput.png", dpi=120)


if __name__ == "__main__":
    main()
