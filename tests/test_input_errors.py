"""Bad input stops with a LAMMPS error that names the keyword or value at fault."""
import pytest

from lmp import LMP_PLAIN, PLUGIN, PLUGIN_BIGBIG, PLUGIN_MISMATCH, PLUGIN_NOOMP, ROOT, run, run_ok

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
    "rbond out of range": ("pair_style dlsm 1e400\n", "Floating point number 1e400 in input script or data file is out of range"),
    "weibull m <= 0": ("pair_style dlsm 1.5 weibull 0 5\n", "weibull shape m must be > 0"),
    "weibull seed <= 0": ("pair_style dlsm 1.5 weibull 6 0\n", "weibull seed must be > 0"),
    "weibull without seed": ("pair_style dlsm 1.5 weibull 6\n", "missing argument"),
    "unknown keyword": ("pair_style dlsm 1.5 bogus 1\n", "unknown keyword bogus (allowed: shear, failure, plane, thickness, volume, alpha, weibull, ultimate, surface, surface/exclude)"),
    "bad ultimate": ("pair_style dlsm 1.5 ultimate stress\n", "unknown ultimate value stress (allowed: deformation, strain)"),
    "bad surface": ("pair_style dlsm 1.5 surface flat\n", "unknown surface value flat (allowed: none, mirror)"),
    "exclude without mirror": ("pair_style dlsm 1.5 surface/exclude all\n",
                               "keyword surface/exclude requires surface mirror"),
    "exclude group missing": ("pair_style dlsm 1.5 surface mirror surface/exclude grips\n"
                              "pair_coeff * * 1.0 0.2 none\nrun 0\n",
                              "surface/exclude group grips does not exist"),
    "exclude group inside": ("pair_style dlsm 1.5 surface mirror surface/exclude all\n"
                             "pair_coeff * * 1.0 0.2 none\nrun 0\n",
                             "surface/exclude group all holds a particle with all 18 bonds, inside "
                             "the body: the group is for the particles of loaded faces"),
    "exclude group ID too long": ("pair_style dlsm 1.5 surface mirror surface/exclude " + "g" * 4097 + "\n",
                                  "surface/exclude group ID is longer than 4096 characters"),
    "keyword without value": ("pair_style dlsm 1.5 shear\n", "missing argument"),
    "bad shear value": ("pair_style dlsm 1.5 shear maybe\n", "unknown shear value maybe (allowed: yes, no, conservative)"),
    "bad failure": ("pair_style dlsm 1.5 failure tensile\n", "unknown failure value tensile"),
    "plane in 3D": ("pair_style dlsm 1.5 plane stress\n", "keyword plane requires dimension 2"),
    "thickness in 3D": ("pair_style dlsm 1.5 thickness 1\n", "keyword thickness requires dimension 2"),
    "bad volume": ("pair_style dlsm 1.5 volume 0\n", "volume must be > 0"),
    "bad alpha": ("pair_style dlsm 1.5 alpha -2\n", "alpha must be > 0"),
    "too few coeffs": ("pair_style dlsm 1.5\npair_coeff * * 1.0 0.2\n", "expected I J E nu Un [Us]"),
    "too many coeffs": ("pair_style dlsm 1.5\npair_coeff * * 1.0 0.2 0.1 0.1 0.1\n",
                        "expected I J E nu Un [Us]"),
    "E <= 0": ("pair_style dlsm 1.5\npair_coeff * * -1.0 0.2 none\n", "E must be > 0"),
    "malformed type range": ("pair_style dlsm 1.5\npair_coeff * - 1.0 0.2 none\n",
                             "invalid atom type range - (allowed: N, *, N*, *M, N*M)"),
    "types name no pair": ("pair_style dlsm 1.5\npair_coeff 2 *1 1.0 0.2 none\n",
                           "types 2 *1 name no pair I <= J"),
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
                        "delete_atoms group g compress no\nrun 0\n",
                        "does not exist any more (deleted by delete_atoms?)"),
    "non-finite force": (GOOD_PAIR + "timestep 0.01\nrun 0\nset atom 2 x 0 y 0 z 0\nrun 0\n",
                         "non-finite force on atom"),
    "bond store fix taken": ("fix DLSM_BONDS all nve\n" + GOOD_PAIR + "run 0\n",
                             "fix ID DLSM_BONDS is taken by a fix of style nve"),
    "bond store fix with arguments": ("fix store all DLSM/BONDS 3\n",
                                      "Illegal fix DLSM/BONDS command: takes no arguments"),
    "damage/atom compute with args": (GOOD_PAIR + "compute 1 all dlsm/damage/atom 3\n",
                                      "Illegal compute dlsm/damage/atom command: takes no arguments"),
    "strain/atom compute without pair": ("pair_style zero 1.5\npair_coeff * *\ncompute 1 all dlsm/strain/atom\n"
                                         "run 0\n", "Compute dlsm/strain/atom requires pair_style dlsm"),
    "damage compute with args": (GOOD_PAIR + "compute 1 all dlsm/damage 3\n",
                                 "Illegal compute dlsm/damage command: takes no arguments"),
    "damage compute without pair": ("pair_style zero 1.5\npair_coeff * *\ncompute 1 all dlsm/damage\n"
                                    "dump 1 all custom 1 d.txt c_1\nrun 0\n",
                                    "Compute dlsm/damage requires pair_style dlsm"),
    "periodic box shorter than 2 rbond": ("change_box all x final 0 2 remap\n" + GOOD_PAIR + "run 0\n",
                                          "the periodic box must be longer than 2 rbond"),
    "all atoms deleted": (GOOD_PAIR + "timestep 0.01\nrun 0\ndelete_atoms group all compress no\n"
                          "run 0\n", "the model has no bonds"),
    "rect crack in 2D": None,    # filled in below (needs a 2D box)
    "atom IDs renumbered": (GOOD_PAIR + "timestep 0.01\nrun 0\ngroup g id 10\n"
                            "delete_atoms group g\nrun 0\n", "atom IDs changed after the bonds were made"),
}


