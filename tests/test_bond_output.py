"""compute dlsm/bond/local: one row per bond, each bond once on any number of ranks, with the
deformations of the bond law checked against an affine stretch worked out here, the energies
summing to the pair's, the failure law holding for every intact bond, and a crack's bonds
found by independent geometry."""
import math

import numpy as np
import pytest

from lmp import run, run_ok
from test_crack import HEX, crossing_pairs

VALUES = ("batom1 batom2 state dist dx dy dz dx0 dy0 dz0 l0 un us unmax usmax strength "
          "engpot").split()
COL = {v: k for k, v in enumerate(VALUES)}
ALL = " ".join(VALUES)

SC = """
units lj
atom_modify map array
boundary {bnd}
lattice sc 1.0
region box block 0 {n} 0 {n} 0 {n}
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5 {pstyle}
pair_coeff * * 2.5 0.19 {Un}
thermo_modify norm no
timestep 0.05
compute b all dlsm/bond/local {values}
"""


def sc(n=5, bnd="p p p", pstyle="", Un="none", values=ALL):
    return SC.format(n=n, bnd=bnd, pstyle=pstyle, Un=Un, values=values)


def dump_bonds(name="bonds.dump"):
    return f"write_dump all local {name} c_b[*] modify format float %.17g\n"


def rows(r, name="bonds.dump"):
    """The rows of a local dump, sorted by (batom1, batom2)."""
    a = np.atleast_2d(np.loadtxt(r.workdir / name, skiprows=9))
    return a[np.lexsort((a[:, COL["batom2"]], a[:, COL["batom1"]]))]


def test_affine_stretch_gives_the_deformations_of_each_bond():
    """A periodic sc block stretched by exx = 1e-4, eyy = -4e-5 (change_box remap: every bond
    deformed affinely, F = diag(1 + exx, 1 + eyy, 1)). Then, for every bond: x_j - x_i = F dX0
    to round-off; un = |F dX0| - |dX0| to round-off; and the strain fit is exact, so the shear
    deformation is l0 |eps n - (n.eps.n) n| with the small strain eps = diag(exx, eyy, 0), up
    to terms of relative size e (1e-4): within 1e-3 of the largest us. On 2 ranks; a compute of
    a group lists exactly the bonds with both atoms in it."""
    exx, eyy = 1e-4, -4e-5
    r = run_ok(sc() + f"""
region half block INF 2.5 INF INF INF INF
group half region half
compute bh half dlsm/bond/local batom1 batom2
run 0
change_box all x scale {1 + exx} y scale {1 + eyy} remap
run 0
write_dump all custom atoms.dump id x modify sort id
write_dump all local half.dump c_bh[*]
""" + dump_bonds(), np=2)
    b = rows(r)
    # a group lists the bonds with both atoms in it (here every partner is present)
    x = np.loadtxt(r.workdir / "atoms.dump", skiprows=9)
    inside = set(x[x[:, 1] < 2.5, 0].astype(int))
    want = {(int(p), int(q)) for p, q in b[:, :2] if p in inside and q in inside}
    got = {(int(p), int(q)) for p, q in np.loadtxt(r.workdir / "half.dump", skiprows=9)}
    assert len(want) > 100 and got == want
    n = 125
    assert len(b) == n * 18 // 2    # each of the 18 bonds per site once
    assert np.all(b[:, COL["batom1"]] < b[:, COL["batom2"]])
    assert np.all(b[:, COL["state"]] == 0)
    dX = b[:, [COL["dx0"], COL["dy0"], COL["dz0"]]]
    F = np.diag([1 + exx, 1 + eyy, 1.0])
    dx = dX @ F.T
    assert np.abs(b[:, [COL["dx"], COL["dy"], COL["dz"]]] - dx).max() < 1e-12
    l0 = np.linalg.norm(dX, axis=1)
    assert np.abs(b[:, COL["l0"]] - l0).max() < 1e-14
    un = np.linalg.norm(dx, axis=1) - l0
    assert np.abs(b[:, COL["un"]] - un).max() < 1e-13
    eps = np.diag([exx, eyy, 0.0])
    nvec = dx / np.linalg.norm(dx, axis=1)[:, None]
    en = nvec @ eps
    nen = np.einsum("ij,ij->i", en, nvec)
    us = l0 * np.linalg.norm(en - nen[:, None] * nvec, axis=1)
    assert us.max() > 5e-5
    assert np.abs(b[:, COL["us"]] - us).max() < 1e-3 * us.max()
    # unbreakable material: no ultimate deformations, strength factors 1
    assert np.all(np.isinf(b[:, COL["unmax"]])) and np.all(np.isinf(b[:, COL["usmax"]]))
    assert np.all(b[:, COL["strength"]] == 1.0)


