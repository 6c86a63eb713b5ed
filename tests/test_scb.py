"""Regression of the main example, examples/scb/in.scb, at its default resolution (2 mm
particles, 8780 particles): its default loading (the static start and adaptive loading, about
6 s on 2 ranks) and the constant-speed loading it keeps (`-var adapt no`, about 30 s).

Facts asserted: the material of potentials/rock.dlsm was calibrated (examples/scb/calibrate.py,
at constant speed) so that the mode I peak load equals the mean of the paper's Table 3 beta = 0
rows, 199.5 N, to 1 %; the constant-speed run must reproduce it within 10 % (the peak at 2 mm
is bimodal under round-off-level perturbations: 185 or 201 N), and the default run's elastic
response, first break and peak are the constant-speed run's (test_static_start). A mode I test breaks the specimen along its symmetry plane: the damaged particles lie
within a few particles of x = 0 and the crack runs from the notch tip most of the way to the pin.
The notch inclined at 54 degrees (mode II, `-var beta 54`) is the digital line of its segment,
and its crack starts at the notch tip and kinks out of the notch's plane.
"""
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

from lmp import ROOT, run, run_ok

sys.path.insert(0, str(ROOT / "tools"))
import dlsm_pattern  # noqa: E402

EXAMPLE = ROOT / "examples" / "scb"
TARGET_N = 1e3 * np.mean([0.187, 0.193, 0.183, 0.235])
D, R, A = 0.002, 0.0475, 0.0164
CONSTANT = "variable adapt index no\n"    # in.scb's constant-speed loading (the calibration's)
FINAL_DUMP = "\nwrite_dump all custom final.dump id x y z c_dmg modify sort id\n"


def in_scb(head=""):
    """in.scb's text with the potentials' path made absolute, after the lines head (index
    variables set there override the input's defaults)."""
    return head + (EXAMPLE / "in.scb").read_text().replace("../../potentials",
                                                          str(ROOT / "potentials"))


@pytest.fixture(scope="module")
def scb(tmp_path_factory):
    """in.scb at constant speed (-var adapt no), with the README's plot of its curve."""
    work = tmp_path_factory.mktemp("scb")
    for f in ("in.scb", "plot_scb.py"):
        shutil.copy(EXAMPLE / f, work / f)
    r = run_ok(in_scb(CONSTANT) + FINAL_DUMP, np=2, workdir=work, timeout=1200)
    # the plot is the README's second command (Debian's python3 has matplotlib)
    subprocess.run(["/usr/bin/python3", "plot_scb.py", "scb_load.txt", "scb_load.png"], cwd=work,
                   check=True)
    return r


def test_peak_load_matches_table3(scb):
    # the calibration's loading (constant speed); at 2 mm the peak is bimodal under round-off-level perturbations (185.4 or 200.6 N over
    # five 1e-9 d perturbations, examples/scb/README.md): 10 % around the target covers both
    # branches, and no more
    assert abs(scb["Peak load"] / TARGET_N - 1) < 0.10, scb["Peak load"]


def test_outputs_written(scb):
    disp, load, broken = np.loadtxt(scb.workdir / "scb_load.txt", unpack=True)
    assert disp[0] == 0.0 and np.all(np.diff(disp) > 0)
    assert broken[-1] > broken[0]
    assert abs(load.max() - scb["Peak load"]) < 1e-3 * scb["Peak load"]
    assert (scb.workdir / "scb_load.png").stat().st_size > 1000
    assert list(scb.workdir.glob("dump.scb.*"))


def test_a_run_cut_short_by_nmax_says_so(scb, tmp_path):
    """A pin slowed by the user needs more steps than the default nmax; a run that ends there
    before the load has fallen to a quarter of its peak says that its peak is that of an
    unfinished test, and the drivers' run_scb (calibration, ensembles) refuses the number. The
    default run, which fails within nmax, does not say it, and run_scb returns its peak (the
    log's echo of the input's warning command, with the same words, is not the warning: it
    once made run_scb refuse every run)."""
    assert not re.search(r"has not failed after nmax = \d+ steps", scb.output)
    sys.path.insert(0, str(EXAMPLE))
    import calibrate
    lmp, pot = ROOT / "build" / "lmp", ROOT / "potentials" / "rock.dlsm"
    with pytest.raises(RuntimeError, match="unfinished test"):
        calibrate.run_scb(lmp, 1, {"nmax": 1000, "potfile": pot}, tmp_path)
    log = (tmp_path / "log.lammps").read_text()
    assert "has not failed after nmax = 1000 steps" in log
    done = tmp_path / "done"
    done.mkdir()
    peak, log = calibrate.run_scb(lmp, 1, {"potfile": pot, "adapt": "yes", "ustatic": 0.9}, done)
    assert "the specimen has not failed after nmax" in log    # the echo
    assert peak == float(re.findall(r"^Peak load: (\S+)", log, re.M)[-1]) and peak > 100


