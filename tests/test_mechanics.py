"""Mechanics of pair_style dlsm in real LAMMPS runs: invariances, conservation laws, wave speed,
breaking and contact. Each assertion states its tolerance and why it holds."""
import math

import numpy as np
import pytest

from lmp import lame, run_ok

E, NU, RHO = 2.5, 0.19, 1.0


BLOCK = """
units lj
atom_modify map array
boundary {bnd}
lattice sc 1.0
region box block 0 {nx} 0 {ny} 0 {nz}
create_box 1 box
create_atoms 1 box
mass 1 {mass}
pair_style dlsm 1.5 {pstyle}
pair_coeff * * {E} {nu} {Un}
thermo_modify norm no
"""


def block(nx=6, ny=6, nz=6, bnd="s s s", nu=NU, Un="none", pstyle="", mass=RHO):
    return BLOCK.format(nx=nx, ny=ny, nz=nz, bnd=bnd, nu=nu, E=E, Un=Un, pstyle=pstyle, mass=mass)


def test_small_rigid_rotation_gives_no_force():
    # rotation by theta: normal deformations are O(theta^2) and the symmetric strain is O(theta^2),
    # so forces relative to those of a strain theta must be O(theta) = 1e-6; assert < 1e-5
    theta = 1.0e-6
    deg = math.degrees(theta)
    r = run_ok(block() + f"""
timestep 0.01
run 0
displace_atoms all rotate 2.5 2.5 2.5 0.3 0.5 0.8 {deg} units box
variable fn atom sqrt(fx*fx+fy*fy+fz*fz)
compute fm all reduce max v_fn
thermo_style custom step c_fm
run 0
print "RESULT fmax $(c_fm:%.16e)"
""")
    kn = 3 * E / (15 * (1 - 2 * NU))
    assert r["fmax"] < 1e-5 * kn * theta * 1.0


def test_rotation_applies_to_strain_compute():
    # the per-atom (Euler-Almansi) strain of a rigid rotation vanishes for any angle: 0.5 rad
    # about an oblique axis leaves only round-off (1e-12), where a small strain would be
    # 1 - cos(0.5) = 0.12
    theta = 0.5
    r = run_ok(block() + f"""
timestep 0.01
compute eps all dlsm/strain
variable ea atom abs(c_eps[1])+abs(c_eps[2])+abs(c_eps[3])+abs(c_eps[4])+abs(c_eps[5])+abs(c_eps[6])
compute em all reduce max v_ea
run 0
displace_atoms all rotate 2.5 2.5 2.5 1 1 0.3 {math.degrees(theta)} units box
thermo_style custom step c_em
run 0
print "RESULT emax $(c_em:%.16e)"
""")
    assert r["emax"] < 1e-12


def test_net_force_and_momentum_conserved():
    # forces act in equal and opposite pairs: the net force is round-off (1e-12 of the force scale)
    # and the momentum of a free body stays at its initial zero
    r = run_ok(block(nu=0.3) + """
timestep 0.02
run 0
displace_atoms all random 0.01 0.01 0.01 4928 units box
compute fs all reduce sum fx fy fz
variable fabs atom abs(fx)+abs(fy)+abs(fz)
compute fa all reduce sum v_fabs
variable px equal mass[1]*vcm(all,x)*count(all)
variable py equal mass[1]*vcm(all,y)*count(all)
variable pz equal mass[1]*vcm(all,z)*count(all)
variable pabs atom mass*(abs(vx)+abs(vy)+abs(vz))
compute pa all reduce sum v_pabs
fix 1 all nve
thermo_style custom step c_fs[*] c_fa
run 0
print "RESULT fnet $(abs(c_fs[1])+abs(c_fs[2])+abs(c_fs[3]):%.16e)"
print "RESULT fabs $(c_fa:%.16e)"
run 2000
print "RESULT pnet $(abs(v_px)+abs(v_py)+abs(v_pz):%.16e)"
print "RESULT pabs $(c_pa:%.16e)"
""")
    assert r["fnet"] < 1e-12 * r["fabs"]
    assert r["pabs"] > 0
    assert r["pnet"] < 1e-10 * r["pabs"]


LONG_RUN = 100000


