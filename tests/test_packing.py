"""Models that are no lattice (issue 16, section 5): a random packing made by LAMMPS itself
(create_atoms random, then pair_style soft and minimize), read back with read_data.

- Without the keyword alpha such a model is warned of: its most coordinated particles, over
  which alpha is averaged on a lattice, are a minority.
- With alpha = <sum over a particle's bonds of l0^2 / 2> / V_p over all particles of the
  periodic packing, an affine strain gives the continuum's stresses within the sampling of
  the packing's bond directions.
- alpha given on a lattice scales every stress by the lattice's alpha over the given one.
- tools/dlsm_packing.py's tiles in 2d and 3d: relaxed constants, isotropy, bodies of copies,
  P-wave speeds.
"""
import re
import sys

import numpy as np
import pytest

from lmp import LMP, ROOT, lame, run_ok

L = 30.0               # periodic square (lj units; the packing's spacing is about 1)
FRACTION = 0.85        # particles per area, as a fraction of the triangular lattice's
E, NU = 1.0, 0.2
STRAIN = 1.0e-6

def packing_tool():
    sys.path.insert(0, str(ROOT / "tools"))
    import dlsm_packing
    return dlsm_packing


@pytest.fixture(scope="module")
def packing():
    # the tool's tile: create_atoms random, pair_style soft, minimize (made by LAMMPS here)
    r = run_ok(packing_tool().tile_script(L, FRACTION, 12345, 1.0, "pack.data"))
    xy, box = packing_tool().read_positions(r.workdir / "pack.data")
    assert np.allclose(box, L)
    return r.workdir / "pack.data", xy


def mean_alpha(xy, rbond):
    """alpha over all particles of the periodic packing (each bond once), V_p and bonds."""
    a, vp, per_particle = packing_tool().alpha(xy, np.array([L, L]), rbond)
    return a, vp, round(per_particle * len(xy) / 2)


def affine(data, pair_style, deform):
    r = run_ok(f"""
units lj
dimension 2
boundary p p p
atom_modify map array
read_data {data}
mass 1 1.0
{pair_style}
pair_coeff * * {E} {NU} none
run 0
{deform}
run 0
print "STRESS $(-pxx:%.12e) $(-pyy:%.12e) $(-pxy:%.12e)"
""")
    return [float(v) / STRAIN for v in re.search(r"^STRESS (\S+) (\S+) (\S+)", r.output,
                                                  re.M).groups()], r


def test_irregular_packing_without_alpha_is_warned_of(packing):
    data, xy = packing
    _, r = affine(data, f"pair_style dlsm 1.5 plane stress volume {L * L / len(xy)}", "")
    m = re.search(r"WARNING: Pair style dlsm: (\d+) of (\d+) particles have the most bonds any "
                  r"has \((\d+)\), (\d+) the commonest number \((\d+)\), and alpha is the mean of "
                  r"the former: an irregular packing\? Give its alpha \(pair_style dlsm keyword "
                  r"alpha\)", r.output)
    assert m, r.output[-2000:]
    nfull, n, nmax, nmode, mode = map(int, m.groups())
    assert n == len(xy) and nmode > nfull and mode < nmax
    _, r = affine(data, f"pair_style dlsm 1.5 plane stress volume {L * L / len(xy)} alpha 3.0",
                  "")
    assert "irregular packing" not in r.output and "alpha 3 (given)" in r.output


@pytest.mark.parametrize("rbond", [1.5, 2.5])
def test_packing_alpha_gives_the_continuum_under_affine_strain(packing, rbond):
    """C11, C12 and C66 of plane stress within 2.5 %: an affine strain has the continuum's
    energy when the bond directions, weighted by l0^2, are isotropic to fourth order, which a
    random packing is only statistically: the anisotropy of a sample of n bonds is of order
    1/sqrt(n) (1/sqrt(2582) = 2.0 % at rbond 1.5, 1.1 % at 2.5); measured 0.6 % and 0.4 %."""
    data, xy = packing
    alpha, vp, nbonds = mean_alpha(xy, rbond)
    style = f"pair_style dlsm {rbond} plane stress thickness 1.0 volume {vp} alpha {alpha!r}"
    sxx, syy, _ = affine(data, style, f"change_box all x scale {1 + STRAIN} remap units box")[0]
    _, _, sxy = affine(data, style, f"change_box all xy final {L * STRAIN} remap units box")[0]
    lam, mu = lame(E, NU, plane_stress=True)
    for got, want in ((sxx, lam + 2 * mu), (syy, lam), (sxy, mu)):
        assert got == pytest.approx(want, rel=0.025), (got, want, nbonds)


