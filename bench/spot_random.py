"""Spot 2.12's automaton sizes on two sets of random formulas (``bench/reference/``).

Used by ``bench/translate.py`` (section ``random``).  Each table holds one formula a
row, written as Spot prints it, with Spot's TGBA states (``ltl2tgba``), whether
that TGBA is deterministic, its BA states (``ltl2tgba -B``) and whether that BA is
deterministic:

* ``spot-2.12-random-bench-randformulas.tsv``: the 1,000 formulas of
  ``bench/randformulas.py`` (its defaults: size 15, 4 atoms, seed 0);
* ``spot-2.12-random-spot-randltl-5ap.tsv``: Spot's own
  ``randltl -n 1000 5 --tree-size=15..30 --seed=42`` (every operator, 5 atoms).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

__all__ = ["RANDOM_SETS", "RandomReference", "read_random"]

_DIR = Path(__file__).resolve().parent / "reference"
#: The reference tables of the random sets, by a short name.
RANDOM_SETS = {
    "randformulas": _DIR / "spot-2.12-random-bench-randformulas.tsv",
    "randltl-5ap": _DIR / "spot-2.12-random-spot-randltl-5ap.tsv",
}


@dataclass(frozen=True)
class RandomReference:
    """Spot 2.12's automata for one random formula (one row of a table)."""

    formula: str
    tgba_states: int
    tgba_deterministic: bool
    ba_states: int
    ba_deterministic: bool


def read_random(path: Path) -> list[RandomReference]:
    """The rows of one random set's table, in file order."""
    out = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line or line.startswith("#"):
            continue
        text, tgba, tdet, ba, bdet = line.split("\t")
        out.append(RandomReference(text, int(tgba), tdet == "1", int(ba), bdet == "1"))
    return out
