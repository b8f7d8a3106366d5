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


def test_two_sccs_needing_different_sets_need_one_set() -> None:
    sigma = Propositional(("a", "b"))
    a, b = sigma.atom("a"), sigma.atom("b")
    not_a = sigma.negate(a)
    aut = Automaton(
        alphabet=sigma,
        num_states=2,
        initial=(0,),
        edges=(
            Edge(0, a, 0, 0b11), Edge(0, not_a, 0, 0b10),  # set 1 everywhere: needs set 0
            Edge(0, b, 1, 0),
            Edge(1, a, 1, 0b11), Edge(1, not_a, 1, 0b01),  # set 0 everywhere: needs set 1
        ),
        num_sets=2,
    )
    one = renumber_sets_per_scc(aut)
    assert one.num_sets == 1
    a_letter = next(sigma.letters_of(sigma.diff(a, b)))
    none = next(sigma.letters_of(sigma.negate(sigma.disj(a, b))))
    both = next(sigma.letters_of(sigma.conj(a, b)))
    for w in (Lasso((), (a_letter,)), Lasso((), (none,)), Lasso((both,), (none, a_letter)),
              Lasso((both,), (none,))):
        assert accepts(one, w) == accepts(aut, w)


def test_an_scc_that_needs_fewer_sets_gets_the_others_on_every_edge() -> None:
    sigma = Propositional(("a", "b"))
    a, b = sigma.atom("a"), sigma.atom("b")
    not_a = sigma.negate(a)
    aut = Automaton(
        alphabet=sigma,
        num_states=2,
        initial=(0,),
        edges=(
            Edge(0, a, 0, 0b101), Edge(0, not_a, 0, 0b110),  # needs sets 0 and 1
            Edge(0, b, 1, 0),
            Edge(1, a, 1, 0b111), Edge(1, not_a, 1, 0),  # needs set 0 only
        ),
        num_sets=3,
    )
    two = renumber_sets_per_scc(aut)
    assert two.num_sets == 2
    both = next(sigma.letters_of(sigma.conj(a, b)))
    a_only = next(sigma.letters_of(sigma.diff(a, b)))
    none = next(sigma.letters_of(sigma.negate(sigma.disj(a, b))))
    for w, accepted in ((Lasso((both,), (a_only,)), True), (Lasso((both,), (none,)), False),
                        (Lasso((), (a_only, none)), True), (Lasso((), (a_only,)), False)):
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
    # Spot 2.12's ltl2tgba also gives one set; the tableau's two sets are needed by
    # no single SCC together.
    aut = translate("Gp1 R XXF(p2 | GF(p2 | G!p3))")
    assert aut.num_sets == 1
    assert aut.num_states == 10
