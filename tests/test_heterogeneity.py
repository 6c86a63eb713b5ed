"""Weibull heterogeneity of the bond strengths (pair_style dlsm keyword weibull m seed)."""
import math

import numpy as np

import pytest

from lmp import run, run_ok

M, SEED, UN, EPS, A = 5.0, 4711, 1.0e-3, 1.0e-3, 1.0

STRETCH = f"""
units lj
atom_modify map array
boundary p p p
lattice sc {A}
region box block 0 6 0 6 0 6
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5 weibull {M} {SEED}
pair_coeff * * 2.5 0.19 {UN}
compute b all pair dlsm
thermo_style custom step c_b[1] c_b[2]
thermo_modify norm no
timestep 0.05
run 0
change_box all x scale {1 + EPS} remap
fix 1 all nve
run 1
print "RESULT broken $(c_b[2]:%.1f)"
"""


def weibull_cdf(x):
    return 1.0 - math.exp(-x ** M)


@pytest.mark.parametrize("np_", [1, 4])
def test_uniform_stretch_breaks_the_weibull_fraction(np_):
    # A homogeneous stretch eps along x of a periodic 6^3 lattice stays affine for the first step;
    # a bond breaks when u_n > lambda Un, so the expected number of broken bonds is
    # N_axial F(u_axial / Un) + N_diagonal F(u_diagonal / Un) with F the Weibull CDF (the bonds
    # without an x component are not stretched). Assert the count within 4 binomial standard
    # deviations, and the same count on 1 and 4 ranks (the strengths depend on atom IDs only).
    u_ax = A * EPS
    u_d = math.hypot(A * (1 + EPS), A) - math.sqrt(2) * A
    n = 6 ** 3
    counts = [(n, weibull_cdf(u_ax / UN)), (4 * n, weibull_cdf(u_d / UN))]
    mean = sum(k * p for k, p in counts)
    sd = math.sqrt(sum(k * p * (1 - p) for k, p in counts))
    r = run_ok(STRETCH, np=np_)
    assert abs(r["broken"] - mean) < 4 * sd, (r["broken"], mean, sd)
    if np_ == 4:
        assert r["broken"] == run_ok(STRETCH)["broken"]


def test_weibull_strengths_survive_a_restart():
    # the strength factors are stored with the bonds: bonds made on 2 ranks, written to a
    # restart file and read on 1 rank break exactly as in the run that made them
    head, tail = STRETCH.split("change_box")
    first = run_ok(head + "write_restart w.restart\n", np=2)
    r = run_ok("read_restart w.restart\ncompute b all pair dlsm\nthermo_style custom step c_b[1] c_b[2]\n"
               "timestep 0.05\nrun 0\nchange_box" + tail, workdir=first.workdir)
    assert r["broken"] > 0 and r["broken"] == run_ok(STRETCH)["broken"]


def test_homogeneous_stretch_without_weibull():
    # without heterogeneity every x-axial bond (u = Un exactly at eps = Un / a, here just above)
    # breaks and no diagonal one does
    r = run_ok(STRETCH.replace(f" weibull {M} {SEED}", "").replace(f"scale {1 + EPS}", f"scale {1 + 1.01 * EPS}"))
    assert r["broken"] == 6 ** 3


@pytest.mark.parametrize("args,message", [
    ("weibull 0 5", "weibull shape m must be > 0"),
    ("weibull 5 0", "weibull seed must be > 0"),
    ("weibull 5", "missing argument"),
])
def test_weibull_errors(args, message):
    r = run(STRETCH.replace(f"weibull {M} {SEED}", args))
    assert r.rc != 0 and message in (r.error() or ""), r.output[-800:]


def test_two_phase_strength_by_types():
    # two phases with the same elastic constants: 30 % of the particles (set type/fraction)
    # are weak (Un_w), the others strong; bonds between phases take the weak value (the
    # documented rule: pair_coeff 1 2 gets the weaker strength). A uniform stretch between the
    # two strengths breaks exactly the stretched bonds (x-axial, u = eps a, and the four
    # diagonals with an x component, u = eps a / sqrt(2)) that touch a weak particle.
    script = STRETCH.replace("create_box 1 box", "create_box 2 box").replace(
        f" weibull {M} {SEED}", "").replace(
        f"pair_coeff * * 2.5 0.19 {UN}",
        f"set type 1 type/fraction 2 0.3 8123\nmass 2 1.0\n"
        f"pair_coeff 1 1 2.5 0.19 {3 * UN}\npair_coeff 2 2 2.5 0.19 {0.5 * UN}\n"
        f"pair_coeff 1 2 2.5 0.19 {0.5 * UN}").replace(
        "run 1\n", "run 1\nwrite_dump all custom types.dump id type x y z modify sort id\n")
    r = run_ok(script)
    d = np.loadtxt(r.workdir / "types.dump", skiprows=9)
    typ, pos = d[:, 1].astype(int), d[:, 2:5]
    # partners with an x component on the periodic 6^3 lattice: x + 1 and y or z +-1 or 0
    key = {tuple(np.round(p).astype(int) % 6): t for p, t in zip(pos, typ)}
    steps = [(1, 0, 0), (1, 1, 0), (1, -1, 0), (1, 0, 1), (1, 0, -1)]
    weak_bonds = sum(1 for (x, y, z), t in key.items() for dx, dy, dz in steps
                     if t == 2 or key[((x + dx) % 6, (y + dy) % 6, (z + dz) % 6)] == 2)
    assert 0 < weak_bonds < 5 * 6 ** 3
    assert r["broken"] == weak_bonds
