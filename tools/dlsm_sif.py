#!/usr/bin/env python3
"""Apparent stress intensity factors of a DLSM crack by displacement extrapolation.

Implements the method of Section 3.1 of the crack-propagation paper (Eqs. 13-14): the
opening V and sliding U displacement jumps between the upper and lower crack faces at a
distance r behind the tip give the apparent stress intensity factors

    K_I*(r)  = sqrt(2 pi / r) * G / (1 + kappa) * V
    K_II*(r) = sqrt(2 pi / r) * G / (1 + kappa) * U

with G = E / (2 (1 + nu)), kappa = (3 - nu) / (1 + nu) in plane stress and 3 - 4 nu in plane
strain.  K*(r) is evaluated at the k-th particles behind the tip (the paper: the 10th and
the 15th) and extrapolated linearly to r = 0.  U_cod-tip, the normal deformation of the bond
across the crack at the tip, is reported as well.

Module use::

    import dlsm_sif
    cols = dlsm_sif.read_dump("dump.sif")             # last timestep
    pos = np.column_stack([cols["x"], cols["y"]])
    disp = np.column_stack([cols["c_disp[1]"], cols["c_disp[2]"]])
    res = dlsm_sif.sif(pos, disp, tip=(0.02, 0.0005), theta_deg=0.0, E=4.1e9, nu=0.19,
                       spacing=1e-3)
    res["KI"], res["KII"], res["ucod_tip"]

Command line::

    python3 tools/dlsm_sif.py dump.sif --tip 0.02 0.0005 --theta 0 --E 4.1e9 --nu 0.19 \
        --spacing 1e-3

See tools/README.md.  Errors in the input (missing columns, no face particles at a requested
point, a missing timestep) raise SIFError, a ValueError; the command line prints them and
exits with status 2.
"""

import argparse
import gzip
import json
import math
import sys

from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("numpy")

import numpy as np  # noqa: E402

__all__ = ["SIFError", "kappa", "shear_modulus", "read_dump", "read_dump_frame",
           "estimate_spacing", "extrapolate", "mts_angle", "sif", "main"]

DEFAULT_POINTS = (10, 15)
DEFAULT_BAND = 0.75          # in particle spacings
_TIE = 1e-3                  # |xi| differences below _TIE * d count as ties
_SAME_SITE = 0.1             # closer than this (in d) in xi and eta: one site (slab layers)
_MAX_GAP = 2.0               # interpolation: the face sites bracketing a position at most this
                             # far apart (in d; a band of d along an inclined line on the square
                             # lattice holds one site per d on average, gaps up to 1.4 d)


class SIFError(ValueError):
    """A problem with the input data or parameters (exit status 2 on the command line)."""


# ----------------------------------------------------------------------------- material

def kappa(nu, plane="stress"):
    """Kolosov constant: (3 - nu) / (1 + nu) in plane stress, 3 - 4 nu in plane strain."""
    if plane == "stress":
        return (3.0 - nu) / (1.0 + nu)
    if plane == "strain":
        return 3.0 - 4.0 * nu
    raise SIFError(f"plane must be 'stress' or 'strain', not {plane!r}")


def shear_modulus(E, nu):
    """G = E / (2 (1 + nu))."""
    return E / (2.0 * (1.0 + nu))


# ----------------------------------------------------------------------------- dump files

def _open_text(path):
    if str(path).endswith(".gz"):
        return gzip.open(path, "rt")
    return open(path, "r")


def _frames(path):
    """Yield (timestep, column names, atom lines) for every frame of a LAMMPS text dump."""
    try:
        f = _open_text(path)
    except OSError as e:
        raise SIFError(f"cannot read dump file {path}: {e.strerror or e}") from None
    with f:
        step, natoms = None, None
        while True:
            line = f.readline()
            if not line:
                return
            if not line.startswith("ITEM:"):
                continue            # the value lines of items we do not use (UNITS, TIME, ...)
            item = line[5:].strip()
            if item.startswith("TIMESTEP"):
                try:
                    step = int(f.readline().split()[0])
                except (ValueError, IndexError):
                    raise SIFError(f"{path}: bad ITEM: TIMESTEP value") from None
            elif item.startswith("NUMBER OF ATOMS"):
                try:
                    natoms = int(f.readline().split()[0])
                except (ValueError, IndexError):
                    raise SIFError(f"{path}: bad ITEM: NUMBER OF ATOMS value") from None
            elif item.startswith("BOX BOUNDS"):
                for _ in range(3):
                    f.readline()
            elif item.startswith("ATOMS"):
                if natoms is None:
                    raise SIFError(f"{path}: ITEM: ATOMS without ITEM: NUMBER OF ATOMS "
                                   "(not a LAMMPS dump custom text file?)")
                names = item.split()[1:]
                lines = [f.readline() for _ in range(natoms)]
                if natoms and not lines[-1]:
                    raise SIFError(f"{path}: the frame of timestep {step} is truncated "
                                   f"(fewer than {natoms} atom lines)")
                yield step, names, lines
                natoms = None


