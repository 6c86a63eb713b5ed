"""Regression of examples/cnbd (Brazilian discs, the paper's Section 4.1) on a reduced version:
2 mm particles (2,266 on the 2d triangular lattice), runs stopped at a platen approach of
0.1 mm (past the first peak), a few seconds each.

Facts asserted:
- an inclined notch (beta = 30) starts to break at its tips, and its wing cracks grow toward
  the platens, along the loading axis (the paper's Fig. 13 and Haeri et al.'s experiments);
- 1 and 2 ranks give the same first break and first peak;
- the first peak of the intact disc is proportional to Un (the self-similarity
  examples/cnbd/calibrate.py rests on);
- where a bond-strain criterion puts the first break of an intact disc (tools/dlsm_strength.py
  with Hondros's stresses): on the loaded diameter, off the centre, under narrow contacts (the
  round disc on flat platens), and at the centre with flats of half-angle 20 degrees.
"""
import math
import re
import sys

import numpy as np
import pytest

from lmp import ROOT, run_ok

EXAMPLE = ROOT / "examples" / "cnbd"
sys.path.insert(0, str(EXAMPLE))
sys.path.insert(0, str(ROOT / "tools"))
import dlsm_pattern  # noqa: E402
import plot_cnbd  # noqa: E402

D = 0.002
MAXDISP = 1.0e-4


def cnbd(workdir, np_=2, potfile=None, **variables):
    """Run in.cnbd with these variables (index variables defined first win) in workdir;
    returns plot_cnbd.analyse's numbers."""
    variables = {"d": D, "maxdisp": MAXDISP, **variables}
    head = "".join(f"variable {k} index {v}\n" for k, v in variables.items())
    script = (EXAMPLE / "in.cnbd").read_text().replace(
        "../../potentials/rock.dlsm", str(potfile or ROOT / "potentials" / "rock.dlsm"))
    run_ok(head + script, np=np_, workdir=workdir, timeout=600)
    return plot_cnbd.analyse(workdir)


@pytest.fixture(scope="module")
def notched(tmp_path_factory):
    return cnbd(tmp_path_factory.mktemp("cnbd30"), cracks=1, beta=30)


def grown_at(res, step):
    """(x, y) of the particles whose damage at snapshot `step` exceeds that of the first
    snapshot (the pre-existing cracks' own damage)."""
    def damage(frame):
        columns, rows = frame
        ids = rows[:, columns.index("id")].astype(int)
        return dict(zip(ids, rows[:, [columns.index("x"), columns.index("y"),
                                      columns.index("c_dmg")]]))
    first = damage(res["frames"][min(res["frames"])])
    now = damage(res["frames"][step])
    return np.array([v[:2] for k, v in now.items()
                     if v[2] > (first[k][2] if k in first else 0.0) + 1e-12])


def test_notch_breaks_at_its_tips_and_wings_grow_along_the_load(notched, tmp_path):
    assert notched["init_tip_distance_d"] <= 1.0, notched["init_tip_distance_d"]
    grown = grown_at(notched, notched["peak_frame"])
    tips = [p for seg in plot_cnbd.crack_segments(notched["case"]) for p in seg]
    assert len(tips) == 2
    for tip in tips:
        rel = grown - np.array(tip)
        r = np.linalg.norm(rel, axis=1)
        wing = rel[(r > 1.5 * D) & (r < 10 * D)]
        assert len(wing) >= 10, f"no wing crack at the tip {tip}"
        mean = wing.mean(axis=0)
        # the wing points away from the notch (the upper tip's up, the lower tip's down) and
        # lies within 20 degrees of the loading (y) axis; the notch itself is at 30 degrees
        outward = math.copysign(1.0, tip[1])
        angle = math.degrees(math.atan2(abs(mean[0]), outward * mean[1]))
        assert angle < 20.0, (tip, angle)
    # the figure of the example is made
    png = tmp_path / "cnbd.png"
    plot_cnbd.plot(notched, png)
    assert png.stat().st_size > 10000


def test_one_and_two_ranks_agree(notched, tmp_path):
    one = cnbd(tmp_path, np_=1, cracks=1, beta=30)
    assert abs(one["init_step"] - notched["init_step"]) <= 20       # one snapshot of the first
    assert abs(one["first_peak_N"] / notched["first_peak_N"] - 1) < 0.01


