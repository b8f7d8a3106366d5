"""The executor: a plan becomes behaviours, the physics happens, events are emitted.

Seed §4.1 and §2.  Each task (box) of the plan is a *job* for its team; each robot
keeps a queue of its jobs and takes the first once the job's planned start (the
method's issue time, t_b, or the team's expected availability) has come.  A member
goes to its place behind the box and waits for the rest of the team; the team docks,
pushes the box to area 3, and the robots go on to their next job or return home to
area 1 and wait.  Events (:mod:`sim.events`) are emitted at the physics step at which
their condition holds, with its time.

Failures.  A push whose box shows no progress for ``stall_time`` has failed: the
team cannot move the box (its thrust is not greater than the need: the physics
decides), or a member has *broken down*.  At the start of every push each member
draws from its own seeded stream whether it breaks down (probability 1 -
reliability, the hidden reliability of the spec) and, if so, after what fraction of
the remaining way; a broken robot stands still, the box comes to rest.  A task not
delivered by its deadline is withdrawn (t_e of its window, or, for the default
window of Table 2, r_e = r_b + window with r_b the time the box was picked up).

Forwarding.  Failed and overdue tasks are forwarded (``FWD``) by the allocating
robot, which reallocates them with the same method at that moment
(:func:`reputation.periodic.reallocate`: away from the team that failed, unless only
it can).  It waits until every push under way has been decided (the box moves, or
the push has failed), at most ``stall_time``, so the tasks found impossible together
are forwarded by one ``FWD`` (§4.1: R1 and R2 fail on D1 and D2, and one forward
sends R2 to D1 and R1 + R3 to D2).  Forwarded tasks come first: the allocator sees
a robot as busy only with the forwarded tasks it already holds, and a robot it
counts on at once leaves the planned task it is doing (§4.1: R3 leaves D3 to help
with D2), to resume it after.

Reputation.  After each attempt the allocating robot rates each member other than
itself, the members of a coalition rate each other, and a commander that acted alone
is rated by its group (:func:`reputation.collaboration_outcomes`; applied with
:func:`reputation.observe_round`, or atomically by the ledger when one is given):
success unless the member broke down, or the task was overdue.  A stall without a
breakdown is no one's failure: the task is forwarded (§2, delegation), as when a
robot cannot move a box alone at planning time.

The executor keeps its state in one object per run; randomness comes only from
``random.Random`` streams seeded from the run's seed.
"""

from __future__ import annotations

import math
import random
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from ltlkit.errors import LtlkitError
from ltlkit.mission import Mission
from reputation.allocators import Allocator, Assignment, Plan, Problem
from reputation.ledger import Ledger
from reputation.observers import collaboration_outcomes
from reputation.periodic import reallocate
from reputation.state import ReputationState
from reputation.update import observe_round
from sim import events as ev
from sim.behaviours import Dock, Push, Stand, Travel, offsets, place
from sim.layout import Layout
from sim.monitor import TaskMonitor
from sim.result import AttemptRecord, Frame, RobotOutcome, SimulationResult, TaskOutcome
from sim.settings import SimSettings
from sim.world import World

__all__ = ["Executor"]

#: s a team may spend docking before the attempt counts as stalled.
DOCK_LIMIT = 20.0


@dataclass(eq=False)
class _Job:
    id: int
    box: int
    team: tuple[int, ...]
    start: float
    key: tuple[float, ...]
    deadline: float | None
    source: str  # "plan" or "forward"
    assignment: Assignment
    delegated_from: int | None = None
    announced: set[int] = field(default_factory=set)
    forwarded: bool = False
    attempt: _Attempt | None = None


@dataclass(eq=False)
class _Attempt:
    job: _Job
    dispatched: float
    offsets: dict[int, float]
    phase: str = "travel"  # travel, dock, push
    joined: list[int] = field(default_factory=list)
    reached: float | None = None
    pushing: float | None = None
    on_x: float = 0.0
    on_y: float = 0.0
    ref_x: float = 0.0
    ref_y: float = 0.0
    ref_t: float = 0.0
    decided: bool = False
    deadline: float | None = None
    breaks: dict[int, float] = field(default_factory=dict)
    broken: list[int] = field(default_factory=list)
    box_seen: bool = False


