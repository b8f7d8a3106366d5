"""A compact array view of an event automaton, for the fast algorithms of the algebra.

An *event automaton* is an :class:`~ltlkit.automata.automaton.Automaton` over an
:class:`~ltlkit.automata.alphabet.Events` alphabet with ``semantics="finite"``; state ``q``
is *marked* when ``state_marks[q] & 1``.  Its edges may carry sets of events;
:class:`LTS` splits them into one transition per event and stores the
transitions as three parallel integer arrays ``src``, ``event``, ``dst``, sorted
by ``(src, event, dst)`` and without duplicates, so that no algorithm of the
algebra creates a Python object per transition.

References
----------
A. Valmari, "Simple bisimilarity minimization in O(m log n) time",
Fundamenta Informaticae 105(3), 2010 (the labelled-transition layout).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import cached_property, partial
from itertools import chain, repeat

import numpy as np
import numpy.typing as npt

from ltlkit.automata.alphabet import Alphabet, Events
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.errors import AutomatonError

__all__ = [
    "LTS",
    "IntArray",
    "as_lts",
    "events_alphabet_union",
    "require_event_automaton",
    "subset_name",
    "make_edges",
]

IntArray = npt.NDArray[np.int64]

#: Subsets with more members than this are named by their first members and a count.
MAX_NAMED_MEMBERS = 6


def require_event_automaton(aut: Automaton, what: str = "this operation") -> Events:
    """The alphabet of ``aut`` if it is an event automaton, else an :class:`AutomatonError`."""
    if not isinstance(aut.alphabet, Events):
        raise AutomatonError(
            f"{what} needs an automaton over events, not a {aut.alphabet.kind} alphabet"
        )
    if aut.semantics != "finite":
        raise AutomatonError(
            f"{what} needs finite-word semantics (marked states); read a state-based "
            "Büchi automaton as marked with aut.replace(semantics='finite')"
        )
    return aut.alphabet


def as_lts(aut: Automaton | LTS, what: str = "this operation") -> LTS:
    """``aut`` itself if it is an :class:`LTS`, else its array view (checked)."""
    if isinstance(aut, LTS):
        return aut
    require_event_automaton(aut, what)
    return LTS.from_automaton(aut)


def events_alphabet_union(alphabets: Iterable[Alphabet]) -> Events:
    """The events of all ``alphabets`` in order of first appearance.

    >>> events_alphabet_union([Events(("a", "b")), Events(("c", "a"))]).names
    ('a', 'b', 'c')
    """
    names: dict[str, None] = {}
    for ab in alphabets:
        if not isinstance(ab, Events):
            raise AutomatonError(f"expected an event alphabet, got a {ab.kind} one")
        names.update(dict.fromkeys(ab.names))
    if not names:
        raise AutomatonError("the union of no alphabets has no events")
    return Events(tuple(names))


def subset_name(
    members: Sequence[int], label: Sequence[str] | None, *, total: int | None = None
) -> str:
    """``{q0, q2}`` for a set of states (long sets abbreviated: ``{q0, q1, …+40}``).

    ``members`` are sorted; ``total`` is the set's size when ``members`` holds
    only its first few."""
    size = len(members) if total is None else total
    names = [label[q] if label is not None else str(q) for q in members[:MAX_NAMED_MEMBERS]]
    if size > MAX_NAMED_MEMBERS:
        names.append(f"…+{size - MAX_NAMED_MEMBERS}")
    return "{" + ", ".join(names) + "}"


def _split_labels(edges: Sequence[Edge], num_events: int) -> tuple[IntArray, IntArray, IntArray]:
    """``(src, event, dst)`` arrays with one entry per event of each edge's label."""
    m = len(edges)
    if num_events < 63 and m:
        flat = np.fromiter(chain.from_iterable(edges), dtype=np.int64, count=4 * m)
        table = flat.reshape(m, 4)
        src, label, dst = table[:, 0], table[:, 1], table[:, 2]
        if not np.any(label & (label - 1)):  # one event per edge: its bit's position
            return src, np.log2(label).astype(np.int64), dst
        parts = [np.flatnonzero((label >> e) & 1) for e in range(num_events)]
        where = np.concatenate(parts)
        event = np.repeat(np.arange(num_events, dtype=np.int64), [len(p) for p in parts])
        return src[where], event, dst[where]
    s: list[int] = []
    ev: list[int] = []
    d: list[int] = []
    for e in edges:
        bits_left = e.label
        while bits_left:
            low = bits_left & -bits_left  # type: ignore[operator]
            s.append(e.src)
            ev.append(low.bit_length() - 1)
            d.append(e.dst)
            bits_left ^= low  # type: ignore[operator]
    return (np.asarray(s, dtype=np.int64), np.asarray(ev, dtype=np.int64),
            np.asarray(d, dtype=np.int64))


