"""The work a scene does not need is skipped, and skipping it changes nothing: each fast path
gives the same trajectory as the path that does the work (to round-off; here bit for bit).

- no failure checks when no bond can break (Un none) vs checks that never fire (Un large);
- no energy/virial tally unless output asks for it (thermo every step vs every 100 steps);
- no strain pass or strain communication when k_s = 0 (nu = 1/4 in 3D) vs the strain pass
  forced on by the shear failure criterion with an unreachable Us;
- a lattice's reference vectors as 1-byte entries of a direction table vs stored per bond;
- a model of one atom type, whose bonds' law is read once per force computation, vs the same
  material on two types (the law read bond by bond).
Speed of each (bench/in.throughput, bench/README.md): 5-10 %, 25 %, 3.5x, and 4 % of the force
pass.
"""
import numpy as np
import pytest

from lmp import run_ok

SCENE = """
units lj
atom_modify map array
boundary p p p
lattice sc 1.0
region box block 0 6 0 6 0 6
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5 {style}
pair_coeff * * 2.5 {nu} {coeffs}
velocity all create 1.0e-3 4928 mom yes rot no
timestep 0.05
fix 1 all nve
thermo {thermo}
thermo_style custom step pe ke press
run 500
write_dump all custom final.dump id x y z vx vy vz modify sort id format float %.17e
"""


def final_state(style="", nu=0.19, coeffs="none", thermo=100, np_=1):
    r = run_ok(SCENE.format(style=style, nu=nu, coeffs=coeffs, thermo=thermo), np=np_)
    return np.loadtxt(r.workdir / "final.dump", skiprows=9)


@pytest.mark.parametrize("np_", [1, 2])
def test_unbreakable_equals_breakable_that_never_breaks(np_):
    # a strain of ~1e-3 stays far below Un = 1 (a bond length)
    a = final_state(coeffs="none", np_=np_)
    b = final_state(coeffs="1.0", np_=np_)
    assert np.array_equal(a, b)


def test_energy_tally_does_not_change_the_trajectory():
    a = final_state(thermo=100)
    b = final_state(thermo=1)
    assert np.array_equal(a, b)


def test_one_type_equals_two_types_of_the_same_material():
    # the same lattice and velocities with every other particle of type 2 and the same
    # coefficients for all pairs, breakable (Un 0.002: bonds break within the run, so the law's
    # failure test is exercised too): the force pass reads each bond's law by the partner's type
    one = SCENE.format(style="", nu=0.19, coeffs="0.002", thermo=100)
    two = one.replace("create_box 1 box", "create_box 2 box").replace(
        "mass 1 1.0", "mass * 1.0\nset type 1 type/ratio 2 0.5 3871")
    runs = [run_ok(s.replace("run 500", "compute b all pair dlsm\nrun 500\n"
                             'print "RESULT broken $(c_b[2])"')) for s in (one, two)]
    a, b = (np.loadtxt(r.workdir / "final.dump", skiprows=9) for r in runs)
    assert runs[0]["broken"] > 0
    assert runs[0]["broken"] == runs[1]["broken"]
    assert np.array_equal(a, b)


def test_skipped_strain_pass_when_ks_vanishes():
    # nu = 1/4: k_s = 0, the pair skips the strain pass and its communication; the shear
    # failure criterion (Us none: unreachable) forces the pass back on, with k_s u_s = 0
    skipped = final_state(nu=0.25, coeffs="none")
    forced = final_state(style="failure normal/shear", nu=0.25, coeffs="none none")
    assert np.array_equal(skipped, forced)
    moved = final_state(nu=0.19)    # the comparison can fail: another nu gives another path
    assert not np.allclose(skipped[:, 1:4], moved[:, 1:4], atol=1e-9)


TABLE_SCENE = """
units lj
atom_modify map array sort 0 0
boundary f f f
lattice sc 1.0
region box block -3 23 -3 9 -3 9
create_box 1 box
region lat block -0.1 5.1 -0.1 5.1 -0.1 5.1
create_atoms 1 region lat
{cluster}
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * 2.5 0.19 0.02
group lat region lat
velocity lat create 2.0e-4 4928 mom yes rot no loop geom
timestep 0.05
fix 1 all nve
run 500
print "RESULT broken $(c_b[2])"
write_dump lat custom final.dump id x y z vx vy vz modify sort id format float %.17e
"""


def test_direction_table_equals_per_bond_vectors():
    # The same 6^3 lattice (integer coordinates: every bond vector, table entry or not, is
    # exact), thermal and breakable, alone (its 18 directions: a table) and with a random
    # cluster of particles far away (more distinct vectors than a table holds: all bonds
    # stored per bond), at rest. The cluster does not touch the lattice; with atom sorting off
    # the lattice's atoms keep their order, so its trajectory must be the same bit for bit.
    cluster = ("region far block 14 19 0 5 0 5\n"
               "create_atoms 1 random 120 8812 far overlap 0.8 maxtry 200")
    runs = []
    for extra in ("", cluster):
        r = run_ok(TABLE_SCENE.format(cluster=extra).replace(
            "run 500", "compute b all pair dlsm\nthermo_style custom step pe c_b[2]\nrun 500"))
        runs.append((r, np.loadtxt(r.workdir / "final.dump", skiprows=9)))
    (alone, a), (with_cluster, b) = runs
    assert "reference vectors stored as a table of 18 lattice directions" in alone.output
    assert "reference vectors stored per bond" in with_cluster.output
    assert alone["broken"] > 0    # the run exercises breaking too
    assert a.shape == (216, 7) and np.array_equal(a, b)