BASE2D = BASE.replace("units lj", "units lj\ndimension 2").replace(
    "region box block 0 4 0 4 0 4", "region box block 0 4 0 4 -0.5 0.5").replace("lattice sc", "lattice sq")
CASES["rect crack in 2D"] = (GOOD_PAIR + "timestep 0.01\nrun 0\ndlsm_crack rect 1 1 0 1 0 0 0 1 0\n",
                             "dlsm_crack rect requires dimension 3", BASE2D)
CASES["polygon crack in 2D"] = (GOOD_PAIR + "timestep 0.01\nrun 0\ndlsm_crack polygon 3 0 0 0 1 0 0 0 1 0\n",
                                "dlsm_crack polygon requires dimension 3", BASE2D)


@pytest.mark.parametrize("name", sorted(CASES))
def test_error(name):
    script, message, *base = CASES[name]
    r = run((base[0] if base else BASE) + script)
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
    # a deleted partner is named as deleted, with the fix that keeps the bonds; the advice for
    # a bond longer than the ghost cutoff (comm_modify cutoff) is not given for it
    script, _ = CASES["partner deleted"]
    err = run(BASE + script).error()
    assert "DLSM_BONDS" in err and "deleted" in err and "comm_modify cutoff" not in err


def test_two_dimensional_keywords():
    base2d = BASE2D
    r = run(base2d + "pair_style dlsm 1.5 plane membrane\n")
    assert "unknown plane value membrane (allowed: stress, strain)" in r.error()
    r = run(base2d + "pair_style dlsm 1.5 thickness -2\n")
    assert "thickness must be > 0" in r.error()


def test_volume_needed_without_lattice():
    # particles placed one by one have no lattice to take the volume per particle from
    r = run("""
units lj
atom_modify map array
boundary f f f
region box block -2 3 -2 2 -2 2
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single 1 0 0
mass 1 1.0
""" + GOOD_PAIR + "run 0\n")
    assert "Pair style dlsm needs the volume per particle: define a lattice or use pair_style dlsm " \
        "keyword volume" in r.error()


