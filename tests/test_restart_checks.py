"""Restart files as a hostile user makes them: flipped bits and edited values in the package's
data stop with an error naming the file (format tags, FNV-1a checksums, range checks), and
random flips anywhere in the file never crash LAMMPS with a signal.

The package's records are found in the file by their format tags and by their checksums,
computed here independently of the source (FNV-1a 64 over the record's bytes)."""
import random
import re
import struct
import subprocess

import pytest

from lmp import run, run_ok

WRITE = """
units lj
atom_modify map array
boundary s s s
lattice sc 1.0
region box block 0 5 0 4 0 3
create_box 2 box
create_atoms 1 box
set group all type/fraction 2 0.5 4321
mass * 1.0
pair_style dlsm 1.5 weibull 6 77 surface mirror surface/exclude top
pair_coeff 1 1 2.5 0.19 0.01
pair_coeff 1 2 2.5 0.19 0.012
pair_coeff 2 2 2.5 0.19 0.014
compute b all pair dlsm
region top block INF INF 3.5 INF INF INF
group top region top
group rest subtract all top
fix 1 rest nve
fix 2 top move linear 0 0.01 0
fix 4 rest dlsm/damp 0.5
timestep 0.05
run 100
write_restart base.restart
"""

READ = """
read_restart {file}
compute b all pair dlsm
fix 1 rest nve
fix 2 top move linear 0 0.01 0
fix 4 rest dlsm/damp 0.5
timestep 0.05
run 10
print "RESULT broken $(c_b[2])"
print "RESULT pe $(pe:%.17g)"
"""

NTYPES = 2
PAIR_FORMAT = struct.pack("<i", 20261223)
PAIR_COEFFS = 7                         # doubles per set type pair: E nu Un Us Unref dref law
STORE_FORMAT = struct.pack("<d", 20261216.0)
STORE_SIZE = 6 + 4 * 256 + 1            # doubles of the bond store's global record
PAIR_SETTINGS = 72                      # bytes: rbond, shear, failure, model, thick, vuser,
                                        # vpart, weibull m, seed, surface, alpha, ultimate
                                        # (8+4+4+4+8+8+8+8+4+4+8+4)
HANG_S = 120                            # s: a read-back takes 1 to 2 s
EXCLUDE = b"top"                        # then the surface/exclude group ID: length, characters