def make_edges(src: Sequence[int], label: Sequence[int], dst: Sequence[int]) -> tuple[Edge, ...]:
    """Unmarked edges from three equally long sequences (built without per-edge
    argument parsing: the fields are already plain ints)."""
    zeros = repeat(0, len(src))
    return tuple(map(partial(tuple.__new__, Edge), zip(src, label, dst, zeros, strict=True)))


def _sorted_unique(
    s: IntArray, e: IntArray, d: IntArray, n: int, k: int
) -> tuple[IntArray, IntArray, IntArray]:
    """Transitions sorted by (src, event, dst), duplicates dropped (no work if already so)."""
    if n * n * max(k, 1) < 2**62:
        key = (s * k + e) * n + d
        step = key[1:] - key[:-1]
        if bool((step > 0).all()):
            return s, e, d
        order = np.argsort(key, kind="stable")
        key = key[order]
        keep = np.ones(len(key), dtype=bool)
        keep[1:] = key[1:] != key[:-1]
        order = order[keep]
    else:
        order = np.lexsort((d, e, s))
        keep = np.ones(len(order), dtype=bool)
        so, eo, do = s[order], e[order], d[order]
        keep[1:] = (so[1:] != so[:-1]) | (eo[1:] != eo[:-1]) | (do[1:] != do[:-1])
        order = order[keep]
    return s[order], e[order], d[order]


def _frozen(a: npt.ArrayLike) -> IntArray:
    out = np.array(a, dtype=np.int64)
    out.flags.writeable = False
    return out


