"""Strength of a DLSM lattice under a homogeneous stress, and the Un that gives a measured strength.

    /usr/bin/python3 dlsm_strength.py --E 15e9 --nu 0.21 --d 1e-3 --strength 3.81e6 \\
        --state brazilian [--lattice sc|hex] [--tilt DEG] [--plane stress|strain] [--arc DEG]

A bond breaks when its normal deformation, l (n . eps . n) for a bond of length l and direction
n under the strain eps, passes Un (`pair_style dlsm`, failure by the normal spring). Under a
homogeneous stress sigma * S (S the stress state per unit load, sigma its magnitude) in the
isotropic material (E, nu), the first bond breaks at

    sigma_f = E (Un / d) / R,    R = max over the bonds of (l / d) n . (E eps_S) . n,

with eps_S the strain of S. R depends on the lattice, its orientation and the stress state,
not on E or Un: a user who sets Un / d = sigma_t / E (R = 1) gets sigma_t only where a bond of
length d lies along a principal tension that acts alone. The tool prints R, the strength for a
given Un (--Un) and the Un for a given strength (--strength).

Lattices (bond directions and lengths in units of the spacing d): sc, the 18-neighbour simple
cubic lattice of rbond 1.5 d (6 bonds of length d, 12 of sqrt(2) d); hex, the 2d triangular
lattice (6 bonds of length d; the `lattice hex` orientation, a bond along x). --tilt turns the
lattice about z (the body stays, the lattice turns).

Stress states (the load along y where it has a direction):
  uniaxial      sigma along the direction --angle (degrees from x; tension > 0)
  biaxial       sigma_xx = sigma, sigma_yy = --ratio * sigma
  brazilian     the Brazilian disc's centre under diametral point loads along y:
                sigma_xx = sigma, sigma_yy = -3 sigma, sigma = 2 P / (pi D t)
  brazilian with --arc A: the load spread as a uniform radial pressure over an arc of
                half-angle A on each end (Hondros 1959); R is the largest along the loaded
                diameter up to rho = r / R = --rho-max (default 0.95: the contact's own
                stresses are not those of a smooth pressure), printed with its place rho (the
                first break is at the centre only where the arc is wide enough)
In 3d and in plane stress sigma_zz = 0; --plane strain sets eps_zz = 0 (2d hex).

As a module: `bonds(lattice, tilt)`, `strain(stress, E, nu, plane)`, `ratio(...)`,
`hondros(rho, arc)`.
"""
import argparse
import math

from dlsm_python import require  # noqa: E402  (a clear message where a module is missing)

require("numpy")

import numpy as np  # noqa: E402

LATTICES = ("sc", "hex")
STATES = ("uniaxial", "biaxial", "brazilian")


def bonds(lattice, tilt_deg=0.0):
    """Bond vectors (l n, in units of d) of one particle of the lattice, turned by tilt_deg
    about z; each bond appears once with its opposite."""
    if lattice == "sc":
        vecs = [v for v in np.ndindex(3, 3, 3)]
        vecs = np.array(vecs, dtype=float) - 1.0
        length2 = (vecs ** 2).sum(axis=1)
        vecs = vecs[(length2 > 0) & (length2 <= 2.25)]          # rbond 1.5 d: d and sqrt(2) d
    elif lattice == "hex":
        ang = np.radians(60.0 * np.arange(6))
        vecs = np.c_[np.cos(ang), np.sin(ang), np.zeros(6)]
    else:
        raise ValueError(f"lattice {lattice}: use one of {', '.join(LATTICES)}")
    t = math.radians(tilt_deg)
    rot = np.array([[math.cos(t), -math.sin(t), 0], [math.sin(t), math.cos(t), 0], [0, 0, 1]])
    return vecs @ rot.T


def strain(stress, E, nu, plane="stress"):
    """Small strain of the isotropic material under the 3x3 stress (Hooke's law); plane
    strain replaces sigma_zz by nu (sigma_xx + sigma_yy) so that eps_zz = 0."""
    s = np.array(stress, dtype=float)
    if plane == "strain":
        s[2, 2] = nu * (s[0, 0] + s[1, 1])
    elif plane != "stress":
        raise ValueError(f"plane {plane}: use stress or strain")
    return ((1 + nu) * s - nu * np.trace(s) * np.eye(3)) / E


def hondros(rho, arc_deg):
    """sigma_xx, sigma_yy on the loaded diameter (the y axis) of a disc loaded by a uniform
    radial pressure over arcs of half-angle arc_deg at both ends, at rho = r / R, in units of
    2 P / (pi D t) (Hondros 1959): (1, -3) at the centre as arc_deg -> 0."""
    a = math.radians(arc_deg)
    rho = np.asarray(rho, dtype=float)
    A = (1 - rho ** 2) * math.sin(2 * a) / (1 - 2 * rho ** 2 * math.cos(2 * a) + rho ** 4)
    B = np.arctan((1 + rho ** 2) / (1 - rho ** 2) * math.tan(a))
    return (A - B) / a, -(A + B) / a