@pytest.mark.parametrize("case", ["3d-nu0.19", "3d-nu0.3", "3d-shear-off", "2d-plane-stress"])
def test_energy_drift_long_undamped(case):
    # 1e5 undamped steps at a fifth of the critical step: velocity Verlet conserves a shadow
    # energy, so the total energy fluctuates (~1e-3 relative, (omega dt)^2 / 8 for the fastest
    # modes) but must not drift. The drift is the slope of a straight-line fit of E(t) over the
    # whole run, times its length; it must stay below 1e-3 of E per 1e5 steps. Cases: positive
    # k_s (nu 0.19), negative k_s (nu 0.3, 3D), normal springs only, and a 2D hex lattice.
    # Periodic lattice (6^3 sc or 12 x 12 hex), thermal initial state.
    nu = 0.3 if case == "3d-nu0.3" else NU
    if case.startswith("2d"):
        kn = 2 * E / ((6 * 0.5 / (math.sqrt(3) / 2)) * (1 - nu))    # alpha = 3 l0^2 / area
        setup = f"""
units lj
dimension 2
atom_modify map array
boundary p p p
lattice hex 1.0
region box block 0 12 0 7 -0.5 0.5
create_box 1 box
create_atoms 1 box
mass 1 {RHO}
pair_style dlsm 1.2 plane stress
pair_coeff * * {E} {nu} none
thermo_modify norm no
"""
        nbond = 6
    else:
        kn = 3 * E / (15 * (1 - 2 * nu))
        setup = block(nx=6, ny=6, nz=6, bnd="p p p", nu=nu, pstyle="shear no" if case == "3d-shear-off" else "")
        nbond = 18
    ks = abs(3 * E * (1 - 4 * nu) / (15 * (1 + nu) * (1 - 2 * nu)))
    dt = 0.2 * math.sqrt(2 * RHO / (nbond * max(kn, ks)))    # the Gershgorin bound: below dt_crit
    r = run_ok(setup + f"""
timestep {dt:.8g}
velocity all create 1.0e-4 87287 mom yes rot no
fix 1 all nve
thermo_style custom step pe ke etotal
thermo 10000
fix p all print 50 "$(step) $(etotal:%.16e) $(ke:%.16e)" file energy.txt screen no
run {LONG_RUN}
""")
    step, etot, ke = np.loadtxt(r.workdir / "energy.txt", skiprows=1).T
    e0 = etot[0]
    assert ke[-1] > 0.1 * e0    # it did move: kinetic and elastic energy exchange
    slope = np.polyfit(step[1:], etot[1:], 1)[0]
    print(f"{case}: drift {slope * LONG_RUN / e0:.2e} per 1e5 steps, fluctuation "
          f"{np.max(np.abs(etot - e0)) / e0:.2e}")
    assert abs(slope * LONG_RUN) < 1e-3 * e0
    assert np.max(np.abs(etot - e0)) < 2e-2 * e0    # bounded fluctuation, no blow-up


def kabsch_residual(x0, x1):
    """Largest distance of x1 from the best rigid motion of x0, and that motion's angle."""
    a = x0 - x0.mean(axis=0)
    b = x1 - x1.mean(axis=0)
    u, _, vt = np.linalg.svd(a.T @ b)
    d = np.sign(np.linalg.det(vt.T @ u.T))
    rot = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    res = np.linalg.norm(b - a @ rot.T, axis=1).max()
    return res, math.degrees(math.acos(min(1.0, (np.trace(rot) - 1) / 2)))


@pytest.mark.parametrize("nu", [0.19, 0.3])
def test_large_rotation_keeps_shape(nu):
    # a free intact cube spinning about an oblique axis turns by more than 90 degrees. The
    # strain is rotation-free (Euler-Almansi), so it only feels the centrifugal load: its
    # strain and its deviation from a rigid motion stay of the order of the centrifugal strain
    # rho w^2 R^2 / E (R = half diagonal), and energy is conserved. (A small-strain measure
    # sees a strain 1 - cos(theta) here and its spurious shear forces tear the cube apart.)
    w, half = 0.005, 3.0
    R = half * math.sqrt(3)
    eps_c = RHO * w * w * R * R / E
    turns = 1.6 / w    # time for 1.6 rad
    ax = np.array([1.0, 2.0, 3.0]) / math.sqrt(14)
    r = run_ok(block(nu=nu) + f"""
timestep 0.1
compute eps all dlsm/strain
variable a1 atom abs(c_eps[1])
variable a2 atom abs(c_eps[2])
variable a3 atom abs(c_eps[3])
variable a4 atom abs(c_eps[4])
variable a5 atom abs(c_eps[5])
variable a6 atom abs(c_eps[6])
compute ec all reduce max v_a1 v_a2 v_a3 v_a4 v_a5 v_a6
variable vx atom {w}*({ax[1]}*(z-{half})-{ax[2]}*(y-{half}))
variable vy atom {w}*({ax[2]}*(x-{half})-{ax[0]}*(z-{half}))
variable vz atom {w}*({ax[0]}*(y-{half})-{ax[1]}*(x-{half}))
velocity all set v_vx v_vy v_vz
fix 1 all nve
fix pe all print 50 "$(c_ec[1]) $(c_ec[2]) $(c_ec[3]) $(c_ec[4]) $(c_ec[5]) $(c_ec[6])" file strain.txt screen no
thermo_style custom step pe ke etotal c_ec[*]
thermo 500
run 0
print "RESULT e0 $(etotal:%.16e)"
write_dump all custom x0.txt id x y z modify sort id
run {int(turns / 0.1)}
write_dump all custom x1.txt id x y z modify sort id
print "RESULT e1 $(etotal:%.16e)"
""")
    x0 = np.loadtxt(r.workdir / "x0.txt", skiprows=9)[:, 1:]
    x1 = np.loadtxt(r.workdir / "x1.txt", skiprows=9)[:, 1:]
    res, angle = kabsch_residual(x0, x1)
    print(f"nu {nu}: turned {angle:.1f} deg, deviation {res:.2e} (limit {eps_c * R:.2e}), "
          f"energy change {r['e1'] / r['e0'] - 1:.1e}")
    assert angle > 90.0
    assert res < eps_c * R, f"deviation {res} from a rigid motion"
    assert np.loadtxt(r.workdir / "strain.txt", skiprows=1).max() < 2 * eps_c
    assert abs(r["e1"] / r["e0"] - 1) < 1e-3