@pytest.mark.parametrize("loading", ["scb", "scb_static"])
def test_mode_one_crack_path(loading, request):
    """Both loadings break the specimen along its symmetry plane from the notch tip."""
    data = np.loadtxt(request.getfixturevalue(loading).workdir / "final.dump", skiprows=9)
    x, y, dmg = data[:, 1], data[:, 2], data[:, 4]
    cracked = dmg >= 0.25
    assert cracked.sum() > 20
    assert np.mean(np.abs(x[cracked]) <= 3 * D) > 0.9
    assert y[cracked].min() < A + 2 * D                 # starts at the notch tip
    assert y[cracked].max() > A + 0.6 * (R - A)         # runs most of the ligament


VFAST, VNEAR, UFAST, NADAPT = 0.01, 0.0025, 0.8, 100    # in.scb's adaptive loading, README


def adaptive_run(tmp_path_factory, name, extra=""):
    """in.scb at 2 mm on 2 ranks with adaptive loading at the speeds above, without the static
    start (and extra lines)."""
    work = tmp_path_factory.mktemp(name)
    head = (f"variable adapt index yes\nvariable ustatic index 0\nvariable vfast index {VFAST}\n"
            f"variable vnear index {VNEAR}\nvariable ufast index {UFAST}\n"
            f"variable nadapt index {NADAPT}\n" + extra)
    return run_ok(in_scb(head), np=2, workdir=work, timeout=1200)


def first_break(a):
    """The row of a load record (displacement, load, broken bonds) where bonds first broke."""
    return a[np.argmax(a[:, 2] > 0)]


@pytest.fixture(scope="module")
def scb_adaptive(tmp_path_factory):
    return adaptive_run(tmp_path_factory, "scb_adaptive")


def thermo_rows(output):
    """in.scb's thermo lines (step time disp load intact broken ratio vpin) by step; a step
    printed twice (the end of one segment and the start of the next, after the commands
    between them) keeps the second."""
    rows = {}
    for line in output.splitlines():
        f = line.split()
        try:
            if len(f) == 8 and f[0].isdigit():
                rows[int(f[0])] = [float(v) for v in f]
        except ValueError:    # a line of another kind
            pass
    return rows


def test_adaptive_loading(scb, scb_adaptive):
    """-var adapt yes: after each segment of NADAPT steps the pin's speed is 0 if bonds broke
    in it, else VFAST while the load ratio (compute pair dlsm's 6th value) is below UFAST, else
    VNEAR: checked on every segment of the run from its thermo lines. The loading does not
    change the response before the first break: over the last tenth of the load before it the
    load at a displacement is the constant-speed run's within 0.5 % (the pin's start and its
    change of speed ring, 15 % at a tenth of that load, 1 % at 0.8 of it, damped away by the
    first break: measured 0.4 %), the first break comes at its load within 1 %, and the peak
    within 9 % (the two branches of the 2 mm peak, 184-186 and 200 N: the six-seed ranges of
    the README, constant speed [185.6, 200.7] N, adaptive [184.6, 199.8] N, and 183.8 against
    199.9 N, 8.04 %, after the kernels' round-off changed on 2026-12-24), in under a third of
    its steps."""
    rows = thermo_rows(scb_adaptive.output)
    # (the run's last line is printed once, before the commands after its segment: where the
    # run stops at a segment's end, by fix halt or at nmax, its speed is the previous one's)
    ends = sorted(k for k in rows if k % NADAPT == 0 and 0 < k < max(rows))
    assert len(ends) > 50
    speeds = set()
    for prev, k in zip(ends, ends[1:]):
        broke = rows[k][5] > rows[prev][5]
        want = 0.0 if broke else VFAST if rows[k][6] < UFAST else VNEAR
        assert rows[k][7] == pytest.approx(want, rel=1e-12, abs=1e-15), (k, rows[k])
        speeds.add(want)
    assert speeds == {0.0, VFAST, VNEAR}
    slow = np.loadtxt(scb.workdir / "scb_load.txt")
    fast = np.loadtxt(scb_adaptive.workdir / "scb_load.txt")
    fb_slow, fb_fast = first_break(slow), first_break(fast)
    assert abs(fb_fast[1] / fb_slow[1] - 1) < 0.01, (fb_fast, fb_slow)
    elastic = (fast[:, 2] == 0) & (fast[:, 1] > 0.9 * fb_slow[1]) & (fast[:, 0] < fb_slow[0])
    want = np.interp(fast[elastic, 0], slow[:, 0], slow[:, 1])
    assert elastic.sum() > 10
    assert np.abs(fast[elastic, 1] / want - 1).max() < 0.005
    assert abs(scb_adaptive["Peak load"] / scb["Peak load"] - 1) < 0.09
    steps = [max(thermo_rows(r.output)) for r in (scb, scb_adaptive)]
    assert steps[1] < steps[0] / 3, steps