def test_alpha_given_scales_the_stresses():
    """k_n and k_s are proportional to 1 / alpha: the triangular lattice's stress with alpha
    given as twice its own is half (to round-off). Its own: spacing a with sqrt(3)/2 a^2 = 1
    (lattice hex 1.0 in lj units), V_p = 1 (thickness 1), 3 bonds of length a per particle:
    alpha = 3 a^2 / V_p = 2 sqrt(3)."""
    base = """
units lj
dimension 2
boundary p p p
atom_modify map array
lattice hex 1.0
region box prism 0 6 0 4 -0.5 0.5 0 0 0
create_box 1 box
create_atoms 1 box
mass 1 1.0
{style}
pair_coeff * * 1.0 0.2 none
run 0
change_box all x scale 1.000001 remap units box
run 0
print "STRESS $(-pxx:%.15e) $(-pyy:%.15e)"
"""
    r = run_ok(base.format(style="pair_style dlsm 1.1"))
    own = 2 * np.sqrt(3)
    assert float(re.search(r"alpha (\S+),", r.output).group(1)) == pytest.approx(own, rel=1e-5)
    s1 = [float(v) for v in re.search(r"^STRESS (\S+) (\S+)", r.output, re.M).groups()]
    r = run_ok(base.format(style=f"pair_style dlsm 1.1 alpha {2 * own!r}"))
    s2 = [float(v) for v in re.search(r"^STRESS (\S+) (\S+)", r.output, re.M).groups()]
    for a, b in zip(s1, s2):
        assert b == pytest.approx(a / 2, rel=1e-12)


# ---- tools/dlsm_packing.py: a tile, its alpha after relaxing, and a body of copies of it

@pytest.fixture(scope="module")
def tile(tmp_path_factory):
    tool = packing_tool()
    work = tmp_path_factory.mktemp("tile")
    run_ok(tool.tile_script(30, 0.85, 1, 1.0, work / "tile.data"), workdir=work)
    return tool, work / "tile.data", tool.elastic(LMP, work / "tile.data", 2.5, NU)


def test_relaxed_packing_is_isotropic_with_the_nu_asked(tile):
    """A random packing is isotropic only statistically: the relaxed tile's shear constant
    C66 within 2 % of the isotropic (C11 - C12) / 2 and its nu within 2 % of the one asked
    (rbond 2.5 d, 17.9 bonds per particle, 7,900 bonds: a sampling error of about 1 %;
    measured 0.9 % and 0.8 %). It is softer than the affine estimate (3 % in E: non-affine
    relaxation), which alpha_relaxed undoes."""
    tool, data, r = tile
    assert abs(r["relaxed"]["C66_over_isotropic"] - 1) < 0.02, r["relaxed"]
    assert abs(r["relaxed"]["nu"] / NU - 1) < 0.02, r["relaxed"]
    assert 0.9 < r["relaxed"]["E"] < r["affine"]["E"]


def test_body_of_tile_copies_has_the_tile_constants(tile, tmp_path):
    """A 2 x 2 copy of the tile, given the tile's alpha_relaxed and V_p, has E = 1 and the
    tile's nu after relaxing: under a homogeneous strain the copies start alike and so move
    alike, step for step, to round-off (measured 8e-12); asserted 1e-6."""
    tool, data, r = tile
    run_ok(f"units lj\ndimension 2\natom_modify map array\nread_data {data}\n"
           f"replicate 2 2 1\nwrite_data {tmp_path / 'big.data'} nocoeff\n", workdir=tmp_path)
    big = tool.elastic(LMP, tmp_path / "big.data", 2.5, NU)
    assert big["alpha"] == pytest.approx(r["alpha"], rel=1e-9)       # the same bonds, 4 times
    scale = big["alpha"] / r["alpha_relaxed"]                         # springs with alpha_relaxed
    assert big["relaxed"]["E"] * scale == pytest.approx(1.0, abs=1e-6)
    assert big["relaxed"]["nu"] == pytest.approx(r["relaxed"]["nu"], abs=1e-6)