@dataclass(eq=False)
class _Robot:
    index: int
    name: str
    speed: float
    reliability: float
    home: tuple[float, float]
    rng: random.Random
    queue: list[_Job] = field(default_factory=list)
    attempt: _Attempt | None = None
    behaviour: Any = field(default_factory=Stand)
    going_home: bool = False
    at_home: bool = True
    active: bool = False
    attempts: int = 0
    successes: int = 0
    failures: int = 0
    breakdowns: int = 0
    suspended: int = 0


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
        self.needs = tuple(b.need for b in mission.boxes)
        self.world = World(
            layout,
            [r.thrust for r in mission.robots],
            [r.speed for r in mission.robots],
            self.needs,
            settings,
        )
        self.dt = settings.dt
        self.robots = [
            _Robot(
                index=i,
                name=r.name,
                speed=r.speed,
                reliability=r.reliability,
                home=layout.homes[i],
                rng=random.Random(f"ltlkit-sim:{seed}:breakdowns:{r.name}"),
            )
            for i, r in enumerate(mission.robots)
        ]
        self.alloc_rng = random.Random(f"ltlkit-sim:{seed}:reallocation")
        self.jobs: list[_Job] = []
        self.attempts: list[_Attempt] = []
        self.pending: list[_Job] = []
        self.pending_since = math.inf
        self.records: list[AttemptRecord] = []
        self.trace: list[tuple[float, str]] = []
        self.frames: list[Frame] = []
        self.frame_every = max(1, round(frame_interval / self.dt)) if frame_interval else 0
        m = len(self.box_names)
        self.box_state = ["waiting"] * m  # waiting, present, delivered, undone
        self.delivered_at: list[float | None] = [None] * m
        self.delivered_by: list[tuple[str, ...]] = [()] * m
        self.task_attempts = [0] * m
        self.task_reallocations = [0] * m
        self.watch: set[int] = set()
        self.last_team: list[tuple[str, ...]] = [()] * m
        self.lanes: dict[int, deque[int]] = {}
        for k in range(m):
            self.lanes.setdefault(layout.lane_of[k], deque()).append(k)
        self.successes = 0
        self.failures = 0
        self.reallocations = 0
        self.forwards = 0
        self.batches = 0
        self.step_count = 0
        self.t = 0.0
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
            self._new_job(
                k, team, start, (1.0, start, float(order)), deadline, "plan", a, delegated
            )
        for name in plan.unassigned:
            self._give_up(self.box_index[name])

    def _new_job(
        self,
        k: int,
        team: tuple[int, ...],
        start: float,
        key: tuple[float, ...],
        deadline: float | None,
        source: str,
        assignment: Assignment,
        delegated_from: int | None = None,
    ) -> _Job:
        job = _Job(
            len(self.jobs), k, team, start, key, deadline, source, assignment, delegated_from
        )
        self.jobs.append(job)
        for i in team:
            queue = self.robots[i].queue
            queue.append(job)
            queue.sort(key=lambda j: j.key)
        self.dirty = True
        return job

    def _drop_job(self, job: _Job) -> None:
        for i in job.team:
            queue = self.robots[i].queue
            if job in queue:
                queue.remove(job)
        self.dirty = True

    # ------------------------------------------------------------------ events

    def _emit(self, name: str) -> None:
        self.trace.append((self.t, name))
        if self.monitor is not None:
            self.monitor.feed(self.t, name)

    def _team(self, job: _Job) -> str:
        return ev.team_label([self.names[i] for i in job.team])

    # ------------------------------------------------------------------ boxes and lanes

    def _place_boxes(self) -> None:
        for waiting in self.lanes.values():
            while waiting and self.box_state[waiting[0]] in ("delivered", "undone"):
                waiting.popleft()
            if not waiting:
                continue
            k = waiting[0]
            if self.box_state[k] == "waiting":
                spot = self.layout.spots[k]
                if self.t == 0.0 or self.world.spot_clear(spot):
                    self.world.place_box(k, spot)
                    self.box_state[k] = "present"
                    self.dirty = True

    def _give_up(self, k: int) -> None:
        """Task k stays undone; its box is taken out of the world (freeing its lane)."""
        self.box_state[k] = "undone"
        self.world.remove_box(k)
        self.dirty = True

    # ------------------------------------------------------------------ dispatching

    def _dispatch(self) -> None:
        for robot in self.robots:
            if robot.attempt is not None:
                continue
            job = robot.queue[0] if robot.queue else None
            if job is not None and self.t + 1e-9 >= job.start:
                self._join(robot, job)
            else:
                if job is not None:
                    self.next_check = min(self.next_check, job.start)
                self._go_home(robot)

    def _join(self, robot: _Robot, job: _Job) -> None:
        attempt = job.attempt
        if attempt is None:
            team_offsets = offsets(len(job.team), self.layout.box_size)
            attempt = _Attempt(job, self.t, dict(zip(job.team, team_offsets, strict=True)))
            job.attempt = attempt
            self.attempts.append(attempt)
            if job.delegated_from is not None and not job.forwarded:
                job.forwarded = True
                self.forwards += 1
                self._emit(ev.FORWARD)
        if job.source == "plan" and robot.index not in job.announced:
            job.announced.add(robot.index)
            self._emit(ev.received(robot.index))
        attempt.joined.append(robot.index)
        robot.attempt = attempt
        robot.going_home = False
        robot.at_home = False
        robot.active = True
        self._head_for(robot, job)

    def _head_for(self, robot: _Robot, job: _Job) -> None:
        """Travel to the member's place behind the box or, while the box waits for its
        lane, to the lane's entrance in front of area 2 (standing in the lane would
        block the box now in it)."""
        k = job.box
        lane = self.layout.lane_of[k]
        if self.world.present[k]:
            assert job.attempt is not None
            job.attempt.box_seen = True
            target = place(self.world, self.layout, k, job.attempt.offsets[robot.index])
        else:
            target = (self.layout.entry_x, self.layout.lanes[lane])
        start = self.world.robot_position(robot.index)
        points = self.layout.route(start, target, lane=lane)
        robot.behaviour = Travel(points, robot.speed, self._brake(robot))

    def _brake(self, robot: _Robot) -> float:
        return robot.speed / self.settings.accel_time / 2

    def _go_home(self, robot: _Robot) -> None:
        if robot.going_home or robot.at_home:
            return
        start = self.world.robot_position(robot.index)
        robot.behaviour = Travel(
            self.layout.route(start, robot.home, lane=None), robot.speed, self._brake(robot)
        )
        robot.going_home = True
        robot.active = True

    # ------------------------------------------------------------------ attempts

    def _release(self, attempt: _Attempt) -> None:
        if attempt.phase == "push" and self.world.present[attempt.job.box]:
            self.watch.add(attempt.job.box)  # it may roll on into area 3
        for i in attempt.joined:
            robot = self.robots[i]
            robot.attempt = None
            robot.behaviour = Stand()
        if attempt in self.attempts:
            self.attempts.remove(attempt)
        attempt.job.attempt = None
        self.dirty = True

    def _record(self, attempt: _Attempt, result: str) -> None:
        job = attempt.job
        self.records.append(
            AttemptRecord(
                task=self.box_names[job.box],
                team=tuple(self.names[i] for i in job.team),
                dispatched=attempt.dispatched,
                reached=attempt.reached,
                pushing=attempt.pushing,
                ended=self.t,
                result=result,
                broken=tuple(self.names[i] for i in attempt.broken),
            )
        )

    def _end(self, attempt: _Attempt, result: str) -> None:
        job = attempt.job
        self._record(attempt, result)
        self._release(attempt)
        self._drop_job(job)
        self.task_attempts[job.box] += 1
        for i in job.team:
            robot = self.robots[i]
            robot.attempts += 1
            if result == "delivered":
                robot.successes += 1
            else:
                robot.failures += 1
            if i in attempt.broken:
                robot.breakdowns += 1
        if result == "delivered":
            self.successes += 1
            return
        self.failures += 1
        if self.task_attempts[job.box] >= self.settings.max_attempts:
            self._give_up(job.box)
        else:
            self._queue_forward(job)

    def _suspend(self, attempt: _Attempt) -> None:
        self._record(attempt, "suspended")
        for i in attempt.joined:
            self.robots[i].suspended += 1
        self._release(attempt)

    def _rate(self, attempt: _Attempt, ok: dict[int, bool]) -> None:
        team = [self.names[i] for i in attempt.job.team]
        task = self.box_names[attempt.job.box]
        good = {self.names[i]: v for i, v in ok.items()}
        outcomes = collaboration_outcomes(self.state, self.commander, team, good, task)
        if not outcomes:
            return
        now = self.t0 + self.t
        if self.ledger is not None:
            self.state = self.ledger.observe(self.state, outcomes, now, mission=self.mission.name)
        else:
            self.state = observe_round(self.state, outcomes, now)

    def _start_push(self, attempt: _Attempt) -> None:
        job = attempt.job
        k = job.box
        self._emit(ev.pushing(self._team(job), self.box_names[k]))
        self.last_team[k] = tuple(self.names[i] for i in job.team)
        attempt.phase = "push"
        attempt.pushing = self.t
        x, y = self.world.box_position(k)
        attempt.on_x, attempt.on_y = x, y
        # the stall clock starts once the push has leaned in to its full force
        attempt.ref_x, attempt.ref_y = x, y
        attempt.ref_t = self.t + self.settings.accel_time
        if job.deadline is not None:
            attempt.deadline = job.deadline
        elif self.window is not None:
            attempt.deadline = self.t + self.window  # Table 2: r_e = r_b + 30 s
        if self.failures_on:
            remaining = max(0.0, self.layout.x3 - x)
            for i in job.team:
                robot = self.robots[i]
                fails, where = robot.rng.random(), robot.rng.random()
                if fails >= robot.reliability:
                    attempt.breaks[i] = where * remaining
        speed = min(self.robots[i].speed for i in job.team)
        for i in job.team:
            self.robots[i].behaviour = Push(
                self.layout, k, attempt.offsets[i], speed, self.dt / self.settings.accel_time
            )

    def _update(self) -> None:
        t = self.t
        world = self.world
        for attempt in list(self.attempts):
            job = attempt.job
            k = job.box
            if attempt.deadline is None and job.deadline is not None:
                attempt.deadline = job.deadline
            if attempt.deadline is not None and t > attempt.deadline + 1e-9:
                self._end(attempt, "overdue")
                self._rate(attempt, {i: False for i in job.team})
                continue
            if attempt.phase == "travel":
                if not world.present[k]:
                    continue
                if not attempt.box_seen:  # the box has been put down: go to it
                    attempt.box_seen = True
                    for i in attempt.joined:
                        self._head_for(self.robots[i], job)
                if len(attempt.joined) < len(job.team):
                    continue
                arrived = True
                for i in job.team:
                    behaviour = self.robots[i].behaviour
                    if behaviour.k == len(behaviour.points) - 1:
                        behaviour.retarget(place(world, self.layout, k, attempt.offsets[i]))
                    arrived = arrived and behaviour.arrived
                if arrived:
                    self._emit(ev.reached(self._team(job), self.box_names[k]))
                    attempt.phase = "dock"
                    attempt.reached = t
                    speed = min(self.robots[i].speed for i in job.team)
                    for i in job.team:
                        self.robots[i].behaviour = Dock(self.layout, k, attempt.offsets[i], speed)
            elif attempt.phase == "dock":
                if all(self.robots[i].behaviour.touching for i in job.team):
                    self._start_push(attempt)
                elif attempt.reached is not None and t - attempt.reached > DOCK_LIMIT:
                    self._end(attempt, "stalled")
            else:
                x, y = world.box_position(k)
                if x >= self.layout.x3:
                    self._deliver(attempt)
                    continue
                if attempt.breaks:
                    progress = math.hypot(x - attempt.on_x, y - attempt.on_y)
                    for i, at in attempt.breaks.items():
                        if i not in attempt.broken and progress >= at:
                            attempt.broken.append(i)
                            self.robots[i].behaviour.dead = True
                if math.hypot(x - attempt.ref_x, y - attempt.ref_y) >= self.settings.progress:
                    attempt.ref_x, attempt.ref_y, attempt.ref_t = x, y, t
                    attempt.decided = True
                elif t - attempt.ref_t >= self.settings.stall_time:
                    broken = bool(attempt.broken)
                    self._end(attempt, "broke down" if broken else "stalled")
                    if broken:
                        self._rate(attempt, {i: i not in attempt.broken for i in job.team})
        self._watch_boxes()
        for robot in self.robots:
            if robot.going_home and robot.behaviour.arrived:
                robot.going_home = False
                robot.at_home = True
                robot.behaviour = Stand()
                self.dirty = True
            if robot.at_home and robot.active and world.stopped(robot.index):
                robot.active = False

    def _watch_boxes(self) -> None:
        """Boxes moved outside a push (released with momentum, or nudged by a robot on
        its way) are watched until they rest: one that enters area 3 is delivered."""
        world = self.world
        if world.touched:
            self.watch |= world.touched
            world.touched.clear()
        if not self.watch:
            return
        pushed = {a.job.box for a in self.attempts if a.phase == "push"}
        for k in sorted(self.watch):
            if not world.present[k] or k in pushed:
                self.watch.discard(k)
            elif world.box_position(k)[0] >= self.layout.x3:
                self.watch.discard(k)
                self._settle_box(k)
            elif world.box_speed(k) < 1e-4 and not world.in_contact(k):
                self.watch.discard(k)

    def _settle_box(self, k: int) -> None:
        """Box k entered area 3 outside a push: the task is done (no one is rated)."""
        self._emit(ev.delivered(self.box_names[k]))
        self.world.remove_box(k)
        self.box_state[k] = "delivered"
        self.delivered_at[k] = self.t
        self.delivered_by[k] = self.last_team[k]
        self.pending = [j for j in self.pending if j.box != k]
        for job in self.jobs:
            if job.box == k:
                if job.attempt is not None:
                    attempt = job.attempt
                    self._record(attempt, "superseded")
                    self._release(attempt)
                self._drop_job(job)

    def _deliver(self, attempt: _Attempt) -> None:
        job = attempt.job
        k = job.box
        self._emit(ev.delivered(self.box_names[k]))
        self.world.remove_box(k)
        self.box_state[k] = "delivered"
        self.delivered_at[k] = self.t
        self.delivered_by[k] = tuple(self.names[i] for i in job.team)
        self._end(attempt, "delivered")
        self._rate(attempt, {i: i not in attempt.broken for i in job.team})

    # ------------------------------------------------------------------ forwarding

    def _undecided(self) -> bool:
        return any(
            a.phase == "dock" or (a.phase == "push" and not a.decided) for a in self.attempts
        )

    def _withdraw_overdue(self) -> None:
        """Queued jobs whose t_e has passed before they started are withdrawn too."""
        for job in self.jobs:
            if (
                job.attempt is None
                and job.deadline is not None
                and self.t > job.deadline + 1e-9
                and any(job in self.robots[i].queue for i in job.team)
            ):
                self._drop_job(job)
                self._queue_forward(job)

    def _commitments(self) -> list[Assignment]:
        """The forwarded jobs still to do, with the times the allocator should expect
        (each after its team's earlier forwarded jobs, taking its box's remaining
        way at the team's speed); work on plan jobs can be interrupted, so it is not
        a commitment."""
        free = [self.t] * len(self.robots)
        out = []
        outstanding = {
            id(job): job for robot in self.robots for job in robot.queue if job.source == "forward"
        }
        for job in sorted(outstanding.values(), key=lambda j: j.key):
            start = max(self.t, *(free[i] for i in job.team))
            x = (
                self.world.box_position(job.box)[0]
                if self.world.present[job.box]
                else (self.layout.spots[job.box][0])
            )
            speed = min(self.robots[i].speed for i in job.team)
            end = start + max(0.0, self.layout.x3 - x) / speed
            for i in job.team:
                free[i] = end
            out.append(replace(job.assignment, start=self.t0 + start, end=self.t0 + end))
        return out

    def _queue_forward(self, job: _Job) -> None:
        if not self.pending:
            self.pending_since = self.t
        self.pending.append(job)

    def _forward(self) -> None:
        if not self.pending:
            return
        if self._undecided() and self.t < self.pending_since + self.settings.stall_time:
            self.next_check = min(self.next_check, self.pending_since + self.settings.stall_time)
            return
        jobs, self.pending = self.pending, []
        self.pending_since = math.inf
        self.forwards += 1
        self.batches += 1
        self._emit(ev.FORWARD)
        now = self.t0 + self.t
        names = [self.box_names[j.box] for j in jobs]
        failed = Plan(
            method=self.plan.method,
            assignments=(*self._commitments(), *(j.assignment for j in jobs)),
        )
        new = reallocate(
            self.allocator,
            self.problem,
            failed,
            names,
            now,
            self.state,
            seed=self.alloc_rng.randrange(2**31),
        )
        called: set[int] = set()
        withdrawn = set(names)
        order = 0
        for a in new.assignments:
            if a.task not in withdrawn:
                continue
            k = self.box_index[a.task]
            team = tuple(self.index[r] for r in a.robots)
            deadline = a.deadline - self.t0 if self.windowed[k] and a.deadline is not None else None
            self._new_job(
                k, team, self.t, (0.0, float(self.batches), float(order)), deadline, "forward", a
            )
            order += 1
            self.reallocations += 1
            self.task_reallocations[k] += 1
            if a.start - self.t0 <= self.t + self.dt:
                called.update(team)  # the allocator counted on them now: interrupt plan work
        for name in new.unassigned:
            self._give_up(self.box_index[name])
        for i in sorted(called):
            attempt = self.robots[i].attempt
            if attempt is not None and attempt.job.source == "plan":
                self._suspend(attempt)

    # ------------------------------------------------------------------ the run

    def _settled(self) -> bool:
        return (
            all(s in ("delivered", "undone") for s in self.box_state)
            and not self.pending
            and not self.attempts
            and all(not r.queue and r.at_home for r in self.robots)
        )

    def _housekeeping(self) -> None:
        self.dirty = False
        self.next_check = math.inf
        self._withdraw_overdue()
        self._place_boxes()
        self._forward()
        self._dispatch()
        for job in self.jobs:
            if job.deadline is not None and job.attempt is None:
                self.next_check = min(self.next_check, job.deadline + self.dt)

    def run(self) -> SimulationResult:
        world = self.world
        robots = self.robots
        self._housekeeping()
        finished = False
        while True:
            if self.frame_every and self.step_count % self.frame_every == 0:
                r, b = world.snapshot()
                self.frames.append(Frame(self.t, r, b))
            if self._settled():
                finished = True
                self._emit(ev.RETURNED)
                break
            if self.t >= self.max_time:
                break
            for robot in robots:
                if robot.active:
                    behaviour = robot.behaviour
                    vx, vy = behaviour.velocity(world, robot.index)
                    world.drive(robot.index, vx, vy, behaviour.effort)
            world.step()
            self.step_count += 1
            self.t = self.step_count * self.dt
            self._update()
            if self.dirty or self.t >= self.next_check:
                self._housekeeping()
        return self._result(finished)

    def _result(self, finished: bool) -> SimulationResult:
        undone = tuple(self.box_names[k] for k, s in enumerate(self.box_state) if s != "delivered")
        delivered = [t for t in self.delivered_at if t is not None]
        completion = self.t if finished and not undone else math.inf
        return SimulationResult(
            mission=self.mission.name,
            method=self.method,
            seed=self.seed,
            trace=tuple(self.trace),
            completion_time=completion,
            last_delivery=max(delivered) if delivered else None,
            end_time=self.t,
            steps=self.step_count,
            successes=self.successes,
            failures=self.failures,
            reallocations=self.reallocations,
            forwards=self.forwards,
            tasks=tuple(
                TaskOutcome(
                    name=name,
                    delivered=self.delivered_at[k],
                    team=self.delivered_by[k],
                    attempts=self.task_attempts[k],
                    reallocations=self.task_reallocations[k],
                )
                for k, name in enumerate(self.box_names)
            ),
            robots=tuple(
                RobotOutcome(
                    name=r.name,
                    attempts=r.attempts,
                    successes=r.successes,
                    failures=r.failures,
                    breakdowns=r.breakdowns,
                    suspended=r.suspended,
                )
                for r in self.robots
            ),
            attempts=tuple(self.records),
            undone=undone,
            plan=self.plan,
            state=self.state,
            monitor=None if self.monitor is None else self.monitor.verdict(),
            layout=self.layout,
            frames=tuple(self.frames),
        )


def max_time_bound(
    layout: Layout, distances: Sequence[float], speeds: Sequence[float], settings: SimSettings
) -> float:
    """A generous simulated-time limit: every box done one after another by the
    slowest robot, three times over, plus 10 minutes."""
    if settings.max_time is not None:
        return settings.max_time
    slow = min(speeds) if speeds else 1.0
    height = max(layout.lanes) - min(layout.lanes) if layout.lanes else 0.0
    trip = [2 * (layout.x3 + height) + d for d in distances]
    return 3 * sum(t / slow + 2 * settings.stall_time + 10 for t in trip) + 600.0


def commander_of(problem: Problem, state: ReputationState) -> str:
    """The allocating robot: the spec's, or the one of highest Ω (§4.1)."""
    from reputation.allocators.by_reputation import default_allocator

    try:
        return problem.robots[default_allocator(problem, state)].name
    except LtlkitError:
        return problem.robots[0].name