def test_pwave_speed():
    # a velocity step at one end of a long bar, periodic across (uniaxial strain): the front
    # reaches a plane at distance L at time L / c_p, c_p = sqrt((lambda + 2 mu) / rho); within 3 %
    # (the lattice disperses the front symmetrically about its continuum arrival)
    lam, mu = lame(E, NU)
    cp = math.sqrt((lam + 2 * mu) / RHO)
    kn = 3 * E / (15 * (1 - 2 * NU))
    dt = 0.1 * math.sqrt(2 * RHO / (18 * kn))
    L = 60
    r = run_ok(f"""
units lj
atom_modify map array
boundary p p s
lattice sc 1.0
region box block 0 5 0 5 0 {L + 30}
create_box 1 box
create_atoms 1 box
mass 1 {RHO}
pair_style dlsm 1.5
pair_coeff * * {E} {NU} none
region end block INF INF INF INF INF 0.5
region probe block INF INF INF INF {L - 0.5} {L + 0.5}
group end region end
group probe region probe
group mobile subtract all end
timestep {dt}
fix 1 mobile nve
fix 2 end move linear 0 0 0.001
compute vp probe reduce ave vz
variable vp equal c_vp
thermo_style custom step c_vp
thermo_modify norm no
fix p all print 10 "$(time:%.10g) $(c_vp:%.10e)" file probe.txt screen no
run {int(2.0 * L / cp / dt)}
""")
    data = np.loadtxt(r.workdir / "probe.txt", skiprows=1)
    t, v = data[:, 0], data[:, 1]
    k = np.argmax(v >= 0.0005)    # half the end velocity
    assert k > 0
    t_arr = np.interp(0.0005, v[k - 1:k + 1], t[k - 1:k + 1])
    c_meas = L / t_arr
    assert abs(c_meas / cp - 1) < 0.03, f"measured {c_meas}, continuum {cp}"


def test_breaking_and_contact():
    # two particles, one bond of length 1, Un = 0.05: the bond breaks on the first step its
    # normal deformation exceeds Un, stays broken, and then resists compression only
    Un = 0.05
    r = run_ok(f"""
units lj
atom_modify map array
boundary f f f
region box block -2 3 -2 2 -2 2
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single 1 0 0
mass 1 1.0
group one id 1
group two id 2
pair_style dlsm 1.5 shear no volume 1.0
pair_coeff * * {E} {NU} {Un}
compute b all pair dlsm
variable r equal x[2]-x[1]
thermo_modify norm no
timestep 0.01
fix m two move linear 0.1 0 0
fix s one setforce 0 0 0
fix p all print 1 "$(step) $(v_r:%.12f) $(c_b[1]) $(c_b[2]) $(f_s[1]:%.12e)" file out.txt screen no
thermo_style custom step v_r c_b[1] c_b[2]
run 100
unfix m
fix m two move linear -0.1 0 0
run 200
unfix m
fix m two move linear 0.1 0 0
run 100
""")
    d = np.loadtxt(r.workdir / "out.txt", skiprows=1)
    step, rr, intact, broken, f1 = d.T
    un = rr - 1.0
    kn = 3 * E / (15 * (1 - 2 * NU))    # alpha = l0^2 / 2 / V... recomputed below
    first = np.argmax(broken > 0)
    assert first > 0
    assert un[first] > Un and un[first - 1] <= Un
    assert np.all(broken[first:] == 1) and np.all(intact[first:] == 0)
    # intact bond: force on atom 1 is kn un toward atom 2; kn from alpha = 0.5 l0^2 / V
    kn = 3 * E / ((0.5 / 1.0) * (1 - 2 * NU))
    assert np.allclose(f1[:first], kn * un[:first], rtol=1e-9, atol=1e-12)
    after = slice(first, None)
    stretched = un[after] > 0
    assert np.all(f1[after][stretched] == 0.0)
    comp = un[after] < 0
    assert comp.sum() > 10
    assert np.allclose(f1[after][comp], kn * un[after][comp], rtol=1e-9)