@dataclass(frozen=True, eq=False)
class LTS:
    """An event automaton as sorted transition arrays (see the module doc).

    Attributes
    ----------
    events:
        Event names; transition ``t`` fires ``events[event[t]]``.
    num_states:
        States are ``0..num_states-1``.
    initial:
        Initial states (an NFA may have several).
    marked:
        Boolean array, ``marked[q]`` iff ``q`` is marked.
    src, event, dst:
        The transitions, sorted by ``(src, event, dst)``, no duplicates.
    state_names, name:
        As in :class:`~ltlkit.automata.automaton.Automaton`.
    """

    events: tuple[str, ...]
    num_states: int
    initial: tuple[int, ...]
    marked: npt.NDArray[np.bool_]
    src: IntArray
    event: IntArray
    dst: IntArray
    state_names: tuple[str, ...] | None = None
    name: str | None = None

    # Construction --------------------------------------------------------------

    @classmethod
    def from_arrays(
        cls,
        events: Sequence[str],
        num_states: int,
        initial: Iterable[int],
        marked: npt.ArrayLike,
        src: npt.ArrayLike,
        event: npt.ArrayLike,
        dst: npt.ArrayLike,
        *,
        state_names: Sequence[str] | None = None,
        name: str | None = None,
    ) -> LTS:
        """Validate, sort and deduplicate transitions given as three integer sequences."""
        s, e, d = (np.asarray(x, dtype=np.int64).reshape(-1) for x in (src, event, dst))
        if not len(s) == len(e) == len(d):
            raise AutomatonError("src, event and dst must have the same length")
        mk = np.array(marked, dtype=bool).reshape(-1)
        if mk.shape != (num_states,):
            raise AutomatonError(f"{mk.shape[0]} marks for {num_states} states")
        init = tuple(dict.fromkeys(int(q) for q in initial))
        for q in init:
            if not 0 <= q < num_states:
                raise AutomatonError(f"initial state {q} is not a state (0..{num_states - 1})")
        if len(s) and (
            min(s.min(), d.min()) < 0 or max(s.max(), d.max()) >= num_states
        ):
            raise AutomatonError(f"a transition names a state outside 0..{num_states - 1}")
        if len(e) and (e.min() < 0 or e.max() >= len(events)):
            raise AutomatonError(f"a transition names an event outside 0..{len(events) - 1}")
        if len(s) > 1:
            s, e, d = _sorted_unique(s, e, d, num_states, len(events))
        mk.flags.writeable = False
        names = tuple(state_names) if state_names is not None else None
        if names is not None and len(names) != num_states:
            raise AutomatonError(f"{len(names)} state names for {num_states} states")
        return cls(
            events=tuple(events),
            num_states=num_states,
            initial=init,
            marked=mk,
            src=_frozen(s),
            event=_frozen(e),
            dst=_frozen(d),
            state_names=names,
            name=name,
        )

    @classmethod
    def trusted(
        cls,
        events: Sequence[str],
        num_states: int,
        initial: tuple[int, ...],
        marked: npt.NDArray[np.bool_],
        src: IntArray,
        event: IntArray,
        dst: IntArray,
        *,
        state_names: tuple[str, ...] | None = None,
        name: str | None = None,
    ) -> LTS:
        """An LTS from arrays already valid, sorted and unique (no checks: internal use)."""
        for a in (marked, src, event, dst):
            a.flags.writeable = False
        return cls(tuple(events), num_states, initial, marked, src, event, dst, state_names, name)

    @classmethod
    def from_automaton(cls, aut: Automaton, events: Sequence[str] | None = None) -> LTS:
        """The transitions of an event automaton, one per event of each edge label.

        ``events`` (a superset of the automaton's events, in any order) renumbers the
        events onto a larger alphabet, e.g. the union of several automata's.
        """
        ab = require_event_automaton(aut)
        if events is None:
            events = ab.names
            remap: list[int] | None = None
        else:
            where = {name: i for i, name in enumerate(events)}
            missing = [x for x in ab.names if x not in where]
            if missing:
                raise AutomatonError(f"events {missing} are not in the alphabet {list(events)}")
            remap = [where[x] for x in ab.names]
            if remap == list(range(len(remap))):
                remap = None
        src, ev_arr, dst = _split_labels(aut.edges, len(ab.names))
        if remap is not None and len(ev_arr):
            ev_arr = np.asarray(remap, dtype=np.int64)[ev_arr]
        return cls.from_arrays(
            events,
            aut.num_states,
            aut.initial,
            np.asarray([m & 1 for m in aut.state_marks], dtype=bool),
            src,
            ev_arr,
            dst,
            state_names=aut.state_names,
            name=aut.name,
        )

    def to_automaton(self, *, merge_labels: bool = False) -> Automaton:
        """The :class:`~ltlkit.automata.automaton.Automaton`: one event per edge, or with
        ``merge_labels`` one edge per (source, target) labelled with all their events."""
        if merge_labels and self.num_transitions and len(self.events) < 63:
            # Transitions are sorted by (src, event, dst): regroup by (src, dst).
            order = np.lexsort((self.dst, self.src))
            s, d = self.src[order], self.dst[order]
            bit = np.left_shift(np.int64(1), self.event[order])
            first = np.ones(len(s), dtype=bool)
            first[1:] = (s[1:] != s[:-1]) | (d[1:] != d[:-1])
            at = np.flatnonzero(first)
            labels = np.bitwise_or.reduceat(bit, at)
            edges = make_edges(s[at].tolist(), labels.tolist(), d[at].tolist())
        else:
            if len(self.events) < 63:
                flat = np.left_shift(np.int64(1), self.event).tolist()
            else:
                flat = [1 << e for e in self.event.tolist()]
            edges = make_edges(self.src.tolist(), flat, self.dst.tolist())
        return Automaton(
            alphabet=Events(self.events),
            num_states=self.num_states,
            initial=self.initial,
            edges=edges,
            state_marks=tuple(int(x) for x in self.marked.tolist()),
            semantics="finite",
            state_names=self.state_names,
            name=self.name,
        )

    # Views ---------------------------------------------------------------------

    @property
    def num_transitions(self) -> int:
        """Number of (state, event, state) transitions."""
        return len(self.src)

    @cached_property
    def out_start(self) -> IntArray:
        """CSR offsets: the transitions of ``q`` are ``out_start[q]:out_start[q+1]``."""
        return _frozen(np.searchsorted(self.src, np.arange(self.num_states + 1)))

    @cached_property
    def is_deterministic(self) -> bool:
        """At most one initial state and at most one successor per (state, event)."""
        if len(self.initial) > 1:
            return False
        if self.num_transitions < 2:
            return True
        same = (self.src[1:] == self.src[:-1]) & (self.event[1:] == self.event[:-1])
        return not bool(same.any())

    def state_label(self, q: int) -> str:
        """The state's name for people (its index when unnamed)."""
        return self.state_names[q] if self.state_names is not None else str(q)

    def successor_lists(self) -> list[dict[int, list[int]]]:
        """For each state, ``{event: [successors]}`` (Python objects: for small inputs)."""
        out: list[dict[int, list[int]]] = [{} for _ in range(self.num_states)]
        for s, e, d in zip(self.src.tolist(), self.event.tolist(), self.dst.tolist(), strict=True):
            out[s].setdefault(e, []).append(d)
        return out

    def relabel(self, events: Sequence[str]) -> LTS:
        """The same automaton over ``events`` (a superset of its events, any order)."""
        if tuple(events) == self.events:
            return self
        where = {name: i for i, name in enumerate(events)}
        missing = [x for x in self.events if x not in where]
        if missing:
            raise AutomatonError(f"events {missing} are not in the alphabet {list(events)}")
        remap = np.asarray([where[x] for x in self.events], dtype=np.int64)
        return LTS.from_arrays(
            events,
            self.num_states,
            self.initial,
            self.marked,
            self.src,
            remap[self.event] if self.num_transitions else self.event,
            self.dst,
            state_names=self.state_names,
            name=self.name,
        )
