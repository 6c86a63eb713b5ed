"""An independent reference for the elastic Brazilian disc: plane-stress finite elements of a disc
loaded by point forces anywhere in it (numpy and scipy only; nothing of the DLSM package).

Two bodies:
- the smooth disc of radius R (`disc_mesh`): nodes on rings of radius k h (k = 0..n, the last
  on R, round(2 pi k) nodes each) and their Delaunay triangles. With loads on the rim it gives
  the analytic Brazilian centre stresses (`analytic`; checked by `main` and the tests);
- the body a particle model fills (`cells_mesh`): the union of the square cells of side d
  around its sites, a staircase at the scale d where the body's outline is curved. This is the
  continuum that a lattice of particles represents (each particle stands for its cell, and
  `pair_style dlsm ... surface mirror` makes every cell's energy that of the bulk), so a
  lattice's elastic constants are measured against it, with each load where the lattice
  applies it (at its particle's centre, a node of the mesh).

Linear (constant-strain) triangles. A point force goes to the nodes of the triangle holding it
by its barycentric coordinates (the consistent load of a point force). Rigid-body modes are
removed by holding the node at the centre and the x displacement of its nearest neighbour on the
+y axis; the loads must be self-equilibrated (radial forces through the centre are). In plane
stress on a simply connected body loaded at points, the stresses do not depend on E and nu
(Michell): they are returned as the strains of the least-squares cubic fit of the displacements
around the centre that tests/test_surface.py applies to the lattice, times the plane-stress
stiffness. Fitted at the same points as the lattice (its sites, nodes of the cells mesh), the fit's
own bias is the same in both.

    /usr/bin/python3 fe_disc.py [--h 0.4 0.2 0.1]   (the smooth disc under rim loads: FE / analytic)
"""
import argparse
import math

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("numpy", "scipy")

import numpy as np  # noqa: E402
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.spatial import Delaunay

E, NU = 1.0, 0.21          # any: the returned stresses do not depend on them
FIT_RADIUS = 3.0           # of the centre-strain fit, in the length unit of the body (mm)


def disc_mesh(R, h):
    """Nodes (centre first) and triangles of the smooth disc of radius R, size about h."""
    n = max(1, round(R / h))
    pts = [np.zeros((1, 2))]
    for k in range(1, n + 1):
        m = max(6, round(2 * math.pi * k))
        a = 2 * math.pi * (np.arange(m) + 0.5 * (k % 2)) / m + math.pi / 2
        pts.append(R * k / n * np.c_[np.cos(a), np.sin(a)])
    xy = np.concatenate(pts)
    return xy, Delaunay(xy).simplices


def cells_mesh(sites, d, sub=8):
    """Nodes and triangles of the union of the square cells of side d centred at sites (x, y),
    on multiples of d; each cell in sub x sub squares of two triangles (sub even: the sites are
    nodes)."""
    ij = np.unique(np.round(np.asarray(sites, dtype=float) / d).astype(np.int64), axis=0)
    lo = ij.min(0)
    h = d / sub
    p, q = np.meshgrid(np.arange(sub), np.arange(sub), indexing="ij")
    a = ((ij[:, 0] - lo[0]) * sub)[:, None] + p.ravel()          # (cells, sub^2) corners
    b = ((ij[:, 1] - lo[1]) * sub)[:, None] + q.ravel()
    m = (ij[:, 1].max() - lo[1] + 1) * sub + 1                  # grid points along y
    n00, n10, n11, n01 = a * m + b, (a + 1) * m + b, (a + 1) * m + b + 1, a * m + b + 1
    tri = np.concatenate([np.stack([n00, n10, n11], -1).reshape(-1, 3),
                          np.stack([n00, n11, n01], -1).reshape(-1, 3)])
    used, tri = np.unique(tri, return_inverse=True)
    xy = np.c_[used // m, used % m] * h + (lo - 0.5) * d
    return xy, tri.reshape(-1, 3)


def cst_stiffness(xy, tri, t):
    """Element stiffnesses (ne, 6, 6) and dof maps of constant-strain triangles, plane stress."""
    p = xy[tri]                                               # (ne, 3, 2)
    b = np.stack([p[:, 1, 1] - p[:, 2, 1], p[:, 2, 1] - p[:, 0, 1], p[:, 0, 1] - p[:, 1, 1]], 1)
    c = np.stack([p[:, 2, 0] - p[:, 1, 0], p[:, 0, 0] - p[:, 2, 0], p[:, 1, 0] - p[:, 0, 0]], 1)
    area = 0.5 * (b[:, 0] * c[:, 1] - b[:, 1] * c[:, 0])
    assert np.all(area > 0), "mesh has inverted triangles"
    B = np.zeros((tri.shape[0], 3, 6))
    B[:, 0, 0::2] = b
    B[:, 1, 1::2] = c
    B[:, 2, 0::2] = c
    B[:, 2, 1::2] = b
    B /= (2 * area)[:, None, None]
    D = E / (1 - NU * NU) * np.array([[1, NU, 0], [NU, 1, 0], [0, 0, (1 - NU) / 2]])
    Ke = np.einsum("eki,kl,elj->eij", B, D, B) * (area * t)[:, None, None]
    dofs = np.empty((tri.shape[0], 6), dtype=np.int64)
    dofs[:, 0::2] = 2 * tri
    dofs[:, 1::2] = 2 * tri + 1
    return Ke, dofs


def locate(xy, tri, point):
    """The triangle holding point and the point's barycentric coordinates in it."""
    p = xy[tri]
    v0, v1, w = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0], point - p[:, 0]
    det = v0[:, 0] * v1[:, 1] - v0[:, 1] * v1[:, 0]
    l1 = (w[:, 0] * v1[:, 1] - w[:, 1] * v1[:, 0]) / det
    l2 = (v0[:, 0] * w[:, 1] - v0[:, 1] * w[:, 0]) / det
    lam = np.c_[1 - l1 - l2, l1, l2]
    k = np.argmax(lam.min(1))
    return k, lam[k], lam[k].min()


