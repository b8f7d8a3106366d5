"""The executor: a plan becomes behaviours, the physics happens, events are emitted.

Seed §4.1 and §2; docs/simulation.md, "The executor".  Each task (box) of the plan
is a *job* for its team (:mod:`sim.jobs`); each robot keeps a queue of its jobs and
takes the first once the job's planned start (the method's issue time, t_b, or the
team's expected availability) has come.  The team works through an attempt
(:mod:`sim.attempts`: travel, dock, push), then goes on to its next job or returns
home to area 1 and waits.  Events (:mod:`sim.events`) are emitted at the physics
step at which their condition holds, with its time.

Split by job: :mod:`sim.attempts` (the attempt state machine), :mod:`sim.forwarding`
(reallocating failed and withdrawn tasks, breaking deadlocks), :mod:`sim.rating`
(who rates whom), :mod:`sim.assembly` (the result).  This module keeps the run:
the jobs and the queues, the boxes in their lanes, dispatching, the step loop.

Boxes wait for their lanes as :mod:`sim.lanes` says.

The executor keeps its state in one object per run; randomness comes only from
``random.Random`` streams seeded from the run's seed.
"""

from __future__ import annotations

import heapq
import math
import random
from dataclasses import replace

from ltlkit.spec import Mission
from reputation.allocators import Allocator, Assignment, Plan, Problem
from reputation.ledger import Ledger
from reputation.state import ReputationState
from sim import events as ev
from sim.assembly import assemble
from sim.attempts import advance, go_home, join, stand_by, watch_boxes
from sim.behaviours import Stand, Travel
from sim.forwarding import Forwarding
from sim.jobs import Attempt, BoxState, Job, Phase, RobotState, Source
from sim.lanes import place_boxes
from sim.layout import Layout
from sim.monitor import TaskMonitor
from sim.rating import rate
from sim.result import AttemptRecord, Frame, SimulationResult
from sim.settings import SimSettings
from sim.world import World

__all__ = ["Executor", "PARK_SPEED"]

#: m/s under which a robot holding still (standing, or arrived at its place) is parked:
#: its drive is set to zero and it is not driven again until its behaviour changes.
PARK_SPEED = 1e-4


