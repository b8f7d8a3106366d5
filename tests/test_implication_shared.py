"""A checker shared across translations answers as a fresh one, in any order of questions,
and over alphabets of the same names in another order."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.ltl.formula import Formula
from ltlkit.ltl.nnf import nnf
from ltlkit.ltl.syntactic_implication import Implication, shared_implication
from ltlkit.translation.translator import translate
from tests.formula_strategies import formulas

NAMES = ("a", "b", "c")


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(formulas(NAMES, 5), formulas(NAMES, 5)), min_size=1, max_size=8),
       st.booleans())
def test_shared_checker_answers_as_a_fresh_one(
    pairs: list[tuple[Formula, Formula]], events: bool
) -> None:
    pairs = [(nnf(f), nnf(g)) for f, g in pairs]
    make = Events if events else Propositional
    shared = Implication(make(NAMES).formula_labels)
    other = make(tuple(reversed(NAMES))).formula_labels
    # The shared checker has answered every question (and their parts) before, in
    # reverse order; the fresh one, over the atoms in another order, has not.
    for f, g in reversed(pairs):
        shared.implies(f, g)
    for f, g in pairs:
        assert shared.implies(f, g) == Implication(other).implies(f, g), (str(f), str(g))


def test_one_checker_per_key() -> None:
    made: list[int] = []

    def labels():  # type: ignore[no-untyped-def]
        made.append(1)
        return Propositional(NAMES).formula_labels

    first = shared_implication(("test", "key"), labels)
    assert shared_implication(("test", "key"), labels) is first
    assert len(made) == 1


def test_translations_share_without_changing_automata() -> None:
    from ltlkit.formats.hoa import to_hoa

    texts = ["G(a -> F b) & F c", "F(b & X c) | G a", "G(c -> F b) & F a"]
    first = [to_hoa(translate(t)) for t in texts]
    again = [to_hoa(translate(t)) for t in reversed(texts)][::-1]
    assert first == again
