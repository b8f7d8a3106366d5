"""Acceptance sets renumbered SCC by SCC (ltlkit.automata.reduce.renumber_sets_per_scc).

Checked: two SCCs that each need a different one of two sets make a one-set
automaton; on random transition-based automata the result accepts exactly the
lassos the input accepts, is empty exactly when the input is, and never has more
sets; and the translator's TGBA of a formula where this applies has one set where
it had two (with Spot 2.12's number of sets).
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Propositional
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.emptiness import is_empty
from ltlkit.automata.reduce import renumber_sets_per_scc
from ltlkit.ltl.semantics import Lasso
from ltlkit.translation.translator import translate
from tests.automaton_strategies import automata
from tests.formula_strategies import lassos

SIGMA = Propositional(("a", "b"))
A, B = SIGMA.atom("a"), SIGMA.atom("b")
BOTH = next(SIGMA.letters_of(SIGMA.conj(A, B)))
A_ONLY = next(SIGMA.letters_of(SIGMA.diff(A, B)))
NONE = next(SIGMA.letters_of(SIGMA.negate(SIGMA.disj(A, B))))


def _two_sccs(marks: tuple[int, int, int, int], num_sets: int) -> Automaton:
    """State 0 and state 1, each with a loop on ``a`` and one on ``!a`` (marks in
    that order), and an edge from 0 to 1 on ``b``."""
    not_a = SIGMA.negate(A)
    return Automaton(
        alphabet=SIGMA,
        num_states=2,
        initial=(0,),
        edges=(Edge(0, A, 0, marks[0]), Edge(0, not_a, 0, marks[1]), Edge(0, B, 1, 0),
               Edge(1, A, 1, marks[2]), Edge(1, not_a, 1, marks[3])),
        num_sets=num_sets,
    )


def test_two_sccs_needing_different_sets_need_one_set() -> None:
    # State 0 has set 1 everywhere (it needs set 0), state 1 set 0 (it needs set 1).
    aut = _two_sccs((0b11, 0b10, 0b11, 0b01), 2)
    one = renumber_sets_per_scc(aut)
    assert one.num_sets == 1
    for w, accepted in ((Lasso((), (A_ONLY,)), True), (Lasso((), (NONE, A_ONLY)), True),
                        (Lasso((BOTH,), (NONE, A_ONLY)), True), (Lasso((BOTH,), (NONE,)), False)):
        assert accepts(aut, w) == accepted
        assert accepts(one, w) == accepted


def test_an_scc_that_needs_fewer_sets_gets_the_others_on_every_edge() -> None:
    # State 0 needs sets 0 and 1; state 1 needs set 0 only.
    aut = _two_sccs((0b101, 0b110, 0b111, 0), 3)
    two = renumber_sets_per_scc(aut)
    assert two.num_sets == 2
    for w, accepted in ((Lasso((BOTH,), (A_ONLY,)), True), (Lasso((BOTH,), (NONE,)), False),
                        (Lasso((), (A_ONLY, NONE)), True), (Lasso((), (A_ONLY,)), False)):
        assert accepts(aut, w) == accepted
        assert accepts(two, w) == accepted


@settings(max_examples=300, deadline=None)
@given(automata(max_states=5, max_edges=14, num_sets=None, state_based=False), st.data())
def test_the_language_stays_the_same(aut: Automaton, data: st.DataObject) -> None:
    renumbered = renumber_sets_per_scc(aut)
    assert renumbered.num_sets <= aut.num_sets
    assert renumbered.num_states == aut.num_states
    assert is_empty(renumbered) == is_empty(aut)
    for _ in range(20):
        w = data.draw(lassos(aut.alphabet))
        assert accepts(renumbered, w) == accepts(aut, w), w.text(aut.alphabet)


def test_a_formula_whose_sccs_need_one_set_each() -> None:
    # Spot 2.12's ltl2tgba also gives one set; no SCC needs both of the tableau's sets.
    # (Not rewritten: the rewriting rules now make it the smaller Gp1 R XXF(p2 | G!p3).)
    aut = translate("Gp1 R XXF(p2 | GF(p2 | G!p3))", simplify_formula=False)
    assert aut.num_sets == 1
    assert aut.num_states == 10
