"""tools/dlsm_sif.py: apparent stress intensity factors by displacement extrapolation
(paper Section 3.1, Eqs. 13-14) on synthetic lattices carrying the analytic LEFM near-tip
(Williams) field.  No LAMMPS needed.

Lattices are built in the crack's local frame (xi along the crack, eta normal to it, tip at
the origin, xi < 0 behind the tip), then rotated by theta and moved to the tip.  The crack line
lies between two particle rows (as dlsm_crack is meant to be used, "between lattice planes"),
or, for the 'notch' variant, on a row whose particles behind the tip are removed (a
delete_atoms notch).  The rows next to the crack line are the crack faces.

Field mappings:
  'lips' : the face rows are the two lips of a zero-width slit: each half of the lattice is
           moved toward the crack line by the half gap g before the field is evaluated, so the
           face particles sit exactly at t = +pi / -pi, r = |xi| (the discrete lattice crack
           faces are the continuum crack faces).  On the faces the leading term then gives
           V = (kappa+1) K_I / G sqrt(r / 2 pi) exactly, i.e. K*(r) is exactly constant.
  'true' : the field at the particles' own polar coordinates (faces at t = pi -/+ atan(g/|xi|)).
"""
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "..", "tools", "dlsm_sif.py")
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
import dlsm_sif  # noqa: E402

E, NU, D = 30.0e9, 0.25, 1.0e-3          # Pa, -, m (a 1 mm lattice)
G = E / (2 * (1 + NU))
KAP = (3 - NU) / (1 + NU)                  # plane stress
KI0, KII0 = 1.0e6, 0.4e6                   # Pa sqrt(m)


# ----------------------------------------------------------------------------- the field

def leading(r, t, KI, KII, G=G, kap=KAP):
    """The leading (sqrt r) Williams terms, modes I and II (e.g. Anderson, Fracture
    Mechanics, Table 2.2), in the crack frame; t from the crack line ahead of the tip."""
    a = np.sqrt(r / (2 * np.pi)) / (2 * G)
    c2, s2 = np.cos(t / 2), np.sin(t / 2)
    ux = KI * a * c2 * (kap - 1 + 2 * s2**2) + KII * a * s2 * (kap + 1 + 2 * c2**2)
    uy = KI * a * s2 * (kap + 1 - 2 * c2**2) - KII * a * c2 * (kap - 1 - 2 * s2**2)
    return ux, uy


def williams(n, r, t, a_n=0.0, b_n=0.0, G=G, kap=KAP):
    """The n-th Williams term (displacements ~ r^(n/2)); a_n mode I, b_n mode II.
    n = 1 with a_1 = K_I / sqrt(2 pi), b_1 = K_II / sqrt(2 pi) is the leading term."""
    h = n / 2
    sg = (-1) ** n
    rn = r**h / (2 * G)
    ux = a_n * rn * ((kap + h + sg) * np.cos(h * t) - h * np.cos((h - 2) * t)) \
        + b_n * rn * ((kap + h - sg) * np.sin(h * t) - h * np.sin((h - 2) * t))
    uy = a_n * rn * ((kap - h - sg) * np.sin(h * t) + h * np.sin((h - 2) * t)) \
        + b_n * rn * (-(kap - h + sg) * np.cos(h * t) - h * np.cos((h - 2) * t))
    return ux, uy


def field(xi, eta, KI, KII, mapping, g, extra=()):
    """Local displacements (u_xi, u_eta) at reference points; extra = ((n, a_n, b_n), ...)."""
    if mapping == "lips":
        eta = np.where(np.abs(eta) >= g, np.copysign(np.abs(eta) - g, eta), eta)
    r = np.hypot(xi, eta)
    t = np.arctan2(eta, xi)                  # -0.0 on the lower lip gives t = -pi
    ux, uy = leading(r, t, KI, KII)
    for n, a_n, b_n in extra:
        vx, vy = williams(n, r, t, a_n, b_n)
        ux, uy = ux + vx, uy + vy
    return ux, uy


# ----------------------------------------------------------------------------- lattices

