"""Bond bookkeeping across MPI ranks, restarts and the plugin build.

A notched block is torn apart while it drifts through a periodic box, so bonds break across
processor boundaries and atoms migrate between ranks. The same run on 1, 2 and 4 ranks, a run
split by write_restart/read_restart, and the plugin loaded into a LAMMPS without the styles
must agree: the broken-bond count exactly, energies and positions to 1e-9 relative (the runs
differ only in the order of floating-point sums).
"""
import re

import numpy as np
import pytest

from lmp import LMP_PLAIN, PLUGIN, run_ok

SETUP = """
units lj
atom_modify map array
boundary p s p
lattice sc 1.0
region box block 0 16 0 10 0 4
create_box 1 box
create_atoms 1 box
region notch block 7.6 8.4 INF 3.5 INF INF
delete_atoms region notch
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * 2.5 0.19 0.004
compute b all pair dlsm
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
region top block INF INF 5 INF INF INF
group top region top
group bottom subtract all top
velocity top set 0.6 0.03 0 units box
velocity bottom set 0.6 -0.03 0 units box
"""

RUN = """
fix 1 all nve
timestep 0.05
thermo_style custom step pe ke press c_b[1] c_b[2]
thermo_modify norm no
thermo 100
run {n}
"""

REPORT = """
print "RESULT pe $(pe:%.16e)"
print "RESULT ke $(ke:%.16e)"
print "RESULT intact $(c_b[1]:%.1f)"
print "RESULT broken $(c_b[2]:%.1f)"
print "RESULT press $(press:%.16e)"
write_dump all custom final.dump id xu yu zu vx vy vz modify sort id format float %.16e
"""

NSTEPS = 300


def positions(r):
    """Final unwrapped positions and velocities, ordered by position: atom IDs from
    create_atoms depend on the number of ranks, so atoms are matched by where they are."""
    p = np.loadtxt(r.workdir / "final.dump", skiprows=9)[:, 1:]
    key = np.round(p[:, :3], 6)
    return p[np.lexsort((key[:, 2], key[:, 1], key[:, 0]))]


def assert_same(a, b, tol=1e-9):
    assert a["broken"] == b["broken"] and a["intact"] == b["intact"]
    for k in ("pe", "ke"):
        assert abs(a[k] - b[k]) <= tol * abs(a[k]), f"{k}: {a[k]} vs {b[k]}"
    pa, pb = positions(a), positions(b)
    assert pa.shape == pb.shape
    assert np.max(np.abs(pa[:, :3] - pb[:, :3])) <= tol * 16      # box length 16
    assert np.max(np.abs(pa[:, 3:] - pb[:, 3:])) <= tol * 0.6     # drift speed 0.6


@pytest.fixture(scope="module")
def serial():
    return run_ok(SETUP + RUN.format(n=NSTEPS) + REPORT)


def test_fracture_happens(serial):
    assert serial["broken"] > 20    # the crack runs: bonds break across the notch plane
    assert serial["intact"] > 10 * serial["broken"]


@pytest.mark.parametrize("np_", [2, 4])
def test_same_on_more_ranks(serial, np_):
    r = run_ok(SETUP + RUN.format(n=NSTEPS) + REPORT, np=np_)
    assert "atoms" in r.output
    assert_same(serial, r)


