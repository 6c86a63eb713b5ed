"""Geometry factors Y_I and Y_II of the SCB specimen with an inclined crack, computed by the
project itself, and the critical stress intensity factors of the paper's Eqs. 15-16:

    K_If = P sqrt(pi a) Y_I / (2 R t),    K_IIf = P sqrt(pi a) Y_II / (2 R t)

(the normalisation of the ISRM SCB method, Kuruppu et al. 2014, for mode I).

    /usr/bin/python3 sif_scb.py [--betas 0 30 54] [--d 0.001] [--np 2] [--fit]   lattice
    /usr/bin/python3 sif_scb.py --fe [--betas 0 30 54]     finite elements -> factors_mixed.json
    /usr/bin/python3 sif_scb.py --table [--loads 0:193.4 30:199.6 54:259.3]

**Lattice** (the default): an elastic run of in.scb and tools/dlsm_sif.py at the crack tip.
The specimen is in.scb's (D 95, a 16.4 mm, s/R 0.5) as a plate of two particle layers with
`surface mirror` (plane stress with the input's E and nu exactly: the factors of a plane
body do not depend on its thickness), the notch a sharp crack (bonds cut along the segment
from the flat edge, `dlsm_crack`, half a spacing off the centre line so that no particle
centre lies on it) instead of in.scb's slot, and the material unbreakable (Un = 0). The pin
is driven down as in in.scb, then held while the damping settles the body; K and P are read
in that state, from the paper's 10th and 15th particles behind the tip or (--fit) a line
through all those from 0.15 a to 0.45 a (read_points). An inclined crack's faces are steps
of the square lattice: their particles are not at the positions k d behind the tip, nor upper
opposite lower, so dlsm_sif.py interpolates each face's displacement along the crack to those
positions (`interpolate`; for beta = 0 it changes the r at which each face is read by 0.1 d:
the cut ends 0.4 d past a particle row). The ISRM formula for beta = 0, Y' = -1.297 + 9.516
(S/2R) - (0.47 + 16.457 (S/2R)) a/R + (1.071 + 34.401 (S/2R)) (a/R)^2 (S/2R = 0.5 here: 2.655
at a/R = 0.345), is printed beside it.

**Finite elements** (`--fe`): ../toughness/fe_crack.py's plane-stress triangles on a grid
turned so that the notch lies on a grid line, cells of 0.25 and 0.125 mm extrapolated, |K|
from the compliance and the split into K_I and K_II from the faces' displacements
(fe_crack.y_scb_mixed), at a = 16.5 mm (a/R 0.347: the tip on the grid), and the lattice's
two readings applied to the finite elements' faces at each d of READ_AT (fe_readings). About
three minutes per angle. All go to factors_mixed.json.

**Critical SIFs** (`--table`): K_If, K_IIf of each specimen of Table 3 (its own a, D, t and
peak load; the factors of its angle at the nominal a/R) and, with --loads, of simulated peak
loads per angle (the Table 3 specimens' mean a, D and t). Signs: K_II > 0 when the face on the
notch's left (seen from the mouth) slides toward the tip; the factors of the notch inclined
toward +x have Y_II < 0.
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

require("numpy")

import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "../../tools"))
sys.path.insert(0, str(HERE / "../toughness"))
import dlsm_sif  # noqa: E402
import fe_crack  # noqa: E402
from calibrate import material_line, run_scb  # noqa: E402
from run_modes import TABLE3  # noqa: E402

FACTORS = HERE / "factors_mixed.json"
A_FE = 0.0165        # m: the FE crack length (a multiple of its cells, like R)
SPAN_S_OVER_R = 0.5  # supports at +-s, s / R (Table 3)
READ_AT = (0.001, 0.0005, 0.00025)   # particle sizes (m) whose lattice reading --fe repeats
READ_RANGE = (0.15, 0.45)   # r / a of the points k d read (a least-squares line through them)

D_SCB, A_SCB, T_PLATE = 0.095, 0.0164, 2    # diameter, crack length (m), plate layers
BAND = 1.0      # crack-face band of dlsm_sif (in d): an inclined cut has face particles up to d
                # off its line, and one near every position k d behind the tip only within d


def isrm_y(a_over_r, s_over_2r=0.5):
    """ISRM suggested method for SCB (Kuruppu et al. 2014): the mode I factor Y'."""
    b, s = a_over_r, s_over_2r
    return -1.297 + 9.516 * s - (0.47 + 16.457 * s) * b + (1.071 + 34.401 * s) * b * b


