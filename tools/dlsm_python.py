"""The Python modules the package's tools and example drivers need, checked before they are
imported: a missing one stops the script with a message naming it and the Debian package that
has it, instead of a traceback.

    from dlsm_python import require
    require("numpy", "matplotlib")
"""
import importlib.util
import sys
from pathlib import Path

DEBIAN = {"numpy": "python3-numpy", "matplotlib": "python3-matplotlib", "scipy": "python3-scipy"}


def require(*modules):
    """Exit with a clear message if any of these modules cannot be imported."""
    missing = [m for m in modules if importlib.util.find_spec(m) is None]
    if missing:
        script = Path(sys.argv[0]).name if sys.argv and sys.argv[0] else "this script"
        sys.exit(f"{script} needs the Python module(s) {', '.join(missing)}: install "
                 f"{' '.join(DEBIAN.get(m, m) for m in missing)} (Debian's python3 has them "
                 f"then: /usr/bin/python3), or run it with a python3 that has them")
