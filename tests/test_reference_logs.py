"""The examples' reference logs (LAMMPS's form: log.<date>.<name>.g++.1 and .g++.2 beside
in.<name>, made by examples/make_reference_logs.sh) are of their inputs as they are: every
command the default run executes appears in the log's echo, in order, and the run ended (a log
of an older input, or of a run that stopped with an error, fails)."""
import re

import pytest

from lmp import ROOT

LOGS = sorted((ROOT / "examples").glob("*/log.*.g++.[12]"))


def commands(lines):
    """The commands of an input or of a LAMMPS log's echo: continuation lines (&) joined,
    comments and blank lines left out, white space normalised."""
    out, pending = [], ""
    for line in lines:
        if line.rstrip().endswith("&"):
            pending += line.rstrip()[:-1] + " "
            continue
        line = pending + line
        pending = ""
        words = line.split()
        if words and not words[0].startswith("#"):
            out.append(" ".join(words))
    return out


def test_the_main_example_has_its_logs():
    names = {p.name.split(".", 2)[2] for p in LOGS}
    assert {"scb.g++.1", "scb.g++.2"} <= names


@pytest.mark.parametrize("log", LOGS, ids=[f"{p.parent.name}/{p.name}" for p in LOGS])
def test_reference_log_is_of_this_input(log):
    name = re.match(r"log\.[^.]+\.(.+)\.g\+\+\.[12]$", log.name).group(1)
    lines = log.read_text().splitlines()
    echoed = commands(lines)
    at, skip_to = 0, None
    for command in commands((log.parent / f"in.{name}").read_text().splitlines()):
        # a jump the run took (a jump command, or one an if executed: LAMMPS echoes those
        # too) skips the input to its label, which LAMMPS does not echo either
        if skip_to is not None:
            if command == f"label {skip_to}":
                skip_to = None
            continue
        assert command in echoed[at:], f"{log.name} lacks: {command}"
        at = echoed.index(command, at) + 1
        if at < len(echoed) and echoed[at].startswith("jump SELF "):
            skip_to = echoed[at].split()[2]
            at += 1
        elif command.startswith("jump SELF "):
            skip_to = command.split()[2]
    assert lines[-1].startswith("Total wall time:")