def lattice(kind="sc", notch=False, behind=25, ahead=8, rows=5, d=D):
    """Local reference coordinates (xi, eta) and the half gap g (|eta| of the face rows)."""
    if kind == "sc":
        if notch:                           # a row on the crack line, removed behind the tip
            js, h, off = np.arange(-rows, rows + 1), d, (lambda j: 0.0)
            etaj = lambda j: j * h
            g = d
        else:                               # crack line halfway between two rows
            js, h, off = np.arange(-rows, rows), d, (lambda j: 0.0)
            etaj = lambda j: (j + 0.5) * h
            g = 0.5 * d
    else:                                   # triangular ('hex'), rows along the crack
        h = math.sqrt(3) / 2 * d
        js, off = np.arange(-rows, rows), (lambda j: 0.5 * d * (j % 2))
        etaj = lambda j: (j + 0.5) * h
        g = 0.5 * h
    xi, eta = [], []
    for j in js:
        x = np.arange(-behind, ahead + 1) * d + off(j)
        xi.append(x)
        eta.append(np.full_like(x, etaj(j)))
    xi, eta = np.concatenate(xi), np.concatenate(eta)
    keep = ~((np.abs(eta) < 1e-9 * d) & (xi < 0))   # particles ON the crack line behind the tip
    return xi[keep], eta[keep], g


def to_global(xi, eta, uxi, ueta, tip, theta_deg):
    """Current positions and displacements in the global frame."""
    th = math.radians(theta_deg)
    c, s = math.cos(th), math.sin(th)
    X = np.column_stack([tip[0] + c * xi - s * eta, tip[1] + s * xi + c * eta])
    U = np.column_stack([c * uxi - s * ueta, s * uxi + c * ueta])
    return X + U, U


def specimen(KI, KII, tip=(0.0, 0.0), theta=0.0, kind="sc", notch=False, mapping="lips",
             extra=()):
    xi, eta, g = lattice(kind, notch)
    uxi, ueta = field(xi, eta, KI, KII, mapping, g, extra)
    pos, disp = to_global(xi, eta, uxi, ueta, tip, theta)
    return pos, disp, (xi, eta, g)


def rel(a, b):
    return abs(a - b) / abs(b)


# ----------------------------------------------------------------------------- the field is right

def _stress(fun, x, y, h, side=0):
    """Plane-stress stress from the displacement field fun(x, y) -> (ux, uy) by finite
    differences (central; one-sided in y on a crack face: side=+1 upper, -1 lower)."""
    dxu = [(a - b) / (2 * h) for a, b in zip(fun(x + h, y), fun(x - h, y))]
    if side == 0:
        dyu = [(a - b) / (2 * h) for a, b in zip(fun(x, y + h), fun(x, y - h))]
    else:
        s = side * h
        f0, f1, f2 = fun(x, y), fun(x, y + s), fun(x, y + 2 * s)
        dyu = [(-3 * a + 4 * b - c) / (2 * s) for a, b, c in zip(f0, f1, f2)]
    exx, eyy, gxy = dxu[0], dyu[1], dyu[0] + dxu[1]
    f = E / (1 - NU**2)
    return f * (exx + NU * eyy), f * (eyy + NU * exx), G * gxy


def _polar_fun(n, a_n, b_n):
    def fun(x, y):
        r, t = np.hypot(x, y), np.arctan2(y, x)
        if n == 1:
            return leading(r, t, a_n * math.sqrt(2 * math.pi), b_n * math.sqrt(2 * math.pi))
        return williams(n, r, t, a_n, b_n)
    return fun


@pytest.mark.parametrize("n,a_n,b_n", [(1, 1.0, 0.0), (1, 0.0, 1.0), (2, 1.0, 0.0),
                                       (2, 0.0, 1.0), (3, 1.0, 0.0), (3, 0.0, 1.0)])
