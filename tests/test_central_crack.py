"""Regression of examples/central_crack at 1 mm, 2a/W = 0.5: K_I from the spring displacements
(tools/dlsm_sif.py, the paper's 10th/15th-particle extrapolation) against Tada's handbook
factor (0.1 % accurate). The paper bounds the error of this extrapolation on a lattice by 5 %
(its Appendix); measured +3.7 % here. K_II vanishes by symmetry up to the stagger of the
triangular lattice's face rows (measured 2.4 % of K_I, bounded by 5 %)."""
import json
import math
import re
import subprocess
import sys

from lmp import ROOT, run_ok

EXAMPLE = ROOT / "examples" / "central_crack" / "in.central_crack"
E, NU, SIG, W, A2W, D = 4.1e9, 0.3333333333, 1.0e6, 0.1, 0.5, 0.001


def test_mode_one_sif_against_handbook():
    r = run_ok(EXAMPLE.read_text(), timeout=600)
    x, y = map(float, re.findall(r"^Crack tip: x = (\S+) m, y = (\S+) m", r.output, re.M)[-1])
    out = subprocess.run([sys.executable, str(ROOT / "tools" / "dlsm_sif.py"),
                          str(r.workdir / "central_crack.dump"), "--tip", str(x), str(y),
                          "--E", str(E), "--nu", str(NU), "--spacing", str(D), "--json"],
                         capture_output=True, text=True, check=True)
    res = json.loads(out.stdout)
    a = 0.5 * A2W * W
    tada = SIG * math.sqrt(math.pi * a) * (1 - 0.025 * A2W ** 2 + 0.06 * A2W ** 4) \
        * math.sqrt(1 / math.cos(math.pi * A2W / 2))
    assert abs(res["KI"] / tada - 1) < 0.05, (res["KI"], tada)
    assert abs(res["KII"]) < 0.05 * res["KI"]
