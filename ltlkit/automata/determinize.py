"""Subset construction for finite-word event automata, with optional ε-events.

Rabin & Scott, "Finite automata and their decision problems", IBM J. Res. Dev.
3(2), 1959.  Only the subsets reachable from the initial one are built.  The
ε-variant (events read as ε are erased) is the observer of discrete-event
systems theory, used by :func:`ltlkit.automata.project.project`.
"""

from __future__ import annotations

import heapq
from collections.abc import Callable, Sequence
from itertools import chain

import numpy as np
import numpy.typing as npt
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components

from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton
from ltlkit.automata.lts import (
    LTS,
    MAX_NAMED_MEMBERS,
    IntArray,
    as_lts,
    make_edges,
    subset_name,
)
from ltlkit.errors import LimitError

__all__ = [
    "determinize",
    "subset_construction",
    "epsilon_components",
    "condensed_epsilon_graph",
]


def epsilon_components(lts: LTS, hidden: npt.NDArray[np.bool_]) -> tuple[int, IntArray]:
    """Strongly connected components of the graph of the ``hidden`` (ε) transitions:
    ``(count, component of each state)``; states of one component have one ε-closure."""
    n = lts.num_states
    if n == 0 or not hidden.any():
        return n, np.arange(n, dtype=np.int64)
    graph = csr_matrix((np.ones(int(hidden.sum())), (lts.src[hidden], lts.dst[hidden])),
                       shape=(n, n))
    count, comp = connected_components(graph, directed=True, connection="strong")
    return int(count), comp.astype(np.int64)


def condensed_epsilon_graph(
    lts: LTS, new_event: Sequence[int], *, to_components: bool = True
) -> tuple[int, IntArray, list[list[int]], list[list[tuple[int, int]]]]:
    """The ε-graph of ``lts`` condensed to its strongly connected components.

    ``new_event[e]`` is what event ``e`` becomes (``-1``: ε).  Returns
    ``(k, component of each state, ε-successors of each component, observable
    moves (event, target) of each component)``, the moves' targets as components
    or, without ``to_components``, as states; each list sorted and unique.
    """
    remap = np.asarray(new_event, dtype=np.int64)
    mapped = remap[lts.event] if lts.num_transitions else lts.event
    hidden = mapped < 0
    k, comp = epsilon_components(lts, hidden)
    cs, cd = comp[lts.src], comp[lts.dst]
    eps: list[list[int]] = [[] for _ in range(k)]
    sel = hidden & (cs != cd)
    if sel.any():
        pairs = np.unique(np.stack((cs[sel], cd[sel])), axis=1)
        for a, b in zip(pairs[0].tolist(), pairs[1].tolist(), strict=True):
            eps[a].append(b)
    obs: list[list[tuple[int, int]]] = [[] for _ in range(k)]
    if (~hidden).any():
        targets = cd if to_components else lts.dst
        moves = np.unique(np.stack((cs[~hidden], mapped[~hidden], targets[~hidden])), axis=1)
        for a, e, b in zip(*(row.tolist() for row in moves), strict=True):
            obs[a].append((e, b))
    return k, comp, eps, obs


