"""SCB in mode I, mixed mode and mode II: every specimen of the paper's Table 3 (Lim et al.
1994a,b: Johnstone, s/R = 0.5, notch angle beta 0, 30 and 54 degrees from the load line), each
with its own a, D and t, the one Un calibrated in mode I (nothing re-fitted per angle).

    /usr/bin/python3 run_modes.py [--np 2] [--d 0.002] [--ensemble 2] [--material johnstone]
                                  [--potfile ../../potentials/rock.dlsm] [--nu 0.25]

For each specimen the mean peak load of an ensemble of runs whose particles are moved randomly
by up to 1e-9 d (in.scb's seed; the 2 mm peak is bimodal under such perturbations, README.md);
then per angle the mean and range of the specimens' means beside the experiments', and the
ratios P30/P0 and P54/P0 of the angle means. --nu must be the material's Poisson's ratio (it sets
the time step through the P-wave speed, as in in.scb).
"""
import argparse
import statistics
import tempfile

from calibrate import HERE, run_scb

# Table 3 of the paper: beta (degrees), a (mm), D (mm), t (mm), F_peak (kN)
TABLE3 = [(0, 16.4, 95.0, 19.8, 0.187), (0, 16.4, 95.9, 20.3, 0.193), (0, 16.7, 95.1, 19.7, 0.183),
          (0, 16.9, 95.9, 20.4, 0.235), (30, 16.3, 95.9, 20.6, 0.268), (30, 17.7, 95.8, 20.0, 0.236),
          (30, 16.5, 95.9, 19.8, 0.211), (30, 16.7, 95.9, 19.9, 0.212), (54, 16.6, 95.8, 18.5, 0.346),
          (54, 16.9, 96.0, 19.3, 0.384)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--d", type=float, default=0.002, help="particle size (m)")
    ap.add_argument("--ensemble", type=int, default=2, help="perturbed runs per specimen")
    ap.add_argument("--material", default="johnstone")
    ap.add_argument("--potfile", default=str(HERE / "../../potentials/rock.dlsm"))
    ap.add_argument("--nu", type=float, default=0.25, help="the material's Poisson's ratio")
    ap.add_argument("--lmp", default=str(HERE / "../../build/lmp"))
    args = ap.parse_args()
    if args.ensemble < 1:
        raise SystemExit("--ensemble must be 1 or more")
    seeds = list(range(1, args.ensemble + 1))
    print(f"# SCB, Table 3 specimens: d {args.d} m, {args.material} ({args.potfile}), "
          f"{args.ensemble} perturbed runs each; loads in N")
    print("# beta a(mm) D(mm) t(mm) experiment simulation(mean) runs")
    means = {}
    for beta, a, D, t, f_kn in TABLE3:
        peaks = []
        for seed in seeds:
            with tempfile.TemporaryDirectory() as work:
                peaks.append(run_scb(args.lmp, args.np,
                                     {"d": args.d, "beta": beta, "a": a * 1e-3, "D": D * 1e-3,
                                      "t": t * 1e-3, "seed": seed, "potfile": args.potfile,
                                      "material": args.material, "nu": args.nu}, work)[0])
        means.setdefault(beta, []).append((1e3 * f_kn, statistics.mean(peaks)))
        print(f"{beta:2d} {a:5.1f} {D:5.1f} {t:5.1f} {1e3 * f_kn:6.1f} {statistics.mean(peaks):7.1f} "
              + " ".join(f"{p:.1f}" for p in peaks), flush=True)
    print("# beta experiment: mean [min, max]  simulation: mean [min, max]")
    angle = {}
    for beta, rows in means.items():
        exp, sim = [r[0] for r in rows], [r[1] for r in rows]
        angle[beta] = (statistics.mean(exp), statistics.mean(sim))
        print(f"# {beta:2d}  {angle[beta][0]:6.1f} [{min(exp):.1f}, {max(exp):.1f}]  "
              f"{angle[beta][1]:6.1f} [{min(sim):.1f}, {max(sim):.1f}]")
    for beta in (30, 54):
        print(f"# P{beta}/P0: experiment {angle[beta][0] / angle[0][0]:.3f}, "
              f"simulation {angle[beta][1] / angle[0][1]:.3f}")


if __name__ == "__main__":
    main()
