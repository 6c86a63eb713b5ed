"""tests/mutate.py's mutants still apply to the source: each one's text occurs exactly once in
its file (a text that the source no longer has, or has twice, mutates nothing or the wrong
place, and the mutation run would report a bug as caught or missed for nothing)."""
from pathlib import Path

import mutate
from lmp import ROOT


def test_each_mutant_text_occurs_once():
    counts = {name: (ROOT / Path(path)).read_text().count(text)
              for name, (path, text, _) in mutate.MUTANTS.items()}
    assert all(n == 1 for n in counts.values()), {k: n for k, n in counts.items() if n != 1}