WAVE = """
units lj
dimension {dim}
atom_modify map array
read_data {data}
replicate {nx} {ny} {nz}
mass 1 {vp!r}
pair_style dlsm {rbond} {plane}volume {vp!r} alpha {alpha!r}
pair_coeff * * {E} {nu} none
run 0 post no
fix x0 all store/state 0 {axis}u
variable k equal 2*PI/l{axis}
variable s atom sin(v_k*f_x0)
variable du atom 1e-6*l{axis}*v_s
displace_atoms all move {move} units box
compute pu all property/atom {axis}u
variable su atom (c_pu-f_x0)*v_s
variable ss atom v_s*v_s
compute amp all reduce sum v_su v_ss
variable A equal c_amp[1]/c_amp[2]
timestep {dt}
fix nve all nve
thermo_style custom step time v_A
thermo_modify format float %.12g
thermo 5
run {steps}
"""


def wave_speed(data, reps, axis, r, rbond, plane, dim, dt, steps):
    """The speed of the longest longitudinal mode along axis of the tile data repeated reps
    times along it (periodic), with the tile's alpha_relaxed and masses rho V_p (rho 1): the
    period of the mode's amplitude from its zero crossings."""
    n = [reps if a == axis else 1 for a in "xyz"]
    move = " ".join("v_du" if a == axis else "0" for a in "xyz")
    run = run_ok(WAVE.format(dim=dim, data=data, nx=n[0], ny=n[1], nz=n[2],
                             vp=r["volume_per_particle"], rbond=rbond, plane=plane,
                             alpha=r["alpha_relaxed"], E=E, nu=NU, axis=axis, move=move, dt=dt,
                             steps=steps))
    rows = re.findall(r"^\s+\d+\s+(\S+)\s+(\S+)\s*$", run.output, re.M)
    t, amp = np.array(rows, dtype=float).T
    zeros = [t[i] - amp[i] * (t[i + 1] - t[i]) / (amp[i + 1] - amp[i])
             for i in range(len(amp) - 1) if amp[i] * amp[i + 1] < 0]
    assert len(zeros) >= 4, zeros
    period = 2 * np.mean(np.diff(zeros))
    return r["box"]["xyz".index(axis)] * reps / period


@pytest.mark.parametrize("axis", ["x", "y"])
def test_p_wave_speed_of_the_packing(tile, axis):
    """A body of 10 tiles in a row (300 d, periodic) with the tile's alpha_relaxed and mass
    rho V_p (rho 1): its longest longitudinal mode u = A sin(2 pi x / L), the neighbours
    across the width held by periodicity (plane-stress C11), oscillates with period L / c_p,
    c_p = sqrt(E / (rho (1 - nu^2))), within 1 % (the lattice's dispersion at a wavelength of
    300 d is 1e-4; the packing's nu is 0.8 % from the one asked, which moves c_p by 0.03 %;
    measured 0.04 % along x, 0.12 % along y). With the affine alpha it would be 1.5 % too
    fast."""
    tool, data, r = tile
    c = wave_speed(data, 10, axis, r, 2.5, "plane stress thickness 1.0 ", 2, 0.5, 1500)
    assert c == pytest.approx(np.sqrt(E / (1 - NU ** 2)), rel=0.01)


