"""The executor's housekeeping: what it does when something has changed or is due.

Run by :meth:`sim.executor.executor.Executor.run` at the start, after a step that made the run
*dirty* (a job added or dropped, an attempt ended, a box delivered) and when the
clock reaches ``next_check`` (a job's start, a deadline).  In this order: withdraw
overdue jobs, put boxes down in clear lanes (:mod:`sim.executor.lanes`), let idle boxes doze,
break deadlocks and forward tasks (:mod:`sim.executor.forwarding`), dispatch the robots
without an attempt, and work out the next time something is due.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from sim.executor.attempts import go_home, join, stand_by
from sim.executor.jobs import Phase
from sim.executor.lanes import place_boxes
from sim.executor.phases import advance

if TYPE_CHECKING:
    from sim.executor.executor import Executor

__all__ = ["housekeep", "dispatch", "doze_idle_boxes"]


def housekeep(ex: Executor) -> None:
    """Bring the run up to date (the module docs) and set ``ex.clock.next_check``."""
    ex.clock.dirty = False
    ex.clock.next_check = math.inf
    forwarding = ex.forwarding
    forwarding.withdraw_overdue()
    place_boxes(ex)
    doze_idle_boxes(ex)
    forwarding.resolve_deadlocks()
    if ex.gate is not None:  # what waits for the automata now (forward, dispatch, holds)
        ex.gate.waiting = any(a.held for a in ex.attempts)
    forwarding.forward()
    dispatch(ex)
    for job in ex.jobs:
        if job.deadline is not None and job.attempt is None:
            ex.clock.next_check = min(ex.clock.next_check, job.deadline + ex.clock.dt)
    present = ex.world.present
    for attempt in list(ex.attempts):
        if attempt.phase is Phase.TRAVEL and not present[attempt.job.box]:
            advance(ex, attempt)  # waiting for its box: only its deadlines can pass
            for t_e in (attempt.pickup_by, attempt.deadline, attempt.job.deadline):
                if t_e is not None:
                    ex.clock.next_check = min(ex.clock.next_check, t_e + ex.clock.dt)


def dispatch(ex: Executor) -> None:
    """Every robot without an attempt takes the first job of its queue that is due,
    whose box is in the world and that its automaton allows (:mod:`sim.executor.gating`); a
    robot whose due jobs all wait for their lanes stands by near the first one's lane,
    one with nothing due (or allowed) goes home.  So a robot never waits on a box that
    a lane holds back (docs/simulation.md)."""
    present = ex.world.present
    for robot in ex.robots:
        if robot.attempt is not None:
            continue
        chosen = None
        waiting = None
        for job in robot.queue:
            if ex.clock.t + 1e-9 < job.start:
                ex.clock.next_check = min(ex.clock.next_check, job.start)
                continue
            if present[job.box]:
                if not ex.allowed(job, robot):
                    continue  # its automaton does not allow it (yet): the next one
                chosen = job
                break
            if waiting is None:
                waiting = job
        if chosen is not None:
            join(ex, robot, chosen)
        elif waiting is not None:
            stand_by(ex, robot, ex.layout.lane_of[waiting.box])
        else:
            go_home(ex, robot)


def doze_idle_boxes(ex: Executor) -> None:
    """Boxes at rest that no attempt works on leave the solver (docs/simulation.md,
    "Speed"); :func:`sim.executor.attempts.join` wakes a box when a team takes it up."""
    world = ex.world
    busy = {a.job.box for a in ex.attempts}
    floor = ex.boxes.floor
    for lane in ex.boxes.lanes:
        k = floor.get(lane)
        if (
            k is not None
            and world.present[k]
            and not world.dozing[k]
            and k not in busy
            and k not in ex.boxes.watch
            and world.box_speed(k) < 1e-6
            and not world.in_contact(k)
        ):
            world.doze(k)
