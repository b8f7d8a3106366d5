"""Hypothesis strategies for small random event automata, and brute-force oracles.

Everything is drawn directly (``st.composite``), never filtered.  Event automata
are finite-word :class:`~ltlkit.automata.automaton.Automaton` values over an
:class:`~ltlkit.automata.alphabet.Events` alphabet; nondeterministic ones come from the
shared :func:`tests.automaton_strategies.automata`, deterministic ones are drawn
here (one optional target per state and event, edges sometimes merged into
multi-event labels).

The oracles below compute languages by explicit simulation over strings, as the
definitions read, so the tests can compare each algorithm with its definition.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from itertools import product

from hypothesis import strategies as st

from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton, Edge
from tests.automaton_strategies import automata

__all__ = [
    "EVENT_POOL",
    "event_alphabets",
    "event_automata",
    "deterministic_event_automata",
    "event_automaton_families",
    "Word",
    "step",
    "run",
    "languages",
    "all_words",
    "project_word",
]

#: Event names the strategies draw from.
EVENT_POOL = ("a", "b", "c", "d")

Word = tuple[str, ...]


@st.composite
def event_alphabets(draw: st.DrawFn, *, min_events: int = 1, max_events: int = 3) -> Events:
    """An event alphabet of ``min_events..max_events`` names from :data:`EVENT_POOL`."""
    names = draw(
        st.lists(st.sampled_from(EVENT_POOL), min_size=min_events, max_size=max_events,
                 unique=True)
    )
    return Events(tuple(names))


@st.composite
def event_automata(
    draw: st.DrawFn,
    *,
    alphabet: Events | None = None,
    max_states: int = 4,
    max_edges: int = 8,
    max_initial: int = 1,
    deterministic: bool | None = False,
) -> Automaton:
    """A random finite-word event automaton (``deterministic=None``: either kind)."""
    ab = alphabet if alphabet is not None else draw(event_alphabets())
    det = draw(st.booleans()) if deterministic is None else deterministic
    if det:
        return draw(deterministic_event_automata(alphabet=ab, max_states=max_states))
    return draw(
        automata(alphabet_kind="events", semantics="finite", alphabet=ab, max_states=max_states,
                 max_edges=max_edges, max_initial=max_initial)
    )


@st.composite
def deterministic_event_automata(
    draw: st.DrawFn,
    *,
    alphabet: Events | None = None,
    max_states: int = 4,
    min_states: int = 1,
) -> Automaton:
    """A random deterministic (possibly partial) event automaton with one initial state."""
    ab = alphabet if alphabet is not None else draw(event_alphabets())
    n = draw(st.integers(min_states, max_states))
    target = st.one_of(st.none(), st.integers(0, n - 1))
    labels: dict[tuple[int, int], int] = {}
    for q in range(n):
        for e in range(len(ab.names)):
            d = draw(target)
            if d is not None:
                labels[q, d] = labels.get((q, d), 0) | 1 << e
    if draw(st.booleans()):
        edges = tuple(Edge(q, label, d) for (q, d), label in labels.items())
    else:  # one event per edge
        edges = tuple(
            Edge(q, 1 << e, d) for (q, d), label in labels.items() for e in range(len(ab.names))
            if label >> e & 1
        )
    marks = tuple(draw(st.lists(st.integers(0, 1), min_size=n, max_size=n)))
    return Automaton(alphabet=ab, num_states=n, initial=(0,), edges=edges, state_marks=marks,
                     semantics="finite")


@st.composite
def event_automaton_families(
    draw: st.DrawFn,
    *,
    min_size: int = 2,
    max_size: int = 3,
    max_states: int = 3,
    deterministic: bool | None = None,
) -> list[Automaton]:
    """2-3 event automata over overlapping alphabets (components of a composition)."""
    k = draw(st.integers(min_size, max_size))
    return [
        draw(event_automata(alphabet=draw(event_alphabets(max_events=3)), max_states=max_states,
                            max_edges=6, max_initial=2, deterministic=deterministic))
        for _ in range(k)
    ]


# Brute-force oracles --------------------------------------------------------------


def step(aut: Automaton, states: Iterable[int], event: str) -> frozenset[int]:
    """The states reached from ``states`` by one ``event`` (none if not in the alphabet)."""
    if event not in aut.alphabet.index:
        return frozenset()
    bit = aut.alphabet.atom(event)
    return frozenset(e.dst for q in states for e in aut.out[q] if e.label & bit)


def run(aut: Automaton, word: Sequence[str]) -> tuple[bool, bool]:
    """``(word ∈ L(aut), word ∈ L_m(aut))`` by simulating the set of current states."""
    current = frozenset(aut.initial)
    for event in word:
        current = step(aut, current, event)
    return bool(current), any(aut.state_marks[q] & 1 for q in current)


def languages(
    aut: Automaton, k: int, events: Sequence[str] | None = None
) -> tuple[set[Word], set[Word]]:
    """``(L, L_m)`` restricted to strings of length ≤ k, by depth-first simulation."""
    names = tuple(events) if events is not None else aut.alphabet.names
    lang: set[Word] = set()
    marked: set[Word] = set()
    stack: list[tuple[Word, frozenset[int]]] = []
    if aut.initial:
        stack.append(((), frozenset(aut.initial)))
    while stack:
        word, current = stack.pop()
        lang.add(word)
        if any(aut.state_marks[q] & 1 for q in current):
            marked.add(word)
        if len(word) < k:
            for event in names:
                nxt = step(aut, current, event)
                if nxt:
                    stack.append(((*word, event), nxt))
    return lang, marked


def all_words(events: Sequence[str], k: int) -> list[Word]:
    """Every string over ``events`` of length ≤ k, shortest first."""
    return [w for j in range(k + 1) for w in product(events, repeat=j)]


def project_word(word: Sequence[str], events: Iterable[str]) -> Word:
    """p_i: erase the events outside ``events``."""
    keep = set(events)
    return tuple(x for x in word if x in keep)
