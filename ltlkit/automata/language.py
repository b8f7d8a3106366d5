"""Language inclusion and equivalence of event automata, with shortest counterexamples.

L(A) is the set of strings defined from an initial state (prefix-closed), L_m(A)
those that reach a marked state.  :func:`shortest_difference` searches the
product of ``a`` (as it is, nondeterministic allowed) with the subset
construction of ``b``, built on the fly, breadth first: the first product state
whose ``b``-subset rejects gives a shortest string of L(a) \\ L(b) (Hopcroft &
Ullman, *Introduction to Automata Theory*, 1979, §3.3; the on-the-fly product is
the antichain-free form of De Wulf et al., "Antichains: a new algorithm for
checking universality of finite automata", CAV 2006).
"""

from __future__ import annotations

from collections import deque

import numpy as np

from ltlkit.automata.automaton import Automaton
from ltlkit.automata.lts import LTS, as_lts

__all__ = ["shortest_difference", "equivalent"]


def shortest_difference(
    a: Automaton | LTS, b: Automaton | LTS, *, marked: bool = False
) -> tuple[str, ...] | None:
    """A shortest string of L(a) \\ L(b) (``marked``: of L_m(a) \\ L_m(b)), or None.

    Parameters
    ----------
    a, b:
        Event automata (or their :class:`~ltlkit.automata.lts.LTS` views),
        nondeterministic allowed, compared over the union of their alphabets (an
        event outside ``b``'s alphabet is never possible in ``b``).
    marked:
        Compare the marked languages instead of the prefix-closed ones.

    Returns
    -------
    tuple[str, ...] | None
        The events of a shortest counterexample (``()`` is the empty string), or
        ``None`` when L(a) ⊆ L(b) (resp. L_m(a) ⊆ L_m(b)).  Among the shortest,
        the first in breadth-first order with events in alphabet order.

    Notes
    -----
    Time proportional to the product states (state of ``a``, subset of ``b``)
    reached before the answer: O(n_a · 2^n_b) at worst, O(n_a · n_b) when ``b``
    is deterministic.

    Examples
    --------
    >>> from ltlkit.automata.alphabet import Events
    >>> from ltlkit.automata.automaton import Edge
    >>> ab = Automaton(alphabet=Events(("a", "b")), num_states=3, initial=(0,),
    ...                edges=(Edge(0, 1, 1), Edge(1, 2, 2)), state_marks=(0, 0, 1),
    ...                semantics="finite")
    >>> a = Automaton(alphabet=Events(("a",)), num_states=2, initial=(0,),
    ...               edges=(Edge(0, 1, 1),), state_marks=(0, 1), semantics="finite")
    >>> shortest_difference(ab, a), shortest_difference(a, ab)
    (('a', 'b'), None)
    >>> shortest_difference(a, ab, marked=True)
    ('a',)
    """
    la, lb = as_lts(a, "shortest_difference()"), as_lts(b, "shortest_difference()")
    events = tuple(dict.fromkeys(la.events + lb.events))
    la, lb = la.relabel(events), lb.relabel(events)
    if lb.is_deterministic:
        return _against_deterministic(la, lb, marked)
    ta, tb = la.successor_lists(), lb.successor_lists()
    ma, mb = la.marked.tolist(), lb.marked.tolist()

    subsets: list[frozenset[int]] = []
    subset_id: dict[frozenset[int], int] = {}
    moves: list[dict[int, int]] = []
    accepting: list[bool] = []

    def intern(members: frozenset[int]) -> int:
        i = subset_id.get(members)
        if i is None:
            i = subset_id[members] = len(subsets)
            subsets.append(members)
            moves.append({})
            accepting.append(any(mb[q] for q in members) if marked else bool(members))
        return i

    def step(i: int, e: int) -> int:
        j = moves[i].get(e)
        if j is None:
            target: set[int] = set()
            for q in subsets[i]:
                target.update(tb[q].get(e, ()))
            j = moves[i][e] = intern(frozenset(target))
        return j

    def rejects(x: int, i: int) -> bool:
        return (ma[x] if marked else True) and not accepting[i]

    start = intern(frozenset(lb.initial))
    parent: dict[tuple[int, int], tuple[tuple[int, int], int] | None] = {}
    queue: deque[tuple[int, int]] = deque()
    found: tuple[int, int] | None = None
    for x in la.initial:
        node = (x, start)
        if node not in parent:
            parent[node] = None
            queue.append(node)
            if found is None and rejects(x, start):
                found = node
    while found is None and queue:
        node = queue.popleft()
        x, i = node
        for e in sorted(ta[x]):
            j = step(i, e)
            for y in ta[x][e]:
                nxt = (y, j)
                if nxt in parent:
                    continue
                parent[nxt] = (node, e)
                if rejects(y, j):
                    found = nxt
                    break
                queue.append(nxt)
            if found is not None:
                break
    if found is None:
        return None
    word: list[str] = []
    link = parent[found]
    while link is not None:
        node, e = link
        word.append(events[e])
        link = parent[node]
    return tuple(reversed(word))


def _against_deterministic(la: LTS, lb: LTS, marked: bool) -> tuple[str, ...] | None:
    """:func:`shortest_difference` when ``b`` is deterministic: its subsets are single
    states or none (``n_b``), a product state ``(x, y)`` is the integer ``x·(n_b+1) + y``,
    ``a``'s transitions are read from its sorted arrays and ``b``'s from a dense table."""
    nb, ne = lb.num_states, len(la.events)
    width = nb + 1
    table = np.full(width * ne, nb, dtype=np.int64)  # row nb: "no state", all undefined
    table[lb.src * ne + lb.event] = lb.dst
    tb = table.tolist()
    start, ev, dst = la.out_start.tolist(), la.event.tolist(), la.dst.tolist()
    ma = la.marked.tolist()
    accept = (lb.marked.tolist() if marked else [True] * nb) + [False]
    parent: dict[int, tuple[int, int] | None] = {}
    queue: deque[int] = deque()
    found: int | None = None
    y0 = lb.initial[0] if lb.initial else nb
    for x in la.initial:
        node = x * width + y0
        if node not in parent:
            parent[node] = None
            queue.append(node)
            if found is None and (ma[x] or not marked) and not accept[y0]:
                found = node
    while found is None and queue:
        node = queue.popleft()
        x, y = divmod(node, width)
        row = y * ne
        for t in range(start[x], start[x + 1]):
            e = ev[t]
            x2 = dst[t]
            z = tb[row + e]
            nxt = x2 * width + z
            if nxt in parent:
                continue
            parent[nxt] = (node, e)
            if (ma[x2] or not marked) and not accept[z]:
                found = nxt
                break
            queue.append(nxt)
    if found is None:
        return None
    word: list[str] = []
    link = parent[found]
    while link is not None:
        node, e = link
        word.append(la.events[e])
        link = parent[node]
    return tuple(reversed(word))


def equivalent(a: Automaton | LTS, b: Automaton | LTS) -> bool:
    """Whether L(a) = L(b) and L_m(a) = L_m(b) (over the union of the alphabets)."""
    a, b = as_lts(a, "equivalent()"), as_lts(b, "equivalent()")
    return all(
        shortest_difference(x, y, marked=m) is None
        for x, y in ((a, b), (b, a))
        for m in (False, True)
    )