def test_williams_terms_are_traction_free_crack_fields(n, a_n, b_n):
    """The displacement formulas used below are checked against elasticity itself, not a
    second textbook: plane-stress equilibrium, traction-free faces, and for n = 1 the
    definition of K by the stress ahead of the tip, sigma_yy = K_I / sqrt(2 pi r)."""
    fun = _polar_fun(n, a_n, b_n)
    r = 0.01
    # scale of the stresses of this term at r: a_n r^(n/2 - 1)
    scale = r ** (n / 2 - 1)
    for t in np.linspace(-2.8, 2.8, 9):                    # interior points: div sigma = 0
        x, y = r * math.cos(t), r * math.sin(t)
        h2 = 1e-3 * r

        def sig(xx, yy):
            return _stress(fun, xx, yy, 1e-5 * r)
        sxx_p, sxy_p = sig(x + h2, y)[0], sig(x + h2, y)[2]
        sxx_m, sxy_m = sig(x - h2, y)[0], sig(x - h2, y)[2]
        syy_p, sxy_q = sig(x, y + h2)[1], sig(x, y + h2)[2]
        syy_m, sxy_n = sig(x, y - h2)[1], sig(x, y - h2)[2]
        fx = (sxx_p - sxx_m + sxy_q - sxy_n) / (2 * h2)
        fy = (sxy_p - sxy_m + syy_p - syy_m) / (2 * h2)
        # nested differences: truncation ~(1e-3)^2 and round-off ~1e-16/(1e-5*1e-3) of scale/r
        assert abs(fx) * r < 1e-5 * scale and abs(fy) * r < 1e-5 * scale
    for side, y in ((+1, 0.0), (-1, -0.0)):               # the faces t = +pi and t = -pi
        _, syy, sxy = _stress(fun, -r, y, 1e-5 * r, side)
        # one-sided second-order differences: truncation ~1e-10, round-off ~1e-11 of scale
        assert abs(syy) < 1e-7 * scale and abs(sxy) < 1e-7 * scale
    if n == 1:                                             # K is the K of the stress ahead
        _, syy, sxy = _stress(fun, r, 0.0, 1e-5 * r)
        K = math.sqrt(2 * math.pi)
        # central differences: truncation ~1e-10, round-off ~1e-11 relative
        assert syy * math.sqrt(2 * math.pi * r) == pytest.approx(a_n * K, abs=1e-7)
        assert sxy * math.sqrt(2 * math.pi * r) == pytest.approx(b_n * K, abs=1e-7)


def test_leading_term_gives_textbook_cod_and_matches_general_term():
    r = np.linspace(1e-3, 2e-2, 7)
    up, lo = leading(r, np.pi, KI0, KII0), leading(r, -np.pi, KI0, KII0)
    cod = (KAP + 1) / G * np.sqrt(r / (2 * np.pi))
    # closed forms evaluated at t = +-pi: equal to round-off (cos(pi/2) ~ 6e-17)
    assert np.allclose(up[1] - lo[1], cod * KI0, rtol=1e-12, atol=0)
    assert np.allclose(up[0] - lo[0], cod * KII0, rtol=1e-12, atol=0)
    t = np.linspace(-np.pi, np.pi, 11)
    w = williams(1, 0.01, t, KI0 / math.sqrt(2 * math.pi), KII0 / math.sqrt(2 * math.pi))
    lead = leading(0.01, t, KI0, KII0)
    # two trigonometric forms of the same term: equal to round-off
    assert np.allclose(w, lead, rtol=0, atol=1e-12 * np.max(np.abs(lead)))


# ----------------------------------------------------------------------------- 1-3: exact fields

def _sif(pos, disp, tip=(0.0, 0.0), theta=0.0, **kw):
    kw.setdefault("spacing", D)
    return dlsm_sif.sif(pos, disp, tip, theta, E, NU, **kw)


@pytest.mark.parametrize("notch", [False, True])
def test_pure_mode_I(notch):
    pos, disp, _ = specimen(KI0, 0.0, notch=notch)
    band = 1.25 * D if notch else None         # notch: the faces are a whole spacing away
    res = _sif(pos, disp, band=band)
    # faces at t = +-pi exactly: K*(r) is the same constant at both points, to round-off
    assert rel(res["KI"], KI0) < 1e-9
    assert np.all(np.abs(res["KI_points"] / KI0 - 1) < 1e-9)
    # u_xi of mode I is symmetric about the crack line: U vanishes to round-off
    assert abs(res["KII"]) < 1e-9 * KI0
    assert res["r_points"] == pytest.approx([10 * D, 15 * D], rel=1e-12)  # sites at -k d
    if notch:                                  # the default band (0.75 d) misses the faces
        with pytest.raises(dlsm_sif.SIFError, match="no upper-face particles"):
            _sif(pos, disp)