HEX_PLATE = """
units lj
dimension 2
atom_modify map array
boundary s s p
lattice hex 1.0
region box block 0 10 0 6 -0.5 0.5
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.1 plane stress thickness 1.0 {pstyle}
pair_coeff * * 2.5 0.19 {Un}
thermo_modify norm no
timestep 0.05
compute b all dlsm/bond/local {values}
"""


@pytest.mark.parametrize("model", ["sc shear", "sc normal only", "sc conservative",
                                   "sc normal/shear failure", "hex mirror"])
def test_bond_energies_sum_to_the_pair_energy(model):
    """Random displacements of up to 0.04 spacing, twice, after the bonds are made: bonds
    stretched beyond Un = 0.03 break at the next force computation (and act as broken), and
    broken pairs the second displacement compresses keep a contact. The energies of the rows (intact springs, contacts) sum to the pair's
    potential energy, which the force pass tallies separately: equal to round-off (1e-12),
    with some bonds broken and some contacts carrying energy."""
    pstyle = {"sc shear": "", "sc normal only": "shear no", "sc conservative": "shear conservative",
              "sc normal/shear failure": "failure normal/shear", "hex mirror": "surface mirror"}[model]
    Un = "0.03 0.03" if "normal/shear" in model else "0.03"
    base = (HEX_PLATE.format(pstyle=pstyle, Un=Un, values=ALL) if model.startswith("hex")
            else sc(n=4, bnd="s s s", pstyle=pstyle, Un=Un))
    r = run_ok(base + """
run 0
displace_atoms all random 0.04 0.04 0.04 4821 units box
run 0
displace_atoms all random 0.04 0.04 0.04 7203 units box
compute e all reduce sum c_b[17] inputs local
compute nb all reduce sum c_b[3] inputs local
thermo_style custom step pe c_e c_nb
thermo_modify norm no
run 0
print "RESULT pe $(pe:%.17g)"
print "RESULT sum $(c_e:%.17g)"
print "RESULT nbroken $(c_nb:%.17g)"
""" + dump_bonds())
    b = rows(r)
    assert r["nbroken"] > 5
    contacts = (b[:, COL["state"]] == 1) & (b[:, COL["engpot"]] > 0)
    assert contacts.sum() > 0
    assert abs(r["sum"] - r["pe"]) < 1e-12 * abs(r["pe"])


def test_each_bond_once_and_the_same_rows_on_two_ranks():
    """A periodic block (bonds across the box and across the ranks' boundary) after a short
    breaking run: the rows of 2 ranks are those of 1, each bond once. The run is deterministic
    without damping; the positions on 2 ranks differ at round-off (other force-sum order), so
    the values agree to 1e-9."""
    script = sc(n=6, Un="0.02") + """
velocity all create 0.02 5811 loop geom
fix 1 all nve
run 40
""" + dump_bonds()
    one, two = rows(run_ok(script)), rows(run_ok(script, np=2))
    assert len(one) == 216 * 9
    assert np.array_equal(one[:, :3], two[:, :3])
    assert 0 < one[:, COL["state"]].sum() < len(one)
    # broken pairs farther apart than rbond have NaN geometry, on both (and unmax is inf)
    finite = np.isfinite(one)
    assert np.array_equal(finite, np.isfinite(two)) and np.isnan(one).any()
    assert np.abs(one[finite] - two[finite]).max() < 1e-9