@pytest.fixture(scope="module")
def intact(tmp_path_factory):
    return cnbd(tmp_path_factory.mktemp("intact"))


def test_first_peak_is_proportional_to_un(intact, tmp_path):
    fields = next(line.split() for line in (ROOT / "potentials" / "rock.dlsm").read_text()
                  .splitlines() if line.split()[:1] == ["mortar"])
    pot = tmp_path / "double.dlsm"
    pot.write_text("# DATE: test UNITS: si\n"
                   f"mortar {fields[1]} {fields[2]} {fields[3]} {2 * float(fields[4]):.10e} "
                   f"{fields[5]}\n")
    double = cnbd(tmp_path, potfile=pot, maxdisp=2 * MAXDISP)
    # the loading is quasi-static (halving the platen speed moves the first peak by 0.3 %,
    # README): 1 % holds the sampling of the load (every 20 steps) and the rest of inertia
    assert abs(double["first_peak_N"] / intact["first_peak_N"] - 2) < 0.02, \
        (double["first_peak_N"], intact["first_peak_N"])


def test_a_run_cut_short_by_nmax_says_so(tmp_path):
    """Slower platens need more steps than the default nmax; a run that ends there, neither
    failed nor at maxdisp, says that its peak is that of an unfinished test. One stopped at
    maxdisp (a designed end, as the reduced runs of this file) does not say it."""
    warning = re.compile(r"in.cnbd: WARNING: the specimen has not failed after nmax = (\d+) steps")
    cnbd(tmp_path / "nmax", np_=1, nmax=500)
    assert warning.search((tmp_path / "nmax" / "log.lammps").read_text()).group(1) == "500"
    cnbd(tmp_path / "maxdisp", np_=1, nmax=500, maxdisp=1.0e-7)
    assert not warning.search((tmp_path / "maxdisp" / "log.lammps").read_text())


def test_first_break_where_the_strain_criterion_puts_it(intact, tmp_path):
    # round disc, flat platens: the contact is the top row of particles, about 2 sqrt(R d)
    # wide, a narrow arc: the largest bond strain is on the loaded diameter, off the centre
    xy = intact["init_xy_mm"] * 1e-3
    assert np.all(np.abs(xy[:, 0]) < 1.5 * D), xy
    assert 0.3 < intact["init_rho"] < 0.95, intact["init_rho"]
    # flats of half-angle 20 degrees: the centre's (tools/dlsm_strength.py: the largest R of
    # the loaded diameter under Hondros's 20 degree arc is at rho = 0 on the hex lattice)
    import dlsm_strength
    _, rho, _ = dlsm_strength.ratio("brazilian", 0.21, "hex", arc=20.0)
    assert rho == 0.0
    flat = cnbd(tmp_path, flat=20)
    assert flat["init_rho"] * 0.05 < 2 * D, flat["init_rho"]


@pytest.mark.parametrize("jaws", [0, 1.5])
@pytest.mark.parametrize("rim", ["lattice", "smooth"])
def test_platens_and_jaws_start_touching_the_disc(jaws, rim, tmp_path, packing_tile):
    """The flat platens (jaws 0) and the ISRM's curved jaws of radius 1.5 R are placed where the
    disc's first particle is half a spacing from them (a contact's range): the load is zero at
    step 0 (to round-off: measured at most 1.6e-9 N, an overlap of 1e-16 m) and positive once
    they have moved 20 steps (46 nm each, 2e-5 d). A jaw placed by the outermost particle's
    height alone overlapped the flat top row of the triangular lattice at its ends (34 kN at
    step 0 at 2 mm). rim smooth: the disc on a random tile with a ring of particles on its rim."""
    variables = {"jaws": jaws, "maxdisp": 1.0e-7}
    if rim == "smooth":
        variables.update({**packing_tile, "rim": "smooth"})
    cnbd(tmp_path, np_=1, **variables)
    step, load = np.loadtxt(tmp_path / "cnbd_load.txt", usecols=(0, 2), unpack=True)
    assert step[0] == 0 and step[1] == 20
    assert load[1] > 0.1, load[:3]
    assert load[0] < 1e-6 * load[1], load[:3]


