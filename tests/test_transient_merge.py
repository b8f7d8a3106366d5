"""Merging a transient state into a state of a cycle (automata.transient.merge_transient_state).

Checked by brute force on tiny random automata (every lasso of up to three letters
before and three in the cycle is judged alike before and after the merge, and
after the whole forward reduction), against its conditions (the state sent away is
transient, the one it goes to is on a cycle, simulates it and does not reach it),
and on a hand-made automaton where the merge applies and one where the target
reaches the transient state, which must stay.
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.reduce import normalize_transient_marks
from ltlkit.automata.simulation import direct_simulation, simulation_reduce
from ltlkit.automata.transient import (
    _reaching,
    _redirect,
    merge_transient_state,
    transient_states,
)
from tests.automaton_strategies import automata, made_deterministic
from tests.test_cosimulation_pruning import _SMALL_ALPHABETS, _all_lassos


@settings(max_examples=300, deadline=None)
@given(st.data())
def test_the_merge_keeps_every_short_lasso_of_tiny_random_automata(data: st.DataObject) -> None:
    sigma = data.draw(_SMALL_ALPHABETS)
    aut = data.draw(
        automata(alphabet=sigma, max_states=5, max_edges=14, num_sets=None,
                 state_based=False, max_initial=2)
    )
    normal = normalize_transient_marks(aut, transient="none")
    merged = merge_transient_state(normal, direct_simulation(normal))
    reduced = simulation_reduce(aut)
    for w in _all_lassos(sigma.num_letters):
        expected = accepts(aut, w)
        assert accepts(merged, w) == expected, w.text(sigma)
        assert accepts(reduced, w) == expected, w.text(sigma)


@settings(max_examples=300, deadline=None)
@given(st.data())
def test_deterministic_automata_keep_every_short_lasso_too(data: st.DataObject) -> None:
    # simulation_reduce takes the bisimulation quotient of a deterministic automaton
    # and then tries the merge with the direct simulation: brute force on that path
    sigma = data.draw(_SMALL_ALPHABETS)
    aut = made_deterministic(
        data.draw(automata(alphabet=sigma, max_states=5, max_edges=14, num_sets=None,
                           state_based=False, max_initial=1))
    )
    assert aut.is_deterministic
    reduced = simulation_reduce(aut)
    for w in _all_lassos(sigma.num_letters):
        assert accepts(reduced, w) == accepts(aut, w), w.text(sigma)


def test_a_deterministic_chain_into_a_loop_goes_into_it() -> None:
    # 0 -> 1 -> 2 on every letter, then 2 loops, marked on b: G F b after two
    # letters, which is G F b; every state of the chain goes into the loop.
    sigma = Events(("a", "b"))
    a, b = sigma.atom("a"), sigma.atom("b")
    aut = Automaton(
        alphabet=sigma, num_states=3, initial=(0,), num_sets=1,
        edges=(Edge(0, a | b, 1, 1), Edge(1, a | b, 2, 1), Edge(2, a, 2, 0), Edge(2, b, 2, 1)),
    )
    assert aut.is_deterministic
    assert simulation_reduce(aut).num_states == 1


@settings(max_examples=200, deadline=None)
@given(automata(max_states=6, max_edges=14, num_sets=None, state_based=False, max_initial=2))
def test_a_merge_sends_a_transient_state_to_a_simulating_state_it_cannot_reach(
    aut: Automaton,
) -> None:
    sim = direct_simulation(aut)
    merged = merge_transient_state(aut, sim)
    if merged is aut:
        return
    transient = transient_states(aut)
    # Some transient s and cyclic i with s <= i, i not reaching s, such that
    # redirecting s to i (and trimming) gives exactly the merged automaton.


    preds = [0] * aut.num_states
    for e in aut.edges:
        preds[e.dst] |= 1 << e.src
    assert any(
        transient[s] and not transient[i] and sim[s] >> i & 1
        and not _reaching(preds, s) >> i & 1 and _shape(_redirect(aut, s, i)) == _shape(merged)
        for s in range(aut.num_states) for i in range(aut.num_states) if s != i
    )


def _shape(aut: Automaton) -> tuple[object, ...]:
    return (aut.num_states, aut.initial, aut.edges, aut.num_sets, aut.state_marks)


def test_a_transient_state_entered_like_a_loop_goes_into_it() -> None:
    # 0 -a-> 1, 0 -b-> 2; 1 is transient and goes on a to 2; 2 loops on a with the
    # mark: 1 and 2 read the same letters to the same place, marks aside, and 2
    # does not reach 1, so the edge into 1 goes to 2.
    sigma = Events(("a", "b"))
    a, b = sigma.atom("a"), sigma.atom("b")
    aut = Automaton(
        alphabet=sigma, num_states=3, initial=(0,), num_sets=1,
        edges=(Edge(0, a, 1, 0), Edge(0, b, 2, 0), Edge(1, a, 2, 0), Edge(2, a, 2, 1)),
    )
    merged = merge_transient_state(aut, direct_simulation(aut))
    assert merged.num_states == 2
    assert {(e.src, e.dst) for e in merged.edges} == {(0, 1), (1, 1)}
    for w in _all_lassos(sigma.num_letters):
        assert accepts(merged, w) == accepts(aut, w)


def test_a_target_that_reaches_the_transient_state_is_passed_over() -> None:
    # 0 loops on a with the mark and goes on a and b to 3, a marked universal sink,
    # and on b to 1, which goes on a to 2; 2 is transient and goes on a and b to 3.
    # 2 <= 0, and 0's edges are matched by 2's marks aside, but 0 reaches 2: the
    # argument of docs/translator.md does not hold, so 2 does not go into 0; it
    # goes into 3, which it may (3 simulates it and does not reach it).
    sigma = Events(("a", "b"))
    a, b = sigma.atom("a"), sigma.atom("b")
    aut = Automaton(
        alphabet=sigma, num_states=4, initial=(0,), num_sets=1,
        edges=(Edge(0, a, 0, 1), Edge(0, a | b, 3, 0), Edge(0, b, 1, 0), Edge(1, a, 2, 0),
               Edge(2, a | b, 3, 0), Edge(3, a | b, 3, 1)),
    )
    sim = direct_simulation(aut)
    assert transient_states(aut)[2] and sim[2] >> 0 & 1


    merged = merge_transient_state(aut, sim)
    assert _shape(merged) == _shape(_redirect(aut, 2, 3))
    assert _shape(merged) != _shape(_redirect(aut, 2, 0))