def _parse_frame(path, step, names, lines):
    ncol = len(names)
    if ncol == 0:
        raise SIFError(f"{path}: ITEM: ATOMS line of timestep {step} names no columns")
    if len(set(names)) != ncol:
        raise SIFError(f"{path}: repeated column names in ITEM: ATOMS: {' '.join(names)}")
    table = [ln.split() for ln in lines]
    for i, row in enumerate(table):
        if len(row) != ncol:
            raise SIFError(f"{path}: timestep {step}, atom line {i + 1} has {len(row)} values, "
                           f"the ATOMS header names {ncol}")
    strings = np.array(table, dtype=str).reshape(len(table), ncol)
    cols = {}
    for j, name in enumerate(names):
        s = strings[:, j]
        try:
            if name in ("id", "type", "mol", "proc", "procp1"):
                cols[name] = s.astype(np.int64)
                continue
        except ValueError:
            pass
        try:
            cols[name] = s.astype(float)
        except ValueError:
            cols[name] = s          # e.g. 'element': kept as strings
    return cols


def read_dump_frame(path, step=None, first=False):
    """Read one frame of a LAMMPS text dump (dump custom/atom, optionally .gz).

    step: the timestep to read; None reads the last frame (the first with first=True).
    Returns (timestep, columns), columns a dict from the names of the ITEM: ATOMS header to
    numpy arrays (integers for id/type/mol, floats otherwise).
    """
    chosen, seen = None, []
    for ts, names, lines in _frames(path):
        seen.append(ts)
        if step is None:
            chosen = (ts, names, lines)
            if first:
                break
        elif ts == step:
            chosen = (ts, names, lines)
            break
    if chosen is None:
        if not seen:
            raise SIFError(f"{path}: no ITEM: ATOMS frame (not a LAMMPS text dump?)")
        shown = ", ".join(str(s) for s in seen[:10]) + (", ..." if len(seen) > 10 else "")
        raise SIFError(f"{path}: no frame with timestep {step} (timesteps: {shown})")
    ts, names, lines = chosen
    return ts, _parse_frame(path, ts, names, lines)


def read_dump(path, step=None):
    """Columns of one frame of a LAMMPS text dump (the last unless step is given)."""
    return read_dump_frame(path, step)[1]


def read_dump_frames(path, steps=None):
    """Yield (timestep, columns) for every frame of a LAMMPS text dump, columns as in
    read_dump_frame (in the order of the ITEM: ATOMS header); with steps (a set of
    timesteps), only those frames, the others skipped unparsed."""
    for ts, names, lines in _frames(path):
        if steps is None or ts in steps:
            yield ts, _parse_frame(path, ts, names, lines)


def dump_steps(path):
    """The timesteps of a LAMMPS text dump's frames, in file order, without parsing their
    atoms (a fraction of the time read_dump_frames takes)."""
    return [ts for ts, _, _ in _frames(path)]


# ----------------------------------------------------------------------------- geometry

def estimate_spacing(positions, near=None, sample=400):
    """Median nearest-neighbour distance of the (up to) `sample` particles nearest `near`
    (default: the centroid), in the full dimension of `positions` (give z for slabs, whose
    layers coincide in xy)."""
    p = np.asarray(positions, dtype=float)
    if p.ndim != 2 or p.shape[0] < 2:
        raise SIFError("need at least two particles to estimate the spacing")
    c = p[:, :2].mean(axis=0) if near is None else np.asarray(near, dtype=float)[:2]
    d2 = np.sum((p[:, :2] - c) ** 2, axis=1)
    m = min(sample, p.shape[0])
    idx = np.argpartition(d2, m - 1)[:m] if m < p.shape[0] else np.arange(p.shape[0])
    q = p[idx]
    dist = np.sqrt(np.sum((q[:, None, :] - q[None, :, :]) ** 2, axis=2))
    np.fill_diagonal(dist, np.inf)
    d = float(np.median(dist.min(axis=1)))
    if not d > 0.0:
        raise SIFError("estimated particle spacing is zero (particles coincide; for a slab "
                       "give z, or give the spacing)")
    return d


