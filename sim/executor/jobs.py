"""The executor's state: jobs (a task given to a team), attempts at them, robots, boxes.

Plain mutable records, one set per run (docs/simulation.md, "The executor").  A
*job* is an assignment of the plan or of a reallocation: a box, a team, the time it
may start and its place in every member's queue (``key``: forwarded jobs first, then
by planned start).  An *attempt* is a team working on a job; it moves through the
phases of :class:`Phase` and ends with one of :data:`RESULTS`.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from enum import Enum

from reputation.allocators import Assignment
from sim.physics.behaviours import Behaviour, Stand

__all__ = ["Phase", "BoxState", "Source", "RESULTS", "Job", "Attempt", "RobotState"]


class Phase(Enum):
    """Where an attempt is: the team goes to its places behind the box (``TRAVEL``),
    closes in until every member touches it (``DOCK``), pushes it (``PUSH``)."""

    TRAVEL = "travel"
    DOCK = "dock"
    PUSH = "push"


class BoxState(Enum):
    """A box waits for its lane, is in the world, was delivered or was given up."""

    WAITING = "waiting"
    PRESENT = "present"
    DELIVERED = "delivered"
    UNDONE = "undone"


class Source(Enum):
    """Where a job comes from: the first plan, or a reallocation (``FWD``)."""

    PLAN = "plan"
    FORWARD = "forward"


#: How an attempt can end (:class:`sim.executor.result.AttemptRecord`'s ``result``).
RESULTS = (
    "delivered",
    "stalled",
    "broke down",
    "overdue",
    "withdrawn",
    "circular wait",
    "stuck",
    "suspended",
    "superseded",
)


@dataclass(eq=False)
class Job:
    """A task given to a team (see the module docs)."""

    id: int
    box: int
    team: tuple[int, ...]
    start: float
    key: tuple[float, ...]
    deadline: float | None
    source: Source
    assignment: Assignment
    delegated_from: int | None = None
    announced: set[int] = field(default_factory=set)
    forwarded: bool = False
    attempt: Attempt | None = None


@dataclass(eq=False)
class Attempt:
    """A team's attempt at a job.  ``pickup_by``: the periodical constraint's t_e for
    picking the box up (the allocation's window from the time the team took the job
    up); ``deadline``: the delivery deadline (an explicit window's t_e, or r_b +
    window from the pick-up, Table 2); ``ref_*``: the stall test's reference (where
    the box was, and since when); ``breaks``: the members that will break down, with
    how far into the push."""

    job: Job
    dispatched: float
    offsets: dict[int, float]
    phase: Phase = Phase.TRAVEL
    joined: list[int] = field(default_factory=list)
    reached: float | None = None
    pushing: float | None = None
    on_x: float = 0.0
    on_y: float = 0.0
    ref_x: float = 0.0
    ref_y: float = 0.0
    ref_t: float = 0.0
    decided: bool = False
    pickup_by: float | None = None
    deadline: float | None = None
    breaks: dict[int, float] = field(default_factory=dict)
    broken: list[int] = field(default_factory=list)
    box_seen: bool = False
    #: where the box was when the members' places were last computed
    placed_at: tuple[float, float] | None = None
    #: step before which a look at this travelling attempt finds nothing new while
    #: its box sleeps (:func:`sim.executor.phases.travel`)
    idle_until: int = 0
    #: waiting for the robots' automata (:mod:`sim.executor.gating`) to allow its next event,
    #: since ``held_at`` (a held push's delivery deadline moves on by the wait)
    held: bool = False
    held_at: float = 0.0


@dataclass(eq=False)
class RobotState:
    """A robot during a run: its queue of jobs, its attempt, what it is doing, and its
    counts.  ``rng``: its own breakdown stream."""

    index: int
    name: str
    speed: float
    reliability: float
    home: tuple[float, float]
    rng: random.Random
    queue: list[Job] = field(default_factory=list)
    attempt: Attempt | None = None
    behaviour: Behaviour = field(default_factory=Stand)
    going_home: bool = False
    at_home: bool = True
    #: the lane it stands by at (its due jobs' boxes wait for their lanes), or None
    standby: int | None = None
    attempts: int = 0
    successes: int = 0
    failures: int = 0
    breakdowns: int = 0
    suspended: int = 0
