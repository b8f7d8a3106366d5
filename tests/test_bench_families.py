"""Every line of the benchmark's formula families parses (bench/families/*.ltl)."""

from __future__ import annotations

from pathlib import Path

import pytest

from ltlkit.ltl.formula import Formula
from ltlkit.ltl.parser import parse, parse_many

FAMILIES = Path(__file__).resolve().parent.parent / "bench" / "families"
SIZES = {"dwyer": 55, "eh": 12, "sb": 27}


@pytest.mark.parametrize(("family", "size"), sorted(SIZES.items()))
def test_every_formula_of_the_family_parses(family: str, size: int) -> None:
    path = FAMILIES / f"{family}.ltl"
    text = path.read_text(encoding="utf-8")
    results = parse_many(text, source=str(path))
    rejected = [(line, r) for line, r in results if not isinstance(r, Formula)]
    assert rejected == []
    assert len(results) == size
    assert text.startswith("# "), "each family file opens with a comment citing its source"


def test_family_formulas_are_distinct_and_use_the_expected_atoms() -> None:
    for family in SIZES:
        text = (FAMILIES / f"{family}.ltl").read_text(encoding="utf-8")
        formulas = [r for _, r in parse_many(text) if isinstance(r, Formula)]
        assert len(set(formulas)) == len(formulas)
        for f in formulas:
            assert all(a == "p" or (a[0] == "p" and a[1:].isdigit()) for a in f.atoms())


def test_a_known_formula_is_where_the_literature_puts_it() -> None:
    eh = [x for x in (FAMILIES / "eh.ltl").read_text(encoding="utf-8").splitlines()
          if x and not x.startswith("#")]
    assert parse(eh[9]) is parse("GFp0 & GFp1 & GFp2 & GFp3 & GFp4")  # eh-patterns=10