def test_pure_mode_II():
    pos, disp, _ = specimen(0.0, KII0)
    res = _sif(pos, disp)
    # faces at t = +-pi: U = (kappa+1) K_II / G sqrt(r/2pi) exactly, K*(r) constant
    assert rel(res["KII"], KII0) < 1e-9
    # u_eta of mode II is the same on both faces: V vanishes to round-off
    assert abs(res["KI"]) < 1e-9 * KII0


@pytest.mark.parametrize("kind", ["sc", "hex"])
def test_mixed_mode_rotated_crack_off_origin(kind):
    tip, theta = (0.0123, -0.0456), 37.0
    pos, disp, _ = specimen(KI0, KII0, tip=tip, theta=theta, kind=kind)
    res = _sif(pos, disp, tip, theta)
    if kind == "sc":
        # the rotation is undone to round-off (|x| ~ 0.05 m vs u ~ 1e-6 m costs ~1e-11)
        assert rel(res["KI"], KI0) < 1e-9 and rel(res["KII"], KII0) < 1e-9
    else:
        # the triangular lattice staggers the faces by d/2: the lower partner of the k-th
        # upper particle is half a spacing off; with r the mean of the two, the error of
        # sqrt(r1) + sqrt(r2) ~ 2 sqrt(r) is (dr/r)^2 / 8 <= 1e-4 per point, x5 after
        # extrapolation (3 K(r1) - 2 K(r2))
        assert rel(res["KI"], KI0) < 1e-3 and rel(res["KII"], KII0) < 1e-3
    # the rotated lattice gives the same numbers as the axis-aligned one at the origin
    pos0, disp0, _ = specimen(KI0, KII0, kind=kind)
    res0 = _sif(pos0, disp0)
    # same particles picked; only rotation round-off differs
    assert rel(res["KI"], res0["KI"]) < 1e-9 and rel(res["KII"], res0["KII"]) < 1e-9


def test_spacing_estimate_and_other_points():
    pos, disp, _ = specimen(KI0, KII0, tip=(0.2, 0.1), theta=-120.0)
    res = _sif(pos, disp, (0.2, 0.1), -120.0, spacing=None)
    # the nearest-neighbour distance of the reference lattice is d up to round-off
    assert res["spacing"] == pytest.approx(D, rel=1e-9)
    assert rel(res["KI"], KI0) < 1e-9 and rel(res["KII"], KII0) < 1e-9   # same as tests 1-3
    res = _sif(pos, disp, (0.2, 0.1), -120.0, points=(4, 8, 12, 20))
    # four points, least-squares line through constant K*(r): exact to round-off
    assert rel(res["KI"], KI0) < 1e-9 and rel(res["KII"], KII0) < 1e-9
    # a slab of two layers (z = 0, d): layers coincide in xy, so the spacing needs z, and
    # the two particles of a site are averaged
    n = pos.shape[0]
    pos3 = np.vstack([np.column_stack([pos, np.zeros(n)]), np.column_stack([pos, np.full(n, D)])])
    disp3 = np.vstack([disp, disp])
    res3 = _sif(pos3, disp3, (0.2, 0.1), -120.0, spacing=None)
    # identical layers: the averages are the single-layer values to round-off
    assert res3["spacing"] == pytest.approx(D, rel=1e-9)
    assert rel(res3["KI"], KI0) < 1e-9 and rel(res3["KII"], KII0) < 1e-9
    assert all(len(up) == 2 and len(lo) == 2 for up, lo in res3["pairs"])
    with pytest.raises(dlsm_sif.SIFError, match="spacing is zero"):
        _sif(pos3[:, :2], disp3, (0.2, 0.1), -120.0, spacing=None)   # xy only: no spacing


