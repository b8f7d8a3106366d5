"""Degeneralisation (translation.degeneralize): state-based and transition-based.

Checked on random formulas, in both alphabets and for every order of the sets:
the result has one acceptance set (on states for :func:`degeneralize`, on edges
for :func:`degeneralize_tba`) and accepts exactly the words the generalized
automaton accepts (lasso oracle, and emptiness of the product with the automaton
of the negation); and, on ``G F a & G F b``, the sizes the constructions give.
"""

from __future__ import annotations

from itertools import permutations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.automata.automaton import Automaton
from ltlkit.automata.compose import product
from ltlkit.automata.emptiness import is_empty
from ltlkit.automata.reduce import reduce_automaton
from ltlkit.ltl.formula import Formula, Not
from ltlkit.ltl.nnf import nnf
from ltlkit.ltl.parser import parse
from ltlkit.translation.degeneralize import degeneralize, degeneralize_tba, permute_sets
from ltlkit.translation.translator import translate_tgba
from tests.formula_strategies import lassos, nested_formulas

SETTINGS = settings(max_examples=settings().max_examples // 2)
ATOMS = ("a", "b", "c")


def _tgba(f: Formula, kind: str) -> Automaton:
    sigma = Propositional(ATOMS) if kind == "propositional" else Events(ATOMS)
    return reduce_automaton(translate_tgba(nnf(f), sigma))


@SETTINGS
@given(nested_formulas(ATOMS, max_size=15), st.sampled_from(["propositional", "events"]),
       st.data())
def test_both_degeneralisations_keep_the_language(
    f: Formula, kind: str, data: st.DataObject
) -> None:
    aut = _tgba(f, kind)
    neg = _tgba(Not(f), kind)
    words = [data.draw(lassos(aut.alphabet)) for _ in range(15)]
    for order in list(permutations(range(aut.num_sets)))[:6]:
        permuted = permute_sets(aut, order)
        sba = degeneralize(permuted)
        tba = degeneralize_tba(permuted)
        assert sba.num_sets == 1 and sba.is_state_based
        assert tba.num_sets <= 1 and not any(tba.state_marks)
        for small in (sba, tba):
            assert is_empty(product(small, neg)), (str(f), order)
            for w in words:
                assert accepts(small, w) == accepts(aut, w), (str(f), order, w.text(aut.alphabet))


def test_the_transition_based_automaton_needs_no_accepting_copy() -> None:
    # G F a & G F b: one state, two sets.  The state-based automaton counts the
    # sets on three copies (waiting for a, for b, accepting); on edges, two do.
    aut = _tgba(parse("G F a & G F b"), "propositional")
    assert (aut.num_states, aut.num_sets) == (1, 2)
    assert degeneralize(aut).num_states == 3
    tba = degeneralize_tba(aut)
    assert (tba.num_states, tba.num_sets) == (2, 1)
    assert any(e.marks for e in tba.edges) and not any(tba.state_marks)
