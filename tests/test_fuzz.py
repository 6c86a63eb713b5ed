"""Parser fuzz test: random and truncated argument lists for every command line the package
parses never crash LAMMPS. Each case must either run or stop with a LAMMPS ERROR line; a
signal, a hang, or a report of AddressSanitizer or UndefinedBehaviorSanitizer (the styles run
from build/dlsmplugin_asan.so, loaded into lmp_plain with the sanitizer runtimes preloaded)
fails the test. The cases are drawn from a fixed seed, so a failure is reproducible; the
failing script is printed.
"""
import random
from concurrent.futures import ThreadPoolExecutor

from lmp import PLUGIN_ASAN, ROOT, cleanup, run
from test_input_errors import BASE as BASE3D    # a 4^3 sc lattice of two types

SEED = 20261214
NCASES = 210    # 30 per command line; each is one short LAMMPS process

BASE2D = """
units lj
dimension 2
atom_modify map array
boundary p p p
lattice hex 1.0
region box block 0 6 0 4 -0.5 0.5
create_box 2 box
create_atoms 1 box
mass * 1.0
"""

GOOD_PAIR = "pair_style dlsm 1.5\npair_coeff * * 1.0 0.2 0.05\ntimestep 0.01\n"
POT = str(ROOT / "potentials" / "rock.dlsm")

NUMBERS = ["1.5", "0", "-1", "0.2", "0.25", "0.5", "0.49999", "-0.99", "1e-300", "1e300",
           "1e400", "nan", "inf", "-inf", "3", "2", "1", "100", "0x10", "1.5.2", "+", "-"]
WORDS = ["yes", "no", "none", "maybe", "stress", "strain", "normal", "normal/shear", "box",
         "lattice", "*", "1*2", "2*", "*1", "#", "abc", "units", "shear", "failure", "plane",
         "thickness", "volume", "weibull", "segment", "rect", "johnstone", "granite", POT]

# a valid line of each command, the number of leading words kept (the style name), and its
# keywords
COMMANDS = {
    "pair_style": ("pair_style dlsm 1.5 shear yes failure normal/shear weibull 6 1234", 2,
                   ["shear", "failure", "plane", "thickness", "volume", "weibull"]),
    "pair_coeff": ("pair_coeff * * 1.0 0.2 0.05 0.02", 1, []),
    "pair_coeff_file": (f"pair_coeff * * {POT} johnstone granite", 1, []),
    "fix": ("fix d all dlsm/damp 0.7", 4, []),
    "compute_strain": ("compute s all dlsm/strain", 4, []),
    "compute_damage": ("compute s all dlsm/damage", 4, []),
    "crack": ("dlsm_crack segment 0.5 1.5 2.5 1.5 units box", 1, ["segment", "rect", "units"]),
}


def mutate(rng, line, head, keywords):
    """A random variant of a valid command line (its first head words kept): truncated, with
    tokens dropped, replaced, duplicated or appended."""
    tokens = line.split()
    body = tokens[head:]
    for _ in range(rng.randint(1, 3)):
        op = rng.choice(["truncate", "drop", "replace", "duplicate", "append"])
        if op == "truncate":
            body = body[:rng.randint(0, len(body))]
        elif op == "drop" and body:
            del body[rng.randrange(len(body))]
        elif op == "replace" and body:
            body[rng.randrange(len(body))] = rng.choice(NUMBERS + WORDS + keywords)
        elif op == "duplicate" and body:
            k = rng.randrange(len(body))
            body.insert(k, body[k])
        else:
            body.append(rng.choice(NUMBERS + WORDS + keywords))
    return " ".join(tokens[:head] + body)


def script_for(kind, line, dim):
    base = BASE2D if dim == 2 else BASE3D
    if kind == "pair_style":
        return base + line + "\npair_coeff * * 1.0 0.2 0.05 0.02\ntimestep 0.01\nrun 0\n"
    if kind == "pair_coeff":
        return base + "pair_style dlsm 1.5 failure normal/shear\n" + line + "\ntimestep 0.01\nrun 0\n"
    if kind == "pair_coeff_file":
        return base.replace("units lj", "units si") + "pair_style dlsm 1.5\n" + line + \
            "\ntimestep 1e-9\nrun 0\n"
    if kind == "fix":
        return base + GOOD_PAIR + line + "\nfix 1 all nve\nrun 5\n"
    if kind.startswith("compute"):
        return base + GOOD_PAIR + line + "\ndump 1 all custom 1 d.txt c_s[1]\nrun 0\n"
    return base + GOOD_PAIR + "run 0\n" + line + "\nrun 0\n"


def cases():
    rng = random.Random(SEED)
    out = []
    for n in range(NCASES):
        kind = list(COMMANDS)[n % len(COMMANDS)]
        line, head, keywords = COMMANDS[kind]
        if kind == "crack" and rng.random() < 0.3:
            line = "dlsm_crack rect 1.5 1.5 1.5 1 0 0 0 1 0 units lattice"
        dim = 2 if rng.random() < 0.25 else 3
        out.append(script_for(kind, mutate(rng, line, head, keywords), dim))
    return out


def check(script):
    """None if LAMMPS ran the script or refused it with an ERROR line, else what went wrong;
    and whether it ran."""
    r = run(script, timeout=120, sanitize=True)
    ran = r.rc == 0 and r.error() is None
    ok = ran or (r.rc == 1 and r.error() is not None)
    detail = None if ok else f"rc {r.rc}\n--- script\n{script}\n--- output\n{r.output[-3000:]}"
    cleanup(r)
    return detail, ran


def test_fuzzed_command_lines_never_crash():
    assert PLUGIN_ASAN.exists(), "build/dlsmplugin_asan.so missing: run cmake/setup.sh"
    scripts = cases()
    assert len(set(scripts)) > 0.8 * NCASES    # the mutations are not degenerate
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(check, scripts))
    failures = [d for d, _ in results if d]
    assert not failures, f"{len(failures)} of {NCASES} cases crashed; first:\n{failures[0]}"
    # both outcomes occur: some mutated lines are still valid and run, most are refused
    nran = sum(ran for _, ran in results)
    assert 0 < nran < NCASES // 2, f"{nran} of {NCASES} cases ran"
