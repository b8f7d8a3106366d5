"""``greedy``: the control that ignores reputation.

Each task, in order, goes to the capable robot free earliest (ties: fleet order), or,
if no robot moves it alone, to a minimal coalition of the robots free earliest
(:mod:`.schedule`); no reputation state is read.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reputation.allocators.base import Plan, Problem
from reputation.allocators.schedule import Schedule
from reputation.state import ReputationState

__all__ = ["GreedyAllocator"]


@dataclass(frozen=True)
class GreedyAllocator:
    """Earliest-free capable robot, reputation ignored."""

    name: str = "greedy"

    def allocate(
        self, problem: Problem, state: ReputationState | None = None, *, seed: int | None = None
    ) -> Plan:
        schedule = Schedule(problem)
        zeros = np.zeros(len(problem.robots))
        for k in range(len(problem.tasks)):
            schedule.assign_team(k, zeros, schedule.release(k), record_score=False)
        return schedule.plan(self.name)
