"""Dijkstra over the product, built on the fly.

The searches keep a binary heap (:mod:`heapq`) of ``(distance, state)`` and settle
each state once; product states are dense integers, so tentative distances and
predecessors live in flat lists.  ``bound`` stops a search at that distance,
``limit`` turns a product larger than allowed into a
:class:`~ltlkit.errors.LimitError`.  They return the settled distances (a dict, in
the order settled) and each settled state's predecessor on its shortest path, from
which :func:`forward_path` reads the paths.  See
``docs/planning.md``, "The search".
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Iterable

from ltlkit.errors import LimitError
from ltlkit.planning.product import Product

__all__ = ["Frontier", "forward", "forward_path", "Distances"]

#: Settled distances and predecessors (``-1``: a seed).
Distances = tuple[dict[int, float], dict[int, int]]


def _too_large(limit: int) -> LimitError:
    return LimitError(
        f"the product of the workspace and the task's automaton passed {limit:,} states; "
        "raise the bound or simplify the task",
        key="plan.max_states",
    )


class Frontier:
    """A forward Dijkstra from the seeds that runs only as far as asked, and can be
    resumed: :meth:`run` settles every state closer than a distance.  It records the
    settled sources of accepting steps in the order settled (increasing distance)."""

    def __init__(
        self, product: Product, seeds: Iterable[tuple[int, float]], *, limit: int | None = None
    ) -> None:
        self.product = product
        size = len(product.workspace) * product.width
        self._best = [math.inf] * size
        self._pred = [-1] * size
        self._heap: list[tuple[float, int]] = []
        for x, d in seeds:
            if d < self._best[x]:
                self._best[x] = d
                self._heap.append((d, x))
        heapq.heapify(self._heap)
        self.dist: dict[int, float] = {}
        self.sources: list[int] = []
        self._limit = limit

    @property
    def frontier(self) -> float:
        """The distance of the next state to settle (``inf`` once every state is)."""
        heap, dist = self._heap, self.dist
        while heap and heap[0][1] in dist:
            heapq.heappop(heap)
        return heap[0][0] if heap else math.inf

    def parents(self) -> dict[int, int]:
        """Each settled state's predecessor (``-1`` for a seed)."""
        pred = self._pred
        return {x: pred[x] for x in self.dist}

    def run(self, until: float = math.inf, *, sources: int | None = None) -> None:
        """Settle every state closer than ``until``, or stop once ``sources`` sources of
        accepting steps are settled."""
        product = self.product
        w = product.width
        out = product.workspace.out
        table = product.successor_states
        accepting = product.accepting_letters
        letter = product.region_letter
        best, pred, heap, dist, found = self._best, self._pred, self._heap, self.dist, self.sources
        cap = math.inf if self._limit is None else self._limit
        want = math.inf if sources is None else sources
        pop, push = heapq.heappop, heapq.heappush
        while heap and len(found) < want:
            d, x = heap[0]
            if d >= until:
                break
            pop(heap)
            if x in dist:
                continue
            dist[x] = d
            if len(dist) > cap:
                raise _too_large(int(cap))
            s, q = divmod(x, w)
            moves = out[s]
            ls = letter[s]
            if accepting[q][ls] and moves:
                found.append(x)
            for q2 in table[q][ls]:
                for s2, c in moves:
                    y = s2 * w + q2
                    nd = d + c
                    if nd < best[y]:
                        best[y] = nd
                        pred[y] = x
                        push(heap, (nd, y))


def forward(
    product: Product,
    seeds: Iterable[tuple[int, float, int]],
    *,
    bound: float = math.inf,
    limit: int | None = None,
    target: int = -1,
    slack: float = math.inf,
    scale: float = 1.0,
) -> Distances:
    """Shortest distances from the seeds ``(state, distance, predecessor)`` along steps,
    each step's cost multiplied by ``scale``.

    Once ``target`` is settled at distance ``d``, the bound becomes at most ``d + slack``
    (a search for a cycle back to its source needs nothing farther; ``slack`` 0 stops
    at the target)."""
    w = product.width
    size = len(product.workspace) * w
    best = [math.inf] * size
    pred = [-1] * size
    heap: list[tuple[float, int]] = []
    for x, d, p in seeds:
        if d <= bound and d < best[x]:
            best[x] = d
            pred[x] = p
            heap.append((d, x))
    heapq.heapify(heap)
    out = product.workspace.out
    table = product.successor_states
    letter = product.region_letter
    pop, push = heapq.heappop, heapq.heappush
    dist: dict[int, float] = {}
    cap = math.inf if limit is None else limit
    while heap:
        d, x = pop(heap)
        if x in dist:
            continue
        dist[x] = d
        if len(dist) > cap:
            raise _too_large(int(cap))
        if x == target and d + slack < bound:
            bound = d + slack
        s, q = divmod(x, w)
        moves = out[s]
        for q2 in table[q][letter[s]]:
            for s2, c in moves:
                y = s2 * w + q2
                nd = d + c * scale
                if nd < best[y] and nd <= bound:
                    best[y] = nd
                    pred[y] = x
                    push(heap, (nd, y))
    return dist, {x: pred[x] for x in dist}


def forward_path(parent: dict[int, int], x: int) -> list[int]:
    """The states from a seed to ``x`` along a forward search's ``parent``."""
    path = [x]
    while parent[x] != -1:
        x = parent[x]
        path.append(x)
    path.reverse()
    return path
