"""The list scheduler every method shares, with delegation (§2).

A method decides, task by task, *who* is asked (the sequence's robot k mod n, the
auction's winner, a random robot, the reputation's best).  :class:`Schedule` then
decides *when*: a task starts once its team is free and not before its release
(t_b of its window, or the plan's time, or the method's own issue time), and the
team is busy until the expected end, start + way / (speed of its slowest member), the
way being the approach to the box and its moving distance (:attr:`Task.way`).

Delegation: §2 "if the robot cannot complete the assigned task, the assigned task
can be delegated to other robots".  A robot asked for a task it cannot move alone
(thrust not strictly greater than the need) forwards it to the team
:meth:`Schedule.best_team` picks with the delegating robot's scores: the best
capable single robot among those free earliest, or, if no single robot can, a
minimal coalition (which may include the delegating robot) among the robots free
earliest.  Because the forward always reaches a capable team, no second delegation
is needed at planning time; a task that fails at run time is withdrawn and
reallocated (:mod:`reputation.periodic`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from reputation.allocators.base import Assignment, Plan, Problem
from reputation.allocators.coalition import minimal_coalition

__all__ = ["Schedule"]

FloatArray = NDArray[np.float64]


class Schedule:
    """Scratch state of one planning call (robot availability, assignments so far).

    ``delegation_scores(j)`` gives the scores robot j uses to pick whom to forward a
    task to (one per fleet robot); without it every candidate scores 0 and the
    earliest free, then the first in fleet order, is chosen.
    """

    def __init__(
        self,
        problem: Problem,
        delegation_scores: Callable[[int], FloatArray] | None = None,
    ) -> None:
        self.problem = problem
        self.names = tuple(r.name for r in problem.robots)
        self.thrust = np.array([r.thrust for r in problem.robots], dtype=float)
        self.speed = np.array([r.speed for r in problem.robots], dtype=float)
        self.free = np.maximum(
            np.array([r.available for r in problem.robots], dtype=float), problem.time
        )
        self.delegation_scores = delegation_scores
        self.assignments: dict[int, Assignment] = {}
        self.unassigned: list[int] = []

    # -- times

    def release(self, k: int, issued: float | None = None) -> float:
        """The earliest start of task k: not before t_b, the plan time, the issue time."""
        task = self.problem.tasks[k]
        t = self.problem.time if issued is None else max(self.problem.time, issued)
        return max(t, task.window[0]) if task.window is not None else t

    # -- choosing a team

    def best_team(
        self, need: float, release: float, score: FloatArray
    ) -> tuple[tuple[int, ...], float] | None:
        """The team for a task needing ``need`` N released at ``release``, and its start.

        A single capable robot if any exists: among those free at the earliest time one
        of them is, the highest score (ties: fleet order).  Otherwise a minimal
        coalition among the robots free at the earliest time enough of them are.
        ``None`` if the whole fleet together cannot exceed the need.
        """
        capable = self.thrust > need
        if capable.any():
            now = max(release, float(self.free[capable].min()))
            candidates = capable & (self.free <= now)
            j = int(np.argmax(np.where(candidates, score, -np.inf)))
            return (j,), now
        if self.thrust.sum() <= need:
            return None
        order = np.argsort(self.free, kind="stable")
        reach = int(np.flatnonzero(np.cumsum(self.thrust[order]) > need)[0])
        now = max(release, float(self.free[order[reach]]))
        team = minimal_coalition(self.thrust, need, score, self.free <= now)
        assert team is not None  # the robots free by `now` exceed the need
        return team, now

    # -- placing

    def place(
        self,
        k: int,
        team: tuple[int, ...],
        start: float,
        score: float | None,
        delegated_from: int | None = None,
    ) -> Assignment:
        task = self.problem.tasks[k]
        end = start + task.way / float(self.speed[list(team)].min())
        if task.window is not None:
            deadline: float | None = task.window[1]
        elif self.problem.window is not None:
            deadline = start + self.problem.window
        else:
            deadline = None
        a = Assignment(
            task=task.name,
            robots=tuple(self.names[i] for i in team),
            start=start,
            end=end,
            score=score,
            deadline=deadline,
            delegated_from=None if delegated_from is None else self.names[delegated_from],
        )
        self.free[list(team)] = end
        self.assignments[k] = a
        return a

    def assign_team(
        self,
        k: int,
        score: FloatArray,
        release: float,
        *,
        delegated_from: int | None = None,
        record_score: bool = True,
    ) -> Assignment | None:
        """Give task k to :meth:`best_team` under ``score``; the score of a coalition
        is its members' mean.  ``None`` (and task k unassigned) if no team exists."""
        found = self.best_team(self.problem.tasks[k].need, release, score)
        if found is None:
            self.unassigned.append(k)
            return None
        team, start = found
        value = float(np.mean(score[list(team)])) if record_score else None
        return self.place(k, team, start, value, delegated_from)

    def ask(self, k: int, j: int, release: float, score: float | None = None) -> Assignment | None:
        """Robot j is asked for task k: it does it if it can move the box alone,
        otherwise it delegates (forwards) the task."""
        if self.thrust[j] > self.problem.tasks[k].need:
            return self.place(k, (j,), max(release, float(self.free[j])), score)
        return self.delegate(k, j, release)

    def delegate(self, k: int, j: int, release: float) -> Assignment | None:
        """Robot j forwards task k to the team it scores best (see the module docs)."""
        if self.delegation_scores is None:
            return self.assign_team(
                k, np.zeros(len(self.names)), release, delegated_from=j, record_score=False
            )
        return self.assign_team(k, self.delegation_scores(j), release, delegated_from=j)

    def plan(self, method: str) -> Plan:
        ks = sorted(self.assignments)
        return Plan(
            method=method,
            assignments=tuple(self.assignments[k] for k in ks),
            unassigned=tuple(self.problem.tasks[k].name for k in sorted(self.unassigned)),
        )
