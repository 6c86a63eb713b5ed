"""Quantities the rest of the suite did not pin down: mutation testing (tests/mutate.py) found
plausible bugs that passed it, each of which one test here catches: the shear failure criterion,
the damage of a particle, the tensor (not engineering) shear strain, the damping force of
Eq. 12, the Weibull seed, lattice-unit cracks, and broken bonds whose partner is on no rank."""

import numpy as np
import pytest

from lmp import run_ok

N = 6    # particles per edge of the blocks below

BLOCK = f"""
units lj
atom_modify map array
boundary s s s
lattice sc 1.0
region box block 0 {N - 1} 0 {N - 1} 0 {N - 1}
create_box 1 box
create_atoms 1 box
mass 1 1.0
"""
# after the pair style: its bond counts
OUT = """compute b all pair dlsm
thermo_style custom step c_b[1] c_b[2]
thermo_modify norm no
timestep 0.01
"""


def simple_shear(gamma):
    """displace_atoms of the affine simple shear u_x = gamma y."""
    return f"displace_atoms all ramp x 0.0 {gamma * (N - 1)} y 0.0 {N - 1} units box\n"


@pytest.mark.parametrize("factor, expected", [(0.98, 0), (1.02, None)])
def test_shear_failure_at_its_analytic_onset(factor, expected):
    # under simple shear gamma every particle's strain fit is exact (affine field): eps_xy =
    # gamma / 2, so the shear deformation of a bond of length l0 along n is
    # l0 |eps n - (n . eps n) n|: d gamma / 2 for the bonds along x, y, (1,0,+-1) and
    # (0,1,+-1), 0 for the others. With Us = 1e-4 they fail at gamma = 2 Us / d = 2e-4:
    # none just below, exactly those just above (the finite-strain terms are O(gamma^2))
    us = 1.0e-4
    gamma = factor * 2 * us
    r = run_ok(BLOCK + "pair_style dlsm 1.5 failure normal/shear\n"
               f"pair_coeff * * 2.5 0.19 none {us}\n" + OUT + "run 0\n" + simple_shear(gamma)
               + 'run 0\nprint "RESULT broken $(c_b[2])"\n')
    along = 2 * (N - 1) * N * N + 4 * (N - 1) ** 2 * N    # x, y bonds; xz, yz diagonals
    assert r["broken"] == (along if expected is None else expected)


def test_strain_compute_gives_tensor_components():
    # simple shear gamma: F = I + gamma e_x e_y; the Euler-Almansi strain
    # e = (I - F^-T F^-1) / 2 has e_xy = gamma / 2, e_yy = -gamma^2 / 2, the rest 0
    gamma = 0.01
    r = run_ok(BLOCK + "pair_style dlsm 1.5\npair_coeff * * 2.5 0.19 none\n" + OUT + "run 0\n"
               + simple_shear(gamma) + """compute e all dlsm/strain
run 0
write_dump all custom strain.dump id c_e[1] c_e[2] c_e[3] c_e[4] c_e[5] c_e[6] modify format float %.16e
""")
    e = np.loadtxt(r.workdir / "strain.dump", skiprows=9)[:, 1:]
    expected = np.array([0, -gamma ** 2 / 2, 0, gamma / 2, 0, 0])
    assert np.max(np.abs(e - expected)) < 1e-12


def test_damage_against_a_hand_count():
    # a crack plane at x = 1.5 cuts every bond between the planes x = 1 and x = 2; the damage
    # of each particle is its cut bonds over its bonds, counted here from the lattice
    r = run_ok(BLOCK + "pair_style dlsm 1.5\npair_coeff * * 2.5 0.19 none\n" + OUT + "run 0\n"
               "dlsm_crack rect 1.5 -1 -1 0 9 0 0 0 9\ncompute d all dlsm/damage\nrun 0\n"
               "write_dump all custom damage.dump id x y z c_d modify sort id format float %.16e\n")
    rows = np.loadtxt(r.workdir / "damage.dump", skiprows=9)
    pts = np.round(rows[:, 1:4]).astype(int)
    have = {tuple(p) for p in pts}
    offsets = [np.array(o) - 1 for o in np.ndindex(3, 3, 3) if 1 <= np.abs(np.array(o) - 1).sum() <= 2]
    for p, damage in zip(pts, rows[:, 4]):
        bonds = [p + o for o in offsets if tuple(p + o) in have]
        cut = [q for q in bonds if (p[0] - 1.5) * (q[0] - 1.5) < 0]
        assert damage == pytest.approx(len(cut) / len(bonds), abs=1e-15)