USTATIC = 0.9    # in.scb's static start: the load ratio the elastic response is solved to


@pytest.fixture(scope="module")
def scb_static(tmp_path_factory):
    """in.scb as it is: its default loading, the static start to USTATIC and then the adaptive
    loading at the speeds above (the main example, as cmake/setup.sh runs it)."""
    work = tmp_path_factory.mktemp("scb_static")
    return run_ok(in_scb() + FINAL_DUMP, np=2, workdir=work, timeout=1200)


def test_static_start(scb, scb_static):
    """The default loading (-var ustatic 0.9 with adapt yes): the elastic response solved by a
    minimiser up to the load ratio USTATIC, then loaded adaptively. The static state lies on the constant-speed run's curve (its load at
    its travel within 0.5 %: measured 0.06 %) at the load ratio asked for (within 1 %: the
    geometric nonlinearity of a linear field scaled up, measured 0.2 %); the particles start with
    the velocities of steady loading, so that over the first 200 steps the load stays within 2 %
    of the constant-speed curve (measured 1.0 % on 1 rank; started at rest 3.4 %, and the test
    fails); the
    first segment runs at VNEAR (USTATIC is above UFAST); the first break and the peak are the
    constant-speed run's within 1 % and 12 % (the 2 mm peak's two branches), in under a fifth of
    its steps (cg iterations counted as steps; each is two force evaluations)."""
    m = re.search(r"static start: pin travel (\S+) m, load (\S+) N at the load ratio (\S+)",
                  scb_static.output)
    travel, load0, ratio = (float(v) for v in m.groups())
    slow = np.loadtxt(scb.workdir / "scb_load.txt")
    fast = np.loadtxt(scb_static.workdir / "scb_load.txt")
    assert abs(load0 / np.interp(travel, slow[:, 0], slow[:, 1]) - 1) < 0.005, load0
    assert abs(ratio / USTATIC - 1) < 0.01, ratio
    # the record starts at the static state (written to 7 digits)
    assert fast[0, 0] == pytest.approx(travel, rel=1e-6) and fast[0, 1] == pytest.approx(load0, rel=1e-6)
    start = fast[:11]    # every 20 steps: the first 200
    assert np.all(start[:, 2] == 0)
    assert np.abs(start[:, 1] / np.interp(start[:, 0], slow[:, 0], slow[:, 1]) - 1).max() < 0.02
    rows = thermo_rows(scb_static.output)
    assert rows[0][7] == pytest.approx(VNEAR, rel=1e-12)
    assert abs(first_break(fast)[1] / first_break(slow)[1] - 1) < 0.01
    # a single 2 mm peak is on one of two branches, 178-202 N in every loading's ensemble
    # (README; this run 188.9 N on 2 ranks, the constant-speed one 199.9 N): 12 % covers both
    assert abs(scb_static["Peak load"] / scb["Peak load"] - 1) < 0.12
    steps = [sum(int(n) for n in re.findall(r"^Loop time of \S+ on \d+ procs for (\d+) steps",
                                              r.output, re.M)) for r in (scb, scb_static)]
    assert steps[1] < steps[0] / 5, steps