def subset_construction(
    lts: LTS,
    new_event: Sequence[int],
    events: Sequence[str],
    *,
    max_states: int | None = None,
    prune: Callable[[frozenset[int]], frozenset[int]] | None = None,
) -> Automaton:
    """The deterministic automaton of the reachable ε-closed subsets of ``lts``.

    ``new_event[e]`` is the index in ``events`` that event ``e`` of ``lts`` becomes,
    or ``-1`` when it becomes ε.  A subset is marked iff it holds a marked state;
    the empty subset is never a state.  ``prune`` (only without ε) maps each subset
    of states to a non-empty subset with the same language, for example by dropping
    the members another member simulates.  States are named ``{q0, q2}`` (long subsets
    abbreviated), in BFS order; one event per edge.

    An ε-closed subset is a union of strongly connected components of the ε-graph,
    so subsets are handled as sets of components and closed in the condensed,
    acyclic ε-graph.  Time O(Σ_S (|S| + out(S) + closure work)) over the reachable
    subsets S, counted in components: exponential at worst, as it must be.
    """
    k, comp, eps, obs = condensed_epsilon_graph(lts, new_event)
    members: list[list[int]] = [[] for _ in range(k)]
    for q, c in enumerate(comp.tolist()):
        members[c].append(q)
    if prune is not None:
        if any(len(m) > 1 for m in members) or any(eps):
            raise ValueError("subset_construction(): prune needs an automaton without ε-events")
        comp_of = comp.tolist()
        state_of = [m[0] for m in members]
        pruner = prune

        def pruned(subset: frozenset[int]) -> frozenset[int]:
            kept = pruner(frozenset(state_of[c] for c in subset))
            return frozenset(comp_of[q] for q in kept)
    else:
        def pruned(subset: frozenset[int]) -> frozenset[int]:
            return subset
    marked_c = [False] * k
    for q in np.flatnonzero(lts.marked).tolist():
        marked_c[comp[q]] = True

    def close(seed: set[int]) -> frozenset[int]:
        stack = list(seed)
        while stack:
            for y in eps[stack.pop()]:
                if y not in seed:
                    seed.add(y)
                    stack.append(y)
        return frozenset(seed)

    start = pruned(close({int(comp[q]) for q in lts.initial})) if len(lts.initial) else frozenset()
    index: dict[frozenset[int], int] = {}
    order: list[frozenset[int]] = []
    if start:
        index[start] = 0
        order.append(start)
    src: list[int] = []
    lab: list[int] = []
    dst: list[int] = []
    pos = 0
    while pos < len(order):
        moves: dict[int, set[int]] = {}
        for c in order[pos]:
            for e, d in obs[c]:
                got = moves.get(e)
                if got is None:
                    moves[e] = {d}
                else:
                    got.add(d)
        for e in sorted(moves):
            target = pruned(close(moves[e]))
            j = index.get(target)
            if j is None:
                j = index[target] = len(order)
                if max_states is not None and j >= max_states:
                    raise LimitError(f"the subset construction has more than {max_states} states")
                order.append(target)
            src.append(pos)
            lab.append(1 << e)
            dst.append(j)
        pos += 1
    label = lts.state_names

    def name(subset: frozenset[int]) -> str:
        total = sum(len(members[c]) for c in subset)
        first = heapq.nsmallest(MAX_NAMED_MEMBERS,
                                chain.from_iterable(members[c][:MAX_NAMED_MEMBERS] for c in subset))
        return subset_name(first, label, total=total)

    return Automaton(
        alphabet=Events(tuple(events)),
        num_states=len(order),
        initial=(0,) if order else (),
        edges=make_edges(src, lab, dst),
        state_marks=tuple(int(any(marked_c[c] for c in S)) for S in order),
        semantics="finite",
        state_names=tuple(name(S) for S in order),
        name=lts.name,
    )


def determinize(
    aut: Automaton | LTS,
    *,
    max_states: int | None = None,
    prune: Callable[[frozenset[int]], frozenset[int]] | None = None,
) -> Automaton:
    """A deterministic automaton with the same L and L_m as the event automaton ``aut``.

    Parameters
    ----------
    aut:
        An event automaton, possibly with several initial states and several
        successors per event.
    max_states:
        Raise :class:`~ltlkit.errors.LimitError` beyond this many subsets.
    prune:
        Applied to every subset (of state indices) before it becomes a state; it
        must keep the subset's language (see :func:`subset_construction`).

    Returns
    -------
    Automaton
        The reachable part of the subset construction: one initial state (none if
        ``aut`` has none), a subset marked iff it holds a marked state, states named
        ``{q0, q1}``, the alphabet of ``aut``.

    Examples
    --------
    >>> from ltlkit.automata.alphabet import Events
    >>> from ltlkit.automata.automaton import Edge
    >>> nfa = Automaton(alphabet=Events(("a",)), num_states=2, initial=(0,),
    ...                 edges=(Edge(0, 1, 0), Edge(0, 1, 1)), state_marks=(0, 1),
    ...                 semantics="finite")
    >>> determinize(nfa).state_names
    ('{0}', '{0, 1}')
    """
    lts = as_lts(aut, "determinize()")
    return subset_construction(
        lts, range(len(lts.events)), lts.events, max_states=max_states, prune=prune
    )
