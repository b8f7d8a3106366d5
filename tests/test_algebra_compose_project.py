"""Parallel composition, natural projection and the ε-closure projection vs. their definitions."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.bisimulation_game import bisimilar
from ltlkit.automata.compose import compose
from ltlkit.automata.language import shortest_difference
from ltlkit.automata.lts import LTS, events_alphabet_union
from ltlkit.automata.minimize import minimize
from ltlkit.automata.project import (
    epsilon_closure_quotient,
    epsilon_projection,
    epsilon_projection_lts,
    project,
)
from ltlkit.errors import AutomatonError, LimitError
from tests.event_automata_strategies import (
    all_words,
    event_alphabets,
    event_automata,
    event_automaton_families,
    languages,
    project_word,
    run,
    step,
)

SETTINGS = settings(max_examples=settings().max_examples * 120 // 150)
K = 4


def counterexample() -> Automaton:
    """The design note's automaton: E_1 = {a, b}, E_2 = {a, c}."""
    ab = Events(("a", "b", "c"))
    edges = ((0, "a", 2), (2, "a", 0), (0, "b", 1), (2, "c", 1))
    return Automaton(alphabet=ab, num_states=3, initial=(0,),
                     edges=tuple(Edge(s, ab.atom(e), d) for s, e, d in edges),
                     state_marks=(1, 1, 1), semantics="finite", state_names=("q0", "q1", "q2"))


# Composition ------------------------------------------------------------------------


@SETTINGS
@given(event_automaton_families(max_states=3))
def test_composition_language_is_intersection_of_inverse_projections(
    family: list[Automaton],
) -> None:
    c = compose(family)
    events = events_alphabet_union(a.alphabet for a in family).names
    assert c.alphabet.names == events
    lang, marked = languages(c, K)
    for w in all_words(events, K):
        parts = [run(a, project_word(w, a.alphabet.names)) for a in family]
        assert (w in lang) == all(p[0] for p in parts)
        assert (w in marked) == all(p[1] for p in parts)


@SETTINGS
@given(event_automaton_families(max_states=3))
def test_composition_has_only_reachable_tuples(family: list[Automaton]) -> None:
    c = compose(family)
    seen = set(c.initial)
    stack = list(seen)
    while stack:
        for e in c.out[stack.pop()]:
            if e.dst not in seen:
                seen.add(e.dst)
                stack.append(e.dst)
    assert seen == set(range(c.num_states))
    assert len(set(c.state_names or ())) == c.num_states


def test_composition_names_tuples_and_limits_states() -> None:
    a = counterexample()
    c = compose([a, a.replace(state_names=("p0", "p1", "p2"))])
    assert c.state_names is not None and c.state_names[0] == "(q0, p0)"
    assert c.num_states == 3  # every event is shared: the product follows the diagonal
    with pytest.raises(LimitError, match="more than 2"):
        compose([a, a], max_states=2)
    with pytest.raises(AutomatonError, match="at least one"):
        compose([])


def test_private_events_interleave_and_shared_ones_synchronise() -> None:
    def line(events: tuple[str, ...], word: str) -> Automaton:
        ab = Events(events)
        return Automaton(alphabet=ab, num_states=len(word) + 1, initial=(0,),
                         edges=tuple(Edge(i, ab.atom(x), i + 1) for i, x in enumerate(word)),
                         state_marks=(0,) * len(word) + (1,), semantics="finite")

    c = compose([line(("x", "s"), "xs"), line(("y", "s"), "ys")])
    assert languages(c, 3)[1] == {("x", "y", "s"), ("y", "x", "s")}


# Projection -------------------------------------------------------------------------


def projected_states(a: Automaton, word: tuple[str, ...], local: tuple[str, ...]) -> frozenset[int]:
    """States reachable by some string s with p(s) = word, stepping ε-closures as defined."""
    hidden = [x for x in a.alphabet.names if x not in local]

    def closure(states: frozenset[int]) -> frozenset[int]:
        out = set(states)
        frontier = set(states)
        while frontier:
            frontier = {q for x in hidden for q in step(a, frontier, x)} - out
            out |= frontier
        return frozenset(out)

    current = closure(frozenset(a.initial))
    for x in word:
        current = closure(step(a, current, x))
    return current


@st.composite
def projection_cases(draw: st.DrawFn) -> tuple[Automaton, tuple[str, ...]]:
    a = draw(event_automata(alphabet=draw(event_alphabets(max_events=3)), max_states=4,
                            max_edges=9, max_initial=2, deterministic=None))
    names = a.alphabet.names
    local = draw(st.lists(st.sampled_from(names), min_size=1, max_size=len(names), unique=True))
    return a, tuple(local)


@SETTINGS
@given(projection_cases())
def test_projection_language_is_projected_language(case: tuple[Automaton, tuple[str, ...]]) -> None:
    a, local = case
    p = project(a, local)
    assert p.alphabet.names == local and p.is_deterministic
    assert project(LTS.from_automaton(a), local).edges == p.edges
    lang, marked = languages(p, K)
    for w in all_words(local, K):
        reach = projected_states(a, w, local)
        assert (w in lang) == bool(reach)
        assert (w in marked) == any(a.state_marks[q] & 1 for q in reach)
    # And directly from the strings of a: p(L) ⊆ L(P), p(L_m) ⊆ L_m(P).
    la, lma = languages(a, K)
    assert {project_word(w, local) for w in la} <= languages(p, K)[0]
    assert {project_word(w, local) for w in lma} <= languages(p, K)[1]