@pytest.mark.parametrize("np_write,np_read", [(1, 1), (2, 4), (2, 1)])
def test_restart_equals_straight_run(serial, np_write, np_read):
    first = run_ok(SETUP + RUN.format(n=NSTEPS // 2) + "write_restart half.restart\n", np=np_write)
    r = run_ok("read_restart half.restart\n" + "compute b all pair dlsm\n"
               "neighbor 0.3 bin\nneigh_modify every 1 delay 0 check yes\n"
               + RUN.format(n=NSTEPS // 2) + REPORT,
               np=np_read, workdir=first.workdir)
    assert_same(serial, r)


@pytest.mark.parametrize("keywords", ["surface mirror", "surface mirror surface/exclude low",
                                      "shear conservative"])
def test_options_through_ranks_restarts_and_threads(serial, keywords):
    # the surface correction (free y faces and a notch: many corrected bonds; with the bottom
    # row as a loaded face, whose group comes back from the restart file), and the
    # conservative shear force: 4 ranks, a restart read on another rank count and 2 threads
    # agree with the serial run to 1e-9; the option changes the run
    setup = SETUP.replace("pair_style dlsm 1.5\n", "region low block INF INF INF 0.5 INF INF\n"
                          f"group low region low\npair_style dlsm 1.5 {keywords}\n")
    one = run_ok(setup + RUN.format(n=NSTEPS) + REPORT)
    assert one["broken"] > 20
    assert abs(one["pe"] - serial["pe"]) > 1e-6 * abs(serial["pe"])
    assert_same(one, run_ok(setup + RUN.format(n=NSTEPS) + REPORT, np=4))
    first = run_ok(setup + RUN.format(n=NSTEPS // 2) + "write_restart half.restart\n", np=2)
    resumed = run_ok("read_restart half.restart\n" + "compute b all pair dlsm\n"
                     "neighbor 0.3 bin\nneigh_modify every 1 delay 0 check yes\n"
                     + RUN.format(n=NSTEPS // 2) + REPORT, workdir=first.workdir)
    assert_same(one, resumed)    # (so the setting came back from the file: it changes the run)
    assert_same(one, run_ok(omp(setup + RUN.format(n=NSTEPS) + REPORT, 2)))


# a crack that grows over many steps: an edge crack (dlsm_crack) in a slab whose top and
# bottom rows are pulled apart; it starts near step 450 and crosses the slab by step 1300
GROWING_CRACK = """
units lj
atom_modify map array
boundary s s p
lattice sc 1.0
region box block 0 24 0 12 0 3
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * 2.5 0.19 0.015
region top block INF INF 11.5 INF INF INF
region bot block INF INF INF 0.5 INF INF
group top region top
group bot region bot
group edges union top bot
group mobile subtract all edges
timestep 0.05
run 0
dlsm_crack segment -1 6.5 6 6.5
"""

GROW = """
compute b all pair dlsm
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
fix 1 mobile nve
fix 2 top move linear 0 0.002 0
fix 3 bot move linear 0 -0.002 0
thermo_style custom step pe ke press c_b[1] c_b[2]
thermo_modify norm no
thermo 200
"""

GROW_STEPS = 1400
RESTART_EVERY = 200


@pytest.fixture(scope="module")
def growing_serial():
    return run_ok(GROWING_CRACK + GROW + f"run {GROW_STEPS}\n" + REPORT)


@pytest.fixture(scope="module")
def restart_files():
    """The same run on 2 ranks, writing restart files every 200 steps, and the broken-bond
    count at each of them."""
    r = run_ok(GROWING_CRACK + GROW + f"restart {RESTART_EVERY} crack.*.restart\n"
               f'fix pb all print {RESTART_EVERY} "$(step) $(c_b[2])" file broken.txt screen no\n'
               f"run {GROW_STEPS}\n" + REPORT, np=2)
    step, broken = np.loadtxt(r.workdir / "broken.txt", skiprows=1, ndmin=2).T
    return r, dict(zip(step.astype(int), broken))


def test_restarts_are_mid_crack(growing_serial, restart_files):
    # the chosen restart points lie while the crack grows: more bonds break after each
    _, broken = restart_files
    assert broken[400] < broken[600] < broken[800] < broken[1000] < growing_serial["broken"]


@pytest.mark.parametrize("step", [600, 800, 1000])
@pytest.mark.parametrize("np_read", [1, 4])
def test_resume_mid_crack(growing_serial, restart_files, step, np_read):
    # stopped at any point of the growing crack (written on 2 ranks) and resumed on 1 or 4
    # ranks (the fixes defined again, as a user does; fix move resumes its motion from the
    # restart file), the run ends as the straight serial run does, and no bond is lost or made
    first, _ = restart_files
    r = run_ok(f"read_restart crack.{step}.restart\n" + GROW + f"run {GROW_STEPS - step}\n" + REPORT,
               np=np_read, workdir=first.workdir)
    assert r["intact"] + r["broken"] == growing_serial["intact"] + growing_serial["broken"]
    assert_same(growing_serial, r)


@pytest.mark.parametrize("np_read", [1, 4])
def test_irregular_packing_resumes_mid_crack(np_read):
    # particles displaced off the lattice before the bonds are made have as many distinct
    # reference vectors as bonds: the bond store keeps them per bond instead of as a table
    # of lattice directions; that storage migrates and restarts exactly as well
    setup = GROWING_CRACK.replace("mass 1 1.0", "mass 1 1.0\ndisplace_atoms all random 0.05 0.05 0 8123 units box")
    straight = run_ok(setup + GROW + "run 1000\n" + REPORT)
    assert "reference vectors stored per bond" in straight.output
    first = run_ok(setup + GROW + "run 600\nwrite_restart irr.restart\n", np=2)
    r = run_ok("read_restart irr.restart\n" + GROW + "run 400\n" + REPORT, np=np_read, workdir=first.workdir)
    assert straight["broken"] > 100
    assert_same(straight, r)


def test_lattice_uses_the_direction_table(growing_serial):
    # the sc lattice with rbond 1.5 a has 18 bond directions
    assert "reference vectors stored as a table of 18 lattice directions" in growing_serial.output


def test_step_by_step_runs_equal_one_run(growing_serial):
    # every run command starts from a fresh set-up: the strain fits' kept reference part
    # (A^-1, refreshed only when a bond of the atom breaks) and the bonds that just broke are
    # rebuilt from scratch. 400 one-step runs through the crack growth must end where one run
    # does, which checks the kept fits against fits made anew at every step.
    r = run_ok(GROWING_CRACK + GROW + "run 500\nvariable k loop 400\nlabel again\nrun 1 post no\n"
               "next k\njump SELF again\n" f"run {GROW_STEPS - 900}\n" + REPORT)
    assert r["broken"] > 500
    assert_same(growing_serial, r)


def test_plugin_matches_builtin(serial):
    r = run_ok(f"plugin load {PLUGIN}\n" + SETUP + RUN.format(n=NSTEPS) + REPORT, binary=LMP_PLAIN)
    assert_same(serial, r, tol=1e-13)


def test_plain_lammps_lacks_the_styles():
    # the plugin test above is meaningful only if lmp_plain does not have the styles built in
    from lmp import run
    r = run(SETUP, binary=LMP_PLAIN)
    assert r.rc != 0 and "Unrecognized pair style 'dlsm'" in r.output


@pytest.mark.parametrize("extra", [
    "atom_modify sort 7 1.0",
    "balance 1.0 shift x 10 1.01\nfix bal all balance 50 1.0 shift x 10 1.01",
])
def test_sorting_and_balancing_keep_bonds_and_results(serial, extra):
    # sorting atoms in memory and moving processor boundaries reorder and migrate atoms and
    # their bonds: the bond count (intact + broken) is conserved and the run is unchanged
    script = SETUP.replace("mass 1 1.0", "mass 1 1.0\n" + extra.split("\n")[0]) \
        if extra.startswith("atom_modify") else SETUP + extra + "\n"
    r = run_ok(script + RUN.format(n=NSTEPS) + REPORT, np=2)
    assert r["intact"] + r["broken"] == serial["intact"] + serial["broken"]
    assert_same(serial, r)


# ---- threads: pair_style dlsm/omp (LAMMPS's OPENMP package)

# the pair style LAMMPS made, as its neighbor-list summary names it (the input echo does not)
OMP_PAIR = "pair dlsm/omp, occasional"


def omp(script, threads, suffix=True):
    """The script on the given number of OpenMP threads per rank: through LAMMPS's suffix
    mechanism (every style with an /omp variant, fix nve/omp too), or with only the package's
    styles renamed (pair dlsm/omp, the compute that names it, fix dlsm/damp/omp)."""
    head = f"package omp {threads}\n"
    if suffix:
        return head + "suffix omp\n" + script
    return head + script.replace("pair_style dlsm 1.5", "pair_style dlsm/omp 1.5") \
        .replace("compute b all pair dlsm", "compute b all pair dlsm/omp") \
        .replace(" dlsm/damp ", " dlsm/damp/omp ")


def test_one_thread_is_the_serial_style(growing_serial):
    # one thread: the same sums in the same order (fits that need a new entry of the shared
    # table get it in a second visit, with the same bits), so the same run bit for bit
    r = run_ok(omp(GROWING_CRACK + GROW + f"run {GROW_STEPS}\n" + REPORT, 1, suffix=False))
    assert OMP_PAIR in r.output
    assert r.results == growing_serial.results    # pe, ke, press (16 digits), intact, broken
    assert np.array_equal(positions(r), positions(growing_serial))


@pytest.mark.parametrize("np_", [1, 2])
def test_two_threads_equal_serial(growing_serial, np_):
    # two threads sum an atom's force from its own thread's bonds and from the partner's
    # thread: the runs differ in the order of floating-point sums only, as MPI decompositions
    # do (the 1e-9 of assert_same), and every bond breaks as in the serial run
    r = run_ok(omp(GROWING_CRACK + GROW + f"run {GROW_STEPS}\n" + REPORT, 2), np=np_)
    assert OMP_PAIR in r.output
    assert_same(growing_serial, r)
    # the virial, tallied per thread and summed by the OPENMP package
    assert abs(r["press"] - growing_serial["press"]) <= 1e-9 * abs(growing_serial["press"])


def test_strain_compute_on_threads():
    # with k_s = 0 (nu = 1/4) the force pass needs no strain, so compute dlsm/strain runs the
    # strain pass itself: under dlsm/omp the threaded one (fits deferred and made on one thread).
    # Two threads give the serial style's strains to the round-off of the positions (1e-9 of the
    # largest strain), with the same bonds broken
    script = GROWING_CRACK.replace("2.5 0.19 0.015", "2.5 0.25 0.015") + GROW + \
        "compute eps all dlsm/strain\nrun 1000\n" + REPORT + \
        "write_dump all custom strain.dump id c_eps[*] modify sort id format float %.17e\n"
    serial = run_ok(script)
    threads = run_ok(omp(script, 2))
    assert OMP_PAIR in threads.output
    assert serial["broken"] > 200 and threads["broken"] == serial["broken"]
    a, b = (np.loadtxt(r.workdir / "strain.dump", skiprows=9) for r in (serial, threads))
    assert np.array_equal(a[:, 0], b[:, 0])
    assert np.max(np.abs(a[:, 1:])) > 1e-3
    assert np.max(np.abs(a[:, 1:] - b[:, 1:])) <= 1e-9 * np.max(np.abs(a[:, 1:]))


def test_damped_crack_on_threads():
    # the damped (quasi-static) form of the growing crack: fix dlsm/damp/omp damps each thread's
    # atoms. One thread: the serial run bit for bit, the damping work included; two threads:
    # to 1e-9, as above
    damped = GROWING_CRACK + GROW + "fix damp mobile dlsm/damp 0.3\ninfo fixes\n" + \
        f"run {GROW_STEPS}\n" + REPORT + 'print "RESULT work $(f_damp:%.16e)"\n'
    serial = run_ok(damped)
    assert serial["broken"] > 100 and serial["work"] > 0.0    # energy removed
    one = run_ok(omp(damped, 1, suffix=False))
    two = run_ok(omp(damped, 2))
    for r in (one, two):
        assert OMP_PAIR in r.output
        assert re.search(r"damp, +style = dlsm/damp/omp,", r.output)    # info fixes
    assert one.results == serial.results
    assert np.array_equal(positions(one), positions(serial))
    assert_same(serial, two)
    assert abs(two["work"] - serial["work"]) <= 1e-9 * abs(serial["work"])
