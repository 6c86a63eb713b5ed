"""Energy bookkeeping of a damped quasi-static fracture run: the work done by the loading equals
elastic energy + kinetic energy + energy removed by fix dlsm/damp + energy released by broken
bonds (compute pair dlsm, 4th value), to 1 %.

The bookkeeping is exact for the normal springs; the damping energy is estimated with the
half-step velocity (midpoint rule), and the work of the loading is integrated from the load
curve sampled every step (trapezoid rule); both errors are O(dt) of a smooth quasi-static
response, far below 1 %. nu = 1/4 gives k_s = 0 in 3D (see the module docstring of
test_mechanics for why the shear springs' energy is not an exact potential).
"""
import numpy as np

from lmp import run_ok

SCRIPT = """
units lj
atom_modify map array
boundary s s s
lattice sc 1.0
region box block 0 12 0 16 0 3
create_box 1 box
create_atoms 1 box
region notch block 5.6 6.4 INF 5.5 INF INF
delete_atoms region notch
mass 1 1.0
pair_style dlsm 1.5
pair_coeff * * 2.5 0.25 0.012
compute b all pair dlsm
region bot block INF INF INF 0.5 INF INF
region top block INF INF 15.5 INF INF INF
group bot region bot
group top region top
group mobile subtract all bot top
timestep 0.05
run 0
fix load top move linear 0 0.002 0 units box
fix hold bot setforce 0 0 0
fix nve mobile nve
fix damp mobile dlsm/damp 0.6
compute ptop top reduce sum fy
compute kem mobile ke
variable disp equal 0.002*time
thermo_style custom step v_disp c_ptop c_b[2] pe c_kem f_damp c_b[4]
thermo_modify norm no
thermo 1000
fix out all print 1 "$(v_disp:%.16e) $(c_ptop:%.16e) $(pe:%.16e) $(c_kem:%.16e) $(f_damp:%.16e) $(c_b[4]:%.16e) $(c_b[2]:%.0f)" file energy.txt screen no
run 12000
"""


def test_work_equals_energy_sum():
    r = run_ok(SCRIPT)
    disp, ptop, pe, ke, edamp, erel, broken = np.loadtxt(r.workdir / "energy.txt", skiprows=1).T
    assert broken[-1] > 50                      # the specimen cracked
    assert erel[-1] > 0.05 * edamp[-1]          # and broken bonds took a visible share
    # the pin pulls up; the springs pull the top layer down (ptop < 0): work = -int ptop d(disp)
    work = -np.concatenate(([0.0], np.cumsum(0.5 * (ptop[1:] + ptop[:-1]) * np.diff(disp))))
    total = pe + ke + edamp + erel
    assert work[-1] > 0
    err = np.max(np.abs(work - total)[len(work) // 10:]) / work[-1]
    assert err < 0.01, err