PATCH = """
units lj
dimension 2
boundary p p p
atom_modify map array
read_data {data}
{body}
mass 1 1.0
neighbor 0.5 bin
pair_style dlsm 2.5 plane stress thickness 1.0 volume {vp!r} alpha {alpha!r}
pair_coeff * * {E} {nu} none
run 0 post no
{strain}
compute eps core dlsm/strain/atom
compute sa core stress/atom NULL virial
compute m core reduce sum c_sa[1] c_sa[2] c_sa[4] c_eps[1] c_eps[2] c_eps[4]
variable nc equal count(core)
thermo_style custom step v_nc c_m[*]
thermo_modify format float %.12g norm no
thermo {steps}
timestep 0.5
fix nve free nve
fix damp free dlsm/damp 0.7
run {steps}
"""
PATCH_STRAIN = (1.0e-6, -0.5e-6, 0.3e-6)      # exx, eyy, exy (tensor shear)


def patch_means(tile, body):
    """The mean stress (sxx, syy, sxy) and mean particle strain (exx, eyy, exy) of the group
    core of a model under PATCH_STRAIN, affine (step 0) and after relaxing: the periodic tile
    (body None: its box strained with remap, core all particles) or a disc cut from 4 x 4
    copies of it whose outer ring is held at the strain's displacements."""
    tool, data, r = tile
    exx, eyy, exy = PATCH_STRAIN
    L = r["box"][0]
    if body is None:
        lines = "group core union all\ngroup free union all"
        strain = (f"change_box all x scale {1 + exx!r} y scale {1 + eyy!r} xy final "
                  f"{2 * exy * L!r} remap units box")
    else:
        c, R, ring, core = 2 * L, body, 2.5, 7.5           # ring: rbond; core: 3 rbond in
        lines = (f"replicate 4 4 1\nchange_box all boundary s s p\n"
                 f"region disc cylinder z {c} {c} {R} INF INF side out\n"
                 f"delete_atoms region disc\n"
                 f"variable r atom sqrt((x-{c})^2+(y-{c})^2)\n"
                 f"variable inring atom v_r>{R - ring}\nvariable incore atom v_r<{R - core}\n"
                 f"group ring variable inring\ngroup core variable incore\n"
                 f"group free subtract all ring")
        strain = (f"variable ux atom {exx!r}*(x-{c})+{exy!r}*(y-{c})\n"
                  f"variable uy atom {exy!r}*(x-{c})+{eyy!r}*(y-{c})\n"
                  f"displace_atoms all move v_ux v_uy 0 units box")
    run = run_ok(PATCH.format(data=data, body=lines, vp=r["volume_per_particle"],
                              alpha=r["alpha_relaxed"], E=E, nu=NU, strain=strain, steps=6000))
    rows = re.findall(r"^\s+(\d+)\s+(\d+)((?:\s+\S+){6})\s*$", run.output, re.M)
    out = {}
    for step, n, vals in rows[-2:]:
        v = np.array(vals.split(), dtype=float)
        area = int(n) * r["volume_per_particle"]
        # (compute stress/atom: the stress times the particle's volume, tension positive)
        out[int(step)] = (v[:3] / area, v[3:] / int(n))
    return out


def test_patch_test_of_a_cut_body(tile):
    """The patch test on a body with free surfaces: a disc of radius 58 d cut from 4 x 4 copies
    of the tile, its outer ring (one rbond wide) held at the displacements of a uniform strain,
    the rest relaxed (fix dlsm/damp). Its core (3 rbond inside the rim, 7,900 particles) carries
    the periodic tile's mean stress and mean particle strain under the same strain within 1 %
    (the sampling of the packing; measured 0.25 %, and 1.4 % in a disc of 28 d), and the tile's
    stress is the continuum's with E = 1 (alpha_relaxed) and the tile's nu, within the tile's
    anisotropy (C66 2 % from isotropic: test above; measured 1.2 %). The affine start is 3 %
    stiffer, so the relaxed agreement is not the start's. The mean particle strain of a
    relaxed packing is 2 % below the strain imposed (measured 2.0-2.3 %): the least-squares
    strain of a particle does not see its neighbours' non-affine displacements in the mean
    (doc/compute_dlsm_strain_atom.rst)."""
    tool, data, r = tile
    periodic, cut = patch_means(tile, None), patch_means(tile, 58.0)
    exx, eyy, exy = PATCH_STRAIN
    nu = r["relaxed"]["nu"]
    C11, C12, C66 = 1 / (1 - nu * nu), nu / (1 - nu * nu), 1 / (2 * (1 + nu))
    continuum = np.array([C11 * exx + C12 * eyy, C12 * exx + C11 * eyy, 2 * C66 * exy])
    imposed = np.array(PATCH_STRAIN)
    s_per, e_per = periodic[6000]
    s_cut, e_cut = cut[6000]
    assert np.allclose(s_cut / s_per, 1, atol=0.01), (s_cut / s_per, e_cut / e_per)
    assert np.allclose(e_cut / e_per, 1, atol=0.01), (s_cut / s_per, e_cut / e_per)
    assert np.allclose(s_per / continuum, 1, atol=0.02), s_per / continuum
    assert np.all(np.abs(cut[0][0] / continuum - 1) > 0.02), cut[0][0] / continuum
    assert np.allclose(cut[0][1], imposed, rtol=1e-6)        # the start: exactly affine
    assert np.all((e_per / imposed > 0.95) & (e_per / imposed < 0.99)), e_per / imposed