def _pick(cand, xi, eta, target, d):
    """Index of the candidate whose xi is nearest `target`; ties (within _TIE d) go to the
    row nearest the crack line, then toward the tip (larger xi).  Returns (best, site):
    site = all candidates at the same lattice site in the plane (slab layers)."""
    dist = np.abs(xi[cand] - target)
    tied = cand[dist <= dist.min() + _TIE * d]
    order = np.lexsort((-xi[tied], np.round(np.abs(eta[tied]) / (_TIE * d))))
    best = tied[order[0]]
    site = cand[(np.abs(xi[cand] - xi[best]) <= _SAME_SITE * d)
                & (np.abs(eta[cand] - eta[best]) <= _SAME_SITE * d)]
    return best, site


def _bracket(cand, xi, eta, target, d):
    """Linear interpolation along a face at xi = target: the face sites nearest the target at
    or behind it and at or ahead of it (ties within _TIE d to the row nearest the crack line;
    slab layers averaged). Returns [(site, weight)], one site when one lies at the target
    (within _TIE d), or None when the target is not bracketed by two sites at most
    _MAX_GAP d apart."""
    hit = cand[np.abs(xi[cand] - target) <= _TIE * d]
    if hit.size:
        return [(_pick(hit, xi, eta, target, d)[1], 1.0)]
    ends = []
    for side in (-1.0, 1.0):
        near = cand[side * (xi[cand] - target) > 0]
        if near.size == 0:
            return None
        ends.append(_pick(near, xi, eta, target, d)[1])
    x0, x1 = xi[ends[0]].mean(), xi[ends[1]].mean()
    if x1 - x0 > _MAX_GAP * d:
        return None
    w1 = (target - x0) / (x1 - x0)
    return [(ends[0], 1.0 - w1), (ends[1], w1)]


def _label(ids, site):
    if ids is None:
        return [int(i) for i in site]
    return [int(ids[i]) for i in site]


def extrapolate(r, V, U, G, kap):
    """The paper's Eqs. 13-14 at the points r (opening V, sliding U there), K*(r) =
    sqrt(2 pi / r) G / (1 + kappa) (V, U), extrapolated linearly to r = 0 (two points: the
    line through them; more: least squares). Returns (KI, KII, KI*(r), KII*(r))."""
    r, V, U = (np.asarray(v, dtype=float) for v in (r, V, U))
    f = np.sqrt(2.0 * np.pi / r) * G / (1.0 + kap)
    KI_pts, KII_pts = f * V, f * U
    if r.size == 2:
        r1, r2 = r
        KI = KI_pts[0] - r1 * (KI_pts[1] - KI_pts[0]) / (r2 - r1)
        KII = KII_pts[0] - r1 * (KII_pts[1] - KII_pts[0]) / (r2 - r1)
    else:                                   # least-squares line, intercept at r = 0
        A = np.column_stack([np.ones_like(r), r])
        KI = np.linalg.lstsq(A, KI_pts, rcond=None)[0][0]
        KII = np.linalg.lstsq(A, KII_pts, rcond=None)[0][0]
    return float(KI), float(KII), KI_pts, KII_pts


def mts_angle(KI, KII):
    """The kink angle (degrees) of the maximum tangential stress criterion (Erdogan and Sih
    1963): the direction theta0 from the crack's own direction, counter-clockwise positive in
    the frame of the SIFs, where the hoop stress of the singular field,
    cos(theta/2) (KI cos^2(theta/2) - 3/2 KII sin(theta)), is largest. It solves
    KI sin(theta) + KII (3 cos(theta) - 1) = 0:
    theta0 = 2 atan((KI - sqrt(KI^2 + 8 KII^2)) / (4 KII)); 0 in mode I, -+70.53 degrees in
    pure mode II (KII > 0 kinks clockwise)."""
    KI, KII = float(KI), float(KII)
    if KII == 0.0:
        if KI <= 0.0:
            raise ValueError("mts_angle: KI <= 0 and KII = 0: a closed crack does not kink")
        return 0.0
    return float(np.degrees(2.0 * np.arctan((KI - np.sqrt(KI * KI + 8.0 * KII * KII))
                                            / (4.0 * KII))))


