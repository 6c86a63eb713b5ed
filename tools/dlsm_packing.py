"""Irregular (random) 2d and 3d packings for pair_style dlsm, and their geometry coefficient
alpha.

    /usr/bin/python3 dlsm_packing.py tile OUT.data [--dim 2|3] [--size 30] [--fraction F]
                                     [--seed 1] [--d 1.0] [--units lj] [--lmp ../build/lmp]
    /usr/bin/python3 dlsm_packing.py measure TILE.data --rbond 2.5 --nu 0.2 [--dim 2|3]
                                     [--plane stress|strain] [--thickness 1.0] [--lmp ...]
    /usr/bin/python3 dlsm_packing.py strength TILE.data --rbond 2.5 --nu 0.2 [--dim 2|3]
                                     [--ultimate deformation|strain] [--axis x|y|z] [--lmp ...]

tile: a periodic square (--dim 2, the default) or cube (--dim 3) of side SIZE d holding
FRACTION times the particles of the densest lattice of spacing d (2d: the triangular, 2 /
sqrt(3) / d^2 per area, FRACTION 0.85 by default; 3d: fcc, sqrt(2) / d^3 per volume, 0.8),
placed at random by LAMMPS's create_atoms random (no two closer than 0.6 d) and relaxed by
pair_style soft (cutoff d) and minimize, so that few pairs stay closer than about d (both
defaults are about 0.93 of random close packing, 0.84 and 0.64 of the area or volume).
Written with write_data (atom style atomic, no coefficients). A body is cut from copies of the
tile in the user's input:

    read_data tile.data
    replicate 8 4 1                 # the tile repeats: keep SIZE well above the features
    change_box all boundary s s p
    region body ...                 # then delete_atoms region outside ...

measure: the packing's numbers for pair_style dlsm with this rbond: the volume per particle
V_p = area * thickness / N (3d: volume / N), alpha = sum over all bonds of l0^2 / (N V_p)
(each bond once, every particle of the periodic tile counted: it has no surface), and the
elastic constants C11, C12, C66 (3d: C11, C12, C44) that the springs give (E = 1 in lj
units, the nu asked for) under an affine strain of 1e-6 and after the particles relax by fix
dlsm/damp; E and nu follow from them (plane stress: E = (C11^2 - C12^2) / C11, nu = C12 /
C11; plane strain and 3d as the formulas of the isotropic continuum). A random packing
relaxes non-affinely and is softer than its alpha predicts: alpha_relaxed = alpha *
E_relaxed / E is the alpha that restores E after relaxing. Prints the numbers and the
pair_style line; --json for a machine-readable copy.

strength: the peak stress of the periodic tile under a slowly growing uniaxial strain along
--axis (fix deform at STRENGTH_RATE per unit time, the other side fixed, fix dlsm/damp), with
E = 1, the nu asked, alpha_relaxed and a critical bond strain Un / d = STRENGTH_EPS (the tile's
d: its shortest pair), in units of E: the tensile strength it gives relative to the lattice's
E Un / d (tools/README.md has the numbers for a few tiles).

As a module: tile_script(...), make_tile(...), read_positions(path, dim), bond_vectors(xy,
box, rbond), alpha(xy, box, rbond, thickness), elastic(...), strength(...), prepared(...) (a
tile made and measured once, for an example's runner).
"""
import argparse
import json
import math
import re
import subprocess
import tempfile
from pathlib import Path

from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("numpy", "scipy")

import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
STRAIN = 1.0e-6          # affine strain of the patch tests (small: springs stay linear, 1e-6)
RELAX_STEPS = 20000      # damped steps of the relaxed patch test (the stress then changes by
                         # less than 1e-4 per 5000 steps on a 30 d tile)
DAMP = 0.7               # fix dlsm/damp coefficient of the relaxation
DT_FRACTION = 0.3        # time step as a fraction of the pair style's measured critical step
SKIN = 0.2               # neighbor skin / rbond (LAMMPS's default skin is in absolute units)
# particles per d^dim of the densest lattice of spacing d (triangular, fcc), and the tiles'
# default fraction of it
DENSEST = {2: 2.0 / math.sqrt(3.0), 3: math.sqrt(2.0)}
FRACTION = {2: 0.85, 3: 0.8}


