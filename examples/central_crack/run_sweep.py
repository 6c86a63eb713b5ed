"""Sweep the crack length of in.central_crack and compare K_I with Tada's handbook factor.

    /usr/bin/python3 run_sweep.py [--d 0.001] [--a2W 0.4 0.5 0.6 0.7 0.8] [--lmp ../../build/lmp]

Writes sweep_<d>.txt (2a/W, K_I tool, K_I Tada, error, K_II/K_I) and sweep_<d>.png.
"""
import argparse
import json
import math
import re
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent

E, NU, SIG, W = 4.1e9, 0.3333333333, 1.0e6, 0.1


def tada(a2w):
    """K_I of a centre crack in a strip under remote tension (Tada, Paris, Irwin 2000), 0.1 %."""
    a = 0.5 * a2w * W
    f = (1 - 0.025 * a2w ** 2 + 0.06 * a2w ** 4) * math.sqrt(1 / math.cos(math.pi * a2w / 2))
    return SIG * math.sqrt(math.pi * a) * f


def run_case(lmp, infile, variables, nu, d, work):
    """Run one LAMMPS input with -var settings, then tools/dlsm_sif.py on its dump at the tip
    the input prints; returns the tool's result (a dict: KI, KII, ucod_tip, ...)."""
    cmd = [str(lmp), "-in", str(HERE / infile), "-log", "log.lammps", "-screen", "none"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    subprocess.run(cmd, cwd=work, check=True)
    log = (Path(work) / "log.lammps").read_text()
    x, y = map(float, re.findall(r"^Crack tip: x = (\S+) m, y = (\S+) m", log, re.M)[-1])
    out = subprocess.run([sys.executable, str(HERE / "../../tools/dlsm_sif.py"),
                          str(Path(work) / "central_crack.dump"), "--tip", str(x), str(y),
                          "--E", str(E), "--nu", str(nu), "--spacing", str(d), "--json"],
                         capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def run_one(lmp, d, a2w, work):
    """in.central_crack at particle size d and 2a/W = a2w: (K_I, K_II) in Pa m^0.5."""
    res = run_case(lmp, "in.central_crack", {"d": d, "a2W": a2w}, NU, d, work)
    return res["KI"], res["KII"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--d", type=float, default=0.001)
    ap.add_argument("--a2W", type=float, nargs="+", default=[0.4, 0.5, 0.6, 0.7, 0.8])
    ap.add_argument("--lmp", default=str(HERE / "../../build/lmp"))
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for a2w in args.a2W:
            ki, kii = run_one(args.lmp, args.d, a2w, work)
            kt = tada(a2w)
            rows.append((a2w, ki, kt, ki / kt - 1, kii / ki))
            print(f"2a/W {a2w:.2f}: K_I {ki:.5g} Tada {kt:.5g} error {100 * (ki / kt - 1):+.2f} %"
                  f"  K_II/K_I {100 * kii / ki:+.2f} %", flush=True)
    tag = f"{args.d * 1e3:g}mm"
    with open(HERE / f"sweep_{tag}.txt", "w") as f:
        f.write("# 2a/W  K_I_tool(Pa m^0.5)  K_I_Tada  rel_error  K_II/K_I\n")
        for r in rows:
            f.write(" ".join(f"{v:.6g}" for v in r) + "\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot([r[0] for r in rows], [r[2] / 1e6 for r in rows], "k-", label="Tada (handbook)")
    ax.plot([r[0] for r in rows], [r[1] / 1e6 for r in rows], "o", label=f"DLSM, {tag} particles")
    ax.set_xlabel("2a / W")
    ax.set_ylabel("K_I (MPa m^0.5)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(HERE / f"sweep_{tag}.png", dpi=110)


if __name__ == "__main__":
    main()