def fnv1a(data):
    h = 14695981039346656037
    for byte in data:
        h = ((h ^ byte) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def u64(d):
    return struct.unpack("<Q", d)[0]


class Layout:
    """Where the package's records lie in a restart file's bytes."""

    def __init__(self, data):
        self.data = data
        # pair: format int, settings, per type pair a flag and its values if set, checksum
        p = data.index(PAIR_FORMAT)
        q = p + 4 + PAIR_SETTINGS
        self.exclude = q                             # the group ID's length
        assert data[q:q + 4 + len(EXCLUDE)] == struct.pack("<i", len(EXCLUDE)) + EXCLUDE
        q += 4 + len(EXCLUDE)
        self.coeffs = q
        for _ in range(NTYPES * (NTYPES + 1) // 2):
            flag = struct.unpack_from("<i", data, q)[0]
            q += 4 + (8 * PAIR_COEFFS if flag else 0)
        self.pair = (p + 4, q)                       # the checksummed bytes
        assert u64(data[q:q + 8]) == fnv1a(data[p + 4:q])
        # bond store global record
        g = data.index(STORE_FORMAT)
        self.store = (g, g + 8 * STORE_SIZE)
        assert u64(data[g + 8 * (STORE_SIZE - 1):g + 8 * STORE_SIZE]) == fnv1a(data[g:g + 8 * (STORE_SIZE - 1)])
        # fix dlsm/damp global record: after its style name and the record's size
        d = data.index(b"dlsm/damp\x00") + 10 + 4
        self.damp = (d, d + 40)
        assert u64(data[d + 32:d + 40]) == fnv1a(data[d:d + 32])
        # per-atom bond blocks: size 5 + 6 n, then n partners, ..., checksum of all before
        self.blocks = []
        for n in range(0, 19):
            head = struct.pack("<dd", 5 + 6 * n, n)
            for m in re.finditer(re.escape(head), data):
                start, end = m.start(), m.start() + 8 * (5 + 6 * n)
                if end <= len(data) and u64(data[end - 8:end]) == fnv1a(data[start:end - 8]):
                    self.blocks.append((start, end, n))
        # fix dlsm/damp per-atom blocks: 3, code, checksum
        self.damp_atoms = []
        for m in re.finditer(re.escape(struct.pack("<d", 3.0)), data):
            s = m.start()
            if s + 24 <= len(data) and u64(data[s + 16:s + 24]) == fnv1a(data[s:s + 16]):
                self.damp_atoms.append((s, s + 24))


@pytest.fixture(scope="module")
def restart(tmp_path_factory):
    r = run_ok(WRITE)
    reference = run_ok(READ.format(file="../base.restart"), workdir=r.workdir / "ref")
    data = (r.workdir / "base.restart").read_bytes()
    layout = Layout(data)
    assert len(layout.blocks) == 120 and len(layout.damp_atoms) == 120    # every atom has both
    return r.workdir, data, layout, reference


def read_back(workdir, data, name="c.restart", timeout=900):
    (workdir / name).write_bytes(bytes(data))
    return run(READ.format(file=name), workdir=workdir, timeout=timeout)


def with_checksum(data, start, end):
    """data with the 8 bytes after [start, end) set to the FNV-1a of [start, end)."""
    data[end:end + 8] = struct.pack("<Q", fnv1a(bytes(data[start:end])))
    return data


def test_restart_reads_back(restart):
    workdir, data, _, reference = restart
    r = read_back(workdir, data)
    assert r.rc == 0 and r.results == reference.results and reference["broken"] > 0


def flipped(data, pos, bit=0):
    c = bytearray(data)
    c[pos] ^= 1 << bit
    return c


def test_flipped_pair_settings(restart):
    workdir, data, L, _ = restart
    r = read_back(workdir, flipped(data, L.pair[0] + 3))    # a byte of rbond
    assert "the settings in restart file c.restart fail their checksum" in (r.error() or "")
    r = read_back(workdir, flipped(data, L.pair[0] - 4))    # the format tag
    assert "restart file c.restart holds no dlsm settings of format 20261223" in (r.error() or "")
    r = read_back(workdir, flipped(data, L.exclude + 4))    # a character of the group ID
    assert "the settings in restart file c.restart fail their checksum" in (r.error() or "")


def test_atom_type_out_of_range(restart):
    # LAMMPS's own per-atom data (tag, then type, each as an 8-byte integer) with a type beyond
    # the box's 2: LAMMPS reads it unchecked, the pair's force pass would index beyond its arrays
    workdir, data, _, _ = restart
    c = bytearray(data)
    for t in (1, 2):
        at = c.find(struct.pack("<qq", 52, t))
        if at >= 0:
            c[at + 8:at + 16] = struct.pack("<q", 5)
            break
    assert at >= 0
    r = read_back(workdir, c)
    assert "Pair style dlsm: atom 52 has type 5, not in 1..2 (a corrupted restart file?)" in (r.error() or "")


def test_edited_pair_values(restart):
    # values with a valid checksum but out of range: E < 0, and a coefficient flag of 7
    workdir, data, L, _ = restart
    c = bytearray(data)
    e_at = L.coeffs + 4                                    # E of types 1 1
    c[e_at:e_at + 8] = struct.pack("<d", -2.5)
    r = read_back(workdir, with_checksum(c, *L.pair))
    assert "restart file c.restart holds values no input could give" in (r.error() or "")
    # a scaling law of Un that is none of the two (DLSM::UnScaling: 0 strain, 1 energy)
    c = bytearray(data)
    law_at = L.coeffs + 4 + 8 * 6
    assert struct.unpack_from("<d", c, law_at)[0] == 0.0
    c[law_at:law_at + 8] = struct.pack("<d", 2.0)
    r = read_back(workdir, with_checksum(c, *L.pair))
    assert "restart file c.restart holds values no input could give" in (r.error() or "")
    # a reference size for a Un that is 0 (each bond would break at once)
    c = bytearray(data)
    c[law_at - 8:law_at] = struct.pack("<d", 1.0e-3)
    r = read_back(workdir, with_checksum(c, *L.pair))
    assert "restart file c.restart holds values no input could give" in (r.error() or "")
    # an ultimate law that is none of the two (DLSM::Ultimate: 0 deformation, 1 strain), the
    # last of the settings
    c = bytearray(data)
    ult_at = L.pair[0] + PAIR_SETTINGS - 4
    assert struct.unpack_from("<i", c, ult_at)[0] == 0
    c[ult_at:ult_at + 4] = struct.pack("<i", 2)
    r = read_back(workdir, with_checksum(c, *L.pair))
    assert "restart file c.restart holds values no input could give" in (r.error() or "")
    # a group ID longer than any the input takes (and than the file)
    c = bytearray(data)
    c[L.exclude:L.exclude + 4] = struct.pack("<i", 10 ** 9)
    r = read_back(workdir, with_checksum(c, *L.pair))
    assert "restart file c.restart holds values no input could give" in (r.error() or "")
    c = bytearray(data)
    c[L.coeffs:L.coeffs + 4] = struct.pack("<i", 7)
    r = read_back(workdir, c)
    assert "restart file c.restart is corrupted (coefficients of types 1 1)" in (r.error() or "")


def test_flipped_bond_store_global(restart):
    workdir, data, L, _ = restart
    r = read_back(workdir, flipped(data, L.store[0] + 8 * 2 + 5))     # maxpartner
    assert "the global bond data in restart file c.restart fail their checksum" in (r.error() or "")
    r = read_back(workdir, flipped(data, L.store[0] + 6))             # the format tag
    assert "the restart file c.restart holds no bond store of format 20261216" in (r.error() or "")
    # a capacity of 0 partners with a valid checksum
    c = bytearray(data)
    c[L.store[0] + 16:L.store[0] + 24] = struct.pack("<d", 0.0)
    r = read_back(workdir, with_checksum(c, L.store[0], L.store[1] - 8))
    assert "invalid global bond data in restart file c.restart" in (r.error() or "")


def test_flipped_atom_bonds(restart):
    workdir, data, L, _ = restart
    start, end, n = L.blocks[len(L.blocks) // 2]
    tag = struct.unpack_from("<q", data, start + 16)[0]
    r = read_back(workdir, flipped(data, start + 8 * 6 + 2))          # a partner ID
    assert f"bond data of atom {tag} in restart file c.restart fail their checksum" in (r.error() or "")
    # targeted edits with a valid checksum: a partner ID beyond the atoms, an unknown state,
    # a direction beyond the table
    for slot, value, pack in ((0, 10 ** 6, "<q"), (4, 7.0, "<d"), (1, 255.0, "<d")):
        c = bytearray(data)
        at = start + 8 * (1 + 3 + slot)                             # the first bond's values
        c[at:at + 8] = struct.pack(pack, value)
        r = read_back(workdir, with_checksum(c, start, end - 8))
        assert f"bond data of atom {tag} in restart file c.restart hold an impossible value" \
            in (r.error() or ""), (slot, r.error())
    # a partner count beyond the capacity (the size no longer matches)
    c = bytearray(data)
    c[start + 8:start + 16] = struct.pack("<d", 1000.0)
    r = read_back(workdir, c)
    assert f"bond data of atom {tag} in restart file c.restart have an invalid size" in (r.error() or "")


def test_flipped_damping_data(restart):
    workdir, data, L, _ = restart
    r = read_back(workdir, flipped(data, L.damp[0] + 1))
    assert "Fix dlsm/damp: corrupted global data in restart file c.restart" in (r.error() or "")
    s, _ = L.damp_atoms[0]
    r = read_back(workdir, flipped(data, s + 8))
    assert re.search(r"Fix dlsm/damp: corrupted per-atom data of atom \d+ in restart file c.restart",
                     r.error() or "")


def test_random_flips_in_package_data_are_errors(restart):
    # every flipped bit of the package's records is an error that names the file
    workdir, data, L, _ = restart
    ranges = [L.pair, L.damp, (L.store[0], L.store[0] + 8 * 6)] + \
        [b[:2] for b in L.blocks] + list(L.damp_atoms)
    rng = random.Random(2026)
    for _ in range(16):
        lo, hi = rng.choice(ranges)
        pos, bit = rng.randrange(lo, hi), rng.randrange(8)
        r = read_back(workdir, flipped(data, pos, bit))
        assert r.rc != 0 and "restart file c.restart" in (r.error() or ""), (pos, bit, r.output[-800:])


def test_random_flips_anywhere_never_crash(restart):
    # anywhere in the file (LAMMPS's own header and atoms too): an error, or a run; never a
    # signal. A flip in LAMMPS's own per-atom data (positions, velocities) can change the run
    # without a word: that data is LAMMPS's, outside the package's checksums
    # LAMMPS's own reader (4 Feb 2025, read_restart.cpp:222) steps from atom to atom by each
    # record's size, a double: a flip that makes it useless (0, or another record's middle) can
    # loop forever, before any check of the package runs. Accepted there only: a read that does
    # not end in HANG_S must have had that double flipped (the one after an atom's bond block,
    # the next atom's size); the package's doc warns of it
    workdir, data, layout, _ = restart
    sizes = [end for _, end, _ in layout.blocks if end < len(data)]
    rng = random.Random(16)
    for _ in range(24):
        pos, bit = rng.randrange(len(data)), rng.randrange(8)
        try:
            r = read_back(workdir, flipped(data, pos, bit), timeout=HANG_S)
        except subprocess.TimeoutExpired:
            assert any(s <= pos < s + 8 for s in sizes), (pos, bit)
            continue
        assert r.rc >= 0, (pos, bit, r.rc, r.output[-800:])
        if r.rc != 0:
            assert r.error() or "memory allocation failed" in r.output, (pos, bit, r.output[-800:])


def test_damping_directions_of_another_style_are_reported(restart):
    # LAMMPS gives a fix its per-atom restart data only under the same style: fix dlsm/damp/omp
    # (-sf omp) gets the global record of the file's dlsm/damp but not its atoms' directions;
    # the continued set-up says so instead of damping some other way without a word
    workdir, _, _, _ = restart
    r = run_ok("package omp 1\nsuffix omp\n" + READ.format(file="base.restart"), workdir=workdir)
    # (the 96 atoms of group rest: 120 less the 24 of the top row)
    assert "WARNING: Fix dlsm/damp: 96 atoms have no damping directions of step 100" in r.output
