"""tools/dlsm_strength.py against LAMMPS: the stress at which the first bond of a lattice breaks
under a homogeneous uniaxial stress.

The lattice is periodic (bulk simple cubic in 3d, the triangular lattice in 2d plane stress), so
its E and nu are those of the input exactly and no surface enters; the box is strained affinely
(fix deform with remap, no time integration) along the path of a uniaxial stress in direction n:
eps = e ((1 + nu) n n - nu I) / E in 3d and plane stress. The stress read from the pressure
tensor, sigma = -P (divided by the thickness in 2d), must be uniaxial with sigma_n = E e, and the
first bond must break when sigma_n passes the tool's E (Un / d) / R. The tool computes R from
the lattice's bond vectors and Hooke's law alone; what the run tests is that a bond breaks where
its deformation l (n . eps . n) passes Un, for bonds of both lengths (d and sqrt(2) d in sc),
and that this is the strength a user reads from the stress.
"""
import math
import os
import re
import sys

import pytest

from lmp import cleanup, run_ok

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
import dlsm_strength  # noqa: E402

E, NU, D, UN, T = 15.0e9, 0.21, 1.0e-3, 2.54e-7, 1.0e-3
STEPS = 4000            # the ramp: total strain along n E_MAX over STEPS steps
DT = 1.0e-8            # time step (s): below the springs' critical step; no dynamics here
E_MAX = 6.0e-4          # > Un / (d R) for every case below (R >= 0.6975)

CELLS = {
    "sc": """dimension 3
boundary p p p
lattice sc {d}
region box prism 0 6 0 6 0 6 0 0 0
create_box 1 box
create_atoms 1 box
pair_style dlsm {rb}""",
    "hex": """dimension 2
boundary p p p
lattice hex {d}
region box prism 0 8 0 5 -0.5 0.5 0 0 0
create_box 1 box
create_atoms 1 box
pair_style dlsm {rb} plane stress thickness {t}""",
}


def ramp(lattice, angle, ultimate="deformation"):
    """Run the uniaxial-stress strain path along angle (degrees from x); returns the rows
    (step, sigma_n, sigma_perp, sigma_xy-part, broken bonds) and the strain per step."""
    c, s = math.cos(math.radians(angle)), math.sin(math.radians(angle))
    rate = E_MAX / STEPS                      # strain along n per step
    per_time = rate / DT
    exx, eyy = per_time * (c * c - NU * s * s), per_time * (s * s - NU * c * c)
    gxy = per_time * 2 * (1 + NU) * c * s    # engineering shear: 2 eps_xy
    ezz = -NU * per_time
    rb = 1.5 * D if lattice == "sc" else 1.2 * D
    zpart = f"z erate {ezz:.12e}" if lattice == "sc" else ""
    script = f"""units si
atom_modify map array
{CELLS[lattice].format(d=D, rb=rb, t=T)} ultimate {ultimate}
mass 1 1.0
pair_coeff * * {E} {NU} {UN}
compute b all pair dlsm
timestep {DT}
fix strain all deform 1 x erate {exx:.12e} y erate {eyy:.12e} {zpart} xy erate {gxy:.12e} remap x
thermo_style custom step pxx pyy pxy c_b[2]
thermo_modify format float %.12g
thermo 1
run {STEPS}
"""
    r = run_ok(script)
    scale = 1.0 if lattice == "sc" else 1.0 / T
    rows = []
    for m in re.finditer(r"^\s*(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$", r.output, re.M):
        step = int(m.group(1))
        pxx, pyy, pxy = (float(m.group(k)) * scale for k in (2, 3, 4))
        sxx, syy, sxy = -pxx, -pyy, -pxy
        sn = sxx * c * c + 2 * sxy * c * s + syy * s * s
        sp = sxx * s * s - 2 * sxy * c * s + syy * c * c
        rows.append((step, sn, sp, float(m.group(5))))
    cleanup(r)
    assert len(rows) == STEPS + 1, "thermo rows not found"
    return rows, rate


