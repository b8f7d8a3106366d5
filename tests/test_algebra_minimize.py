"""Trim, determinisation and minimisation against their definitions."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.bisimulation_game import bisimilar
from ltlkit.automata.determinize import determinize
from ltlkit.automata.lts import LTS
from ltlkit.automata.minimize import minimize, nondeterminism
from ltlkit.automata.simulation import direct_simulation
from ltlkit.automata.trim import trim, useful_states
from ltlkit.errors import AutomatonError, LimitError
from tests.event_automata_strategies import (
    all_words,
    deterministic_event_automata,
    event_alphabets,
    event_automata,
    languages,
    run,
)

SETTINGS = settings()
K = 5


def reachable(a: Automaton) -> set[int]:
    seen = set(a.initial)
    stack = list(seen)
    while stack:
        for e in a.out[stack.pop()]:
            if e.dst not in seen:
                seen.add(e.dst)
                stack.append(e.dst)
    return seen


def residual(a: Automaton, q: int, k: int) -> frozenset[tuple[str, ...]]:
    """The strings of length ≤ k that lead from ``q`` to a marked state (Myhill-Nerode)."""
    return frozenset(languages(a.replace(initial=(q,)), k)[1])


# LTS view ---------------------------------------------------------------------------


@SETTINGS
@given(event_automata(max_states=4, max_edges=8, max_initial=2, deterministic=None))
def test_lts_round_trip_splits_labels_and_keeps_languages(a: Automaton) -> None:
    lts = LTS.from_automaton(a)
    back = lts.to_automaton()
    assert all(e.label & (e.label - 1) == 0 for e in back.edges)
    assert languages(back, K) == languages(a, K)
    assert lts.is_deterministic == (nondeterminism(a) is None)
    wider = lts.relabel(("z", *a.alphabet.names))
    assert languages(wider.to_automaton(), K, a.alphabet.names) == languages(a, K)


def test_lts_rejects_other_automata() -> None:
    prop = Automaton(alphabet=Propositional(("p",)), num_states=1, initial=(0,), edges=(),
                     semantics="finite")
    with pytest.raises(AutomatonError, match="over events"):
        LTS.from_automaton(prop)
    omega = Automaton(alphabet=Events(("a",)), num_states=1, initial=(0,), edges=(), num_sets=1)
    with pytest.raises(AutomatonError, match="finite-word"):
        minimize(omega)
    assert trim(omega).num_states == 1 and trim(omega).edges == ()  # trim serves both kinds
    with pytest.raises(AutomatonError, match="outside"):
        LTS.from_arrays(("a",), 2, [0], [0, 1], [0], [0], [2])


# Trim -------------------------------------------------------------------------------


@SETTINGS
@given(event_automata(max_states=5, max_edges=10, max_initial=2, deterministic=None))
def test_trim_keeps_marked_language_and_removes_blocking(a: Automaton) -> None:
    t = trim(a)
    lang, marked = languages(t, K)
    assert marked == languages(a, K)[1]
    if marked:  # (K ≥ n: a non-empty L_m has a string of length ≤ K)
        assert all(useful_states(t)) and reachable(t) == set(range(t.num_states))
        # No blocking: every string of L extends into L_m within n more events.
        long_marked = languages(t, K + t.num_states)[1]
        assert all(any(w[: len(v)] == v for w in long_marked) for v in lang)
    else:
        assert t.num_states == min(1, len(a.initial)) and not t.edges


def test_trim_keeps_the_initial_state_when_nothing_is_marked() -> None:
    ab = Events(("a",))
    a = Automaton(alphabet=ab, num_states=2, initial=(0,), edges=(Edge(0, 1, 1), Edge(1, 1, 0)),
                  semantics="finite", state_names=("s", "t"))
    t = trim(a)
    assert (t.num_states, t.initial, t.edges, t.state_names) == (1, (0,), (), ("s",))


# Determinisation ---------------------------------------------------------------------


@SETTINGS
@given(event_automata(max_states=4, max_edges=10, max_initial=3))
def test_determinize_preserves_language(a: Automaton) -> None:
    d = determinize(a)
    assert d.is_deterministic
    assert languages(d, K) == languages(a, K)
    assert bisimilar(d, determinize(d)).holds


@SETTINGS
@given(event_automata(max_states=5, max_edges=12, max_initial=3))
def test_determinize_pruned_by_simulation_keeps_the_language(a: Automaton) -> None:
    """Dropping members another member directly simulates keeps L and L_m."""
    sim = direct_simulation(a)  # bit p of sim[q]: p simulates q (marked ones included)

    def prune(states: frozenset[int]) -> frozenset[int]:
        return frozenset(
            q for q in states
            if not any(p != q and sim[q] >> p & 1 and (not sim[p] >> q & 1 or p < q)
                       for p in states)
        )

    d = determinize(a, prune=prune)
    assert d.is_deterministic
    assert languages(d, K) == languages(a, K)


def test_determinize_names_subsets() -> None:
    ab = Events(("a",))
    nfa = Automaton(alphabet=ab, num_states=3, initial=(0, 1),
                    edges=(Edge(0, 1, 2), Edge(1, 1, 2)), state_marks=(0, 0, 1),
                    semantics="finite", state_names=("x", "y", "z"))
    d = determinize(nfa)
    assert d.state_names == ("{x, y}", "{z}") and d.state_marks == (0, 1)


# Minimisation -----------------------------------------------------------------------


@SETTINGS
@given(deterministic_event_automata(max_states=6))
def test_minimize_preserves_language_and_is_minimal(a: Automaton) -> None:
    m = minimize(a)
    assert m.is_deterministic
    assert languages(m, K)[1] == languages(a, K)[1]
    # Trim: every state reachable and co-reachable (unless L_m is empty).
    assert reachable(m) == set(range(m.num_states))
    if languages(a, a.num_states)[1]:
        assert all(useful_states(m))
        # Minimal: the states of the minimal trim DFA are the distinct non-empty residuals
        # of L_m; strings of length ≤ n tell any two states of an n-state DFA apart.
        n = a.num_states
        useful = [q for q in reachable(a) if residual(a, q, n)]
        assert m.num_states == len({residual(a, q, n) for q in useful})
    else:
        assert m.num_states == 1 and not m.edges


@SETTINGS
@given(deterministic_event_automata(max_states=6))
def test_minimize_is_idempotent(a: Automaton) -> None:
    m = minimize(a)
    mm = minimize(m)
    assert (mm.num_states, mm.initial, mm.edges, mm.state_marks) == (
        m.num_states, m.initial, m.edges, m.state_marks)


@SETTINGS
@given(event_alphabets(max_events=2).flatmap(
    lambda ab: st.tuples(deterministic_event_automata(alphabet=ab, max_states=4),
                         deterministic_event_automata(alphabet=ab, max_states=4))))
def test_minimize_is_canonical(pair: tuple[Automaton, Automaton]) -> None:
    a, b = pair
    ma, mb = minimize(a), minimize(b)
    same_marked = all(run(a, w)[1] == run(b, w)[1]
                      for w in all_words(a.alphabet.names, a.num_states + b.num_states))
    assert ((ma.edges, ma.state_marks) == (mb.edges, mb.state_marks)) == same_marked


def test_minimize_rejects_nondeterministic_with_the_state_and_event() -> None:
    ab = Events(("a", "b"))
    nfa = Automaton(alphabet=ab, num_states=3, initial=(0,),
                    edges=(Edge(0, 0b11, 1), Edge(0, 0b10, 2)), semantics="finite",
                    state_names=("q0", "q1", "q2"))
    with pytest.raises(AutomatonError, match="state q0 has two successors on b: q1 and q2"):
        minimize(nfa)
    with pytest.raises(AutomatonError, match="2 initial states"):
        minimize(nfa.replace(initial=(0, 1)))


def test_minimize_merges_a_hand_made_example() -> None:
    # Strings over {a} of even length ≥ 2, as a 5-state chain-and-loop.
    ab = Events(("a",))
    a = Automaton(alphabet=ab, num_states=5, initial=(0,),
                  edges=tuple(Edge(q, 1, q + 1) for q in range(4)) + (Edge(4, 1, 3),),
                  state_marks=(0, 0, 1, 0, 1), semantics="finite")
    m = minimize(a)
    assert m.num_states == 3
    assert languages(m, 8)[1] == {("a",) * j for j in range(2, 9, 2)}


def test_edge_cases_without_initial_states_or_edges() -> None:
    ab = Events(("a",))
    empty = Automaton(alphabet=ab, num_states=2, initial=(), edges=(Edge(0, 1, 1),),
                      state_marks=(1, 1), semantics="finite")
    for op in (trim, minimize, determinize):
        out = op(empty)
        assert out.num_states == 0 and out.initial == ()
    lone = Automaton(alphabet=ab, num_states=1, initial=(0,), edges=(), state_marks=(1,),
                     semantics="finite")
    assert minimize(lone).state_marks == (1,) and not minimize(lone).edges


def test_subset_construction_limit() -> None:
    # The classic n-th-from-last NFA: its determinisation has 2^n subsets.
    ab = Events(("a", "b"))
    n = 6
    edges = [Edge(0, 0b11, 0), Edge(0, 0b01, 1)] + [Edge(q, 0b11, q + 1) for q in range(1, n)]
    nfa = Automaton(alphabet=ab, num_states=n + 1, initial=(0,), edges=tuple(edges),
                    state_marks=(0,) * n + (1,), semantics="finite")
    assert determinize(nfa).num_states == 2 ** n
    assert minimize(determinize(nfa)).num_states == 2 ** n
    with pytest.raises(LimitError, match="more than 10"):
        determinize(nfa, max_states=10)