def sif(positions, displacements, tip, theta_deg, E, nu, spacing=None, points=DEFAULT_POINTS,
        plane="stress", band=None, ids=None, interpolate=False):
    """Apparent stress intensity factors by two-point displacement extrapolation.

    positions      (N, 2) or (N, 3) current positions (only x, y are used for the crack;
                   z, if given, only for estimating the spacing)
    displacements  (N, 2) or (N, 3) displacements from the reference state (the columns
                   of compute displace/atom); reference positions = positions - displacements
    tip            (x, y) of the crack tip
    theta_deg      direction of the crack, from the crack interior toward the tip
                   (the propagation direction), degrees counter-clockwise from +x
    E, nu          Young's modulus and Poisson's ratio
    spacing        particle spacing d; None: median nearest-neighbour distance near the tip
    points         the particles behind the tip to use, counted 1, 2, ... from the tip
                   (targets xi = -k d); two or more
    plane          'stress' or 'strain' (kappa)
    band           face tolerance (length): face particles have 0 < eta <= band (upper) or
                   -band <= eta < 0 (lower); None: 0.75 d
    ids            optional particle ids, used in the report only (default: row indices)
    interpolate    False: the face particle nearest each position -k d (within d/2), r the
                   mean of the upper and lower particles' distances; True: each face's
                   displacement interpolated linearly in xi to the position -k d exactly
                   between the nearest face particles behind and ahead of it (at most 2 d
                   apart; a particle at the position is used as it is), r = k d. For cracks
                   inclined on the lattice, whose faces are steps: the particles near the
                   crack line are not at the positions k d, nor upper opposite lower

    Particles are selected and r is measured in the reference configuration, in the local
    frame (xi along the crack, eta normal to it, origin at the tip, xi < 0 behind the tip).

    Returns a dict: KI, KII (extrapolated to r = 0), KI_points, KII_points, r_points,
    V_points, U_points (arrays, one per point), ucod_tip, and the details: points, spacing,
    band, G, kappa, plane, pairs (upper and lower ids for each point), tip_pair.
    """
    P = np.asarray(positions, dtype=float)
    D = np.asarray(displacements, dtype=float)
    if P.ndim != 2 or P.shape[1] not in (2, 3):
        raise SIFError(f"positions must be an (N, 2) or (N, 3) array, got shape {P.shape}")
    if D.ndim != 2 or D.shape[0] != P.shape[0] or D.shape[1] < 2:
        raise SIFError(f"displacements must be an (N, 2) or (N, 3) array matching the "
                       f"{P.shape[0]} positions, got shape {D.shape}")
    if not (np.all(np.isfinite(P)) and np.all(np.isfinite(D[:, :2]))):
        raise SIFError("positions or displacements contain NaN or infinite values")
    if not E > 0:
        raise SIFError(f"E must be positive, got {E}")
    if not -1.0 < nu < 0.5:
        raise SIFError(f"nu must be in (-1, 0.5), got {nu}")
    kap = kappa(nu, plane)
    G = shear_modulus(E, nu)
    pts = [int(k) for k in points]
    if len(pts) < 2 or len(set(pts)) != len(pts) or min(pts) < 1:
        raise SIFError(f"points must be two or more distinct positive integers, got {points}")
    tip = np.asarray(tip, dtype=float)
    if tip.shape != (2,):
        raise SIFError(f"tip must be (x, y), got {tip!r}")
    if ids is not None:
        ids = np.asarray(ids)
        if ids.shape != (P.shape[0],):
            raise SIFError("ids must have one entry per particle")

    ref = P.copy()
    ref[:, :2] -= D[:, :2]
    if P.shape[1] == 3 and D.shape[1] >= 3:
        ref[:, 2] -= D[:, 2]
    if spacing is None:
        d = estimate_spacing(ref, near=tip)
    else:
        d = float(spacing)
        if not d > 0:
            raise SIFError(f"spacing must be positive, got {spacing}")
    b = DEFAULT_BAND * d if band is None else float(band)
    if not b > 0:
        raise SIFError(f"band must be positive, got {band}")

    th = math.radians(theta_deg)
    c, s = math.cos(th), math.sin(th)
    dx, dy = ref[:, 0] - tip[0], ref[:, 1] - tip[1]
    xi = c * dx + s * dy
    eta = -s * dx + c * dy
    uxi = c * D[:, 0] + s * D[:, 1]
    ueta = -s * D[:, 0] + c * D[:, 1]

    upper = (eta > 0) & (eta <= b)
    lower = (eta < 0) & (eta >= -b)
    faces = {"upper": upper, "lower": lower}
    where = (f"(tip ({tip[0]:g}, {tip[1]:g}), theta {theta_deg:g} deg, spacing {d:g}, "
             f"band {b:g})")
    for name, m in faces.items():
        if not np.any(m & (xi < 0)):
            sign = "0 < eta <= band" if name == "upper" else "-band <= eta < 0"
            raise SIFError(f"no {name}-face particles behind the tip ({sign}, xi < 0) {where}; "
                           "check --tip, --theta (the direction of propagation) and --band")

    r_pts, V_pts, U_pts, pairs = [], [], [], []
    for k in pts:
        target = -k * d
        chosen = {}
        for name, m in faces.items():
            cand = np.flatnonzero(m & (xi < 0))
            if interpolate:
                terms = _bracket(cand, xi, eta, target, d)
                if terms is None:
                    raise SIFError(
                        f"no {name}-face particles behind and ahead of the {k}th position "
                        f"behind the tip (xi = {target:g}) within {_MAX_GAP:g} spacings of "
                        f"each other to interpolate between {where}; is the crack face "
                        f"{(k + 1) * d:g} long, and are the tip, theta, spacing and band "
                        "right?")
            else:
                best, site = _pick(cand, xi, eta, target, d)
                if abs(xi[best] - target) > (0.5 + _TIE) * d:     # staggered faces: d/2
                    raise SIFError(
                        f"no {name}-face particle at the {k}th position behind the tip "
                        f"(xi = {target:g}): the nearest is at xi = {xi[best]:g}, more than "
                        f"half a spacing away {where}; is the crack face {k * d:g} long, and "
                        "are the tip, theta and spacing right? (a crack inclined on the "
                        "lattice: interpolate along its faces, --interpolate)")
                terms = [(site, 1.0)]
            chosen[name] = terms
        up, lo = chosen["upper"], chosen["lower"]

        def face(terms, u):
            return sum(w * u[site].mean() for site, w in terms)

        if interpolate:
            r_pts.append(k * d)
        else:
            r_pts.append(0.5 * (abs(face(up, xi)) + abs(face(lo, xi))))
        V_pts.append(face(up, ueta) - face(lo, ueta))
        U_pts.append(face(up, uxi) - face(lo, uxi))
        pairs.append((sum((_label(ids, site) for site, _ in up), []),
                      sum((_label(ids, site) for site, _ in lo), [])))
    r_pts, V_pts, U_pts = np.array(r_pts), np.array(V_pts), np.array(U_pts)
    if np.unique(r_pts).size != r_pts.size:
        raise SIFError(f"the points {pts} fall on the same particles (r = {r_pts}); "
                       "check the spacing")
    KI, KII, KI_pts, KII_pts = extrapolate(r_pts, V_pts, U_pts, G, kap)

    # U_cod-tip: the bond across the crack at the tip, current minus reference length
    tip_sites = {}
    for name, m in faces.items():
        cand = np.flatnonzero(m & (xi <= 0.5 * d))
        if cand.size == 0:
            raise SIFError(f"no {name}-face particle at the tip (xi <= d/2) {where}")
        best, site = _pick(cand, xi, eta, 0.0, d)
        if abs(xi[best]) > 1.0 * d:
            raise SIFError(f"no {name}-face particle within a spacing of the tip: the nearest "
                           f"is at xi = {xi[best]:g} {where}")
        tip_sites[name] = site
    up, lo = tip_sites["upper"], tip_sites["lower"]
    a0 = ref[up, :2].mean(axis=0) - ref[lo, :2].mean(axis=0)     # reference bond vector
    du = D[up, :2].mean(axis=0) - D[lo, :2].mean(axis=0)
    a1 = a0 + du                                                 # current bond vector
    # |a1| - |a0| without cancellation: (|a1|^2 - |a0|^2) / (|a1| + |a0|)
    ucod = float((2.0 * a0 @ du + du @ du) / (np.hypot(*a1) + np.hypot(*a0)))

    return {
        "KI": float(KI), "KII": float(KII),
        "KI_points": KI_pts, "KII_points": KII_pts, "r_points": r_pts,
        "V_points": V_pts, "U_points": U_pts,
        "ucod_tip": ucod,
        "points": pts, "spacing": d, "band": b, "G": G, "kappa": kap, "plane": plane,
        "pairs": pairs, "tip_pair": (_label(ids, up), _label(ids, lo)),
    }


