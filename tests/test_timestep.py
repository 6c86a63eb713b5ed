"""The critical time step pair dlsm reports (2 / omega_max, the highest lattice frequency by
power iteration) against the lattice's dynamical matrix and against runs: below it velocity
Verlet is stable, above it the run stops with an error before it starts."""
import math
import re

import numpy as np
import pytest

from lmp import run, run_ok

E, N = 2.5, 8


def lattice(nu):
    """The periodic N^3 simple cubic lattice with the 18-neighbour dlsm springs."""
    return f"""
units lj
atom_modify map array
boundary p p p
lattice sc 1.0
region box block 0 {N} 0 {N} 0 {N}
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * {E} {nu} none
"""


def script(nu, dt, steps):
    return lattice(nu) + f"""velocity all create 1.0e-6 4928 mom yes rot no
timestep {dt}
fix 1 all nve
thermo_style custom step ke pe etotal
thermo_modify norm no
run 0
variable e0 equal $(etotal:%.16e)
run {steps}
print "RESULT e0 $(v_e0:%.16e)"
print "RESULT e1 $(etotal:%.16e)"
"""


def reported_dtcrit(nu):
    r = run(script(nu, 0.01, 0))
    return float(re.search(r"critical time step (\S+) \(highest", r.output).group(1))


def omega_max_sc18(kn, m):
    """Highest frequency of the 18-neighbour simple cubic lattice with normal springs only, over
    the wave vectors of an N^3 periodic box: eigenvalues of D(q) = sum_j kn/m (1 - cos q.r_j) n n^T."""
    bonds = [np.array(b, float) for b in np.ndindex(3, 3, 3)]
    bonds = [b - 1 for b in bonds if 1 <= np.abs(b - 1).sum() <= 2]
    w2 = 0.0
    for idx in np.ndindex(N, N, N):
        q = 2 * math.pi * np.array(idx) / N
        D = sum(kn / m * (1 - math.cos(q @ b)) * np.outer(b, b) / (b @ b) for b in bonds)
        w2 = max(w2, np.linalg.eigvalsh(D).max())
    return math.sqrt(w2)


def test_reported_step_matches_dynamical_matrix():
    # nu = 1/4: k_s = 0, so K is the pair-spring dynamical matrix; power iteration (100 steps)
    # approaches omega_max from below: the reported step is within 1 % above 2 / omega_max
    kn = 3 * E / (15 * (1 - 2 * 0.25))
    exact = 2 / omega_max_sc18(kn, 1.0)
    got = reported_dtcrit(0.25)
    assert exact <= got * 1.0000001 and got < 1.01 * exact, (got, exact)


@pytest.mark.parametrize("nu", [0.19, 0.3])
def test_stable_below_and_refused_above(nu):
    # below the reported step the energy of a thermal lattice stays bounded over 3000 steps
    # (velocity Verlet's shadow energy differs from E by O((omega dt)^2), up to ~50 % near the
    # limit, but does not grow); above it the run is refused before it starts
    dtc = reported_dtcrit(nu)
    for f in (0.1, 0.5, 0.9, 0.97):
        r = run(script(nu, f * dtc, 3000))
        assert r.rc == 0 and r.error() is None, (f, r.output[-500:])
        assert math.isfinite(r["e1"]) and abs(r["e1"] - r["e0"]) < r["e0"], (f, r["e0"], r["e1"])
    for f in (1.02, 1.1, 1.2):
        r = run(script(nu, f * dtc, 10))
        assert r.rc != 0 and "above the critical time step" in (r.error() or ""), f


def test_forces_at_rest_are_left_out_of_the_measurement_exactly_where_negligible():
    # the measurement keeps f0 = f(x0) only where it is not round-off. Bonds made at set-up
    # are at rest (f0 left out); a new pair style instance (pair_style none in between) after
    # the atoms were moved by 1e-8 particle sizes measures the same bonds with an f0 of that
    # size, far above the threshold of 1e-6 of k times the 1e-6 perturbation, so f0 is kept.
    # Both paths must give the same step: K is the same up to the 1e-8 geometry change.
    def measured(displace):
        r = run(lattice(0.19) + f"""timestep 0.01
run 0
{"displace_atoms all random 1e-8 1e-8 1e-8 871 units box" if displace else ""}
pair_style none
pair_style dlsm 1.5
pair_coeff * * {E} 0.19 none
run 0
""")
        steps = [float(s) for s in re.findall(r"critical time step (\S+) \(highest", r.output)]
        assert len(steps) == 2, r.output[-2000:]
        return steps
    at_rest, moved = measured(False), measured(True)
    assert at_rest[0] == at_rest[1]    # the same bonds at rest, measured twice
    assert moved[0] == at_rest[0]
    # printed to 6 digits (7.8e-7 here); leaving out an f0 of this size moves the step by 4e-5
    assert abs(moved[1] / at_rest[1] - 1) < 2e-6


@pytest.mark.parametrize("np_", [1, 2])
def test_measured_critical_step_is_available_to_the_input(np_):
    """compute pair dlsm's 5th value is the critical time step the set-up measured and prints,
    once on any number of ranks (compute pair sums over them), and an input can set its step
    from it after a run 0, as doc/pair_dlsm.rst shows."""
    r = run_ok("""
units lj
atom_modify map array
boundary p p p
lattice sc 1.0
region box block 0 4 0 4 0 4
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * 2.5 0.19 none
compute bonds all pair dlsm
thermo_style custom step pe c_bonds[5]
timestep 1.0e-12
run 0
print "RESULT dt $(c_bonds[5]:%.17g)"
timestep $(0.3*c_bonds[5])
velocity all create 1.0e-4 1234 loop geom
fix 1 all nve
run 20
print "RESULT step $(dt:%.17g)"
""", np=np_)
    printed = float(re.search(r"pair dlsm: critical time step (\S+)", r.output).group(1))
    assert abs(r["dt"] / printed - 1) < 1e-5    # (the summary prints 6 digits)
    assert r["step"] == pytest.approx(0.3 * r["dt"], rel=1e-14)
