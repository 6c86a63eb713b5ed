"""Elastic compliance of the SCB lattice: the crack-mouth opening (CMOD) per unit pin load,
static (cg), as E t CMOD / P (dimensionless: a continuum specimen of this shape has one value
of it for each nu), for a particle size and a surface correction. Compare particle sizes to see
how far a resolution is from the converged specimen (README, "Elastic compliance").

    /usr/bin/python3 compliance.py [--d 0.002] [--surface none|mirror] [--exclude] [--lmp ...]

--exclude names the pin's top particles and the rollers as loaded faces (pair_style dlsm ...
surface/exclude; needs --surface mirror). The geometry is in.scb's; no breaking (Un none).
"""
import argparse
import subprocess
import tempfile
from pathlib import Path

import sys

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("numpy")

import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
R, T, A, E, NU = 0.0475, 0.020, 0.0164, 0.5e9, 0.25    # in.scb: radius, thickness, notch (m)
P = 100.0                                                # pin load (N): linear, any value

SCRIPT = """
units si
boundary s s s
atom_modify map array
lattice sc {d} origin 0.0 0.5 0.5
region box block {xlo} {xhi} {ylo} {yhi} {zlo} {zhi} units box
create_box 1 box
region disc cylinder z 0 0 {R} 0 {T} units box
region upper block INF INF 0 INF INF INF units box
region half intersect 2 disc upper
create_atoms 1 region half
region notch block {nlo} {nhi} INF {A} INF INF units box
delete_atoms region notch
mass 1 1.0
region pin cylinder z 0 {R} {rpin} INF INF units box
group pin region pin
region rollL cylinder z {sl} 0 {rroll} INF INF units box
region rollR cylinder z {sr} 0 {rroll} INF INF units box
region rollers union 2 rollL rollR
group rollers region rollers
# the pin's particles on the arc (one layer: those within a spacing of its top)
region ptop block INF INF {ptop} INF INF INF units box
group ptop region ptop
group pinface intersect pin ptop
group loaded union pinface rollers
region mouth block {mlo} {mhi} INF {d} INF INF units box
group mouth region mouth
pair_style dlsm {rbond} surface {surface}{exclude}
pair_coeff * * {E} {NU} none
fix f pin addforce 0.0 {fpin} 0.0
fix_modify f energy yes
fix roll rollers setforce NULL 0.0 NULL
run 0
write_dump mouth custom ref.dump id x y z modify sort id format float %.16g
min_style cg
min_modify line forcezero
minimize 0 1e-10 100000 100000
write_dump mouth custom def.dump id x y z modify sort id format float %.16g
print "fnorm $(fnorm) atoms $(atoms)"
"""


def compliance(lmp, d, surface, exclude, workdir):
    """E t CMOD / P of the lattice; CMOD from the mouth particles beside the notch."""
    script = SCRIPT.format(
        d=d, R=R, T=T, A=A, E=E, NU=NU, rbond=1.5 * d, surface=surface,
        exclude=" surface/exclude loaded" if exclude else "",
        xlo=-R - 2 * d, xhi=R + 2 * d, ylo=-2 * d, yhi=R + 2 * d, zlo=-d, zhi=T + d,
        nlo=-0.4 * d, nhi=0.4 * d, rpin=1.6 * d, sl=-0.5 * R, sr=0.5 * R, rroll=0.6 * d,
        ptop=R - d, mlo=-1.5 * d, mhi=1.5 * d, fpin="$(-%r/count(pin))" % P)
    (Path(workdir) / "in.compliance").write_text(script)
    subprocess.run([lmp, "-in", "in.compliance", "-log", "log.lammps", "-screen", "none"],
                   cwd=workdir, check=True)
    a, b = (np.loadtxt(Path(workdir) / name, skiprows=9) for name in ("ref.dump", "def.dump"))
    x, u = a[:, 1:4], b[:, 1:4] - a[:, 1:4]
    cmod = u[x[:, 0] > 0, 0].mean() - u[x[:, 0] < 0, 0].mean()
    return E * T * cmod / P


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--d", type=float, default=0.002)
    ap.add_argument("--surface", choices=("none", "mirror"), default="none")
    ap.add_argument("--exclude", action="store_true")
    ap.add_argument("--lmp", default=str(HERE / "../../build/lmp"))
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as work:
        c = compliance(args.lmp, args.d, args.surface, args.exclude, work)
    print(f"d {args.d} surface {args.surface}{' exclude' if args.exclude else ''}: "
          f"E t CMOD / P = {c:.5f}")


if __name__ == "__main__":
    main()