def inclined_specimen(KI, KII, tip, theta, d=D, behind=25, ahead=8, band=1.0):
    """The square lattice of the specimens (sites at ((i + 1/2) d, (j + 1/2) d) in the global
    frame) with a crack inclined on it: the particles within `band` d of the crack line behind
    the tip are its faces, at steps of the lattice. The field puts each face particle on its
    face (t = +-pi, r = |xi|: the 'lips' reading for faces of varying offset), the others at
    their own polar coordinates; n = 2 terms added (no jump; u_xi linear along the faces)."""
    th = math.radians(theta)
    c, s = math.cos(th), math.sin(th)
    n = behind + ahead + 4
    i, j = np.meshgrid(np.arange(-n, n), np.arange(-n, n), indexing="ij")
    X = tip[0] + (i.ravel() + 0.5) * d
    Y = tip[1] + (j.ravel() + 0.37) * d          # no site on the crack line near the tip
    xi = c * (X - tip[0]) + s * (Y - tip[1])
    eta = -s * (X - tip[0]) + c * (Y - tip[1])
    keep = (xi > -behind * d) & (xi < ahead * d) & (np.abs(eta) < 5 * d)
    xi, eta = xi[keep], eta[keep]
    on_face = (xi < 0) & (np.abs(eta) <= band * d)
    r = np.where(on_face, -xi, np.hypot(xi, eta))
    t = np.where(on_face, np.copysign(np.pi, eta), np.arctan2(eta, xi))
    ux, uy = leading(r, t, KI, KII)
    for nn, a_n, b_n in ((2, 5.0e6, 0.0), (2, 0.0, 3.0e6)):
        vx, vy = williams(nn, r, t, a_n, b_n)
        ux, uy = ux + vx, uy + vy
    pos, disp = to_global(xi, eta, ux, uy, tip, theta)
    return pos, disp, (xi[on_face & (eta > 0)], xi[on_face & (eta < 0)])


@pytest.mark.parametrize("theta", [30.0, 54.0, 90.0 - 54.0 + 180.0])
def test_interpolation_along_the_steps_of_an_inclined_crack(theta):
    """A crack inclined on the square lattice (the SCB's notches at beta 30 and 54, one of them
    pointing back across the lattice): its face particles are not at the positions k d behind
    the tip, nor upper opposite lower. Interpolated linearly along each face, the leading term
    c sqrt(r) is underestimated by at most (gap / r)^2 / 32 of itself, gap the distance of the
    face particles bracketing r (at most 1.4 d here), r = 10 d and 15 d; of one sign at both
    points, so 3 K(r1) - 2 K(r2) errs by at most 3 (gap / 10 d)^2 / 32 (2e-3); the n = 2
    terms, linear along a face or without a jump, are interpolated exactly."""
    tip = (0.0123, -0.0456)
    pos, disp, face = inclined_specimen(KI0, KII0, tip, theta)
    gap = max(np.diff(np.sort(f)).max() for f in face) / D
    assert 1.0 < gap < 1.5                  # a stepped face: wider gaps than d, bracketed
    bound = 3 * (gap / 10) ** 2 / 32
    res = _sif(pos, disp, tip, theta, band=1.0 * D, interpolate=True)
    assert res["r_points"] == pytest.approx([10 * D, 15 * D], rel=1e-12)
    assert rel(res["KI"], KI0) < bound and rel(res["KII"], KII0) < bound
    # the nearest particles instead: no particle within d/2 of some position (an error that
    # names the option), or a result off by the faces' offset along the crack
    try:
        near = _sif(pos, disp, tip, theta, band=1.0 * D)
    except dlsm_sif.SIFError as e:
        assert "--interpolate" in str(e)
    else:
        assert max(rel(near["KI"], KI0), rel(near["KII"], KII0)) > 1e-3


def test_interpolation_keeps_particles_at_the_positions():
    """Where a face particle lies at each position k d (a crack between the rows of a lattice
    along it), interpolation uses that particle alone: the same numbers as the nearest pick."""
    tip, theta = (0.0123, -0.0456), 37.0
    pos, disp, _ = specimen(KI0, KII0, tip=tip, theta=theta)
    a = _sif(pos, disp, tip, theta)
    b = _sif(pos, disp, tip, theta, interpolate=True)
    assert b["KI"] == pytest.approx(a["KI"], rel=1e-12)
    assert b["KII"] == pytest.approx(a["KII"], rel=1e-12)
    assert b["pairs"] == a["pairs"]