@pytest.mark.parametrize("direction", [1, -1])
def test_damping_force_of_one_particle(direction):
    # one free particle moving at v0 = 1 along x under a constant force F0 = 0.5 along
    # direction x (fix addforce, defined before the damping): Eq. 12 damps the force component
    # by -chi |F0| sgn(v), so the particle's acceleration is (direction - chi) F0 / m while v > 0
    chi, f0, m, dt, steps = 0.3, 0.5, 2.0, 0.01, 50
    r = run_ok(f"""
units lj
atom_modify map array
region box block -10 10 -10 10 -10 10
create_box 1 box
create_atoms 1 single 0 0 0
mass 1 {m}
velocity all set 1.0 0 0
fix 1 all nve
fix 2 all addforce {direction * f0} 0 0
fix 3 all dlsm/damp {chi}
timestep {dt}
run {steps}
print "RESULT vx $(vx[1]:%.16e)"
""")
    assert r["vx"] == pytest.approx(1.0 + steps * dt * (direction - chi) * f0 / m, rel=1e-12)


WEIBULL = """
units lj
atom_modify map array
boundary p p p
lattice sc 1.0
region box block 0 6 0 6 0 6
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5 weibull 4 {seed}
pair_coeff * * 2.5 0.19 0.01
compute d all dlsm/damage
timestep 0.01
run 0
change_box all x scale 1.012 y scale 1.012 z scale 1.012 remap
run 0
write_dump all custom damage.dump id c_d modify sort id format float %.16e
"""


def test_weibull_seed_sets_the_strengths():
    # a uniform stretch breaks the weakest bonds: the same seed breaks the same ones, another
    # seed others (a seed that is ignored would give the same pattern)
    def damage(seed):
        r = run_ok(WEIBULL.format(seed=seed))
        return np.loadtxt(r.workdir / "damage.dump", skiprows=9)[:, 1]
    a, b, c = damage(11), damage(11), damage(12)
    assert 0 < a.mean() < 1
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


def test_lattice_unit_crack_on_a_scaled_lattice():
    # 1 mm lattice: a crack in lattice units at x = 1.5 is the box-unit crack at x = 1.5 mm and
    # cuts the 6*6 axial and 2*5*6 + 2*5*6 diagonal bonds between the planes x = 1 and 2
    base = BLOCK.replace("units lj", "units si").replace("lattice sc 1.0", "lattice sc 0.001") \
        .replace("mass 1 1.0", "mass 1 1.0e-6")
    pair = "pair_style dlsm 0.0015\npair_coeff * * 1.0e9 0.19 none\n" + \
        OUT.replace("timestep 0.01", "timestep 1.0e-8") + "run 0\n"
    cut = N * N + 4 * (N - 1) * N
    lat = run_ok(base + pair + "dlsm_crack rect 1.5 -1 -1 0 9 0 0 0 9 units lattice\nrun 0\n"
                 'print "RESULT broken $(c_b[2])"\n')
    box = run_ok(base + pair + "dlsm_crack rect 0.0015 -0.001 -0.001 0 0.009 0 0 0 0.009\nrun 0\n"
                 'print "RESULT broken $(c_b[2])"\n')
    assert lat["broken"] == box["broken"] == cut


def test_broken_bonds_to_partners_on_no_rank_still_count():
    # the explosion of tests/test_extreme.py on 2 ranks in a shrink-wrapped box: fragments fly
    # beyond the ghost cutoff of each other's ranks, so many broken bonds have no partner in
    # reach; all 1440 bonds still count, as broken
    from test_extreme import BLAST
    r = run_ok(BLAST.format(bnd="s s s", lost=""), np=2)
    assert r["intact"] == 0 and r["broken"] == 1440