def elastic_script(beta, d, ramp_steps, hold_steps):
    """in.scb made elastic, with a sharp inclined crack and a displacement dump; returns the
    script and the crack's tip."""
    # (its ramp and hold replace the constant-speed loading's run: adapt no)
    text = "variable adapt index no\n" + (HERE / "in.scb").read_text()
    sb, cb = math.sin(math.radians(beta)), math.cos(math.radians(beta))
    off = (0.5 * d * cb, -0.5 * d * sb)
    tip = (off[0] + A_SCB * sb, off[1] + A_SCB * cb)
    repl = [
        ("delete_atoms group notch\n", ""),
        ("pair_style dlsm ${model}\n", "pair_style dlsm ${model} surface mirror\n"),
        ('if "${beta} != 0 || ${lattice} == packing" then "run 0 post no" &\n'
         '  "dlsm_crack segment 0 0 $(v_a*v_sb) $(v_a*v_cb)"\n',
         f"run 0 post no\ncompute disp all displace/atom\n"
         f"dlsm_crack segment {off[0] - 2 * d * sb:.10e} {off[1] - 2 * d * cb:.10e} "
         f"{tip[0]:.10e} {tip[1]:.10e}\n"),
        ("run ${nmax}\n", f"unfix stop\nrun {ramp_steps}\nunfix load\nvelocity pin set 0 0 0\n"
                         f"run {hold_steps}\n"
                         "write_dump all custom sif.dump id x y z c_disp[1] c_disp[2] "
                         "c_disp[3] modify sort id format float %.12g\n"
                         'print "Load: $(v_load:%.12g) N"\n'),
    ]
    for old, new in repl:
        if old not in text:
            raise SystemExit(f"sif_scb: in.scb no longer has {old.strip()!r}")
        text = text.replace(old, new)
    return text, tip


def read_points(d, a=A_SCB):
    """The particles k behind the tip that the fitted reading (--fit) uses: all with k d in
    READ_RANGE times a. On an inclined crack the values K*(r) zigzag by +-1.5 % from one
    particle to the next (the faces' steps), which the paper's 10th and 15th points turn into
    +-8 % at 0.25 mm; a line through all of them does not. At 1 mm they are the 3rd to 7th
    particles, too near the tip for the lattice (README.md)."""
    k0 = math.ceil(READ_RANGE[0] * a / d - 1e-9)
    k1 = math.floor(READ_RANGE[1] * a / d + 1e-9)
    return tuple(range(k0, k1 + 1))


def factors(lmp, np_, beta, d, work, ramp_steps=30000, hold_steps=20000,
            points=dlsm_sif.DEFAULT_POINTS):
    name, E, nu, rho, _, _ = material_line(HERE / "../../potentials/rock.dlsm", "johnstone")
    pot = Path(work) / "elastic.dlsm"
    pot.write_text(f"# DATE: elastic UNITS: si\n{name} {E} {nu} {rho} 0 0\n")
    script, tip = elastic_script(beta, d, ramp_steps, hold_steps)
    (Path(work) / "in.sif").write_text(script)
    t = T_PLATE * d
    load, text = run_scb(lmp, np_, {"d": d, "beta": beta, "t": t, "potfile": pot,
                                    "E": E, "nu": nu, "rho": rho}, work,
                         script=Path(work) / "in.sif", result="Load")
    c = dlsm_sif.read_dump(str(Path(work) / "sif.dump"))
    pos = np.column_stack([c["x"], c["y"], c["z"]])
    disp = np.column_stack([c["c_disp[1]"], c["c_disp[2]"], c["c_disp[3]"]])
    r = dlsm_sif.sif(pos, disp, tip=tip, theta_deg=90.0 - beta, E=float(E), nu=float(nu),
                     spacing=d, band=BAND * d, interpolate=True,
                     points=points or read_points(d))        # None: read_points
    norm = 2 * (0.5 * D_SCB) * t / (abs(load) * math.sqrt(math.pi * A_SCB))
    return r["KI"] * norm, r["KII"] * norm, load


def fe_factors(beta, h_mm=0.25):
    """(Y_I, Y_II, bound) of the SCB of D_SCB with a crack of A_FE inclined by beta, from
    ../toughness/fe_crack.py (lengths in mm there)."""
    R = 0.5e3 * D_SCB
    return fe_crack.y_scb_mixed(R, h_mm, 1e3 * A_FE, 2 * SPAN_S_OVER_R * R, beta)


