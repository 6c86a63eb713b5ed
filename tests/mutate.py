"""Mutation testing of the package: does the test suite catch plausible bugs?

Each mutant is one small change of the source (a plausible bug). For each, the script clones
the repository's committed state into a temporary directory, applies the change, builds
(cmake/setup.sh --build-only: the package only, about a minute once LAMMPS is built), and runs
the test suite until its first failure (pytest -x). A mutant is caught when a test fails, and
survives when the whole suite passes. Not part of CI (about 2 to 8 minutes per mutant).

    /usr/bin/python3 tests/mutate.py                      # every mutant, the whole suite
    /usr/bin/python3 tests/mutate.py --list               # the mutants
    /usr/bin/python3 tests/mutate.py --only damp-half-chi shear-failure-off
    /usr/bin/python3 tests/mutate.py --tests test_sensitivity.py test_mechanics.py

Exit status 1 if any mutant survives.
"""
import argparse
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAIR, PHYS, LAW = "src/DLSM/pair_dlsm.cpp", "src/DLSM/dlsm_physics.h", "src/DLSM/dlsm_bond_law.h"
SETUP, SURFACE = "src/DLSM/pair_dlsm_setup.cpp", "src/DLSM/pair_dlsm_surface.cpp"

# name: (file, text, replacement); the text must occur exactly once in the file
MUTANTS = {
    # once missed by the suite (issue 12), now caught by tests/test_sensitivity.py
    "shear-failure-off": (LAW, "return failure == FAIL_NORMAL_SHEAR && std::sqrt(us2) > lambda * Us;",
                          "return false;"),
    "shear-criterion-not-passed": ("src/DLSM/dlsm_params.h", "mirror ? kssurf[itype] : nullptr,\n            failure};",
                                   "mirror ? kssurf[itype] : nullptr,\n            DLSM::FAIL_NORMAL};"),
    "damage-over-capacity": ("src/DLSM/compute_dlsm_damage.cpp", "damage[i] = (double) nbroken / n;",
                             "damage[i] = (double) nbroken / fix->maxpartner;"),
    "strain-engineering-shear": (
        "src/DLSM/compute_dlsm_strain.cpp",
        "strain[i][k] = (mask[i] & groupbit) ? eps[NCOL * i + k] : 0.0;",
        "strain[i][k] = (mask[i] & groupbit) ? (k < 3 ? 1.0 : 2.0) * eps[NCOL * i + k] : 0.0;"),
    "damp-half-chi": ("src/DLSM/fix_dlsm_damp.cpp", "DLSM::damping_force_of_sign(f[i][k], s[k], chi)",
                      "DLSM::damping_force_of_sign(f[i][k], s[k], 0.5 * chi)"),
    "weibull-seed-ignored": (SETUP, "DLSM::point_uniform(q[0], q[1], q[2], par.weibull_seed)",
                             "DLSM::point_uniform(q[0], q[1], q[2], 1)"),
    "absent-broken-not-counted": (PAIR, "      if (bonds->state[i][m] != FixDLSMBonds::INTACT) nnotintact++;",
                                  "      if (bonds->state[i][m] != FixDLSMBonds::INTACT && "
                                  "partners.row(i)[m] != DLSMPartnerIndex::ABSENT) nnotintact++;"),
    "crack-lattice-units-ignored": ("src/DLSM/dlsm_crack.cpp", "  if (lattice_units) {", "  if (false) {"),
    # caught before
    "shear-force-dropped": (LAW, "intact_bond_force(fn, ks, l0, v, Tu, Tnu, F);",
                            "intact_bond_force(fn, 0.0, l0, v, Tu, Tnu, F);"),
    "contact-sign-flipped": (LAW, "return un < 0.0 ? un : 0.0;", "return un < 0.0 ? -un : 0.0;"),
    "alpha-10-percent-off": (SETUP, ": sall[0] / sall[1] / par.vpart;", ": 1.1 * sall[0] / sall[1] / par.vpart;"),
    "weibull-draw-skipped": (SETUP, "  return DLSM::weibull_from_uniform(", "  return 1.0 + 0.0 * DLSM::weibull_from_uniform("),
    "shear-one-end-strain": (PAIR, "Tnu = DLSM::bond_traction(epsi, epsj, v.dx, Tu);",
                             "Tnu = DLSM::bond_traction(epsi, epsi, v.dx, Tu);"),
    "un-10-percent-low": (PAIR, "if (law.fails(un, us2, lambda)) {",
                          "if (law.fails(un, us2, 0.9 * lambda)) {"),
    # the robustness fixes of issue 12 undone, one at a time
    "timestep-never-renewed": (PAIR, "if (dtcrit_measured <= 0.0 || signature != dtcrit_signature) {",
                               "if (dtcrit_measured <= 0.0) {"),
    "damping-not-continued": ("src/DLSM/fix_dlsm_damp.cpp", "  if (!continues_last_step()) {", "  if (true) {"),
    # the surface correction of issue 13
    "mirror-partner-weight-ignored": (SURFACE, "const int hj = (j == ABSENT) ? 2 : DLSM::end_weight(has(j, code), xj, excluded(i));",
                                      "const int hj = 2;"),
    # the loaded faces (surface/exclude): the body's images not added, the in-face bonds whole
    "exclude-without-images": (SURFACE, "bits[c / 32] |= 1U << (c % 32);", "(void) bits;"),
    "exclude-in-face-full-weight": (PHYS, "return (excluded && partner_excluded ? 1 : 2)", "return (false ? 1 : 2)"),
    "mirror-shear-spring-unscaled": (SETUP, "    fc * par.ks[i][j];", "    par.ks[i][j];"),
    "thin-alpha-of-the-particles": (SETUP, "alpha = thin ? 0.5 * suml2_lattice / par.vpart :",
                                    "alpha = false ? 0.5 * suml2_lattice / par.vpart :"),
    "conservative-fit-term-dropped": (PAIR, "if (SHEAR == 2 && in_fit) DLSM::add_fit_force(",
                                      "if (false) DLSM::add_fit_force("),
    "conservative-partner-fit-ignored": (LAW, "(qi[3 * k] + qj[3 * k]) * dX[0]", "(qi[3 * k] + qi[3 * k]) * dX[0]"),
    "no-break-in-setup": (PAIR, "const int brk = break_active && !measuring_dt;",
                          "const int brk = break_active && !update->setupflag;"),
    "no-break-first-in-setup": (PAIR, "  return normal_break_active && !measuring_dt;\n}", "  return false;\n}"),
    "atom-checksum-ignored": ("src/DLSM/fix_dlsm_bonds.cpp",
                              "if (!DLSM::sealed(buf, size))", "if (false)"),
    "counts-by-share": (PAIR, "          nbreak++;\n", "          nbreak += jowned ? 2 : 1;\n"),
    # the size scaling of a potential file's Un: the energy law taken for the strain law, and
    # a restart file that loses the law
    "energy-scaling-as-strain": (PHYS, "return Un0 * (law == SCALE_ENERGY ? std::sqrt(ratio) : ratio);",
                                 "return Un0 * ratio;"),
    "restart-drops-scaling-law": ("src/DLSM/dlsm_params.cpp", "Unscaling[i][j] = v[6] == DLSM::SCALE_ENERGY ? DLSM::SCALE_ENERGY",
                                  "Unscaling[i][j] = false ? DLSM::SCALE_ENERGY"),
    # per-bond output (issue 18): a report's shear deformation of half the length, a break
    # recorded from both ends, its mode without the strength factor, the partner's group
    # ignored, a far partner's stale geometry kept
    "report-shear-half-length": ("src/DLSM/pair_dlsm_report.cpp", "n, b.l0, us);", "n, 0.5 * b.l0, us);"),
    "record-from-both-ends": (PAIR, "if (tally.events && tag[i] < tag[j])", "if (tally.events)"),
    "record-mode-without-strength": (PAIR, "un > lambda * law.Un, un,", "un > law.Un, un,"),
    "bond-local-partner-group-ignored": ("src/DLSM/compute_dlsm_bond_local.cpp",
                                         "if (b.j >= 0 && !(mask[b.j] & groupbit)) continue;", ""),
    "bond-local-far-partner-kept": ("src/DLSM/pair_dlsm_report.cpp",
                                    "if (DLSM::length2(d) > par.rbond * par.rbond) b.j = -1;", ""),
    # the load ratio (compute pair's 6th value): the shear criterion left out, one rank's own
    "load-ratio-normal-only": ("src/DLSM/dlsm_bond_law.h", "if (failure != FAIL_NORMAL_SHEAR) return rn;",
                               "return rn;"),
    "load-ratio-own-rank": (PAIR, "MPI_Allreduce(&tally.load_ratio, &lr, 1, MPI_DOUBLE, MPI_MAX, world);", ""),
}


