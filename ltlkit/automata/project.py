"""Natural projection of event automata onto a set of events.

The string projection p_i : E* → E_i* erases the events outside E_i.  For an
automaton A, :func:`project` builds the *observer* P_i(A): events outside E_i
become ε, ε-closures are taken and the result is determinised by subset
construction, so that L(P_i(A)) = p_i(L(A)) and L_m(P_i(A)) = p_i(L_m(A))
(Cassandras & Lafortune, *Introduction to Discrete Event Systems*, 2nd ed.,
§2.5.2; Wonham & Cai, *Supervisory Control of Discrete-Event Systems*, 2019,
§3.3).  :func:`epsilon_projection` keeps the ε-closure automaton on the states
of A, nondeterministic, for the local-determinism condition DC4 of Karimadini &
Lin (see the decomposition note).
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from ltlkit.automata.automaton import Automaton
from ltlkit.automata.determinize import condensed_epsilon_graph, subset_construction
from ltlkit.automata.lts import LTS, IntArray, as_lts
from ltlkit.errors import AutomatonError, LimitError

__all__ = [
    "project",
    "epsilon_projection",
    "epsilon_projection_lts",
    "epsilon_closure_quotient",
    "local_events",
]


def local_events(lts: LTS, events: Iterable[str]) -> tuple[str, ...]:
    """``events`` as a tuple, checked: non-empty, no repeats, all events of ``lts``."""
    if isinstance(events, str):
        raise AutomatonError(f"expected a sequence of event names, got the string {events!r}")
    names = tuple(events)
    if not names:
        raise AutomatonError("cannot project onto an empty set of events")
    repeated = sorted({x for x in names if names.count(x) > 1})
    if repeated:
        raise AutomatonError(f"events {repeated} are repeated in the projection's event set")
    known = set(lts.events)
    missing = [x for x in names if x not in known]
    if missing:
        raise AutomatonError(
            f"events {missing} are not in the automaton's alphabet {list(lts.events)}"
        )
    return names


def project(
    aut: Automaton | LTS, events: Iterable[str], *, max_states: int | None = None
) -> Automaton:
    """The natural projection P_i(aut) onto ``events``: deterministic, reachable subsets only.

    Parameters
    ----------
    aut:
        An event automaton (nondeterministic allowed), or its :class:`LTS` view
        (convert once when projecting one automaton onto several event sets).
    events:
        E_i, in the order the result's alphabet takes; each must be an event of
        ``aut`` (else :class:`~ltlkit.errors.AutomatonError` naming the strays).
    max_states:
        Raise :class:`~ltlkit.errors.LimitError` beyond this many subsets.

    Returns
    -------
    Automaton
        Over ``Events(events)``: states are the reachable ε-closed subsets of
        ``aut``'s states (named ``{q0, q2}``), a subset marked iff it holds a marked
        state.  L = p_i(L(aut)), L_m = p_i(L_m(aut)).  Not minimised (use
        :func:`~ltlkit.automata.minimize.minimize`).

    Examples
    --------
    >>> from ltlkit.automata.alphabet import Events
    >>> from ltlkit.automata.automaton import Edge
    >>> a = Automaton(alphabet=Events(("a", "b")), num_states=3, initial=(0,),
    ...               edges=(Edge(0, 0b10, 1), Edge(1, 0b01, 2)), state_marks=(0, 0, 1),
    ...               semantics="finite")
    >>> p = project(a, ["a"])
    >>> p.alphabet.names, p.state_names, p.edges
    (('a',), ('{0, 1}', '{2}'), (Edge(src=0, label=1, dst=1, marks=0),))
    """
    lts = as_lts(aut, "project()")
    names = local_events(lts, events)
    where = {x: i for i, x in enumerate(names)}
    new_event = [where.get(x, -1) for x in lts.events]
    return subset_construction(lts, new_event, names, max_states=max_states)


def epsilon_projection(aut: Automaton | LTS, events: Iterable[str]) -> Automaton:
    """The ε-closure projection of ``aut`` onto ``events``, on the states of ``aut``.

    ``x --e--> y`` iff ``e ∈ events`` and ``y ∈ δ(ε-closure(x), e)``, where the
    ε-closure follows the events outside ``events``.  The same initial states, state
    count and names as ``aut``; one edge per (source, target), labelled with all
    its events (the edges can be many).

    Marking follows the subset reading: ``x`` is marked iff its ε-closure holds a
    marked state (so a state that can silently finish counts as finished).  With
    this choice the result has exactly the languages of :func:`project`:
    L = p_i(L(aut)) and L_m = p_i(L_m(aut)); determinising it gives the observer.
    It is the automaton on which the decomposition note states DC4 (two
    e-successors of a state must have the same future).

    See :func:`epsilon_projection_lts` for the same automaton as arrays (no edge
    objects), which :func:`~ltlkit.automata.bisimulation.bisimulation_classes` and
    :func:`~ltlkit.automata.bisimulation.quotient` accept directly.
    """
    return epsilon_projection_lts(aut, events).to_automaton(merge_labels=True)


def epsilon_projection_lts(aut: Automaton | LTS, events: Iterable[str]) -> LTS:
    """:func:`epsilon_projection` as an :class:`~ltlkit.automata.lts.LTS`.

    Notes
    -----
    States of one strongly connected component of the ε-graph share their
    closure and successors, computed once per component (:func:`_closure_posts`).
    The result can have up to n² transitions per event; time is proportional to
    the closures' sizes and out-degrees plus the transitions produced.
    :func:`epsilon_closure_quotient` gives the same futures without them.
    """
    lts = as_lts(aut, "epsilon_projection()")
    names = local_events(lts, events)
    n = lts.num_states
    if n == 0:
        return LTS.from_arrays(names, 0, (), [], [], [], [], state_names=lts.state_names,
                               name=lts.name)
    comp, posts, marks = _closure_posts(lts, names, to_components=False)
    rows = [posts[c] for c in comp.tolist()]
    # State by state, each row already sorted by (event, target): sorted and unique.
    return LTS.trusted(
        names, n, lts.initial, np.asarray(marks, dtype=bool)[comp],
        np.repeat(np.arange(n, dtype=np.int64), [len(r) for r in rows]),
        np.asarray([e for r in rows for e, _ in r], dtype=np.int64),
        np.asarray([y for r in rows for _, y in r], dtype=np.int64),
        state_names=lts.state_names, name=lts.name,
    )


def epsilon_closure_quotient(
    aut: Automaton | LTS, events: Iterable[str], *, max_transitions: int | None = None
) -> tuple[LTS, IntArray]:
    """The ε-closure projection with each strongly connected component of the ε-graph
    collapsed to one state: ``(lts, component of each state of aut)``.

    States of one ε-component have one ε-closure, hence the same successors and
    marking in :func:`epsilon_projection`: they are bisimilar there.  So this
    quotient has the same bisimulation quotient and the same futures as the
    ε-closure projection, and DC4 holds on one iff it holds on the other, while
    it never lists the up to n² transitions of the full projection: it has one
    transition per (component, event, target component).  A component is named
    after its smallest state and is marked iff its ε-closure holds a marked state.

    Raises
    ------
    LimitError
        When the quotient's transitions plus its closures' members exceed
        ``max_transitions`` (a long acyclic ε-path makes them quadratic).
    """
    lts = as_lts(aut, "epsilon_closure_quotient()")
    names = local_events(lts, events)
    comp, posts, marks = _closure_posts(lts, names, to_components=True,
                                        max_work=max_transitions)
    k = len(posts)
    representative = np.full(k, lts.num_states, dtype=np.int64)
    np.minimum.at(representative, comp, np.arange(lts.num_states, dtype=np.int64))
    src = np.repeat(np.arange(k, dtype=np.int64), [len(r) for r in posts])
    ev = np.asarray([e for r in posts for e, _ in r], dtype=np.int64)
    dst = np.asarray([d for r in posts for _, d in r], dtype=np.int64)
    state_names = tuple(lts.state_label(int(q)) for q in representative.tolist())
    initial = tuple(dict.fromkeys(int(comp[q]) for q in lts.initial))
    quotient = LTS.trusted(names, k, initial, np.asarray(marks, dtype=bool), src, ev, dst,
                           state_names=state_names, name=lts.name)
    return quotient, comp


def _closure_posts(
    lts: LTS, names: tuple[str, ...], *, to_components: bool, max_work: int | None = None
) -> tuple[IntArray, list[list[tuple[int, int]]], list[bool]]:
    """The one ε-closure search of the projections, per ε-component.

    Returns the component of each state and, per component C, the sorted
    observable moves ``(event, target)`` of C's ε-closure (targets as states, or
    ``to_components`` as their components) and whether that closure is marked.
    ``max_work`` bounds the closures' members plus the moves (LimitError).
    """
    where = {x: i for i, x in enumerate(names)}
    new_event = [where.get(x, -1) for x in lts.events]
    k, comp, eps, obs = condensed_epsilon_graph(lts, new_event, to_components=to_components)
    marked_c = np.zeros(k, dtype=bool)
    marked_c[comp[lts.marked]] = True
    posts: list[list[tuple[int, int]]] = []
    marks: list[bool] = []
    work = 0
    for c in range(k):
        closure = {c}
        stack = [c]
        while stack:
            for d in eps[stack.pop()]:
                if d not in closure:
                    closure.add(d)
                    stack.append(d)
            if max_work is not None and work + len(closure) > max_work:
                break
        post = sorted({move for d in closure for move in obs[d]})
        work += len(post) + len(closure)
        if max_work is not None and work > max_work:
            raise LimitError(
                f"the ε-closure projection onto {list(names)} needs more than "
                f"{max_work} transitions and closure members between its ε-components"
            )
        marks.append(bool(marked_c[list(closure)].any()))
        posts.append(post)
    return comp, posts, marks
