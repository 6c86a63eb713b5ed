"""Geometry factors of the toughness specimens from plane-stress finite elements (numpy and
scipy only; nothing of the DLSM package): an independent reference for the formulas that turn
a peak load into a fracture toughness.

The body is a grid of square cells of side h (the cells whose centres lie inside it), each cut
into two constant-strain triangles (`fe_disc.cst_stiffness`). A straight crack along the grid
line x = xc is made by giving the cells right of it their own copies of the line's nodes
between the crack's ends, so the faces separate; the tip is the first node left shared. The
energy release rate comes from the compliance: at constant load G = dU/dA, U = f.u / 2 the
work of the loads and A the crack area (2 a B for a central crack growing at both tips, a B for
an edge crack), dU/da by the central difference of two runs with the tip one grid step each
side of a; then K = sqrt(E G) (plane stress). Checked by tests/test_toughness.py against
Griffith's central crack in a long strip (Feddersen's width correction), the cracked disc's
small-crack limit and the ISRM SCB formula.

Mixed mode (examples/scb/sif_scb.py --fe): an inclined crack is put on a grid line by turning
the grid (scb_inclined), the cells' diagonals mirrored about the crack's line; |K| from the
compliance, its split into K_I and K_II from the faces' displacements (mixity), checked
against energies alone on a plate under tension and shear.

    /usr/bin/python3 fe_crack.py [--h 0.1]       (Griffith's check and the CSTBD's factor)
"""
import argparse
import importlib.util
import math
from pathlib import Path

import sys

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("numpy", "scipy")

import numpy as np  # noqa: E402
import scipy.sparse as sp
import scipy.sparse.linalg as spla

HERE = Path(__file__).resolve().parent
_spec = importlib.util.spec_from_file_location("fe_disc", HERE / "../brazilian_disc/fe_disc.py")
fe_disc = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(fe_disc)
E = fe_disc.E                 # any: the geometry factors do not depend on E (plane stress)
NU = fe_disc.NU               # nor on nu (Michell: loads at points of a simply connected body)


