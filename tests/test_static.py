"""Static elasticity of finite bodies: uniaxial tension of a free block, and dynamic relaxation
with fix dlsm/damp reaching the static solution."""

from lmp import run_ok

E, NU = 2.5, 0.19


def block_script(n, nz, solve):
    """A free block of (n+1) x (n+1) x (nz+1) particles; the bottom layer is held, the top
    layer is moved up by 0.01 and held; returns the end load and the mean strain of the
    central region (a quarter of the width from the sides, a third of the length from the ends)."""
    return f"""
units lj
atom_modify map array
boundary s s s
lattice sc 1.0
region box block 0 {n} 0 {n} 0 {nz}
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * {E} {NU} none
region bot block INF INF INF INF INF 0.5
region top block INF INF INF INF {nz - 0.5} INF
group bot region bot
group top region top
region mid block {n / 4} {3 * n / 4} {n / 4} {3 * n / 4} {nz / 3} {2 * nz / 3}
group mid region mid
timestep 0.05
run 0
displace_atoms top move 0 0 0.01 units box
fix b bot setforce 0 0 0
fix t top setforce 0 0 0
compute eps all dlsm/strain
compute em mid reduce ave c_eps[1] c_eps[2] c_eps[3]
thermo_style custom step fmax c_em[*] f_t[3]
thermo 1000
{solve}
print "RESULT F $(f_t[3]:%.12e)"
print "RESULT exx $(c_em[1]:%.12e)"
print "RESULT eyy $(c_em[2]:%.12e)"
print "RESULT ezz $(c_em[3]:%.12e)"
"""


FIRE = "min_style fire\nminimize 0 1e-10 50000 100000"


def moduli(n, nz):
    r = run_ok(block_script(n, nz, FIRE))
    area = (n + 1) ** 2    # (n+1)^2 particles across, each representing a 1 x 1 column
    e_mod = -r["F"] / area / r["ezz"]
    nu = -0.5 * (r["exx"] + r["eyy"]) / r["ezz"]
    return e_mod, nu


def test_uniaxial_tension_recovers_E_and_nu():
    # The springs that would cross the free surfaces are missing, so a block W particles wide
    # is softer by O(1/W) (a surface layer of the lattice). E and nu from the end load and the
    # interior strain at W = 9 and W = 13, extrapolated linearly in 1/W to W -> infinity,
    # must match the input within 2 %; the raw values must approach it as W grows.
    (e9, n9), (e13, n13) = moduli(8, 24), moduli(12, 36)
    w9, w13 = 1 / 9, 1 / 13
    e_inf = e13 + (e13 - e9) * w13 / (w9 - w13)
    nu_inf = n13 + (n13 - n9) * w13 / (w9 - w13)
    assert abs(e13 - E) < abs(e9 - E)
    assert abs(n13 - NU) < abs(n9 - NU)
    assert abs(e_inf / E - 1) < 0.02, (e9, e13, e_inf)
    assert abs(nu_inf / NU - 1) < 0.02, (n9, n13, nu_inf)


def test_damped_dynamics_reaches_static_solution():
    # dynamic relaxation with local non-viscous damping converges to the static solution found
    # by FIRE minimisation: end load and interior strain agree to 1e-6 relative
    static = run_ok(block_script(5, 15, FIRE))
    damped = run_ok(block_script(5, 15, "fix d all dlsm/damp 0.7\nfix nve all nve\nrun 6000"))
    for k in ("F", "ezz", "exx"):
        assert abs(damped[k] - static[k]) < 1e-6 * abs(static[k]), (k, damped[k], static[k])
