"""The executor's work around each physics step: driving the robots before it,
noticing touches and updating the attempts and robots after it.

Before the step, :func:`drive_movers` asks each moving robot's behaviour for a
velocity and drives it.  A robot that travels at its speed cap in a steady state,
touching nothing, *coasts*: it is not asked again until the step its behaviour
names (:meth:`sim.physics.behaviours.Travel.cruise_steps`), kept in the run's
:class:`~sim.executor.state.Motion` (``coasting`` and the heap ``wakes``);
:func:`notice_touches` ends coasting (and an attempt's idling) at any touch.  A
pushing or travelling robot is driven by :mod:`sim.physics.steering` (the
behaviour's request and the drive in one call).  After the step, :func:`after_step` advances the
attempts (a push that nothing ends or moves on is passed over: :data:`QUIET_PUSHES`),
watches loose boxes, brings robots home and parks those at rest
(docs/simulation.md, "Speed").
"""

from __future__ import annotations

import heapq
from math import hypot
from typing import TYPE_CHECKING

from sim.executor.attempts import watch_boxes
from sim.executor.jobs import Attempt, Phase
from sim.executor.phases import advance, push
from sim.physics.behaviours import Push, Stand, Travel
from sim.physics.steering import drive_push, drive_travel

if TYPE_CHECKING:
    from sim.executor.run import RunState

_TRAVEL, _PUSH = Phase.TRAVEL, Phase.PUSH
#: a step no run reaches
_NEVER = 1 << 62

__all__ = ["QUIET_PUSHES", "PARK_SPEED", "drive_movers", "notice_touches", "after_step"]

#: an ungated push's step is written out in :func:`after_step` (False: every attempt is
#: advanced, the plain way; tests/test_sim_speed.py compares the two)
QUIET_PUSHES = True

#: m/s under which a robot holding still (standing, or arrived at its place) is parked:
#: its drive is set to zero and it is not driven again until its behaviour changes.
PARK_SPEED = 1e-4


def drive_movers(run: RunState) -> None:
    """Ask each moving robot's behaviour for a velocity and drive it.  A robot that
    travels at its speed cap in a steady state, touching nothing, *coasts*: the
    decisions that are sure to repeat (:meth:`Travel.cruise_steps`) are skipped,
    as the drive would skip their writes (docs/simulation.md, "Speed")."""
    world = run.world
    robots = run.robots
    step = run.clock.step_count
    motion = run.motion
    wakes = motion.wakes
    while wakes and wakes[0][0] <= step:
        until, i = heapq.heappop(wakes)
        behaviour = robots[i].behaviour
        if isinstance(behaviour, Travel) and behaviour.until == until:
            motion.wake(i)
    drive = world.drive
    for i in tuple(motion.driven):  # (a copy: robots start coasting in this loop)
        behaviour = robots[i].behaviour
        if type(behaviour) is Push:
            drive_push(world, i, behaviour)
        elif type(behaviour) is Travel:
            if drive_travel(world, i, behaviour) and behaviour.ahead > 0.0 and world.free(i):
                n = behaviour.cruise_steps(world, i)
                if n:
                    behaviour.until = step + n + 1
                    motion.coast(i)
                    heapq.heappush(wakes, (behaviour.until, i))
        else:
            vx, vy = behaviour.velocity(world, i)
            drive(i, vx, vy, behaviour.effort)


def _look_ahead(run: RunState) -> None:
    """Which attempts :func:`after_step` looks at until something changes: all but the
    travelling ones whose box is not in the world or sleeps while they idle (as its
    loop would find them now), and until when (the first idle attempt's end); the
    step loop looks again when the bodies' order changes (``world.epoch``: a box put
    down, taken away, dozing, asleep or woken), an attempt begins or ends
    (``work.changes``), a member is touched or housekeeping runs (``awake_epoch``
    set to -1)."""
    world = run.world
    work = run.work
    present = world.present
    asleep = world.asleep
    dozing = world.dozing
    sleeping = world._sleeping  # asleep()'s answers since the bodies' order changed
    step = run.clock.step_count
    until = _NEVER
    awake: list[Attempt] = []
    where: list[int] = []
    everything = list(work.attempts)
    for n, attempt in enumerate(everything):
        if attempt.phase is _TRAVEL:
            k = attempt.job.box
            if not present[k]:
                continue
            if attempt.idle_until > step and (
                dozing[k] or (asleep(k) if (known := sleeping.get(k)) is None else known)
            ):
                if attempt.idle_until < until:
                    until = attempt.idle_until
                continue
        awake.append(attempt)
        where.append(n)
    work.awake, work.awake_at, work.awake_all = awake, where, everything
    work.awake_until, work.awake_epoch, work.awake_changes = until, world.epoch, work.changes


