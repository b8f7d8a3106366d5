"""A robot of a recurrence group of a global task (a deterministic Büchi A_S, planned
for one robot; ``docs/navigation.md``, "Recurrence groups"): its lasso as an agenda of
``turns`` turns.

The planner's lasso (:func:`ltlkit.planning.event_search.lasso_route`) has a prefix
ending with a take into an accepting state at region ``s``, and a cycle from ``s`` back
to ``s`` that ends with the same take.  The agenda is the prefix's regions, then the
cycle's regions after ``s``, ``turns`` times; each turn ends with the accepting take, so
after the last turn A_S is in an accepting state it has been in before.  The route is
searched again here from the same inputs (the plan's ``RobotPlan`` keeps region names
and times, not the step at which each event is taken).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from ltlkit.automata.automaton import Automaton
from ltlkit.planning.event_search import Lasso, lasso_route
from ltlkit.planning.workspace import Workspace

__all__ = ["Agenda", "lasso_agenda", "recurrence_agenda"]


@dataclass(frozen=True)
class Agenda:
    """A route as the executor drives it: regions, the events to take at each step,
    where the turns of the suffix begin and the suffix."""

    path: tuple[int, ...]
    events_at: tuple[tuple[str, ...], ...]
    cycle_from: int
    suffix: tuple[int, ...]


def lasso_agenda(lasso: Lasso, turns: int) -> Agenda:
    """``lasso`` driven as its prefix, then ``turns`` turns of its cycle."""
    pre, cyc = lasso.prefix, lasso.cycle
    turn = cyc.regions[1:]
    m, n = len(pre.regions) - 1, len(turn)
    path = pre.regions + turn * turns
    at: list[list[str]] = [[] for _ in path]
    for k, e in pre.events:
        at[k].append(e)
    for j in range(turns):
        for k, e in cyc.events:
            at[m + j * n + k].append(e)
    return Agenda(path, tuple(tuple(x) for x in at), m + 1, turn)


def recurrence_agenda(
    workspace: Workspace, automaton: Automaton, offers: Mapping[int, tuple[str, ...]],
    start: int, turns: int, *, beta: float, max_states: int,
) -> Agenda | None:
    """The agenda of the least-cost lasso of ``automaton`` (A_S, or A_S from the state a
    robot is in) from ``start``; None when there is none."""
    lasso = lasso_route(workspace, automaton, offers, start, beta=beta, max_states=max_states)
    return None if lasso is None else lasso_agenda(lasso, turns)
