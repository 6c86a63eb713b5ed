"""Blasting in perforated plates (the paper's Figs. 16-17): runs in.blast_plate for each case,
counts the cracks around each hole (tools/dlsm_cracks.py), and draws the crack over time, the
energy budget and the sweep of the second phase's fraction and strength ratio.

    /usr/bin/python3 run_blast.py [--cases NAME ...] [--sweep] [--budget] [--packing] [--np 1]
                                  [--jobs 2] [--lmp ../../build/lmp] [--out runs] [--replot]

Each case runs in OUT/NAME (blast_NAME.txt, dump.NAME, bonds_NAME.txt: every bond's reference
vector and state at the end, log.lammps). Figures: OUT/sequence.png
(the main cases' damage at four times), OUT/energy.png (the budget of the homogeneous plate),
OUT/sweep.png (--sweep: fraction x ratio, with and without the middle hole), OUT/packing.png and
OUT/directions.png (--packing: the plates' final damage, the broken bonds' directions); tables:
OUT/table.md (cracks of every case run), OUT/budget.md (--budget: the energy balance against
the time step and the shear form); OUT/results.json has every number. The main four cases take
about a minute on 2 cores, the sweep 18 more runs (3 minutes), the budget 6 (3 minutes).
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

require("numpy", "matplotlib", "scipy")

import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "../../tools"))
from dlsm_cracks import analyse, arc_angles  # noqa: E402
from dlsm_pattern import damage_map, draw, snapshots  # noqa: E402

D = 0.001            # particle spacing (m), in.blast_plate's default
HOLES = [(-0.05, 0.0, 0.005), (0.05, 0.0, 0.005)]    # in.blast_plate's blast holes (m)
MIDDLE = (0.0, 0.0, 0.003)
CORE = 4.0           # cracks are counted where they leave 4 hole radii (20 mm)
TWO_PHASE = {"phase2": 0.2, "ratio": 3.0}            # the paper's Fig. 16c
CASES = {
    "homogeneous": ({}, "two holes, homogeneous"),
    "two_phase": (TWO_PHASE, "two holes, 20 % second phase at strength ratio 3"),
    "middle": ({"middle": 1}, "with the 6 mm middle hole, homogeneous"),
    "middle_two_phase": ({"middle": 1, **TWO_PHASE}, "with the middle hole, two-phase"),
}
FRACTIONS = (0.1, 0.2, 0.3)
RATIOS = (1 / 3, 2.0, 3.0)
for _m in (0, 1):
    for _f in FRACTIONS:
        for _r in RATIOS:
            CASES[f"sweep_m{_m}_f{_f:g}_r{_r:.3g}"] = (
                {"middle": _m, "phase2": _f, "ratio": _r},
                f"{'three' if _m else 'two'} holes, {_f:.0%} second phase, ratio {_r:.3g}")
for _s in ("yes", "conservative", "no"):
    for _dt in (0.3, 0.15):
        CASES[f"budget_{_s}_{_dt:g}"] = ({"shear": _s, "dtfrac": _dt},
                                         f"homogeneous, shear {_s}, dt {_dt:g} d/cp")
MAIN = ["homogeneous", "two_phase", "middle", "middle_two_phase"]
# the same plate cut from copies of a random tile (tools/dlsm_packing.py; issue 16, section 5):
# a 60 d tile of seed 5, rbond 2.5 d, its alpha_relaxed for nu 0.21 and thickness d; Un / d
# 3.5e-4 (ours: the lattice's 1.5e-4 breaks 1.7 times as many bonds on the packing, whose
# longer bonds reach Un at smaller strains; no strength calibration for packings yet)
PACKING = {"size": 60, "seed": 5, "rbond": 2.5, "Unstar": 3.5e-4}


def launcher(np_):
    if np_ == 1:
        return []
    return ["mpirun", "-np", str(np_), "--oversubscribe"] + \
        (["--allow-run-as-root"] if os.geteuid() == 0 else [])


def run_case(lmp, np_, name, variables, out):
    work = out / name
    work.mkdir(parents=True, exist_ok=True)
    cmd = launcher(np_) + [str(lmp), "-in", str(HERE / "in.blast_plate"), "-var", "name", name]
    for k, v in variables.items():
        cmd += ["-var", k, repr(v) if isinstance(v, float) else str(v)]
    subprocess.run(cmd + ["-log", "log.lammps", "-screen", "none"], cwd=work, check=True)


def packing_case(lmp, out):
    """The packing case's variables (the tile made and measured once, in OUT)."""
    import dlsm_packing
    m = dlsm_packing.prepared(Path(lmp).resolve(), out, PACKING["size"], PACKING["seed"], D,
                              PACKING["rbond"] * D, 0.21, D)
    return {"packing": m["data"], "vp": m["volume_per_particle"] / D,
            "alpha": m["alpha_relaxed"], "rbond": PACKING["rbond"] * D, "surface": "none",
            "Unstar": PACKING["Unstar"]}


