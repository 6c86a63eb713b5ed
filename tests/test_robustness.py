"""Changes between runs and scenes that once gave wrong results without a word: the critical
time step is renewed when what it depends on changes, fix dlsm/damp continues a run exactly,
bond counts stay exact across periodic boundaries, a bond stretched beyond its ultimate value
acts as broken from the first force on, and an atom lost through a boundary is named as lost."""
import re

import numpy as np
import pytest

from lmp import run, run_ok

# an 8^3 simple cubic block, 1 mm particles, E 0.5 GPa, density 1900 kg/m^3 (mass 1.9e-6 kg):
# its critical step is about 1.8e-6 s, so 1e-6 s is a safe step
BLOCK = """
units si
atom_modify map array
boundary s s s
lattice sc 0.001
region box block 0 8 0 8 0 8
create_box 2 box
create_atoms 1 box
mass * 1.9e-6
pair_style dlsm 0.0015
pair_coeff * * 0.5e9 {nu} 1.0e-6
compute b all pair dlsm
thermo_style custom step ke pe c_b[1] c_b[2]
thermo_modify norm no
fix 1 all nve
timestep 1.0e-6
run 0
"""

DTCRIT = re.compile(r"critical time step (\S+) \(highest")


def measured_steps(r):
    return [float(v) for v in DTCRIT.findall(r.output)]


def test_base_step_is_safe():
    r = run_ok(BLOCK.format(nu=0.19) + "run 10\n")
    (dt,) = measured_steps(r)
    # the step of the runs (1e-6 s) is safe, and a tenfold smaller critical step is not
    assert 1.0e-6 < dt < 10 * 1.0e-6


@pytest.mark.parametrize("change", [
    "pair_coeff * * 50.0e9 0.19 1.0e-6",                     # 100 times stiffer: dt / 10
    "mass * 1.9e-8",                                         # 100 times lighter: dt / 10
    "mass 2 1.9e-8\nset group all type 2",                   # the atoms change to a light type
    "pair_style dlsm 0.0015\npair_coeff * * 50.0e9 0.19 1.0e-6",    # a new pair_style line
])
def test_critical_step_renewed_after_a_change(change):
    # each change lowers the critical step tenfold, below the step of the run: the next run
    # must measure it again and refuse, as a first run would
    r = run(BLOCK.format(nu=0.19) + "run 10\n" + change + "\nrun 10\n")
    assert r.rc != 0 and "is above the critical time step" in (r.error() or ""), r.output[-2000:]
    first, second = measured_steps(r)
    assert second == pytest.approx(first / 10, rel=1e-3)


def test_per_atom_mass_change_renews_the_critical_step():
    script = BLOCK.format(nu=0.19).replace("units si", "units si\natom_style sphere") \
        .replace("mass * 1.9e-6", "set group all mass 1.9e-6")
    r = run(script + "run 10\nset group all mass 1.9e-8\nrun 10\n")
    assert r.rc != 0 and "is above the critical time step" in (r.error() or ""), r.output[-2000:]


def test_critical_step_measured_only_when_needed():
    # nothing that it depends on changes: measured once over three runs; a heavier mass
    # measures again (sqrt(4) = 2 times the step) and the run goes on
    r = run_ok(BLOCK.format(nu=0.19) + "run 10\nrun 10\nmass * 7.6e-6\nrun 10\n")
    first, second = measured_steps(r)
    assert second == pytest.approx(2 * first, rel=1e-6)


# --- bonds stretched beyond Un between runs -----------------------------------------------

@pytest.mark.parametrize("nu", [0.25, 0.19])    # k_s = 0, and shear springs on
def test_overstretched_bond_acts_as_broken_from_the_first_force(nu):
    # the interior atom 300 is moved 1 m away: its 18 bonds are far beyond Un = 1 um and must
    # break in the set-up force computation, before they act; every other bond is at rest,
    # so no other bond breaks and no atom moves (kinetic energy at round-off). Before the
    # fix the set-up force of the stretched springs (kn x 1 m) flung the block apart
    r = run_ok(BLOCK.format(nu=nu) + """
group one id 300
displace_atoms one move 1.0 0 0 units box
run 10
print "RESULT broken $(c_b[2])"
print "RESULT ke $(ke:%.16e)"
""")
    assert r["broken"] == 18
    # scale: the energy of one stretched spring at failure, kn Un^2 / 2, is about 1e-9 J
    assert r["ke"] < 1.0e-20


