"""An independent reference for in.fig3 under traction: plane-stress finite elements of the same
plate, crack and boundary conditions (numpy and scipy only; nothing of the DLSM package).

The body: width L, deformable height L - d (the lattice's bottom row, fixed in x and y, and its
top row, where the traction acts, are a particle size d apart from the plate's faces by half
a size each), a central crack of length 2a on its mid-line. Bilinear quadrilaterals on a
uniform square mesh of size h, the crack on a mesh line (its nodes doubled between the tips).
Load: a uniform traction sigma on the top edge (consistent nodal forces); bottom edge fixed.

K_I from the energy release rate: the compliance energy U = f.u/2 at crack lengths 2a - 2h and
2a + 2h (each tip one element back and forward), G = dU/dA = (U+ - U-) / (4 h t), K_I =
sqrt(E G) (plane stress). Also the crack opening at the paper's 10th and 15th points behind
the tip and their linear extrapolation to r = 0 (the paper's Eqs. 13-14, as tools/dlsm_sif.py
does it), to show the bias of that extrapolation on this geometry.

    /usr/bin/python3 fe_reference.py [--h 0.5e-3 0.25e-3] [--d 1e-3 0.5e-3] [--a2 0.04 ...] [--nu 0.25]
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

E, NU, SIG, T = 4.1e9, 0.25, 1.0e6, 1.0    # T: thickness (K does not depend on it)


def q4_stiffness(h, E, nu, t):
    """8x8 stiffness of a square bilinear element of side h, plane stress, 2x2 Gauss."""
    D = E / (1 - nu * nu) * np.array([[1, nu, 0], [nu, 1, 0], [0, 0, (1 - nu) / 2]])
    K = np.zeros((8, 8))
    g = 1 / math.sqrt(3)
    corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
    for xi in (-g, g):
        for eta in (-g, g):
            dN = np.array([[c[0] * (1 + c[1] * eta) / 4 for c in corners],
                           [c[1] * (1 + c[0] * xi) / 4 for c in corners]]) * (2 / h)
            B = np.zeros((3, 8))
            B[0, 0::2] = dN[0]
            B[1, 1::2] = dN[1]
            B[2, 0::2] = dN[1]
            B[2, 1::2] = dN[0]
            K += B.T @ D @ B * (h / 2) ** 2 * t
    return K


def solve(L, H, h, a2):
    """Energy U = f.u / 2 and the crack-face opening profile of the plate with crack 2a."""
    nx, ny = round(L / h), round(H / h)
    assert abs(nx * h - L) < 1e-9 * L and abs(ny * h - H) < 1e-9 * L and ny % 2 == 0
    nid = np.arange((nx + 1) * (ny + 1)).reshape(ny + 1, nx + 1)    # [row, col]
    jc = ny // 2                                                     # the crack's mesh line
    half = round(a2 / 2 / h)
    c0, c1 = nx // 2 - half, nx // 2 + half                          # tips at these columns
    assert nx % 2 == 0 and abs(2 * half * h - a2) < 1e-9 * L
    # doubled nodes: the crack line's nodes strictly between the tips, for the elements above
    upper = nid.copy()
    inner = np.arange(c0 + 1, c1)
    extra = nid.size + np.arange(inner.size)
    upper[jc, inner] = extra
    nn = nid.size + inner.size
    # elements (row r, col c): nodes (r,c) (r,c+1) (r+1,c+1) (r+1,c); rows >= jc use `upper`
    r, c = np.meshgrid(np.arange(ny), np.arange(nx), indexing="ij")
    r, c = r.ravel(), c.ravel()
    nodes = np.empty((r.size, 4), dtype=np.int64)
    src_lo = np.where(r >= jc, 1, 0)
    tab = np.stack([nid, upper])
    nodes[:, 0] = tab[src_lo, r, c]
    nodes[:, 1] = tab[src_lo, r, c + 1]
    nodes[:, 2] = nid[r + 1, c + 1]
    nodes[:, 3] = nid[r + 1, c]
    dofs = np.empty((r.size, 8), dtype=np.int64)
    dofs[:, 0::2] = 2 * nodes
    dofs[:, 1::2] = 2 * nodes + 1
    Ke = q4_stiffness(h, E, NU, T)
    rows = np.repeat(dofs, 8, axis=1).ravel()
    cols = np.tile(dofs, (1, 8)).ravel()
    K = sp.coo_matrix((np.tile(Ke.ravel(), r.size), (rows, cols)), shape=(2 * nn, 2 * nn)).tocsr()
    f = np.zeros(2 * nn)
    top = nid[ny, :]
    w = np.full(nx + 1, h)
    w[[0, -1]] = h / 2
    f[2 * top + 1] = SIG * w * T
    fixed = np.concatenate([2 * nid[0, :], 2 * nid[0, :] + 1])
    free = np.setdiff1d(np.arange(2 * nn), fixed)
    u = np.zeros(2 * nn)
    u[free] = spla.spsolve(K[free][:, free].tocsc(), f[free])
    U = 0.5 * f @ u
    # opening along the crack: upper minus lower node, behind the right tip
    xs = (c1 - inner) * h                       # distance behind the right tip
    V = u[2 * extra + 1] - u[2 * nid[jc, inner] + 1]
    return U, xs, V


def sif(L, H, h, a2):
    Um, _, _ = solve(L, H, h, a2 - 2 * h)
    U0, r, V = solve(L, H, h, a2)
    Up, _, _ = solve(L, H, h, a2 + 2 * h)
    G = (Up - Um) / (4 * h * T)                 # two tips, each moved by h, per crack area
    return math.sqrt(E * G), r, V


def extrapolated(r, V, d, points=(10, 15)):
    """The paper's K_I*(r) at the 10th and 15th points (r = k d behind the tip), linearly
    extrapolated to r = 0; V interpolated along the face."""
    G = E / (2 * (1 + NU))
    kap = (3 - NU) / (1 + NU)
    rk = np.array([k * d for k in points])
    order = np.argsort(r)
    Vk = np.interp(rk, r[order], V[order])
    K = np.sqrt(2 * math.pi / rk) * G / (1 + kap) * Vk
    return K[0] - rk[0] * (K[1] - K[0]) / (rk[1] - rk[0])


def main():
    global NU
    ap = argparse.ArgumentParser()
    ap.add_argument("--h", type=float, nargs="+", default=[0.5e-3, 0.25e-3])
    ap.add_argument("--d", type=float, nargs="+", default=[1e-3, 0.5e-3],
                    help="particle sizes of the DLSM models (the points of the extrapolation)")
    ap.add_argument("--a2", type=float, nargs="+", default=[0.04, 0.05, 0.06, 0.07, 0.08])
    ap.add_argument("--nu", type=float, default=NU)
    args = ap.parse_args()
    NU = args.nu
    L = 0.1
    print(f"# plane stress, L = {L} m, E {E}, nu {NU}, sigma {SIG}; K_I in MPa m^0.5")
    print("# d(m) 2a(m) h(m) K_I_energy K_I_10/15_extrapolated")
    for d in args.d:
        H = L - d     # the deformable height: between the fixed and the loaded particle rows
        for a2 in args.a2:
            for h in args.h:
                if abs(H / h / 2 - round(H / h / 2)) > 1e-9:
                    print(f"# d {d:.1e}, h {h:.3e}: skipped (the crack's mid-line needs an even "
                          "number of elements over the height)")
                    continue
                K, r, V = sif(L, H, h, a2)
                print(f"{d:.1e} {a2:.3f} {h:.3e} {K / 1e6:.5f} {extrapolated(r, V, d) / 1e6:.5f}",
                      flush=True)


if __name__ == "__main__":
    main()