def tile_script(size, fraction, seed, d, out, units="lj", dim=2):
    n = round(fraction * DENSEST[dim] * size ** dim)
    L = size * d
    zrange = f"0 {L!r}" if dim == 3 else "-0.5 0.5"
    return f"""units {units}
dimension {dim}
boundary p p p
atom_modify map array
region box prism 0 {L!r} 0 {L!r} {zrange} 0 0 0
create_box 1 box
create_atoms 1 random {n} {seed} NULL overlap {0.6 * d!r} maxtry 200
mass 1 1.0
neighbor {0.3 * d!r} bin
pair_style soft {d!r}
pair_coeff * * 20.0
min_modify dmax {0.1 * d!r}
minimize 0 1e-10 20000 200000
write_data {out} nocoeff
"""


def make_tile(lmp, out, size=30.0, fraction=None, seed=1, d=1.0, units="lj", dim=2):
    """Write the tile to OUT (a path) with LAMMPS LMP; its positions and box. fraction: of the
    densest lattice's particles (None: FRACTION[dim])."""
    if dim not in DENSEST:
        raise SystemExit(f"dlsm_packing: --dim must be 2 or 3, not {dim}")
    fraction = FRACTION[dim] if fraction is None else fraction
    if not 0.0 < fraction <= 1.0:
        raise SystemExit("dlsm_packing: --fraction must be in (0, 1]")
    out = Path(out).resolve()
    with tempfile.TemporaryDirectory(prefix="dlsm_packing_") as work:
        run_lammps(Path(lmp), tile_script(size, fraction, seed, d, out, units, dim), Path(work))
    return read_positions(out, dim)


def run_lammps(lmp, script, workdir):
    (workdir / "in.packing").write_text(script)
    p = subprocess.run([str(lmp), "-in", "in.packing", "-log", "log.lammps", "-nocite"],
                       cwd=workdir, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"dlsm_packing: LAMMPS failed:\n{(p.stdout + p.stderr)[-2000:]}")
    return p.stdout


def read_positions(path, dim=2):
    """The positions (N x dim) of the atoms of a data file written by write_data, wrapped into
    the box, and the box's edges (lx, ly[, lz]). dim 2 refuses a file whose atoms do not all
    share one z (a 3d packing), dim 3 one whose atoms do (a 2d packing)."""
    text = Path(path).read_text()
    n = int(re.search(r"^(\d+) atoms", text, re.M).group(1))
    lo_hi = {ax: [float(v) for v in re.search(rf"^(\S+) (\S+) {ax}lo {ax}hi", text, re.M).groups()]
             for ax in "xyz"}
    rows = [row for row in text.split("Atoms")[1].split("Velocities")[0].splitlines()[1:]
            if row.strip()]
    if len(rows) != n:
        raise SystemExit(f"dlsm_packing: {path} lists {len(rows)} atoms, its header {n}")
    xyz = np.array([[float(v) for v in row.split()[2:5]] for row in rows])
    if dim == 2 and np.ptp(xyz[:, 2]) > 0:
        raise SystemExit(f"dlsm_packing: {path} has atoms at different z: a 3d packing? "
                         "(give --dim 3)")
    if dim == 3 and np.ptp(xyz[:, 2]) == 0:
        raise SystemExit(f"dlsm_packing: {path} has all its atoms at one z: a 2d packing? "
                         "(--dim 2)")
    lo = np.array([lo_hi[ax][0] for ax in "xyz"[:dim]])
    box = np.array([lo_hi[ax][1] - lo_hi[ax][0] for ax in "xyz"[:dim]])
    return (xyz[:, :dim] - lo) % box, box


def bond_vectors(xy, box, rbond):
    """The vectors of the periodic packing's pairs closer than rbond (each once, nearest image)."""
    from scipy.spatial import cKDTree
    pairs = cKDTree(xy, boxsize=box).query_pairs(rbond, output_type="ndarray")
    dv = xy[pairs[:, 0]] - xy[pairs[:, 1]]
    return dv - box * np.round(dv / box)


