"""The paper's Fig. 3 / Table A2 set-up (in.fig3): K_I and U_cod-tip against crack length,
normalised by their values at 2a = 80 mm as in the paper's Fig. 4, side by side with Table A2.

    /usr/bin/python3 run_fig3.py [--d 0.001] [--load grip|traction] [--lmp ../../build/lmp]

Writes fig3_<d>_<load>.txt and fig3_<d>_<load>.png.
"""
import argparse
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from run_sweep import run_case  # noqa: E402

NU = 0.25                     # in.fig3: k_s = 0 for simple cubic
CRACKS = (0.04, 0.05, 0.06, 0.07, 0.08)   # 2a (m)

# Table A2 of the paper: 2a (mm) -> K_I ANSYS, then per particle size (1 mm, 0.5 mm) the
# DLSM K_I (MPa m^0.5) and U_cod-tip (mm)
TABLE_A2 = {
    40: (0.431, {1.0: (0.430, 5.32e-05), 0.5: (0.438, 3.49e-05)}),
    50: (0.452, {1.0: (0.448, 5.56e-05), 0.5: (0.457, 3.64e-05)}),
    60: (0.462, {1.0: (0.457, 5.68e-05), 0.5: (0.467, 3.72e-05)}),
    70: (0.467, {1.0: (0.462, 5.74e-05), 0.5: (0.471, 3.75e-05)}),
    80: (0.471, {1.0: (0.469, 5.81e-05), 0.5: (0.477, 3.79e-05)}),
}


def normalised_table(d_mm):
    """Table A2 normalised by its 80 mm row: {2a_mm: (K ANSYS, K DLSM, U_cod DLSM)}; the DLSM
    columns of the nearest particle size of the table (1 mm or 0.5 mm)."""
    size = min((1.0, 0.5), key=lambda s: abs(s - d_mm))
    k80, row80 = TABLE_A2[80]
    out = {}
    for a2, (k, rows) in TABLE_A2.items():
        kd, ud = rows[size]
        out[a2] = (k / k80, kd / row80[size][0], ud / row80[size][1])
    return out


def run_fig3(lmp, d, load, cracks=CRACKS, surface="none"):
    """[(2a, K_I, U_cod-tip)] of in.fig3 for each crack length 2a (m)."""
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for a2 in cracks:
            res = run_case(lmp, "in.fig3", {"d": d, "a2": a2, "load": load, "surface": surface},
                           NU, d, work)
            rows.append((a2, res["KI"], res["ucod_tip"]))
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--d", type=float, default=0.001)
    ap.add_argument("--load", choices=("grip", "traction"), default="grip")
    ap.add_argument("--lmp", default=str(HERE / "../../build/lmp"))
    args = ap.parse_args()
    rows = run_fig3(args.lmp, args.d, args.load)
    k80, u80 = rows[-1][1], rows[-1][2]
    ref = normalised_table(args.d * 1e3)
    tag = f"{args.d * 1e3:g}mm_{args.load}"
    lines = ["# 2a(mm)  K_I(Pa m^0.5)  U_cod-tip(m)  K_I/K_I(80)  U/U(80)  "
             "TableA2: K_ANSYS/K(80)  K_DLSM/K(80)  U_DLSM/U(80)"]
    for a2, ki, u in rows:
        t = ref[round(a2 * 1e3)]
        lines.append(f"{a2 * 1e3:.0f} {ki:.6g} {u:.6g} {ki / k80:.4f} {u / u80:.4f} "
                     f"{t[0]:.4f} {t[1]:.4f} {t[2]:.4f}")
    text = "\n".join(lines) + "\n"
    print(text, end="")
    (HERE / f"fig3_{tag}.txt").write_text(text)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    x = [r[0] * 1e3 for r in rows]
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(x, [ref[round(v)][0] for v in x], "k-", label="Table A2: K_I, ANSYS")
    ax.plot(x, [ref[round(v)][1] for v in x], "k--", label="Table A2: K_I, DLSM")
    ax.plot(x, [ref[round(v)][2] for v in x], "k:", label="Table A2: U_cod-tip, DLSM")
    ax.plot(x, [r[1] / k80 for r in rows], "o", label="K_I, this package")
    ax.plot(x, [r[2] / u80 for r in rows], "s", mfc="none", label="U_cod-tip, this package")
    ax.set_xlabel("crack length 2a (mm)")
    ax.set_ylabel("value / value at 2a = 80 mm")
    ax.set_title(f"Fig. 3 set-up, {args.d * 1e3:g} mm particles, load: {args.load}")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(HERE / f"fig3_{tag}.png", dpi=110)


if __name__ == "__main__":
    main()
