"""One robot's plan for its subtask P_i: a search of P_i × its workspace
(``docs/planning-team.md``, "Emission" and "One robot").

A product state ``(s, q)``, numbered ``s * |Q| + q``, is the robot at region ``s``
with P_i in state ``q``.  Two kinds of steps:

* a **move** ``s -> s'`` of the workspace (``s' ≠ s``; waiting is the scheduler's
  business), costing the move's cost, ``q`` unchanged;
* a **take** of an event bound to the robot at ``s`` that P_i allows in ``q``:
  cost 0, ``q -> δ(q, e)``.  A region *offers* its events; the robot takes one
  only when P_i has a transition for it, and may pass a region without taking
  anything.  Several events may be taken one after another at one region.

Dijkstra orders states by ``(cost, events taken)``, so among plans of least cost
the one with the fewest events wins (no needless rendezvous).  A co-safe P_i
(finite words) is searched to a marked state; a deterministic Büchi P_i for a
lasso whose cycle starts right after a take into an accepting state and moves
at least once (so its events do not pile up at one instant).
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass

from ltlkit.automata.automaton import Automaton
from ltlkit.errors import LimitError
from ltlkit.planning.workspace import Workspace

__all__ = ["Route", "Lasso", "transitions", "cosafe_route", "lasso_route", "too_large"]

#: Settled states: ``dist[x] = (cost, takes)``; ``parent[x] = (previous, event or None)``.
_Parent = dict[int, tuple[int, str | None]]


@dataclass(frozen=True)
class Route:
    """A walk of regions (indices) and the events taken on it: ``(k, event)`` when
    taken at ``regions[k]``, in order; ``cost`` sums the moves' costs."""

    regions: tuple[int, ...]
    events: tuple[tuple[int, str], ...]
    cost: float
    product_states: int = 0


@dataclass(frozen=True)
class Lasso:
    """A Büchi plan: ``prefix`` ends where ``cycle`` starts and ends; the cycle's
    events repeat forever."""

    prefix: Route
    cycle: Route
    product_states: int = 0


def too_large(limit: int, what: str = "the product of a subtask and the workspace") -> LimitError:
    return LimitError(
        f"{what} passed {limit:,} states; raise max_states or simplify the task",
        key="plan.max_states",
    )


def transitions(aut: Automaton) -> tuple[dict[str, int], ...]:
    """``delta[q][event] = q'`` of a deterministic event automaton."""
    names = aut.alphabet.names
    delta: list[dict[str, int]] = [{} for _ in range(aut.num_states)]
    for e in aut.edges:
        for b in aut.alphabet.letters_of(e.label):
            delta[e.src][names[b]] = e.dst
    return tuple(delta)


Successors = Callable[[int], Iterable[tuple[int, float, str | None]]]


def _successors(
    workspace: Workspace, delta: tuple[dict[str, int], ...], offers: Mapping[int, tuple[str, ...]]
) -> Successors:
    width = len(delta)
    out = workspace.out

    def succ(x: int) -> Iterable[tuple[int, float, str | None]]:
        s, q = divmod(x, width)
        row = delta[q]
        for event in offers.get(s, ()):
            q2 = row.get(event)
            if q2 is not None and q2 != q:
                yield s * width + q2, 0.0, event
        for s2, c in out[s]:
            if s2 != s:
                yield s2 * width + q, c, None

    return succ


def _dijkstra(
    seeds: Iterable[int], succ: Successors, goal: Callable[[int], bool], limit: int
) -> tuple[int | None, dict[int, tuple[float, int]], _Parent]:
    """Settle states by ``(cost, takes)`` until ``goal``; returns it (or None)."""
    dist: dict[int, tuple[float, int]] = {}
    parent: _Parent = {}
    heap: list[tuple[float, int, int, int, str | None]] = [(0.0, 0, x, -1, None) for x in seeds]
    heapq.heapify(heap)
    pop, push = heapq.heappop, heapq.heappush
    while heap:
        d, n, x, p, ev = pop(heap)
        if x in dist:
            continue
        dist[x] = (d, n)
        parent[x] = (p, ev)
        if len(dist) > limit:
            raise too_large(limit)
        if goal(x):
            return x, dist, parent
        for y, c, e in succ(x):
            if y not in dist:
                push(heap, (d + c, n + (e is not None), y, x, e))
    return None, dist, parent


def _route(parent: _Parent, x: int, region: Callable[[int], int], cost: float, size: int) -> Route:
    steps: list[tuple[int, str | None]] = []
    while x != -1:
        p, ev = parent[x]
        steps.append((region(x), ev))
        x = p
    steps.reverse()
    regions = [steps[0][0]]
    events: list[tuple[int, str]] = []
    for s, ev in steps[1:]:
        if ev is None:
            regions.append(s)
        else:
            events.append((len(regions) - 1, ev))
    return Route(tuple(regions), tuple(events), cost, size)


def cosafe_route(
    workspace: Workspace,
    dfa: Automaton,
    offers: Mapping[int, tuple[str, ...]],
    start: int,
    *,
    max_states: int,
) -> Route | None:
    """The least-cost walk from ``start`` whose events take ``dfa`` (a finite-word
    P_i) to a marked state; None when none exists."""
    delta = transitions(dfa)
    width = len(delta)
    marks = dfa.state_marks
    found, dist, parent = _dijkstra(
        (start * width + q for q in dfa.initial),
        _successors(workspace, delta, offers),
        lambda x: bool(marks[x % width] & 1),
        max_states,
    )
    if found is None:
        return None
    return _route(parent, found, lambda x: x // width, dist[found][0], len(dist))


def lasso_route(
    workspace: Workspace,
    dba: Automaton,
    offers: Mapping[int, tuple[str, ...]],
    start: int,
    *,
    beta: float,
    max_states: int,
) -> Lasso | None:
    """A lasso of ``dba`` (deterministic, accepting states marked in bit 0): the
    least ``d(init, x) + β · d(y ⇝ x)`` over takes ``x -> y`` into an accepting
    state, the cycle ``y ⇝ x`` moving at least once; None when none exists."""
    delta = transitions(dba)
    width = len(delta)
    accepting = dba.accepting_states
    succ = _successors(workspace, delta, offers)
    _, d0, p0 = _dijkstra((start * width + q for q in dba.initial), succ, lambda x: False,
                          max_states)
    takes = sorted(
        (d0[x][0], x, y, ev)
        for x in d0
        for y, _, ev in succ(x)
        if ev is not None and y % width in accepting
    )
    best: tuple[float, Route, Route] | None = None

    def flagged(z: int) -> Iterable[tuple[int, float, str | None]]:
        x, moved = divmod(z, 2)
        for y, c, ev in succ(x):
            yield 2 * y + (moved or (ev is None)), c, ev

    for d, x, y, ev in takes:
        if best is not None and d >= best[0]:
            break
        found, dist, parent = _dijkstra([2 * y], flagged, (2 * x + 1).__eq__, max_states)
        if found is None:
            continue
        total = d + beta * dist[found][0]
        if best is None or total < best[0]:
            pre = _route(p0, x, lambda z: z // width, d, len(d0))
            cyc = _route(parent, found, lambda z: z // 2 // width, dist[found][0], len(dist))
            k = len(pre.regions) - 1
            pre = Route(pre.regions, (*pre.events, (k, ev)), pre.cost)
            cyc = Route(cyc.regions, (*cyc.events, (len(cyc.regions) - 1, ev)), cyc.cost)
            best = (total, pre, cyc)
    if best is None:
        return None
    assert math.isfinite(best[0])
    return Lasso(best[1], best[2], len(d0))
