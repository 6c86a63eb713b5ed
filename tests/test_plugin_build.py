"""The plugin for a LAMMPS the user already has (cmake/plugin, LAMMPS's examples/plugins way):
built against the LAMMPS source tree alone, with no LAMMPS build of its own, it loads into a
LAMMPS of that version built with PLUGIN (lmp_plain here, which has OPENMP) and computes what
the package built into build/lmp computes: the same sources, compiler and flags make the same
instructions, and a run is deterministic, so a breaking run's forces, strains, damage and thermo
must agree bit for bit, on one thread (dlsm) and on two (dlsm/omp from the companion file).
"""
import re
import shutil
import subprocess

import numpy as np
import pytest

from lmp import LMP, LMP_PLAIN, ROOT, run, run_ok

SCENE = (ROOT / "tests" / "same_results" / "in.scene").read_text()
STEPS = 100


@pytest.fixture(scope="module")
def plugin_dir(tmp_path_factory):
    lammps = (ROOT / "build" / "lammps-source").read_text().strip()
    build = tmp_path_factory.mktemp("build-plugin")
    for cmd in (["cmake", "-S", str(ROOT / "cmake" / "plugin"), "-B", str(build),
                 f"-DLAMMPS_SOURCE_DIR={lammps}"],
                ["cmake", "--build", str(build), "-j", "2"]):
        p = subprocess.run(cmd, capture_output=True, text=True)
        assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    yield build
    shutil.rmtree(build, ignore_errors=True)


def scene(binary, head=""):
    r = run_ok(head + f"variable steps index {STEPS}\n" + SCENE, binary=binary, sanitize=False)
    thermo = [line for line in r.output.splitlines() if re.match(r"^\s+\d+\s+-?\d", line)]
    dump = np.loadtxt(r.workdir / f"dump.{STEPS}", skiprows=9)
    return r, thermo, dump


THREADS = "package omp 2\nsuffix omp\n"


@pytest.mark.parametrize("threads", [False, True], ids=["dlsm", "dlsm/omp 2 threads"])
def test_plugin_of_a_source_tree_computes_what_the_package_does(plugin_dir, threads):
    head = THREADS if threads else ""
    rb, thermo_b, dump_b = scene(LMP, head)
    rp, thermo_p, dump_p = scene(LMP_PLAIN, f"plugin load {plugin_dir / 'dlsmplugin.so'}\n" + head)
    # the run breaks bonds and the plugin's styles did the work
    broken = float(thermo_b[-1].split()[5])
    assert broken > 0
    style = "dlsm/omp" if threads else "dlsm"
    assert f"(1) pair {style}, " in rp.output
    if threads:
        assert "distinct lattice spring model pair style, OpenMP threads" in rp.output
    assert thermo_p == thermo_b
    assert np.array_equal(dump_p, dump_b)


def test_plugin_without_its_files_names_what_is_missing(tmp_path):
    # the loader alone stops at once; with the styles' file but not the threaded one, the
    # serial styles work, and the threaded ones say why they are not there instead of
    # "Unrecognized pair style"
    loader = tmp_path / "dlsmplugin.so"
    shutil.copy(ROOT / "build" / "dlsmplugin.so", loader)
    r = run(f"plugin load {loader}\n", binary=LMP_PLAIN, sanitize=False)
    assert r.rc != 0
    assert f"DLSM plugin: the file of its styles ({tmp_path / 'dlsmplugin_styles.so'}) is missing: " \
        "keep the plugin's files together" in r.error()
    shutil.copy(ROOT / "build" / "dlsmplugin_styles.so", tmp_path / "dlsmplugin_styles.so")
    r = run(f"plugin load {loader}\n" + THREADS + "variable steps index 0\n" + SCENE,
            binary=LMP_PLAIN, sanitize=False)
    assert r.rc != 0
    assert "Pair style dlsm/omp is not available: the DLSM plugin's threaded styles " \
        f"({tmp_path / 'dlsmplugin_omp.so'}) are missing" in r.error()
    fix = SCENE.replace("fix 2 mid dlsm/damp 0.1", "fix 2 mid dlsm/damp/omp 0.1")
    r = run(f"plugin load {loader}\nvariable steps index 0\n" + fix, binary=LMP_PLAIN, sanitize=False)
    assert r.rc != 0
    assert "Fix dlsm/damp/omp is not available: the DLSM plugin's threaded styles" in r.error()
    run_ok(f"plugin load {loader}\nvariable steps index 0\n" + SCENE, binary=LMP_PLAIN,
           sanitize=False)


def test_plugin_files_that_do_not_open_are_named(tmp_path):
    # files by the right names that are no libraries (a broken copy): LAMMPS logs why it could
    # not open each, and the loader names the file
    loader = tmp_path / "dlsmplugin.so"
    shutil.copy(ROOT / "build" / "dlsmplugin.so", loader)
    (tmp_path / "dlsmplugin_styles.so").write_text("not a library\n")
    r = run(f"plugin load {loader}\n", binary=LMP_PLAIN, sanitize=False)
    assert r.rc != 0
    assert f"DLSM plugin: {tmp_path / 'dlsmplugin_styles.so'} did not load (see the message above)" \
        in r.error()
    shutil.copy(ROOT / "build" / "dlsmplugin_styles.so", tmp_path / "dlsmplugin_styles.so")
    (tmp_path / "dlsmplugin_omp.so").write_text("not a library\n")
    r = run(f"plugin load {loader}\n" + THREADS + "variable steps index 0\n" + SCENE,
            binary=LMP_PLAIN, sanitize=False)
    assert r.rc != 0
    assert f"Pair style dlsm/omp is not available: {tmp_path / 'dlsmplugin_omp.so'} did not load" \
        in r.error()
    assert "Open of file" in r.output

