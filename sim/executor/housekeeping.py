"""The executor's housekeeping: what it does when something has changed or is due.

Run by the step loop (:func:`sim.executor.executor.execute`) at the start, after a
step that made the run *dirty* (a job added or dropped, an attempt ended, a box
delivered) and when the clock reaches ``next_check`` (a job's start, a deadline).
In this order: withdraw overdue jobs, put boxes down in clear lanes
(:mod:`sim.executor.lanes`), let idle boxes doze, break deadlocks and forward tasks
(:mod:`sim.executor.forwarding`), dispatch the robots without an attempt, and work
out the next time something is due.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from sim.executor.attempts import go_home, join, stand_by
from sim.executor.forwarding import forward, resolve_deadlocks, withdraw_overdue
from sim.executor.jobs import Phase
from sim.executor.lanes import place_boxes
from sim.executor.phases import advance
from sim.executor.trace import allowed

if TYPE_CHECKING:
    from sim.executor.run import RunState

__all__ = ["housekeep", "dispatch", "doze_idle_boxes"]


def housekeep(run: RunState) -> None:
    """Bring the run up to date (the module docs) and set ``run.clock.next_check``."""
    run.clock.dirty = False
    run.clock.next_check = math.inf
    run.work.awake_epoch = -1  # the step loop looks at the attempts again
    withdraw_overdue(run)
    place_boxes(run)
    doze_idle_boxes(run)
    resolve_deadlocks(run)
    if run.gate is not None:  # what waits for the automata now (forward, dispatch, holds)
        run.gate.waiting = any(a.held for a in run.work.attempts)
    forward(run)
    dispatch(run)
    for job in run.work.timed:  # the jobs with a deadline
        if job.deadline is not None and job.attempt is None:
            run.clock.next_check = min(run.clock.next_check, job.deadline + run.clock.dt)
    present = run.world.present
    for attempt in list(run.work.attempts):
        if attempt.phase is Phase.TRAVEL and not present[attempt.job.box]:
            advance(run, attempt)  # waiting for its box: only its deadlines can pass
            for t_e in (attempt.pickup_by, attempt.deadline, attempt.job.deadline):
                if t_e is not None:
                    run.clock.next_check = min(run.clock.next_check, t_e + run.clock.dt)


def dispatch(run: RunState) -> None:
    """Every robot without an attempt takes the first job of its queue that is due,
    whose box is in the world and that its automaton allows (:mod:`sim.executor.gating`); a
    robot whose due jobs all wait for their lanes stands by near the first one's lane,
    one with nothing due (or allowed) goes home.  So a robot never waits on a box that
    a lane holds back (docs/simulation.md)."""
    present = run.world.present
    for robot in run.robots:
        if robot.attempt is not None:
            continue
        chosen = None
        waiting = None
        for job in robot.queue:
            if run.clock.t + 1e-9 < job.start:
                run.clock.next_check = min(run.clock.next_check, job.start)
                continue
            if present[job.box]:
                if not allowed(run, job, robot):
                    continue  # its automaton does not allow it (yet): the next one
                chosen = job
                break
            if waiting is None:
                waiting = job
        if chosen is not None:
            join(run, robot, chosen)
        elif waiting is not None:
            stand_by(run, robot, run.setup.layout.lane_of[waiting.box])
        else:
            go_home(run, robot)


def doze_idle_boxes(run: RunState) -> None:
    """Boxes at rest that no attempt works on leave the solver (docs/simulation.md,
    "Speed"); :func:`sim.executor.attempts.join` wakes a box when a team takes it up."""
    world = run.world
    busy = {a.job.box for a in run.work.attempts}
    floor = run.boxes.floor
    for lane in run.boxes.lanes:
        k = floor.get(lane)
        if (
            k is not None
            and world.present[k]
            and not world.dozing[k]
            and k not in busy
            and k not in run.boxes.watch
            and world.box_speed(k) < 1e-6
            and not world.in_contact(k)
        ):
            world.doze(k)