# ----------------------------------------------------------------------------- command line

def _column(cols, name, path, hint=""):
    if name not in cols:
        raise SIFError(f"column '{name}' not in {path} (columns: {' '.join(cols)}){hint}")
    try:
        return np.asarray(cols[name], dtype=float)
    except ValueError:
        raise SIFError(f"column '{name}' of {path} is not numeric") from None


def _xyz(cols, path):
    # unwrapped coordinates first: compute displace/atom measures unwrapped displacements
    for x, y, z in (("xu", "yu", "zu"), ("x", "y", "z")):
        if x in cols and y in cols:
            xyz = [_column(cols, x, path), _column(cols, y, path)]
            if z in cols:
                xyz.append(_column(cols, z, path))
            return np.column_stack(xyz)
    raise SIFError(f"column 'x' (or 'xu') and 'y' (or 'yu') not both in {path} "
                   f"(columns: {' '.join(cols)}); dump unscaled coordinates x y z")


def load(path, step=None, ux=None, uy=None, ref=None, ref_step=None):
    """Positions, displacements and ids from a dump (displacement columns, or a reference
    dump matched by id).  Returns (timestep, positions, displacements, ids)."""
    ts, cols = read_dump_frame(path, step)
    pos = _xyz(cols, path)
    ids = cols.get("id")
    if ref is None:
        ux = ux or "c_disp[1]"
        uy = uy or "c_disp[2]"
        hint = ("; dump the columns of compute displace/atom (c_disp[1] c_disp[2] for "
                "'compute disp all displace/atom'), name them with --ux/--uy, or give "
                "reference positions with --ref")
        disp = np.column_stack([_column(cols, ux, path, hint), _column(cols, uy, path, hint)])
    else:
        if ux or uy:
            raise SIFError("give either displacement columns (--ux/--uy) or --ref, not both")
        rts, rcols = read_dump_frame(ref, ref_step, first=True)
        if "id" not in cols:
            raise SIFError(f"column 'id' not in {path} (columns: {' '.join(cols)}); "
                           "--ref matches particles by id")
        if "id" not in rcols:
            raise SIFError(f"column 'id' not in {ref} (columns: {' '.join(rcols)}); "
                           "--ref matches particles by id")
        rpos = _xyz(rcols, ref)
        rid = np.asarray(rcols["id"])
        order = np.argsort(rid, kind="stable")
        rid_sorted = rid[order]
        if np.any(rid_sorted[1:] == rid_sorted[:-1]):
            raise SIFError(f"{ref}: repeated atom ids")
        at = np.searchsorted(rid_sorted, ids)
        ok = (at < rid_sorted.size) & (rid_sorted[np.minimum(at, rid_sorted.size - 1)] == ids)
        if not np.all(ok):
            missing = ids[~ok]
            raise SIFError(f"{np.count_nonzero(~ok)} atom ids of {path} are not in {ref} "
                           f"(e.g. {missing[:5].tolist()})")
        rp = rpos[order[at]]
        n = min(pos.shape[1], rp.shape[1])
        disp = pos[:, :n] - rp[:, :n]
        pos = pos[:, :n]
    return ts, pos, disp, ids


