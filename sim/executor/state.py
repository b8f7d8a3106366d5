"""The run's state, in small records (docs/simulation.md, "The run's state").

One record per concern: :class:`Clock` (the time and when housekeeping is due),
:class:`Boxes` (the boxes' states, lanes and outcomes), :class:`Motion` (which
robots the step loop drives), :class:`Work` (the jobs and the attempts under way),
:class:`Pending` (the tasks waiting to be forwarded), :class:`Tally` (the run's
counts) and :class:`Log` (the trace, the attempts' records, the frames); together
they make :class:`sim.executor.run.RunState`.  A robot's own record
(:class:`sim.executor.jobs.RobotState`) holds no reference to the run's sets:
whether it is driven is asked of :class:`Motion`.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field

from sim.executor.jobs import Attempt, BoxState, Job, RobotState
from sim.executor.result import AttemptRecord, Frame
from sim.physics.behaviours import Behaviour

__all__ = ["Clock", "Boxes", "Motion", "Work", "Pending", "Tally", "Log"]


@dataclass(eq=False)
class Motion:
    """Which robots the step loop drives.  ``movers``: the robots driven every step
    (a robot at rest and holding still is parked, not driven, until its behaviour
    changes); ``coasting``: the movers not asked for a velocity until their
    behaviour's ``until``; ``driven``: the movers that do not coast (the ones the
    step loop asks, kept so that it does not pass over the coasting ones at every
    step); ``wakes``: when each coasting robot is asked again, ``(step, robot)`` in
    a heap (:mod:`sim.executor.stepping`)."""

    movers: set[int] = field(default_factory=set)
    coasting: set[int] = field(default_factory=set)
    driven: set[int] = field(default_factory=set)
    wakes: list[tuple[int, int]] = field(default_factory=list)

    def moving(self, i: int) -> bool:
        """Robot i is driven every step."""
        return i in self.movers

    def start(self, i: int) -> None:
        """Drive robot i every step from the next one on."""
        self.movers.add(i)
        if i not in self.coasting:
            self.driven.add(i)

    def park(self, i: int) -> None:
        """Robot i is at rest: not driven again until its behaviour changes."""
        self.movers.discard(i)
        self.coasting.discard(i)
        self.driven.discard(i)

    def follow(self, robot: RobotState, behaviour: Behaviour) -> None:
        """``robot`` does ``behaviour`` from the next step on."""
        robot.behaviour = behaviour
        self.movers.add(robot.index)
        self.coasting.discard(robot.index)
        self.driven.add(robot.index)

    def coast(self, i: int) -> None:
        """Mover i coasts: it is not asked for a velocity until it is woken."""
        self.coasting.add(i)
        self.driven.discard(i)

    def wake(self, i: int) -> None:
        """Robot i, if it coasts, is asked for a velocity again from now on."""
        if i in self.coasting:
            self.coasting.discard(i)
            self.driven.add(i)


@dataclass(eq=False)
class Clock:
    """The run's time.  ``t``: the simulated time, ``step_count`` × ``dt``;
    ``next_check``: when housekeeping is due next (a job's start, a deadline), and
    ``dirty``: something changed that housekeeping must see (a job added or dropped,
    an attempt ended, a box delivered); ``last_event``: when the last event was
    emitted (the deadlock test's wait)."""

    dt: float
    t: float = 0.0
    step_count: int = 0
    next_check: float = 0.0
    dirty: bool = True
    last_event: float = 0.0


@dataclass(eq=False)
class Work:
    """The jobs and the attempts.  ``jobs``: every job of the run, in the order they
    were made (dropped ones too); ``timed``: those with a deadline, in that order;
    ``box_jobs``: each box's jobs not dropped yet; ``attempts``: the attempts under
    way, in the order they began (the order they are advanced in)."""

    jobs: list[Job]
    timed: list[Job]
    box_jobs: list[list[Job]]
    attempts: list[Attempt]
    #: how often an attempt has begun or ended (``attempts`` changed)
    changes: int = 0
    #: the step loop's look-ahead (:func:`sim.executor.stepping.after_step`): the
    #: attempts it looks at (``awake``, at ``awake_at`` in ``awake_all``, the list of
    #: attempts then) until step ``awake_until``, while ``world.epoch`` and
    #: ``changes`` are still ``awake_epoch`` and ``awake_changes`` (-1: look again)
    awake: list[Attempt] = field(default_factory=list)
    awake_at: list[int] = field(default_factory=list)
    awake_all: list[Attempt] = field(default_factory=list)
    awake_until: int = 0
    awake_epoch: int = -1
    awake_changes: int = -1

    @classmethod
    def empty(cls, boxes: int) -> Work:
        """No jobs yet for ``boxes`` boxes."""
        return cls([], [], [[] for _ in range(boxes)], [])


@dataclass(eq=False)
class Pending:
    """The allocating robot's forwards (:mod:`sim.executor.forwarding`): the jobs
    waiting to be forwarded (``jobs``, queued since ``since``), how many batches
    it has forwarded, and its random stream for the reallocations."""

    rng: random.Random
    jobs: list[Job] = field(default_factory=list)
    since: float = math.inf
    batches: int = 0


@dataclass(eq=False)
class Tally:
    """The run's counts: attempts that delivered or failed, reallocations, forwards,
    withdrawals and deadlocks resolved."""

    successes: int = 0
    failures: int = 0
    reallocations: int = 0
    forwards: int = 0
    withdrawals: int = 0
    deadlocks: int = 0


@dataclass(eq=False)
class Log:
    """What the run records: the timed trace, the attempts' records and the frames
    (one every ``frame_every`` steps; 0: none)."""

    frame_every: int = 0
    trace: list[tuple[float, str]] = field(default_factory=list)
    records: list[AttemptRecord] = field(default_factory=list)
    frames: list[Frame] = field(default_factory=list)


@dataclass(eq=False)
class Boxes:
    """The boxes (tasks) during a run, by index.  ``state``: each box's
    :class:`~sim.executor.jobs.BoxState` (``open``: how many are neither delivered nor
    given up); ``lanes``: each lane's boxes still to be put down, ``floor``: the box
    in the world of each lane that has one (:mod:`sim.executor.lanes`: at most one);
    ``watch``: boxes moved outside a push, watched until they rest; ``last_team``:
    the team that pushed each box last; per task, when and by whom it was delivered,
    its attempts and reallocations, and why it was given up."""

    state: list[BoxState]
    open: int
    lanes: dict[int, list[int]]
    delivered_at: list[float | None]
    delivered_by: list[tuple[str, ...]]
    attempts: list[int]
    reallocations: list[int]
    last_team: list[tuple[str, ...]]
    floor: dict[int, int] = field(default_factory=dict)
    watch: set[int] = field(default_factory=set)
    given_up: dict[int, str] = field(default_factory=dict)

    @classmethod
    def waiting(cls, lane_of: list[int] | tuple[int, ...]) -> Boxes:
        """Every box waiting for its lane (``lane_of[k]``: box k's lane)."""
        m = len(lane_of)
        lanes: dict[int, list[int]] = {}
        for k in range(m):
            lanes.setdefault(lane_of[k], []).append(k)
        return cls(
            state=[BoxState.WAITING] * m,
            open=m,
            lanes=lanes,
            delivered_at=[None] * m,
            delivered_by=[()] * m,
            attempts=[0] * m,
            reallocations=[0] * m,
            last_team=[()] * m,
        )
