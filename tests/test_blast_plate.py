"""Regression of examples/blast_plate (the paper's Figs. 16-17) on 2 mm particles: the blast's
work is accounted for, elastic runs agree on 1 and 2 ranks, the energy that breaking creates
is a time-discretisation error (first order in the time step), and the homogeneous plate's
cracks leave each hole along the triangular lattice's directions."""
import math
import re
import sys

import numpy as np
import pytest

from lmp import LMP, ROOT, run_example, run_ok

sys.path.insert(0, str(ROOT / "tools"))
import dlsm_cracks  # noqa: E402
from dlsm_pattern import damage_map, snapshots  # noqa: E402

EXAMPLE = ROOT / "examples" / "blast_plate" / "in.blast_plate"
D = 0.002
HOLES = [(-0.05, 0.0, 0.005), (0.05, 0.0, 0.005)]


def blast(np_=1, **variables):
    """in.blast_plate at 2 mm with these variables; (time, work, elastic, kinetic, released,
    broken) columns and the run."""
    r = run_example(EXAMPLE, np_, **{"d": D, "name": "t", **variables})
    return np.loadtxt(r.workdir / "blast_t.txt", unpack=True), r


@pytest.fixture(scope="module")
def elastic():
    # Un / d = 1: no bond breaks; the pulse (50 us) and 10 us of free vibration after it; the
    # shear springs' force the exact gradient of their energy (shear conservative: with the
    # paper's force, shear yes, the stored energy is not a potential of the forces and the
    # budget is off by 0.4 % of the work on 1 mm particles)
    return [blast(np_, Unstar=1.0, tend=60e-6, shear="conservative")[0] for np_ in (1, 2)]


def test_elastic_work_is_stored(elastic):
    """Without breaking, elastic + kinetic energy equals the blast's work (its power f.v
    integrated by the trapezoid rule, every step) at every output, to 1e-3 of the largest
    work: the velocity Verlet energy error and the trapezoid rule's are O(dt^2) (measured
    4.1e-4 at 0.3 d/cp and 1.6e-4 at 0.15 d/cp on 2 mm particles, largest at the pulse's peak,
    where its slope jumps)."""
    t, W, pe, ke, rel, broken = elastic[0]
    assert broken[-1] == 0 and rel[-1] == 0.0
    assert W.max() > 0
    assert np.max(np.abs(pe + ke - W)) < 1e-3 * W.max()


def test_elastic_blast_same_on_two_ranks(elastic):
    """The elastic run is deterministic: 1 and 2 ranks agree to round-off in every energy."""
    one, two = elastic
    for a, b in zip(one[1:4], two[1:4]):
        assert np.max(np.abs(a - b)) < 1e-9 * np.max(np.abs(a))


def test_input_is_the_potential_files_plate():
    """in.blast_plate's material (E, nu, density, Un / d) is potentials/rock.dlsm's plate."""
    words = next(line.split() for line in (ROOT / "potentials" / "rock.dlsm").read_text()
                 .splitlines() if line.startswith("plate "))
    E, nu, rho, Un, d0 = (float(w) for w in words[1:6])
    defaults = {m.group(1): float(m.group(2)) for m in re.finditer(
        r"^variable (\w+) +index ([-+.eE0-9]+)", EXAMPLE.read_text(), re.M)}
    assert (defaults["E"], defaults["nu"], defaults["rho"]) == (E, nu, rho)
    assert defaults["Unstar"] == pytest.approx(Un / d0, rel=1e-12)


def test_energy_created_at_breaks_is_first_order_in_dt():
    """With normal springs only (an exact potential) elastic + kinetic + released energy
    exceeds the blast's work because a bond's force vanishes between two steps while its
    energy is booked at its deformation of the step in which it breaks: the work its force
    would have done over the last step, 1/2 F du with du = v dt, is missing. Halving dt halves
    the excess (a ratio 2, within 1.5 to 3 for the crack patterns that differ between the runs;
    measured 2.1 here and 2.05 on 1 mm particles, examples/blast_plate/README.md)."""
    excess = []
    for frac in (0.3, 0.15):
        (t, W, pe, ke, rel, broken), _ = blast(shear="no", dtfrac=frac, tend=100e-6)
        assert broken[-1] > 200
        excess.append((pe[-1] + ke[-1] + rel[-1] - W[-1]) / W[-1])
    assert excess[0] > 0 and excess[1] > 0
    assert 1.5 < excess[0] / excess[1] < 3.0, excess


@pytest.fixture(scope="module")
def lattice_100us():
    """The homogeneous lattice plate at 100 us."""
    return blast(tend=100e-6)


