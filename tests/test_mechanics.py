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
    # the per-atom strain of a small rotation vanishes to O(theta^2)
    theta = 1.0e-5
    r = run_ok(block() + f"""
timestep 0.01
compute eps all dlsm/strain
variable ea atom abs(c_eps[1])+abs(c_eps[2])+abs(c_eps[3])+abs(c_eps[4])+abs(c_eps[5])+abs(c_eps[6])
compute em all reduce max v_ea
run 0
displace_atoms all rotate 2.5 2.5 2.5 1 1 0 {math.degrees(theta)} units box
thermo_style custom step c_em
run 0
print "RESULT emax $(c_em:%.16e)"
""")
    assert r["emax"] < 10 * theta ** 2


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


@pytest.mark.parametrize("nu", [0.19, 0.3])
def test_energy_conservation_undamped(nu):
    # velocity Verlet at a fifth of the critical step conserves a shadow energy: the total energy
    # fluctuates (here ~1e-3 relative, (omega dt)^2 / 8 for the fastest modes) but must not
    # drift. The drift is the slope of a straight-line fit of E(t) over 10,000 steps, times
    # the run length; it must stay below 1e-4 of E (periodic 8^3 lattice, thermal initial state)
    kn = 3 * E / (15 * (1 - 2 * nu))
    ks = abs(3 * E * (1 - 4 * nu) / (15 * (1 + nu) * (1 - 2 * nu)))
    dtc = math.sqrt(2 * RHO / (18 * max(kn, ks)))
    nsteps = 10000
    r = run_ok(block(nx=8, ny=8, nz=8, bnd="p p p", nu=nu) + f"""
timestep {0.2 * dtc}
velocity all create 1.0e-4 87287 mom yes rot no
fix 1 all nve
thermo_style custom step pe ke etotal
fix p all print 5 "$(step) $(etotal:%.16e) $(ke:%.16e)" file energy.txt screen no
run {nsteps}
""")
    step, etot, ke = np.loadtxt(r.workdir / "energy.txt", skiprows=1).T
    e0 = etot[0]
    assert ke[-1] > 0.1 * e0    # it did move: kinetic and elastic energy exchange
    slope = np.polyfit(step[1:], etot[1:], 1)[0]
    assert abs(slope * nsteps) < 1e-4 * e0
    assert np.max(np.abs(etot - e0)) < 2e-2 * e0    # bounded fluctuation, no blow-up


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