@pytest.mark.parametrize("law,d,restart", [("energy", 0.5e-3, False), ("energy", 2.0e-3, False),
                                           ("strain", 0.5e-3, False), ("", 0.5e-3, False),
                                           ("energy", 0.5e-3, True)])
def test_size_scaled_strength_of_a_potential_file(law, d, restart):
    """A material calibrated at d0 = 1 mm (Un0 = 1 micron) used with particles of size d: the
    bond breaks on the first step its deformation exceeds Un0 sqrt(d / d0) under the energy
    scaling (the fracture energy per area kept) and Un0 d / d0 under the strain scaling (the
    paper's, the default without the word); the same after a restart file (its law and
    reference kept). Steps of 1e-9 m: a 0.14 % bracket of Un."""
    Un0, d0 = 1.0e-6, 1.0e-3
    Un = Un0 * (math.sqrt(d / d0) if law == "energy" else d / d0)
    v, dt = 0.1, 1.0e-8                        # m/s, s: 1e-9 m a step
    steps = int(1.5 * Un / (v * dt))
    setup = f"""
units si
atom_modify map array
boundary f f f
region box block {-2 * d} {3 * d} {-2 * d} {2 * d} {-2 * d} {2 * d}
create_box 1 box
create_atoms 1 single 0 0 0 units box
create_atoms 1 single {d} 0 0 units box
mass 1 {2.0e3 * d ** 3}
group one id 1
group two id 2
pair_style dlsm {1.5 * d} shear no volume {d ** 3}
pair_coeff * * rock.dlsm rock
"""
    pull = f"""
compute b all pair dlsm
variable r equal x[2]-x[1]
timestep {dt}
fix m two move linear {v} 0 0
fix s one setforce 0 0 0
fix p all print 1 "$(step) $(v_r:%.15e) $(c_b[2])" file out.txt screen no
run {steps}
"""
    files = {"rock.dlsm": f"# UNITS: si\nrock 1.0e9 0.2 2.0e3 {Un0} {d0} {law}\n"}
    if restart:
        first = run_ok(setup + f"timestep {dt}\nrun 0\nwrite_restart a.restart\n", files=files)
        r = run_ok("read_restart a.restart\n" + pull, workdir=first.workdir)
    else:
        r = run_ok(setup + pull, files=files)
    step, rr, broken = np.loadtxt(r.workdir / "out.txt", skiprows=1).T
    un = rr - d
    first = np.argmax(broken > 0)
    assert first > 0 and un[first] > Un >= un[first - 1], (un[first - 1], Un, un[first])


def test_bonds_outlive_pair_redefinition():
    # the bond store is the material's state: broken bonds stay broken when the pair style is
    # replaced and defined again; unfix DLSM_BONDS discards the bonds, the next run makes new ones
    r = run_ok(block(nx=4, ny=4, nz=8, Un=0.02) + """
compute b all pair dlsm
thermo_style custom step c_b[1] c_b[2]
timestep 0.05
run 0
region up block INF INF INF INF 4.5 INF
group up region up
displace_atoms up move 0 0 1.0 units box
fix 1 all nve
run 1
print "RESULT broken1 $(c_b[2]:%.1f)"
print "RESULT intact1 $(c_b[1]:%.1f)"
unfix 1
thermo_style one
uncompute b
pair_style zero 1.5
pair_coeff * *
run 0
pair_style dlsm 1.5
pair_coeff * * 2.5 0.19 0.02
compute b all pair dlsm
thermo_style custom step c_b[1] c_b[2]
run 0
print "RESULT broken2 $(c_b[2]:%.1f)"
unfix DLSM_BONDS
run 0
print "RESULT broken3 $(c_b[2]:%.1f)"
print "RESULT intact3 $(c_b[1]:%.1f)"
""")
    # 5 x 5 x 9 particles split between z = 4 and 5: 25 axial and 2 x 2 x (4 x 5) diagonal bonds
    assert r["broken1"] == 25 + 80
    assert r["broken2"] == r["broken1"]
    assert r["broken3"] == 0
    # new bonds from the current positions: the halves are now 2 apart, more than rbond,
    # so the bonds that crossed the gap are not made again
    assert r["intact3"] == r["intact1"]