def stress_state(state, angle=0.0, ratio_yy=0.0):
    """The stress per unit sigma of the named state (3x3)."""
    s = np.zeros((3, 3))
    if state == "uniaxial":
        c, n = math.cos(math.radians(angle)), math.sin(math.radians(angle))
        s[:2, :2] = np.outer([c, n], [c, n])
    elif state == "biaxial":
        s[0, 0], s[1, 1] = 1.0, ratio_yy
    elif state == "brazilian":
        s[0, 0], s[1, 1] = 1.0, -3.0
    else:
        raise ValueError(f"state {state}: use one of {', '.join(STATES)}")
    return s


def ratio_of(stress, nu, lattice="sc", tilt=0.0, plane="stress", which=False,
             ultimate="deformation"):
    """R = max over the bonds of (l / d) n . (E eps) . n for the stress per unit sigma
    (with which=True also the bond vector, in units of d, that attains it); with ultimate
    "strain" (pair_style dlsm ... ultimate strain: a bond of length l breaks at Un l / d) the
    max of n . (E eps) . n, the bond strain whatever its length."""
    eps = strain(stress, 1.0, nu, plane)
    b = bonds(lattice, tilt)
    length = np.linalg.norm(b, axis=1)
    n = b / length[:, None]
    vals = (length if ultimate == "deformation" else 1.0) * np.einsum("bi,ij,bj->b", n, eps, n)
    k = int(np.argmax(vals))
    return (float(vals[k]), b[k]) if which else float(vals[k])


def ratio(state, nu, lattice="sc", tilt=0.0, plane="stress", angle=0.0, ratio_yy=0.0, arc=0.0,
          rho_max=0.95, ultimate="deformation"):
    """(R, rho, bond) for a named state: rho is the place of the first break along the loaded
    diameter of the Brazilian disc with an arc, searched for rho <= rho_max (0 otherwise), bond
    the vector of the bond that breaks first (units of d)."""
    if state == "brazilian" and arc > 0:
        rhos = np.linspace(0.0, rho_max, 1000)
        sxx, syy = hondros(rhos, arc)
        vals = [ratio_of(np.diag([a, b, 0.0]), nu, lattice, tilt, plane, which=True,
                         ultimate=ultimate) for a, b in zip(sxx, syy)]
        k = int(np.argmax([v[0] for v in vals]))
        return vals[k][0], float(rhos[k]), vals[k][1]
    R, bond = ratio_of(stress_state(state, angle, ratio_yy), nu, lattice, tilt, plane, True,
                       ultimate)
    return R, 0.0, bond


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--E", type=float, required=True, help="Young's modulus (Pa)")
    ap.add_argument("--nu", type=float, required=True, help="Poisson's ratio")
    ap.add_argument("--d", type=float, required=True, help="particle spacing (m)")
    ap.add_argument("--state", choices=STATES, default="brazilian")
    ap.add_argument("--lattice", choices=LATTICES, default="sc")
    ap.add_argument("--tilt", type=float, default=0.0, help="lattice turned about z (degrees)")
    ap.add_argument("--plane", choices=("stress", "strain"), default="stress")
    ap.add_argument("--ultimate", choices=("deformation", "strain"), default="deformation",
                    help="pair_style dlsm's ultimate keyword (strain: Un l / d per bond)")
    ap.add_argument("--angle", type=float, default=0.0, help="uniaxial: direction (degrees)")
    ap.add_argument("--ratio", type=float, default=0.0, help="biaxial: sigma_yy / sigma_xx")
    ap.add_argument("--arc", type=float, default=0.0,
                    help="brazilian: half-angle of the loading arcs (degrees), 0 point loads")
    ap.add_argument("--rho-max", type=float, default=0.95,
                    help="brazilian with --arc: search the loaded diameter up to this r / R")
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--Un", type=float, help="ultimate normal deformation (m): print the strength")
    g.add_argument("--strength", type=float, help="strength sigma (Pa): print the Un it needs")
    args = ap.parse_args()
    if args.plane == "strain" and args.lattice != "hex":
        raise SystemExit("--plane strain is for the 2d hex lattice (sc is 3d)")
    if args.arc < 0 or args.arc >= 90:
        raise SystemExit(f"--arc {args.arc}: the half-angle must be in [0, 90) degrees")
    if not 0 <= args.rho_max < 1:
        raise SystemExit(f"--rho-max {args.rho_max}: must be in [0, 1)")
    R, rho, bond = ratio(args.state, args.nu, args.lattice, args.tilt, args.plane, args.angle,
                         args.ratio, args.arc, args.rho_max, args.ultimate)
    if R <= 0:
        raise SystemExit(f"no bond is stretched under this stress (R = {R:.4g}): the normal "
                         "springs never break")
    where = f" at rho = {rho:.3f} on the loaded diameter" if args.state == "brazilian" and \
        args.arc > 0 else ""
    print(f"R = {R:.6g}{where} ({args.lattice}, tilt {args.tilt:g}, {args.state}); "
          f"first bond to break: ({bond[0]:.3g}, {bond[1]:.3g}, {bond[2]:.3g}) d")
    if args.Un is not None:
        print(f"strength = E (Un/d) / R = {args.E * args.Un / args.d / R:.6g} Pa")
    else:
        print(f"Un = R strength d / E = {R * args.strength * args.d / args.E:.6g} m "
              f"(critical bond strain Un/d = {R * args.strength / args.E:.6g})")


if __name__ == "__main__":
    main()
