"""The state of one run: a single value made of small records (docs/simulation.md,
"The run's state").

:class:`RunState` is what every phase function of :mod:`sim.executor` takes: the
mission's constants (:class:`Setup`, never changed during the run), the world, the
robots, and one record per concern (:mod:`sim.executor.state`: the clock, the
boxes, the robots' motion, the work, the pending forwards, the tally, the log).
Nothing in it refers back to the functions that change it.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

from ltlkit.spec import Mission
from reputation.allocators import Allocator, Plan, Problem
from reputation.ledger import Ledger
from reputation.state import ReputationState
from sim.executor.gating import Gate
from sim.executor.jobs import RobotState
from sim.executor.monitor import TaskMonitor
from sim.executor.state import Boxes, Clock, Log, Motion, Pending, Tally, Work
from sim.physics.layout import Layout
from sim.physics.world import World
from sim.settings import SimSettings

__all__ = ["Setup", "RunState"]


@dataclass(frozen=True, eq=False)
class Setup:
    """The run's constants: the mission, the method and its allocator, the first plan,
    the layout, the settings and the names.  ``t0``: the reputation clock at the
    run's time 0; ``windowed``: per box, whether it has its own window; ``window``:
    the allocation's window (None: no deadlines)."""

    mission: Mission
    method: str
    seed: int
    allocator: Allocator
    problem: Problem
    plan: Plan
    commander: str
    layout: Layout
    settings: SimSettings
    max_time: float
    t0: float
    ledger: Ledger | None
    names: tuple[str, ...]
    box_names: tuple[str, ...]
    index: dict[str, int]
    box_index: dict[str, int]
    windowed: tuple[bool, ...]
    window: float | None

    @classmethod
    def of(
        cls,
        mission: Mission,
        *,
        method: str,
        seed: int,
        allocator: Allocator,
        problem: Problem,
        plan: Plan,
        commander: str,
        layout: Layout,
        settings: SimSettings,
        max_time: float,
        t0: float,
        ledger: Ledger | None,
    ) -> Setup:
        """The constants of a run of ``mission`` (the names and indices derived)."""
        names = tuple(mission.robot_names())
        box_names = tuple(b.name for b in mission.boxes)
        return cls(
            mission=mission,
            method=method,
            seed=seed,
            allocator=allocator,
            problem=problem,
            plan=plan,
            commander=commander,
            layout=layout,
            settings=settings,
            max_time=max_time,
            t0=t0,
            ledger=ledger,
            names=names,
            box_names=box_names,
            index={name: i for i, name in enumerate(names)},
            box_index={name: k for k, name in enumerate(box_names)},
            windowed=tuple(b.window is not None for b in mission.boxes),
            window=mission.allocation.window,
        )


@dataclass(eq=False)
class RunState:
    """One run's state (see the module docs).  ``reputation``: the reputation state,
    replaced after each rated attempt; ``gate``: the robots' automata (None: the
    mission is not gated); ``monitor``: the runtime monitor (None: not monitored);
    ``stopped``: why the run stopped before it was settled (None: it did not)."""

    setup: Setup
    world: World
    robots: list[RobotState]
    clock: Clock
    boxes: Boxes
    motion: Motion
    work: Work
    pending: Pending
    tally: Tally
    log: Log
    reputation: ReputationState
    gate: Gate | None = None
    monitor: TaskMonitor | None = None
    stopped: str | None = None

    @classmethod
    def new(
        cls,
        setup: Setup,
        reputation: ReputationState,
        *,
        gate: Gate | None = None,
        monitor: TaskMonitor | None = None,
        frame_interval: float | None = None,
    ) -> RunState:
        """A run at time 0: the world with no box down, every robot at home with an
        empty queue, every box waiting for its lane, no work yet."""
        mission, layout, settings = setup.mission, setup.layout, setup.settings
        world = World(
            layout,
            [r.thrust for r in mission.robots],
            [r.speed for r in mission.robots],
            [b.need for b in mission.boxes],
            settings,
        )
        robots = [
            RobotState(
                index=i,
                name=r.name,
                speed=r.speed,
                reliability=r.reliability,
                home=layout.homes[i],
                rng=random.Random(f"ltlkit-sim:{setup.seed}:breakdowns:{r.name}"),
            )
            for i, r in enumerate(mission.robots)
        ]
        m = len(setup.box_names)
        every = max(1, round(frame_interval / settings.dt)) if frame_interval else 0
        return cls(
            setup=setup,
            world=world,
            robots=robots,
            clock=Clock(settings.dt),
            boxes=Boxes.waiting(tuple(layout.lane_of[k] for k in range(m))),
            motion=Motion(),
            work=Work.empty(m),
            pending=Pending(random.Random(f"ltlkit-sim:{setup.seed}:reallocation")),
            tally=Tally(),
            log=Log(every),
            reputation=reputation,
            gate=gate,
            monitor=monitor,
        )