def _parser():
    p = argparse.ArgumentParser(
        prog="dlsm_sif.py",
        description="Apparent stress intensity factors K_I, K_II of a crack in a DLSM dump by "
                    "two-point displacement extrapolation (paper Eqs. 13-14), and U_cod-tip.")
    p.add_argument("dump", help="LAMMPS text dump (dump custom) with id x y [z] and "
                                "displacement columns (or --ref)")
    p.add_argument("--tip", nargs=2, type=float, required=True, metavar=("X", "Y"),
                   help="crack tip position")
    p.add_argument("--theta", type=float, default=0.0, metavar="DEG",
                   help="crack direction, from the crack interior toward the tip (propagation "
                        "direction), degrees counter-clockwise from +x (default 0)")
    p.add_argument("--E", type=float, required=True, help="Young's modulus")
    p.add_argument("--nu", type=float, required=True, help="Poisson's ratio")
    p.add_argument("--plane", choices=("stress", "strain"), default="stress",
                   help="kappa = (3-nu)/(1+nu) (stress, default) or 3-4nu (strain)")
    p.add_argument("--spacing", type=float, default=None, metavar="D",
                   help="particle spacing (default: median nearest-neighbour distance "
                        "near the tip)")
    p.add_argument("--band", type=float, default=None, metavar="B",
                   help="face tolerance in length units: face particles have 0 < eta <= B or "
                        "-B <= eta < 0 (default 0.75 spacing)")
    p.add_argument("--points", nargs="+", type=int, default=list(DEFAULT_POINTS), metavar="K",
                   help="k-th particles behind the tip used for the extrapolation "
                        "(default 10 15)")
    p.add_argument("--interpolate", action="store_true",
                   help="interpolate each face's displacement linearly to the positions k d "
                        "behind the tip (cracks inclined on the lattice) instead of taking "
                        "the particle nearest each")
    p.add_argument("--step", type=int, default=None, help="timestep to read (default: last)")
    p.add_argument("--ux", default=None, help="x displacement column (default c_disp[1])")
    p.add_argument("--uy", default=None, help="y displacement column (default c_disp[2])")
    p.add_argument("--ref", default=None, metavar="FILE",
                   help="reference dump (id x y), matched by id, instead of displacement "
                        "columns")
    p.add_argument("--ref-step", type=int, default=None,
                   help="timestep of the reference dump (default: its first frame)")
    p.add_argument("--json", action="store_true", help="print the results as JSON")
    return p


