"""The executor: a plan becomes behaviours, the physics happens, events are emitted.

Seed §4.1 and §2; docs/simulation.md, "The executor".  Read this module first.
:func:`start` makes the run's state (:class:`sim.executor.run.RunState`: the
mission's constants and one small record per concern) and turns the plan into jobs
(:mod:`sim.executor.work`); :func:`execute` is the step loop, which calls plain
functions of that state:

- around each physics step, :mod:`sim.executor.stepping` (driving and coasting
  before it; touches, the attempts' phases and parking after it);
- the attempt's phases, one function each, :mod:`sim.executor.phases` (travel,
  dock, push, and the deadline), begun and ended by :mod:`sim.executor.attempts`;
- when something changed or is due, :mod:`sim.executor.housekeeping` (boxes put
  down by :mod:`sim.executor.lanes`, dozing, forwarding and deadlocks by
  :mod:`sim.executor.forwarding`, dispatching);
- when nothing can happen, :mod:`sim.executor.skipping` (and the frames);
- events, gating and ratings, :mod:`sim.executor.trace`; the result,
  :mod:`sim.executor.assembly`.

Each robot keeps a queue of its jobs and takes the first once the job's planned
start (the method's issue time, t_b, or the team's expected availability) has come;
the team works through an attempt, then goes on to its next job or returns home to
area 1 and waits.  Events (:mod:`sim.executor.events`) are emitted at the physics
step at which their condition holds, with its time.  Randomness comes only from
``random.Random`` streams seeded from the run's seed.
"""

from __future__ import annotations

from ltlkit.planning.gc_pause import frozen_gc
from ltlkit.spec import Mission
from reputation.allocators import Allocator, Plan, Problem
from reputation.ledger import Ledger
from reputation.state import ReputationState
from sim.executor import events as ev
from sim.executor.assembly import assemble
from sim.executor.gating import Gate
from sim.executor.housekeeping import housekeep
from sim.executor.jobs import Source
from sim.executor.monitor import TaskMonitor
from sim.executor.result import SimulationResult
from sim.executor.run import RunState, Setup
from sim.executor.skipping import at_rest, frame, skip
from sim.executor.stepping import after_step, drive_movers, notice_touches
from sim.executor.trace import emit
from sim.executor.work import give_up, new_job
from sim.physics.layout import Layout
from sim.settings import SimSettings

__all__ = ["start", "add_plan", "settled", "execute"]


def start(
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
) -> RunState:
    """The run of ``mission`` from ``plan`` at time 0 (``state``: the reputation
    state, whose clock is the run's time 0), ready to :func:`execute` once."""
    setup = Setup.of(
        mission,
        method=method,
        seed=seed,
        allocator=allocator,
        problem=problem,
        plan=plan,
        commander=commander,
        layout=layout,
        settings=settings,
        max_time=max_time,
        t0=state.clock,
        ledger=ledger,
    )
    run = RunState.new(setup, state, gate=gate, monitor=monitor, frame_interval=frame_interval)
    add_plan(run, plan, homologous)
    return run


def add_plan(run: RunState, plan: Plan, homologous: bool) -> None:
    """Each assignment of ``plan`` becomes a job (in the plan's order); its unassigned
    tasks are given up.  ``homologous``: the plan is §4.1's opening, in which a robot
    that cannot push its box is no delegation."""
    setup = run.setup
    for order, a in enumerate(plan.assignments):
        k = setup.box_index[a.task]
        team = tuple(setup.index[r] for r in a.robots)
        start = max(0.0, a.start - setup.t0)
        deadline = a.deadline - setup.t0 if setup.windowed[k] and a.deadline is not None else None
        delegated = (
            None if homologous or a.delegated_from is None else setup.index[a.delegated_from]
        )
        new_job(
            run, k, team, start, (1.0, start, float(order)), deadline, Source.PLAN, a, delegated
        )
    for name in plan.unassigned:
        give_up(run, setup.box_index[name], "no robot or coalition of the plan can push it")


def settled(run: RunState) -> bool:
    """Every box is delivered or given up, nothing waits to be forwarded, no attempt is
    under way and every robot is home with an empty queue."""
    return (
        run.boxes.open == 0
        and not run.pending.jobs
        and not run.work.attempts
        and all(not r.queue and r.at_home for r in run.robots)
    )


def execute(run: RunState) -> SimulationResult:
    """Step the world until every box is delivered or given up and every robot is home
    (event ``returned``), or until ``max_time``; then the result."""
    world = run.world
    clock = run.clock
    log = run.log
    max_time = run.setup.max_time
    housekeep(run)
    finished = False
    with frozen_gc():  # the set-up lives through the run: out of the collector's passes
        while True:
            if log.frame_every and clock.step_count % log.frame_every == 0:
                log.frames.append(frame(run))
            if run.stopped is not None:
                break
            if run.boxes.open == 0 and settled(run):
                gate = run.gate
                if gate is not None and gate.owns(ev.RETURNED) and not gate.ready(ev.RETURNED):
                    run.stopped = "every robot is home, but " + gate.blocked_by(ev.RETURNED)
                    break
                finished = True
                emit(run, ev.RETURNED)
                break
            if clock.t >= max_time:
                break
            if at_rest(run):
                skip(run)
            drive_movers(run)
            world.step()
            if world.bumped:  # a touch: whoever was cruising decides again
                notice_touches(run)
            clock.step_count += 1
            clock.t = clock.step_count * clock.dt
            after_step(run)
            if clock.dirty or clock.t >= clock.next_check:
                housekeep(run)
        return assemble(run, finished)