def pair_distances(xy, box, rbond):
    return np.linalg.norm(bond_vectors(xy, box, rbond), axis=1)


def alpha(xy, box, rbond, thickness=1.0):
    """alpha (1/distance, the thickness included in 2d), V_p and bonds per particle (each bond
    at both ends) of the periodic packing (2d or 3d: the columns of xy)."""
    dv = bond_vectors(xy, box, rbond)
    vp = float(np.prod(box)) * (thickness if len(box) == 2 else 1.0) / len(xy)
    return float((dv ** 2).sum() / (len(xy) * vp)), vp, 2 * len(dv) / len(xy)


def patch_script(data, style, rbond, nu, deform, relax, steps, dim=2):
    body = f"""units lj
dimension {dim}
boundary p p p
atom_modify map array
read_data {data}
mass 1 1.0
neighbor {SKIN * rbond!r} bin
{style}
pair_coeff * * 1.0 {nu!r} none
run 0
{deform}
run 0
print "AFFINE $(-pxx:%.12e) $(-pyy:%.12e) $(-pxy:%.12e)"
"""
    if relax:
        body += f"""fix nve all nve
fix damp all dlsm/damp {DAMP}
run {steps}
print "RELAXED $(-pxx:%.12e) $(-pyy:%.12e) $(-pxy:%.12e)"
"""
    return body


def critical_dt(output):
    m = re.search(r"pair dlsm: critical time step (\S+)", output)
    return float(m.group(1))


def constants(C11, C12, C66, plane):
    """E, nu (and the isotropy check C66 / ((C11 - C12) / 2)) from in-plane constants, or with
    plane "3d" from C11, C12 and C44 (passed as C66)."""
    if plane == "stress":
        E, nu = (C11 ** 2 - C12 ** 2) / C11, C12 / C11
    else:      # plane strain and 3d: C11 = lambda + 2 mu, C12 = lambda
        lam, mu = C12, (C11 - C12) / 2
        nu = lam / (2 * (lam + mu))
        E = mu * (3 * lam + 2 * mu) / (lam + mu)
    return E, nu, C66 / ((C11 - C12) / 2)


def patch_stresses(lmp, data, style, rbond, nu, box, relax, steps, dim, work):
    """The stresses over STRAIN (pxx, pyy, pxy negated) under exx and under exy, affine and
    relaxed, of the tile data with the pair style line style; LAMMPS runs in work."""
    deform = {"xx": f"change_box all x scale {1 + STRAIN!r} remap units box",
              "xy": f"change_box all xy final {box[1] * STRAIN!r} remap units box"}
    # the time step: a fraction of the critical one the pair style measures at set-up
    probe = run_lammps(lmp, patch_script(Path(data).resolve(), style, rbond, nu, "", False, 0,
                                         dim), work)
    dt = DT_FRACTION * critical_dt(probe)
    out = {}
    for mode, cmd in deform.items():
        text = run_lammps(lmp, patch_script(Path(data).resolve(), style + f"\ntimestep {dt!r}",
                                            rbond, nu, cmd, relax, steps, dim), work)
        out[mode] = {k: [float(v) / STRAIN for v in re.search(rf"^{k.upper()} (\S+) (\S+) (\S+)",
                                                                 text, re.M).groups()]
                     for k in (("affine", "relaxed") if relax else ("affine",))}
    return out