def test_atom_requirements():
    # the bonds are stored by atom ID and looked up through the atom map
    r = run(BASE.replace("atom_modify map array\n", "") + GOOD_PAIR + "run 0\n")
    assert "Pair style dlsm requires an atom map (atom_modify map array or hash)" in r.error()
    r = run(BASE.replace("atom_modify map array", "atom_modify id no") + GOOD_PAIR + "run 0\n")
    assert "Pair style dlsm requires atom IDs" in r.error()
    r = run(BASE.replace("atom_modify map array", "atom_modify map array id no") + GOOD_PAIR + "run 0\n")
    assert "Cannot create an atom map unless atoms have IDs" in r.error()


MIXED_STRENGTHS = """# DATE: 2026-12-14 UNITS: si CONTRIBUTOR: test
scaled    1.0e9  0.2  2.0e3  1.0e-6  1.0e-3
absolute  1.0e9  0.2  2.0e3  1.0e-6  0.0
energy    1.0e9  0.2  2.0e3  1.0e-6  1.0e-3  energy
"""


def test_potential_file_mixing_rules():
    # a size-scaled and an absolute strength cannot share a cross-type bond, nor two strengths
    # scaled by different laws; a potential file
    # has no Us, so the shear failure criterion needs numeric coefficients
    si = BASE.replace("units lj", "units si")
    r = run(si + "pair_style dlsm 1.5\npair_coeff * * mixed.dlsm scaled absolute\n",
            files={"mixed.dlsm": MIXED_STRENGTHS})
    assert "materials of types 1 and 2 mix absolute and size-scaled" in r.error()
    r = run(si + "pair_style dlsm 1.5\npair_coeff * * mixed.dlsm scaled energy\n",
            files={"mixed.dlsm": MIXED_STRENGTHS})
    assert ("materials of types 1 and 2 scale their ultimate deformations by different laws "
            "(strain and energy)") in r.error()
    r = run(si + "pair_style dlsm 1.5 failure normal/shear\npair_coeff * * mixed.dlsm scaled scaled\n",
            files={"mixed.dlsm": MIXED_STRENGTHS})
    assert "failure normal/shear needs Us: use numeric pair_coeff" in r.error()


def test_mass_density_warning():
    # masses that are not density * volume per particle are allowed (mass scaling) but warned of
    si = BASE.replace("units lj", "units si").replace("mass * 1.0", "mass * 1.1")
    r = run(si + f"pair_style dlsm 1.5\npair_coeff * * {ROOT}/potentials/rock.dlsm johnstone johnstone\n"
            "timestep 1e-9\nrun 0\n")
    assert r.rc == 0
    assert "WARNING: Pair style dlsm: mass 1.1 of type 1 differs from density * volume per particle = 1900" \
        in r.output


def test_plugin_for_another_lammps_version_refuses_to_load():
    # LAMMPS itself only logs a version mismatch of a plugin; the DLSM plugin stops instead
    # (its classes are compiled against one LAMMPS's headers). The fixture is the real plugin
    # built claiming LAMMPS 1 Jan 2000.
    r = run(f"plugin load {PLUGIN_MISMATCH}\n" + BASE, binary=LMP_PLAIN, sanitize=False)
    assert r.rc != 0
    assert "DLSM plugin was compiled for LAMMPS version 1 Jan 2000 (20000101) but loaded into LAMMPS " \
        "version 20250204" in r.error()
    r = run(f"plugin load {PLUGIN}\n" + BASE + GOOD_PAIR + "run 0\n", binary=LMP_PLAIN, sanitize=False)
    assert r.rc == 0 and r.error() is None


def test_plugin_built_with_other_settings_refuses_to_load():
    # integer sizes and OpenMP change LAMMPS's class layout as a version does: the plugin
    # built without OpenMP, and the package's 64-bit-ID objects as a plugin, each refuse lmp_plain
    # (smallbig, OpenMP) and name the build option to change
    r = run(f"plugin load {PLUGIN_NOOMP}\n" + BASE, binary=LMP_PLAIN, sanitize=False)
    assert r.rc != 0
    assert "DLSM plugin was compiled without OpenMP but loaded into a LAMMPS built with it: " \
        "rebuild it with -D BUILD_OMP=on" in r.error()
    r = run(f"plugin load {PLUGIN_BIGBIG}\n" + BASE, binary=LMP_PLAIN, sanitize=False)
    assert r.rc != 0
    assert "DLSM plugin was compiled with LAMMPS_SIZES bigbig but loaded into a LAMMPS built with " \
        "smallbig: rebuild it with -D LAMMPS_SIZES=smallbig" in r.error()


