"""The translator against LTL semantics on ultimately periodic words (the oracle)."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.ltl.formula import Formula, Not
from ltlkit.ltl.semantics import satisfies
from ltlkit.translation.translator import translate
from tests.formula_strategies import ATOMS, formulas, lassos

SETTINGS = settings()


def _check(f: Formula, kind: str, alphabet_kind: str, data: st.DataObject) -> None:
    names = ATOMS[:3] if alphabet_kind == "propositional" else ATOMS
    sigma = Propositional(names) if alphabet_kind == "propositional" else Events(names)
    aut = translate(f, alphabet=alphabet_kind, kind=kind, events=names)  # type: ignore[arg-type]
    neg = translate(Not(f), alphabet=alphabet_kind, kind=kind, events=names)  # type: ignore[arg-type]
    assert aut.alphabet == sigma
    if kind == "ba":
        assert aut.num_sets == 1 and aut.is_state_based
    for _ in range(6):
        word = data.draw(lassos(sigma))
        truth = satisfies(f, word, sigma)
        assert accepts(aut, word) == truth, (str(f), word.text(sigma))
        assert accepts(neg, word) == (not truth), ("!" + str(f), word.text(sigma))


@SETTINGS
@given(formulas(ATOMS[:3]), st.data())
def test_tgba_agrees_with_semantics_propositional(f: Formula, data: st.DataObject) -> None:
    _check(f, "tgba", "propositional", data)


@SETTINGS
@given(formulas(ATOMS[:3]), st.data())
def test_ba_agrees_with_semantics_propositional(f: Formula, data: st.DataObject) -> None:
    _check(f, "ba", "propositional", data)


@SETTINGS
@given(formulas(ATOMS), st.data())
def test_tgba_agrees_with_semantics_events(f: Formula, data: st.DataObject) -> None:
    _check(f, "tgba", "events", data)


@SETTINGS
@given(formulas(ATOMS), st.data())
def test_ba_agrees_with_semantics_events(f: Formula, data: st.DataObject) -> None:
    _check(f, "ba", "events", data)
