"""Dijkstra over the product, forwards and backwards, built on the fly.

Both searches keep a binary heap (:mod:`heapq`) of ``(distance, state)`` and settle
each state once; ``bound`` stops them at that distance, ``limit`` turns a product
larger than allowed into a :class:`~ltlkit.errors.LimitError`.  They return the
settled distances and each state's predecessor on its shortest path, from which
:func:`forward_path` and :func:`backward_path` read the paths.  See ``docs/planning.md``, "The search".
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Iterable

from ltlkit.errors import LimitError
from ltlkit.planning.product import Product

__all__ = ["forward", "backward", "forward_path", "backward_path", "Distances"]

#: Settled distances and predecessors (``-1``: a seed).
Distances = tuple[dict[int, float], dict[int, int]]


def _too_large(limit: int) -> LimitError:
    return LimitError(
        f"the product of the workspace and the task's automaton passed {limit:,} states; "
        "raise --max-states or simplify the task",
        key="plan.max_states",
    )


def forward(
    product: Product,
    seeds: Iterable[tuple[int, float, int]],
    *,
    bound: float = math.inf,
    limit: int | None = None,
    target: int = -1,
    slack: float = math.inf,
) -> Distances:
    """Shortest distances from the seeds ``(state, distance, predecessor)`` along steps.

    Once ``target`` is settled at distance ``d``, the bound becomes at most ``d + slack``
    (a search for a cycle back to its source needs nothing farther)."""
    dist: dict[int, float] = {}
    parent: dict[int, int] = {}
    best: dict[int, float] = {}
    heap: list[tuple[float, int, int]] = []
    for x, d, p in seeds:
        if d <= bound and d < best.get(x, math.inf):
            best[x] = d
            heapq.heappush(heap, (d, x, p))
    w = product.width
    out = product.workspace.out
    table = product.forward
    letter = product.region_letter
    pop, push = heapq.heappop, heapq.heappush
    while heap:
        d, x, p = pop(heap)
        if x in dist:
            continue
        dist[x] = d
        parent[x] = p
        if limit is not None and len(dist) > limit:
            raise _too_large(limit)
        if x == target and d + slack < bound:
            bound = d + slack
        s, q = divmod(x, w)
        moves = out[s]
        for q2, _acc in table[q][letter[s]]:
            for s2, c in moves:
                y = s2 * w + q2
                nd = d + c
                if nd <= bound and y not in dist and nd < best.get(y, math.inf):
                    best[y] = nd
                    push(heap, (nd, y, x))
    return dist, parent


def backward(product: Product, target: int, *, bound: float = math.inf) -> Distances:
    """Shortest distances *to* ``target``; ``parent[x]`` is the next state on the way."""
    dist: dict[int, float] = {}
    parent: dict[int, int] = {}
    best = {target: 0.0}
    heap: list[tuple[float, int, int]] = [(0.0, target, -1)]
    w = product.width
    into = product.workspace.into
    table = product.backward
    letter = product.region_letter
    pop, push = heapq.heappop, heapq.heappush
    while heap:
        d, y, nxt = pop(heap)
        if y in dist:
            continue
        dist[y] = d
        parent[y] = nxt
        s2, q2 = divmod(y, w)
        row = table[q2]
        for s, c in into[s2]:
            nd = d + c
            if nd > bound:
                continue
            base = s * w
            for q in row[letter[s]]:
                x = base + q
                if x not in dist and nd < best.get(x, math.inf):
                    best[x] = nd
                    push(heap, (nd, x, y))
    return dist, parent


def forward_path(parent: dict[int, int], x: int) -> list[int]:
    """The states from a seed to ``x`` along a forward search's ``parent``."""
    path = [x]
    while parent[x] != -1:
        x = parent[x]
        path.append(x)
    path.reverse()
    return path


def backward_path(parent: dict[int, int], x: int) -> list[int]:
    """The states from ``x`` to the target along a backward search's ``parent``."""
    path = [x]
    while parent[x] != -1:
        x = parent[x]
        path.append(x)
    return path
