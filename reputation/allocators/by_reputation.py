"""Allocation by reputation as the paper does it (§3.2, §4.1): ``reputation-paper``.

The allocating robot i (the commander: R2 in the three-robot story, by default the
robot with the highest individual reputation Ω) gives each task, in order, to the
capable robot with the highest overall reputation Γ(i, j, t) (eq. 6) among those
free at the earliest time one of them is; a task no robot can move alone goes to a
minimal coalition with the highest mean Γ (:mod:`.coalition`).  Γ is evaluated once,
at the plan's time: the commander decides with the reputation it has then.

The allocating robot may take a task itself; its Γ(i, i) uses Θ(i, i) = DRM[i][i] = 1
(eq. 10) in the ``paper`` dynamics and Ω_i in the calibrated one (where a robot alone
in its unit also has Ψ(D_i, D_i) = Ω_i, :mod:`reputation.queries`).  In the three-robot
data this reproduces §4.1's story: R2 takes D1, D2 (6 N) goes to R1 + R3 (7 N)
because R2 is busy, and D3 waits for R3.  The method ``reputation``
(:mod:`.expected`) may instead wait for a busy reliable robot.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ltlkit.errors import LtlkitError
from reputation.allocators.base import Plan, Problem
from reputation.allocators.schedule import Schedule
from reputation.queries import overall_block
from reputation.state import ReputationState

__all__ = ["PaperReputationAllocator", "gamma_scores", "default_allocator", "fleet_index"]

FloatArray = NDArray[np.float64]


def fleet_index(problem: Problem, state: ReputationState) -> NDArray[np.intp]:
    missing = [r.name for r in problem.robots if r.name not in state.robots]
    if missing:
        raise LtlkitError(f"robots not in the reputation state: {', '.join(missing)}")
    return np.array([state.index(r.name) for r in problem.robots], dtype=np.intp)


def gamma_scores(
    problem: Problem, state: ReputationState | None
) -> Callable[[int], FloatArray] | None:
    """``scores(j)``: Γ(j, ·, problem.time) over the fleet, in fleet order (eq. 6);
    ``None`` without a state.  Rows are computed once and kept for the call."""
    if state is None:
        return None
    index = fleet_index(problem, state)
    cols = None if np.array_equal(index, np.arange(len(state.robots))) else index
    rows: dict[int, FloatArray] = {}

    def scores(j: int) -> FloatArray:
        if j not in rows:
            rows[j] = overall_block(state, problem.time, [index[j]], cols)[0]
        return rows[j]

    return scores


def default_allocator(problem: Problem, state: ReputationState) -> int:
    """The fleet index of the allocating robot: ``problem.allocator`` or else the one
    with the highest Ω (§4.1: "R2 is given the highest reputation value who is
    responsible for sending arranged commands"); ties go to the first."""
    if problem.allocator is not None:
        return [r.name for r in problem.robots].index(problem.allocator)
    omega = state.omega[fleet_index(problem, state)]
    return int(np.argmax(omega))


@dataclass(frozen=True)
class PaperReputationAllocator:
    """Each task to the capable robot (or minimal coalition) of highest Γ among the
    earliest free."""

    name: str = "reputation-paper"

    def allocate(
        self, problem: Problem, state: ReputationState | None = None, *, seed: int | None = None
    ) -> Plan:
        if state is None:
            raise LtlkitError(f"the {self.name} method needs a reputation state")
        scores = gamma_scores(problem, state)
        assert scores is not None
        row = scores(default_allocator(problem, state))
        schedule = Schedule(problem, scores)
        for k in range(len(problem.tasks)):
            schedule.assign_team(k, row, schedule.release(k))
        return schedule.plan(self.name)
