"""The kernels' paths (src/DLSM/dlsm_kernel.h): the scalar path and the AVX2+FMA copy of both
passes, chosen at run time, give the same run to round-off. FMA rounds a*b+c once instead of
twice, so the paths differ by a few units of the last place per operation; over the first 100
steps of a run that breaks bonds the forces and strains agree to 1e-12 relative (norm-wise over
the particles: a single particle's net force is a sum of bond forces that nearly cancel, so its
own relative round-off says nothing), the energies likewise, and the same bonds break (a bond
whose deformation is within 1e-12 of its limit would break on one path only: none is, in these
scenes). Within one path every run is
deterministic, so the bit-for-bit tests of the other files hold on either path.
"""
import re

import numpy as np
import pytest

from lmp import ROOT, run, run_ok

SCENE = (ROOT / "tests" / "same_results" / "in.scene").read_text()
STEPS = 100
# the tolerance. Measured: forces 4e-14 - 3.4e-13 (2D fy), strains 3e-14 - 6e-14,
# energies and pressure 1e-16 - 9e-15; since the AVX2 strain pass sums by rows in two partial
# sums (2026-12-24) all columns 4.8e-14 - 1.6e-13 (2D), 7.0e-14 on 2 ranks, thermo 1.5e-15 -
# 6e-15; the difference grows from ~1e-14 at step 10 (the
# resting lattice's forces at step 0 are round-off themselves). Any difference of the physics
# between the paths (a term left out, another order of a non-associative sum of bond terms
# that is not round-off) is many orders larger
RTOL = 1.0e-12


def relative(a, b):
    """Norm-wise relative difference of each column (the particles' values of one quantity)."""
    n = np.linalg.norm(b, axis=0)
    return np.linalg.norm(a - b, axis=0) / np.where(n > 0, n, 1.0)


def scene(kernel, np_=1, **variables):
    head = "".join(f"variable {k} index {v}\n" for k, v in variables.items())
    r = run_ok(head + f"variable steps index {STEPS}\n" + SCENE, np=np_,
               env={"DLSM_KERNEL": kernel})
    path = re.search(r"^pair dlsm: .*, kernels ([a-z0-9+]+)$", r.output, re.M).group(1)
    dump = np.loadtxt(r.workdir / f"dump.{STEPS}", skiprows=9)
    thermo = [list(map(float, line.split())) for line in r.output.splitlines()
              if re.match(rf"^\s+{STEPS}\s", line)]
    return path, dump, np.array(thermo[-1])


CASES = {
    "shear paper": {},
    "shear conservative": {"shear": "conservative"},
    "failure normal/shear": {"failure": "ns"},
    "2D hex, surface mirror": {"dim": 2, "surface": "mirror"},
    "per-bond vectors (jittered)": {"jitter": 0.03},
}


@pytest.mark.parametrize("case", CASES)
def test_paths_agree_on_a_breaking_run(case):
    path, fast, tfast = scene("auto", **CASES[case])
    if path == "scalar":
        pytest.skip("this CPU has no AVX2 with FMA: only the scalar path runs")
    assert path == "avx2+fma"
    spath, slow, tslow = scene("scalar", **CASES[case])
    assert spath == "scalar"
    # thermo: step pe ke press c_p[1] (intact) c_p[2] (broken) c_p[3] c_p[4] (released) f_2
    assert tslow[5] > 0, "the scene breaks bonds within the steps compared"
    assert tfast[4:7].tolist() == tslow[4:7].tolist(), "the same bonds break"
    assert np.array_equal(fast[:, 0], slow[:, 0])
    assert np.max(relative(fast, slow)) < RTOL
    assert np.max(np.abs(tfast - tslow) / np.maximum(np.abs(tslow), 1e-300)) < RTOL
    # the paths differ at all (else the AVX2 copy would not be the one that ran)
    assert not np.array_equal(fast, slow)


def test_paths_agree_on_two_ranks():
    path, fast, tfast = scene("auto", np_=2)
    if path == "scalar":
        pytest.skip("this CPU has no AVX2 with FMA: only the scalar path runs")
    _, slow, tslow = scene("scalar", np_=2)
    assert tslow[5] > 0
    assert tfast[4:7].tolist() == tslow[4:7].tolist()
    assert np.max(relative(fast, slow)) < RTOL


def test_unknown_kernel_value_is_an_error():
    r = run(SCENE.replace("run ${steps}", "run 0"), env={"DLSM_KERNEL": "sse9"})
    assert r.rc != 0
    assert "unknown DLSM_KERNEL value sse9 (allowed: auto, scalar)" in r.output