def test_homogeneous_cracks_follow_the_lattice(lattice_100us):
    """The paper's Fig. 16b: on the regular lattice the blast's cracks follow the lattice's
    directions. A radial crack opens under the hoop tension around its hole, and the lattice
    is weakest in tension along a bond (tools/dlsm_strength.py: uniaxial strength E (Un/d)
    along a bond, 1/0.70 of it between bonds): the cracks leave each hole where the hoop
    direction is a bond's, at 30 + 60 k degrees (`lattice hex`: bonds at 0, 60, 120 degrees).
    The homogeneous plate's cracks cross the circle of 20 mm about each hole within 10 degrees
    of those six directions (the arcs are a few spacings wide, 6 to 12 degrees), at least
    four of them, and the left and right holes have the same count (the plate is
    mirror-symmetric). At 100 us: a crack along the holes' axis, joining them, arrives at
    about 150 us (a seventh arc, at 0 and 180 degrees)."""
    (t, W, pe, ke, rel, broken), r = lattice_100us
    frames = list(snapshots(str(r.workdir / "dump.t")))
    step, cols, rows = frames[-1]
    x, y, v = damage_map(rows, cols, spacing=D)
    holes, _ = dlsm_cracks.analyse(x, y, v, HOLES, D, core=4.0)
    counts = [h["count"] for h in holes]
    assert counts[0] == counts[1] >= 4, counts
    for hx, hy, hr in HOLES:
        angles = dlsm_cracks.arc_angles(x, y, v, (hx, hy), 4.0 * hr, D)
        assert len(angles) >= 4
        for a in angles:
            off = math.degrees(a) % 60.0 - 30.0
            assert abs(off) < 10.0, (hx, math.degrees(a))


def lattice_offsets(holes_angles):
    """Each crack arc's angle from the nearest direction 30 + 60 k (degrees)."""
    return np.array([math.degrees(a) % 60.0 - 30.0 for angles in holes_angles for a in angles])


def test_second_phase_hides_the_lattice():
    """The paper's Fig. 16c: 20 % of the particles at 3 times the strength spread the crack
    directions. Angles spread uniformly would be off the nearest 30 + 60 k direction by 30 /
    sqrt(3) = 17.3 degrees rms; the homogeneous plate's are all within 0.1 degree of them
    (measured; the test above allows 10 for any one arc). Asserted: rms above 5 degrees, for
    the example's seed (measured 10.6; 15.8 with seed 7: at 2 mm a hole has 5 to 10 arcs, so
    the rms itself scatters by a few degrees)."""
    (t, W, pe, ke, rel, broken), r = blast(phase2=0.2, ratio=3.0)
    step, cols, rows = list(snapshots(str(r.workdir / "dump.t")))[-1]
    x, y, v = damage_map(rows, cols, spacing=D)
    off = lattice_offsets([dlsm_cracks.arc_angles(x, y, v, (hx, hy), 4.0 * hr, D)
                           for hx, hy, hr in HOLES])
    assert len(off) >= 8
    assert np.sqrt(np.mean(off ** 2)) > 5.0, off


@pytest.fixture(scope="module")
def packing(tmp_path_factory):
    """A 30 d random tile (tools/dlsm_packing.py) at 2 mm and the in.blast_plate variables of
    the plate cut from its copies: rbond 2.5 d, the tile's alpha_relaxed and area per particle."""
    sys.path.insert(0, str(ROOT / "tools"))
    import dlsm_packing
    work = tmp_path_factory.mktemp("tile")
    run_ok(dlsm_packing.tile_script(30, 0.85, 3, D, work / "tile.data", units="si"),
           workdir=work)
    rbond = 2.5 * D
    m = dlsm_packing.elastic(LMP, work / "tile.data", rbond, 0.21, thickness=D)
    return {"packing": work / "tile.data", "rbond": rbond, "vp": m["volume_per_particle"] / D,
            "alpha": m["alpha_relaxed"], "surface": "none"}


def test_packing_plate_stores_the_blast_work(packing):
    """The plate cut from copies of a random tile (tools/dlsm_packing.py, -var packing: issue
    16, section 5) with the tile's alpha_relaxed and area per particle: without breaking, the
    blast's work is stored as on the lattice, within 1e-3 (shear conservative; measured
    3.7e-4), so the packing path of the input (read_data, replicate, cut, masses rho V_p t,
    the forces on the wall particles it finds) is consistent."""
    (t, W, pe, ke, rel, broken), _ = blast(**packing, Unstar=1.0, tend=40e-6,
                                           shear="conservative")
    assert broken[-1] == 0 and W.max() > 0
    assert np.max(np.abs(pe + ke - W)) < 1e-3 * W.max()