class Body:
    """The cells of side h whose centres satisfy inside(x, y), in the box [x0, x1] x [y0, y1]
    (x0, y0 on the grid: multiples of h), a crack along x = xc from y = c0 to c1 (grid
    nodes; c0 below the body for an edge crack from its lower edge); mirrored: the cells'
    diagonals mirrored about x = xc."""

    def __init__(self, inside, box, h, xc=0.0, c0=None, c1=None, mirrored=False):
        x0, x1, y0, y1 = box
        nx, ny = int(round((x1 - x0) / h)), int(round((y1 - y0) / h))
        i, j = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
        i, j = i.ravel(), j.ravel()
        keep = inside(x0 + (i + 0.5) * h, y0 + (j + 0.5) * h)
        i, j = i[keep], j[keep]
        m = ny + 1
        corners = np.stack([i * m + j, (i + 1) * m + j, (i + 1) * m + j + 1, i * m + j + 1], 1)
        if c0 is not None:
            # the cells right of the crack line take copies of its nodes strictly between its
            # ends: the crack's faces
            ic = int(round((xc - x0) / h))
            jy = np.arange(m)
            yline = y0 + jy * h
            split = jy[(yline > c0 + 1e-9 * h) & (yline < c1 - 1e-9 * h)]
            right = i >= ic
            for k, (di, dj) in enumerate([(0, 0), (1, 0), (1, 1), (0, 1)]):
                on = right & (i + di == ic) & np.isin(j + dj, split)
                corners[on, k] += (nx + 1) * m          # the copy: ids past the grid's
        # each cell's diagonal from its lower left to its upper right corner; mirrored: from
        # the lower right to the upper left right of x = xc, so that the mesh is symmetric
        # about the crack's line (a symmetric problem then has no sliding of the faces)
        flip = (i >= int(round((xc - x0) / h))) if mirrored else np.zeros(i.size, bool)
        tri = np.concatenate([corners[~flip][:, [0, 1, 2]], corners[~flip][:, [0, 2, 3]],
                              corners[flip][:, [0, 1, 3]], corners[flip][:, [1, 2, 3]]])
        used, tri = np.unique(tri, return_inverse=True)
        base = used % ((nx + 1) * m)
        self.xy = np.c_[x0 + (base // m) * h, y0 + (base % m) * h]
        self.tri = tri.reshape(-1, 3)
        self.h = h
        Ke, dofs = fe_disc.cst_stiffness(self.xy, self.tri, 1.0)
        n = 2 * self.xy.shape[0]
        rows = np.repeat(dofs, 6, axis=1).ravel()
        cols = np.tile(dofs, (1, 6)).ravel()
        self.K = sp.coo_matrix((Ke.ravel(), (rows, cols)), shape=(n, n)).tocsr()

    def node(self, x, y):
        """The node nearest (x, y) (the first of a crack face's pair)."""
        return int(np.argmin(np.hypot(self.xy[:, 0] - x, self.xy[:, 1] - y)))

    def nodes_in(self, mask_fn):
        return np.flatnonzero(mask_fn(self.xy[:, 0], self.xy[:, 1]))

    def pair(self, x, y):
        """The two nodes at the crack-face point (x, y): (left face, right face)."""
        at = np.flatnonzero(np.hypot(self.xy[:, 0] - x, self.xy[:, 1] - y) < 1e-6 * self.h)
        if at.size != 2:
            raise ValueError(f"fe_crack: ({x:g}, {y:g}) is not a point of the crack's faces")
        return int(at[0]), int(at[1])          # the copies (the right face's) are numbered last

    def solve(self, loads, fixed):
        """(f, u) (per unit thickness) under nodal loads [(node, fx, fy)], the dofs
        fixed = [(node, component)] held at zero (the loads must leave them unloaded or be
        supports)."""
        n = self.K.shape[0]
        f = np.zeros(n)
        for k, fx, fy in loads:
            f[2 * k] += fx
            f[2 * k + 1] += fy
        held = np.array([2 * k + c for k, c in fixed])
        free = np.setdiff1d(np.arange(n), held)
        u = np.zeros(n)
        u[free] = spla.spsolve(self.K[free][:, free].tocsc(), f[free])
        return f, u

    def work(self, loads, fixed):
        """U = f.u / 2 (per unit thickness), as solve."""
        f, u = self.solve(loads, fixed)
        return 0.5 * f @ u


def grid_step(h, *lengths):
    """The cell size nearest h (at most h) that divides the lengths (mm; to 1 um): crack tips,
    supports and poles on nodes."""
    unit = 0
    for length in lengths:
        unit = math.gcd(unit, int(round(length * 1000)))
    unit /= 1000
    return unit / max(1, math.ceil(unit / h - 1e-9))


def energy_release(make, a, h, tips):
    """G (per unit thickness and unit load^2 as make's loads give) at crack length a (a
    multiple of h): make(a) returns (body, loads, fixed); tips = 2 for a central crack growing
    at both ends."""
    up = make(a + h)
    dn = make(a - h)
    dU = up[0].work(up[1], up[2]) - dn[0].work(dn[1], dn[2])
    return dU / (2 * h) / tips


# ---- the specimens (lengths in mm, unit load per unit thickness): each make(a) builds the
# body with crack length a (SCB: the notch length; discs: the half-length)

def disc_inside(R, flat_deg=0.0, hole=0.0):
    ymax = R * math.cos(math.radians(flat_deg))
    return lambda x, y: (x * x + y * y < R * R) & (np.abs(y) < ymax) & (x * x + y * y >= hole * hole)


def grid_box(R, h):
    n = math.ceil(R / h) + 1
    return (-n * h, n * h, -n * h, n * h)


def brazilian(R, h, flat_deg=0.0, hole=0.0):
    """Disc of radius R (optionally flattened, with a central hole), central crack along the
    load line x = 0 of half-length a; unit diametral load: at the poles (point loads) or, on
    flats, spread uniformly over the flat's nodes."""
    inside = disc_inside(R, flat_deg, hole)

    def make(a):
        b = Body(inside, grid_box(R, h), h, 0.0, -a, a)
        if flat_deg > 0:
            w = R * math.sin(math.radians(flat_deg))
            ytop, ybot = b.xy[:, 1].max(), b.xy[:, 1].min()
            top = b.nodes_in(lambda x, y: (np.abs(y - ytop) < 1e-9 * h) & (np.abs(x) <= w))
            bot = b.nodes_in(lambda x, y: (np.abs(y - ybot) < 1e-9 * h) & (np.abs(x) <= w))
            loads = [(k, 0.0, -1.0 / len(top)) for k in top] + [(k, 0.0, 1.0 / len(bot)) for k in bot]
            kt, kb = top[np.argmin(np.abs(b.xy[top, 0]))], bot[np.argmin(np.abs(b.xy[bot, 0]))]
        else:
            kt, kb = b.node(0.0, R), b.node(0.0, -R)
            loads = [(kt, 0.0, -1.0), (kb, 0.0, 1.0)]
        return b, loads, [(kb, 0), (kb, 1), (kt, 0)]
    return make


def scb(R, h, span):
    """Half disc of radius R on its flat edge (y = 0), edge notch along x = 0 of length a,
    supports at x = +-span/2 (y held), unit load at the top of the arc."""
    def make(a):
        inside = lambda x, y: (x * x + y * y < R * R) & (y > 0)
        n = math.ceil(R / h) + 1
        b = Body(inside, (-n * h, n * h, 0.0, n * h), h, 0.0, -h, a)
        kl, kr, kt = b.node(-0.5 * span, 0.0), b.node(0.5 * span, 0.0), b.node(0.0, R)
        return b, [(kt, 0.0, -1.0)], [(kl, 1), (kr, 1), (kl, 0)]
    return make


def turned(beta):
    """(to_grid, inside_of): the rotation by beta degrees that takes a specimen's direction
    (sin beta, cos beta) onto the grid's +y (an inclined crack onto a grid line), and the
    specimen-frame test inside(x, y) made a grid-frame one."""
    c, s = math.cos(math.radians(beta)), math.sin(math.radians(beta))
    to_grid = lambda x, y: (c * x - s * y, s * x + c * y)
    return to_grid, lambda inside: (lambda x, y: inside(c * x + s * y, -s * x + c * y))


def balanced(b, pin, supports, n):
    """The loads of a pin (unit force -n at node pin) and two supports pushing along n, their
    shares from the statics of the nodes that carry them (force and moment balance), so that
    the three dofs held against rigid motion carry nothing; and those dofs."""
    (kl, kr), p = supports, b.xy
    m = [(p[k, 0] - p[pin, 0]) * n[1] - (p[k, 1] - p[pin, 1]) * n[0] for k in (kl, kr)]
    fl, fr = m[1] / (m[1] - m[0]), -m[0] / (m[1] - m[0])
    loads = [(pin, -n[0], -n[1]), (kl, fl * n[0], fl * n[1]), (kr, fr * n[0], fr * n[1])]
    dx, dy = p[kr] - p[kl]
    return loads, [(kl, 0), (kl, 1), (kr, 1 if abs(dx) >= abs(dy) else 0)]


def scb_inclined(R, h, span, beta):
    """The SCB of scb() with its notch inclined by beta degrees from the load line (its tip at
    a (sin beta, cos beta) from the flat edge's centre), built on a grid turned by beta so that
    the notch lies on the grid line x = 0: the specimen's edges become steps of the grid, like
    its arc, and converge with h. The supports' and the pin's forces are loads along the
    specimen's vertical (rollers: their reactions follow from statics), on the nodes nearest
    their points."""
    to_grid, inside_of = turned(beta)
    inside = inside_of(lambda x, y: (x * x + y * y < R * R) & (y > 0))
    n = to_grid(0.0, 1.0)

    def make(a):
        m = math.ceil(R / h) + 1
        b = Body(inside, (-m * h, m * h, -m * h, m * h), h, 0.0, -m * h, a, mirrored=True)
        pin = b.node(*to_grid(0.0, R))
        supports = (b.node(*to_grid(-0.5 * span, 0.0)), b.node(*to_grid(0.5 * span, 0.0)))
        return (b, *balanced(b, pin, supports, n))
    return make


def face_jumps(make, a, rs):
    """(V, U): the faces' opening and sliding at the nodes r = rs behind the tip (0, a) of a
    crack along x = 0 growing toward +y; the upper face is the left (tools/dlsm_sif.py's
    convention: U > 0 when it slides toward the tip)."""
    b, loads, fixed = make(a)
    _, u = b.solve(loads, fixed)
    pairs = [b.pair(0.0, a - r) for r in rs]
    V = np.array([u[2 * right] - u[2 * left] for left, right in pairs])
    U = np.array([u[2 * left + 1] - u[2 * right + 1] for left, right in pairs])
    return V, U


def face_mixity(make, a, rs):
    """atan2(U, V) at the nodes r = rs behind the tip (face_jumps)."""
    V, U = face_jumps(make, a, rs)
    return np.unwrap(np.arctan2(U, V))


def mixity(make_h, a, h, r_range):
    """phi = atan2(K_II, K_I) at the tip (0, a), make_h(h) the specimen on cells of size h.
    The faces' jumps are the leading sqrt(r) terms (K_I, K_II) plus r^(3/2) ones and higher
    (the T-stress makes none), so atan2(U, V) is phi + O(r), and in a specimen of finite size
    it turns by several degrees over a tenth of the crack (the SCB at beta 30: from -31.5 to
    -26.6 degrees between r = 0.06 a and 0.2 a). On the grid the nodes nearest the tip lag
    toward the opening by an error that falls with their number k = r / h, first order in h
    at a fixed r. So: atan2(U, V) on cells of h and h / 2 at the coarse grid's nodes r in
    r_range (lengths), extrapolated to h -> 0 at each r (richardson), then a quadratic in r
    taken at r = 0. Returns (phi, bound): bound the larger change of the profile from h / 2 to
    its limit, plus the change of phi from a straight line's intercept to the quadratic's."""
    k0, k1 = math.ceil(r_range[0] / h - 1e-9), math.floor(r_range[1] / h + 1e-9)
    if k1 - k0 < 4:
        raise ValueError(f"fe_crack.mixity: r_range {r_range} holds fewer than 5 nodes of {h}")
    rs = np.arange(k0, k1 + 1) * h
    coarse, fine = face_mixity(make_h(h), a, rs), face_mixity(make_h(0.5 * h), a, rs)
    limit, _ = richardson(coarse, fine)
    line, quadratic = (float(np.polyfit(rs, limit, deg)[-1]) for deg in (1, 2))
    return quadratic, float(np.max(np.abs(limit - fine))) + abs(quadratic - line)


def strip(W, H, h, tension=1.0, shear=0.0, mirrored=False):
    """Griffith's crack: central crack of half-length a along x = 0 in a strip of width W
    (along y) and height H (along x, the load direction), unit stress on its ends; or any
    uniform stress sigma_xx = tension, sigma_xy = shear on all its edges (mirrored: the
    mesh of Body's option)."""
    def make(a):
        inside = lambda x, y: (np.abs(x) < 0.5 * H) & (np.abs(y) < 0.5 * W)
        b = Body(inside, (-0.5 * H, 0.5 * H, -0.5 * W, 0.5 * W), h, 0.0, -a, a, mirrored)
        ends = [b.nodes_in(lambda x, y, s=s: np.abs(x - s * 0.5 * H) < 1e-9 * h) for s in (-1, 1)]
        sides = [b.nodes_in(lambda x, y, s=s: np.abs(y - s * 0.5 * W) < 1e-9 * h) for s in (-1, 1)]
        loads = []
        # traction sigma.n on each edge; consistent nodal forces of a uniform traction: h, the
        # edge's end nodes h / 2
        for axis, edges, t in ((1, ends, (tension, shear)), (0, sides, (shear, 0.0))):
            for s, nodes in zip((-1, 1), edges):
                along = np.sort(b.xy[nodes, axis])
                for k in nodes:
                    inner = along[0] + 1e-9 * h < b.xy[k, axis] < along[-1] - 1e-9 * h
                    share = h if inner else 0.5 * h
                    if t[0] or t[1]:
                        loads.append((k, s * share * t[0], s * share * t[1]))
        corner = b.node(-0.5 * H, -0.5 * W)
        # hold one end's middle node, and one corner of that end in x (the end's rotation)
        mid = ends[0][np.argmin(np.abs(b.xy[ends[0], 1]))]
        return b, loads, [(mid, 0), (mid, 1), (corner, 0)]
    return make


def k_from_g(g):
    """K per unit load from G per unit load^2 (plane stress, the module's E)."""
    return math.sqrt(E * g)


def extrapolated(factor, h):
    """factor(h) at h and h / 2, extrapolated to h -> 0: the energy release of a crack tip on
    constant-strain triangles converges like h (Richardson: 2 f(h/2) - f(h)); also returns the
    change from f(h/2), the estimate's error bound."""
    return richardson(factor(h), factor(0.5 * h))


def richardson(f1, f2):
    """(f(0), bound) from f(h) and f(h/2) of a first-order error: 2 f(h/2) - f(h), |f2 - f1|."""
    return 2 * f2 - f1, abs(f2 - f1)


# ---- the standard normalisations

def y_brazilian(R, h, a, flat_deg=0.0, hole=0.0):
    """Y of K = P Y / (B sqrt(D)) (the CCNBD method's form; Atkinson's N_I = Y sqrt(pi / (2
    alpha)))."""
    h = grid_step(h, a, R)
    g = energy_release(brazilian(R, h, flat_deg, hole), a, h, 2)
    return k_from_g(g) * math.sqrt(2 * R)


def y_scb(R, h, a, span):
    """ISRM's Y' of K = Y' P sqrt(pi a) / (2 R B)."""
    h = grid_step(h, a, R, 0.5 * span)
    g = energy_release(scb(R, h, span), a, h, 1)
    return k_from_g(g) * 2 * R / math.sqrt(math.pi * a)


def y_scb_mixed(R, h, a, span, beta, r_range=(0.05, 0.25)):
    """(Y_I, Y_II) of K = Y P sqrt(pi a) / (2 R B) for the SCB with its notch inclined by beta
    (the paper's Eqs. 15-16), extrapolated from cells of h and h / 2: |Y| from the compliance
    (|K| = sqrt(E G)), split by the mixity phi (faces read at r_range times a). Returns
    (Y_I, Y_II, bound): bound the larger of |Y|'s change from h / 2 to the limit and |Y| times
    the mixity's bound."""
    h = grid_step(h, a, R)
    make_h = lambda hh: scb_inclined(R, hh, span, beta)
    y, y_bound = extrapolated(lambda hh: k_from_g(energy_release(make_h(hh), a, hh, 1))
                              * 2 * R / math.sqrt(math.pi * a), h)
    phi, phi_bound = mixity(make_h, a, h, (r_range[0] * a, r_range[1] * a))
    return y * math.cos(phi), y * math.sin(phi), max(y_bound, abs(y) * phi_bound)


def y_griffith(W, H, h, a):
    """K / (sigma sqrt(pi a)) of the central crack in the strip."""
    h = grid_step(h, a, 0.5 * W, 0.5 * H)
    g = energy_release(strip(W, H, h), a, h, 2)
    return k_from_g(g) / math.sqrt(math.pi * a)


def y_chevron(R, h, a0, a1, points=7):
    """Y*_min of the CCNBD (K = P Y* / (B sqrt(D)), Fowell 1995) and the crack length a_m where
    it occurs, by the straight-through crack assumption (Wang et al. 2003): a chevron front of
    width b = B (a - a0) / (a1 - a0) at half-length a takes the energy of a straight crack of
    width B, so Y*(a) = Y(a) sqrt((a1 - a0) / (a - a0)) with Y the CSTBD's factor. Y / sqrt(a)
    is smooth and even in a (Atkinson's series in (a/R)^2): fitted by a quadratic in a^2 on
    points crack lengths between a0 and a1, then Y* is minimised on a fine grid."""
    unit = 0.05 * R
    lengths = np.unique(np.round(np.linspace(a0 + 0.25 * (a1 - a0), a1, points) / unit) * unit)
    ys = np.array([y_brazilian(R, h, a) for a in lengths])
    coef = np.polyfit(lengths ** 2, ys / np.sqrt(lengths), 2)
    a = np.linspace(a0 + 1e-3 * (a1 - a0), a1, 4001)
    ystar = np.polyval(coef, a ** 2) * np.sqrt(a) * np.sqrt((a1 - a0) / (a - a0))
    k = int(np.argmin(ystar))
    return float(ystar[k]), float(a[k])


def feddersen(a, W):
    return math.sqrt(1 / math.cos(math.pi * a / W))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--h", type=float, default=0.1, help="cell size (mm)")
    args = ap.parse_args()
    h = args.h
    g = y_griffith(20.0, 40.0, h, 2.0)
    print(f"Griffith strip W 20 H 40 a 2: {g:.4f}, Feddersen {feddersen(2.0, 20.0):.4f}")
    print(f"CSTBD R 15 a 6.75: Y = {y_brazilian(15.0, h, 6.75):.4f}")


if __name__ == "__main__":
    main()