# --- broken-bond counts across periodic boundaries -------------------------------------------

# two particles 1 mm apart, bonded, in a box periodic along x (10 mm); Un as given
TWO_ACROSS = """
units si
atom_modify map array
boundary p f f
region box block 0 0.01 0 0.01 0 0.01
create_box 1 box
create_atoms 1 single 0.004 0.005 0.005
create_atoms 1 single 0.005 0.005 0.005
mass 1 1.0e-6
pair_style dlsm 0.0015 volume 1.0e-9
pair_coeff * * 1.0e9 0.25 {un}
"""

PAIR_ACROSS = TWO_ACROSS.format(un="1.0e-5") + """compute b all pair dlsm
thermo_style custom step c_b[1] c_b[2]
timestep 1.0e-9
run 0
set atom 2 x 0.0058
run 1
print "RESULT broken1 $(c_b[2])"
print "RESULT intact1 $(c_b[1])"
set atom 2 x 0.0099
run 0
print "RESULT broken2 $(c_b[2])"
print "RESULT intact2 $(c_b[1])"
"""


def test_broken_bond_counted_once_across_a_periodic_boundary():
    # one bond, broken, then one end moved near the far side of the periodic box: one end sees
    # the other's periodic image, the other its owned copy; the count stays 1 (was 0.5)
    r = run_ok(PAIR_ACROSS)
    assert (r["intact1"], r["broken1"]) == (0, 1)
    assert (r["intact2"], r["broken2"]) == (0, 1)


def test_bond_counts_conserved_in_a_periodic_fragmentation():
    # the explosion of tests/test_extreme.py in a periodic box: fragments cross the boundaries
    # many times; intact + broken stays 1440 at every output and all end broken (was 1305)
    from test_extreme import BLAST
    script = BLAST.format(bnd="p p p", lost="").replace("thermo_style", "thermo 100\nthermo_style")
    r = run_ok(script)
    rows = [line.split() for line in r.output.splitlines()
            if re.match(r"^\s+\d+\s+216\s", line)]
    assert len(rows) > 20
    for row in rows:
        intact, broken = float(row[4]), float(row[5])
        assert intact + broken == 1440 and broken == int(broken)
    assert r["broken"] == 1440


# --- an atom lost through a non-periodic boundary ----------------------------------------------

def test_lost_atom_is_named_as_lost():
    # unbreakable bonds, one atom shot out of an 'f' box in one step (1 cm): LAMMPS drops it,
    # and the message must say it is lost, not send the user to the ghost cutoff
    r = run(BLOCK.format(nu=0.19).replace("boundary s s s", "boundary f f f")
            .replace("1.0e-6\ncompute", "none\ncompute") + """
group one id 8
velocity one set 1.0e4 0 0 units box
run 100
""")
    err = r.error() or ""
    # (its unbreakable bonds drag some neighbours out with it)
    assert r.rc != 0 and re.search(r"is lost: \d+ of 512 atoms are gone", err), r.output[-2000:]


def test_partner_beyond_the_ghost_cutoff_is_named_so():
    # unbreakable bonds on 2 ranks, one atom of the +x face shot out in one step (1 cm): the
    # box grows, its partners end on the other rank beyond the ghost cutoff. The message says
    # the bond is longer than the cutoff and that the run may be unstable, not that the
    # partner was deleted or lost
    r = run(BLOCK.format(nu=0.19).replace("1.0e-6\ncompute", "none\ncompute") + """
group one id 8
velocity one set 1.0e4 0 0 units box
run 100
""", np=2)
    err = r.error() or ""
    assert r.rc != 0 and re.search(r"intact bond of atoms \d+ and \d+ is longer than the ghost "
                                   r"cutoff", err) and "the run is unstable" in err, r.output[-2000:]


# --- fix dlsm/damp across run boundaries and restarts -----------------------------------------