def test_restart_without_the_package():
    # a restart file of a DLSM run read by a LAMMPS without the package names the missing style
    r = run(BASE + GOOD_PAIR + "timestep 0.01\nrun 0\nwrite_restart dlsm.restart\n")
    assert r.rc == 0
    r2 = run("read_restart dlsm.restart\n", binary=LMP_PLAIN, workdir=r.workdir, sanitize=False)
    assert r2.rc != 0 and "Unrecognized pair style 'dlsm'" in r2.error(), r2.output[-1500:]


@pytest.mark.parametrize("newton", ["on", "off"])
def test_newton_settings(newton):
    # bonds to ghosts are computed on both ranks and act on owned atoms only, so the pair style
    # supports newton on and off alike: same forces to round-off on 2 ranks
    script = BASE.replace("units lj", f"units lj\nnewton {newton}") + GOOD_PAIR + """
timestep 0.01
run 0
displace_atoms all random 0.01 0.01 0.01 4928 units box
variable fx2 atom fx*fx+fy*fy+fz*fz
compute fs all reduce sum v_fx2
thermo_style custom step pe c_fs
run 0
print "RESULT pe $(pe:%.16e)"
print "RESULT f2 $(c_fs:%.16e)"
"""
    r = run(script, np=2)
    ref = run(script.replace(f"newton {newton}", "newton on"), np=1)
    assert r.rc == 0 and ref.rc == 0
    assert abs(r["pe"] / ref["pe"] - 1) < 1e-12 and abs(r["f2"] / ref["f2"] - 1) < 1e-12


# potential files with one fault each: the error names the file, the line and the field
HEADER = "# DATE: 2026-12-16 UNITS: si CONTRIBUTOR: test\n# name E nu density Un d0\n"
BAD_FILES = {
    "missing column": ("good 1.0e9 0.2 2.0e3 1.0e-6 1.0e-3\nrock 1.0e9 0.2 2.0e3 1.0e-6\n",
                       "bad.dlsm line 4: expected 6 or 7 words (name E nu density Un d0 [scaling]), got 5"),
    "extra column": ("rock 1.0e9 0.2 2.0e3 1.0e-6 1.0e-3 energy 7\n", "line 3: expected 6 or 7 words"),
    "unknown scaling": ("rock 1.0e9 0.2 2.0e3 1.0e-6 1.0e-3 linear\n",
                        "line 3: scaling must be strain or energy, got linear"),
    "scaling of an absolute Un": ("rock 1.0e9 0.2 2.0e3 1.0e-6 0 energy\n",
                                  "line 3: scaling energy needs d0 > 0 (d0 = 0: Un is absolute "
                                  "and does not scale)"),
    "word for a number": ("rock 1.0e9 0.2 heavy 1.0e-6 1.0e-3\n",
                          "bad.dlsm line 3: density is not a number: heavy"),
    "nan": ("rock 1.0e9 0.2 2.0e3 nan 1.0e-3\n", "line 3: Un is not a number: nan"),
    "overflow": ("rock 1.0e999 0.2 2.0e3 1.0e-6 1.0e-3\n", "line 3: E is not finite: 1.0e999"),
    "negative Un": ("rock 1.0e9 0.2 2.0e3 -1.0e-6 1.0e-3\n",
                    "line 3: Un must be >= 0 (0: never breaks), got -1.0e-6"),
    "negative density": ("rock 1.0e9 0.2 -2.0e3 1.0e-6 1.0e-3\n", "line 3: density must be > 0, got -2.0e3"),
    "negative d0": ("rock 1.0e9 0.2 2.0e3 1.0e-6 -1\n", "line 3: d0 must be >= 0 (0: Un is absolute), got -1"),
    "nu out of range": ("rock 1.0e9 0.5 2.0e3 1.0e-6 1.0e-3\n", "line 3: nu must be in (-1, 0.5), got 0.5"),
    "zero E": ("rock 0 0.2 2.0e3 1.0e-6 1.0e-3\n", "line 3: E must be > 0, got 0"),
    "duplicate name": ("rock 1.0e9 0.2 2.0e3 1.0e-6 1.0e-3\n# again\nrock 2.0e9 0.2 2.0e3 1.0e-6 1.0e-3\n",
                       "bad.dlsm line 5: material rock is already defined on line 3"),
}


