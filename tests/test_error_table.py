"""doc/Errors_dlsm.rst lists exactly the errors and warnings of the package's source, and each one
that an input can reach is provoked by a test (the test expects its text)."""
import ast
import re

from lmp import ROOT

DOC = ROOT / "doc" / "Errors_dlsm.rst"


def source_messages():
    """The message literal of every error->all/one/warning call in src/DLSM and cmake/plugin (adjacent string
    literals joined)."""
    # (the plugin's loader reports through LAMMPS's library interface: plugin_error(lmp, ...))
    call = re.compile(r'(?:error->(?:all|one|warning)\(\s*(?:FLERR|file,\s*line)|plugin_error\(\s*lmp),'
                      r'\s*((?:"(?:[^"\\]|\\.)*"\s*)+)')
    out = set()
    for path in sorted([*(ROOT / "src" / "DLSM").glob("*.cpp"), *(ROOT / "cmake" / "plugin").glob("*.cpp")]):
        for m in call.finditer(path.read_text()):
            out.add("".join(re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(1))))
    return out


def doc_rows():
    """(section, message, cause) of each table row of doc/Errors_dlsm.rst."""
    rows, section, lines = [], None, DOC.read_text().splitlines()
    for k, line in enumerate(lines):
        if k + 1 < len(lines) and set(lines[k + 1]) == {"-"} and line:
            section = line
        m = re.match(r"^   \* - ``(.*)``$", line)
        if m:
            rows.append((section, m.group(1), lines[k + 1]))
    return rows


def string_literals():
    """Every string literal in the test files."""
    out = set()
    for path in (ROOT / "tests").glob("test_*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Constant) and isinstance(node.value, str):
                out.add(node.value)
    return out


# the style names that begin many messages say nothing about which message a test expects
STYLE_PREFIX = re.compile(r"^(Pair style dlsm:? |Pair coeff dlsm: )")


def window_pattern(parts, k, l):
    """Regex of the texts that run from inside fixed part k to inside fixed part l (k < l) of
    a message, any text standing for the placeholders between."""
    def alternatives(texts):
        return "(?:" + "|".join(re.escape(t) for t in sorted(set(texts), key=len, reverse=True)) + ")"
    suffixes = alternatives(parts[k][i:] for i in range(len(parts[k]) + 1))
    prefixes = alternatives(parts[l][:i] for i in range(len(parts[l]) + 1))
    middle = "".join(".*?" + re.escape(p) for p in parts[k + 1:l])
    return re.compile(suffixes + middle + ".*?" + prefixes)


def is_tested(message, literals):
    """A test expects this message: some string literal of a test, of at least 12 characters
    besides the style name, is a piece of the message with its placeholders filled in, or
    holds all of it."""
    parts = re.split(r"\{[^}]*\}", STYLE_PREFIX.sub("", message))
    whole = re.compile(".+?".join(re.escape(p) for p in parts))
    windows = [window_pattern(parts, k, l) for k in range(len(parts)) for l in range(k + 1, len(parts))]
    for lit in literals:
        lit = STYLE_PREFIX.sub("", lit)
        if len(lit) < 12:
            continue
        if any(lit in p for p in parts) or any(w.fullmatch(lit) for w in windows):
            return True
        if whole.search(lit):    # the literal holds the whole message
            return True
    return False


def test_table_lists_exactly_the_source_messages():
    package = {msg for section, msg, _ in doc_rows() if "LAMMPS reports" not in section}
    src = source_messages()
    assert len(src) > 40
    assert not src - package, f"messages missing from doc/Errors_dlsm.rst: {sorted(src - package)}"
    assert not package - src, f"doc/Errors_dlsm.rst lists messages the source lacks: {sorted(package - src)}"


def test_every_reachable_message_is_tested():
    literals = string_literals()
    untested = [msg for section, msg, cause in doc_rows()
                if "*internal*" not in cause and not is_tested(msg, literals)]
    assert not untested, f"no test expects: {untested}"


def test_internal_checks_are_few():
    # internal guards are states no input reaches; keep them the exception
    internal = [msg for _, msg, cause in doc_rows() if "*internal*" in cause]
    assert 0 < len(internal) <= 5