# the block's ends pulled apart
PULL = """
region lo block INF 0.5 INF INF INF INF
region hi block 6.5 INF INF INF INF INF
group lo region lo
group hi region hi
velocity lo set -0.02 0 0
velocity hi set 0.02 0 0
fix 1 all nve
compute p all pair dlsm
"""


def test_intact_bonds_lie_within_their_strength_after_breaking():
    """A Weibull-heterogeneous block pulled apart at its ends: at the dump's step the force pass
    has broken every bond beyond lambda Un, so each intact bond has un <= unmax; each row's
    unmax is its strength factor times the material's Un."""
    Un = 0.01
    r = run_ok(sc(n=8, bnd="s s s", pstyle="weibull 6 7291", Un=str(Un)) + PULL + "run 300\n"
               + dump_bonds())
    b = rows(r)
    intact = b[:, COL["state"]] == 0
    assert 0 < (~intact).sum() < len(b)
    assert b[:, COL["strength"]].std() > 0.05    # heterogeneous
    assert np.all(b[intact, COL["un"]] <= b[intact, COL["unmax"]])
    assert np.abs(b[:, COL["unmax"]] - Un * b[:, COL["strength"]]).max() < 1e-15



def test_load_ratio_of_compute_pair():
    """compute pair dlsm's 6th value, the largest load ratio of the intact bonds. Under an
    affine stretch exx of a periodic block the most loaded bonds are those along x, with
    un = exx l0 (l0 = 1): the ratio is exx / Un to round-off (here 0.1); 0 where no bond can
    break. In a Weibull block pulled apart under the normal and shear criteria it is the
    largest of un / unmax and us / usmax over the intact rows of compute dlsm/bond/local
    (1e-12), below 1 (the force pass broke every bond beyond); the same on 2 ranks and on
    2 threads, to the round-off by which their positions differ."""
    exx, Un = 1e-4, 1e-3
    stretch = f"""
compute p all pair dlsm
thermo_style custom step c_p[6]
run 0
change_box all x scale {1 + exx} remap
run 0
print "RESULT ratio $(c_p[6]:%.17g)"
"""
    r = run_ok(sc(Un=str(Un)) + stretch, np=2)
    assert abs(r["ratio"] - exx / Un) < 1e-9 * exx / Un
    assert run_ok(sc() + stretch)["ratio"] == 0.0
    script = sc(n=8, bnd="s s s", pstyle="weibull 6 7291 failure normal/shear",
                Un="0.01 0.006") + PULL + """
thermo_style custom step c_p[6]
run 150
print "RESULT ratio $(c_p[6]:%.17g)"
""" + dump_bonds()
    one = run_ok(script)
    b = rows(one)
    intact = b[:, COL["state"]] == 0
    assert 0 < (~intact).sum() < len(b)
    want = np.max(np.maximum(b[intact, COL["un"]] / b[intact, COL["unmax"]],
                             b[intact, COL["us"]] / b[intact, COL["usmax"]]))
    assert 0.5 < want < 1 and abs(one["ratio"] - want) < 1e-12
    two = run_ok(script, np=2)
    threads = run_ok("package omp 2\nsuffix omp\n" + script)
    for other in (two, threads):
        assert abs(other["ratio"] - want) < 1e-9