@SETTINGS
@given(projection_cases())
def test_epsilon_projection_has_the_projected_languages(
    case: tuple[Automaton, tuple[str, ...]],
) -> None:
    a, local = case
    e = epsilon_projection(a, local)
    p = project(a, local)
    raw = epsilon_projection_lts(a, local)
    checked = LTS.from_arrays(raw.events, raw.num_states, raw.initial, raw.marked, raw.src,
                              raw.event, raw.dst)  # sorts and deduplicates
    assert all((getattr(raw, f) == getattr(checked, f)).all() for f in ("src", "event", "dst"))
    assert e.num_states == a.num_states and e.initial == a.initial
    assert languages(e, K) == languages(p, K)
    # x --σ--> y iff y ∈ δ(ε-closure(x), σ); x marked iff its ε-closure holds a marked state.
    for x in range(a.num_states):
        closure = projected_states(a.replace(initial=(x,)), (), local)
        assert bool(e.state_marks[x]) == any(a.state_marks[q] & 1 for q in closure)
        for sigma in local:
            got = {d.dst for d in e.out[x] if d.label & e.alphabet.atom(sigma)}
            assert got == set(step(a, closure, sigma))


@SETTINGS
@given(projection_cases())
def test_epsilon_component_quotient_is_bisimilar_to_the_epsilon_projection(
    case: tuple[Automaton, tuple[str, ...]],
) -> None:
    a, local = case
    full = epsilon_projection(a, local)
    small, comp = epsilon_closure_quotient(a, local)
    assert small.num_states == len(set(comp.tolist())) <= a.num_states
    assert bisimilar(full, small.to_automaton()).holds
    # Each state of a is bisimilar to its component in the quotient.
    for x in range(a.num_states):
        rooted = small.to_automaton().replace(initial=(int(comp[x]),))
        assert bisimilar(full.replace(initial=(x,)), rooted).holds


def test_epsilon_component_quotient_respects_its_transition_limit() -> None:
    a = counterexample()
    with pytest.raises(LimitError, match="ε-closure projection"):
        epsilon_closure_quotient(a, ["a", "b"], max_transitions=0)


def test_projection_errors_name_the_events() -> None:
    a = counterexample()
    with pytest.raises(AutomatonError, match=r"\['z'\] are not in the automaton's alphabet"):
        project(a, ["a", "z"])
    with pytest.raises(AutomatonError, match="empty"):
        project(a, [])
    with pytest.raises(AutomatonError, match="repeated"):
        epsilon_projection(a, ["a", "a"])
    with pytest.raises(AutomatonError, match="string"):
        project(a, "ab")


def test_counterexample_of_the_design_note() -> None:
    a = counterexample()
    p1, p2 = project(a, ["a", "b"]), project(a, ["a", "c"])
    assert p1.state_names == ("{q0}", "{q1, q2}", "{q1}")
    # With determinised projections the task is the composition of its projections ...
    c = compose([minimize(p1), minimize(p2)])
    assert bisimilar(a, c).holds and shortest_difference(c, a) is None
    # ... and with the ε-closure projections too (each is deterministic here).
    e1 = epsilon_projection(a, ["a", "b"])
    assert {(d.src, d.dst) for d in e1.edges} == {(0, 2), (0, 1), (2, 0)}
    assert bisimilar(a, compose([e1, epsilon_projection(a, ["a", "c"])])).holds
    # The merged quotient of R1 (q2 and q1 joined by the ε-move c) allows b·a.
    ab = Events(("a", "b"))
    merged = Automaton(alphabet=ab, num_states=2, initial=(0,),
                       edges=(Edge(0, 1, 1), Edge(1, 1, 0), Edge(0, 2, 1)),
                       state_marks=(1, 1), semantics="finite")
    bad = compose([merged, minimize(p2)])
    assert shortest_difference(bad, a) == ("b", "a")
    r = bisimilar(a, bad)
    assert not r.holds and r.distinguishing == ("b", "a")


# Language inclusion -------------------------------------------------------------------


@SETTINGS
@given(st.data())
def test_shortest_difference_is_shortest(data: st.DataObject) -> None:
    ab = data.draw(event_alphabets(max_events=2))
    a = data.draw(event_automata(alphabet=ab, max_states=3, max_edges=6, max_initial=2))
    b = data.draw(event_automata(alphabet=data.draw(event_alphabets(max_events=2)), max_states=3,
                                 max_edges=6, max_initial=2, deterministic=None))
    marked = data.draw(st.booleans())
    names = tuple(dict.fromkeys(a.alphabet.names + b.alphabet.names))
    got = shortest_difference(a, b, marked=marked)
    j = 1 if marked else 0
    bound = 6
    witnesses = [w for w in all_words(names, bound) if run(a, w)[j] and not run(b, w)[j]]
    if got is None:
        assert not witnesses
    else:
        assert run(a, got)[j] and not run(b, got)[j]
        assert all(len(w) >= len(got) for w in witnesses)
        assert len(got) > bound or witnesses
