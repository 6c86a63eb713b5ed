"""Masses from the material file: pair_coeff with a potential file sets each type's mass to
density * volume per particle where the input set none, says so, and leaves a mass the input
set alone. The expected masses are computed here from the file's density column and the
lattice's cell volume (a^3 for sc), independently of the package."""
import re

from lmp import ROOT, run_ok

POT = ROOT / "potentials" / "rock.dlsm"
A = 1.0e-3    # lattice spacing (m): volume per particle a^3 on sc


def density(name):
    for line in POT.read_text().splitlines():
        words = line.split()
        if words and words[0] == name:
            return float(words[3])
    raise KeyError(name)


SETUP = f"""
units si
atom_modify map array
boundary p p p
lattice sc {A}
region box block 0 6 0 6 0 6
create_box 2 box
create_atoms 1 box
region half block INF INF INF INF INF 3 units lattice
set region half type 2
{{mass}}
pair_style dlsm {1.5 * A}
pair_coeff * * {POT} {{materials}}
timestep 1e-8
run 0
print "MASSES $(mass[1]) $(mass[{6 * 6 * 6}])"
"""


def masses(r):
    m = re.findall(r"^MASSES (\S+) (\S+)$", r.output, re.M)
    return tuple(map(float, m[-1]))


def test_masses_come_from_the_density_when_unset():
    r = run_ok(SETUP.format(mass="", materials="johnstone granite"))
    m1, m2 = masses(r)
    v = A ** 3
    # atom 1 is at z = 0 (type 2, granite); the last atom at the top (type 1, johnstone)
    assert abs(m1 - density("granite") * v) <= 1e-12 * m1
    assert abs(m2 - density("johnstone") * v) <= 1e-12 * m2
    assert f"pair dlsm: mass of type 1 set to {density('johnstone') * v:.6g} (density 1900 * " \
        "volume per particle 1e-09)" in r.output
    assert "pair dlsm: mass of type 2 set to 2.73e-06 (density 2730 * volume per particle 1e-09)" \
        in r.output
    assert "differs from density" not in r.output


def test_a_mass_the_input_set_stays():
    r = run_ok(SETUP.format(mass="mass 1 5.0e-6", materials="johnstone granite"))
    m1, m2 = masses(r)
    assert m2 == 5.0e-6
    assert abs(m1 - density("granite") * A ** 3) <= 1e-12 * m1
    assert "mass of type 1 set" not in r.output
    assert "WARNING: Pair style dlsm: mass 5e-06 of type 1 differs from density * volume per " \
        "particle = 1.9e-06" in r.output


def test_a_new_material_between_runs_brings_its_mass():
    # the masses this style set follow a new pair_coeff; one the input set in between stays
    r = run_ok(SETUP.format(mass="", materials="johnstone granite")
               + f"pair_coeff * * {POT} sandstone granite\nrun 0\n"
               + 'print "MASSES $(mass[1]) $(mass[216])"\n'
               + f"mass 1 7.0e-6\npair_coeff * * {POT} granite granite\nrun 0\n"
               + 'print "MASSES $(mass[1]) $(mass[216])"\n')
    found = [tuple(map(float, m)) for m in re.findall(r"^MASSES (\S+) (\S+)$", r.output, re.M)]
    v = A ** 3
    assert abs(found[1][1] - density("sandstone") * v) <= 1e-12 * found[1][1]
    assert found[2][1] == 7.0e-6
    assert abs(found[2][0] - density("granite") * v) <= 1e-12 * found[2][0]
    assert r.output.count("pair dlsm: mass of type 1 set to") == 2
    assert r.output.count("pair dlsm: mass of type 2 set to") == 1
