"""cmake/setup.sh and cmake/lammps_source.sh where users are: as a user without root the set-up
calls neither sudo nor apt-get, names what is missing and the command that installs it, and
builds when only the tests' packages are missing; the LAMMPS source comes from whatever archive
apt reports (apt-get indextargets), not from a host name in the script, and with none that has
it the message says what to do. The machine's commands that answer these questions (id,
dpkg-query, apt-get, sudo) are replaced by stand-ins on PATH that answer as such a machine would
and record every call."""
import os
import subprocess
from pathlib import Path

from lmp import ROOT

SETUP = ROOT / "cmake" / "setup.sh"
SOURCE = ROOT / "cmake" / "lammps_source.sh"


def stand_ins(tmp, missing=(), archives=()):
    """A directory of stand-in commands: a non-root id, dpkg-query that reports `missing`
    packages as absent, apt-get whose indextargets lists `archives` (any other use, and sudo,
    recorded and refused)."""
    bin_ = tmp / "bin"
    bin_.mkdir()
    calls = tmp / "calls"
    scripts = {
        "id": 'if [ "$1" = -u ]; then echo 1000; else /usr/bin/id "$@"; fi\n',
        "dpkg-query": "pkg=${@: -1}\ncase \" %s \" in *\" $pkg \"*) exit 1 ;; esac\n"
                      "echo -n 'install ok installed'\n" % " ".join(missing),
        "apt-get": f'if [ "$1" = indextargets ]; then printf "%s" "{"".join(a + chr(10) for a in archives)}"; '
                   f'exit 0; fi\necho "apt-get $*" >> {calls}\nexit 1\n',
        "sudo": f'echo "sudo $*" >> {calls}\nexit 1\n',
    }
    for name, body in scripts.items():
        path = bin_ / name
        path.write_text("#!/bin/bash\n" + body)
        path.chmod(0o755)
    return {**os.environ, "PATH": f"{bin_}:{os.environ['PATH']}", "DLSM_CACHE": str(tmp / "cache")}, calls


def test_setup_without_root_names_what_is_missing_and_calls_no_sudo(tmp_path):
    env, calls = stand_ins(tmp_path, missing=("libeigen3-dev", "python3-pytest"))
    p = subprocess.run(["bash", str(SETUP), "--build-only"], capture_output=True, text=True, env=env)
    assert p.returncode == 1
    assert "setup.sh: missing packages: libeigen3-dev python3-pytest" in p.stderr
    assert "(as root: apt-get install libeigen3-dev python3-pytest)" in p.stderr
    assert not calls.exists(), calls.read_text()


def test_setup_without_root_builds_when_only_the_tests_packages_are_missing(tmp_path):
    # it goes on to the build: here into a directory that is no LAMMPS tree, where CMake stops
    env, calls = stand_ins(tmp_path, missing=("python3-pytest",))
    not_lammps = tmp_path / "not_lammps"
    not_lammps.mkdir()
    p = subprocess.run(["bash", str(SETUP), "--build-only", "--lammps", str(not_lammps)],
                       capture_output=True, text=True, env=env)
    assert "the build needs nothing more; the tests need: python3-pytest" in p.stderr
    assert "is not a LAMMPS source tree" in p.stdout + p.stderr
    assert not calls.exists(), calls.read_text()


def test_lammps_source_comes_from_the_archive_apt_reports(tmp_path):
    # an archive in a file:// URI whose pool holds the cached tarball of the pinned release
    # (the real one: its SHA-256 is checked); the first archive apt lists lacks it
    cache = Path(os.environ.get("DLSM_CACHE", Path.home() / ".cache" / "dlsm"))
    tarball = cache / "lammps_20250204+dfsg.1.orig.tar.xz"
    assert tarball.exists(), "cmake/setup.sh caches the pinned tarball"
    pool = tmp_path / "archive" / "pool" / "main" / "l" / "lammps"
    pool.mkdir(parents=True)
    (pool / tarball.name).symlink_to(tarball)
    empty = tmp_path / "empty_archive"
    empty.mkdir()
    env, calls = stand_ins(tmp_path, archives=(f"file://{empty}/", f"file://{tmp_path / 'archive'}/"))
    p = subprocess.run(["bash", str(SOURCE), "20250204"], capture_output=True, text=True, env=env)
    assert p.returncode == 0, p.stderr
    tree = Path(p.stdout.strip())
    assert tree == tmp_path / "cache" / "lammps-4Feb2025"
    assert (tree / "src" / "version.h").read_text().count('"4 Feb 2025"') == 1
    assert not calls.exists()


def test_lammps_source_without_an_archive_that_has_it_says_what_to_do(tmp_path):
    empty = tmp_path / "empty_archive"
    empty.mkdir()
    env, _ = stand_ins(tmp_path, archives=(f"file://{empty}/",))
    p = subprocess.run(["bash", str(SOURCE), "20260704"], capture_output=True, text=True, env=env)
    assert p.returncode == 1
    assert "none of the archives of this machine's apt sources has lammps_20260704+dfsg.orig.tar.gz" \
        f" (tried: file://{empty}/)" in p.stderr
    assert f"into {tmp_path / 'cache'} yourself" in p.stderr
    p = subprocess.run(["bash", str(SOURCE), "2019"], capture_output=True, text=True, env=env)
    assert p.returncode == 2 and "unknown release '2019' (allowed: 20250204, 20260704)" in p.stderr


def test_scripts_name_the_python_modules_they_miss():
    # a python3 without Debian's packages (here Debian's own with -S: no site-packages, so no
    # numpy, matplotlib or scipy): the tools and drivers stop before their imports with the
    # modules and the Debian packages to install, not with a traceback
    for script, modules, packages in [
            ("tools/dlsm_sif.py", "numpy", "python3-numpy"),
            ("tools/dlsm_pattern.py", "numpy, matplotlib, scipy",
             "python3-numpy python3-matplotlib python3-scipy"),
            ("examples/crack_arrest/run_all.py", "numpy, matplotlib",
             "python3-numpy python3-matplotlib")]:
        p = subprocess.run(["/usr/bin/python3", "-S", str(ROOT / script), "--help"],
                           capture_output=True, text=True)
        name = Path(script).name
        assert p.returncode == 1, (script, p.stdout, p.stderr)
        assert f"{name} needs the Python module(s) {modules}: install {packages} (Debian" \
            in p.stderr, p.stderr
        assert "Traceback" not in p.stderr
    # and with them, the same scripts start (their --help)
    for script in ("tools/dlsm_sif.py", "tools/dlsm_pattern.py"):
        p = subprocess.run(["/usr/bin/python3", str(ROOT / script), "--help"],
                           capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
