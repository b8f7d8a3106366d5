"""Allocation by expected completion: ``reputation``, ``beta`` and ``oracle``.

Each method predicts, per robot j, the chance p̂_j that an attempt succeeds, and gives
each task, in order, to the capable robot with the earliest *expected completion*

    wait_j + d_j + (1 − p̂_j)/p̂_j · (d_j + R)

where wait_j is how long the task waits for j (its free time after the release),
d_j = way / speed_j the duration (the approach to the box and its
moving distance, :attr:`~.base.Task.way`), and (1 − p̂)/p̂ the expected number of failed
attempts before a success (a geometric number of trials), each costing the duration
and the reallocation delay R (``reallocation_delay``; default the problem's window,
Table 2's 30 s, else 30 s: a failure is found out at the latest when the window
closes).  So a busy reliable robot may win over a free unreliable one.  A task no
robot moves alone goes to a minimal coalition of the robots free earliest with the
highest mean p̂ (:mod:`.schedule`), as in the paper's method.

The three methods differ only in p̂:

- ``reputation``: p̂_j = max(Γ(c, j, t), ``P_FLOOR``), Γ of eq. 6 seen from the
  allocating robot c at the plan's time: Γ ∈ [0, 1] is read as the success
  probability, floored so that no robot expects more than 19 retries.
- ``beta``: the beta reputation system of Jøsang & Ismail (2002), p̂_j = E_j =
  (r_j + 1)/(r_j + s_j + 2), with the state's success and failure evidence forgotten
  by λ per second of age (``params.forgetting``); a robot never seen has E = 1/2.
- ``oracle``: p̂_j = the robot's hidden reliability (an upper bound for experiments;
  the only method that reads it).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ltlkit.errors import LtlkitError
from reputation.allocators.base import Plan, Problem
from reputation.allocators.by_reputation import default_allocator, fleet_index, gamma_scores
from reputation.allocators.schedule import Schedule
from reputation.state import ReputationState

__all__ = [
    "P_FLOOR",
    "DEFAULT_DELAY",
    "place_each",
    "reallocation_delay",
    "ExpectedCompletionAllocator",
    "reputation_success",
    "beta_success",
    "oracle_success",
    "ReputationAllocator",
    "BetaAllocator",
    "OracleAllocator",
]

FloatArray = NDArray[np.float64]

#: The least predicted success: at most (1 − 0.05)/0.05 = 19 expected retries.
P_FLOOR = 0.05
#: The reallocation delay R without a window in the problem, s (Table 2's window).
DEFAULT_DELAY = 30.0

Predict = Callable[[Problem, ReputationState | None], FloatArray]


def reputation_success(problem: Problem, state: ReputationState | None) -> FloatArray:
    """p̂_j = Γ(c, j) (eq. 6) from the allocating robot c, floored at :data:`P_FLOOR`."""
    if state is None:
        raise LtlkitError("the reputation method needs a reputation state")
    scores = gamma_scores(problem, state)
    assert scores is not None
    return np.maximum(scores(default_allocator(problem, state)), P_FLOOR)


def beta_success(problem: Problem, state: ReputationState | None) -> FloatArray:
    """p̂_j = (r + 1)/(r + s + 2) with the evidence forgotten to the plan's time."""
    if state is None:
        raise LtlkitError("the beta method needs a reputation state (its evidence)")
    ev = state.evidence[fleet_index(problem, state)]
    ev = ev * state.params.forgetting ** max(0.0, problem.time - state.clock)
    return np.asarray((ev[:, 0] + 1.0) / (ev.sum(axis=1) + 2.0), dtype=float)


def oracle_success(problem: Problem, state: ReputationState | None) -> FloatArray:
    """p̂_j = the hidden reliability (1 where the problem does not give one)."""
    rel = [1.0 if r.reliability is None else r.reliability for r in problem.robots]
    return np.maximum(np.array(rel, dtype=float), P_FLOOR)


@dataclass(frozen=True)
class ExpectedCompletionAllocator:
    """Each task to the capable robot of earliest expected completion (module docs)."""

    name: str
    predict: Predict
    reallocation_delay: float | None = None

    def allocate(
        self, problem: Problem, state: ReputationState | None = None, *, seed: int | None = None
    ) -> Plan:
        p = self.predict(problem, state)
        retries = (1.0 - p) / p  # expected failures before a success
        delay = reallocation_delay(problem, self.reallocation_delay)

        def cost(start: FloatArray, release: float, duration: FloatArray) -> FloatArray:
            return start - release + duration + retries * (duration + delay)

        return place_each(problem, Schedule(problem), p, p, cost, self.name)


def reallocation_delay(problem: Problem, given: float | None) -> float:
    """The delay a failure costs before the task is allocated again: ``given``, else the
    problem's window, else :data:`DEFAULT_DELAY`."""
    if given is not None:
        return given
    return problem.window if problem.window is not None else DEFAULT_DELAY


def place_each(
    problem: Problem,
    schedule: Schedule,
    p: FloatArray,
    team_weights: FloatArray,
    cost: Callable[[FloatArray, float, FloatArray], FloatArray],
    name: str,
    team: Callable[[int, float], object] | None = None,
) -> Plan:
    """Each task in turn to the capable robot of least ``cost(start, release, duration)``
    (arrays over the robots); a task that no robot moves alone goes to the best team by
    ``team_weights`` (:meth:`Schedule.assign_team`), or is placed by ``team(k, release)``
    when given."""
    thrust, speed, free = schedule.thrust, schedule.speed, schedule.free
    for k, task in enumerate(problem.tasks):
        release = schedule.release(k)
        capable = thrust > task.need
        if not capable.any():
            if team is None:
                schedule.assign_team(k, team_weights, release)
            else:
                team(k, release)
            continue
        start = np.maximum(free, release)
        duration = task.way / speed
        j = int(np.argmin(np.where(capable, cost(start, release, duration), np.inf)))
        schedule.place(k, (j,), float(start[j]), float(p[j]))
    return schedule.plan(name)


def ReputationAllocator(reallocation_delay: float | None = None) -> ExpectedCompletionAllocator:  # noqa: N802
    """``reputation``: expected completion with p̂ from Γ (module docs)."""
    return ExpectedCompletionAllocator("reputation", reputation_success, reallocation_delay)


def BetaAllocator(reallocation_delay: float | None = None) -> ExpectedCompletionAllocator:  # noqa: N802
    """``beta``: expected completion with the beta reputation's expectation."""
    return ExpectedCompletionAllocator("beta", beta_success, reallocation_delay)


def OracleAllocator(reallocation_delay: float | None = None) -> ExpectedCompletionAllocator:  # noqa: N802
    """``oracle``: expected completion with the hidden reliabilities."""
    return ExpectedCompletionAllocator("oracle", oracle_success, reallocation_delay)