def test_stopping_sooner_keeps_the_peak(scb_static, tmp_path):
    """-var fstop 0.8: the run stops once the load has fallen below 0.8 of its peak instead of
    a quarter. Up to there it is the default run step for step (same input, ranks and round-
    off), so its peak is the default's to the last digit, in fewer steps (measured 0.83 of
    them at 2 mm: the load falls steadily after the peak); fstop outside (0, 1) is refused."""
    r = run_ok(in_scb("variable fstop index 0.8\n"), np=2, workdir=tmp_path, timeout=1200)
    assert r["Peak load"] == scb_static["Peak load"]
    last = np.loadtxt(tmp_path / "scb_load.txt")[-1]
    assert 0.25 * r["Peak load"] < last[1] < 0.8 * r["Peak load"], last
    steps = [max(thermo_rows(x.output)) for x in (scb_static, r)]
    assert steps[1] < steps[0], steps
    for bad in ("0", "1"):
        b = run(in_scb(f"variable fstop index {bad}\nvariable nmax index 0\n"))
        assert b.rc != 0 and f"fstop = {bad}: expected 0 < fstop < 1" in b.output


def test_static_start_refuses_what_it_cannot_do():
    """ustatic needs adaptive loading, 0 < ustatic < 1 and a material that breaks; a Poisson's
    ratio in the input other than the material's makes the minimised field wrong, which the
    force left once the material is restored shows (above 1e-4 of the first force: nu 0.24 for
    0.25 leaves 3.5e-3; the right one 1e-6; E does not enter: the displacements do not depend
    on it)."""
    script = in_scb("variable nmax index 0\n")
    for head, want in (("variable adapt index no\nvariable ustatic index 0.9\n",
                        "ustatic = 0.9 with adapt = no: expected 0"),
                       ("variable adapt index yes\nvariable ustatic index 1\n",
                        "ustatic = 1 with adapt = yes: expected 0"),
                       ("variable adapt index yes\nvariable ustatic index 0.9\nvariable nu index 0.24\n",
                        "the static start did not converge, or nu = 0.24 is not the Poisson ratio of the material")):
        bad = run(head + script)
        assert bad.rc != 0 and want in bad.output, bad.output[-2000:]
    # a material that never breaks has no load ratio to scale to
    bad = run("variable adapt index yes\nvariable ustatic index 0.9\nvariable potfile index el.dlsm\n"
              "variable material index elastic\n" + script,
              files={"el.dlsm": "elastic 0.5e9 0.25 1.9e3 0 0\n"})
    assert bad.rc != 0 and "ustatic needs a material that breaks" in bad.output, bad.output[-2000:]


BETA = 54    # degrees from the load line: mode II at s/R = 0.5 (Table 3's third angle)


@pytest.fixture(scope="module")
def scb_inclined(tmp_path_factory):
    """in.scb -var beta 54 with its default loading."""
    work = tmp_path_factory.mktemp("scb54")
    return run_ok(in_scb(f"variable beta index {BETA}\n") + FINAL_DUMP, np=2, workdir=work,
                  timeout=1200)


def test_inclined_notch_is_the_digital_line_of_its_segment(scb, scb_inclined):
    """The notch at beta = 54 removes, in each column of particles (x = i d) whose site nearest
    the notch's line y = x cot(beta) lies on the notch (0 <= along <= a), that site: counted
    here from the lattice alone, against the particles the run has fewer than beta = 0's
    specimen (whose notch is the column x = 0 below a)."""
    b = np.radians(BETA)
    layers = round(0.020 / D)
    column = 0
    y = (np.arange(round(R / D)) + 0.5) * D               # the rows' y (lattice origin 0.5)
    for i in range(round(R / D)):
        x = i * D
        off = np.abs(y - x / np.tan(b))
        near = y[off <= off.min() * (1 + 1e-9)]
        along = x * np.sin(b) + near * np.cos(b)
        column += np.sum((along >= 0) & (along <= A))
    straight = round(A / D)                               # beta = 0: rows below a in x = 0
    n0 = int(np.loadtxt(scb.workdir / "final.dump", skiprows=9).shape[0])
    n54 = int(np.loadtxt(scb_inclined.workdir / "final.dump", skiprows=9).shape[0])
    assert n0 + layers * straight - layers * column == n54, (n0, n54, column, straight)


