"""DLSM from Python: LAMMPS's Python module drives a run and reads the package's per-atom
strain and damage as numpy arrays.

    PYTHONPATH=../../build/python python3 bar.py            # bar.png and a summary

A bar of Johnstone (potentials/rock.dlsm) on the 3D sc lattice with a notch in the middle of
one face is first stretched homogeneously (an affine field: every particle's least-squares
strain is the imposed one exactly), then pulled apart at its ends until the crack has run
from the notch through the bar; the script prints the strain field's error and the damage
across the bar, and draws the particles of the middle layer coloured by damage.

LAMMPS here is build/python/lammps/liblammps.so (cmake/setup.sh: the LAMMPS of lmp_plain as a
shared library, without the DLSM styles), and the package comes in as its plugin.
"""
import argparse
import sys
from pathlib import Path

try:
    import numpy as np
except ImportError as missing:
    sys.exit(f"bar.py needs numpy ({missing}): install python3-numpy (Debian)")
try:
    from lammps import LMP_STYLE_ATOM, LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY, LMP_TYPE_VECTOR, lammps
except ImportError as missing:
    sys.exit(f"bar.py needs LAMMPS's Python module ({missing}): run it with "
             "PYTHONPATH=../../build/python (cmake/setup.sh makes it)")

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
D = 0.002                 # particle size = lattice spacing (m)
SIZE = (30, 10, 3)        # bar length, height and thickness in particles
NOTCH = 3                 # notch depth in particles, from the bottom face at mid-length
SPEED = 0.05              # speed of each end slab (m/s), pulled apart along x
STEPS = 6000              # steps of the pull, at 0.3 of the critical time step

SETUP = """
units si
atom_modify map array
boundary s s p
lattice sc {d}
region box block 0 {nx} 0 {ny} 0 {nz}
create_box 1 box
create_atoms 1 box
pair_style dlsm {rbond}
pair_coeff * * {pot} johnstone
compute eps all dlsm/strain/atom
compute dmg all dlsm/damage/atom
compute bonds all pair dlsm
thermo_style custom step pe c_bonds[1] c_bonds[2] c_bonds[5]
timestep 1.0e-9
run 0
"""


def open_lammps(plugin=ROOT / "build" / "dlsmplugin.so"):
    """A LAMMPS instance with the DLSM plugin loaded (output to the log file only)."""
    lmp = lammps(cmdargs=["-log", "log.lammps", "-screen", "none", "-nocite"])
    lmp.command(f"plugin load {plugin}")
    return lmp


def build(lmp):
    """The bar, its bonds and the notch (the bonds crossing the notch's plane cut)."""
    nx, ny, nz = SIZE
    lmp.commands_string(SETUP.format(d=D, nx=nx, ny=ny, nz=nz, rbond=1.5 * D,
                                     pot=ROOT / "potentials" / "rock.dlsm"))
    lmp.command(f"dlsm_crack rect {notch_x()} {-D} {-D}  0 {(NOTCH - 0.5) * D + D} 0  0 0 "
                f"{(nz + 2) * D}")


def notch_x():
    """x of the notch's plane (m): between the middle two columns of particles."""
    return 0.5 * (SIZE[0] - 1) * D


def atoms(lmp):
    """IDs and positions of the owned atoms, as numpy arrays (copies)."""
    n = lmp.extract_setting("nlocal")
    return (lmp.numpy.extract_atom("id")[:n].copy(), lmp.numpy.extract_atom("x")[:n].copy())


def strains(lmp):
    """Per-atom strain (xx yy zz xy xz yz) of compute dlsm/strain/atom, shape (nlocal, 6)."""
    n = lmp.extract_setting("nlocal")
    return lmp.numpy.extract_compute("eps", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)[:n].copy()


def damage(lmp):
    """Per-atom fraction of broken bonds of compute dlsm/damage/atom, shape (nlocal,)."""
    n = lmp.extract_setting("nlocal")
    return lmp.numpy.extract_compute("dmg", LMP_STYLE_ATOM, LMP_TYPE_VECTOR)[:n].copy()


def almansi_xx(exx):
    """The Euler-Almansi strain (xx yy zz xy xz yz) of a stretch by 1 + exx along x, the
    measure compute dlsm/strain/atom reports: (I - F^-T F^-1) / 2 with F = diag(1 + exx, 1, 1)."""
    return np.array([0.5 * (1.0 - (1.0 + exx) ** -2), 0, 0, 0, 0, 0])


def broken(lmp):
    """Bonds broken (compute pair dlsm's second value, as of the last thermo output)."""
    return lmp.numpy.extract_compute("bonds", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)[1]


def stretch(lmp, exx):
    """Displace every particle by exx * x (a homogeneous strain) and evaluate the forces."""
    lmp.command(f"variable ux atom {exx}*x")
    lmp.command("displace_atoms all move v_ux 0 0 units box")
    lmp.command("run 0")


def pull(lmp):
    """Move the two end slabs apart at SPEED each, the rest free (damped), for STEPS steps."""
    nx = SIZE[0]
    lmp.commands_string(f"""
region left block INF 1.5 INF INF INF INF units lattice
region right block {nx - 1.5} INF INF INF INF INF units lattice
group left region left
group right region right
group middle subtract all left right
timestep $(0.3*c_bonds[5])
fix ends_l left move linear {-SPEED} NULL NULL units box
fix ends_r right move linear {SPEED} NULL NULL units box
fix nve middle nve
fix damp middle dlsm/damp 0.1
run {STEPS}
""")


def picture(ids, x, dmg, path):
    """The particles of the middle layer coloured by damage."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    layer = np.abs(x[:, 2] - np.median(x[:, 2])) < 0.25 * D
    fig, ax = plt.subplots(figsize=(7, 2.8))
    sc = ax.scatter(x[layer, 0] * 1e3, x[layer, 1] * 1e3, c=dmg[layer], s=28, cmap="inferno_r",
                    vmin=0, vmax=0.5, marker="s")
    fig.colorbar(sc, ax=ax, label="damage (fraction of bonds broken)")
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title("notched bar pulled apart, driven from Python (middle layer)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--plugin", default=str(ROOT / "build" / "dlsmplugin.so"))
    parser.add_argument("--png", default="bar.png")
    args = parser.parse_args()
    lmp = open_lammps(args.plugin)
    build(lmp)
    exx = 1.0e-4
    stretch(lmp, exx)
    eps = strains(lmp)
    print(f"Affine stretch by 1 + {exx:g}: largest difference of the particles' strains from "
          f"its Euler-Almansi strain {np.abs(eps - almansi_xx(exx)).max():.3g}")
    stretch(lmp, -exx / (1 + exx))    # back to the reference positions
    pull(lmp)
    ids, x = atoms(lmp)
    dmg = damage(lmp)
    mid = np.abs(x[:, 0] - notch_x()) < 1.5 * D
    print(f"After the pull: {np.count_nonzero(dmg > 0)} of {len(dmg)} particles damaged, mean "
          f"damage {dmg[mid].mean():.3f} within 1.5 d of the notch plane, "
          f"{broken(lmp):.0f} bonds broken")
    picture(ids, x, dmg, args.png)
    lmp.close()


if __name__ == "__main__":
    main()