def test_a_crack_lists_exactly_the_bonds_it_crosses_as_broken():
    """dlsm_crack on the 2d hex plate of test_crack: the broken rows are the pairs whose
    segment crosses the crack by independent geometry, selection by `bonds` splits the rows."""
    script = HEX.replace("compute b all pair dlsm", "compute b all pair dlsm\n"
                         "compute bl all dlsm/bond/local batom1 batom2 state\n"
                         "compute bi all dlsm/bond/local batom1 batom2 bonds intact\n"
                         "compute bb all dlsm/bond/local batom1 batom2 bonds broken")
    script += "".join(f"write_dump all local {c}.dump c_{c}[*]\n" for c in ("bl", "bi", "bb"))
    r = run_ok(script, np=2)
    atoms = np.loadtxt(r.workdir / "atoms.dump", skiprows=9)
    ids, pos = atoms[:, 0].astype(int), atoms[:, 1:3]
    want = {(ids[i], ids[j]) for i, j in crossing_pairs(pos, 1.1, (3.1, 2.05), (9.3, 8.4))}

    def pairs(name, broken=None):
        a = np.loadtxt(r.workdir / f"{name}.dump", skiprows=9)
        if broken is not None:
            a = a[a[:, 2] == broken]
        return {(int(p), int(q)) for p, q in a[:, :2]}
    assert len(want) > 10
    assert pairs("bl", broken=1) == want
    assert pairs("bb") == want
    assert pairs("bi") == pairs("bl", broken=0)
    assert len(pairs("bl")) == len(pairs("bi")) + len(want)


def test_group_and_a_partner_beyond_the_ghosts():
    """The block cut through by a crack plane and its upper half moved 10 spacings away: the
    cut bonds' partners are farther than rbond (on 2 ranks split in z, on the other rank beyond
    its ghost atoms), so their geometry is NaN on 1 and 2 ranks alike, while their IDs, state
    and reference vector stay; a group of the lower half lists only bonds within it (the cut
    ones by their lower-ID end, which is there)."""
    script = sc(n=4, bnd="s s s").replace("create_box", "processors 1 1 * \ncreate_box") + """
run 0
dlsm_crack rect -1 -1 1.5 9 0 0 0 9 0
region top block INF INF INF INF 1.6 INF
group top region top
group bottom subtract all top
displace_atoms top move 0 0 10 units box
compute bg bottom dlsm/bond/local batom1 batom2 state dist dz0
run 0
""" + dump_bonds() + "write_dump all local bottom.dump c_bg[*] modify format float %.17g\n"
    r = run_ok(script, np=2)
    b = rows(r)
    one = rows(run_ok(script))
    assert np.array_equal(np.isnan(one), np.isnan(b))
    assert np.array_equal(one[~np.isnan(one)], b[~np.isnan(b)])
    cut = np.isnan(b[:, COL["dist"]])
    assert np.all(b[cut, COL["state"]] == 1)
    assert cut.sum() == 5 * 5 + 2 * 4 * 5 * 2    # axial and the two diagonal families
    assert np.all(np.abs(b[cut, COL["dz0"]]) == 1.0)
    g = np.loadtxt(r.workdir / "bottom.dump", skiprows=9)
    # bottom: the 2 lower layers' own bonds (5 x 5 sites: 2*4*5 axial and 2*4*4 diagonal in a
    # layer; 25 axial and 2*2*4*5 diagonal between the layers) and the cut ones
    inside = 2 * (2 * 4 * 5 + 2 * 4 * 4) + 25 + 2 * 2 * 4 * 5
    assert len(g) == inside + cut.sum()
    assert np.isnan(g[:, 3]).sum() == cut.sum()