@pytest.mark.parametrize("ultimate", ["deformation", "strain"])
def test_ultimate_law_breaks_exactly_the_bonds_beyond_it(tile, ultimate):
    """pair_style dlsm ... ultimate: under an affine stretch (change_box remap of the periodic
    tile, exx 2.4e-3, eyy -1.0e-3) the force computation breaks exactly the bonds whose normal
    deformation |F dX0| - |dX0|, worked out here from each bond's reference vector, exceeds
    Un (deformation: the paper's) or Un l0 / d (strain: d the shortest bond; a critical bond
    strain Un / d for every length). The two sets differ: under deformation the long bonds
    along x break first, under strain the bonds along x of every length. No bond lies within
    1e-6 of its threshold (asserted), so round-off decides none."""
    tool, data, _ = tile
    Un, exx, eyy = 2.0e-3, 2.4e-3, -1.0e-3
    r = run_ok(f"""
units lj
dimension 2
boundary p p p
atom_modify map array
read_data {data}
mass 1 1.0
pair_style dlsm 2.5 volume 1.0 alpha 3.0 ultimate {ultimate}
pair_coeff * * {E} {NU} {Un}
compute b all dlsm/bond/local dx0 dy0 state strength
run 0
change_box all x scale {1 + exx} y scale {1 + eyy} remap
run 0
write_dump all local bonds.dump c_b[*] modify format float %.17g
""")
    b = np.loadtxt(r.workdir / "bonds.dump", skiprows=9)
    dX = b[:, :2]
    l0 = np.linalg.norm(dX, axis=1)
    d = l0.min()
    un = np.linalg.norm(dX * [1 + exx, 1 + eyy], axis=1) - l0
    limit = Un * (l0 / d if ultimate == "strain" else 1.0)
    assert np.min(np.abs(un - limit) / limit) > 1e-6
    broken = b[:, 2] == 1
    assert 20 < broken.sum() < 0.5 * len(b)
    assert np.array_equal(broken, un > limit)
    # the bonds' strength factors: l0 / d under strain, 1 otherwise
    assert np.allclose(b[:, 3], l0 / d if ultimate == "strain" else 1.0, rtol=1e-12, atol=0)
    other = Un * (1.0 if ultimate == "strain" else l0 / d)
    assert not np.array_equal(un > limit, un > other)
    if ultimate == "strain":
        assert "breakable at the strain Un / d" in r.output


# ---- 3d: a periodic cube of the tool's random packing

RBOND3 = 1.8           # 25.6 bonds per particle on the 3d tile (sc with 18 bonds: 1.5 a)
STEPS3 = 10000         # relaxation steps (the constants change by < 1e-5 from 10,000 to 40,000)


@pytest.fixture(scope="module")
def cube(tmp_path_factory):
    tool = packing_tool()
    work = tmp_path_factory.mktemp("cube")
    tool.make_tile(LMP, work / "cube.data", size=10, seed=1, dim=3)
    return tool, work, tool.elastic(LMP, work / "cube.data", RBOND3, NU, steps=STEPS3, dim=3)


