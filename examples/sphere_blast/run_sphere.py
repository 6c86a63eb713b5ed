"""Blasting inside a sphere (the paper's Fig. 20): runs in.sphere_blast for the weak and the
strong material (Un* 2.5e-3 and 3.5e-3 mm at 1 mm), finds when the first crack reaches the
outer surface, and draws the crack over time (the symmetry plane z = 0 and the outer surface
seen along (1, 1, 1)), the crack area against time and the energy budget.

    /usr/bin/python3 run_sphere.py [--np 1] [--jobs 2] [--lmp ../../build/lmp] [--out runs]
                                   [--replot]

Each case runs in OUT/NAME (sphere_NAME.txt, dump.NAME, log.lammps); figures OUT/sphere.png,
OUT/area.png, OUT/energy.png; OUT/results.json and OUT/table.md hold the numbers. Both cases
take about 2 minutes on 2 cores.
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
from dlsm_cracks import components  # noqa: E402
from dlsm_pattern import snapshots  # noqa: E402

D, R, RS = 0.001, 0.050, 0.020       # in.sphere_blast's spacing, outer and source radii (m)
CRACKED = 0.25                       # damage of a cracked particle (a sc crack face: 5/18)
LINK = 1.5                           # cracked particles within 1.5 d belong to one crack
CASES = {"weak": {"Unstar": 2.5e-3}, "strong": {"Unstar": 3.5e-3}}
TIMES = (15e-6, 22.5e-6, 30e-6, 60e-6)


def launcher(np_):
    if np_ == 1:
        return []
    return ["mpirun", "-np", str(np_), "--oversubscribe"] + \
        (["--allow-run-as-root"] if os.geteuid() == 0 else [])


def run_case(lmp, np_, name, out):
    work = out / name
    work.mkdir(parents=True, exist_ok=True)
    cmd = launcher(np_) + [str(lmp), "-in", str(HERE / "in.sphere_blast"), "-var", "name", name]
    for k, v in CASES[name].items():
        cmd += ["-var", k, str(v)]
    subprocess.run(cmd + ["-log", "log.lammps", "-screen", "none"], cwd=work, check=True)


def frames(work, name):
    """{step: (x, y, z, damage)} of the dump."""
    result = {}
    for step, cols, rows in snapshots(str(work / f"dump.{name}")):
        ix = [cols.index(c) for c in ("x", "y", "z", "c_dmg")]
        result[step] = tuple(rows[:, i] for i in ix)
    return result


def reaches_surface(x, y, z, v):
    """Whether a crack (a cluster of cracked particles) joins the source's wall to the outer
    surface."""
    c = v >= CRACKED
    p = np.c_[x[c], y[c], z[c]]
    if len(p) == 0:
        return False
    labels, _ = components(p, LINK * D)
    r = np.linalg.norm(p, axis=1)
    inner = set(labels[r < RS + 2 * D].tolist())
    outer = set(labels[r > R - LINK * D].tolist())
    return bool(inner & outer)


def timestep(work):
    return float(re.findall(r"^timestep ([-+.eE0-9]+)\s*$", (work / "log.lammps").read_text(),
                            re.M)[-1])


def result(out, name):
    work = out / name
    t, W, pe, ke, rel, broken, area, nsurf = np.loadtxt(work / f"sphere_{name}.txt", unpack=True)
    first = t[np.argmax(nsurf > 0)] if np.any(nsurf > 0) else None
    dt = timestep(work)
    fr = frames(work, name)
    joined = next((s * dt for s in sorted(fr) if reaches_surface(*fr[s])), None)
    return {"name": name, "Unstar": CASES[name]["Unstar"], "first_surface_crack_s": first,
            "crack_joins_source_to_surface_by_s": joined, "broken": int(broken[-1]),
            "area_m2": area[-1], "work_J": W[-1], "balance": (pe[-1] + ke[-1] + rel[-1]) / W[-1],
            "end_s": t[-1]}


def sphere_figure(out, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = list(CASES)
    fig, axes = plt.subplots(2 * len(names), len(TIMES), figsize=(2.6 * len(TIMES),
                                                                  2.6 * 2 * len(names)))
    e = np.array([1.0, 1.0, 1.0]) / np.sqrt(3)          # view direction of the surface
    u = np.array([1.0, -1.0, 0.0]) / np.sqrt(2)
    w = np.cross(e, u)
    for k, name in enumerate(names):
        work = out / name
        dt = timestep(work)
        fr = frames(work, name)
        steps = np.array(sorted(fr))
        for j, tt in enumerate(TIMES):
            step = int(steps[np.argmin(np.abs(steps * dt - tt))])
            x, y, z, v = fr[step]
            ax = axes[2 * k, j]
            sec = z < 0.5 * D                          # the symmetry plane z = 0
            ax.scatter(x[sec] * 1e3, y[sec] * 1e3, c=v[sec], s=1.5, marker="s", cmap="inferno_r",
                       vmin=0, vmax=1, linewidths=0)
            a = np.linspace(0, np.pi / 2, 100)
            for rad in (RS, R):
                ax.plot(rad * 1e3 * np.cos(a), rad * 1e3 * np.sin(a), "k", lw=0.5)
            ax.set_aspect("equal")
            ax.set_xlim(0, 52)
            ax.set_ylim(0, 52)
            ax.set_title(f"{name}, z = 0, {step * dt * 1e6:.0f} us", fontsize=8)
            ax.set_xticks([])
            ax.set_yticks([])
            ax = axes[2 * k + 1, j]
            shell = np.sqrt(x * x + y * y + z * z) > R - LINK * D
            p = np.c_[x[shell], y[shell], z[shell]]
            ax.scatter(p @ u * 1e3, p @ w * 1e3, c=v[shell], s=1.5, marker="s", cmap="inferno_r",
                       vmin=0, vmax=1, linewidths=0)
            ax.set_aspect("equal")
            ax.set_title(f"{name}, outer surface, {step * dt * 1e6:.0f} us", fontsize=8)
            ax.axis("off")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def curves(out, results, area_png, energy_png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    for name in CASES:
        t, W, pe, ke, rel, broken, area, nsurf = np.loadtxt(out / name / f"sphere_{name}.txt",
                                                            unpack=True)
        line, = ax.plot(t * 1e6, area * 1e4, label=f"{name} (Un* {CASES[name]['Unstar'] * 1e3:g}e-3 mm)")
        first = results[name]["first_surface_crack_s"]
        if first:
            ax.axvline(first * 1e6, color=line.get_color(), ls=":", lw=0.8)
    ax.set_xlabel("time (us)")
    ax.set_ylabel("crack area (cm^2, 1/8 sphere)")
    ax.legend(fontsize=8, title="dotted: first crack on the outer surface", title_fontsize=7)
    fig.tight_layout()
    fig.savefig(area_png, dpi=110)
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    t, W, pe, ke, rel, broken, area, nsurf = np.loadtxt(out / "strong" / "sphere_strong.txt",
                                                        unpack=True)
    ax.plot(t * 1e6, W, "k", label="work of the blast")
    ax.plot(t * 1e6, pe, label="elastic")
    ax.plot(t * 1e6, ke, label="kinetic")
    ax.plot(t * 1e6, rel, label="released by breaking")
    ax.plot(t * 1e6, pe + ke + rel, "k--", lw=0.8, label="elastic + kinetic + released")
    ax.set_xlabel("time (us)")
    ax.set_ylabel("energy (J, 1/8 sphere)")
    ax.set_title("strong material", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(energy_png, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--lmp", default=str(HERE / "../../build/lmp"))
    ap.add_argument("--out", default=str(HERE / "runs"))
    ap.add_argument("--replot", action="store_true")
    args = ap.parse_args()
    out = Path(args.out)
    if not args.replot:
        with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            list(pool.map(lambda n: run_case(args.lmp, args.np, n, out), CASES))
    results = {n: result(out, n) for n in CASES}
    (out / "results.json").write_text(json.dumps(results, indent=1))
    rows = ["| material | Un* (mm at 1 mm) | first cracked particle on the outer surface (us) | "
            "a crack joins the source to the surface by (us, dump interval) | broken bonds | "
            "crack area (cm^2) | (elastic + kinetic + released) / work |",
            "|---|---|---|---|---|---|---|"]
    for n, r in results.items():
        first = f"{r['first_surface_crack_s'] * 1e6:.1f}" if r["first_surface_crack_s"] else "-"
        joined = (f"{r['crack_joins_source_to_surface_by_s'] * 1e6:.1f}"
                  if r["crack_joins_source_to_surface_by_s"] else "-")
        rows.append(f"| {n} | {r['Unstar'] * 1e3:g}e-3 | {first} | {joined} | {r['broken']} | "
                    f"{r['area_m2'] * 1e4:.1f} | {r['balance']:.3f} |")
    text = "\n".join(rows) + "\n"
    (out / "table.md").write_text(text)
    print(text)
    w, s = results["weak"]["first_surface_crack_s"], results["strong"]["first_surface_crack_s"]
    if w and s:
        print(f"the weak material's first crack reaches the surface {(s - w) * 1e6:.1f} us earlier")
    sphere_figure(out, out / "sphere.png")
    curves(out, results, out / "area.png", out / "energy.png")


if __name__ == "__main__":
    main()
