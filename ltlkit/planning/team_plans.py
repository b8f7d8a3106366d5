"""Robot plans from timed routes, and the fixed common orders that resolve a conflict
of shared events (``docs/planning-team.md``).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping, Sequence

from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.compose import compose
from ltlkit.planning.event_search import Lasso, Route, transitions
from ltlkit.planning.schedule import Timeline, arrivals
from ltlkit.planning.values import RobotPlan, TimedEvent
from ltlkit.planning.workspace import Workspace

__all__ = [
    "staying_plan",
    "cosafe_plan",
    "lasso_plan",
    "shortest_word",
    "time_order",
    "sequenced",
]


def staying_plan(robot: str, start: str, speed: float) -> RobotPlan:
    """A robot with nothing to do stays at its start."""
    return RobotPlan(robot=robot, prefix=(start,), suffix=(start,), prefix_cost=0.0,
                     suffix_cost=0.0, cost=0.0, times=(0.0, 0.0), speed=speed)


def cosafe_plan(
    timeline: Timeline, workspace: Workspace, cost: float, speed: float, *,
    exact: bool, states: int,
) -> RobotPlan:
    """A finished walk: ``suffix`` is its last region (stay there, cost 0)."""
    names = [workspace.names[s] for s in timeline.regions]
    if len(names) > 1:
        prefix, suffix, times = tuple(names[:-1]), (names[-1],), timeline.arrivals
    else:
        prefix, suffix = (names[0],), (names[0],)
        times = (timeline.arrivals[0],) * 2
    return RobotPlan(robot=timeline.robot, prefix=prefix, suffix=suffix, prefix_cost=cost,
                     suffix_cost=0.0, cost=cost, times=tuple(times), prefix_time=times[-1],
                     speed=speed, events=timeline.events, exact=exact, product_states=states)


def lasso_plan(
    robot: str, lasso: Lasso, workspace: Workspace, speed: float, beta: float
) -> RobotPlan:
    """A Büchi plan: the prefix, one turn of the cycle; events of the prefix and the
    first turn (the cycle's repeat every turn, ``suffix_time`` later)."""
    pre, cyc = lasso.prefix, lasso.cycle
    turn = list(cyc.regions[1:])
    full = [*pre.regions, *turn, *turn]
    arr = arrivals(workspace, full, speed)
    m, n = len(pre.regions) - 1, len(turn)
    first = max(m, 1)
    step = workspace.cost
    prefix_cost = sum(step(a, b) for a, b in zip(full[:first], full[1 : first + 1], strict=True))
    names = [workspace.names[s] for s in full]
    events = [(k, e) for k, e in pre.events] + [(m + k, e) for k, e in cyc.events if k < n]
    timed = tuple(TimedEvent(arr[k], e, names[k]) for k, e in events)
    return RobotPlan(
        robot=robot, prefix=tuple(names[:first]), suffix=tuple(names[first : first + n]),
        prefix_cost=prefix_cost, suffix_cost=cyc.cost, cost=prefix_cost + beta * cyc.cost,
        times=tuple(arr[: first + n]), prefix_time=arr[first],
        suffix_time=arr[first + n] - arr[first], speed=speed, events=timed, exact=False,
        product_states=lasso.product_states,
    )


def shortest_word(aut: Automaton) -> tuple[str, ...] | None:
    """A shortest word to a marked state of a deterministic event automaton (ties:
    the alphabet's order), or None."""
    if not aut.initial:
        return None
    delta = transitions(aut)
    order = {e: i for i, e in enumerate(aut.alphabet.names)}
    start = aut.initial[0]
    back: dict[int, tuple[int, str] | None] = {start: None}
    todo = deque([start])
    while todo:
        q = todo.popleft()
        if aut.state_marks[q] & 1:
            word: list[str] = []
            step = back[q]
            while step is not None:
                word.append(step[1])
                step = back[step[0]]
            return tuple(reversed(word))
        for e, q2 in sorted(delta[q].items(), key=lambda item: order[item[0]]):
            if q2 not in back:
                back[q2] = (q, e)
                todo.append(q2)
    return None


def time_order(
    routes: Mapping[str, Route],
    shared: set[str],
    workspace: Workspace,
    speeds: Mapping[str, float],
    events: Sequence[str],
) -> tuple[str, ...]:
    """The shared events of independent routes ordered by the time the last partner
    would reach each (the k-th takes matched; ties: task order)."""
    when: dict[tuple[str, int], float] = {}
    for r, route in routes.items():
        arr = arrivals(workspace, route.regions, speeds[r])
        seen: dict[str, int] = {}
        for k, e in route.events:
            if e in shared:
                n = seen[e] = seen.get(e, -1) + 1
                when[e, n] = max(when.get((e, n), 0.0), arr[k])
    rank = {e: i for i, e in enumerate(events)}
    return tuple(e for (e, _), _t in sorted(when.items(),
                                            key=lambda kv: (kv[1], rank[kv[0][0]], kv[0][1])))


def sequenced(subtask: Automaton, shared: set[str], order: Sequence[str]) -> Automaton:
    """``subtask`` restricted to words whose shared events are exactly ``order``
    (the robot's own events stay free)."""
    names = subtask.alphabet.names
    mine = [e for e in order if e in names]
    free = sum(1 << i for i, e in enumerate(names) if e not in shared)
    edges = []
    for k in range(len(mine) + 1):
        if free:
            edges.append(Edge(k, free, k))
        if k < len(mine):
            edges.append(Edge(k, 1 << names.index(mine[k]), k + 1))
    n = len(mine) + 1
    counter = Automaton(alphabet=Events(names), num_states=n, initial=(0,), edges=tuple(edges),
                        state_marks=tuple(int(k == n - 1) for k in range(n)), semantics="finite")
    return compose([subtask, counter])