def fe_readings(beta, spacings, h_mm=0.25):
    """{"two_points": {d: (Y_I, Y_II)}, "fit": {...}}: the lattice's two readings (dlsm_sif's
    extrapolation from the paper's points k d behind the tip, and from read_points) applied
    to the finite-element faces (cells of h_mm, one solution), for each particle size d (m):
    what the readings themselves give where the field is the continuum's."""
    R, a = 0.5e3 * D_SCB, 1e3 * A_FE
    G, kap = dlsm_sif.shear_modulus(fe_crack.E, fe_crack.NU), dlsm_sif.kappa(fe_crack.NU)
    points = {(name, d): np.array(ks) * 1e3 * d for d in spacings
              for name, ks in (("two_points", dlsm_sif.DEFAULT_POINTS),
                               ("fit", read_points(d, A_FE)))}
    rs = np.unique(np.concatenate(list(points.values())))
    make = fe_crack.scb_inclined(R, h_mm, 2 * SPAN_S_OVER_R * R, beta)
    V, U = fe_crack.face_jumps(make, a, rs)
    norm = 2 * R / math.sqrt(math.pi * a)          # unit load per unit thickness
    out = {"two_points": {}, "fit": {}}
    for (name, d), r in points.items():
        at = np.searchsorted(rs, r)
        ki, kii, _, _ = dlsm_sif.extrapolate(r, V[at], U[at], G, kap)
        out[name][d] = (ki * norm, kii * norm)
    return out


def critical_sifs(load, a, D, t, y_i, y_ii):
    """The paper's Eqs. 15-16: (K_If, K_IIf) in Pa m^0.5 from the peak load (N), the crack
    length, diameter and thickness (m)."""
    f = load * math.sqrt(math.pi * a) / (D * t)          # P sqrt(pi a) / (2 R t)
    return f * y_i, f * y_ii


