"""Regression of examples/sphere_blast (the paper's Fig. 20) on 2 mm particles: the octant with
its symmetry planes stores the blast's work and runs the same on 1 and 2 ranks; the weak
material's crack reaches the outer surface first and breaks more; and the octant is a sphere:
a static pressure in the source gives Lame's thick-sphere displacements."""
import sys

import numpy as np
import pytest

from lmp import ROOT, run_example

sys.path.insert(0, str(ROOT / "tools"))
from dlsm_pattern import snapshots  # noqa: E402

EXAMPLE = ROOT / "examples" / "sphere_blast" / "in.sphere_blast"
D = 0.002
E, NU, A, B = 35.0e9, 0.21, 0.020, 0.050      # in.sphere_blast's material and radii


def blast(np_=1, tail="", **variables):
    r = run_example(EXAMPLE, np_, tail, **{"d": D, "name": "t", **variables})
    return np.loadtxt(r.workdir / "sphere_t.txt", unpack=True), r


@pytest.fixture(scope="module")
def elastic():
    # no bond breaks (Un / d = 1); shear conservative: the shear force is the gradient of the
    # stored energy (the paper's, shear yes, is not: 1e-3 of the work at 1 mm)
    return [blast(np_, Unstar=1.0, tend=40e-6, shear="conservative")[0] for np_ in (1, 2)]


def test_elastic_work_is_stored(elastic):
    """elastic + kinetic energy equals the blast's work at every output, 1e-3 of the largest
    work (O(dt^2): velocity Verlet and the trapezoid rule of the power; measured 7.4e-5 on
    1 mm particles): the symmetry planes (fix setforce along their normals, on particles that
    do not move along them) do no work."""
    t, W, pe, ke, rel, broken, area, nsurf = elastic[0]
    assert broken[-1] == 0 and W.max() > 0
    assert np.max(np.abs(pe + ke - W)) < 1e-3 * W.max()


def test_elastic_blast_same_on_two_ranks(elastic):
    one, two = elastic
    for a, b in zip(one[1:4], two[1:4]):
        assert np.max(np.abs(a - b)) < 1e-9 * np.max(np.abs(a))


def test_weak_material_cracks_the_surface_first():
    """The paper's Fig. 20: with Un* 2.5e-3 mm the crack reaches the outer surface before it
    does with 3.5e-3 mm (the paper: 8 us earlier; this example at 1 mm: 6.7 us), and more
    bonds break (twice as many at 1 mm). Asserted: earlier by at least two outputs (1.5 us),
    and at least 1.3 times the broken bonds (measured here: 6.0 us earlier, 3.3 times)."""
    first, broken = {}, {}
    for name, u in (("weak", 2.5e-3), ("strong", 3.5e-3)):
        t, W, pe, ke, rel, b, area, nsurf = blast(Unstar=u)[0]
        assert np.any(nsurf > 0), name
        first[name] = t[np.argmax(nsurf > 0)]
        broken[name] = b[-1]
    assert first["strong"] - first["weak"] > 1.5e-6, first
    assert broken["weak"] > 1.3 * broken["strong"], broken


def lame(r, p):
    """Radial displacement of a thick-walled sphere (inner radius A, outer B) under an inner
    pressure p (Timoshenko and Goodier, Theory of Elasticity, Sec. 141)."""
    return p * A ** 3 / (E * (B ** 3 - A ** 3)) * ((1 - 2 * NU) * r + (1 + NU) * B ** 3 / (2 * r * r))


def test_static_pressure_gives_lame():
    """A pressure raised over 100 us to 100 MPa and held, with fix dlsm/damp: the particles'
    radial displacements, averaged over a shell at the source's wall, at mid-wall and at the
    outer surface, against Lame's solution with the pressure acting at the source's radius
    and the free surface at the outer radius. The lattice's sphere is a staircase of R/d = 25
    steps here, and the wall 15 particles thick: the discretisation error, measured 2, 7 and
    7 % (inner, mid, outer) at 2 mm and 0.8, 2.1 and 2.5 % at 1 mm, falls with d (so does the
    spread of the outer surface's displacements with direction: 7 % and 2.5 %, the surface
    softer near the axes, where it is a flat lattice face, than toward (1, 1, 1), where it is
    stepped). Asserted at 2 mm: 5 % at the wall, 10 % at mid-wall and outside."""
    p = 1.0e8
    (t, W, pe, ke, rel, broken, area, nsurf), r = blast(
        Unstar=1.0, p0=p, trise=100e-6, tpulse=1.0, tend=300e-6, chi=0.7, every=100,
        tail="\nwrite_dump all custom dump.end id x y z\n")
    step, cols, rows = list(snapshots(str(r.workdir / "dump.end")))[-1]
    x = rows[:, [cols.index(c) for c in ("x", "y", "z")]]
    x0 = np.round(x / D) * D            # the lattice points: displacements are << d
    r0 = np.linalg.norm(x0, axis=1)
    u = np.einsum("ij,ij->i", x - x0, x0) / r0
    shells = [(r0 < A + D, 0.05), (np.abs(r0 - 0.5 * (A + B)) < 0.5 * D, 0.10),
              (r0 > B - 1.5 * D, 0.10)]
    for shell, tol in shells:
        assert shell.sum() > 100
        ratio = u[shell].mean() / lame(r0[shell].mean(), p)
        assert abs(ratio - 1) < tol, ratio