def _jsonable(res):
    out = {}
    for k, v in res.items():
        out[k] = v.tolist() if isinstance(v, np.ndarray) else v
    return out


def main(argv=None):
    args = _parser().parse_args(argv)
    try:
        ts, pos, disp, ids = load(args.dump, args.step, args.ux, args.uy, args.ref,
                                  args.ref_step)
        res = sif(pos, disp, args.tip, args.theta, args.E, args.nu, spacing=args.spacing,
                  points=args.points, plane=args.plane, band=args.band, ids=ids,
                  interpolate=args.interpolate)
    except SIFError as e:
        print(f"dlsm_sif.py: error: {e}", file=sys.stderr)
        return 2
    # a dump of the reference state (step 0) or the wrong columns gives K = 0 without a fault
    if not np.any(np.asarray(disp)[:, :2]):
        print(f"dlsm_sif.py: warning: every displacement in {args.dump} at timestep {ts} is "
              "zero (a dump of the reference state, e.g. step 0, or the wrong --ux/--uy "
              "columns?): K_I and K_II are 0", file=sys.stderr)
    if args.json:
        out = _jsonable(res)
        out.update(dump=args.dump, timestep=ts, tip=list(args.tip), theta_deg=args.theta)
        print(json.dumps(out, indent=1))
        return 0
    print(f"{args.dump}: timestep {ts}, {pos.shape[0]} particles")
    print(f"tip ({args.tip[0]:.10g}, {args.tip[1]:.10g}), theta {args.theta:g} deg, "
          f"spacing {res['spacing']:.6g}, band {res['band']:.6g}")
    print(f"plane {res['plane']}: E {args.E:.6g}, nu {args.nu:g}, G {res['G']:.6g}, "
          f"kappa {res['kappa']:.6g}")
    print(f"{'k':>4} {'r':>13} {'V':>13} {'U':>13} {'KI*(r)':>13} {'KII*(r)':>13}"
          "  upper / lower ids")
    for i, k in enumerate(res["points"]):
        up, lo = res["pairs"][i]
        print(f"{k:>4} {res['r_points'][i]:13.6e} {res['V_points'][i]:13.6e} "
              f"{res['U_points'][i]:13.6e} {res['KI_points'][i]:13.6e} "
              f"{res['KII_points'][i]:13.6e}  {','.join(map(str, up))} / "
              f"{','.join(map(str, lo))}")
    print(f"KI  = {res['KI']:.10g}")
    print(f"KII = {res['KII']:.10g}")
    up, lo = res["tip_pair"]
    print(f"U_cod-tip = {res['ucod_tip']:.10g}  (bond {','.join(map(str, up))} / "
          f"{','.join(map(str, lo))})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
