"""Plot the load-displacement curve of in.scb: python3 plot_scb.py scb_load.txt scb_load.png"""
import sys

try:
    import matplotlib
    import numpy as np
except ImportError as missing:
    sys.exit(f"plot_scb.py needs numpy and matplotlib ({missing}): install python3-numpy and "
             "python3-matplotlib (Debian), or run it with a python3 that has them")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(src="scb_load.txt", png="scb_load.png"):
    disp, load, _ = np.loadtxt(src, comments="#", unpack=True)
    k = int(np.argmax(load))
    fig, ax = plt.subplots(figsize=(5, 3.6))
    ax.plot(disp * 1e3, load / 1e3, lw=1.2)
    ax.plot(disp[k] * 1e3, load[k] / 1e3, "o", label=f"peak {load[k] / 1e3:.3f} kN")
    ax.axhspan(0.183, 0.235, color="0.85", label="Table 3, beta = 0 (0.183-0.235 kN)")
    ax.set_xlabel("load-point displacement (mm)")
    ax.set_ylabel("load (kN)")
    ax.set_title("SCB mode I, Johnstone")
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(f"plot_scb: peak load {load[k]:.4g} N at {disp[k] * 1e3:.4g} mm -> {png}")


if __name__ == "__main__":
    main(*sys.argv[1:])
