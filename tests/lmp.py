"""Run LAMMPS input scripts for the tests and read back their results.

A script reports numbers with   print "RESULT name value"   lines; run() returns them
as a dict of floats, with the whole screen output for error checks.

With DLSM_SANITIZE=1 in the environment (tests/run_sanitized.sh) every run uses lmp_plain with
the AddressSanitizer/UBSan build of the plugin instead of build/lmp, and a run whose output
holds a sanitizer report fails.
"""
import atexit
import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LMP = ROOT / "build" / "lmp"
LMP_PLAIN = ROOT / "build" / "lmp_plain"
PLUGIN = ROOT / "build" / "dlsmplugin.so"
PLUGIN_ASAN = ROOT / "build" / "dlsmplugin_asan.so"
PLUGIN_MISMATCH = ROOT / "build" / "dlsmplugin_mismatch.so"
PLUGIN_NOOMP = ROOT / "build" / "dlsmplugin_noomp.so"
PLUGIN_BIGBIG = ROOT / "build" / "dlsmplugin_bigbig.so"
SANITIZE = os.environ.get("DLSM_SANITIZE") == "1"
# the folders of the runs made without a workdir: all under one folder per test process, removed
# when the process exits (a full suite made about 1,000 of them, 240 MB, and left them in the
# temporary directory), kept with DLSM_KEEP_RUNS=1 for a look at a failed test's files
RUNS = Path(tempfile.mkdtemp(prefix="dlsm_tests_"))
if os.environ.get("DLSM_KEEP_RUNS") == "1":
    atexit.register(print, f"tests/lmp.py: the runs' folders are kept in {RUNS}")
else:
    atexit.register(shutil.rmtree, RUNS, True)
# reports of AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer
SANITIZER_REPORT = re.compile(r"ERROR: (Address|Leak)Sanitizer|runtime error:|SUMMARY: \w+Sanitizer")


def package_sanitizer_report(out):
    """The first sanitizer report in a run's output that involves the package (a frame in
    src/DLSM or the plugin), or None. Only the package is instrumented for UBSan; ASan also
    sees Open MPI, whose PMIx thread reads freed memory while MPI_Abort ends a run after an
    error on one rank: such reports without a package frame are not the package's."""
    for m in SANITIZER_REPORT.finditer(out):
        end = out.find("ABORTING", m.start())
        block = out[m.start():end if end >= 0 else m.start() + 20000]
        if "src/DLSM" in block or "dlsmplugin" in block:
            return out[max(0, m.start() - 2000):m.start() + 6000]
    return None


def sanitizer_env():
    """Environment that preloads GCC's ASan and UBSan runtimes (for the sanitized plugin)."""
    libs = []
    for name in ("libasan.so", "libubsan.so"):
        path = subprocess.run(["gcc", f"-print-file-name={name}"], capture_output=True,
                              text=True, check=True).stdout.strip()
        assert os.path.isabs(path), f"gcc has no {name}"
        libs.append(path)
    return {
        "LD_PRELOAD": " ".join(libs),
        # LAMMPS exits without freeing on errors, and Open MPI keeps its allocations to exit:
        # leaks are not what these runs look for
        "ASAN_OPTIONS": "detect_leaks=0:halt_on_error=1:abort_on_error=0",
        "UBSAN_OPTIONS": "print_stacktrace=1:halt_on_error=1",
    }


class Run:
    def __init__(self, rc, output, results, workdir):
        self.rc = rc
        self.output = output
        self.results = results
        self.workdir = workdir

    def __getitem__(self, key):
        return self.results[key]

    def error(self):
        """The first ERROR line LAMMPS printed, or None."""
        m = re.search(r"^ERROR(?: on proc \d+)?: (.*)$", self.output, re.M)
        return m.group(1) if m else None


def mpi_command(np):
    cmd = ["mpirun", "-np", str(np), "--oversubscribe"]
    if os.geteuid() == 0:
        cmd.insert(1, "--allow-run-as-root")
    return cmd


# the result lines of the examples' inputs (examples/scb, cnbd, crack_arrest)
EXAMPLE_RESULTS = ("Peak load", "Crack half-length")


def run(script, np=1, binary=LMP, workdir=None, timeout=900, files=None, sanitize=None, env=None):
    """Run script (text) on np MPI ranks; returns a Run. sanitize (default: DLSM_SANITIZE)
    runs it in lmp_plain with the sanitizer build of the plugin; env: variables set for it."""
    sanitize = SANITIZE if sanitize is None else sanitize
    extra_env = {}
    if sanitize:
        extra_env = sanitizer_env()
        if binary == LMP:
            binary = LMP_PLAIN
            script = f"plugin load {PLUGIN_ASAN}\n" + script
    workdir = Path(workdir or tempfile.mkdtemp(prefix="dlsm_test_", dir=RUNS))
    workdir.mkdir(parents=True, exist_ok=True)
    for name, text in (files or {}).items():
        (workdir / name).write_text(text)
    (workdir / "in.test").write_text(script)
    # one rank runs as an MPI singleton: same code path, without mpirun's start-up and its
    # two-second wait after an error exit
    launcher = mpi_command(np) if np > 1 else []
    cmd = launcher + [str(binary), "-in", "in.test", "-log", "log.lammps", "-nocite"]
    env = {**os.environ, "OMPI_MCA_rmaps_base_oversubscribe": "1", **extra_env, **(env or {})}
    p = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout, env=env)
    out = p.stdout + p.stderr
    if sanitize:
        report = package_sanitizer_report(out)
        assert report is None, f"sanitizer report:\n{report}"
    results = {}
    # the tests' own inputs print "RESULT name value"; the examples print what a user reads,
    # "Name: value unit ..." (e.g. "Peak load: 192.7 N at particle size 0.002 m"), under the
    # names of EXAMPLE_RESULTS (LAMMPS's own statistics have that form too)
    for m in re.finditer(r"^RESULT (\S+) (\S+)\s*$", p.stdout, re.M):
        results[m.group(1)] = float(m.group(2))
    for m in re.finditer(rf"^({'|'.join(EXAMPLE_RESULTS)}): ([-+]?\d[\d.]*(?:[eE][-+]?\d+)?)(?=[\s,]|$)",
                         p.stdout, re.M):
        results[m.group(1)] = float(m.group(2))
    return Run(p.returncode, out, results, workdir)


def run_ok(script, **kw):
    r = run(script, **kw)
    assert r.rc == 0 and r.error() is None, f"LAMMPS failed:\n{r.output[-3000:]}"
    return r


def run_example(path, np=1, tail="", **variables):
    """Run an example's input with these variables defined first (index variables: they take
    precedence over the input's own defaults) and `tail` appended after it."""
    head = "".join(f"variable {k} index {v}\n" for k, v in variables.items())
    return run_ok(head + Path(path).read_text() + tail, np=np)


def lame(E, nu, plane_stress=False):
    """Continuum Lame constants (lambda, mu) of an isotropic solid; in-plane ones for plane
    stress. Written from the textbook, independently of src/DLSM/dlsm_physics.h."""
    mu = E / (2 * (1 + nu))
    lam = E * nu / (1 - nu * nu) if plane_stress else E * nu / ((1 + nu) * (1 - 2 * nu))
    return lam, mu


def cleanup(r):
    shutil.rmtree(r.workdir, ignore_errors=True)