# ----------------------------------------------------------------------------- 4: higher orders

def test_linear_extrapolation_removes_the_r_three_halves_term():
    """Added: the n = 2 Williams terms (T-stress, and the mode II rigid rotation) and the
    n = 3 terms (displacements ~ r^(3/2)).  On the faces (t = +-pi) n = 2 gives no jump (its
    u_eta ~ sin t vanishes, its u_xi is equal on both faces), and n = 3 gives
    V_3 = -(kappa+1) a_3 r^(3/2) / G, U_3 = -(kappa+1) b_3 r^(3/2) / G, so that
    K_I*(r) = K_I - sqrt(2 pi) a_3 r and K_II*(r) = K_II - sqrt(2 pi) b_3 r: a term linear in
    r, which a straight line through two points removes exactly at r = 0."""
    a3 = 0.2 * KI0 / (math.sqrt(2 * math.pi) * 15 * D)     # -20 % of K_I at the 15th particle
    b3 = -0.3 * KII0 / (math.sqrt(2 * math.pi) * 15 * D)   # +30 % of K_II
    extra = ((2, 5.0e6, 0.0), (2, 0.0, 3.0e6), (3, a3, b3))
    tip, theta = (-0.03, 0.011), 201.0
    pos, disp, _ = specimen(KI0, KII0, tip=tip, theta=theta, extra=extra)
    res = _sif(pos, disp, tip, theta)
    r = res["r_points"]
    # the two-point values carry the linear term, to round-off
    assert np.allclose(res["KI_points"], KI0 - math.sqrt(2 * math.pi) * a3 * r,
                       rtol=1e-9, atol=0)
    assert np.allclose(res["KII_points"], KII0 - math.sqrt(2 * math.pi) * b3 * r,
                       rtol=1e-9, atol=0)
    assert abs(res["KI_points"][1] / KI0 - 0.8) < 1e-6      # the term is really there
    # K(0) = 3 K(r1) - 2 K(r2) for r2 = 1.5 r1: round-off of the points x5, still < 1e-9
    assert rel(res["KI"], KI0) < 1e-9 and rel(res["KII"], KII0) < 1e-9


# ----------------------------------------------------------------------------- 5: dump files, CLI

def _write_dump(path, frames, cols=("id", "x", "y", "z", "c_disp[1]", "c_disp[2]",
                                    "c_disp[3]")):
    """frames: [(timestep, {column: array})]; rows in a shuffled order, as LAMMPS writes."""
    rng = np.random.default_rng(7)
    with open(path, "w") as f:
        for step, data in frames:
            n = len(data["id"])
            order = rng.permutation(n)
            x, y = data["x"], data["y"]
            f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{n}\n"
                    "ITEM: BOX BOUNDS ss ss pp\n"
                    f"{x.min():.17g} {x.max():.17g}\n{y.min():.17g} {y.max():.17g}\n"
                    "-0.0005 0.0005\n")
            f.write("ITEM: ATOMS " + " ".join(cols) + "\n")
            for i in order:
                f.write(" ".join(str(int(data[c][i])) if c == "id" else f"{data[c][i]:.17g}"
                                 for c in cols) + "\n")


def _frame(pos, disp, zero=False):
    n = pos.shape[0]
    u = np.zeros_like(disp) if zero else disp
    p = pos - disp + u
    return {"id": np.arange(1, n + 1), "x": p[:, 0], "y": p[:, 1], "z": np.zeros(n),
            "c_disp[1]": u[:, 0], "c_disp[2]": u[:, 1], "c_disp[3]": np.zeros(n)}


def _cli_json(capsys, args):
    rc = dlsm_sif.main(args + ["--json"])
    out, err = capsys.readouterr()
    assert rc == 0, err
    return json.loads(out)


