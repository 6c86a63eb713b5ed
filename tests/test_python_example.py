"""examples/python: LAMMPS's Python module (build/python, the shared library of lmp_plain with
the plugin loaded) drives a DLSM run; the package's per-atom computes come back as numpy
arrays that agree with the physics and with LAMMPS's own output of the same computes."""
import os
import re
import subprocess
import sys

import numpy as np
import pytest

from lmp import ROOT

EXAMPLE = ROOT / "examples" / "python"
PYTHONPATH = ROOT / "build" / "python"


def test_bar_runs_as_the_readme_says(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(PYTHONPATH)}
    p = subprocess.run(["/usr/bin/python3", str(EXAMPLE / "bar.py"), "--png", "bar.png"],
                       cwd=tmp_path, capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
    err = float(re.search(r"from its Euler-Almansi strain (\S+)", p.stdout).group(1))
    # the affine field's strain is exact up to the positions' round-off over the bonds'
    # displacements (positions ~0.06 m to ~1e-17 m, displacements ~2e-7 m: ~5e-11 of the
    # strain 1e-4; measured 4.6e-15): 1e-9 of it
    assert err < 1e-9 * 1e-4
    assert (tmp_path / "bar.png").stat().st_size > 1000


# the in-process runs go into a Python of their own: LAMMPS's library initialises MPI in the
# process that loads it (a singleton), and an mpirun started later from that process (other
# tests do) inherits its environment and fails
PULL = """
import sys
import numpy as np
sys.path.insert(0, {example!r})
import bar
lmp = bar.open_lammps()
bar.build(lmp)
bar.pull(lmp)
ids, x = bar.atoms(lmp)
dmg = bar.damage(lmp)
lmp.command("write_dump all custom final.dump id c_dmg modify sort id format float %.17g")
lmp.close()
np.savez("pulled.npz", ids=ids, x=x, dmg=dmg)
"""


@pytest.fixture(scope="module")
def pulled(tmp_path_factory):
    work = tmp_path_factory.mktemp("python_bar")
    env = {**os.environ, "PYTHONPATH": str(PYTHONPATH)}
    p = subprocess.run(["/usr/bin/python3", "-c", PULL.format(example=str(EXAMPLE))], cwd=work,
                       capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
    sys.path[:0] = [str(EXAMPLE), str(PYTHONPATH)]
    import bar    # (for its constants: importing the module loads no LAMMPS library)
    got = np.load(work / "pulled.npz")
    return bar, got["ids"], got["x"], got["dmg"], np.loadtxt(work / "final.dump", skiprows=9)


def test_damage_array_is_lammps_own_output(pulled):
    # the numpy view of compute dlsm/damage/atom and LAMMPS's dump of it, matched by atom ID
    _, ids, _, dmg, dump = pulled
    order = np.argsort(ids)
    assert np.array_equal(ids[order], dump[:, 0].astype(int))
    assert np.array_equal(dmg[order], dump[:, 1])


def test_crack_crossed_the_bar_at_the_notch(pulled):
    bar, _, x, dmg, _ = pulled
    # (within 1.5 d of the notch's plane: the two columns of particles beside it)
    near = np.abs(x[:, 0] - bar.notch_x()) < 1.5 * bar.D
    cracked = dmg > 0.2
    assert cracked.sum() > 20
    # nearly all the damage is at the notch plane, and it spans the bar's height
    assert np.mean(near[cracked]) > 0.9
    heights = x[cracked & near, 1]
    assert heights.min() < bar.D and heights.max() > (bar.SIZE[1] - 1) * bar.D