def notice_touches(run: RunState) -> None:
    """After a step in which robots started touching something (``world.bumped``):
    each of them that was cruising decides again, and its attempt is looked at again."""
    world = run.world
    robots = run.robots
    for i in world.bumped:
        run.motion.wake(i)
        touched = robots[i].attempt
        if touched is not None:
            touched.idle_until = 0
            run.work.awake_epoch = -1  # after_step looks again
    world.bumped.clear()


def after_step(run: RunState) -> None:
    """After a step: advance the attempts (those waiting for their box only at
    housekeeping; an ungated push's step written out while it is not delivered and
    not due: :func:`sim.executor.phases.push` and ``overdue``'s tests, the stall
    test's reference moved on), watch loose boxes, bring robots home and park the
    ones at rest."""
    world = run.world
    present = world.present
    asleep = world.asleep
    dozing = world.dozing
    sleeping = world._sleeping  # asleep()'s answers since the bodies' order changed
    step = run.clock.step_count
    t = run.clock.t
    box_position = world.box_position
    x3 = run.setup.layout.x3
    settings = run.setup.settings
    progress, stall_time = settings.progress, settings.stall_time
    plain_push = run.gate is not None or not QUIET_PUSHES  # a held push is advance()'s
    work = run.work
    if (
        not (work.awake_epoch == world.epoch and work.awake_changes == work.changes)
        or step >= work.awake_until
    ):
        _look_ahead(run)
    everything = work.awake_all  # = list(work.attempts): nothing has changed since
    queue = work.awake
    where: list[int] | None = work.awake_at
    epoch, changes = world.epoch, work.changes
    j = 0
    while j < len(queue):
        if where is not None and (world.epoch != epoch or work.changes != changes):
            # something changed in this loop: the rest of the attempts the plain way
            queue = everything[where[j - 1] + 1 if j else 0 :]
            where = None
            j = 0
            continue
        attempt = queue[j]
        j += 1
        phase = attempt.phase
        if phase is _TRAVEL:
            k = attempt.job.box
            if not present[k]:
                continue
            if attempt.idle_until > step:
                known = sleeping.get(k)
                if dozing[k] or (asleep(k) if known is None else known):
                    continue
        elif phase is _PUSH and not plain_push:
            # push() and overdue() written out: a push that nothing ends or moves on
            deadline = attempt.deadline
            if deadline is None:
                due = attempt.job.deadline is not None  # overdue() would set it
            else:
                due = t > deadline + 1e-9 and not attempt.held
            if not due:
                x, y = box_position(attempt.job.box)
                if x < x3:
                    if attempt.breaks:  # (no deadline passed: advance() would push())
                        push(run, attempt)
                    elif hypot(x - attempt.ref_x, y - attempt.ref_y) >= progress:
                        attempt.ref_x, attempt.ref_y, attempt.ref_t = x, y, t
                        attempt.decided = True
                    elif t - attempt.ref_t >= stall_time:
                        push(run, attempt)
                    continue
        advance(run, attempt)
    if world.touched or run.boxes.watch:
        watch_boxes(run)
    robots = run.robots
    motion = run.motion
    robot_speed = world.robot_speed
    for i in tuple(motion.driven):  # (coasting ones cruise: neither arrived nor holding)
        robot = robots[i]
        behaviour = robot.behaviour
        if type(behaviour) is Travel:
            if not behaviour.arrived:
                continue
            if robot.going_home:
                robot.going_home = False
                robot.at_home = True
                behaviour = Stand()
                motion.follow(robot, behaviour)
                run.clock.dirty = True
        elif type(behaviour) is not Stand:
            continue
        if robot_speed(i) < PARK_SPEED:  # holding still: standing, or arrived
            world.park(i)
            motion.park(i)
