"""Joint timing of the robots' routes, and the re-check of the joint trace
(``docs/planning-team.md``, "Scheduling" and "Re-check").

Each robot moves along its route at its speed (Euclidean distance between region
centres / speed).  A private event happens when its robot is there; a shared
event (a rendezvous) happens when the last of its partners arrives, and the
others wait at the region until then; a robot's waits delay the rest of its
route.  The k-th take of a shared event by one partner is matched with the k-th
take by every other.  Events fire one at a time, always the one that can fire
earliest (ties: the first robot in mission order), so the firing order is the
order of times.  With a ``chain`` the events must fire in exactly that order
(the team product's plans).  When no event can fire while some are pending, the
robots' orders of shared events conflict (a cycle, or a count that differs) and
:class:`Deadlock` says who waits for what.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

from ltlkit.automata.automaton import Automaton
from ltlkit.planning.event_search import transitions
from ltlkit.planning.values import TimedEvent
from ltlkit.planning.workspace import Workspace

__all__ = [
    "Timeline",
    "Schedule",
    "Deadlock",
    "arrivals",
    "schedule",
    "run",
    "accepts",
    "accepts_lasso",
]


@dataclass(frozen=True)
class Timeline:
    """One robot's timed route: the arrival at each region (waits included) and its
    events with their times and waits."""

    robot: str
    regions: tuple[int, ...]
    arrivals: tuple[float, ...]
    events: tuple[TimedEvent, ...]


@dataclass(frozen=True)
class Schedule:
    """Every robot's timeline and the joint trace: ``(time, event)`` in firing order,
    each shared event once."""

    timelines: Mapping[str, Timeline]
    trace: tuple[tuple[float, str], ...]


@dataclass(frozen=True)
class Deadlock:
    """No event can fire: ``(robot, event it waits for)`` for each robot still waiting."""

    waiting: tuple[tuple[str, str], ...]

    def text(self) -> str:
        return "the robots' orders of shared events conflict: " + "; ".join(
            f"{r} waits for '{e}'" for r, e in self.waiting
        )


def arrivals(workspace: Workspace, regions: Sequence[int], speed: float) -> list[float]:
    """The arrival time at each region of a walk, without waits."""
    out = [0.0]
    for a, b in zip(regions, regions[1:], strict=False):
        out.append(out[-1] + workspace.distance(a, b) / speed)
    return out


def schedule(
    routes: Mapping[str, tuple[Sequence[int], Sequence[tuple[int, str]]]],
    speeds: Mapping[str, float],
    partners: Mapping[str, tuple[str, ...]],
    workspace: Workspace,
    *,
    chain: Sequence[str] | None = None,
) -> Schedule | Deadlock:
    """Time the ``routes`` (robot → (regions, events at region indices)) jointly.

    ``partners[e]`` are the robots that take ``e`` together (all of them in
    ``routes``); see the module doc for the rules.
    """
    robots = list(routes)
    base = {r: arrivals(workspace, routes[r][0], speeds[r]) for r in robots}
    events = {r: list(routes[r][1]) for r in robots}
    ptr = dict.fromkeys(robots, 0)
    delay = dict.fromkeys(robots, 0.0)
    timed: dict[str, list[tuple[int, TimedEvent]]] = {r: [] for r in robots}
    trace: list[tuple[float, str]] = []
    last = 0.0
    while True:
        best: tuple[float, str] | None = None
        for r in robots:
            if ptr[r] >= len(events[r]):
                continue
            e = events[r][ptr[r]][1]
            if chain is not None and (len(trace) >= len(chain) or chain[len(trace)] != e):
                continue
            group = partners[e]
            if group[0] != r and r in group:
                continue  # considered with its first partner
            if any(ptr[p] >= len(events[p]) or events[p][ptr[p]][1] != e for p in group):
                continue
            t = max(base[p][events[p][ptr[p]][0]] + delay[p] for p in group)
            t = max(t, last)
            if best is None or t < best[0]:
                best = (t, e)
        if best is None:
            break
        t, e = best
        for p in partners[e]:
            k = events[p][ptr[p]][0]
            wait = t - (base[p][k] + delay[p])
            delay[p] += wait
            region = workspace.names[routes[p][0][k]]
            timed[p].append((k, TimedEvent(t, e, region, wait)))
            ptr[p] += 1
        trace.append((t, e))
        last = t
    stuck = tuple((r, events[r][ptr[r]][1]) for r in robots if ptr[r] < len(events[r]))
    if stuck:
        return Deadlock(stuck)
    timelines = {}
    for r in robots:
        shift = [0.0] * (len(base[r]) + 1)
        for k, ev in timed[r]:
            shift[k + 1] += ev.wait
        acc, times = 0.0, []
        for k, b in enumerate(base[r]):
            acc += shift[k]
            times.append(b + acc)
        timelines[r] = Timeline(r, tuple(routes[r][0]), tuple(times),
                                tuple(ev for _, ev in timed[r]))
    return Schedule(MappingProxyType(timelines), tuple(trace))


def run(aut: Automaton, word: Sequence[str], state: int | None = None) -> int | None:
    """The state a deterministic event automaton reaches on ``word`` (None: undefined)."""
    delta = transitions(aut)
    q: int | None = aut.initial[0] if state is None else state
    for e in word:
        assert q is not None
        q = delta[q].get(e)
        if q is None:
            return None
    return q


def accepts(aut: Automaton, word: Sequence[str]) -> bool:
    """A finite-word automaton ends ``word`` in a marked state."""
    q = run(aut, word) if aut.initial else None
    return q is not None and bool(aut.state_marks[q] & 1)


def accepts_lasso(aut: Automaton, prefix: Sequence[str], cycle: Sequence[str]) -> bool:
    """A deterministic automaton with accepting states (bit 0) accepts ``prefix ·
    cycle^ω`` (``cycle`` non-empty): the turns from a repeated state pass an
    accepting state."""
    if not cycle or not aut.initial:
        return False
    delta = transitions(aut)

    def turn(q: int) -> tuple[int | None, bool]:
        hit = False
        for e in cycle:
            nxt = delta[q].get(e)
            if nxt is None:
                return None, False
            q = nxt
            hit = hit or bool(aut.state_marks[q] & 1)
        return q, hit

    q = run(aut, prefix)
    seen: dict[int, bool] = {}
    while q is not None and q not in seen:
        q2, hit = turn(q)
        seen[q] = hit
        q = q2
    if q is None:
        return False
    start, hit = q, False
    while True:
        hit = hit or seen[q]
        q = turn(q)[0]
        assert q is not None
        if q == start:
            return hit
