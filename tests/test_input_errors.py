"""Bad input stops with a LAMMPS error that names the keyword or value at fault."""
import pytest

from lmp import ROOT, run

BASE = """
units lj
atom_modify map array
boundary p p p
lattice sc 1.0
region box block 0 4 0 4 0 4
create_box 2 box
create_atoms 1 box
mass * 1.0
"""

GOOD_PAIR = "pair_style dlsm 1.5\npair_coeff * * 1.0 0.2 none\n"

CASES = {
    "missing rbond": ("pair_style dlsm\n", "Illegal pair_style dlsm command: missing argument"),
    "negative rbond": ("pair_style dlsm -1.0\n", "rbond must be > 0"),
    "unknown keyword": ("pair_style dlsm 1.5 bogus 1\n", "unknown keyword bogus"),
    "keyword without value": ("pair_style dlsm 1.5 shear\n", "missing argument"),
    "bad shear value": ("pair_style dlsm 1.5 shear maybe\n", "Expected boolean"),
    "bad failure": ("pair_style dlsm 1.5 failure tensile\n", "unknown failure value tensile"),
    "plane in 3D": ("pair_style dlsm 1.5 plane stress\n", "keyword plane requires dimension 2"),
    "thickness in 3D": ("pair_style dlsm 1.5 thickness 1\n", "keyword thickness requires dimension 2"),
    "bad volume": ("pair_style dlsm 1.5 volume 0\n", "volume must be > 0"),
    "too few coeffs": ("pair_style dlsm 1.5\npair_coeff * * 1.0 0.2\n", "expected I J E nu Un [Us]"),
    "too many coeffs": ("pair_style dlsm 1.5\npair_coeff * * 1.0 0.2 0.1 0.1 0.1\n",
                        "expected I J E nu Un [Us]"),
    "E <= 0": ("pair_style dlsm 1.5\npair_coeff * * -1.0 0.2 none\n", "E must be > 0"),
    "nu = 0.5": ("pair_style dlsm 1.5\npair_coeff * * 1.0 0.5 none\n", "nu must lie in (-1, 0.5)"),
    "nu = -1": ("pair_style dlsm 1.5\npair_coeff * * 1.0 -1.0 none\n", "nu must lie in (-1, 0.5)"),
    "Un <= 0": ("pair_style dlsm 1.5\npair_coeff * * 1.0 0.2 0\n", "Un must be > 0 or none"),
    "Un not a number": ("pair_style dlsm 1.5\npair_coeff * * 1.0 0.2 strong\n",
                        "Expected floating point"),
    "Us without shear failure": ("pair_style dlsm 1.5\npair_coeff * * 1.0 0.2 0.1 0.1\n",
                                 "Us requires pair_style dlsm keyword failure normal/shear"),
    "shear failure with shear off": ("pair_style dlsm 1.5 shear no failure normal/shear\n",
                                     "failure normal/shear requires shear yes"),
    "shear failure without Us": ("pair_style dlsm 1.5 failure normal/shear\npair_coeff * * 1.0 0.2 0.1\n",
                                 "failure normal/shear requires Us"),
    "type out of range": ("pair_style dlsm 1.5\npair_coeff 1 3 1.0 0.2 none\n", "Numeric index 3 is out of bounds"),
    "missing pair coeff": ("pair_style dlsm 1.5\npair_coeff 1 1 1.0 0.2 none\nrun 0\n",
                           "All pair coeffs are not set"),
    "missing cross pair coeff": ("pair_style dlsm 1.5\npair_coeff 1 1 1.0 0.2 none\n"
                                 "pair_coeff 2 2 1.0 0.2 none\nrun 0\n", "no pair_coeff for types 1 2"),
    "rbond catches no bonds": ("pair_style dlsm 0.5\npair_coeff * * 1.0 0.2 none\nrun 0\n",
                               "rbond = 0.5 creates no bonds"),
    # (the critical step of this lattice is exactly 1.0: the staggered mode has omega = 2)
    "timestep too large": (GOOD_PAIR + "timestep 1.5\nrun 0\n", "above the critical time step"),
    "damp chi missing": (GOOD_PAIR + "fix 1 all dlsm/damp\n", "expected fix ID group dlsm/damp chi"),
    "damp chi >= 1": (GOOD_PAIR + "fix 1 all dlsm/damp 1.0\n", "chi must satisfy 0 <= chi < 1"),
    "damp chi < 0": (GOOD_PAIR + "fix 1 all dlsm/damp -0.1\n", "chi must satisfy 0 <= chi < 1"),
    "strain compute with args": (GOOD_PAIR + "compute 1 all dlsm/strain 3\n", "takes no arguments"),
    "strain compute without pair": ("pair_style zero 1.5\npair_coeff * *\ncompute 1 all dlsm/strain\n"
                                    "dump 1 all custom 1 d.txt c_1[1]\nrun 0\n",
                                    "requires pair_style dlsm"),
    "partner deleted": (GOOD_PAIR + "timestep 0.01\nrun 0\ngroup g id 10\n"
                        "delete_atoms group g compress no\nrun 0\n", "intact bond partner 10 of atom"),
    "non-finite force": (GOOD_PAIR + "timestep 0.01\nrun 0\nset atom 2 x 0 y 0 z 0\nrun 0\n",
                         "non-finite force on atom"),
    "atom IDs renumbered": (GOOD_PAIR + "timestep 0.01\nrun 0\ngroup g id 10\n"
                            "delete_atoms group g\nrun 0\n", "atom IDs changed after the bonds were made"),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_error(name):
    script, message = CASES[name]
    r = run(BASE + script)
    assert r.rc != 0, f"{name}: LAMMPS accepted it"
    err = r.error()
    assert err is not None, r.output[-2000:]
    assert message in err, f"{name}: got '{err}'"


FILE_CASES = {
    "unknown material": ("pair_coeff * * {pot} johnstone unobtainium", "material(s) unobtainium not found"),
    "file with numeric types": ("pair_coeff 1 1 {pot} johnstone", "a potential file requires pair_coeff * *"),
    "wrong number of materials": ("pair_coeff * * {pot} johnstone", "expected 2 material names"),
    "missing file": ("pair_coeff * * nowhere.dlsm johnstone johnstone", "nowhere.dlsm"),
}


@pytest.mark.parametrize("name", sorted(FILE_CASES))
def test_potential_file_error(name):
    line, message = FILE_CASES[name]
    r = run(BASE.replace("units lj", "units si") + "pair_style dlsm 1.5\n"
            + line.format(pot=ROOT / "potentials" / "rock.dlsm") + "\n")
    assert r.rc != 0 and message in (r.error() or ""), r.output[-1500:]


def test_units_tag_checked():
    r = run(BASE.replace("units lj", "units metal") + f"pair_style dlsm 1.5\n"
            f"pair_coeff * * {ROOT}/potentials/rock.dlsm johnstone johnstone\n")
    assert r.rc != 0 and "requires si units but metal units are in use" in r.error()


def test_partner_error_names_the_fix():
    script, _ = CASES["partner deleted"]
    r = run(BASE + script)
    assert "DLSM_BONDS" in r.error() and "comm_modify cutoff" in r.error()


def test_two_dimensional_keywords():
    base2d = BASE.replace("units lj", "units lj\ndimension 2").replace(
        "region box block 0 4 0 4 0 4", "region box block 0 4 0 4 -0.5 0.5").replace("lattice sc", "lattice sq")
    r = run(base2d + "pair_style dlsm 1.5 plane membrane\n")
    assert "unknown plane value membrane (allowed: stress, strain)" in r.error()
    r = run(base2d + "pair_style dlsm 1.5 thickness -2\n")
    assert "thickness must be > 0" in r.error()