def test_mode_two_crack_kinks_from_the_notch_tip(scb, scb_inclined):
    """Mode II (beta = 54, the default loading): the crack starts at the notch tip (the damaged
    particle nearest to it within 2 d; measured 1.7 d) and kinks out of the notch's plane, by
    70.5 degrees in linear elastic fracture mechanics (maximum tangential stress) and 111 here
    (the median direction of the damaged particles 2 to 6 d from the tip; 108 at constant
    speed): between 45 and 135. The peak is above mode I's at constant speed, as in the
    experiments (P54/P0 1.83, Table 3; measured here 265.1 / 199.9 = 1.33, at constant speed
    268.4 / 200.1: examples/scb/README.md, "Mixed mode", for why it is low)."""
    data = np.loadtxt(scb_inclined.workdir / "final.dump", skiprows=9)
    x, y, dmg = data[:, 1], data[:, 2], data[:, 4]
    b = np.radians(BETA)
    tip = A * np.array([np.sin(b), np.cos(b)])
    cracked = dmg >= 0.25
    r = np.hypot(x[cracked] - tip[0], y[cracked] - tip[1])
    assert cracked.sum() > 20 and r.min() < 2 * D, r.min() / D
    kink, _ = dlsm_pattern.kink_angle(x, y, dmg, tip, 90 - BETA, D)   # from the notch's direction
    assert 45 < kink < 135, kink
    assert scb_inclined["Peak load"] > 1.2 * scb["Peak load"]


def test_geometry_factor_of_the_straight_crack_against_isrm():
    """examples/scb/sif_scb.py: Y_I of the SCB (a/R 0.345, S/2R 0.5) from an elastic run at
    1 mm and tools/dlsm_sif.py, against the ISRM suggested method's formula (Kuruppu et al.
    2014), 2.636. Measured +5.0 % at 1 mm and +3.0 % at 0.5 mm (converging like d: the limit
    is within 1 % of the formula); 6 % holds the 1 mm value. Mode I by symmetry: Y_II within
    2.5 % of Y_I (the crack lies half a spacing off the symmetry line; measured 1.5 %)."""
    import sys
    import tempfile
    sys.path.insert(0, str(EXAMPLE))
    import sif_scb
    with tempfile.TemporaryDirectory() as work:
        yi, yii, load = sif_scb.factors(str(ROOT / "build" / "lmp"), 2, 0.0, 0.001, work)
    isrm = sif_scb.isrm_y(sif_scb.A_SCB / (0.5 * sif_scb.D_SCB))
    assert abs(isrm - 2.6358) < 1e-3
    assert abs(yi / isrm - 1) < 0.06, (yi, isrm)
    assert abs(yii) < 0.025 * yi, (yi, yii)


def test_rollers_where_the_supports_fall_between_particle_columns():
    """At 0.5 mm and D 95 mm the supports x = +-23.75 mm lie halfway between two particle
    columns (x = 23.5 and 24 mm): the rollers are both columns' bottom particles (a tie), in
    each of the plate's two layers, 4 per side; in.scb once found none there."""
    script = in_scb(CONSTANT + "variable nmax index 0\n")
    head = "variable d index 0.0005\nvariable t index 0.001\n"
    r = run_ok(head + script + '\nprint "RESULT rollers $(count(rollers))"\n')
    assert r["rollers"] == 8, r["rollers"]


def test_contacts_of_finite_width():
    """-var wsup: each support is the bottom particles within wsup/2 of its point. At 0.5 mm
    a width of 2.5 mm holds the columns x = 22.5 ... 25 mm (|x - 23.75| <= 1.25 mm, both ends
    included), 6 columns of 2 layers per side. -var wpin: the pin is the particles within
    wpin/2 of the arc's top (0, R), counted here from the lattice sites inside the half disc
    (1.15 mm: no site at a tie). A width below one column, or a pin without particles, is
    refused."""
    script = in_scb(CONSTANT + "variable nmax index 0\n")
    d, t = 0.0005, 0.001
    head = f"variable d index {d}\nvariable t index {t}\n"
    r = run_ok(head + "variable wsup index 0.0025\nvariable wpin index 0.0023\n" + script
               + '\nprint "RESULT rollers $(count(rollers))"\nprint "RESULT pin $(count(pin))"\n')
    assert r["rollers"] == 24, r["rollers"]
    i, j = np.meshgrid(np.arange(-10, 11), np.arange(round(R / d) - 10, round(R / d) + 1))
    x, y = i * d, (j + 0.5) * d
    sites = (np.hypot(x, y) <= R) & (np.hypot(x, y - R) <= 0.5 * 0.0023)
    assert r["pin"] == sites.sum() * round(t / d), (r["pin"], sites.sum())
    bad = run(head + "variable wsup index 0.0004\n" + script)
    assert bad.rc != 0
    assert "wsup = 0.0004 m is below one particle column" in bad.output
    bad = run(head + "variable wpin index 0.0001\n" + script)
    assert bad.rc != 0
    assert "no particle within wpin/2" in bad.output


# ---- the specimen cut from a 3d random packing (in.scb -var lattice packing)

