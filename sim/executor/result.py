"""What a run returns: :class:`SimulationResult` and its parts (plain, picklable values)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from reputation.allocators import Plan
from reputation.state import ReputationState
from sim.executor.monitor import MonitorVerdict
from sim.physics.layout import Layout

__all__ = ["AttemptRecord", "TaskOutcome", "RobotOutcome", "Frame", "SimulationResult"]

Point = tuple[float, float]


@dataclass(frozen=True)
class AttemptRecord:
    """One attempt at a task by a team, in simulated seconds from the run's start.

    ``result``: ``delivered``; ``stalled`` (the box did not move: the team cannot push
    it); ``broke down`` (a member's drive failed, drawn from its hidden reliability);
    ``overdue`` (not done by t_e); ``withdrawn`` (not picked up within the allocation's
    period); ``circular wait`` and ``stuck`` (a deadlock, resolved by reallocation);
    ``suspended`` (its robots were called away by a
    forwarded task; it is resumed later); ``superseded`` (the box reached area 3
    without this team, e.g. rolling on after a release).  ``broken``: the members that broke down.
    """

    task: str
    team: tuple[str, ...]
    dispatched: float
    reached: float | None
    pushing: float | None
    ended: float
    result: str
    broken: tuple[str, ...] = ()


@dataclass(frozen=True)
class TaskOutcome:
    """A task (box): when it was delivered (None: undone), by whom, after how many
    attempts and reallocations."""

    name: str
    delivered: float | None
    team: tuple[str, ...]
    attempts: int
    reallocations: int


@dataclass(frozen=True)
class RobotOutcome:
    """A robot's attempts: delivered, failed (of which breakdowns) and suspended."""

    name: str
    attempts: int
    successes: int
    failures: int
    breakdowns: int
    suspended: int


@dataclass(frozen=True)
class Frame:
    """The world at ``time``: robot positions and boxes' (x, y, angle), None if absent;
    ``links``: (robot, box, phase) of every robot working on a box (phase ``travel``,
    ``dock`` or ``push``, :class:`sim.executor.jobs.Phase`); ``broken``: robots broken down."""

    time: float
    robots: tuple[Point, ...]
    boxes: tuple[tuple[float, float, float] | None, ...]
    links: tuple[tuple[int, int, str], ...] = ()
    broken: tuple[int, ...] = ()


@dataclass(frozen=True, kw_only=True)
class SimulationResult:
    """One seeded run of a mission (:func:`sim.simulate`).

    Times are simulated seconds from the run's start.  ``completion_time`` is when the
    mission was over: every box delivered and every robot back in area 1 (event ``r``);
    ``math.inf`` when some task stayed undone or the time limit was reached.
    ``successes``, ``failures`` count attempts (a failure is stalled, broke down or
    overdue), ``reallocations`` tasks allocated again, ``forwards`` the ``FWD`` events,
    ``withdrawals`` attempts withdrawn before the box was picked up (the periodical
    constraint of §3.2) and ``deadlocks`` circular or unbounded waits the executor
    broke by reallocation (attempts ``circular wait`` and ``stuck``).
    ``state`` is the reputation state after the run's outcomes, ``plan`` the first
    plan, ``monitor`` the runtime monitor's verdict (None: the mission has no task
    automaton, or monitoring was off), ``reason`` why a run did not complete (a task
    given up, the time limit, the robots' automata allowing nothing more).
    """

    mission: str
    method: str
    seed: int
    trace: tuple[tuple[float, str], ...]
    completion_time: float
    last_delivery: float | None
    end_time: float
    steps: int
    successes: int
    failures: int
    reallocations: int
    forwards: int
    withdrawals: int
    deadlocks: int
    tasks: tuple[TaskOutcome, ...]
    robots: tuple[RobotOutcome, ...]
    attempts: tuple[AttemptRecord, ...]
    undone: tuple[str, ...]
    plan: Plan
    state: ReputationState
    monitor: MonitorVerdict | None
    layout: Layout
    frames: tuple[Frame, ...] = ()
    thrusts: tuple[float, ...] = ()
    needs: tuple[float, ...] = ()
    #: why the run did not complete (None when it did)
    reason: str | None = None

    @property
    def completed(self) -> bool:
        """Every task delivered and every robot back."""
        return math.isfinite(self.completion_time)

    @property
    def accepted(self) -> bool | None:
        """The monitor's verdict (None when nothing was monitored)."""
        return None if self.monitor is None else self.monitor.accepted

    def events(self) -> tuple[str, ...]:
        """The trace's event names, in order."""
        return tuple(e for _, e in self.trace)