def test_packing_breaks_bonds_without_a_preferred_direction(packing, lattice_100us):
    """Issue 16, section 5 (c): the packing's broken bonds keep no memory of the lattice's
    directions. The bond directions (mod 180 degrees, 18 bins of 10 centred on 0, 10, ...)
    from the example's bonds_NAME.txt (compute dlsm/bond/local ... dx0 dy0 state at the end), the
    broken ones' count per bin over the count breaking without a preferred direction would
    give (the broken total times the bin's share of all the plate's bonds). The homogeneous
    lattice plate has every broken bond in the 3 bins of its directions (0, 60, 120 degrees,
    where all its bonds are); the packing's ratio in those 3 bins together is within 15 % of 1
    (measured 1.04), and in every bin within 30 % (measured 0.80 to 1.19: at 2 mm the
    two-hole geometry itself favours bonds near the y axis, broken by cracks along x; the
    chi-square against the packing's bonds is 35.9 / 17, against 23 / 17 at 1 mm)."""
    def ratios(workdir):
        a = np.loadtxt(workdir / "bonds_t.txt", skiprows=9)
        ang = (np.degrees(np.arctan2(a[:, 3], a[:, 2])) + 5.0) % 180.0
        h_all = np.histogram(ang, 18, (0.0, 180.0))[0].astype(float)
        h_brk = np.histogram(ang[a[:, 4] == 1], 18, (0.0, 180.0))[0].astype(float)
        assert h_brk.sum() > 500
        expected = h_brk.sum() * h_all / h_all.sum()
        lattice_bins = [0, 6, 12]
        return h_brk, expected, h_brk[lattice_bins].sum() / expected[lattice_bins].sum()
    h, expected, in_lattice_bins = ratios(lattice_100us[1].workdir)
    assert h[[0, 6, 12]].sum() == h.sum()    # the lattice: only its 3 directions break
    _, r = blast(**packing, Unstar=3.5e-4, tend=100e-6)
    h, expected, in_lattice_bins = ratios(r.workdir)
    assert abs(in_lattice_bins - 1.0) < 0.15, in_lattice_bins
    assert np.all(np.abs(h / expected - 1.0) < 0.30), h / expected


def test_crack_front_slower_than_the_rayleigh_wave(lattice_100us):
    """The record of the breaks (fix dlsm/broken in the example: time and midpoint of each):
    the crack front about the blast holes, the farthest break from the nearer hole so far,
    advances from 15 to 40 mm below the plate's Rayleigh speed (plane stress, c_R = 2202 m/s:
    a mode I crack's limit, Freund 1990), on every 5 mm step, and faster than 0.3 c_R on
    average (measured at 2 mm: 0.67 c_R, its 5 mm steps 0.56 to 0.86; at 1 mm 0.75). Breaking by the P wave alone, ahead
    of the cracks, would move it at c_p = 1.76 c_R."""
    from scipy.optimize import brentq
    E, nu, rho = 35.0e9, 0.21, 2450.0
    cp2, cs2 = E / (rho * (1 - nu * nu)), E / (2 * rho * (1 + nu))
    cR = math.sqrt(cs2 * brentq(lambda x: (2 - x) ** 2 - 4 * math.sqrt(1 - x * cs2 / cp2)
                                * math.sqrt(1 - x), 0.5, 0.9999))
    assert abs(cR - 2202) < 1
    lines = (lattice_100us[1].workdir / "broken_t.txt").read_text().splitlines()
    rows, k = [], 0
    while k < len(lines):
        n = int(lines[k + 3])
        rows += [[float(v) for v in line.split()] for line in lines[k + 9:k + 9 + n]]
        k += 9 + n
    a = np.array(rows)
    t, x, y = a[:, 1], a[:, 2], a[:, 3]
    assert np.allclose(t, a[:, 0] * t.max() / a[:, 0].max(), rtol=1e-5)    # time = step dt
    r = np.min([np.hypot(x - hx, y - hy) for hx, hy, _ in HOLES], axis=0)
    order = np.argsort(t, kind="stable")
    t, r = t[order], np.where(r[order] < 0.08, r[order], 0.0)
    front = np.maximum.accumulate(r)
    radii = np.arange(0.015, 0.0401, 0.005)
    arrival = np.array([t[np.argmax(front >= q)] for q in radii])
    assert front[-1] >= radii[-1]
    step_speed = np.diff(radii) / np.diff(arrival)
    mean_speed = (radii[-1] - radii[0]) / (arrival[-1] - arrival[0])
    assert np.all(step_speed < cR), step_speed / cR
    assert mean_speed > 0.3 * cR
