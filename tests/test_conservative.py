"""pair_style dlsm ... shear conservative: the shear force that is the exact gradient of the
shear energy the paper's force also tallies (through the bond direction and the strain fits of
both ends: DLSM::shear_force_at_fixed_strain, bond_strain_work, fit_gradient_matrix).

1. Gradient: every force component equals the central difference of the total energy, to the
   difference's own error (h = 1e-6 of a spacing: truncation ~h^2 f''', round-off ~1e-16 pe / h,
   both below 1e-8 relative here; bound 1e-6). The paper's force misses it by 1 to 16 %.
2. Energy: an undamped thermal lattice with shear springs conserves energy to order dt^2 (velocity
   Verlet with conservative forces): below 1e-4 of the total at 0.2 dt_crit over 10^4 steps, and
   halving dt divides the error by about four.
3. The affine limit: a uniform strain of a periodic lattice gives the continuum stress, as the
   paper's force does (same energy, same elastic constants).
4. cg minimises a plate with shear springs to its force tolerance.
5. MPI, restarts and threads: test_parallel_restart.test_options_through_ranks_restarts_and_threads;
   a continued run equals the straight one bit for bit (below).
"""
import re

import pytest

from lmp import lame, run, run_ok

CLUSTER = """
units lj
atom_modify map array
{lattice}
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm {rbond} shear {shear} {extra}
pair_coeff * * 1.0 {nu} none
thermo_style custom step pe
thermo_modify norm no format float %.16g
run 0
displace_atoms all random 0.02 0.02 {dz} 4821 units box
group one id {atom}
variable f equal fcm(one,{comp})
run 0
print "RESULT f $(v_f:%.16e)"
displace_atoms one move {plus} units box
run 0
print "RESULT ep $(pe:%.16e)"
displace_atoms one move {minus} units box
run 0
print "RESULT em $(pe:%.16e)"
"""
H = 1.0e-6
SC = "boundary s s s\nlattice sc 1.0\nregion box block 0 4 0 4 0 4"
HEX = "dimension 2\nboundary s s p\nlattice hex 1.0\nregion box block 0 5 0 4 -0.5 0.5"


def gradient_error(shear, nu, atom, comp, lattice=SC, rbond=1.5, extra=""):
    k = "xyz".index(comp)
    move = [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]
    move[0][k], move[1][k] = H, -2 * H
    r = run_ok(CLUSTER.format(lattice=lattice, rbond=rbond, shear=shear, extra=extra, nu=nu,
                              dz=0.0 if "dimension 2" in lattice else 0.02,
                              atom=atom, comp=comp, plus="%g %g %g" % tuple(move[0]),
                              minus="%g %g %g" % tuple(move[1])))
    fd = -(r["ep"] - r["em"]) / (2 * H)
    return abs(r["f"] - fd) / abs(fd)


@pytest.mark.parametrize("nu", [0.19, 0.3])
@pytest.mark.parametrize("atom,comp", [(22, "x"), (22, "y"), (1, "z"), (43, "x")])
def test_force_is_the_energy_gradient(nu, atom, comp):
    assert gradient_error("conservative", nu, atom, comp) < 1e-6


def test_gradient_in_2d_and_with_the_surface_correction():
    hexa = dict(lattice=HEX, rbond=1.2, extra="plane stress thickness 0.5")
    assert gradient_error("conservative", 0.1, 12, "x", **hexa) < 1e-6
    assert gradient_error("conservative", 0.1, 12, "y", **hexa) < 1e-6
    assert gradient_error("conservative", 0.19, 22, "y", extra="surface mirror") < 1e-6


def test_the_papers_force_is_not_the_gradient():
    """The scene tells the two apart: the paper's shear force misses the gradient by percents."""
    assert gradient_error("yes", 0.19, 22, "y") > 0.01


THERMAL = """
units lj
atom_modify map array
boundary p p p
lattice sc 1.0
region box block 0 10 0 10 0 10
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style dlsm 1.5 shear {shear}
pair_coeff * * 1.0 {nu} none
velocity all create 1.0e-4 8811 mom yes rot no
fix 1 all nve
thermo_style custom step etotal
thermo_modify norm no format float %.16g
timestep {dt}
variable e0 equal etotal
run 0
variable start equal ${{e0}}
variable dev equal abs(etotal-v_start)/v_start
thermo 10
thermo_style custom step etotal v_dev
thermo_modify norm no format float %.16g
run {steps}
print "RESULT start $(v_start:%.16e)"
"""


def critical_step(shear, nu):
    r = run_ok(THERMAL.format(shear=shear, nu=nu, dt=0.01, steps=0))
    return float(re.search(r"critical time step (\S+)", r.output).group(1))


