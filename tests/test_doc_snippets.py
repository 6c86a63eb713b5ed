"""Every LAMMPS snippet of the doc pages (doc/*.rst, `.. code-block:: LAMMPS`) and of the
README runs as written: a user copies them. A complete input runs alone; a fragment (commands
of one style) runs in a small model of the kind it is written for (units si and 1 mm particles,
or lj; 3D sc, or 2D hex for plane stress and strain; two atom types, groups top and ends, the
package's material file in the working directory), followed by ten steps. A block of
alternatives (several pair_style lines, one per paragraph) runs each alternative alone.
Synopsis lines (ID, group-ID, keyword value ...) are no commands and are skipped. The documented
set-up summary of the worked 3D example is the one LAMMPS prints, to its printed digits."""
import re
import shutil

import pytest

from lmp import ROOT, run

SYNOPSIS = re.compile(r"\.\.\.|group-ID|\bkeyword\b|\bshape args\b|\bI J\b|\brbond\b")


def rst_blocks():
    """(page:line, text) of each LAMMPS code block of the doc pages."""
    out = []
    for page in sorted((ROOT / "doc").glob("*.rst")):
        lines = page.read_text().splitlines()
        k = 0
        while k < len(lines):
            if lines[k].strip() == ".. code-block:: LAMMPS":
                j, body = k + 1, []
                while j < len(lines) and (lines[j].startswith("   ") or not lines[j].strip()):
                    body.append(lines[j][3:])
                    j += 1
                out.append((f"{page.name}:{k + 1}", "\n".join(body).strip()))
                k = j
            else:
                k += 1
    return out


def readme_blocks():
    """The README's input script (the indented block under 'An input script')."""
    text = (ROOT / "README.md").read_text()
    section = text.split("## An input script", 1)[1].split("\n## ", 1)[0]
    block = re.search(r"\n\n((?:    .*\n|\n)+)", section).group(1)
    return [("README.md: An input script", "\n".join(l[4:] for l in block.splitlines()).strip())]


def runs():
    """(id, script text) of each run: whole blocks, or the alternatives of a block."""
    out = []
    for where, text in rst_blocks() + readme_blocks():
        if SYNOPSIS.search(text) and len(text.splitlines()) == 1:
            continue
        chunks = [c.strip() for c in re.split(r"\n\s*\n", text) if c.strip()]
        if sum(c.startswith("pair_style") for c in chunks) > 1:
            out += [(f"{where} #{n + 1}", c) for n, c in enumerate(chunks)]
        else:
            out.append((where, text))
    return out


def context(text):
    """The model a fragment runs in, before it, and what follows it."""
    lj = re.search(r"pair_style\s+dlsm\s+(\S+)", text) and \
        float(re.search(r"pair_style\s+dlsm\s+(\S+)", text).group(1)) >= 1.0
    two_d = "plane stress" in text or "plane strain" in text
    a = 1.0 if lj else 1.0e-3
    # two atom types where the fragment names type 2 or two materials
    files = re.search(r"pair_coeff\s+\*\s+\*\s+\S+\.dlsm((?:\s+[A-Za-z_]\w*)+)", text)
    ntypes = 2 if re.search(r"pair_coeff\s+[12]\s+2\b|type/fraction 2", text) or \
        (files and len(files.group(1).split()) == 2) else 1
    head = ["units lj" if lj else "units si", "atom_modify map array",
            "boundary s s p" if two_d else "boundary s s s"]
    if two_d:
        head += ["dimension 2", f"lattice hex {a}", "region box block 0 12 0 10 -0.5 0.5"]
    else:
        head += [f"lattice sc {a}", "region box block 0 6 0 6 0 6"]
    head += [f"create_box {ntypes} box", "create_atoms 1 box"]
    if ntypes == 2:
        head += ["region upper block INF INF 3 INF INF INF units lattice", "set region upper type 2"]
    head += ["region t block INF INF 4.5 INF INF INF units lattice", "group top region t",
             "region e block INF 0.5 INF INF INF INF units lattice", "group ends region e",
             "mass * " + ("1.0" if lj else f"{1.9e3 * (a ** 3 if not two_d else 0.866 * a ** 3)}")]
    if "pair_style" not in text:
        head += [f"pair_style dlsm {1.5 * a}", "pair_coeff * * rock.dlsm" + " johnstone" * ntypes]
    tail = []
    if "nve" not in text:
        tail.append("fix nve_all all nve")
    if "timestep" not in text:
        tail.append(f"timestep {0.01 if lj else 1.0e-8}")
    tail.append("run 10")
    return "\n".join(head) + "\n", "\n" + "\n".join(tail) + "\n"


CASES = runs()


def test_the_pages_have_snippets():
    # the extraction found the blocks (an empty list would pass every test below)
    assert len(CASES) >= 20
    assert any("README" in where for where, _ in CASES)


@pytest.mark.parametrize("text", [t for _, t in CASES], ids=[w for w, _ in CASES])
def test_snippet_runs_as_written(text, tmp_path):
    shutil.copy(ROOT / "potentials" / "rock.dlsm", tmp_path / "rock.dlsm")
    # (the README's snippet names the file by its path in the repository)
    (tmp_path / "potentials").mkdir()
    shutil.copy(ROOT / "potentials" / "rock.dlsm", tmp_path / "potentials" / "rock.dlsm")
    complete = "create_box" in text
    script = text + "\n" if complete else "{}{}{}".format(context(text)[0], text, context(text)[1])
    r = run(script, workdir=tmp_path)
    assert r.rc == 0 and r.error() is None, f"{script}\n----\n{r.output[-2500:]}"


def test_documented_summary_is_what_lammps_prints(tmp_path):
    page = (ROOT / "doc" / "pair_dlsm.rst").read_text()
    where, text = next((w, t) for w, t in rst_blocks() if "region         box block 0 20 0 20 0 20" in t)
    documented = page.split("The set-up summary of this input reads", 1)[1].split("::\n\n", 1)[1]
    documented = [l.strip() for l in documented.split("\n\n", 1)[0].splitlines()]
    r = run(text + "\n", workdir=tmp_path)
    assert r.rc == 0
    printed = [l.strip() for l in r.output.splitlines()]
    for line in documented:
        # the kernels' path is the CPU's: the doc names one of the two
        pattern = re.escape(line).replace(r"kernels\ avx2\+fma", r"kernels\ (?:avx2\+fma|scalar)")
        assert any(re.fullmatch(pattern, p) for p in printed), (line, [p for p in printed if "dlsm" in p or "types" in p])