def test_3d_packing_alpha_gives_the_continuum_and_relaxes_isotropically(cube):
    """The 3d tile (10 d cube, 0.8 of fcc's particles: 1,131, 14,500 bonds): under an affine
    strain C11, C12 and C44 of the continuum with the tile's E and nu within 2.5 % (the
    sampling of the bond directions, 1/sqrt(14,500) = 0.8 %; measured 0.3 %); relaxed, C44
    within 2 % of the isotropic (C11 - C12) / 2 and nu within 2 % of the one asked (measured
    0.9 % and 0.7 %), and softer than the affine estimate (measured 5 %), which alpha_relaxed
    undoes."""
    tool, work, r = cube
    xyz, box = tool.read_positions(work / "cube.data", 3)
    assert xyz.shape == (1131, 3) and np.allclose(box, 10.0)
    lam, mu = lame(E, NU)
    a = r["affine"]
    for got, want in ((a["C11"], lam + 2 * mu), (a["C12"], lam), (a["C44"], mu)):
        assert got == pytest.approx(want, rel=0.025), r
    assert abs(r["relaxed"]["C44_over_isotropic"] - 1) < 0.02, r["relaxed"]
    assert abs(r["relaxed"]["nu"] / NU - 1) < 0.02, r["relaxed"]
    assert 0.85 < r["relaxed"]["E"] < r["affine"]["E"]
    assert "plane" not in r["pair_style"] and r["dimension"] == 3


def test_3d_body_of_copies_has_the_tile_constants(cube, tmp_path):
    """Two copies of the cube along x, given the tile's alpha_relaxed: E = 1 and the tile's nu
    after relaxing, to round-off (the copies move alike; asserted 1e-6)."""
    tool, work, r = cube
    run_ok(f"units lj\ndimension 3\natom_modify map array\nread_data {work / 'cube.data'}\n"
           f"replicate 2 1 1\nwrite_data {tmp_path / 'big.data'} nocoeff\n", workdir=tmp_path)
    big = tool.elastic(LMP, tmp_path / "big.data", RBOND3, NU, steps=STEPS3, dim=3)
    assert big["alpha"] == pytest.approx(r["alpha"], rel=1e-9)
    scale = big["alpha"] / r["alpha_relaxed"]
    assert big["relaxed"]["E"] * scale == pytest.approx(1.0, abs=1e-6)
    assert big["relaxed"]["nu"] == pytest.approx(r["relaxed"]["nu"], abs=1e-6)


@pytest.mark.parametrize("axis", ["x", "z"])
def test_3d_p_wave_speed_of_the_packing(cube, axis):
    """Ten cubes in a row (100 d, periodic): the longest longitudinal mode, held laterally by
    periodicity (uniaxial strain, C11 = lambda + 2 mu), runs at sqrt(C11 / rho) within 1 %
    (the packing's nu, 0.7 % from the one asked, moves it by 0.1 %; measured 0.13 % along x,
    0.01 % along z)."""
    tool, work, r = cube
    c = wave_speed(work / "cube.data", 10, axis, r, RBOND3, "", 3, 0.2, 2000)
    lam, mu = lame(E, NU)
    assert c == pytest.approx(np.sqrt(lam + 2 * mu), rel=0.01)


def test_2d_tool_refuses_a_3d_tile_and_3d_a_2d_one(cube, packing):
    tool, work, _ = cube
    with pytest.raises(SystemExit, match="a 3d packing"):
        tool.read_positions(work / "cube.data")
    with pytest.raises(SystemExit, match="a 2d packing"):
        tool.read_positions(packing[0], 3)


def test_3d_measure_refuses_plane_and_thickness(tmp_path):
    """--plane and --thickness mean nothing for a 3d tile: refused by name, not ignored."""
    import subprocess
    for extra in (["--plane", "strain"], ["--thickness", "2.0"]):
        p = subprocess.run([sys.executable, str(ROOT / "tools/dlsm_packing.py"), "measure",
                            str(tmp_path / "none.data"), "--dim", "3", "--rbond", "1.8", "--nu",
                            "0.2", *extra], capture_output=True, text=True)
        assert p.returncode != 0
        assert "--plane and --thickness are for 2d tiles" in p.stderr, p.stderr