@pytest.mark.parametrize("name", sorted(BAD_FILES))
def test_bad_potential_file(name):
    body, message = BAD_FILES[name]
    r = run(BASE.replace("units lj", "units si") + "pair_style dlsm 1.5\npair_coeff * * bad.dlsm rock rock\n",
            files={"bad.dlsm": HEADER + body})
    assert r.rc != 0 and message in (r.error() or ""), f"{name}: {r.error()}"


def test_unbreakable_material_is_warned_of():
    # a material without a strength (Un = 0, e.g. one not calibrated yet): a run with it never
    # breaks a bond, and the set-up says so once per material
    r = run(BASE.replace("units lj", "units si") + "pair_style dlsm 1.5\n"
            "pair_coeff * * soft.dlsm plate plate\n",
            files={"soft.dlsm": HEADER + "plate 35.0e9 0.21 2.45e3 0.0 0.0\n"})
    assert r.output.count("WARNING: Pair coeff dlsm: material plate in") == 1
    assert "has Un = 0: its bonds never break (give it a strength to model fracture)" in r.output
    r = run(BASE.replace("units lj", "units si") + "pair_style dlsm 1.5\n"
            f"pair_coeff * * {ROOT}/potentials/rock.dlsm johnstone johnstone\n")
    assert "never break" not in r.output


SMALL_SI = """
units si
atom_modify map array
boundary s s s
lattice sc 1.0e-4
region box block 0 6 0 6 0 6
create_box 1 box
create_atoms 1 box
mass 1 2.0e-9
pair_style dlsm 1.5e-4
pair_coeff * * 1.0e9 0.2 none
"""


def test_skin_far_beyond_rbond_is_warned_of():
    # units si keeps LAMMPS's default skin of 1 mm: with 0.1 mm particles (rbond 0.15 mm) the
    # set-up's list and the ghost atoms grow like (1 + skin / rbond)^3, ((1 + 6.67) / 1.5)^3 =
    # 134 times those of a skin of rbond / 2; said once, at the first run
    r = run_ok(SMALL_SI + "run 0\nrun 0\n")
    assert r.output.count("WARNING: Pair style dlsm: neighbor skin 0.001 is 6.67 times rbond") == 1
    assert "grow like (1 + skin / rbond)^3, 134 times those of a skin of rbond / 2" in r.output
    assert "LAMMPS's default skin in units si is 0.001 m" in r.output
    r = run_ok(SMALL_SI + "neighbor 7.5e-5 bin\nrun 0\n")
    assert "neighbor skin" not in r.output


def test_missing_potential_file_is_named():
    r = run(BASE.replace("units lj", "units si") + "pair_style dlsm 1.5\n"
            "pair_coeff * * nowhere.dlsm rock rock\n")
    assert "cannot open potential file nowhere.dlsm" in (r.error() or "")


CRACK_CASES = {
    "zero-length segment": ("dlsm_crack segment 1 1 1 1", "the two end points are the same point", BASE2D),
    "zero-area rect": ("dlsm_crack rect 1 1 1 1 0 0 2 0 0", "the edge vectors span no area (zero or parallel)",
                       BASE),
    "rect without extent": ("dlsm_crack rect 1 1 1 0 0 0 0 1 0", "the edge vectors span no area", BASE),
    # N far beyond the coordinates given (3 N overflowed an int and was allocated)
    "huge polygon": ("dlsm_crack polygon 1000000000 0 0 0 1 0 0 0 1 0",
                     "polygon: 1000000000 vertices need 3000000000 coordinates, got 9", BASE),
}