def test_damage_map_takes_the_largest_damage_of_a_column():
    """tools/dlsm_pattern.py: two layers, one column of particles: the map shows the larger."""
    columns = ["id", "x", "y", "z", "c_dmg"]
    rows = np.array([[1, 0.0, 0.0, 0.0005, 0.1], [2, 0.0, 0.0, 0.0015, 0.4],
                     [3, 0.001, 0.0, 0.0005, 0.2]])
    x, y, v = dlsm_pattern.damage_map(rows, columns, "c_dmg", 0.001)
    assert sorted(zip(x, v)) == [(0.0, 0.4), (0.001, 0.2)]


def split_fraction(res, R):
    """The share of the cracked particles (damage > 0.15) at the end within 0.2 R of the loaded
    diameter (x = 0)."""
    columns, rows = res["frames"][res["end_frame"]]
    x, v = rows[:, columns.index("x")], rows[:, columns.index("c_dmg")]
    cracked = v > 0.15
    assert cracked.sum() > 50
    return float(np.mean(np.abs(x[cracked]) < 0.2 * R))


@pytest.fixture(scope="module")
def packing_tile(tmp_path_factory):
    """in.cnbd's variables of the disc cut from a random tile (60 d, seed 5, rbond 2.5 d, the
    tile's alpha_relaxed, ultimate strain)."""
    import dlsm_packing
    from lmp import LMP
    t = 2 * D
    m = dlsm_packing.prepared(LMP, tmp_path_factory.mktemp("tile"), 60, 5, D, 2.5 * D, 0.21, t)
    return {"lattice": "packing", "packing": m["data"], "vp": m["volume_per_particle"] / t,
            "alpha": m["alpha_relaxed"], "rbond": 2.5 * D, "ultimate": "strain"}


def test_smooth_rim_is_a_ring_the_same_at_every_turn(packing_tile, tmp_path):
    """-var rim smooth: the disc's outer particles are a ring on the circle R - d/2, d apart (to
    round-off: 78 sites at 2 mm), the same sites at every turn of the tile; no particle of the
    tile lies closer than rclear d (1.0 d) to a ring particle, and none beyond R - d/2."""
    R = 0.05
    rings = []
    for tilt in (0, 30):
        work = tmp_path / f"t{tilt}"
        head = "".join(f"variable {k} index {v}\n" for k, v in
                       {"d": D, "rim": "smooth", **packing_tile, "tilt": tilt}.items())
        # the specimen as made, before any run
        mass = "mass 1 $(v_rho*v_vpart)\n"
        script = (EXAMPLE / "in.cnbd").read_text()
        assert script.count(mass) == 1
        script = script.replace(mass, mass + "write_dump all custom rim.dump id x y modify sort "
                                "id format float %.17g\nquit 0\n")
        run_ok(head + script, np=1, workdir=work, timeout=600)
        xy = np.loadtxt(work / "rim.dump", skiprows=9)[:, 1:3]
        r = np.hypot(xy[:, 0], xy[:, 1])
        ring = np.abs(r - (R - 0.5 * D)) < 1e-9 * R
        inner = xy[~ring]
        assert np.all(r[~ring] < R - 0.5 * D), r[~ring].max()
        nring = round(2 * math.pi * (R - 0.5 * D) / D)
        assert ring.sum() == nring, (ring.sum(), nring)
        gaps = np.linalg.norm(xy[ring][:, None, :] - inner[None, :, :], axis=2).min()
        assert gaps >= 1.0 * D * (1 - 1e-9), gaps / D
        angles = np.sort(np.mod(np.arctan2(xy[ring, 1], xy[ring, 0]), 2 * math.pi))
        assert np.allclose(np.diff(angles), 2 * math.pi / nring, atol=1e-9)
        rings.append(angles)
    assert np.allclose(rings[0], rings[1], atol=1e-12)


