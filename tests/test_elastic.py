"""Elasticity of pair_style dlsm against the continuum.

Affine patch tests: a homogeneous strain of a fully periodic lattice must give the continuum
stress, read through LAMMPS's thermo pressure tensor (stress = -pressure). The strain is 1e-7,
so the geometric non-linearity of the springs (relative size ~ strain) and round-off stay below
1e-6 relative, the tolerance asserted.
"""
import math

import pytest

from lmp import lame, run_ok

STRAIN = 1.0e-7
NUS = [0.0, 0.19, 0.25, 0.3]
E = 2.5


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


def patch_script(header, pair_style, nu, deform):
    """A periodic lattice: make the bonds, apply an affine deformation, report the pressure."""
    return f"""
units lj
atom_modify map array
boundary p p p
{header}
create_box 1 box
create_atoms 1 box
mass 1 1.0
{pair_style}
pair_coeff * * {E} {nu} none
timestep 0.01
{thermo_block()}
run 0
{deform}
run 0
{results_block()}
"""


def sc_script(nu, deform):
    return patch_script("lattice sc 1.0\nregion box prism 0 5 0 5 0 5 0 0 0", "pair_style dlsm 1.5",
                        nu, deform)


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
    return patch_script("dimension 2\nlattice hex 1.0\nregion box prism 0 6 0 4 -0.5 0.5 0 0 0",
                        f"pair_style dlsm 1.1 plane {plane} thickness {thickness}", nu, deform)


DEFORMS_2D = {
    "xx": (f"change_box all x scale {1 + STRAIN} remap units box", (STRAIN, 0, 0, 0, 0, 0)),
    "yy": (f"change_box all y scale {1 + STRAIN} remap units box", (0, STRAIN, 0, 0, 0, 0)),
    "xy": ("change_box all xy final {ly} remap units box", (0, 0, 0, STRAIN / 2, 0, 0)),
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


def test_peratom_energy_and_stress_sum_to_global():
    # compute pe/atom and stress/atom use the same per-bond tallies as thermo: their sums
    # equal the total energy and -pressure * volume to round-off (1e-10 relative)
    r = run_ok(f"""
units lj
atom_modify map array
boundary p p p
lattice sc 1.0
region box prism 0 5 0 5 0 5 0 0 0
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * {E} 0.3 none
timestep 0.01
thermo_modify norm no
run 0
displace_atoms all random 0.01 0.01 0.01 1234 units box
change_box all xy final 0.001 x scale 1.0002 remap units box
compute pa all pe/atom
compute sa all stress/atom NULL virial
compute ps all reduce sum c_pa c_sa[1] c_sa[2] c_sa[3] c_sa[4] c_sa[5] c_sa[6]
{thermo_block()}
thermo_style custom step pe pxx pyy pzz pxy pxz pyz c_ps[*]
thermo_modify norm no
run 0
print "RESULT pe $(pe:%.16e)"
print "RESULT pe_atoms $(c_ps[1]:%.16e)"
print "RESULT vol $(vol:%.16e)"
{results_block()}
""" + "\n".join(f'print "RESULT s{k} $(c_ps[{k + 1}]:%.16e)"' for k in range(1, 7)) + "\n")
    assert r["pe"] > 0
    assert abs(r["pe_atoms"] - r["pe"]) < 1e-10 * r["pe"]
    keys = ["pxx", "pyy", "pzz", "pxy", "pxz", "pyz"]
    scale = max(abs(r[k]) for k in keys) * r["vol"]
    for k, name in enumerate(keys, start=1):
        assert abs(r[f"s{k}"] + r[name] * r["vol"]) < 1e-10 * scale, name


@pytest.mark.parametrize("np_, threads", [(1, False), (2, False), (1, True)])
def test_total_energy_alone_is_the_per_bond_tallies_sum(np_, threads):
    """A step that needs only the total energy (thermo pe, no pressure, no per-atom output:
    compute pair and the minimisers ask for such steps) sums the bonds' energies inside the
    force pass; a step with per-atom energies tallies them bond by bond (ev_tally_xyz). The
    two agree to round-off (the order of a sum: 1e-12 relative) on one rank, on two (a bond to
    a ghost counts half on each rank) and with threads, in a sheared, compressed block with
    shear springs and a cut (64 broken pairs, which keep their compression-only contacts)."""
    threaded = "package omp 2\nsuffix omp\n" if threads else ""
    r = run_ok(threaded + f"""
units lj
atom_modify map array
boundary p p p
lattice sc 1.0
region box prism 0 8 0 6 0 4 0 0 0
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * {E} 0.2 none
timestep 0.01
run 0 post no
dlsm_crack segment 3.5 -1 3.5 2.5
displace_atoms all random 0.02 0.02 0.02 4321 units box
change_box all xy final 0.05 y scale 0.997 remap units box
thermo_style custom step pe
thermo_modify norm no
run 0 post no
variable alone equal $(pe:%.17g)
compute pa all pe/atom
compute ps all reduce sum c_pa
thermo_style custom step pe c_ps
thermo_modify norm no
run 0 post no
print "RESULT alone ${{alone}}"
print "RESULT tallied $(pe:%.17g)"
print "RESULT atoms $(c_ps:%.17g)"
""", np=np_)
    assert r["alone"] != 0.0
    assert abs(r["alone"] - r["tallied"]) < 1e-12 * abs(r["tallied"]), (r["alone"], r["tallied"])
    assert abs(r["atoms"] - r["tallied"]) < 1e-10 * abs(r["tallied"])


def test_atoms_created_later_have_no_bonds():
    # create_atoms after the bonds exist: the bond count is unchanged, and the new atom feels
    # no force from the lattice (it is not bonded, and pair dlsm has no other interaction)
    r = run_ok(f"""
units lj
atom_modify map array
boundary f f f
lattice sc 1.0
region box block 0 6 0 6 0 6
create_box 1 box
region body block 0 3.5 0 3.5 0 3.5
create_atoms 1 region body
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * {E} 0.2 none
compute b all pair dlsm
thermo_modify norm no
thermo_style custom step pe c_b[1] c_b[2]
timestep 0.01
run 0
print "RESULT before $(c_b[1]:%.1f)"
create_atoms 1 single 4.2 1.0 1.0 units box
variable fnew equal sqrt(fx[65]^2+fy[65]^2+fz[65]^2)
run 0
print "RESULT after $(c_b[1]:%.1f)"
print "RESULT natoms $(atoms)"
print "RESULT fnew $(v_fnew:%.16e)"
""")
    assert r["natoms"] == 65
    n = 4    # a cube of n^3 particles: 3 n^2 (n-1) axial and 6 n (n-1)^2 diagonal bonds
    assert r["after"] == r["before"] == 3 * n * n * (n - 1) + 6 * n * (n - 1) ** 2
    assert r["fnew"] == 0.0
