"""The automata that iterated_simulations remembers as stable are stable: a fresh
computation on a copy (other names, no cached facts) returns the copy unchanged."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.automaton import Automaton
from ltlkit.automata.cosimulation import _STABLE, _structure, forget_stable, iterated_simulations
from ltlkit.automata.reduce import reduce_automaton
from tests.automaton_strategies import automata


def _shape(aut: Automaton) -> tuple[object, ...]:
    return (aut.num_states, aut.initial, aut.edges, aut.num_sets, aut.state_marks)


@settings(max_examples=200, deadline=None)
@given(
    automata(max_states=5, max_edges=12, num_sets=None, state_based=None, max_initial=2),
    st.booleans(),
)
def test_remembered_automata_are_stable(aut: Automaton, keep: bool) -> None:
    forget_stable()
    reduced = iterated_simulations(reduce_automaton(aut, keep_acceptance=keep),
                                   keep_acceptance=keep)
    remembered = [key for key in _STABLE]
    again = reduced.replace(state_names=None)  # equal in structure, nothing cached
    assert iterated_simulations(again, keep_acceptance=keep) is again or not remembered
    for key in remembered:
        assert key[0] == keep
    if _structure(reduced, keep) in _STABLE:
        forget_stable()
        fresh = iterated_simulations(reduced.replace(state_names=None), keep_acceptance=keep)
        assert _shape(fresh) == _shape(reduced)
