"""Spot 2.12's automaton sizes on the classic families (``bench/reference/``), and ltlkit's.

Used by ``bench/translate.py`` (section ``spot``).  The rows of the reference
table are matched to the formulas of ``bench/families/*.ltl`` by position within
each family (the table writes the formulas as Spot prints them).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ltlkit.ltl.formula import Formula

__all__ = ["REFERENCE", "REFERENCE_FAMILY", "Reference", "Compared", "read_reference"]

REFERENCE = Path(__file__).resolve().parent / "reference" / "spot-2.12-sizes.tsv"
#: The family names of the reference table, by the names of ``bench/families``.
REFERENCE_FAMILY = {"dwyer": "dac", "eh": "eh", "sb": "sb"}


@dataclass(frozen=True)
class Reference:
    """Spot 2.12's automata for one formula (one row of the reference table)."""

    family: str
    formula: str
    ba_states: int
    ba_deterministic: bool
    tgba_states: int
    tgba_sets: int


@dataclass(frozen=True)
class Compared:
    """ltlkit's automata for one formula beside Spot's."""

    family: str
    formula: Formula
    ref: Reference
    ba_states: int
    ba_deterministic: bool
    tgba_states: int
    tgba_sets: int

    @property
    def excess(self) -> tuple[int, int]:
        """BA and TGBA states above Spot's (negative: below)."""
        return self.ba_states - self.ref.ba_states, self.tgba_states - self.ref.tgba_states


def read_reference(path: Path = REFERENCE) -> dict[str, list[Reference]]:
    """The reference table, per family of ``bench/families`` (rows in file order)."""
    by_name = {v: k for k, v in REFERENCE_FAMILY.items()}
    out: dict[str, list[Reference]] = {fam: [] for fam in REFERENCE_FAMILY}
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line or line.startswith("#"):
            continue
        fam, text, ba, det, tgba, sets = line.split("\t")
        out[by_name[fam]].append(
            Reference(by_name[fam], text, int(ba), det == "1", int(tgba), int(sets))
        )
    return out
