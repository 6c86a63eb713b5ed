"""Extreme scenes run to the end: complete fragmentation, particles without a strain fit,
and particles leaving the box."""
import math

from lmp import run_ok

BLAST = """
units lj
atom_modify map array
boundary {bnd}
lattice sc 1.0
region box block -20 26 -20 26 -20 26
create_box 1 box
region body block 0 5.5 0 5.5 0 5.5
create_atoms 1 region body
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * 2.5 0.19 0.01
compute b all pair dlsm
compute eps all dlsm/strain
compute emax all reduce max c_eps[1]
thermo_style custom step atoms pe ke c_b[1] c_b[2] c_b[3] c_emax
thermo_modify norm no {lost}
timestep 0.02
run 0
# an explosion: radial velocities far above the speed at which bonds break
variable vx atom 0.5*(x-2.75)
variable vy atom 0.5*(y-2.75)
variable vz atom 0.5*(z-2.75)
velocity all set v_vx v_vy v_vz
fix 1 all nve
run 3000
print "RESULT atoms $(atoms)"
print "RESULT intact $(c_b[1]:%.1f)"
print "RESULT broken $(c_b[2]:%.1f)"
print "RESULT singular $(c_b[3]:%.1f)"
print "RESULT pe $(pe:%.16e)"
print "RESULT ke $(ke:%.16e)"
"""


def test_complete_fragmentation():
    # every bond breaks; each particle is then left without bonds, so its strain fit is
    # singular (counted, strain 0); energies stay finite; no bond is lost (216 particles in a
    # 6^3 cube have 3*36*5 + 6*30*5 = 1440 bonds)
    r = run_ok(BLAST.format(bnd="s s s", lost=""))
    assert r["atoms"] == 216
    assert r["intact"] == 0 and r["broken"] == 3 * 36 * 5 + 6 * 30 * 5
    assert r["singular"] == 216
    assert math.isfinite(r["pe"]) and math.isfinite(r["ke"]) and r["ke"] > 0


def test_particles_leaving_the_box():
    # fixed boundaries with lost atoms ignored: fragments fly out of the box and are deleted;
    # their broken partners simply stop interacting, the run completes
    r = run_ok(BLAST.format(bnd="f f f", lost="lost ignore"))
    assert r["atoms"] < 216
    assert r["intact"] == 0
    assert math.isfinite(r["pe"]) and math.isfinite(r["ke"])


IMPACT = """
units lj
atom_modify map array
boundary s s s
lattice sc 1.0
region box block -2 12 -2 12 -2 12
create_box 1 box
region body block 2 8 2 8 2 8
create_atoms 1 region body
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * 2.5 0.19 0.01
compute b all pair dlsm
thermo_style custom step atoms pe ke c_b[1] c_b[2] c_b[3]
thermo_modify norm no
timestep 0.01
run 0
print "RESULT bonds $(c_b[1]:%.1f)"
# a cube thrown at a rigid wall at 0.3 times the P-wave speed (about 30 times the particle
# speed at which a bond's strain reaches Un)
velocity all set -0.5 0 0
fix w all wall/reflect xlo EDGE
fix 1 all nve
run 3000
print "RESULT atoms $(atoms)"
print "RESULT intact $(c_b[1]:%.1f)"
print "RESULT broken $(c_b[2]:%.1f)"
print "RESULT singular $(c_b[3]:%.1f)"
print "RESULT ke $(ke:%.16e)"
print "RESULT released $(c_b[4]:%.16e)"
"""


def test_high_velocity_impact_fragments_completely():
    # the compressive wave from the wall reflects from the free end as tension and breaks every
    # bond: 343 particles, 2394 bonds, all broken, none lost; each particle is left without
    # bonds (singular fit, counted); kinetic energy stays below the impact energy and the
    # released spring energy is positive
    r = run_ok(IMPACT)
    assert r["bonds"] == 3 * 49 * 6 + 6 * 42 * 6
    assert r["atoms"] == 343
    assert r["intact"] == 0 and r["broken"] == r["bonds"]
    assert r["singular"] == 343
    e_impact = 0.5 * 343 * 0.5 ** 2
    assert 0 < r["ke"] < e_impact and r["released"] > 0
