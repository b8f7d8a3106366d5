"""The automata that iterated_simulations remembers as stable are stable: a fresh
computation on a copy (no names, no cached facts) returns it unchanged."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata import cosimulation, reduce
from ltlkit.automata.alphabet import Propositional
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.stable import StableShapes, shape_of
from tests.automaton_strategies import automata

REDUCTIONS: list[tuple[StableShapes, Callable[..., Automaton]]] = [
    (cosimulation.STABLE, cosimulation.iterated_simulations),
]


def _shape(aut: Automaton) -> tuple[object, ...]:
    return (aut.num_states, aut.initial, aut.edges, aut.num_sets, aut.state_marks)


@settings(max_examples=200, deadline=None)
@given(
    automata(max_states=5, max_edges=12, num_sets=None, state_based=None, max_initial=2),
    st.booleans(),
    st.sampled_from(range(len(REDUCTIONS))),
)
def test_remembered_automata_are_stable(aut: Automaton, keep: bool, which: int) -> None:
    stable, reduction = REDUCTIONS[which]
    stable.forget()
    first = reduction(reduce.reduce_automaton(aut, keep_acceptance=keep), keep_acceptance=keep)
    remembered = list(stable.known)
    stable.forget()
    for key in remembered:  # each was shown stable: a fresh run leaves a copy unchanged
        flag, _, _, n, initial, k, marks, edges = key
        copy = aut.replace(num_states=n, initial=initial, num_sets=k, state_marks=marks,
                           edges=edges, state_names=None)
        assert flag == keep
        assert _shape(reduction(copy, keep_acceptance=keep)) == _shape(copy)
    if shape_of(first, keep) in remembered:
        stable.known[shape_of(first, keep)] = None  # type: ignore[index]
        again = first.replace(state_names=None)
        assert reduction(again, keep_acceptance=keep) is again


def test_the_shapes_are_bounded_and_skip_bdd_labels() -> None:
    shapes = StableShapes(limit=2)
    sigma = Propositional(("a",))
    auts = [Automaton(alphabet=sigma, num_states=1, initial=(0,),
                      edges=(Edge(0, label, 0, 1),), num_sets=1) for label in (1, 2, 3)]
    for a in auts:
        shapes.remember(a, False)
    assert len(shapes.known) <= 2 and shapes.knows(auts[2], False)
    assert not shapes.knows(auts[2], True)
    bdd = Automaton(alphabet=Propositional(("a",), symbolic_labels=True), num_states=1,
                    initial=(0,), edges=(), num_sets=0)
    shapes.remember(bdd, False)
    assert not shapes.knows(bdd, False)


@pytest.fixture(autouse=True)
def _fresh() -> None:
    for stable, _ in REDUCTIONS:
        stable.forget()
