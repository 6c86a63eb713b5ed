"""Pre-existing cracks (dlsm_crack): exactly the bonds whose reference segment crosses the crack
are cut, independently of the number of ranks."""
import math

import numpy as np
import pytest

from lmp import run, run_ok

SC = """
units lj
atom_modify map array
boundary s s s
lattice sc 1.0
region box block 0 6 0 6 0 4
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * 2.5 0.19 0.1
compute b all pair dlsm
thermo_style custom step c_b[1] c_b[2]
thermo_modify norm no
timestep 0.05
run 0
"""


def test_axis_aligned_rect_cuts_every_bond_through_the_plane():
    # a rectangle covering the whole plane x = 2.5 of a 7 x 7 x 5 lattice: it cuts the bonds
    # between the planes x = 2 and x = 3: 7*5 axial, 2*6*5 (xy) and 2*7*4 (xz) diagonal
    r = run_ok(SC + 'dlsm_crack rect 2.5 -1 -1 0 9 0 0 0 9\nrun 0\n'
               'print "RESULT broken $(c_b[2]:%.1f)"\n')
    assert r["broken"] == 7 * 5 + 2 * 6 * 5 + 2 * 7 * 4
    assert "dlsm_crack rect: 151 bonds cut" in r.output


def test_partial_rect_stops_at_its_edge():
    # the same plane, but only for y < 2.2: a bond is cut where it meets the plane inside the
    # rectangle; axial bonds at y = 0, 1, 2 (3*5), xy diagonals meeting the plane at
    # y = 0.5, 1.5 (2 each per z: 2*2*5), xz diagonals at y = 0, 1, 2 (2*3*4)
    r = run_ok(SC + 'dlsm_crack rect 2.5 -1 -1 0 3.2 0 0 0 9\nrun 0\n'
               'print "RESULT broken $(c_b[2]:%.1f)"\n')
    assert r["broken"] == 3 * 5 + 2 * 2 * 5 + 2 * 3 * 4


HEX = """
units lj
dimension 2
atom_modify map array
boundary s s p
lattice hex 1.0
region box block 0 12 0 7 -0.5 0.5
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.1
pair_coeff * * 2.5 0.19 0.1
compute b all pair dlsm
thermo_style custom step c_b[1] c_b[2]
thermo_modify norm no
timestep 0.05
run 0
write_dump all custom atoms.dump id x y modify sort id format float %.16e
dlsm_crack segment 3.1 2.05 9.3 8.4 units box
run 0
print "RESULT broken $(c_b[2]:%.1f)"
"""


def crossing_pairs(pos, rbond, a, b):
    """Independent geometry: the index pairs (i < j) closer than rbond whose segment strictly
    crosses a-b."""
    def orient(o, u, v):
        return (u[0] - o[0]) * (v[1] - o[1]) - (u[1] - o[1]) * (v[0] - o[0])
    pairs = set()
    for i in range(len(pos)):
        d = np.linalg.norm(pos - pos[i], axis=1)
        for j in np.nonzero((d < rbond) & (np.arange(len(pos)) > i))[0]:
            p, q = pos[i], pos[j]
            if orient(a, b, p) * orient(a, b, q) < 0 and orient(p, q, a) * orient(p, q, b) < 0:
                pairs.add((i, int(j)))
    return pairs


@pytest.mark.parametrize("np_", [1, 4])
def test_inclined_segment_matches_independent_count(np_):
    r = run_ok(HEX, np=np_)
    pos = np.loadtxt(r.workdir / "atoms.dump", skiprows=9)[:, 1:3]
    want = len(crossing_pairs(pos, 1.1, (3.1, 2.05), (9.3, 8.4)))
    assert want > 10
    assert r["broken"] == want


def test_crack_errors():
    r = run(SC.replace("run 0\n", "") + "dlsm_crack segment 0 0 1 1\n")
    assert "issue run 0 before it" in (r.error() or "")
    r = run(SC + "dlsm_crack circle 0 0 1\n")
    assert "unknown crack shape circle (allowed: segment, rect, polygon)" in (r.error() or "")
    r = run(SC + "dlsm_crack segment 0 0 1\n")
    assert "needs 4 coordinates, got 3" in (r.error() or "")
    r = run(SC + "dlsm_crack segment 0 0 1 1 units furlongs\n")
    assert "unknown units value furlongs" in (r.error() or "")


