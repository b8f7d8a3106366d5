"""A task that does not decompose, planned on the team product
(``docs/planning-team.md``, "The team product").

The team product's state is every robot's region and A_S's state.  A step moves
one robot along one move of the workspace (the moves of different robots are
interleaved only in the search: the robots drive at the same time, and the cost
of a plan, the sum of every robot's moves, does not depend on the interleaving),
or takes an event that A_S allows now when every robot it is bound to is at its
region.  Dijkstra by ``(total cost, events taken)`` to a marked state of A_S
gives the least total cost; its events, in order, are a word of A_S, which the
scheduler then keeps as the firing order (a ``chain``).

The state space is ``|regions|^k · |A_S|`` for ``k`` robots, so it is used for
at most :data:`TEAM_PRODUCT_ROBOTS` robots, and its settled states are bounded
by ``max_states`` (a :class:`~ltlkit.errors.LimitError` past it).
"""

from __future__ import annotations

import heapq
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from ltlkit.automata.automaton import Automaton
from ltlkit.planning.bindings import Bindings
from ltlkit.planning.event_search import Route, too_large, transitions
from ltlkit.planning.workspace import Workspace

__all__ = ["TEAM_PRODUCT_ROBOTS", "TeamPlan", "team_route"]

#: The largest group of robots planned on the team product.
TEAM_PRODUCT_ROBOTS = 3

_State = tuple[tuple[int, ...], int]


@dataclass(frozen=True)
class TeamPlan:
    """Each robot's route, the firing order of all the events, the total cost and
    the number of settled team-product states."""

    routes: Mapping[str, Route]
    chain: tuple[str, ...]
    cost: float
    product_states: int


def team_route(
    workspace: Workspace,
    task: Automaton,
    robots: Sequence[str],
    starts: Mapping[str, int],
    bindings: Bindings,
    *,
    max_states: int,
) -> TeamPlan | None:
    """The least-total-cost team plan for the co-safe ``task`` (A_S, finite words)
    over ``robots``; None when A_S cannot reach a marked state."""
    delta = transitions(task)
    marks = task.state_marks
    slot = {r: i for i, r in enumerate(robots)}
    need = {
        e: (tuple(slot[r] for r in b.robots), b.region) for e, b in bindings.events.items()
        if all(r in slot for r in b.robots)
    }
    out = workspace.out
    start: tuple[int, ...] = tuple(starts[r] for r in robots)
    dist: dict[_State, float] = {}
    parent: dict[_State, tuple[_State | None, int, str | None]] = {}
    heap: list[tuple[float, int, int, _State, _State | None, int, str | None]] = []
    tick = 0
    for q in task.initial:
        heap.append((0.0, 0, tick, (start, q), None, -1, None))
        tick += 1
    found: _State | None = None
    while heap:
        d, n, _, x, p, who, ev = heapq.heappop(heap)
        if x in dist:
            continue
        dist[x] = d
        parent[x] = (p, who, ev)
        if len(dist) > max_states:
            raise too_large(max_states, "the team product of the workspace and A_S")
        pos, q = x
        if marks[q] & 1:
            found = x
            break
        for e, q2 in delta[q].items():
            if q2 == q or e not in need:
                continue
            members, region = need[e]
            if all(pos[i] == region for i in members):
                tick += 1
                heapq.heappush(heap, (d, n + 1, tick, (pos, q2), x, -1, e))
        for i, s in enumerate(pos):
            for s2, c in out[s]:
                if s2 != s:
                    y = (pos[:i] + (s2,) + pos[i + 1 :], q)
                    if y not in dist:
                        tick += 1
                        heapq.heappush(heap, (d + c, n, tick, y, x, i, None))
    if found is None:
        return None
    steps: list[tuple[int, str | None, _State]] = []
    node: _State | None = found
    while node is not None:
        prev, who, ev = parent[node]
        steps.append((who, ev, node))
        node = prev
    steps.reverse()
    regions = [[s] for s in start]
    costs = [0.0] * len(robots)
    events: list[list[tuple[int, str]]] = [[] for _ in robots]
    chain: list[str] = []
    for who, ev, (pos, _) in steps[1:]:
        if ev is None:
            costs[who] += workspace.cost(regions[who][-1], pos[who])
            regions[who].append(pos[who])
            continue
        chain.append(ev)
        for i in need[ev][0]:
            events[i].append((len(regions[i]) - 1, ev))
    routes = {
        r: Route(tuple(regions[i]), tuple(events[i]), costs[i]) for i, r in enumerate(robots)
    }
    return TeamPlan(routes, tuple(chain), dist[found], len(dist))
