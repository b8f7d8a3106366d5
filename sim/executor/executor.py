"""The executor: a plan becomes behaviours, the physics happens, events are emitted.

Seed §4.1 and §2; docs/simulation.md, "The executor".  Each task (box) of the plan
is a *job* for its team (:mod:`sim.executor.jobs`); each robot keeps a queue of its
jobs and takes the first once the job's planned start (the method's issue time, t_b,
or the team's expected availability) has come.  The team works through an attempt
(:mod:`sim.executor.attempts`: travel, dock, push), then goes on to its next job or
returns home to area 1 and waits.  Events (:mod:`sim.executor.events`) are emitted
at the physics step at which their condition holds, with its time.

Split by job: :mod:`sim.executor.attempts` (the attempt state machine),
:mod:`sim.executor.forwarding` (reallocating failed and withdrawn tasks, breaking
deadlocks), :mod:`sim.executor.rating` (who rates whom), :mod:`sim.executor.assembly`
(the result), :mod:`sim.executor.housekeeping` (what is done when something changed
or is due: boxes put down, dispatching), :mod:`sim.executor.stepping` (driving and
coasting before a step, parking after it), :mod:`sim.executor.skipping` (jumping over
the steps at which nothing happens; the frames).  This module keeps the run: the
jobs and the queues, the boxes' states in their lanes, the events and ratings, and
the step loop.

Boxes wait for their lanes as :mod:`sim.executor.lanes` says.

The executor keeps its state in one object per run; randomness comes only from
``random.Random`` streams seeded from the run's seed.
"""

from __future__ import annotations

import random

from ltlkit.spec import Mission
from reputation.allocators import Allocator, Assignment, Plan, Problem
from reputation.ledger import Ledger
from reputation.state import ReputationState
from sim.executor import events as ev
from sim.executor.assembly import assemble
from sim.executor.forwarding import Forwarding
from sim.executor.gating import Gate
from sim.executor.housekeeping import housekeep
from sim.executor.jobs import Attempt, BoxState, Job, RobotState, Source
from sim.executor.monitor import TaskMonitor
from sim.executor.rating import rate
from sim.executor.result import SimulationResult
from sim.executor.skipping import at_rest, frame, skip
from sim.executor.state import Boxes, Clock, Log, Motion, Tally
from sim.executor.stepping import after_step, drive_movers, notice_touches
from sim.physics.layout import Layout
from sim.physics.world import World
from sim.settings import SimSettings

