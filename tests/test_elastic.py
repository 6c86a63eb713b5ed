"""Elasticity of pair_style dlsm against the continuum.

Affine patch tests: a homogeneous strain of a fully periodic lattice must give the continuum
stress, read through LAMMPS's thermo pressure tensor (stress = -pressure). The strain is 1e-7,
so the geometric non-linearity of the springs (relative size ~ strain) and round-off stay below
1e-6 relative, the tolerance asserted.
"""
import math

import pytest

from lmp import run_ok

STRAIN = 1.0e-7
NUS = [0.0, 0.19, 0.25, 0.3]
E = 2.5


def lame(E, nu, plane_stress=False):
    mu = E / (2 * (1 + nu))
    lam = E * nu / (1 - nu * nu) if plane_stress else E * nu / ((1 + nu) * (1 - 2 * nu))
    return lam, mu


def thermo_block():
    return """
thermo_style custom step pxx pyy pzz pxy pxz pyz pe
thermo_modify format float %.16g
variable pxx equal pxx
variable pyy equal pyy
variable pzz equal pzz
variable pxy equal pxy
variable pxz equal pxz
variable pyz equal pyz
"""


def results_block(keys=("pxx", "pyy", "pzz", "pxy", "pxz", "pyz")):
    return "\n".join(f'print "RESULT {k} $(v_{k}:%.16e)"' for k in keys) + "\n"


def sc_script(nu, deform, shear=True):
    return f"""
units lj
atom_modify map array
boundary p p p
lattice sc 1.0
region box prism 0 5 0 5 0 5 0 0 0
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5 shear {"yes" if shear else "no"}
pair_coeff * * {E} {nu} none
timestep 0.01
{thermo_block()}
run 0
{deform}
run 0
{results_block()}
"""


# (change_box command, strain tensor (xx, yy, zz, xy, xz, yz)) in 3D
DEFORMS_3D = {
    "xx": (f"change_box all x scale {1 + STRAIN} remap units box", (STRAIN, 0, 0, 0, 0, 0)),
    "zz": (f"change_box all z scale {1 + STRAIN} remap units box", (0, 0, STRAIN, 0, 0, 0)),
    "xy": (f"change_box all xy final {5 * STRAIN} remap units box", (0, 0, 0, STRAIN / 2, 0, 0)),
    "yz": (f"change_box all yz final {5 * STRAIN} remap units box", (0, 0, 0, 0, 0, STRAIN / 2)),
}


def continuum_stress(lam, mu, e):
    tr = e[0] + e[1] + e[2]
    return [lam * tr + 2 * mu * e[0], lam * tr + 2 * mu * e[1], lam * tr + 2 * mu * e[2],
            2 * mu * e[3], 2 * mu * e[4], 2 * mu * e[5]]


def check_stress(r, want, scale, tol=1e-6):
    keys = ["pxx", "pyy", "pzz", "pxy", "pxz", "pyz"]
    ref = max(abs(w) for w in want)
    for k, w in zip(keys, want):
        got = -r[k] / scale
        assert abs(got - w) <= tol * ref, f"{k}: stress {got:.10e}, continuum {w:.10e}"


@pytest.mark.parametrize("nu", NUS)
@pytest.mark.parametrize("mode", sorted(DEFORMS_3D))
def test_patch_sc18(nu, mode):
    cmd, e = DEFORMS_3D[mode]
    r = run_ok(sc_script(nu, cmd))
    lam, mu = lame(E, nu)
    check_stress(r, continuum_stress(lam, mu, e), 1.0)


def hex_script(nu, plane, thickness, deform):
    return f"""
units lj
dimension 2
atom_modify map array
boundary p p p
lattice hex 1.0
region box prism 0 6 0 4 -0.5 0.5 0 0 0
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.1 plane {plane} thickness {thickness}
pair_coeff * * {E} {nu} none
timestep 0.01
{thermo_block()}
run 0
{deform}
run 0
{results_block()}
"""


DEFORMS_2D = {
    "xx": (f"change_box all x scale {1 + STRAIN} remap units box", (STRAIN, 0, 0, 0, 0, 0)),
    "yy": (f"change_box all y scale {1 + STRAIN} remap units box", (0, STRAIN, 0, 0, 0, 0)),
    "xy": (f"change_box all xy final {{ly}} remap units box", (0, 0, 0, STRAIN / 2, 0, 0)),
}


@pytest.mark.parametrize("nu", NUS)
@pytest.mark.parametrize("plane", ["stress", "strain"])
@pytest.mark.parametrize("mode", sorted(DEFORMS_2D))
def test_patch_hex(nu, plane, mode):
    cmd, e = DEFORMS_2D[mode]
    # hex lattice 1.0 in lj units has density 1: spacing a with sqrt(3)/2 a^2 = 1
    a = math.sqrt(2 / math.sqrt(3))
    ly = 4 * math.sqrt(3) * a
    cmd = cmd.replace("{ly}", repr(ly * STRAIN))
    t = 0.4
    r = run_ok(hex_script(nu, plane, t, cmd))
    lam, mu = lame(E, nu, plane_stress=(plane == "stress"))
    want = continuum_stress(lam, mu, e)
    # in-plane components only; LAMMPS's 2D pressure is force per length = stress * thickness
    want[2] = want[4] = want[5] = 0.0
    keys = ["pxx", "pyy", "pxy"]
    ref = max(abs(w) for w in want)
    for k, w in zip(keys, [want[0], want[1], want[3]]):
        got = -r[k] / t
        assert abs(got - w) <= 1e-6 * ref, f"{k}: stress {got:.10e}, continuum {w:.10e}"
