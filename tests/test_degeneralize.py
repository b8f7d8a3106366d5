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
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.compose import product
from ltlkit.automata.emptiness import is_empty
from ltlkit.automata.reduce import reduce_automaton
from ltlkit.ltl.formula import Formula, Not
from ltlkit.ltl.nnf import nnf
from ltlkit.ltl.parser import parse
from ltlkit.ltl.semantics import Lasso
from ltlkit.translation.degeneralize import (
    degeneralize,
    degeneralize_tba,
    ordered_per_scc,
    permute_sets,
    saturate_marks,
)
from ltlkit.translation.translator import translate, translate_tgba
from tests.automaton_strategies import automata
from tests.crosscheck import crosscheck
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


@settings(max_examples=300)
@given(automata(max_states=4, num_sets=None, state_based=None, max_edges=10, max_initial=2),
       st.data())
def test_saturated_and_reordered_marks_keep_the_language(
    aut: Automaton, data: st.DataObject
) -> None:
    # Brute force on small random generalized automata (marks on states and edges,
    # 0-3 sets): the saturated marks and the per-SCC order accept the same lassos,
    # and so does the degeneralisation of each.
    words = [data.draw(lassos(aut.alphabet)) for _ in range(12)]
    for changed in (saturate_marks(aut), ordered_per_scc(aut)):
        assert changed.num_sets == aut.num_sets and changed.num_states == aut.num_states
        for w in words:
            want = accepts(aut, w)
            assert accepts(changed, w) == want, w.text(aut.alphabet)
            assert accepts(degeneralize(changed), w) == want, w.text(aut.alphabet)


@settings(max_examples=200)
@given(automata(max_states=4, num_sets=None, state_based=None, max_edges=10, max_initial=2),
       st.data())
def test_sets_picked_one_at_a_time_keep_the_language(
    aut: Automaton, data: st.DataObject
) -> None:
    # The order of an SCC with more inner edges than ALL_ORDERS_EDGES is picked one
    # set at a time: with the bound at 0, every SCC takes that path.
    from unittest import mock

    with mock.patch("ltlkit.translation.degeneralize.ALL_ORDERS_EDGES", 0):
        changed = ordered_per_scc(aut)
    for _ in range(12):
        w = data.draw(lassos(aut.alphabet))
        want = accepts(aut, w)
        assert accepts(changed, w) == want, w.text(aut.alphabet)
        assert accepts(degeneralize(changed), w) == want, w.text(aut.alphabet)


@settings(max_examples=200)
@given(automata(max_states=5, num_sets=1, state_based=False, max_edges=12, max_initial=2),
       st.sets(st.integers(0, 4)), st.data())
def test_marks_by_source_need_no_copy(
    aut: Automaton, sources: set[int], data: st.DataObject
) -> None:
    # Every edge marked exactly when its source is in ``sources``: the BA is the
    # automaton itself with those states accepting where they lie on a cycle.
    by_source = aut.replace(
        edges=tuple(e._replace(marks=1 if e.src in sources else 0) for e in aut.edges)
    )
    ba = degeneralize(by_source)
    assert ba.num_states <= aut.num_states and ba.is_state_based  # (the reachable ones)
    for _ in range(12):
        w = data.draw(lassos(aut.alphabet))
        assert accepts(ba, w) == accepts(by_source, w), w.text(aut.alphabet)


def test_an_unmarked_cycle_in_an_accepting_scc_stays_rejecting() -> None:
    # 0 -a-> 1 marked, 1 -a-> 0 and 1 -b-> 1 unmarked: a b^ω stays on the unmarked
    # loop of 1, in the accepting SCC {0, 1}; (a a)^ω takes the marked edge.
    sigma = Events(ATOMS)
    a, b = sigma.atom("a"), sigma.atom("b")
    aut = Automaton(alphabet=sigma, num_states=2, initial=(0,), num_sets=1,
                    edges=(Edge(0, a, 1, 1), Edge(1, a, 0, 0), Edge(1, b, 1, 0)))
    ba = degeneralize(aut)
    assert ba.num_states == 2 and ba.state_marks == (1, 0)
    la, lb = next(sigma.letters_of(a)), next(sigma.letters_of(b))
    assert not accepts(ba, Lasso((la,), (lb,)))
    assert accepts(ba, Lasso((), (la, la)))


def test_a_state_with_every_inner_edge_marked_is_accepting_itself() -> None:
    # Its TGBA's states 1 and 3 have all their inner edges marked: each is one
    # accepting state, and the marked edges leaving them need no accepting copy of
    # their targets (7 states before; Spot 2.12's ltl2tgba -B: 6).
    f = parse("G(GX(p0 <-> p0) U (((p3 <-> Xp1) W p0) R p1))")
    assert translate(f, kind="ba").num_states == 6
    assert crosscheck(f, "propositional", ("p0", "p1", "p3"), kinds=("ba",)) == []


def _one_state(marks: list[int], k: int) -> Automaton:
    """One state, a self-loop per letter a, b, c with the given marks."""
    sigma = Events(ATOMS)
    return Automaton(
        alphabet=sigma,
        num_states=1,
        initial=(0,),
        edges=tuple(Edge(0, 1 << n, 0, m) for n, m in enumerate(marks)),
        num_sets=k,
    )


def test_a_set_carried_wherever_another_is_needs_no_level() -> None:
    # Set 1 is on every edge that carries set 0: visiting 0 infinitely often visits
    # 1 as often, so only 0 is counted (2 copies instead of 3).
    aut = _one_state([0b01 | 0b10, 0b10, 0b00], 2)
    assert saturate_marks(aut).edges[2].marks == 0b10
    assert degeneralize(aut).num_states == 2
    apart = _one_state([0b01, 0b10, 0b00], 2)  # here both sets need a visit
    assert saturate_marks(apart) is apart and degeneralize(apart).num_states == 3


def test_each_scc_counts_its_sets_in_an_order_of_its_own() -> None:
    # Two SCCs of two states each, whose marks favour different orders of the three
    # sets (found by a search over random automata of this shape): the best global
    # order keeps 7 copies, an order for each SCC 6.
    sigma = Events(("a", "b"))
    a, b = 1, 2
    edges = (
        Edge(0, a, 1, 0b100), Edge(1, a, 0, 0b010), Edge(1, a, 1, 0b001),
        Edge(2, a, 3, 0b010), Edge(3, a, 2, 0b101), Edge(3, a, 3, 0b100),
        Edge(0, b, 2, 0),
    )
    aut = Automaton(alphabet=sigma, num_states=4, initial=(0,), edges=edges, num_sets=3)
    best_global = min(degeneralize(permute_sets(aut, o)).num_states for o in permutations(range(3)))
    assert best_global == 7
    assert degeneralize(ordered_per_scc(aut)).num_states == 6