def test_dump_round_trip_and_cli(tmp_path, capsys):
    tip, theta = (0.0123, -0.0456), 37.0
    pos, disp, _ = specimen(KI0, KII0, tip=tip, theta=theta)
    api = _sif(pos, disp, tip, theta)
    dump = str(tmp_path / "dump.sif")
    _write_dump(dump, [(0, _frame(pos, disp, zero=True)), (5000, _frame(pos, disp))])

    cols = dlsm_sif.read_dump(dump)                      # the last frame
    assert set(cols) == {"id", "x", "y", "z", "c_disp[1]", "c_disp[2]", "c_disp[3]"}
    assert cols["id"].dtype.kind == "i" and len(cols["id"]) == pos.shape[0]
    ts, first = dlsm_sif.read_dump_frame(dump, step=0)
    assert ts == 0 and np.all(first["c_disp[1]"] == 0)

    args = [dump, "--tip", repr(tip[0]), repr(tip[1]), "--theta", "37", "--E", repr(E),
            "--nu", repr(NU), "--spacing", repr(D)]
    out = _cli_json(capsys, args)
    assert out["timestep"] == 5000
    # %.17g round-trips doubles exactly; only the particle order differs from the API call
    for key in ("KI", "KII", "ucod_tip"):
        assert out[key] == pytest.approx(api[key], rel=1e-12)
    assert np.allclose(out["KI_points"], api["KI_points"], rtol=1e-12, atol=0)
    assert np.allclose(out["r_points"], api["r_points"], rtol=1e-12, atol=0)
    out0 = _cli_json(capsys, args + ["--step", "0"])     # the undeformed frame
    assert out0["KI"] == 0 and out0["KII"] == 0 and out0["ucod_tip"] == 0  # exact zeros
    # which the tool says may be a mistake (a dump of step 0, wrong columns); the loaded
    # frame draws no such warning
    dlsm_sif.main(args + ["--step", "0"])
    assert "warning: every displacement in" in capsys.readouterr().err
    dlsm_sif.main(args)
    assert "warning" not in capsys.readouterr().err
    # the text report prints the same extrapolated values
    assert dlsm_sif.main(args) == 0
    text = capsys.readouterr().out
    assert f"KI  = {api['KI']:.10g}" in text and "U_cod-tip" in text

    # reference positions from a second dump, matched by id, instead of displacement columns
    ref = str(tmp_path / "dump.ref")
    cur = str(tmp_path / "dump.cur")
    _write_dump(ref, [(0, _frame(pos, disp, zero=True))], cols=("id", "x", "y", "z"))
    _write_dump(cur, [(5000, _frame(pos, disp))], cols=("id", "x", "y", "z"))
    outr = _cli_json(capsys, [cur, "--ref", ref] + args[1:])
    # u = x - X from 17-digit positions: |x| ~ 0.05 m vs u ~ 1e-6 m leaves ~1e-11 relative
    for key in ("KI", "KII", "ucod_tip"):
        assert outr[key] == pytest.approx(api[key], rel=1e-9)

    # the displacement columns under other names
    alt = str(tmp_path / "dump.alt")
    fr = _frame(pos, disp)
    fr["c_d[1]"], fr["c_d[2]"] = fr.pop("c_disp[1]"), fr.pop("c_disp[2]")
    _write_dump(alt, [(1, fr)], cols=("id", "x", "y", "c_d[1]", "c_d[2]"))
    outa = _cli_json(capsys, [alt, "--ux", "c_d[1]", "--uy", "c_d[2]"] + args[1:])
    assert outa["KI"] == pytest.approx(api["KI"], rel=1e-12)   # same numbers, renamed columns