class Executor:
    """One run of ``mission`` from ``plan`` (see the module docs); :meth:`run` once."""

    def __init__(
        self,
        mission: Mission,
        *,
        method: str,
        seed: int,
        allocator: Allocator,
        problem: Problem,
        plan: Plan,
        homologous: bool,
        state: ReputationState,
        commander: str,
        layout: Layout,
        settings: SimSettings,
        max_time: float,
        ledger: Ledger | None = None,
        monitor: TaskMonitor | None = None,
        frame_interval: float | None = None,
    ) -> None:
        self.mission = mission
        self.method = method
        self.seed = seed
        self.allocator = allocator
        self.problem = problem
        self.plan = plan
        self.state = state
        self.t0 = state.clock
        self.commander = commander
        self.layout = layout
        self.settings = settings
        self.max_time = max_time
        self.ledger = ledger
        self.monitor = monitor
        self.failures_on = settings.failures
        self.names = mission.robot_names()
        self.box_names = tuple(b.name for b in mission.boxes)
        self.index = {name: i for i, name in enumerate(self.names)}
        self.box_index = {name: k for k, name in enumerate(self.box_names)}
        self.windowed = tuple(b.window is not None for b in mission.boxes)
        self.window = mission.allocation.window
        self.world = World(
            layout,
            [r.thrust for r in mission.robots],
            [r.speed for r in mission.robots],
            [b.need for b in mission.boxes],
            settings,
        )
        self.dt = settings.dt
        #: the robots driven every step (their indices; see RobotState.moving)
        self.movers: set[int] = set()
        #: the movers that coast, and when each is asked again: (step, robot), a heap
        self.coasting: set[int] = set()
        self._wakes: list[tuple[int, int]] = []
        self.robots = [
            RobotState(
                index=i,
                name=r.name,
                speed=r.speed,
                reliability=r.reliability,
                home=layout.homes[i],
                rng=random.Random(f"ltlkit-sim:{seed}:breakdowns:{r.name}"),
                movers=self.movers,
                coasting=self.coasting,
            )
            for i, r in enumerate(mission.robots)
        ]
        self.alloc_rng = random.Random(f"ltlkit-sim:{seed}:reallocation")
        self.forwarding = Forwarding(self)
        self.jobs: list[Job] = []
        m = len(self.box_names)
        self.box_jobs: list[list[Job]] = [[] for _ in range(m)]
        self.attempts: list[Attempt] = []
        self.records: list[AttemptRecord] = []
        self.trace: list[tuple[float, str]] = []
        self.frames: list[Frame] = []
        self.frame_every = max(1, round(frame_interval / self.dt)) if frame_interval else 0
        self.box_state = [BoxState.WAITING] * m
        self.open_boxes = m
        self.delivered_at: list[float | None] = [None] * m
        self.delivered_by: list[tuple[str, ...]] = [()] * m
        self.task_attempts = [0] * m
        self.task_reallocations = [0] * m
        self.watch: set[int] = set()
        self.last_team: list[tuple[str, ...]] = [()] * m
        self.lanes: dict[int, list[int]] = {}
        for k in range(m):
            self.lanes.setdefault(layout.lane_of[k], []).append(k)
        #: the box in the world of each lane that has one (sim.lanes: at most one)
        self.floor: dict[int, int] = {}
        self.successes = 0
        self.failures = 0
        self.reallocations = 0
        self.forwards = 0
        self.withdrawals = 0
        self.deadlocks = 0
        self.step_count = 0
        self.t = 0.0
        self.last_event = 0.0
        self.dirty = True
        self.next_check = 0.0
        self._add_plan(plan, homologous)

    # ------------------------------------------------------------------ jobs

    def _add_plan(self, plan: Plan, homologous: bool) -> None:
        for order, a in enumerate(plan.assignments):
            k = self.box_index[a.task]
            team = tuple(self.index[r] for r in a.robots)
            start = max(0.0, a.start - self.t0)
            deadline = a.deadline - self.t0 if self.windowed[k] and a.deadline is not None else None
            delegated = (
                None if homologous or a.delegated_from is None else self.index[a.delegated_from]
            )
            self.new_job(
                k, team, start, (1.0, start, float(order)), deadline, Source.PLAN, a, delegated
            )
        for name in plan.unassigned:
            self.give_up(self.box_index[name])

    def new_job(
        self,
        k: int,
        team: tuple[int, ...],
        start: float,
        key: tuple[float, ...],
        deadline: float | None,
        source: Source,
        assignment: Assignment,
        delegated_from: int | None = None,
    ) -> Job:
        job = Job(len(self.jobs), k, team, start, key, deadline, source, assignment, delegated_from)
        self.jobs.append(job)
        self.box_jobs[k].append(job)
        for i in team:
            queue = self.robots[i].queue
            queue.append(job)
            queue.sort(key=lambda j: j.key)
        self.dirty = True
        return job

    def drop_job(self, job: Job) -> None:
        for i in job.team:
            queue = self.robots[i].queue
            if job in queue:
                queue.remove(job)
        live = self.box_jobs[job.box]
        if job in live:
            live.remove(job)
        self.dirty = True

    def retry(self, job: Job) -> None:
        """A task whose attempt failed or was withdrawn: forward it, or give it up
        after ``max_attempts``."""
        if self.task_attempts[job.box] >= self.settings.max_attempts:
            self.give_up(job.box)
        else:
            self.forwarding.queue(job)

    # ------------------------------------------------------------------ events and ratings

    def emit(self, name: str) -> None:
        self.trace.append((self.t, name))
        self.last_event = self.t
        if self.monitor is not None:
            self.monitor.feed(self.t, name)

    def team_label(self, job: Job) -> str:
        return ev.team_label([self.names[i] for i in job.team])

    def rate(self, attempt: Attempt, ok: dict[int, bool]) -> None:
        """Rate the attempt's members (:func:`sim.rating.rate`)."""
        self.state = rate(
            self.state,
            commander=self.commander,
            team=[self.names[i] for i in attempt.job.team],
            ok={self.names[i]: v for i, v in ok.items()},
            task=self.box_names[attempt.job.box],
            now=self.t0 + self.t,
            ledger=self.ledger,
            mission=self.mission.name,
        )

    # ------------------------------------------------------------------ boxes and lanes

    def set_box(self, k: int, state: BoxState) -> None:
        closed = (BoxState.DELIVERED, BoxState.UNDONE)
        self.open_boxes += (self.box_state[k] in closed) - (state in closed)
        self.box_state[k] = state
        lane = self.layout.lane_of[k]
        if state is BoxState.PRESENT:
            self.floor[lane] = k
        elif self.floor.get(lane) == k:
            del self.floor[lane]

    def give_up(self, k: int) -> None:
        """Task k stays undone; its box is taken out of the world (freeing its lane)."""
        self.set_box(k, BoxState.UNDONE)
        self.world.remove_box(k)
        self.dirty = True

    # ------------------------------------------------------------------ dispatching

    def _dispatch(self) -> None:
        """Every robot without an attempt takes the first job of its queue that is due
        and whose box is in the world; a robot whose due jobs all wait for their lanes
        stands by near the first one's lane, one with nothing due goes home.  So a
        robot never waits on a box that a lane holds back (docs/simulation.md)."""
        present = self.world.present
        for robot in self.robots:
            if robot.attempt is not None:
                continue
            chosen = None
            waiting = None
            for job in robot.queue:
                if self.t + 1e-9 < job.start:
                    self.next_check = min(self.next_check, job.start)
                    continue
                if present[job.box]:
                    chosen = job
                    break
                if waiting is None:
                    waiting = job
            if chosen is not None:
                join(self, robot, chosen)
            elif waiting is not None:
                stand_by(self, robot, self.layout.lane_of[waiting.box])
            else:
                go_home(self, robot)

    # ------------------------------------------------------------------ the run

    def _settled(self) -> bool:
        return (
            self.open_boxes == 0
            and not self.forwarding.pending
            and not self.attempts
            and all(not r.queue and r.at_home for r in self.robots)
        )

    def _housekeeping(self) -> None:
        self.dirty = False
        self.next_check = math.inf
        forwarding = self.forwarding
        forwarding.withdraw_overdue()
        place_boxes(self)
        self._doze()
        forwarding.resolve_deadlocks()
        forwarding.forward()
        self._dispatch()
        for job in self.jobs:
            if job.deadline is not None and job.attempt is None:
                self.next_check = min(self.next_check, job.deadline + self.dt)
        present = self.world.present
        for attempt in list(self.attempts):
            if attempt.phase is Phase.TRAVEL and not present[attempt.job.box]:
                advance(self, attempt)  # waiting for its box: only its deadlines can pass
                for t_e in (attempt.pickup_by, attempt.deadline, attempt.job.deadline):
                    if t_e is not None:
                        self.next_check = min(self.next_check, t_e + self.dt)

    def _update(self) -> None:
        """After a step: advance the attempts (those waiting for their box only at
        housekeeping), watch loose boxes, bring robots home and park the ones at rest."""
        world = self.world
        present = world.present
        step = self.step_count
        for attempt in list(self.attempts):
            if attempt.phase is Phase.TRAVEL:
                k = attempt.job.box
                if not present[k] or (attempt.idle_until > step and world.asleep(k)):
                    continue
            advance(self, attempt)
        watch_boxes(self)
        robots = self.robots
        coasting = self.coasting  # cruising: neither arrived nor holding
        for i in [i for i in self.movers if i not in coasting]:
            robot = robots[i]
            behaviour = robot.behaviour
            if robot.going_home and isinstance(behaviour, Travel) and behaviour.arrived:
                robot.going_home = False
                robot.at_home = True
                behaviour = Stand()
                robot.follow(behaviour)
                self.dirty = True
            holding = isinstance(behaviour, Stand) or (
                isinstance(behaviour, Travel) and behaviour.arrived
            )
            if holding and world.robot_speed(robot.index) < PARK_SPEED:
                world.park(robot.index)
                robot.moving = False

    def _frame(self) -> Frame:
        """The world now, with who works on which box and who has broken down."""
        r, b = self.world.snapshot()
        links = tuple((i, a.job.box, a.phase.value) for a in self.attempts for i in a.joined)
        broken = tuple(i for a in self.attempts for i in a.broken)
        return Frame(self.t, r, b, links, broken)

    def _doze(self) -> None:
        """Boxes at rest that no attempt works on leave the solver (docs/simulation.md,
        "Speed"); :func:`sim.attempts.join` wakes a box when a team takes it up."""
        world = self.world
        busy = {a.job.box for a in self.attempts}
        floor = self.floor
        for lane in self.lanes:
            k = floor.get(lane)
            if (
                k is not None
                and world.present[k]
                and not world.dozing[k]
                and k not in busy
                and k not in self.watch
                and world.box_speed(k) < 1e-6
                and not world.in_contact(k)
            ):
                world.doze(k)

    def _at_rest(self) -> bool:
        """Nothing moves and nothing is due before ``next_check``: no robot is driven,
        no box is pushed or loose (every attempt is travelling and its robots parked)."""
        if self.dirty or self.watch or self.world.touched:
            return False
        if self.movers:
            return False
        return all(a.phase is Phase.TRAVEL for a in self.attempts)

    def _skip(self) -> None:
        """Jump over the steps at which nothing can happen, to the step before
        ``next_check`` (the world is at rest: stepping it would change nothing that
        the executor looks at), recording the frames that fall in between."""
        until = min(self.next_check, self.max_time)
        if not math.isfinite(until):
            return
        last = math.ceil(until / self.dt - 1e-9) - 1
        if last <= self.step_count:
            return
        if self.frame_every:
            frame = self._frame()
            first = self.step_count + 1
            for n in range(first + (-first) % self.frame_every, last + 1, self.frame_every):
                self.frames.append(replace(frame, time=n * self.dt))
        self.step_count = last
        self.t = last * self.dt

    def _drive(self) -> None:
        """Ask each moving robot's behaviour for a velocity and drive it.  A robot that
        travels at its speed cap in a steady state, touching nothing, *coasts*: the
        decisions that are sure to repeat (:meth:`Travel.cruise_steps`) are skipped,
        as the drive would skip their writes (docs/simulation.md, "Speed")."""
        world = self.world
        robots = self.robots
        step = self.step_count
        coasting = self.coasting
        wakes = self._wakes
        while wakes and wakes[0][0] <= step:
            until, i = heapq.heappop(wakes)
            behaviour = robots[i].behaviour
            if isinstance(behaviour, Travel) and behaviour.until == until:
                coasting.discard(i)
        for i in [i for i in self.movers if i not in coasting] if coasting else self.movers:
            behaviour = robots[i].behaviour
            vx, vy = behaviour.velocity(world, i)
            if (
                world.drive(i, vx, vy, behaviour.effort)
                and isinstance(behaviour, Travel)
                and behaviour.ahead > 0.0
                and world.free(i)
            ):
                n = behaviour.cruise_steps(world, i)
                if n:
                    behaviour.until = step + n + 1
                    coasting.add(i)
                    heapq.heappush(wakes, (behaviour.until, i))

    def run(self) -> SimulationResult:
        world = self.world
        robots = self.robots
        self._housekeeping()
        finished = False
        while True:
            if self.frame_every and self.step_count % self.frame_every == 0:
                self.frames.append(self._frame())
            if self._settled():
                finished = True
                self.emit(ev.RETURNED)
                break
            if self.t >= self.max_time:
                break
            if self._at_rest():
                self._skip()
            self._drive()
            world.step()
            if world.bumped:  # a touch: whoever was cruising decides again
                for i in world.bumped:
                    self.coasting.discard(i)
                    touched = robots[i].attempt
                    if touched is not None:
                        touched.idle_until = 0
                world.bumped.clear()
            self.step_count += 1
            self.t = self.step_count * self.dt
            self._update()
            if self.dirty or self.t >= self.next_check:
                self._housekeeping()
        return assemble(self, finished)
