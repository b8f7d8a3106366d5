"""The optimal baseline: least total expected completion time, by the Hungarian method.

Scheduling tasks on robots with robot-dependent durations p_rk = way_k / speed_r
(approach and moving distance, :attr:`.base.Task.way`) to minimise the sum of
completion times is an assignment problem (Horn 1973; Bruno, Coffman & Sethi 1974):
put task k in "position q from the end" of robot r at cost q·p_rk + a_r, where a_r
is when r becomes free, since a task q-th from the end delays q completions on r.
``scipy.optimize.linear_sum_assignment`` solves it exactly; each robot then runs its
tasks from the highest position down.

Only robots that can move a box alone are considered for it (cost ∞ otherwise);
tasks no single robot can move are then given, in order, to a minimal coalition
of the robots free earliest (:mod:`.schedule`).  The objective ignores release times
and windows (with them the problem is NP-hard); a task still does not start before
its t_b.  The score printed is the expected completion time.  Reliabilities are
hidden, so "expected" is the nominal duration.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import linear_sum_assignment

from ltlkit.errors import LimitError
from reputation.allocators.base import Plan, Problem
from reputation.allocators.schedule import Schedule
from reputation.state import ReputationState

__all__ = ["OptimalAllocator", "MAX_ENTRIES"]

#: Largest cost matrix (tasks × robot positions) the baseline builds.
MAX_ENTRIES = 20_000_000


@dataclass(frozen=True)
class OptimalAllocator:
    """Minimum Σ expected completion time over single-robot tasks (Hungarian)."""

    name: str = "optimal"

    def allocate(
        self, problem: Problem, state: ReputationState | None = None, *, seed: int | None = None
    ) -> Plan:
        schedule = Schedule(problem)
        need = np.array([t.need for t in problem.tasks], dtype=float)
        dist = np.array([t.way for t in problem.tasks], dtype=float)
        capable = schedule.thrust[:, None] > need[None, :]  # robots × tasks
        singles = np.flatnonzero(capable.any(axis=0))
        n, m = len(problem.robots), singles.size
        if m:
            if m * n * m > MAX_ENTRIES:
                raise LimitError(
                    f"the optimal baseline would build a {m}×{n * m} cost matrix "
                    f"(more than {MAX_ENTRIES} entries); use fewer tasks or another method"
                )
            p = dist[singles][:, None] / schedule.speed[None, :]  # tasks × robots
            q = np.arange(1, m + 1)
            cost = p[:, :, None] * q[None, None, :] + (schedule.free - problem.time)[None, :, None]
            cost = np.where(capable[:, singles].T[:, :, None], cost, np.inf).reshape(m, n * m)
            rows, cols = linear_sum_assignment(cost)
            robot, position = np.divmod(cols, m)
            for r in range(n):
                mine = rows[robot == r]
                for k in mine[np.argsort(-position[robot == r], kind="stable")]:
                    task = int(singles[k])
                    start = max(schedule.release(task), float(schedule.free[r]))
                    schedule.place(task, (r,), start, None)
        for k in np.flatnonzero(~capable.any(axis=0)):
            schedule.assign_team(int(k), np.zeros(n), schedule.release(int(k)))
        for k, a in schedule.assignments.items():
            schedule.assignments[k] = replace(a, score=a.end)
        return schedule.plan(self.name)