__all__ = ["Executor"]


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
        gate: Gate | None = None,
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
        #: the robots' automata (sim.executor.gating): None when the mission is not gated
        self.gate = gate
        #: why the run stopped before it was settled (None: it did not stop early)
        self.stopped: str | None = None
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
        #: the time, and when housekeeping is due (sim.executor.state)
        self.clock = Clock(settings.dt)
        #: which robots the step loop drives (sim.executor.state)
        self.motion = Motion()
        self.robots = [
            RobotState(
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
        self.forwarding = Forwarding(self)
        self.jobs: list[Job] = []
        m = len(self.box_names)
        self.box_jobs: list[list[Job]] = [[] for _ in range(m)]
        self.attempts: list[Attempt] = []
        #: the trace, the attempts' records and the frames (sim.executor.state)
        self.log = Log(max(1, round(frame_interval / settings.dt)) if frame_interval else 0)
        #: the boxes' states, lanes and outcomes (sim.executor.state)
        self.boxes = Boxes.waiting(tuple(layout.lane_of[k] for k in range(m)))
        #: the run's counts (sim.executor.state)
        self.tally = Tally()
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
            self.give_up(self.box_index[name], "no robot or coalition of the plan can push it")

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
        self.clock.dirty = True
        return job

    def drop_job(self, job: Job) -> None:
        for i in job.team:
            queue = self.robots[i].queue
            if job in queue:
                queue.remove(job)
        live = self.box_jobs[job.box]
        if job in live:
            live.remove(job)
        self.clock.dirty = True

    def retry(self, job: Job) -> None:
        """A task whose attempt failed or was withdrawn: forward it, or give it up
        after ``max_attempts``."""
        if self.boxes.attempts[job.box] >= self.settings.max_attempts:
            self.give_up(job.box, f"{self.boxes.attempts[job.box]} attempts (max_attempts)")
        else:
            self.forwarding.queue(job)

    # ------------------------------------------------------------------ events and ratings

    def emit(self, name: str) -> None:
        self.log.trace.append((self.clock.t, name))
        self.clock.last_event = self.clock.t
        if self.monitor is not None:
            self.monitor.feed(self.clock.t, name)
        gate = self.gate
        if gate is not None and gate.advance(name) and gate.waiting:
            self.clock.dirty = True  # a robot waited for its automaton: look again

    def job_events(self, job: Job, robot: RobotState) -> list[str]:
        """The events ``job`` leads to when ``robot`` takes it up, in order: ``FWD``
        (a delegated job's first pick-up), ``h<k>`` (a planned job's announcement),
        ``<team> to <b>``, ``<team> on <b>``, ``<b> to 3``."""
        out = []
        if job.attempt is None and job.delegated_from is not None and not job.forwarded:
            out.append(ev.FORWARD)
        if job.source is Source.PLAN and robot.index not in job.announced:
            out.append(ev.received(robot.index))
        team, box = self.team_label(job), self.box_names[job.box]
        out += [ev.reached(team, box), ev.pushing(team, box), ev.delivered(box)]
        return out

    def allowed(self, job: Job, robot: RobotState) -> bool:
        """May ``robot`` take ``job`` up (sim.executor.gating; always, for an ungated mission)?"""
        gate = self.gate
        if gate is None or gate.job_allowed(self.job_events(job, robot), job.team):
            return True
        gate.waiting = True
        return False

    def team_label(self, job: Job) -> str:
        return ev.team_label([self.names[i] for i in job.team])

    def rate(self, attempt: Attempt, ok: dict[int, bool]) -> None:
        """Rate the attempt's members (:func:`sim.executor.rating.rate`)."""
        self.state = rate(
            self.state,
            commander=self.commander,
            team=[self.names[i] for i in attempt.job.team],
            ok={self.names[i]: v for i, v in ok.items()},
            task=self.box_names[attempt.job.box],
            now=self.t0 + self.clock.t,
            ledger=self.ledger,
            mission=self.mission.name,
        )

    # ------------------------------------------------------------------ boxes and lanes

    def set_box(self, k: int, state: BoxState) -> None:
        closed = (BoxState.DELIVERED, BoxState.UNDONE)
        self.boxes.open += (self.boxes.state[k] in closed) - (state in closed)
        self.boxes.state[k] = state
        if state in closed and self.gate is not None:
            self.gate.close(k)
        lane = self.layout.lane_of[k]
        if state is BoxState.PRESENT:
            self.boxes.floor[lane] = k
        elif self.boxes.floor.get(lane) == k:
            del self.boxes.floor[lane]

    def give_up(self, k: int, reason: str) -> None:
        """Task k stays undone (``reason``); its box is taken out of the world (freeing
        its lane).  If a robot's automaton cannot be done without it, the run stops."""
        self.boxes.given_up[k] = reason
        self.set_box(k, BoxState.UNDONE)
        self.world.remove_box(k)
        self.clock.dirty = True
        if self.gate is not None and self.stopped is None:
            dead = self.gate.dead()
            if dead is not None:
                self.stopped = f"{self.box_names[k]} was given up ({reason}), so {dead}"

    # ------------------------------------------------------------------ the run

    def _settled(self) -> bool:
        return (
            self.boxes.open == 0
            and not self.forwarding.pending
            and not self.attempts
            and all(not r.queue and r.at_home for r in self.robots)
        )

    def run(self) -> SimulationResult:
        """Step the world until every box is delivered or given up and every robot is
        home (event ``returned``), or until ``max_time``; then the result."""
        world = self.world
        housekeep(self)
        finished = False
        while True:
            if self.log.frame_every and self.clock.step_count % self.log.frame_every == 0:
                self.log.frames.append(frame(self))
            if self.stopped is not None:
                break
            if self._settled():
                gate = self.gate
                if gate is not None and gate.owns(ev.RETURNED) and not gate.ready(ev.RETURNED):
                    self.stopped = "every robot is home, but " + gate.blocked_by(ev.RETURNED)
                    break
                finished = True
                self.emit(ev.RETURNED)
                break
            if self.clock.t >= self.max_time:
                break
            if at_rest(self):
                skip(self)
            drive_movers(self)
            world.step()
            if world.bumped:  # a touch: whoever was cruising decides again
                notice_touches(self)
            self.clock.step_count += 1
            self.clock.t = self.clock.step_count * self.clock.dt
            after_step(self)
            if self.clock.dirty or self.clock.t >= self.clock.next_check:
                housekeep(self)
        return assemble(self, finished)
