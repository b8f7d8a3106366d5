"""The state of a navigation run (``docs/navigation.md``, "Execution"): one
:class:`RunState` value made of a frozen :class:`Setup` (what does not change), a
:class:`Clock`, one simple :class:`Walker` record per robot, the log of events and
the pending wake-ups.  The phase functions of :mod:`sim.navigation.phases` and
:mod:`sim.navigation.replan` take it and change its records.
"""

from __future__ import annotations

import random
from collections.abc import Mapping
from dataclasses import dataclass, field

from ltlkit.planning.workspace import Workspace
from sim.navigation.gates import AtomGate, EventTask
from sim.navigation.result import Frame, Incident, Step, TakenEvent
from sim.navigation.settings import NavSettings
from sim.navigation.world import World

__all__ = ["Setup", "Clock", "Walker", "RunState", "Lane", "lane_of"]

#: A lane between two regions, both ways: the pair of their indices, smaller first.
Lane = tuple[int, int]


def lane_of(a: int, b: int) -> Lane:
    return (a, b) if a <= b else (b, a)


@dataclass(frozen=True)
class Setup:
    """What a run does not change: the mission, its workspace and gates, the settings."""

    mission: str
    kind: str  # "independent" or "global"
    workspace: Workspace
    settings: NavSettings
    names: tuple[str, ...]
    speeds: tuple[float, ...]
    reliabilities: tuple[float, ...]
    atom_gates: Mapping[str, AtomGate]
    task: EventTask | None
    #: a robot has entered a region when its centre is this close to the region's
    reach: float
    max_time: float
    seed: int
    #: the suffix weight β of the plans (and of every replan)
    beta: float = 1.0


@dataclass
class Clock:
    t: float = 0.0
    steps: int = 0


@dataclass(eq=False)
class Walker:
    """One robot's run so far: its agenda (``path`` of region indices, ``events_at``
    the task events to take at each of its steps), where it is on it (``k``; ``taken``
    events of step ``k``), its automaton state (``before``: the states of its task's
    automaton before reading its region's letter; ``q``: its P_i state), and what it is
    doing (``mode``: ``drive``, ``partner``, ``gate``, ``repair``, ``lane``, ``done``)."""

    index: int
    name: str
    speed: float
    path: tuple[int, ...]
    events_at: tuple[tuple[str, ...], ...]
    #: where the turns of the suffix begin on ``path``, and the suffix
    cycle_from: int
    suffix: tuple[int, ...]
    region: int
    k: int = 0
    taken: int = 0
    before: frozenset[int] = frozenset()
    q: int = 0
    #: turns finished on earlier agendas (a recurrence robot's replan keeps them)
    turns_before: int = 0
    mode: str = "idle"
    target: int = -1
    #: driving back to ``region`` (after a replan half-way along a lane): no entry
    returning: bool = False
    waiting: int | None = None
    wait_since: float = 0.0
    until: float = 0.0
    check_at: float = 0.0
    best: float = float("inf")
    progress_at: float = 0.0
    last: tuple[float, float] = (0.0, 0.0)
    distance: float = 0.0
    steps: list[Step] = field(default_factory=list)
    events: list[str] = field(default_factory=list)
    incidents: list[Incident] = field(default_factory=list)

    @property
    def finished(self) -> bool:
        return self.k == len(self.path) - 1 and self.taken >= len(self.at_step)

    @property
    def at_step(self) -> tuple[str, ...]:
        return self.events_at[self.k] if self.events_at else ()

    def turns(self) -> int:
        """The turns of the suffix finished: on this agenda, plus ``turns_before``."""
        if self.k < self.cycle_from or not self.suffix:
            return self.turns_before
        return self.turns_before + (self.k + 1 - self.cycle_from) // len(self.suffix)


@dataclass(eq=False)
class RunState:
    """A run: setup, clock, robots, the log of events, pending wake-ups and lanes."""

    setup: Setup
    world: World
    rng: random.Random
    clock: Clock
    robots: list[Walker]
    log: list[TakenEvent] = field(default_factory=list)
    #: (time, robot): wake robot up at time (a repair, a lane reopening)
    pending: list[tuple[float, int]] = field(default_factory=list)
    #: lanes blocked until a time
    blocked: dict[Lane, float] = field(default_factory=dict)
    #: robots standing ready for each shared event
    ready: dict[str, dict[int, float]] = field(default_factory=dict)
    #: the A_S state of each group whose robots share it (team-product groups)
    group_q: dict[int, int] = field(default_factory=dict)
    frames: list[Frame] = field(default_factory=list)
    min_gap: float = float("inf")
    stop: str = ""

    @property
    def t(self) -> float:
        return self.clock.t
