"""Calibrate the ultimate normal deformation Un of Johnstone so that the SCB mode I peak load
matches the mean of the paper's Table 3 beta = 0 rows (Lim et al. 1994a).

    /usr/bin/python3 calibrate.py [--np 2] [--d 0.002] [--ensemble 5] [--lmp ../../build/lmp]

In a brittle lattice the peak load scales linearly with Un (LEFM: K_Ic ~ sqrt(G_c) ~ Un at
fixed E and geometry), so each iteration rescales Un by target / peak; it stops when the peak
is within 1 % of the target. It prints the critical bond strain Un/d to put in
potentials/rock.dlsm (column Un, with d0 = 1 mm: Un(1 mm) = strain * 1 mm).

The peak load of one run is bimodal under round-off-sized perturbations of the lattice (see
README.md), so the calibrated quantity is the mean over an ensemble of runs whose particles
are moved randomly by up to 1e-9 d (in.scb's seed variable, seeds 1 ... K; --ensemble 1 runs
the unperturbed lattice alone).
"""
import argparse
import os
import re
import subprocess
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
TABLE3_BETA0_KN = [0.187, 0.193, 0.183, 0.235]    # F_peak of the beta = 0 rows (kN)
TARGET_N = 1e3 * sum(TABLE3_BETA0_KN) / len(TABLE3_BETA0_KN)


def material_line(path, name):
    for line in Path(path).read_text().splitlines():
        if line.split() and line.split()[0] == name:
            return line.split()
    raise SystemExit(f"{name} not in {path}")


def launcher(np_):
    """mpirun for np_ > 1 ranks (with --allow-run-as-root as root); one rank runs as an MPI
    singleton (the same code path)."""
    if np_ == 1:
        return []
    cmd = ["mpirun", "-np", str(np_), "--oversubscribe"]
    if os.geteuid() == 0:
        cmd.insert(1, "--allow-run-as-root")
    return cmd


# in.scb loads by default with the static start and adaptive loading (README, "A static
# start"); the drivers' documented results (calibration, ensembles, modes, toughness, loading
# schemes) were made at constant speed, so run_scb asks in.scb for it unless told otherwise
# (adapt yes alone is the adaptive loading without the static start, as the drivers' docs say)
CONSTANT_SPEED = {"adapt": "no", "ustatic": 0}


def run_scb(lmp, np_, variables, workdir, script=None, result="Peak load"):
    """Run in.scb (or another script) in workdir with these -var settings; returns the number
    of its last line `result: value ...` (default the peak load, N) and the log's text. in.scb
    runs at constant speed unless the variables say otherwise (CONSTANT_SPEED). A peak of a
    run that its input reports unfinished (in.scb and in.cnbd: nmax steps reached before the
    specimen failed) raises."""
    if script is None or Path(script).name == "in.scb":
        variables = {**CONSTANT_SPEED, **variables}
    script = script or HERE / "in.scb"
    cmd = launcher(np_) + [str(lmp), "-in", str(script)]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    subprocess.run(cmd + ["-log", "log.lammps", "-screen", "none"], cwd=workdir, check=True)
    text = (Path(workdir) / "log.lammps").read_text()
    # (the warning as printed, its number substituted: the log's echo of the input's if
    # command holds the same words)
    if result == "Peak load" and re.search(
            r"^in\.\w+: WARNING: the specimen has not failed after nmax = \d+ steps", text, re.M):
        raise RuntimeError(f"{script}: the run ended before the specimen failed, so its peak is "
                           "that of an unfinished test: raise -var nmax (its log: "
                           f"{Path(workdir) / 'log.lammps'})")
    return float(re.findall(rf"^{result}: (\S+)", text, re.M)[-1]), text


def peak_load(lmp, np_, d, un_strain, workdir, seed=0):
    """Run in.scb with a potential file whose Un is un_strain * 1 mm (d0 = 1 mm); seed > 0
    perturbs the lattice (in.scb)."""
    name, E, nu, rho, _, _ = material_line(HERE / "../../potentials/rock.dlsm", "johnstone")
    pot = Path(workdir) / "trial.dlsm"
    pot.write_text("# DATE: calibration UNITS: si\n"
                   f"{name} {E} {nu} {rho} {un_strain * 1e-3:.8e} 1.0e-3\n")
    return run_scb(lmp, np_, {"d": d, "potfile": pot, "seed": seed}, workdir)[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--d", type=float, default=0.002, help="particle size (m)")
    ap.add_argument("--lmp", default=str(HERE / "../../build/lmp"))
    ap.add_argument("--strain", type=float, default=None, help="initial critical bond strain")
    ap.add_argument("--ensemble", type=int, default=5,
                    help="perturbed runs per iteration (1: the unperturbed lattice only)")
    args = ap.parse_args()
    if args.ensemble < 1:
        raise SystemExit("--ensemble must be 1 or more")
    seeds = [0] if args.ensemble == 1 else list(range(1, args.ensemble + 1))
    fields = material_line(HERE / "../../potentials/rock.dlsm", "johnstone")
    strain = args.strain or float(fields[4]) / float(fields[5])
    with tempfile.TemporaryDirectory() as work:
        for it in range(8):
            peaks = [peak_load(args.lmp, args.np, args.d, strain, work, s) for s in seeds]
            p = sum(peaks) / len(peaks)
            print(f"iteration {it}: Un/d = {strain:.6e}  peaks " +
                  " ".join(f"{q:.1f}" for q in peaks) + f" N, mean {p:.1f} N, target {TARGET_N:.1f} N",
                  flush=True)
            if abs(p / TARGET_N - 1) < 0.01:
                break
            strain *= TARGET_N / p
    print(f"calibrated critical bond strain Un/d = {strain:.4e} (Un = {strain * 1e-3:.4e} m at d0 = 1 mm)")


if __name__ == "__main__":
    main()