def run_mutant(name, tests, keep):
    path, text, replacement = MUTANTS[name]
    work = Path(tempfile.mkdtemp(prefix=f"dlsm_mutant_{name}_"))
    try:
        subprocess.run(["git", "clone", "-q", str(ROOT), str(work / "repo")], check=True)
        repo = work / "repo"
        src = repo / path
        code = src.read_text()
        if code.count(text) != 1:
            return "stale", f"{path}: the text to change occurs {code.count(text)} times"
        src.write_text(code.replace(text, replacement))
        build = subprocess.run(["bash", "cmake/setup.sh", "--build-only"], cwd=repo,
                               capture_output=True, text=True)
        if build.returncode != 0:
            return "no-build", build.stdout[-500:] + build.stderr[-500:]
        unit = subprocess.run([str(repo / "build" / "test_dlsm_physics")], capture_output=True, text=True)
        if unit.returncode != 0:
            return "caught", "by the unit tests"
        # (test_mutate_list fails for every mutant, whose text is gone from the mutated source:
        # it would "catch" a mutant before the test meant to)
        p = subprocess.run(["/usr/bin/python3", "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider",
                            "--ignore=test_mutate_list.py", *tests], cwd=repo / "tests",
                           capture_output=True, text=True)
        if p.returncode == 0:
            return "SURVIVED", p.stdout.strip().splitlines()[-1]
        failed = [line for line in p.stdout.splitlines() if line.startswith("FAILED")]
        return "caught", failed[0] if failed else p.stdout.strip().splitlines()[-1]
    finally:
        if not keep:
            shutil.rmtree(work, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="+", choices=sorted(MUTANTS), help="these mutants")
    ap.add_argument("--tests", nargs="+", default=[], help="pytest arguments (default: the suite)")
    ap.add_argument("--list", action="store_true", help="list the mutants and stop")
    ap.add_argument("--keep", action="store_true", help="keep the mutants' clones")
    args = ap.parse_args()
    if args.list:
        for name, (path, _, _) in MUTANTS.items():
            print(f"{name:32s} {path}")
        return 0
    survived = 0
    for name in args.only or MUTANTS:
        t0 = time.time()
        verdict, detail = run_mutant(name, args.tests, args.keep)
        survived += verdict != "caught"
        print(f"{name:32s} {verdict:9s} {time.time() - t0:6.0f} s  {detail}", flush=True)
    print(f"{len(args.only or MUTANTS) - survived} caught, {survived} not caught")
    return 1 if survived else 0


if __name__ == "__main__":
    sys.exit(main())
