"""The exact lasso search: cycles of the workspace searched with their automaton profile.

A product cycle through an accepting step is not always the cheapest *workspace*
cycle: the automaton may need a few turns of the robot's cycle before it repeats
(the walk is periodic, the product is still settling), and one product cycle may
turn the workspace cycle twice.  This search charges each workspace cycle once.

The *profile* of a finite walk ``v`` is, for every automaton state ``q``, the states
reachable by reading ``v``'s letters from ``q``, and those reachable along a path that
takes an accepting step.  ``v^ω`` is accepted from ``q0`` iff the profile graph has,
reachable from ``q0``, a cycle through an accepting pair.  For every anchor region
``r``, a Dijkstra over ``(region, profile)`` from ``(r, identity)`` finds, for each
profile, the cheapest cycle of ``r`` with that profile (a state whose way back to ``r``
would pass the bound is never pushed); the prefix side is the
product's distance ``d(init ⇒ (r, q0))`` (at least one step, so the prefix holds the
start).  The least ``d(init ⇒ (r, q0)) + β · cost(v)`` over anchors, profiles and good
``q0`` is the workspace optimum.  The number of profiles grows fast with the
automaton, so the search runs within a budget of settled states and says when it
gave up (``docs/planning.md``, "Optimality").
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from ltlkit.planning.product import Product

__all__ = ["ExactCycle", "exact_cycle", "BudgetExceeded", "EXACT_BUDGET"]

#: Settled (region, profile) states, over all anchors, before the exact search gives up.
EXACT_BUDGET = 50_000

Profile = tuple[int, ...]  # reach bitsets of the |Q| states, then their accepting bitsets


@dataclass(frozen=True)
class ExactCycle:
    """The best anchor product state (prefix side) and workspace cycle found."""

    anchor: int  # the product state (r, q0) where the cycle starts
    cycle: tuple[int, ...]  # its regions, r first
    cycle_cost: float
    cost: float


class _Tables:
    """Letter images of bitsets of automaton states, memoised."""

    def __init__(self, product: Product) -> None:
        n = product.width
        self.n = n
        self.all: list[list[int]] = []
        self.acc: list[list[int]] = []
        for q in range(n):
            row_all, row_acc = [], []
            for succ in product.forward[q]:
                row_all.append(sum(1 << q2 for q2, _ in succ))
                row_acc.append(sum(1 << q2 for q2, a in succ if a))
            self.all.append(row_all)
            self.acc.append(row_acc)
        self._image: dict[tuple[int, int, bool], int] = {}

    def image(self, states: int, letter: int, accepting: bool) -> int:
        key = (states, letter, accepting)
        found = self._image.get(key)
        if found is None:
            table = self.acc if accepting else self.all
            found = 0
            q = 0
            bits = states
            while bits:
                if bits & 1:
                    found |= table[q][letter]
                bits >>= 1
                q += 1
            self._image[key] = found
        return found

    def identity(self) -> Profile:
        return tuple(1 << q for q in range(self.n)) + (0,) * self.n

    def step(self, profile: Profile, letter: int) -> Profile:
        n = self.n
        image = self.image
        reach = profile[:n]
        acc = profile[n:]
        new_reach = tuple(image(r, letter, False) for r in reach)
        new_acc = tuple(
            image(a, letter, False) | image(r, letter, True)
            for r, a in zip(reach, acc, strict=True)
        )
        return new_reach + new_acc


def _good_starts(profile: Profile, n: int) -> int:
    """The states ``q0`` from which ``v^ω`` is accepted, as a bitset."""
    reach = profile[:n]
    closure = [(1 << q) | reach[q] for q in range(n)]
    changed = True
    while changed:
        changed = False
        for q in range(n):
            bits, total = closure[q], closure[q]
            k = 0
            while bits:
                if bits & 1:
                    total |= closure[k]
                bits >>= 1
                k += 1
            if total != closure[q]:
                closure[q] = total
                changed = True
    on_cycle = 0  # states on a cycle through an accepting pair (q -acc-> q' ->* q)
    for q in range(n):
        acc = profile[n + q]
        k = 0
        while acc:
            if acc & 1 and closure[k] >> q & 1:
                on_cycle |= 1 << q
                break
            acc >>= 1
            k += 1
    return sum(1 << q for q in range(n) if closure[q] & on_cycle)


def exact_cycle(
    product: Product,
    prefix_cost: Callable[[int], float],
    *,
    beta: float,
    bound: float,
    budget: int = EXACT_BUDGET,
    anchors: Sequence[int] | None = None,
) -> ExactCycle | None:
    """The least ``prefix_cost((r, q0)) + β · cost(v)`` over anchor regions ``r``, cycles
    ``v`` of ``r`` and states ``q0`` from which ``v^ω`` is accepted, if below ``bound``.

    ``prefix_cost`` gives ``d(init ⇒ x)`` (``inf`` if unreachable); ``anchors`` are the
    regions to try (default: all).  Returns None when nothing beats ``bound``; raises
    :class:`BudgetExceeded` past ``budget`` states.
    """
    tables = _Tables(product)
    n = product.width
    workspace = product.workspace
    out = workspace.out
    letter_of = product.region_letter
    entries = []
    for r in range(len(workspace)) if anchors is None else anchors:
        costs = [prefix_cost(r * n + q) for q in range(n)]
        least = min(costs)
        if math.isfinite(least):
            entries.append((least, r, costs))
    entries.sort()
    # A cycle whose profile is good takes an accepting step, at a region where one exists.
    accepting = _accepting_regions(product)
    to_acc = _multi_source(workspace.into, accepting)  # d(s, A)
    from_acc = _multi_source(workspace.out, accepting)  # d(A, r)
    best: ExactCycle | None = None
    best_cost = bound
    settled_total = 0
    good_memo: dict[Profile, int] = {}
    for least, r, costs in entries:
        if least >= best_cost:
            break
        limit = math.inf if beta == 0 else (best_cost - least) / beta
        via = from_acc.get(r, math.inf)  # the way back from an accepting region
        if to_acc.get(r, math.inf) + via > limit:
            continue
        home = _multi_source(workspace.into, [r], limit)  # the rest costs >= d(s, r)
        start = tables.identity()
        heap: list[tuple[float, int, int, Profile]] = []
        done: dict[tuple[int, Profile], tuple[float, tuple[int, Profile] | None]] = {}
        order = 0
        first = tables.step(start, letter_of[r])
        for s2, c in out[r]:
            if c + home.get(s2, math.inf) <= limit:
                heap.append((c, order, s2, first))
                order += 1
        heapq.heapify(heap)
        parents: dict[int, tuple[int, Profile] | None] = {}
        while heap:
            d, key_order, s, profile = heapq.heappop(heap)
            key = (s, profile)
            if key in done:
                continue
            done[key] = (d, parents.pop(key_order, None))
            settled_total += 1
            if settled_total > budget:
                raise BudgetExceeded
            if s == r:
                good = good_memo.get(profile)
                if good is None:
                    good = good_memo[profile] = _good_starts(profile, n)
                for q0 in range(n):
                    if good >> q0 & 1 and math.isfinite(costs[q0]):
                        total = costs[q0] + beta * d
                        if total < best_cost:
                            best_cost = total
                            best = ExactCycle(r * n + q0, _cycle(done, key, r), d, total)
                            limit = math.inf if beta == 0 else (best_cost - least) / beta
            nxt = tables.step(profile, letter_of[s])
            # What the rest of the cycle costs at least: back home, through an accepting
            # region unless this walk already took an accepting step.
            taken = any(nxt[n:])
            for s2, c in out[s]:
                nd = d + c
                rest = home.get(s2, math.inf)
                if not taken:
                    rest = max(rest, to_acc.get(s2, math.inf) + via)
                if nd + rest <= limit and (s2, nxt) not in done:
                    parents[order] = key
                    heapq.heappush(heap, (nd, order, s2, nxt))
                    order += 1
    return best


def _accepting_regions(product: Product) -> list[int]:
    """The regions where some automaton state has an accepting step."""
    table = product.accepting_letters
    letter = product.region_letter
    out = product.workspace.out
    return [
        s for s in range(len(product.workspace)) if out[s] and any(row[letter[s]] for row in table)
    ]


def _multi_source(
    adjacency: Sequence[Sequence[tuple[int, float]]],
    sources: Sequence[int],
    limit: float = math.inf,
) -> dict[int, float]:
    """Distances from the nearest of ``sources`` along ``adjacency``, up to ``limit``."""
    dist: dict[int, float] = {}
    heap = [(0.0, s) for s in sources]
    heapq.heapify(heap)
    while heap:
        d, s = heapq.heappop(heap)
        if s in dist:
            continue
        dist[s] = d
        for t, c in adjacency[s]:
            if t not in dist and d + c <= limit:
                heapq.heappush(heap, (d + c, t))
    return dist


class BudgetExceeded(Exception):
    """The exact search passed its budget of settled states."""


def _cycle(
    done: dict[tuple[int, Profile], tuple[float, tuple[int, Profile] | None]],
    key: tuple[int, Profile],
    anchor: int,
) -> tuple[int, ...]:
    """The regions of the cycle ending at ``key`` (back at ``anchor``), anchor first."""
    regions = []
    k: tuple[int, Profile] | None = done[key][1]
    while k is not None:
        regions.append(k[0])
        k = done[k][1]
    regions.append(anchor)
    regions.reverse()
    return tuple(regions)
