"""Sequence ("order") allocation and simultaneous allocation (§4.1, §4.2).

Task N (counting from 1) goes to robot N mod n, where remainder 0 is the last
robot: §4.1 lists the remainders 1, 2, …, 6, 0 for tasks assigned to R1, …, R7.
(§4.1 writes "N mod 3" for its seven robots; a defect of the paper: read N mod 7, i.e.
mod the number of robots.)  One assignment is issued per ``interval``: task N is
issued at (N − 1)·interval after the plan's time (30 s in §4.2); simultaneous
allocation is the same with interval 0.  A robot asked for a box it cannot move
alone delegates it (:mod:`.schedule`), using Γ when a state is given.

A reallocation continues the rotation (``Problem.rotation``: the tasks issued
before): the n-th task issued overall goes to robot n mod n' of the robots it may
go to (n' of them), so repeat attempts are spread over the fleet instead of always
falling on the first robot.
"""

from __future__ import annotations

from dataclasses import dataclass

from ltlkit.errors import SpecError
from reputation.allocators.base import Plan, Problem
from reputation.allocators.by_reputation import gamma_scores
from reputation.allocators.schedule import Schedule
from reputation.state import ReputationState

__all__ = ["SequenceAllocator", "SimultaneousAllocator", "sequence_robot"]


def sequence_robot(task_number: int, robots: int) -> int:
    """The 0-based robot index for 1-based ``task_number``: N mod n, 0 → the last."""
    r = task_number % robots
    return (r if r else robots) - 1


@dataclass(frozen=True)
class SequenceAllocator:
    """Task N → robot N mod n, one assignment per ``interval`` seconds."""

    interval: float = 30.0
    name: str = "sequence"

    def __post_init__(self) -> None:
        if not self.interval >= 0:
            raise SpecError(
                f"the allocation interval must be >= 0, not {self.interval}", key="interval"
            )

    def allocate(
        self, problem: Problem, state: ReputationState | None = None, *, seed: int | None = None
    ) -> Plan:
        schedule = Schedule(problem, gamma_scores(problem, state))
        n = len(problem.robots)
        for k in range(len(problem.tasks)):
            issued = problem.time + k * self.interval
            number = problem.rotation + k + 1
            schedule.ask(k, sequence_robot(number, n), schedule.release(k, issued))
        return schedule.plan(self.name)


def SimultaneousAllocator() -> SequenceAllocator:  # noqa: N802 - a preset, named like a class
    """Simultaneous allocation: the sequence with allocation interval 0 s (§4.2)."""
    return SequenceAllocator(interval=0.0, name="simultaneous")