def test_packing_disc_splits_along_the_load_at_any_turn(tmp_path_factory, packing_tile):
    """Issue 16, section 5 (d): the intact disc cut from copies of a random tile (60 d, seed 5,
    rbond 2.5 d, the tile's alpha_relaxed, ultimate strain; in.cnbd -var lattice packing) splits
    along the loaded diameter turned 0 or 90 degrees: at the end (platen approach 0.2 mm, past
    the peak) at least 70 % of its cracked particles lie within 0.2 R of the diameter (measured
    0.80 and 0.80; 0.86 and 1.00 at 30 and 60 degrees), where the triangular lattice turned 30
    degrees grows the diamond-shaped zones of one broken bond family instead (asserted below
    0.4; measured 0.24). The two turns' peaks agree within 20 % (measured 1.385 and 1.582 MPa):
    a turn of the tile is another disc, and one disc scatters by 9.2 % (coefficient of variation
    over 8 tiles at 4 turns, examples/cnbd/README.md, where the turns' means agree within 1.5 %),
    so 20 % is about 1.5 standard deviations of a difference of two discs."""
    work = tmp_path_factory.mktemp("cnbd_packing")
    pv = {**packing_tile, "maxdisp": 2.0e-4}
    R = 0.05
    peaks = []
    for tilt in (0, 90):
        res = cnbd(work / f"tilt{tilt}", tilt=tilt, **pv)
        assert split_fraction(res, R) > 0.7, tilt
        peaks.append(res["max_MPa"])
    assert max(peaks) / min(peaks) < 1.2, peaks
    lattice = cnbd(work / "hex30", tilt=30, maxdisp=2.0e-4)
    assert split_fraction(lattice, R) < 0.4


def test_ensemble_table_pools_the_scatter_about_each_turns_mean():
    # run_cnbd.py --ensemble's numbers on made-up peaks: turn 0 {1, 2, 3}, turn 90 {2, 3, 4};
    # means 2 and 3 with standard errors 1/sqrt(3) = 0.577; the scatter about each turn's mean
    # pooled with 6 - 2 degrees of freedom: sqrt(4 / 4) = 1 over the mean of all, 2.5: 40.0 %;
    # the turns' means 0.5 from it: 20.0 %
    import run_cnbd
    peaks = {(1, 0): 1.0, (2, 0): 2.0, (3, 0): 3.0, (1, 90): 2.0, (2, 90): 3.0, (3, 90): 4.0}
    results = {k: {"max_MPa": v, "first_peak_MPa": v} for k, v in peaks.items()}
    text = run_cnbd.ensemble_table(results, range(1, 4), (0, 90), {"jaws": 1.5})
    assert "| 0 | 2.000 +- 0.577 |" in text and "| 90 | 3.000 +- 0.577 |" in text, text
    assert "mean over all runs 2.500 MPa; one disc scatters by 40.0%" in text, text
    assert "at most 20.0%, their standard error 23.1%" in text, text
    assert "jaws 1.5" in text


def test_adaptive_loading_gives_the_constant_speed_peak():
    # examples/cnbd -var adapt yes (issue 17 goal 4): platens held while bonds break, moved at
    # vfast below the load ratio ufast, else at vnear. The intact disc at 2 mm to its peak and
    # past it, on one rank each: the peaks agree within 4 %. Measured -1.3 % (adaptive 2491.6 N,
    # constant 2524.7 N; the slow reference at vload/4 2531.9 N); the peak itself moves by up to
    # 1.2 % when only the last bits of the platens' positions change (an equivalent formula for
    # them), so 4 % is three times that. Both speeds of the scheme and a hold are used.
    from lmp import run_ok as run
    peaks, speeds = {}, set()
    for adapt in ("no", "yes"):
        script = (EXAMPLE / "in.cnbd").read_text().replace(
            "../../potentials/rock.dlsm", str(ROOT / "potentials" / "rock.dlsm"))
        r = run(f"variable d index {D}\nvariable adapt index {adapt}\n" + script, timeout=600)
        peaks[adapt] = r["Peak load"]
        if adapt == "yes":
            # thermo: step time disp load stress intact broken ratio vcur
            speeds = {float(line.split()[8]) for line in r.output.splitlines()
                      if len(line.split()) == 9 and line.split()[0].isdigit()}
    assert abs(peaks["yes"] / peaks["no"] - 1) < 0.04, peaks
    assert {0.0, 0.02, 0.08} <= speeds, speeds
