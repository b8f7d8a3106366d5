"""Auction allocation (§4.1): the highest bid wins each task.

The bids come from a bid function ``bid(robot, task) -> float`` or from a bid
matrix, robots × tasks, as in eq. 16 (in the problem's ``bids`` when the allocator
has neither).  Ties go to the first robot in fleet order.  With eq. 16 the winners
of tasks 01-07 are R5, R6, R1, R7, R4, R2, R3; columns 08-14 repeat 01-07
(a defect of the paper), and so do the winners.  A winner that cannot move the box
alone delegates it (:mod:`.schedule`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ltlkit.errors import LtlkitError
from reputation.allocators.base import Plan, Problem, Robot, Task
from reputation.allocators.by_reputation import gamma_scores
from reputation.allocators.schedule import Schedule
from reputation.state import ReputationState

__all__ = ["AuctionAllocator", "auction_winners"]


def auction_winners(bids: np.ndarray) -> np.ndarray:
    """For each task (column) the index of the robot (row) with the highest bid."""
    return np.argmax(np.asarray(bids, dtype=float), axis=0)


@dataclass(frozen=True)
class AuctionAllocator:
    """Highest bid wins; ``bids`` (robots × tasks) or ``bid(robot, task)``."""

    bids: tuple[tuple[float, ...], ...] | None = None
    bid: Callable[[Robot, Task], float] | None = None
    name: str = "auction"

    def _matrix(self, problem: Problem) -> np.ndarray:
        if self.bid is not None:
            return np.array([[self.bid(r, t) for t in problem.tasks] for r in problem.robots])
        bids = self.bids if self.bids is not None else problem.bids
        if bids is None:
            raise LtlkitError("the auction needs a bid matrix (spec key 'bids') or a bid function")
        matrix = np.array(bids, dtype=float)
        if matrix.shape != (len(problem.robots), len(problem.tasks)):
            raise LtlkitError(
                f"the bid matrix is {matrix.shape[0]}×{matrix.shape[1]}, but there are "
                f"{len(problem.robots)} robots and {len(problem.tasks)} tasks"
            )
        return matrix

    def allocate(
        self, problem: Problem, state: ReputationState | None = None, *, seed: int | None = None
    ) -> Plan:
        matrix = self._matrix(problem).reshape(len(problem.robots), len(problem.tasks))
        schedule = Schedule(problem, gamma_scores(problem, state))
        for k, j in enumerate(auction_winners(matrix)):
            schedule.ask(k, int(j), schedule.release(k), float(matrix[j, k]))
        return schedule.plan(self.name)