def energy_history(shear, nu, fraction, steps):
    """Total energy every 10 steps of the thermal lattice at dt = fraction * dt_crit."""
    dt = fraction * critical_step(shear, nu)
    r = run_ok(THERMAL.format(shear=shear, nu=nu, dt=dt, steps=steps))
    # the thermo table of the run: step, etotal, relative deviation
    table = r.output[r.output.rindex("v_dev"):r.output.rindex("Loop time")]
    e = [float(line.split()[1]) for line in table.splitlines()[1:] if line.strip()]
    assert len(e) == steps // 10 + 1
    return e


@pytest.mark.parametrize("nu", [0.19, 0.3])
def test_energy_is_conserved_to_order_dt_squared(nu):
    """Velocity Verlet conserves a shadow energy H + O(dt^2): the mean of the energy over the
    second half of the run sits O(dt^2) from its start (the run starts with all of it kinetic),
    4 times closer per halving of dt (measured 4.0 to 4.1), and it does not drift: the means of
    the second half and of steps 10-20 % of the run agree to 1e-5 (measured 3e-6 at 0.2
    dt_crit). With the paper's force the offset does not scale with dt (nu 0.3: 1.35e-2,
    5.9e-3, 4.1e-3 at 0.2, 0.1, 0.05 dt_crit) and the drift is 2e-5 to 5e-5."""
    offsets = []
    for fraction, steps in ((0.2, 10000), (0.1, 20000)):
        e = energy_history("conservative", nu, fraction, steps)
        n = len(e)
        late = sum(e[n // 2:]) / len(e[n // 2:])
        early = sum(e[n // 10:n // 5]) / len(e[n // 10:n // 5])
        assert abs(late - early) < 1e-5 * e[0], (fraction, late, early)
        offsets.append(late / e[0] - 1)
    assert 3.5 < offsets[0] / offsets[1] < 4.5, offsets


# ---- the affine limit, cg, and the machinery

def test_uniform_strain_gives_the_continuum_stress():
    from test_elastic import DEFORMS_3D, E as E_PATCH, check_stress, continuum_stress, sc_script
    for nu in (0.19, 0.3):
        for mode in ("xx", "xy"):
            cmd, e = DEFORMS_3D[mode]
            r = run_ok(sc_script(nu, cmd).replace("pair_style dlsm 1.5", "pair_style dlsm 1.5 shear conservative"))
            lam, mu = lame(E_PATCH, nu)
            check_stress(r, continuum_stress(lam, mu, e), 1.0)


def test_cg_minimises_with_shear_springs():
    """The periodic four-layer plate of test_surface at nu 0.3: with the conservative force cg
    stops on its force tolerance (its line search needs the forces to be the energy's
    gradient; with the paper's force it can stop early, see in.fig3) and
    the plate has the continuum's constants to 1e-3 (measured 1.4e-4 and 2e-4: the energy
    minimum of the conservative model relaxes the surface layers slightly away from the affine
    state, which is the paper's force's exact equilibrium)."""
    from test_surface import STRAIN, plane_stress, plate_script
    relax = f"""
change_box all x scale {1 + STRAIN} remap units box
min_style cg
minimize 0 1e-12 20000 100000
print "RESULT sxx $(-pxx*vol/atoms:%.16e)"
print "RESULT syy $(-pyy*vol/atoms:%.16e)"
"""
    r = run_ok(plate_script(4, 0.3, "mirror", deform=relax).replace("shear yes", "shear conservative"))
    assert "Stopping criterion = force tolerance" in r.output
    Em, num = plane_stress(r["sxx"], r["syy"])
    assert abs(Em - 1.0) < 1e-3 and abs(num - 0.3) < 1e-3, (Em, num)


def test_bad_shear_value():
    r = run("units lj\natom_modify map array\nlattice sc 1.0\nregion b block 0 4 0 4 0 4\n"
            "create_box 1 b\npair_style dlsm 1.5 shear exact\n")
    assert "unknown shear value exact (allowed: yes, no, conservative)" in (r.error() or "")


def test_continued_run_is_bit_for_bit():
    """The damped cracking block of test_robustness (atom sorting off, so a second run's set-up
    keeps the atom order): with the conservative force, run 300; run 300 and a run resumed
    from a restart file equal run 600 to the last bit. The set-up of the continued run makes
    the same strain work and Q from the same fits (JUST_BROKEN bonds count in the fits but
    have no energy, as in the step they broke)."""
    import test_robustness as R
    damped = R.DAMPED.replace("pair_style dlsm 1.5\n", "pair_style dlsm 1.5 shear conservative\n")
    straight = run_ok(damped + R.DAMPED_FIXES + "restart 300 r\nrun 600\n" + R.DAMPED_REPORT)
    split = run_ok(damped + R.DAMPED_FIXES + "run 300\nrun 300\n" + R.DAMPED_REPORT)
    resumed = run_ok("read_restart ../r.300\n" + R.DAMPED_FIXES + "run 300\n" + R.DAMPED_REPORT,
                     workdir=straight.workdir / "resume")
    assert straight["broken"] > 100
    for other in (split, resumed):
        assert R.atom_lines(other) == R.atom_lines(straight)
        for k in ("broken", "ke", "pe", "W"):
            assert other[k] == straight[k], k