def table(stored, loads):
    """Rows per angle: the experiments' K_If, K_IIf (MPa m^0.5: mean, min, max) and those of
    loads[beta] (N) with the angle's mean specimen."""
    rows = []
    for beta in sorted({r[0] for r in TABLE3}):
        y_i, y_ii = stored[str(beta)]["Y_I"], stored[str(beta)]["Y_II"]
        specimens = [r for r in TABLE3 if r[0] == beta]
        ks = [critical_sifs(1e3 * f_kn, 1e-3 * a, 1e-3 * D, 1e-3 * t, y_i, y_ii)
              for _, a, D, t, f_kn in specimens]
        row = {"beta": beta, "Y_I": y_i, "Y_II": y_ii,
               "KIf_exp": [1e-6 * f(k[0] for k in ks) for f in (statistics.mean, min, max)],
               "KIIf_exp": [1e-6 * f(abs(k[1]) for k in ks) for f in (statistics.mean, min, max)]}
        if beta in loads:
            mean = [statistics.mean(r[i] for r in specimens) * 1e-3 for i in (1, 2, 3)]
            k = critical_sifs(loads[beta], *mean, y_i, y_ii)
            row.update(KIf_sim=1e-6 * k[0], KIIf_sim=1e-6 * abs(k[1]))
        rows.append(row)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--betas", type=float, nargs="*", default=[0.0, 30.0, 54.0])
    ap.add_argument("--d", type=float, default=0.001, help="particle size (m)")
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--lmp", default=str(HERE / "../../build/lmp"))
    ap.add_argument("--ramp", type=int, default=30000, help="steps of the pin's travel")
    ap.add_argument("--hold", type=int, default=20000, help="steps held before reading")
    ap.add_argument("--fit", action="store_true",
                    help="read a line through all the particles with r / a in "
                         f"{READ_RANGE[0]:g}-{READ_RANGE[1]:g} instead of the paper's 10th "
                         "and 15th")
    ap.add_argument("--fe", action="store_true", help="finite elements, into factors_mixed.json")
    ap.add_argument("--table", action="store_true", help="K_If, K_IIf from factors_mixed.json")
    ap.add_argument("--loads", nargs="*", default=[], metavar="BETA:N",
                    help="simulated peak loads per angle for --table, e.g. 0:193.4")
    args = ap.parse_args()
    if args.table:
        if not FACTORS.exists():
            raise SystemExit(f"sif_scb: no {FACTORS.name}: run sif_scb.py --fe first")
        stored = json.loads(FACTORS.read_text())
        angles = sorted({r[0] for r in TABLE3})
        missing = [b for b in angles if str(b) not in stored]
        if missing:
            raise SystemExit(f"sif_scb: {FACTORS.name} has no factors for beta "
                             f"{', '.join(map(str, missing))}: run sif_scb.py --fe --betas "
                             + " ".join(map(str, missing)))
        loads = {}
        for item in args.loads:
            beta, _, load = item.partition(":")
            try:
                loads[int(beta)] = float(load)
            except ValueError:
                raise SystemExit(f"sif_scb: --loads takes BETA:N (e.g. 0:193.4), not {item!r}")
            if int(beta) not in angles:
                raise SystemExit(f"sif_scb: --loads {item}: Table 3's angles are "
                                 f"{', '.join(map(str, angles))}")
        print("# beta  Y_I  Y_II | experiments K_If [range], K_IIf [range] | simulated K_If "
              "K_IIf (MPa m^0.5)")
        for r in table(stored, loads):
            sim = (f" | {r['KIf_sim']:.4f} {r['KIIf_sim']:.4f}" if "KIf_sim" in r else "")
            print(f"{r['beta']:3d} {r['Y_I']:7.4f} {r['Y_II']:7.4f} | "
                  f"{r['KIf_exp'][0]:.4f} [{r['KIf_exp'][1]:.4f}, {r['KIf_exp'][2]:.4f}] "
                  f"{r['KIIf_exp'][0]:.4f} [{r['KIIf_exp'][1]:.4f}, {r['KIIf_exp'][2]:.4f}]{sim}")
        return
    if args.fe:
        stored = json.loads(FACTORS.read_text()) if FACTORS.exists() else {}
        print(f"# SCB D {D_SCB * 1e3:g} mm, a {A_FE * 1e3:g} mm, s/R {SPAN_S_OVER_R:g}, "
              "finite elements; ISRM Y'(beta 0) = "
              f"{isrm_y(A_FE / (0.5 * D_SCB), SPAN_S_OVER_R):.4f}")
        print("# beta  Y_I  Y_II  bound  then the lattice's readings of these faces (two "
              "points, then fit: Y_I Y_II) for d = " + ", ".join(f"{1e3 * d:g}" for d in READ_AT)
              + " mm")
        for beta in args.betas:
            yi, yii, bound = fe_factors(beta)
            read = fe_readings(beta, READ_AT)
            two, fit = read["two_points"], read["fit"]
            stored[f"{beta:g}"] = {"Y_I": yi, "Y_II": yii, "bound": bound,
                                   "a_over_R": A_FE / (0.5 * D_SCB), "s_over_R": SPAN_S_OVER_R,
                                   "read_two_points": {f"{d:g}": y for d, y in two.items()},
                                   "read_fit": {f"{d:g}": y for d, y in fit.items()}}
            print(f"{beta:5.1f} {yi:7.4f} {yii:7.4f}  {bound:.4f}  "
                  + "  ".join(f"{y[0]:.4f} {y[1]:.4f}" for y in two.values()) + "  fit: "
                  + "  ".join(f"{y[0]:.4f} {y[1]:.4f}" for y in fit.values()), flush=True)
            FACTORS.write_text(json.dumps(stored, indent=1, sort_keys=True) + "\n")
        return
    print(f"# SCB D {D_SCB * 1e3:g} mm, a {A_SCB * 1e3:g} mm, s/R 0.5, d {args.d * 1e3:g} mm; "
          f"ISRM Y'(beta 0) = {isrm_y(A_SCB / (0.5 * D_SCB)):.4f}")
    print("# beta  Y_I  Y_II  (load N)")
    for beta in args.betas:
        with tempfile.TemporaryDirectory() as work:
            try:
                yi, yii, load = factors(args.lmp, args.np, beta, args.d, work, args.ramp,
                                        args.hold, None if args.fit else dlsm_sif.DEFAULT_POINTS)
            except dlsm_sif.SIFError as e:        # e.g. a face shorter than 15 d
                print(f"{beta:5.1f} not read: {e}", flush=True)
                continue
        print(f"{beta:5.1f} {yi:7.4f} {yii:7.4f}  ({load:.4g})", flush=True)


if __name__ == "__main__":
    main()