@pytest.mark.parametrize("name", sorted(CRACK_CASES))
def test_crack_without_extent(name):
    line, message, base = CRACK_CASES[name]
    r = run(base + GOOD_PAIR + "timestep 0.01\nrun 0\n" + line + "\n")
    assert r.rc != 0 and message in (r.error() or ""), f"{name}: {r.error()}"


def test_bond_longer_than_the_ghost_cutoff():
    # one unbreakable bond on one rank, its end moved to the far side of the periodic box:
    # one end sees the other's periodic image, the other its owned copy, 5.9 mm apart
    # (ghost cutoff 2.5 mm); the bond's force would be applied twice or not at all
    from test_robustness import TWO_ACROSS
    r = run(TWO_ACROSS.format(un="none") + """timestep 1.0e-9
run 0
set atom 2 x 0.0099
run 0
""")
    assert "intact bond of atoms 2 and 1 is longer than the ghost cutoff across a periodic boundary" \
        in (r.error() or ""), r.output[-1500:]


MINIMIZE_SI = """
units si
atom_modify map array
boundary s s s
lattice sc 0.001
region box block 0 4 0 4 0 4
create_box 1 box
create_atoms 1 box
mass 1 2.5e-6
pair_style dlsm 0.0015
pair_coeff * * 10.0e9 0.2 none
neighbor 0.0005 bin
run 0
displace_atoms all random 1e-5 1e-5 1e-5 123 units box
{dmax}
minimize 0 1e-12 100 1000
"""


def test_minimize_with_the_default_dmax_in_si_names_min_modify():
    """The trap of issue 18: 1 mm particles in units si, minimized with LAMMPS's default step
    limit dmax 0.1 (m): the first line search moves atoms beyond their partners' ghost atoms.
    The error names min_modify dmax, not the ghost cutoff; with dmax a hundredth of the
    particle size the same minimization runs."""
    r = run(MINIMIZE_SI.format(dmax=""), np=2)
    assert ("is longer than the ghost cutoff 0.002 during minimize: the minimizer moved atoms "
            "farther than a bond in one step; limit its steps with min_modify dmax") in (r.error() or "")
    assert "comm_modify cutoff" not in r.error()
    run_ok(MINIMIZE_SI.format(dmax="min_modify dmax 1.0e-5"), np=2)


def test_damping_moved_atoms_is_warned_of():
    """The trap of issue 18: platen particles moved by fix move inside the fix dlsm/damp group
    read a load up to (1 + chi) times too high. Warned of with the count and the fix; not when
    the damping group leaves them out."""
    base = BASE + GOOD_PAIR + """
region top block INF INF 2.5 INF INF INF
group top region top
group mobile subtract all top
fix 1 mobile nve
fix pull top move linear 0 0 0.001 units box
timestep 0.01
"""
    r = run_ok(base + "fix d all dlsm/damp 0.7\nrun 5\n")
    assert ("Fix dlsm/damp: 16 atoms of its group are moved by fix pull (style move), which "
            "ignores their forces") in r.output
    r = run_ok(base + "fix d mobile dlsm/damp 0.7\nrun 5\n")
    assert "moved by fix" not in r.output


def test_old_compute_names_are_the_same_styles():
    """compute dlsm/strain/atom and dlsm/damage/atom (LAMMPS's names for per-atom computes) and
    their old names dlsm/strain and dlsm/damage give the same values, bit for bit."""
    r = run_ok(BASE + """pair_style dlsm 1.5
pair_coeff * * 1.0 0.2 0.02
compute e1 all dlsm/strain/atom
compute e2 all dlsm/strain
compute d1 all dlsm/damage/atom
compute d2 all dlsm/damage
run 0
displace_atoms all random 0.03 0.03 0.03 881 units box
run 0
variable de atom abs(c_e1[1]-c_e2[1])+abs(c_e1[4]-c_e2[4])+abs(c_d1-c_d2)
variable dd atom c_d1
compute maxdiff all reduce max v_de
compute maxd all reduce max v_dd
thermo_style custom step c_maxdiff c_maxd
run 0
print "RESULT diff $(c_maxdiff:%.17g)"
print "RESULT damage $(c_maxd:%.17g)"
""")
    assert r["diff"] == 0.0 and r["damage"] > 0.0
