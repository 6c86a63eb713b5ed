"""Regression of the main example, examples/scb/in.scb, at its default resolution (2 mm
particles, 8780 particles, about 30 s on 2 ranks).

Facts asserted: the material of potentials/rock.dlsm was calibrated (examples/scb/calibrate.py)
so that the mode I peak load equals the mean of the paper's Table 3 beta = 0 rows, 199.5 N, to
1 %; the run must reproduce it within 10 % (the peak at 2 mm is bimodal under round-off-level
perturbations: 185 or 201 N). A mode I test breaks the specimen along its symmetry plane: the damaged particles lie
within a few particles of x = 0 and the crack runs from the notch tip most of the way to the pin.
"""
import shutil

import numpy as np
import pytest

from lmp import ROOT, run_ok

EXAMPLE = ROOT / "examples" / "scb"
TARGET_N = 1e3 * np.mean([0.187, 0.193, 0.183, 0.235])
D, R, A = 0.002, 0.0475, 0.0164


@pytest.fixture(scope="module")
def scb(tmp_path_factory):
    work = tmp_path_factory.mktemp("scb")
    for f in ("in.scb", "plot_scb.py"):
        shutil.copy(EXAMPLE / f, work / f)
    script = (EXAMPLE / "in.scb").read_text().replace("../../potentials", str(ROOT / "potentials"))
    # Debian's python3 has matplotlib for the plot
    script = script.replace("variable python   index python3", "variable python   index /usr/bin/python3")
    return run_ok(script + "\nwrite_dump all custom final.dump id x y z c_dmg modify sort id\n",
                  np=2, workdir=work, timeout=1200)


def test_peak_load_matches_table3(scb):
    # at 2 mm the peak is bimodal under round-off-level perturbations (185.4 or 200.6 N over
    # five 1e-9 d perturbations, examples/scb/README.md): 10 % around the target covers both
    # branches, and no more
    assert abs(scb["peak_load_N"] / TARGET_N - 1) < 0.10, scb["peak_load_N"]


def test_outputs_written(scb):
    disp, load, broken = np.loadtxt(scb.workdir / "scb_load.txt", unpack=True)
    assert disp[0] == 0.0 and np.all(np.diff(disp) > 0)
    assert broken[-1] > broken[0]
    assert abs(load.max() - scb["peak_load_N"]) < 1e-3 * scb["peak_load_N"]
    assert (scb.workdir / "scb_load.png").stat().st_size > 1000
    assert list(scb.workdir.glob("dump.scb.*"))


def test_mode_one_crack_path(scb):
    data = np.loadtxt(scb.workdir / "final.dump", skiprows=9)
    x, y, dmg = data[:, 1], data[:, 2], data[:, 4]
    cracked = dmg >= 0.25
    assert cracked.sum() > 20
    assert np.mean(np.abs(x[cracked]) <= 3 * D) > 0.9
    assert y[cracked].min() < A + 2 * D                 # starts at the notch tip
    assert y[cracked].max() > A + 0.6 * (R - A)         # runs most of the ligament