@pytest.mark.parametrize("tail, message", [
    ("compute c all dlsm/bond/local\n",
     "Illegal compute dlsm/bond/local command: expected at least one value (batom1, batom2, state, "
     "dist, dx, dy, dz, dx0, dy0, dz0, l0, un, us, unmax, usmax, strength, engpot)"),
    ("compute c all dlsm/bond/local bonds all\n",
     "Illegal compute dlsm/bond/local command: expected at least one value"),
    ("compute c all dlsm/bond/local dist force\n",
     "Compute dlsm/bond/local: unknown value force (allowed: batom1,"),
    ("compute c all dlsm/bond/local dist bonds cracked\n",
     "Compute dlsm/bond/local: unknown bonds value cracked (allowed: all, intact, broken)"),
    ("compute c all dlsm/bond/local dist bonds\n",
     "Compute dlsm/bond/local: keyword bonds needs a value (all, intact, broken)"),
    ("compute c all dlsm/bond/local dist bonds all every 10\n",
     "Compute dlsm/bond/local: unknown keyword every (allowed: bonds)"),
])
def test_input_errors(tail, message):
    r = run(sc(n=2, values="dist") + tail)
    assert message in (r.error() or "")


def test_requires_pair_dlsm():
    r = run(sc(n=2, values="dist").replace("pair_style dlsm 1.5 ", "pair_style zero 1.5")
            .replace("pair_coeff * * 2.5 0.19 none", "pair_coeff * *") + "run 0\n")
    assert "Compute dlsm/bond/local requires pair_style dlsm" in (r.error() or "")


RECORD = "batom1 batom2 step time x y z mode erel un us".split()
REC = {v: k for k, v in enumerate(RECORD)}


def local_dump_rows(path):
    """All rows of a multi-snapshot local dump, with the step of each snapshot."""
    out, lines, k = [], path.read_text().splitlines(), 0
    while k < len(lines):
        step, n = int(lines[k + 1]), int(lines[k + 3])
        for line in lines[k + 9:k + 9 + n]:
            out.append([step] + [float(v) for v in line.split()])
        k += 9 + n
    return np.array(out).reshape(-1, len(RECORD) + 1)


def pulled_block(np_=1, every=10, extra="", pstyle="weibull 6 7291 failure normal/shear",
                 Un="0.01 0.006", steps=300):
    script = sc(n=8, bnd="s s s", pstyle=pstyle, Un=Un, values="batom1 batom2 state") + PULL + f"""
fix br all dlsm/broken {every} {" ".join(RECORD)}
dump 1 all local {every} rec.dump f_br[*]
dump_modify 1 format float %.17g
{extra}
run {steps}
print "RESULT ereleased $(c_p[4]:%.17g)"
print "RESULT broken $(c_p[2]:%.17g)"
""" + dump_bonds()
    return run_ok(script, np=np_)


def test_record_of_breaks_is_every_broken_bond_once_with_its_energy():
    """A Weibull block pulled apart, with the normal and shear criteria: the rows published every
    10 steps are exactly the bonds broken at the end (compute dlsm/bond/local), each once, each
    published at the first multiple of 10 at or after the step it broke, with time = step dt;
    their released energies sum to the pair's tally (to round-off); a row of mode 1 (normal)
    was beyond lambda Un when it broke, one of mode 2 (shear) within it and beyond lambda Us."""
    r = pulled_block()
    rec = local_dump_rows(r.workdir / "rec.dump")
    pub, rec = rec[:, 0], rec[:, 1:]
    pairs = [(int(a), int(b)) for a, b in rec[:, :2]]
    assert len(pairs) == len(set(pairs)) > 100
    bonds = rows(r)
    broken = {(int(a), int(b)) for a, b, s in bonds if s == 1}
    assert set(pairs) == broken
    assert len(broken) == r["broken"]
    step = rec[:, REC["step"]]
    assert np.all((pub - 10 < step) & (step <= pub))
    assert np.allclose(rec[:, REC["time"]], step * 0.05, rtol=1e-12, atol=0)
    assert abs(rec[:, REC["erel"]].sum() - r["ereleased"]) < 1e-12 * r["ereleased"]
    # the strength factors of the bonds: from the bond output at the end (unchanged by breaking)
    lam = {}
    out = run_ok(sc(n=8, bnd="s s s", pstyle="weibull 6 7291 failure normal/shear",
                    Un="0.01 0.006", values="batom1 batom2 strength") + "run 0\n" + dump_bonds())
    for a, b, s in np.loadtxt(out.workdir / "bonds.dump", skiprows=9):
        lam[(int(a), int(b))] = s
    lam_rec = np.array([lam[p] for p in pairs])
    mode = rec[:, REC["mode"]]
    assert (mode == 1).sum() > 10 and (mode == 2).sum() > 10
    n1, n2 = mode == 1, mode == 2
    assert np.all(rec[n1, REC["un"]] > 0.01 * lam_rec[n1])
    assert np.all(rec[n2, REC["un"]] <= 0.01 * lam_rec[n2])
    assert np.all(rec[n2, REC["us"]] > 0.006 * lam_rec[n2])


