"""The one allocation interface: tasks and robots in, a :class:`Plan` out.

A :class:`Task` needs a thrust (N) that its robot, or the summed thrust of its
coalition, must *strictly* exceed (§4.1: "the thrust provided by the robot is greater
than the needed thrust of the box"), and may carry a periodical constraint
(t_b, t_e) (§2).  A :class:`Robot` has a thrust, a speed and the time it becomes
available.  An :class:`Allocator` turns a :class:`Problem` and, if it uses one, a
reputation state into a :class:`Plan`: per task one robot or a coalition, a start
time, the expected end (start + :meth:`Task.way` / speed of the slowest member) and
the score the method chose it by.  A robot's hidden ``reliability`` travels in the
problem for the ``oracle`` method alone (an upper bound); no other method reads it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Protocol

from ltlkit.errors import SpecError
from reputation.state import ReputationState

__all__ = ["Task", "Robot", "Problem", "Assignment", "Plan", "Allocator"]


@dataclass(frozen=True, kw_only=True)
class Task:
    """A task (box): ``need`` in N, ``window`` (t_b, t_e) in s, ``distance`` (the box's
    moving distance) in m; ``approach``: the robot's way besides pushing (to the box
    and back), m (0 for an abstract problem; the simulator's layout estimate,
    docs/simulation.md "Expected durations")."""

    name: str
    need: float
    window: tuple[float, float] | None = None
    distance: float = 1.0
    approach: float = 0.0

    def __post_init__(self) -> None:
        if self.need < 0 or self.distance < 0 or self.approach < 0:
            raise SpecError(
                f"task '{self.name}': need, distance and approach must be >= 0", key=self.name
            )

    @property
    def way(self) -> float:
        """The way a robot covers for the task, m: approach + moving distance; every
        method's expected duration is ``way / speed``."""
        return self.approach + self.distance
        if self.window is not None and self.window[0] > self.window[1]:
            raise SpecError(f"task '{self.name}': window must have t_b <= t_e", key=self.name)


@dataclass(frozen=True, kw_only=True)
class Robot:
    """A robot: ``thrust`` in N, ``speed`` in m/s, free from time ``available``;
    ``reliability`` (hidden: only the ``oracle`` method reads it)."""

    name: str
    thrust: float
    speed: float = 1.0
    available: float = 0.0
    reliability: float | None = None

    def __post_init__(self) -> None:
        if self.thrust < 0 or self.speed <= 0:
            raise SpecError(f"robot '{self.name}': need thrust >= 0 and speed > 0", key=self.name)
        if self.reliability is not None and not 0.0 <= self.reliability <= 1.0:
            raise SpecError(f"robot '{self.name}': reliability must lie in [0, 1]", key=self.name)


@dataclass(frozen=True, kw_only=True)
class Problem:
    """What to allocate.  ``allocator``: the robot that allocates (the commander of
    §4.1; reputation is seen from it).  ``bids``: robots × tasks (eq. 16), for the
    auction.  ``window``: a default window length for tasks without one (Table 2:
    r_e = r_b + 30 s, counted from the start).  ``time``: when the plan is made.
    ``rotation``: how many tasks the method has issued before this problem (a
    reallocation continues the sequence's rotation from it: task k of this problem is
    task number rotation + k + 1)."""

    tasks: tuple[Task, ...]
    robots: tuple[Robot, ...]
    allocator: str | None = None
    bids: tuple[tuple[float, ...], ...] | None = None
    window: float | None = None
    time: float = 0.0
    rotation: int = 0

    def __post_init__(self) -> None:
        if not self.robots:
            raise SpecError("an allocation problem needs at least one robot", key="robots")
        for what, names in (
            ("robot", [r.name for r in self.robots]),
            ("task", [t.name for t in self.tasks]),
        ):
            if len(set(names)) != len(names):
                raise SpecError(f"duplicate {what} names in the allocation problem", key=what)
        if self.allocator is not None and self.allocator not in {r.name for r in self.robots}:
            raise SpecError(
                f"the allocating robot '{self.allocator}' is not in the fleet", key="allocator"
            )
        if self.bids is not None:
            if len(self.bids) != len(self.robots) or any(
                len(r) != len(self.tasks) for r in self.bids
            ):
                raise SpecError(
                    f"the bid matrix must be {len(self.robots)} robots × {len(self.tasks)} tasks",
                    key="bids",
                )


@dataclass(frozen=True, kw_only=True)
class Assignment:
    """Task ``task`` goes to ``robots`` (one, or a coalition), starting at ``start``
    and expected to end at ``end``; it is withdrawn if not done by ``deadline``.
    ``delegated_from`` names the robot that was chosen first and forwarded it."""

    task: str
    robots: tuple[str, ...]
    start: float
    end: float
    score: float | None = None
    deadline: float | None = None
    delegated_from: str | None = None

    @property
    def is_coalition(self) -> bool:
        return len(self.robots) > 1


@dataclass(frozen=True, kw_only=True)
class Plan:
    """The assignments of one method, in task order, and the tasks no robot or
    coalition of the fleet can do."""

    method: str
    assignments: tuple[Assignment, ...]
    unassigned: tuple[str, ...] = ()

    @property
    def by_task(self) -> Mapping[str, Assignment]:
        return MappingProxyType({a.task: a for a in self.assignments})

    @property
    def makespan(self) -> float:
        """The expected end of the last task (0 for an empty plan)."""
        return max((a.end for a in self.assignments), default=0.0)


class Allocator(Protocol):
    """Every method: ``allocate(problem, state, seed=...) -> Plan``."""

    @property
    def name(self) -> str: ...

    def allocate(
        self, problem: Problem, state: ReputationState | None = None, *, seed: int | None = None
    ) -> Plan: ...