def compare(out, names, png):
    """The final damage of the lattice's homogeneous and two-phase plates and the packing's."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(names), 1, figsize=(7, 3.5 * len(names)), squeeze=False)
    for ax, name in zip(axes[:, 0], names):
        x, y, v = final_damage(out / name, name)
        draw_plate(ax, x, y, v, CASES[name][0], CASES[name][1])
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)


def holes_of(variables):
    return HOLES + ([MIDDLE] if variables.get("middle") else [])


def final_damage(work, name):
    last = None
    for step, cols, rows in snapshots(str(work / f"dump.{name}")):
        last = (step, cols, rows)
    return damage_map(last[2], last[1], spacing=D)


def result(out, name):
    variables = CASES[name][0]
    work = out / name
    t, W, pe, ke, rel, broken = np.loadtxt(work / f"blast_{name}.txt", unpack=True)
    x, y, v = final_damage(work, name)
    holes, linked = analyse(x, y, v, holes_of(variables), D, core=CORE)
    gap = pe + ke + rel - W
    # each crack arc's angle at the core radius from the nearest direction 30 + 60 k degrees,
    # where the triangular lattice's cracks run (README): uniform angles give 30 / sqrt(3)
    off = [np.degrees(a) % 60.0 - 30.0 for hx, hy, hr in HOLES
           for a in arc_angles(x, y, v, (hx, hy), CORE * hr, D)]
    return {"lattice_offset_rms_deg": float(np.sqrt(np.mean(np.square(off)))) if off else 0.0,
            "name": name, "what": CASES[name][1], "variables": variables,
            "broken": int(broken[-1]), "work_J": W[-1], "released_J": rel[-1],
            "balance": (pe[-1] + ke[-1] + rel[-1]) / W[-1],
            "largest_gap_over_work": float(np.max(np.abs(gap)) / W[-1]),
            "holes": holes[:2], "linked": [list(p) for p in linked],
            "directions": directions(work, name), "front": crack_front(work, name) if not variables.get("middle") else {}}


DIR_BIN = 10.0    # bond-direction bins (degrees), centred on 0, 10, ..., 170
E, NU, RHO = 35.0e9, 0.21, 2450.0    # the plate (in.blast_plate's defaults: rock.dlsm plate)
FRONT_RADII = np.arange(0.010, 0.0801, 0.005)    # radii of the crack front's arrival times (m)
FRONT_FIT = (0.015, 0.040)    # the front's speed: the fit of its arrival times between (m)
FRONT_MAX = 0.080             # breaks farther from both blast holes are not the holes' cracks


def rayleigh_speed(E, nu, rho):
    """Rayleigh wave speed of a plane-stress plate (m/s): the root of the Rayleigh equation
    (2 - x)^2 = 4 sqrt(1 - x cs^2/cp^2) sqrt(1 - x), x = (c / cs)^2, with the plate's P and S
    speeds cp^2 = E / (rho (1 - nu^2)), cs^2 = E / (2 rho (1 + nu))."""
    from scipy.optimize import brentq
    cp2, cs2 = E / (rho * (1 - nu * nu)), E / (2 * rho * (1 + nu))
    x = brentq(lambda x: (2 - x) ** 2 - 4 * np.sqrt(1 - x * cs2 / cp2) * np.sqrt(1 - x), 0.5, 0.9999)
    return float(np.sqrt(x * cs2))


def local_rows(path):
    """The rows of all snapshots of a dump local file."""
    lines, rows, k = Path(path).read_text().splitlines(), [], 0
    while k < len(lines):
        n = int(lines[k + 3])
        rows += [[float(v) for v in line.split()] for line in lines[k + 9:k + 9 + n]]
        k += 9 + n
    return np.array(rows).reshape(-1, 5)


def crack_front(work, name):
    """The crack front about the blast holes from the record of the breaks (fix dlsm/broken:
    step, time, midpoint x, y, mode; broken_NAME.txt): the distance of each break from the
    nearer blast hole's centre, the front R(t) the farthest break so far (within FRONT_MAX), its
    arrival time at FRONT_RADII, and its speed: the slope of radius against arrival time between
    the FRONT_FIT radii, against the plate's Rayleigh speed. Not for the plates with the middle
    hole, whose own cracks lie within FRONT_MAX of the blast holes."""
    a = local_rows(work / f"broken_{name}.txt")
    if not len(a):
        return {"radii_m": [], "arrival_s": [], "speed": None}
    t, x, y = a[:, 1], a[:, 2], a[:, 3]
    r = np.min([np.hypot(x - hx, y - hy) for hx, hy, _ in HOLES], axis=0)
    order = np.argsort(t, kind="stable")
    t, r = t[order], np.where(r[order] < FRONT_MAX, r[order], 0.0)
    front = np.maximum.accumulate(r)
    arrival = [float(t[np.argmax(front >= q)]) if front[-1] >= q else None for q in FRONT_RADII]
    fit = [(q, ta) for q, ta in zip(FRONT_RADII, arrival)
           if ta is not None and FRONT_FIT[0] - 1e-9 <= q <= FRONT_FIT[1] + 1e-9]
    speed = float(np.polyfit([ta for _, ta in fit], [q for q, _ in fit], 1)[0]) if len(fit) > 2 else None
    cR = rayleigh_speed(E, NU, RHO)
    return {"radii_m": FRONT_RADII.tolist(), "arrival_s": arrival, "speed": speed,
            "rayleigh": cR, "speed_over_rayleigh": speed / cR if speed else None,
            "fit_points": len(fit)}


def front_figure(results, names, png):
    """The crack fronts' radius against time, with the Rayleigh speed's slope."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for name in names:
        f = results[name]["front"]
        pts = [(ta * 1e6, q * 1e3) for q, ta in zip(f["radii_m"], f["arrival_s"]) if ta is not None]
        if not pts:
            continue
        lab = name + (f" ({f['speed']:.0f} m/s, {f['speed_over_rayleigh']:.2f} c_R)" if f["speed"] else "")
        ax.plot(*zip(*pts), "o-", ms=3, label=lab)
    f = results[names[0]]["front"]
    t0 = next(ta for q, ta in zip(f["radii_m"], f["arrival_s"]) if ta is not None)
    tt = np.array([t0, t0 + 30e-6])
    ax.plot(tt * 1e6, (f["radii_m"][0] + f["rayleigh"] * (tt - t0)) * 1e3, "k:",
            label=f"Rayleigh speed c_R = {f['rayleigh']:.0f} m/s")
    ax.set_xlabel("time (us)")
    ax.set_ylabel("crack front: farthest break from a blast hole (mm)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)


def directions(work, name):
    """The reference directions of the bonds, as axes (mod 180 degrees) in bins of DIR_BIN
    centred on multiples of it, from bonds_NAME.txt (compute dlsm/bond/local batom1 batom2 dx0
    dy0 state at the end): the counts of all bonds and of the broken ones, and the broken ones' Pearson
    chi-square against two distributions: uniform, and that of all the model's bonds (what
    breaking without a preferred direction would give on this packing or lattice). Bins no
    bond has are left out of the second (a lattice's). The p-values assume independent bonds;
    bonds broken along one crack are not quite, so they are a guide, not a test."""
    from scipy.stats import chi2
    a = np.loadtxt(work / f"bonds_{name}.txt", skiprows=9, ndmin=2)
    ang = (np.degrees(np.arctan2(a[:, 3], a[:, 2])) + 0.5 * DIR_BIN) % 180.0
    nbin = int(round(180.0 / DIR_BIN))
    h_all = np.histogram(ang, nbin, (0.0, 180.0))[0]
    h_brk = np.histogram(ang[a[:, 4] == 1], nbin, (0.0, 180.0))[0]
    n = int(h_brk.sum())
    out = {"bin_deg": DIR_BIN, "all": h_all.tolist(), "broken": h_brk.tolist(), "n_broken": n}
    for key, ref in (("uniform", np.full(nbin, 1.0 / nbin)), ("bonds", h_all / h_all.sum())):
        use = ref > 0
        exp = n * ref[use]
        x2 = float(np.sum((h_brk[use] - exp) ** 2 / exp)) if n else 0.0
        dof = int(use.sum()) - 1
        out[key] = {"chi2": x2, "dof": dof, "p": float(chi2.sf(x2, dof)) if n else 1.0,
                    "max_rel_dev": float(np.max(np.abs(h_brk[use] / exp - 1.0))) if n else 0.0}
    return out


def direction_figure(results, names, png):
    """The broken bonds' direction histograms as shares of the uniform one: the lattice's plates
    (all in its three directions), and the packing's beside the direction distribution of all
    its bonds, with the Poisson band (2 sigma) of its count about the latter."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    lattice = [n for n in names if n != "packing"]
    fig, axes = plt.subplots(1 + ("packing" in names), 1, figsize=(7, 6), squeeze=False)
    axes = axes[:, 0]

    def shares(h):
        h = np.asarray(h, float)
        return h / (h.sum() / len(h))
    for k, name in enumerate(lattice):
        d = results[name]["directions"]
        centres = np.arange(len(d["broken"])) * d["bin_deg"]
        width = d["bin_deg"] / (len(lattice) + 1)
        axes[0].bar(centres + (k - 0.5 * (len(lattice) - 1)) * width, shares(d["broken"]), width,
                    label=f"{name} ({d['n_broken']} broken)")
    axes[0].axhline(1.0, color="k", lw=0.8, ls=":")
    axes[0].set_title("lattice: every broken bond in one of its three directions", fontsize=9)
    if "packing" in names:
        d = results["packing"]["directions"]
        centres = np.arange(len(d["broken"])) * d["bin_deg"]
        n, nbin = d["n_broken"], len(d["broken"])
        ref = shares(d["all"])
        sig = np.sqrt(ref * n / nbin) / (n / nbin)
        ax = axes[1]
        ax.fill_between(np.append(centres, 180.0) - 0.5 * d["bin_deg"], np.append(ref - 2 * sig, 0),
                        np.append(ref + 2 * sig, 0), step="post", color="0.85",
                        label="all its bonds +- 2 sigma (Poisson, the broken count)")
        ax.step(np.append(centres, 180.0) - 0.5 * d["bin_deg"], np.append(ref, ref[-1]),
                where="post", color="0.4", label="all its bonds")
        ax.step(np.append(centres, 180.0) - 0.5 * d["bin_deg"],
                np.append(shares(d["broken"]), shares(d["broken"])[-1]), where="post",
                color="C2", label=f"broken ({n}); chi2 / dof against all bonds "
                                  f"{d['bonds']['chi2']:.0f} / {d['bonds']['dof']}")
        ax.axhline(1.0, color="k", lw=0.8, ls=":")
        ax.set_ylim(0.7, 1.3)
        ax.set_title("random packing, homogeneous", fontsize=9)
    for ax in axes:
        ax.set_xlim(-0.5 * DIR_BIN, 180.0 - 0.5 * DIR_BIN)
        ax.set_ylabel("share / uniform share")
        ax.legend(fontsize=7)
    axes[-1].set_xlabel(f"bond direction (degrees, mod 180; bins of {DIR_BIN:g})")
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)


def direction_table(results, names):
    rows = ["| plate | broken bonds | chi2 / dof against uniform (p) | largest bin off uniform | "
            "chi2 / dof against the model's bonds (p) | largest bin off them |",
            "|---|---|---|---|---|---|"]
    for n in names:
        d = results[n]["directions"]
        u, b = d["uniform"], d["bonds"]
        rows.append(f"| {n} | {d['n_broken']} | {u['chi2']:.0f} / {u['dof']} ({u['p']:.2g}) | "
                    f"{u['max_rel_dev']:.0%} | {b['chi2']:.0f} / {b['dof']} ({b['p']:.2g}) | "
                    f"{b['max_rel_dev']:.0%} |")
    return "\n".join(rows) + "\n"


def speed_text(front):
    if not front.get("speed"):
        return "-"
    return f"{front['speed']:.0f} ({front['speed_over_rayleigh']:.2f})"


def table(results, names):
    rows = ["| case | what | broken bonds | cracks leaving 20 mm (left, right) | their rms angle "
            "from the lattice's crack directions (deg) | crossings at 40 / 80 mm | longest reach "
            "(mm) | branched | holes linked | crack front speed 15-40 mm (m/s, / c_R) |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for n in names:
        r = results[n]
        h = r["holes"]
        cross = " ; ".join("/".join(str(c) for c in list(x["crossings"].values())[1:]) for x in h)
        link = ", ".join(f"{i}-{j}" for i, j in r["linked"]) or "no"
        rows.append(f"| {n} | {r['what']} | {r['broken']} | {h[0]['count']}, {h[1]['count']} | "
                    f"{r['lattice_offset_rms_deg']:.1f} | {cross} | {h[0]['longest'] * 1e3:.0f}, {h[1]['longest'] * 1e3:.0f} | "
                    f"{h[0]['branched']}, {h[1]['branched']} | {link} | {speed_text(r['front'])} |")
    return "\n".join(rows) + "\n"


def draw_plate(ax, x, y, v, variables, title):
    import matplotlib.pyplot as plt
    draw(ax, x * 1e3, y * 1e3, v, D * 1e3, vmax=1.0)
    ax.add_patch(plt.Rectangle((-200, -100), 400, 200, fill=False, lw=0.5))
    for hx, hy, hr in holes_of(variables):
        ax.add_patch(plt.Circle((hx * 1e3, hy * 1e3), hr * 1e3, color="tab:blue", lw=0.5,
                                fill=False))
    ax.set_xlim(-202, 202)
    ax.set_ylim(-102, 102)
    ax.axis("off")
    ax.set_title(title, fontsize=8)


def sequence(out, names, png, times=(10e-6, 25e-6, 50e-6, 150e-6)):
    """Damage of each case at (about) these times: the dump snapshots nearest them."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(names), len(times), figsize=(3.2 * len(times),
                                                              1.75 * len(names)), squeeze=False)
    for row, name in zip(axes, names):
        work = out / name
        dt = float(re.findall(r"^timestep ([-+.eE0-9]+)\s*$", (work / "log.lammps").read_text(),
                              re.M)[-1])
        frames = {step: (cols, rows) for step, cols, rows in snapshots(str(work / f"dump.{name}"))}
        steps = np.array(sorted(frames))
        for ax, t in zip(row, times):
            step = int(steps[np.argmin(np.abs(steps * dt - t))])
            x, y, v = damage_map(frames[step][1], frames[step][0], spacing=D)
            draw_plate(ax, x, y, v, CASES[name][0], f"{name}, {step * dt * 1e6:.0f} us")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def energy(out, name, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t, W, pe, ke, rel, broken = np.loadtxt(out / name / f"blast_{name}.txt", unpack=True)
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    us = t * 1e6
    ax.plot(us, W * 1e3, "k", label="work of the blast")
    ax.plot(us, pe * 1e3, label="elastic")
    ax.plot(us, ke * 1e3, label="kinetic")
    ax.plot(us, rel * 1e3, label="released by breaking")
    ax.plot(us, (pe + ke + rel) * 1e3, "k--", lw=0.8, label="elastic + kinetic + released")
    ax.set_xlabel("time (us)")
    ax.set_ylabel("energy (mJ; plate 1 mm thick)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def sweep(out, results, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2 * len(FRACTIONS), len(RATIOS),
                             figsize=(3.2 * len(RATIOS), 1.75 * 2 * len(FRACTIONS)))
    for m in (0, 1):
        for i, f in enumerate(FRACTIONS):
            for j, r in enumerate(RATIOS):
                name = f"sweep_m{m}_f{f:g}_r{r:.3g}"
                x, y, v = final_damage(out / name, name)
                draw_plate(axes[m * len(FRACTIONS) + i, j], x, y, v, CASES[name][0],
                           f"{'three' if m else 'two'} holes, {f:.0%} at ratio {r:.3g}: "
                           f"{results[name]['broken']} broken")
    fig.tight_layout()
    fig.savefig(png, dpi=100)


def budget_table(results):
    rows = ["| shear | dt / (d / cp) | broken bonds | (elastic + kinetic + released) / work at "
            "the end (155 us) | largest gap / final work |", "|---|---|---|---|---|"]
    for s in ("yes", "conservative", "no"):
        for dt in (0.3, 0.15):
            r = results[f"budget_{s}_{dt:g}"]
            rows.append(f"| {s} | {dt:g} | {r['broken']} | {r['balance']:.4f} | "
                        f"{r['largest_gap_over_work']:.4f} |")
    return "\n".join(rows) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", nargs="*", choices=sorted(CASES), default=None)
    ap.add_argument("--sweep", action="store_true", help="also the fraction x ratio sweep")
    ap.add_argument("--budget", action="store_true", help="also the time-step and shear study")
    ap.add_argument("--packing", action="store_true",
                    help="also the plate on a random packing (and packing.png)")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    ap.add_argument("--jobs", type=int, default=2, help="runs at once")
    ap.add_argument("--lmp", default=str(HERE / "../../build/lmp"))
    ap.add_argument("--out", default=str(HERE / "runs"))
    ap.add_argument("--replot", action="store_true", help="do not run: remake figures and tables")
    args = ap.parse_args()
    out = Path(args.out)
    names = list(args.cases) if args.cases else list(MAIN)
    if args.sweep:
        names += [n for n in CASES if n.startswith("sweep_")]
    if args.budget:
        names += [n for n in CASES if n.startswith("budget_")]
    if args.packing:
        CASES["packing"] = (packing_case(args.lmp, out),
                            "two holes, random packing, homogeneous")
        names += ["packing"]
    if not args.replot:
        with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            list(pool.map(lambda n: run_case(args.lmp, args.np, n, CASES[n][0], out), names))
    results = {n: result(out, n) for n in names}
    (out / "results.json").write_text(json.dumps(results, indent=1))
    text = table(results, [n for n in names if not n.startswith("budget_")])
    (out / "table.md").write_text(text)
    print(text)
    shown = [n for n in MAIN if n in results]
    if shown:
        sequence(out, shown, out / "sequence.png")
    if "homogeneous" in results:
        energy(out, "homogeneous", out / "energy.png")
    if args.sweep:
        sweep(out, results, out / "sweep.png")
    if args.packing:
        shown = [n for n in ("homogeneous", "two_phase", "packing") if n in results]
        compare(out, shown, out / "packing.png")
        direction_figure(results, shown, out / "directions.png")
        front_figure(results, shown, out / "front.png")
        print(direction_table(results, shown))
    if args.budget:
        text = budget_table(results)
        (out / "budget.md").write_text(text)
        print(text)


if __name__ == "__main__":
    main()