# a notched block pulled apart at its top and bottom rows, damped, cracking (about 450 bonds
# break in 600 steps). Atom sorting off and shrink-wrapped boundaries: LAMMPS's own set-up of a
# run then leaves the atom order and coordinates as they are, so on one rank a continued run
# can be compared bit for bit
DAMPED = """
units lj
atom_modify map array sort 0 0.0
boundary s s s
lattice sc 1.0
region box block 0 12 0 8 0 3
create_box 1 box
create_atoms 1 box
region notch block 5.6 6.4 INF 2.5 INF INF
delete_atoms region notch
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * 2.5 0.19 0.01
region top block INF INF 7.5 INF INF INF
region bot block INF INF INF 0.5 INF INF
group top region top
group bot region bot
group mid subtract all top bot
"""

DAMPED_FIXES = """
compute b all pair dlsm
fix 1 mid nve
fix 2 top move linear 0 0.004 0
fix 3 bot move linear 0 -0.004 0
fix 4 mid dlsm/damp 0.7
timestep 0.05
thermo_style custom step pe ke c_b[1] c_b[2] f_4
thermo_modify norm no
thermo 100
"""

DAMPED_REPORT = """
print "RESULT broken $(c_b[2])"
print "RESULT ke $(ke:%.17g)"
print "RESULT pe $(pe:%.17g)"
print "RESULT W $(f_4:%.17g)"
write_dump all custom final.dump id x y z vx vy vz modify sort id format float %.17g
"""


def atom_lines(r):
    return (r.workdir / "final.dump").read_text().splitlines()[9:]


def damped_runs(np_):
    """The straight 600-step run (writing a restart file at step 300), the same as run 300;
    run 300, and a new LAMMPS resuming from the restart file of step 300."""
    straight = run_ok(DAMPED + DAMPED_FIXES + "restart 300 r\nrun 600\n" + DAMPED_REPORT, np=np_)
    split = run_ok(DAMPED + DAMPED_FIXES + "run 300\nrun 300\n" + DAMPED_REPORT, np=np_)
    resumed = run_ok("read_restart ../r.300\n" + DAMPED_FIXES + "run 300\n" + DAMPED_REPORT, np=np_,
                     workdir=straight.workdir / "resume")
    return straight, split, resumed


def test_damped_run_continues_bit_for_bit():
    # the set-up of a continued run damps its forces by the directions of the step it
    # continues (the half-step velocities of that step are gone by then): run 300; run 300
    # and a run resumed from a restart file equal run 600 to the last bit, damping work
    # included. Before, the set-up damped by the full-step velocities: ke differed by 1e-3
    straight, split, resumed = damped_runs(1)
    assert straight["broken"] > 100
    for other in (split, resumed):
        assert atom_lines(other) == atom_lines(straight)
        for k in ("broken", "ke", "pe", "W"):
            assert other[k] == straight[k], k


def test_damped_run_continues_on_two_ranks():
    # on two ranks the set-up of a run moves atoms that left their rank's domain at once,
    # not at the next reneighboring, which changes the order of force sums (round-off, also
    # without damping): the runs agree to 1e-9 and break the same bonds
    straight, split, resumed = damped_runs(2)
    for other in (split, resumed):
        assert other["broken"] == straight["broken"]
        for k in ("ke", "pe", "W"):
            assert other[k] == pytest.approx(straight[k], rel=1e-9), k
        a = np.array([[float(v) for v in line.split()] for line in atom_lines(straight)])
        b = np.array([[float(v) for v in line.split()] for line in atom_lines(other)])
        assert np.max(np.abs(a[:, 1:4] - b[:, 1:4])) < 1e-9 * 12


# --- the examples' logs -----------------------------------------------------------------------

def test_examples_flush_their_thermo_output():
    # a long example run that is killed (SIGKILL, a queue's time limit) keeps the thermo
    # history it printed: each example input sets thermo_modify flush yes after its last
    # thermo_style (which resets thermo_modify), so LAMMPS writes each thermo line at once
    from lmp import ROOT
    inputs = sorted((ROOT / "examples").glob("*/in.*"))
    assert len(inputs) >= 4
    for path in inputs:
        lines = [line.split("#")[0].split() for line in path.read_text().splitlines()]
        styles = [k for k, w in enumerate(lines) if w[:1] == ["thermo_style"]]
        if not styles:
            continue
        flushed = [k for k, w in enumerate(lines) if w[:1] == ["thermo_modify"] and
                   any(w[i] == "flush" and w[i + 1] == "yes" for i in range(len(w) - 1))]
        assert flushed and max(flushed) > max(styles), path