def elastic(lmp, data, rbond, nu, plane="stress", thickness=1.0, relax=True,
            steps=RELAX_STEPS, dim=2):
    """Affine (and relaxed) C11, C12, C66 (3d: C44), E, nu of the tile with the all-particle
    alpha (dim 3: plane and thickness do not apply)."""
    xy, box = read_positions(data, dim)
    if dim == 3:
        plane, thickness = "3d", 1.0
    a, vp, nb = alpha(xy, box, rbond, thickness)
    style = (f"pair_style dlsm {rbond!r} volume {vp!r} alpha {a!r}" if dim == 3 else
             f"pair_style dlsm {rbond!r} plane {plane} thickness {thickness!r} "
             f"volume {vp / thickness!r} alpha {a!r}")
    with tempfile.TemporaryDirectory(prefix="dlsm_packing_") as work:
        out = patch_stresses(lmp, data, style, rbond, nu, box, relax, steps, dim, Path(work))
    result = {"particles": len(xy), "box": box.tolist(), "dimension": dim, "rbond": rbond,
              "nu_asked": nu, "plane": plane, "thickness": thickness, "volume_per_particle": vp,
              "bonds_per_particle": nb, "alpha": a, "pair_style": style}
    for state in out["xx"]:
        C11, C12 = out["xx"][state][0] / thickness, out["xx"][state][1] / thickness
        C66 = out["xy"][state][2] / thickness
        E, nu_, iso = constants(C11, C12, C66, plane)
        shear = "C44" if dim == 3 else "C66"
        result[state] = {"C11": C11, "C12": C12, shear: C66, "E": E, "nu": nu_,
                         f"{shear}_over_isotropic": iso}
    if relax:
        result["alpha_relaxed"] = a * result["relaxed"]["E"]
    return result


STRENGTH_EPS = 1.0e-3     # critical bond strain Un / d of the strength run (E = 1)
STRENGTH_RATE = 1.0e-6    # its strain rate (1 / time unit): quasi-static for 60 d tiles
STRENGTH_STEPS = 60000    # its steps (of dt 0.05): a strain of 3 STRENGTH_EPS
STRENGTH_EVERY = 500      # steps between its stress samples


def strength(lmp, data, rbond, nu, ultimate="strain", axis="x", measured=None, dim=2):
    """Peak stress (units of E) and the strain at it, and the strain of the first break, of the
    tile under uniaxial strain along axis (lj units, E = 1, Un / d = STRENGTH_EPS). measured:
    elastic()'s result, made if not given (for alpha_relaxed and V_p)."""
    if axis not in "xyz"[:dim]:
        raise SystemExit(f"dlsm_packing: --axis {axis} is not an axis of a {dim}d tile")
    m = measured or elastic(lmp, data, rbond, nu, dim=dim)
    d = float(np.min(pair_distances(*read_positions(data, dim), rbond)))
    plane = "" if dim == 3 else " plane stress thickness 1.0"
    script = f"""units lj
dimension {dim}
boundary p p p
atom_modify map array
read_data {Path(data).resolve()}
mass * 1.0
pair_style dlsm {rbond!r}{plane} volume {m['volume_per_particle']!r} alpha {m['alpha_relaxed']!r} ultimate {ultimate}
pair_coeff * * 1.0 {nu!r} {STRENGTH_EPS * d!r}
timestep 0.05
fix nve all nve
fix damp all dlsm/damp {DAMP}
compute b all pair dlsm
variable s equal -p{axis}{axis}
variable l0 equal $(l{axis})
variable e equal (l{axis}-v_l0)/v_l0
run 0
fix def all deform 1 {axis} erate {STRENGTH_RATE!r} remap x
fix out all print {STRENGTH_EVERY} "$(v_e:%.8e) $(v_s:%.8e) $(c_b[2]:%.0f)" file curve.txt screen no
run {STRENGTH_STEPS}
"""
    with tempfile.TemporaryDirectory(prefix="dlsm_strength_") as work:
        run_lammps(lmp, script, Path(work))
        a = np.loadtxt(Path(work) / "curve.txt", skiprows=1)
    k = int(np.argmax(a[:, 1]))
    return {"peak": float(a[k, 1]), "strain_at_peak": float(a[k, 0]),
            "first_break_strain": float(a[np.argmax(a[:, 2] > 0), 0]), "axis": axis,
            "ultimate": ultimate, "critical_bond_strain": STRENGTH_EPS}