@pytest.mark.parametrize("lattice,angle,tilt,ultimate", [
    ("sc", 0.0, 0.0, "deformation"),     # a bond of length d along the tension: R = 1
    ("sc", 45.0, 0.0, "deformation"),    # a bond of length sqrt(2) d along it: R = sqrt(2)
    ("sc", 45.0, 0.0, "strain"),         # the same at Un sqrt(2): R = 1 (the bond's strain)
    ("hex", 0.0, 0.0, "deformation"),    # hex has a bond along x: R = 1
    ("hex", 90.0, 0.0, "deformation"),   # none along y: the bonds at 30 degrees, R = 3/4 - nu/4
])
def test_first_break_at_the_tools_strength(lattice, angle, tilt, ultimate):
    R, _, _ = dlsm_strength.ratio("uniaxial", NU, lattice, tilt, "stress", angle=angle,
                                  ultimate=ultimate)
    predicted = E * (UN / D) / R
    rows, rate = ramp(lattice, angle, ultimate)
    first = next(i for i, row in enumerate(rows) if row[3] > 0)
    step, sn, sp, _ = rows[first - 1]          # the last intact state
    # the stress is uniaxial with the input's E (exact bulk elasticity; 1e-3 covers the
    # second-order terms of a strain of 1e-4 and the rigid rotation of the xy tilt)
    assert abs(sn / (E * rate * step) - 1) < 1e-3, (sn, E * rate * step)
    assert abs(sp) < 1e-3 * abs(sn), (sp, sn)
    # the first break lies between the last intact step and the next: one step is 1 / STEPS
    # of E_MAX, 1.5e-4 relative at most of the predicted strength
    step_stress = E * rate
    assert sn <= predicted * (1 + 1e-3) and sn + step_stress >= predicted * (1 - 1e-3), \
        (lattice, angle, sn, predicted, R)


def test_tool_ratios_by_hand():
    """R for states worked out by hand (a second derivation of the tool's numbers)."""
    nu = NU
    cases = [
        # the Brazilian centre (sigma, -3 sigma): the bond along x, (1 + 3 nu)
        (("brazilian", nu, "sc", 0.0), 1 + 3 * nu),
        (("brazilian", nu, "hex", 0.0), 1 + 3 * nu),
        # sc turned 45 degrees: the face diagonal of length sqrt(2) d lies along x
        (("brazilian", nu, "sc", 45.0), math.sqrt(2) * (1 + 3 * nu)),
        # hex turned 90 degrees: the bonds at 30 degrees from x,
        # (1 + 3 nu) cos^2 30 - (3 + nu) sin^2 30
        (("brazilian", nu, "hex", 90.0), (1 + 3 * nu) * 0.75 - (3 + nu) * 0.25),
        # uniaxial tension along x in sc: the bond along x (the diagonals: sqrt(2)(1 - nu)/2)
        (("uniaxial", nu, "sc", 0.0), 1.0),
    ]
    for (state, nu_, lat, tilt), want in cases:
        got, _, _ = dlsm_strength.ratio(state, nu_, lat, tilt)
        assert abs(got - want) < 1e-12, (state, lat, tilt, got, want)
    # uniaxial compression along y in sc: eps_xx = eps_zz = nu; the x bond stretches by nu d,
    # the (1, 0, 1) face diagonal by sqrt(2) d (eps_xx + eps_zz) / 2 = sqrt(2) nu d: it breaks
    comp = dlsm_strength.ratio_of(-dlsm_strength.stress_state("uniaxial", 90.0), nu, "sc")
    assert abs(comp - math.sqrt(2) * nu) < 1e-12
    # plane strain turns sigma_zz on at the Brazilian centre: sigma_zz = nu (1 - 3) = -2 nu,
    # E eps_xx = (1 + nu) 1 - nu (1 - 3 - 2 nu) = 1 + 3 nu + 2 nu^2
    got, _, _ = dlsm_strength.ratio("brazilian", nu, "hex", 0.0, "strain")
    assert abs(got - (1 + 3 * nu + 2 * nu * nu)) < 1e-12


def test_hondros_reduces_to_point_loads():
    """A vanishing arc gives the point-load centre stresses (1, -3) (in 2P/(pi D t))."""
    sxx, syy = dlsm_strength.hondros(0.0, 1e-4)
    assert abs(sxx - 1) < 1e-6 and abs(syy + 3) < 1e-6
    # at the centre Hondros's sigma_xx is (sin 2a - a) / a (rho = 0: A = sin 2a, B = a)
    a = math.radians(15.0)
    sxx, _ = dlsm_strength.hondros(0.0, 15.0)
    assert abs(sxx - (math.sin(2 * a) - a) / a) < 1e-12
