"""Backward direct simulation (automata.cosimulation): the definition and language preservation.

Checked: the relation is a backward direct simulation (initial states and state
marks respected, every incoming edge of ``p`` matched letter by letter by incoming
edges of ``q`` with at least its marks from a co-simulating source) and is
reflexive; the quotient, and the iteration of forward and backward reductions,
accept exactly the words the original accepts (lasso oracle, and emptiness of the
product with the automaton of the negation), for TGBAs and BAs in both alphabets.
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.compose import product
from ltlkit.automata.cosimulation import (
    _may_merge,
    cosimulation,
    cosimulation_quotient,
    iterated_simulations,
)
from ltlkit.automata.emptiness import is_empty
from ltlkit.automata.reduce import reduce_automaton
from ltlkit.automata.simulation import mutual_classes
from ltlkit.automata.trim import reachable_part
from ltlkit.ltl.formula import Formula, Not
from ltlkit.ltl.nnf import nnf
from ltlkit.translation.degeneralize import degeneralize
from ltlkit.translation.translator import translate_tgba
from tests.automaton_strategies import automata, made_deterministic
from tests.formula_strategies import lassos, nested_formulas

SETTINGS = settings(max_examples=settings().max_examples // 2)
ATOMS = ("a", "b", "c")


def _automaton(f: Formula, kind: str, ba: bool) -> Automaton:
    sigma = Propositional(ATOMS) if kind == "propositional" else Events(ATOMS)
    aut = reduce_automaton(translate_tgba(nnf(f), sigma))
    return reduce_automaton(degeneralize(aut), keep_acceptance=True) if ba else aut


def _is_backward_simulation(aut: Automaton, sim: list[int]) -> bool:
    sm = aut.state_marks
    incoming: list[list[Edge]] = [[] for _ in range(aut.num_states)]
    for e in aut.edges:
        incoming[e.dst].append(e)
    init = set(aut.initial)
    for p in range(aut.num_states):
        if not sim[p] >> p & 1:
            return False
        for q in range(aut.num_states):
            if not sim[p] >> q & 1:
                continue
            if sm[p] & ~sm[q] or (p in init and q not in init):
                return False
            for e in incoming[p]:
                cover = 0
                for f in incoming[q]:
                    if e.marks & ~f.marks == 0 and sim[e.src] >> f.src & 1:
                        cover |= f.label
                if e.label & ~cover:
                    return False
    return True


@SETTINGS
@given(nested_formulas(ATOMS, max_size=15), st.sampled_from(["propositional", "events"]),
       st.booleans())
def test_the_relation_is_a_backward_direct_simulation(f: Formula, kind: str, ba: bool) -> None:
    aut = _automaton(f, kind, ba)
    assert _is_backward_simulation(aut, cosimulation(aut))


@SETTINGS
@given(nested_formulas(ATOMS, max_size=15), st.sampled_from(["propositional", "events"]),
       st.booleans(), st.data())
def test_the_reduced_automata_accept_the_same_words(
    f: Formula, kind: str, ba: bool, data: st.DataObject
) -> None:
    aut = _automaton(f, kind, ba)
    neg = _automaton(Not(f), kind, ba)
    for small in (cosimulation_quotient(aut), iterated_simulations(aut, keep_acceptance=ba)):
        assert small.num_states <= aut.num_states
        if ba:
            assert small.num_sets == 1 and small.is_state_based
        assert is_empty(product(small, neg)), str(f)
        for _ in range(15):
            w = data.draw(lassos(aut.alphabet))
            assert accepts(small, w) == accepts(aut, w), (str(f), w.text(aut.alphabet))


def test_two_states_entered_alike_are_merged() -> None:
    # F a with two copies of the accepting sink, both entered on a from the start:
    # they co-simulate each other and become one.
    sigma = Propositional(("a",))
    a = sigma.atom("a")
    aut = Automaton(
        alphabet=sigma, num_states=3, initial=(0,), num_sets=1,
        edges=(Edge(0, sigma.full & ~a, 0, 0), Edge(0, a, 1, 0), Edge(0, a, 2, 0),
               Edge(1, sigma.full, 1, 1), Edge(2, sigma.full, 2, 1)),
    )
    sim = cosimulation(aut)
    assert sim[1] >> 2 & 1 and sim[2] >> 1 & 1 and not sim[0] >> 1 & 1
    assert cosimulation_quotient(aut).num_states == 2


@SETTINGS
@given(automata(max_states=6, max_edges=14, num_sets=None, state_based=None))
def test_no_two_reachable_states_of_a_deterministic_automaton_co_simulate(
    aut: Automaton,
) -> None:
    # cosimulation_quotient relies on it to leave deterministic automata alone.
    det = reachable_part(made_deterministic(aut))
    assert det.is_deterministic
    classes, reps = mutual_classes(cosimulation(det))
    assert len(reps) == det.num_states


@SETTINGS
@given(automata(max_states=6, max_edges=14, num_sets=None, state_based=None, max_initial=3))
def test_states_told_apart_by_their_first_approximation_never_co_simulate(
    aut: Automaton,
) -> None:
    # cosimulation_quotient skips the fixpoint when _may_merge says no pair can merge.
    if not _may_merge(aut):
        cls, reps = mutual_classes(cosimulation(aut))
        assert len(reps) == aut.num_states


def test_the_simulations_stop_at_their_state_bound_only() -> None:
    # Two states entered alike and simulating each other: merged when the bound
    # admits the automaton, left alone when it has more states than the bound.
    sigma = Propositional(("a",))
    a = sigma.atom("a")
    aut = Automaton(
        alphabet=sigma, num_states=3, initial=(0,), num_sets=1,
        edges=(Edge(0, a, 1, 1), Edge(0, a, 2, 1),
               Edge(1, sigma.full, 1, 1), Edge(2, sigma.full, 2, 1)),
    )
    assert iterated_simulations(aut, max_states=3).num_states < 3
    assert iterated_simulations(aut, max_states=2).num_states == 3