def test_record_midpoints_and_the_same_record_on_ranks_and_threads():
    """Published every step beside a dump of the positions: each row's midpoint is that of its
    two atoms at its step (no periodic image here), to round-off. On 2 ranks and on 2 OpenMP
    threads the same bonds break at the same steps (positions agree to round-off, far from a
    decision in this run: the sets are compared exactly)."""
    extra = "dump 2 all custom 1 atoms.dump id x y z\ndump_modify 2 format float %.17g sort id"
    r = pulled_block(every=1, extra=extra, steps=120)
    rec = local_dump_rows(r.workdir / "rec.dump")[:, 1:]
    assert len(rec) > 50
    text = (r.workdir / "atoms.dump").read_text().splitlines()
    nat = int(text[3])
    frames = {}
    for k in range(0, len(text), nat + 9):
        a = np.array([[float(v) for v in line.split()] for line in text[k + 9:k + 9 + nat]])
        frames[int(text[k + 1])] = a[:, 1:4]
    for row in rec:
        x = frames[int(row[REC["step"]])]
        mid = 0.5 * (x[int(row[0]) - 1] + x[int(row[1]) - 1])
        assert np.abs(mid - row[[REC["x"], REC["y"], REC["z"]]]).max() < 1e-12

    def record(run_):
        a = local_dump_rows(run_.workdir / "rec.dump")[:, 1:]
        return sorted((int(p), int(q), int(s)) for p, q, s in a[:, :3])
    want = record(r)
    assert record(pulled_block(np_=2, every=1, steps=120)) == want
    omp = pulled_block(every=1, steps=120, extra="").workdir    # (serial again, for the order)
    threaded = run_ok("package omp 2\nsuffix omp\n" + (omp / "in.test").read_text())
    assert record(threaded) == want
    # one rank on threads: the rows in the serial order too
    a = local_dump_rows(threaded.workdir / "rec.dump")[:, 1:4]
    b = local_dump_rows(omp / "rec.dump")[:, 1:4]
    assert np.array_equal(a, b)


@pytest.mark.parametrize("tail, message", [
    ("fix r all dlsm/broken 10\n",
     "Illegal fix dlsm/broken command: expected fix ID group dlsm/broken N value ... (batom1, "
     "batom2, step, time, x, y, z, mode, erel, un, us)"),
    ("fix r all dlsm/broken 0 x\n", "Fix dlsm/broken: N must be > 0, got 0"),
    ("fix r all dlsm/broken 10 x force\n", "Fix dlsm/broken: unknown value force (allowed: batom1,"),
])
def test_record_input_errors(tail, message):
    r = run(sc(n=2, values="dist") + tail)
    assert message in (r.error() or "")


def test_record_requires_pair_dlsm():
    r = run(sc(n=2, values="dist").replace("pair_style dlsm 1.5 ", "pair_style zero 1.5")
            .replace("pair_coeff * * 2.5 0.19 none", "pair_coeff * *")
            .replace("compute b all dlsm/bond/local dist", "fix r all dlsm/broken 1 x") + "run 0\n")
    assert "Fix dlsm/broken requires pair_style dlsm" in (r.error() or "")