def test_square_polygon_cuts_as_the_rect():
    # a square given as a polygon is the same crack as the rect with the same corners
    rect = run_ok(SC + 'dlsm_crack rect 2.5 -1 -1 0 3.2 0 0 0 9\nrun 0\nprint "RESULT broken $(c_b[2]:%.1f)"\n')
    poly = run_ok(SC + 'dlsm_crack polygon 4 2.5 -1 -1 2.5 2.2 -1 2.5 2.2 8 2.5 -1 8\nrun 0\n'
                  'print "RESULT broken $(c_b[2]:%.1f)"\n')
    assert "dlsm_crack polygon: " in poly.output
    assert rect["broken"] > 0 and poly["broken"] == rect["broken"]


def crosses_polygon_count(pos, rbond, verts):
    """Independent count for a planar polygon: pairs closer than rbond whose segment crosses
    the polygon's plane strictly inside it (winding number in the plane's own 2D frame)."""
    verts = np.asarray(verts, float)
    c = verts[0]
    e1 = verts[1] - c
    nrm = np.cross(e1, verts[2] - c)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(nrm / np.linalg.norm(nrm), e1)
    poly2 = np.c_[(verts - c) @ e1, (verts - c) @ e2]

    def inside(pt):
        angle = 0.0
        for k in range(len(poly2)):
            a, b = poly2[k] - pt, poly2[(k + 1) % len(poly2)] - pt
            angle += math.atan2(a[0] * b[1] - a[1] * b[0], a @ b)
        return abs(angle) > math.pi

    n = 0
    for i in range(len(pos)):
        d = np.linalg.norm(pos - pos[i], axis=1)
        for j in np.nonzero((d < rbond) & (np.arange(len(pos)) > i))[0]:
            sp, sq = (pos[i] - c) @ nrm, (pos[j] - c) @ nrm
            if sp * sq < 0:
                x = pos[i] + sp / (sp - sq) * (pos[j] - pos[i])
                if inside(np.array([(x - c) @ e1, (x - c) @ e2])):
                    n += 1
    return n


@pytest.mark.parametrize("np_", [1, 4])
def test_inclined_triangle_matches_independent_count(np_):
    # a tilted triangle inside the block cuts the bonds through it, the same on 1 and 4 ranks
    tri = [(1.3, 0.7, 0.6), (5.6, 1.4, 1.9), (2.2, 5.5, 3.3)]
    r = run_ok(SC + "write_dump all custom atoms.dump id x y z modify sort id format float %.16e\n"
               "dlsm_crack polygon 3 " + " ".join(f"{c}" for v in tri for c in v) + "\nrun 0\n"
               'print "RESULT broken $(c_b[2]:%.1f)"\n', np=np_)
    pos = np.loadtxt(r.workdir / "atoms.dump", skiprows=9)[:, 1:4]
    want = crosses_polygon_count(pos, 1.5, tri)
    assert want > 20
    assert r["broken"] == want


def test_polygon_errors():
    r = run(SC + "dlsm_crack polygon 2 0 0 0 1 1 1\n")
    assert "dlsm_crack polygon needs at least 3 vertices, got 2" in (r.error() or "")
    r = run(SC + "dlsm_crack polygon 4 0 0 0 1 0 0 1 1 0 0 1 0.5\n")
    assert "dlsm_crack polygon: the vertices are not in one plane (vertex" in (r.error() or "")
    r = run(SC + "dlsm_crack polygon 3 0 0 0 1 1 1 2 2 2\n")
    assert "dlsm_crack polygon: the vertices enclose no area" in (r.error() or "")
    r = run(SC.replace("run 0\n", "") + "dlsm_crack polygon 3 0 0 0 1 0 0 0 1 0\n")
    assert "issue run 0 before it" in (r.error() or "")