@pytest.fixture(scope="module")
def scb_packing(tmp_path_factory):
    """The default specimen cut from copies of a 12 d random tile (run_modes.py --packing's,
    tools/dlsm_packing.py), loaded for 12,000 steps (a fifth of the way to the peak)
    with the bonds written at the end."""
    sys.path.insert(0, str(EXAMPLE))
    import run_modes
    work = tmp_path_factory.mktemp("scbpack")
    m = run_modes.packing_variables(ROOT / "build" / "lmp", work / "tile", D, 0.25)
    head = "".join(f"variable {k} index {v!r}\n" if isinstance(v, float) else
                   f"variable {k} index {v}\n" for k, v in m.items())
    script = in_scb(CONSTANT + "variable nmax index 12000\n")
    tail = ("compute bl all dlsm/bond/local batom1 batom2 dx0 dy0 state\nrun 0 post no\n"
            "write_dump all local bonds.dump c_bl[*] modify format float %.17g\n"
            "write_dump all custom atoms.dump id x y z modify sort id format float %.17g\n")
    return m, run_ok(head + script + tail, np=2, workdir=work, timeout=600)


def test_packing_specimen_is_the_half_disc_without_bonds_across_the_notch(scb_packing):
    """Every particle of the packing's specimen lies in the half disc (R, thickness t; to 1e-5
    m, above the loading's few-micrometre displacements), and their number times the tile's
    volume per particle is the half disc's volume less the slot's within 2 % (the cut surface's
    particles fill it to about half a spacing; measured 0.2 %); no intact bond crosses the
    notch's line below its tip (dlsm_crack segment cut them: bonds reach 1.8 d across a slot
    about 1 d wide), where the specimen has such bonds in the same band beyond the tip."""
    m, r = scb_packing
    t, tol = 0.020, 1e-5
    atoms = np.loadtxt(r.workdir / "atoms.dump", skiprows=9)
    x = atoms[:, 1:4]
    assert np.all(np.hypot(x[:, 0], x[:, 1]) <= R + tol) and np.all(x[:, 1] >= -tol)
    assert np.all((x[:, 2] >= -tol) & (x[:, 2] <= t + tol))
    volume = 0.5 * np.pi * R ** 2 * t - D * A * t
    assert len(x) * m["vp"] == pytest.approx(volume, rel=0.02)
    # each bond from its first atom's position along its reference vector: does it cross the
    # plane x = 0, and where (y)?
    pos = {int(row[0]): row[1:3] for row in atoms}
    b = np.loadtxt(r.workdir / "bonds.dump", skiprows=9)
    start = np.array([pos[int(i)] for i in b[:, 0]])
    x0, y0 = start[:, 0], start[:, 1]
    x1 = x0 + b[:, 2]
    crosses = (x0 * x1 < 0) & (b[:, 4] == 0)
    ycross = y0 - x0 * b[:, 3] / np.where(crosses, b[:, 2], 1.0)
    assert not np.any(crosses & (ycross > 0.1 * D) & (ycross < A - 0.1 * D))
    assert np.sum(crosses & (ycross > A + 0.1 * D) & (ycross < 2 * A)) > 100


def test_packing_is_refused_without_its_numbers():
    script = in_scb()
    for head, want in (("variable lattice index fcc\n", "lattice = fcc: expected sc or packing"),
                       ("variable lattice index packing\n",
                        "lattice packing needs -var packing, vp, alpha and rbond > 0")):
        bad = run(head + script)
        assert bad.rc != 0 and want in bad.output, bad.output[-2000:]


def test_goal_four_figure_is_made_from_the_committed_results(tmp_path):
    """bench/loading_pareto.py draws issue 17 goal 4's figure from bench/results alone: every
    scheme's error is against the one reference it names (the series' references are the same
    six runs, which the script asserts), the reference itself at time 1 and error 0."""
    out = tmp_path / "pareto"
    subprocess.run(["/usr/bin/python3", str(ROOT / "bench" / "loading_pareto.py"), "--out",
                    str(out)], check=True, capture_output=True)
    rows = [line.split("|")[1:-1] for line in (tmp_path / "pareto.md").read_text().splitlines()
            if line.startswith("| ") and not line.startswith("| scheme")]
    by_name = {r[0].strip(): r for r in rows}
    ref = by_name["constant 0.00125 m/s (reference)"]
    assert float(ref[2]) == 1.0 and ref[3].strip() == "+0.0 %"
    assert len(rows) >= 8 and (tmp_path / "pareto.png").stat().st_size > 1000
