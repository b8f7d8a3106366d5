"""One truth-table algebra per number of atoms serves every alphabet of that size:
its covers are those of a fresh algebra, and it keeps a bounded number of them."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Propositional
from ltlkit.labels import tables
from ltlkit.labels.algebra import propositional_algebra
from ltlkit.labels.tables import TruthTables


def test_alphabets_of_one_size_share_the_algebra() -> None:
    assert Propositional(("a", "b")).algebra is Propositional(("c", "a")).algebra
    assert propositional_algebra(2) is not propositional_algebra(3)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.integers(0, (1 << 8) - 1), min_size=1, max_size=20))
def test_shared_covers_are_fresh_covers(labels: list[int]) -> None:
    shared = propositional_algebra(3)
    for label in labels:
        assert shared.cubes(label) == TruthTables(3).cubes(label)


def test_the_covers_kept_are_bounded(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setattr(tables, "MAX_COVERS", 4)
    algebra = TruthTables(3)
    for label in range(1, 20):
        assert algebra.cubes(label) == TruthTables(3).cubes(label)
        assert len(algebra._covers) <= 4