def prepared(lmp, folder, size, seed, d, rbond, nu, thickness, units="si", fraction=None, dim=2):
    """A tile made and measured once: FOLDER/tile.data and FOLDER/tile.json (the measure's
    numbers, plus "data": the tile's path), reused while they exist."""
    folder = Path(folder)
    data, js = folder / "tile.data", folder / "tile.json"
    folder.mkdir(parents=True, exist_ok=True)
    if not js.exists():
        make_tile(lmp, data, size, fraction, seed, d, units, dim)
        m = elastic(Path(lmp), data, rbond, nu, thickness=thickness, dim=dim)
        js.write_text(json.dumps(m, indent=1))
    return {**json.loads(js.read_text()), "data": str(data.resolve())}


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("tile", help="make a periodic relaxed random packing")
    t.add_argument("out", type=Path)
    t.add_argument("--size", type=float, default=30.0, help="side in units of d")
    t.add_argument("--fraction", type=float, default=None,
                   help="particles per area (volume) over the triangular (fcc) lattice's; "
                        "default 0.85 (2d), 0.8 (3d)")
    t.add_argument("--seed", type=int, default=1)
    t.add_argument("--d", type=float, default=1.0, help="spacing (distance units)")
    t.add_argument("--units", default="lj", help="LAMMPS units the data file is for")
    m = sub.add_parser("measure", help="alpha, V_p and elastic constants of a tile")
    m.add_argument("data", type=Path)
    m.add_argument("--rbond", type=float, required=True)
    m.add_argument("--nu", type=float, required=True)
    m.add_argument("--plane", choices=("stress", "strain"), default=None,
                   help="2d: plane stress (the default) or strain")
    m.add_argument("--thickness", type=float, default=None, help="2d: thickness (default 1)")
    m.add_argument("--no-relax", action="store_true", help="the affine constants only")
    m.add_argument("--json", type=Path)
    s = sub.add_parser("strength", help="peak stress of a tile under uniaxial strain")
    s.add_argument("data", type=Path)
    s.add_argument("--rbond", type=float, required=True)
    s.add_argument("--nu", type=float, required=True)
    s.add_argument("--ultimate", choices=("deformation", "strain"), default="strain")
    s.add_argument("--axis", choices=("x", "y", "z"), default="x")
    for p in (t, m, s):
        p.add_argument("--dim", type=int, choices=(2, 3), default=2, help="2d or 3d tile")
        p.add_argument("--lmp", type=Path, default=HERE / "../build/lmp")
    args = ap.parse_args()
    if args.cmd == "tile":
        xy, box = make_tile(args.lmp.resolve(), args.out, args.size, args.fraction, args.seed,
                            args.d, args.units, args.dim)
        print(f"{args.out.resolve()}: {len(xy)} particles in {' x '.join(f'{v:g}' for v in box)}")
        return
    if args.cmd == "strength":
        r = strength(args.lmp.resolve(), args.data, args.rbond, args.nu, args.ultimate, args.axis,
                     dim=args.dim)
        print(f"peak stress {r['peak']:.4g} E at strain {r['strain_at_peak']:.4g} (first break at "
              f"{r['first_break_strain']:.4g}; critical bond strain {STRENGTH_EPS:g}, ultimate "
              f"{args.ultimate}, along {args.axis})")
        return
    if args.dim == 3 and (args.plane or args.thickness is not None):
        raise SystemExit("dlsm_packing: --plane and --thickness are for 2d tiles (--dim 2)")
    r = elastic(args.lmp.resolve(), args.data, args.rbond, args.nu, args.plane or "stress",
                1.0 if args.thickness is None else args.thickness, relax=not args.no_relax,
                dim=args.dim)
    print(f"{r['particles']} particles, {r['bonds_per_particle']:.2f} bonds per particle, "
          f"V_p {r['volume_per_particle']:.6g}, alpha {r['alpha']:.6g}")
    shear = "C44" if args.dim == 3 else "C66"
    for state in ("affine", "relaxed"):
        if state in r:
            s = r[state]
            print(f"{state:8s} C11 {s['C11']:.5g} C12 {s['C12']:.5g} {shear} {s[shear]:.5g}: "
                  f"E {s['E']:.4f} (asked 1), nu {s['nu']:.4f} (asked {args.nu:g}), "
                  f"{shear} / isotropic {s[shear + '_over_isotropic']:.4f}")
    if "alpha_relaxed" in r:
        print(f"alpha that restores E after relaxing: {r['alpha_relaxed']:.6g}")
    print(r["pair_style"])
    if args.json:
        args.json.write_text(json.dumps(r, indent=1))


if __name__ == "__main__":
    main()