def test_cli_errors_exit_2(tmp_path, capsys):
    pos, disp, _ = specimen(KI0, 0.0)
    bad = str(tmp_path / "dump.bad")
    _write_dump(bad, [(100, _frame(pos, disp))],
                cols=("id", "x", "y", "z", "c_disp[1]", "c_disp[3]"))
    base = ["--tip", "0", "0", "--E", repr(E), "--nu", repr(NU), "--spacing", repr(D)]
    # a real process: the exit status and the message naming the missing column
    p = subprocess.run([sys.executable, TOOL, bad] + base, capture_output=True, text=True,
                       timeout=60)
    assert p.returncode == 2
    assert "c_disp[2]" in p.stderr and "not in" in p.stderr

    good = str(tmp_path / "dump.good")
    _write_dump(good, [(100, _frame(pos, disp))])
    cases = [
        (["--ux", "v_ux", "--uy", "c_disp[2]"], "v_ux"),            # renamed column absent
        (["--points", "10", "40"], "40th position"),                # the face is 25 d long
        (["--step", "7"], "no frame with timestep 7"),
        (["--theta", "90"], "no upper-face particles"),             # wrong crack direction
    ]
    for extra, msg in cases:
        assert dlsm_sif.main([good] + base + extra) == 2
        err = capsys.readouterr().err
        assert msg in err, err
    assert dlsm_sif.main([str(tmp_path / "none")] + base) == 2
    assert "cannot read" in capsys.readouterr().err


# ----------------------------------------------------------------------------- 6: U_cod-tip

def test_ucod_tip_is_the_opening_of_the_tip_bond():
    tip, theta = (0.0123, -0.0456), 37.0
    pos, disp, (xi, eta, g) = specimen(KI0, KII0, tip=tip, theta=theta, mapping="true")
    res = _sif(pos, disp, tip, theta)
    # by hand: the bond (0, +d/2)-(0, -d/2) across the crack at the tip, r = d/2, t = +-pi/2
    uxu, uyu = leading(D / 2, np.pi / 2, KI0, KII0)
    uxl, uyl = leading(D / 2, -np.pi / 2, KI0, KII0)
    hand = math.hypot(uxu - uxl, D + uyu - uyl) - D
    assert hand > 0
    # hypot - d cancels ~3 of 16 digits (u ~ 1e-6 m vs d = 1e-3 m); the tool avoids it
    assert res["ucod_tip"] == pytest.approx(hand, rel=1e-9)
    up, lo = res["tip_pair"]                   # one particle on each side, at xi = 0
    assert len(up) == 1 and len(lo) == 1
    assert abs(xi[up[0]]) < 1e-12 and abs(xi[lo[0]]) < 1e-12
    assert eta[up[0]] == pytest.approx(D / 2) and eta[lo[0]] == pytest.approx(-D / 2)
    # the same field on the particles' own polar angles (faces at t = pi - atan(g/r)):
    # K*(r) is no longer exactly constant but off by O((g/r)^2) = 0.25 % at the 10th
    # particle (measured: 1e-4 and 1.5e-3 after extrapolation)
    assert rel(res["KI"], KI0) < 5e-3 and rel(res["KII"], KII0) < 5e-3


def test_mts_angle_maximises_the_hoop_stress():
    """dlsm_sif.mts_angle against a brute-force maximum over theta (a 1e-4 degree grid) of the
    singular hoop stress cos(theta/2) (KI cos^2(theta/2) - 3/2 KII sin(theta)), for mixities from
    mode I to mode II of both signs; pure mode II is arccos(1/3) = 70.5288 degrees, clockwise
    for KII > 0 (Erdogan and Sih 1963); pure mode I does not kink."""
    theta = np.radians(np.linspace(-179.0, 179.0, 3_580_001))
    half = 0.5 * theta
    for KI, KII in [(1.0, 0.0), (1.0, -0.68), (1.454, -0.984), (0.085, -0.636), (1.0, 0.3),
                    (0.0, 1.0), (0.0, -2.0), (2.0, 5.0)]:
        hoop = np.cos(half) * (KI * np.cos(half) ** 2 - 1.5 * KII * np.sin(theta))
        best = np.degrees(theta[np.argmax(hoop)])
        assert abs(dlsm_sif.mts_angle(KI, KII) - best) < 1e-4, (KI, KII, best)
    assert abs(dlsm_sif.mts_angle(0.0, 1.0) + math.degrees(math.acos(1.0 / 3.0))) < 1e-12
    assert dlsm_sif.mts_angle(1.0, 0.0) == 0.0
    with pytest.raises(ValueError):
        dlsm_sif.mts_angle(-1.0, 0.0)