def displacements(xy, tri, t, points, forces):
    """Nodal displacements (n, 2) of the body under point forces (x, y) at points."""
    Ke, dofs = cst_stiffness(xy, tri, t)
    nn = xy.shape[0]
    rows = np.repeat(dofs, 6, axis=1).ravel()
    cols = np.tile(dofs, (1, 6)).ravel()
    K = sp.coo_matrix((Ke.ravel(), (rows, cols)), shape=(2 * nn, 2 * nn)).tocsr()
    f = np.zeros(2 * nn)
    for point, force in zip(np.asarray(points, dtype=float), np.asarray(forces, dtype=float)):
        k, lam, inside = locate(xy, tri, point)
        # a point on a smooth disc's rim lies outside its polygon by h^2 / (8 R), a few
        # hundredths of the triangle's size: onto the triangle's edge
        assert inside > -0.05, f"load point {point} lies outside the body"
        lam = np.clip(lam, 0, None) / np.clip(lam, 0, None).sum()
        np.add.at(f, 2 * tri[k], lam * force[0])
        np.add.at(f, 2 * tri[k] + 1, lam * force[1])
    size = np.abs(xy).max()
    r = np.hypot(xy[:, 0], xy[:, 1])
    centre = np.argmin(r)
    assert r[centre] < 1e-9 * size, "the body has no node at its centre"
    up = np.flatnonzero((np.abs(xy[:, 0]) < 1e-9 * size) & (xy[:, 1] > 1e-9 * size))
    nb = up[np.argmin(xy[up, 1])]                              # the centre's neighbour on +y
    fixed = np.array([2 * centre, 2 * centre + 1, 2 * nb])
    free = np.setdiff1d(np.arange(2 * nn), fixed)
    u = np.zeros(2 * nn)
    u[free] = spla.spsolve(K[free][:, free].tocsc(), f[free])
    return u.reshape(-1, 2)


def centre_strains(xy, u, radius=FIT_RADIUS, z=None):
    """exx, eyy at the centre: the least-squares cubic displacement field of the points within
    radius of it (tests/test_surface.py applies the same fit to the lattice's particles, with a
    term linear in their z, the coordinate across the plate, in z)."""
    m = np.hypot(xy[:, 0], xy[:, 1]) < radius
    X, Y = xy[m, 0], xy[m, 1]
    A = np.c_[np.ones(m.sum()), X, Y, X * X, X * Y, Y * Y, X ** 3, X * X * Y, X * Y * Y, Y ** 3]
    if z is not None:
        A = np.c_[A, z[m]]
    exx = np.linalg.lstsq(A, u[m, 0], rcond=None)[0][1]
    eyy = np.linalg.lstsq(A, u[m, 1], rcond=None)[0][2]
    return exx, eyy


def centre_stresses(xy, tri, t, points, forces, fit_at=None):
    """sxx, syy at the body's centre under the point forces (force / area units), from the fit
    at the nodes for which fit_at is true (all nodes if None)."""
    u = displacements(xy, tri, t, points, forces)
    m = np.ones(len(xy), dtype=bool) if fit_at is None else fit_at
    exx, eyy = centre_strains(xy[m], u[m])
    c = E / (1 - NU * NU)
    return c * (exx + NU * eyy), c * (eyy + NU * exx)


def rim_pair(R, F, phi):
    """Inward radial forces F at the rim at angles phi from the +y axis and at their opposites."""
    phi = np.asarray(phi, dtype=float)
    n = np.c_[np.sin(phi), np.cos(phi)]
    n = np.concatenate([n, -n])
    return R * n, -F * n


def analytic(R, t, F, phi):
    """Centre stresses of the radial point-load pairs F on the rim at angles phi (plane stress)."""
    phi = np.asarray(phi, dtype=float)
    c = F / (math.pi * 2 * R * t)
    return (c * np.sum(2 * np.cos(phi) ** 2 - 6 * np.sin(phi) ** 2),
            c * np.sum(2 * np.sin(phi) ** 2 - 6 * np.cos(phi) ** 2))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--h", type=float, nargs="+", default=[0.4, 0.2, 0.1])
    ap.add_argument("--R", type=float, default=10.0)
    args = ap.parse_args()
    phi = np.radians([0.0, 5.0, -5.0])
    p, f = rim_pair(args.R, 1.0, phi)
    sa = analytic(args.R, 1.0, 1.0, phi)
    print(f"# disc R {args.R}, three radial load pairs at 0, +-5 degrees, F 1, t 1")
    print(f"# analytic centre stresses sxx {sa[0]:.6f} syy {sa[1]:.6f}")
    print("# h sxx/analytic syy/analytic")
    for h in args.h:
        s = centre_stresses(*disc_mesh(args.R, h), 1.0, p, f)
        print(f"{h:.3f} {s[0] / sa[0]:.5f} {s[1] / sa[1]:.5f}", flush=True)


if __name__ == "__main__":
    main()
