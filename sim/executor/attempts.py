"""The attempt state machine: a team takes a job up, travels, docks, pushes, ends.

Phases (:class:`sim.executor.jobs.Phase`) and their ends, checked once per physics step by
:func:`advance` (docs/simulation.md, "Attempts"):

- ``TRAVEL``: each member goes to its place behind the box (or, while the box waits
  for its lane, to the lane's entrance).  Once the box is there and every member
  has arrived: event ``<team> to <box>``, ``DOCK``.  Not picked up by ``pickup_by``
  (the periodical constraint, §3.2): ``withdrawn``.
- ``DOCK``: every member closes in until it touches the box: ``<team> on <box>``,
  ``PUSH``.  Not docked within :data:`DOCK_LIMIT`: ``stalled``.
- ``PUSH``: the box's centre crosses x3: ``delivered``.  No ``progress`` for
  ``stall_time`` at full force: ``stalled`` (no one's fault), or ``broke down`` if
  a member broke down on the way.  Past the delivery deadline: ``overdue``.

An ended attempt that did not deliver is forwarded (:mod:`sim.executor.forwarding`).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from sim.executor import events as ev
from sim.executor.jobs import Attempt, BoxState, Job, Phase, RobotState, Source
from sim.executor.result import AttemptRecord
from sim.physics.behaviours import Dock, Push, Stand, Travel, offsets, place
from sim.physics.routes import route

if TYPE_CHECKING:
    from sim.executor.executor import Executor

__all__ = ["DOCK_LIMIT", "join", "go_home", "stand_by", "advance", "end", "suspend", "withdraw"]

#: s a team may spend docking before the attempt counts as stalled.
DOCK_LIMIT = 20.0
#: m, besides the way a push needs to stop, by which a held push stops short of x3.
HOLD_MARGIN = 0.05


def join(ex: Executor, robot: RobotState, job: Job) -> None:
    """``robot`` takes ``job`` up (the first member opens the attempt)."""
    attempt = job.attempt
    if attempt is None:
        team_offsets = offsets(len(job.team), ex.layout.box_size)
        attempt = Attempt(job, ex.t, dict(zip(job.team, team_offsets, strict=True)))
        ex.world.wake(job.box)
        job.attempt = attempt
        ex.attempts.append(attempt)
        if job.delegated_from is not None and not job.forwarded:
            job.forwarded = True
            ex.forwards += 1
            ex.emit(ev.FORWARD)
    if job.source is Source.PLAN and robot.index not in job.announced:
        job.announced.add(robot.index)
        ex.emit(ev.received(robot.index))
    attempt.joined.append(robot.index)
    attempt.idle_until = 0
    robot.standby = None
    if job.deadline is None and ex.window is not None:
        # §3.2: the allocation is valid from t_b (taken up) to t_e: the way to the box
        # at the robot's speed, plus the window for waiting (for its lane, its team)
        way = _way(ex, robot, job) / robot.speed + ex.settings.accel_time
        by = attempt.dispatched + way + ex.window
        attempt.pickup_by = by if attempt.pickup_by is None else max(attempt.pickup_by, by)
    robot.attempt = attempt
    robot.going_home = False
    robot.at_home = False
    _head_for(ex, robot, job)


def _head_for(ex: Executor, robot: RobotState, job: Job) -> None:
    """Travel to the member's place behind the box or, while the box waits for its
    lane, to the lane's entrance in front of area 2 (standing in the lane would
    block the box now in it)."""
    k = job.box
    lane = ex.layout.lane_of[k]
    if ex.world.present[k]:
        assert job.attempt is not None
        job.attempt.box_seen = True
        target = place(ex.world, ex.layout, k, job.attempt.offsets[robot.index])
    else:
        target = ex.layout.waiting_place(lane, robot.index)
    points = route(ex.layout, ex.world, robot.index, target, lane=lane)
    robot.follow(Travel(points, robot.speed, _brake(ex, robot)))


def _way(ex: Executor, robot: RobotState, job: Job) -> float:
    """The length of the robot's route to its place behind the box's spot."""
    x, y = ex.world.robot_position(robot.index)
    k = job.box
    sx, sy = ex.world.box_position(k) if ex.world.present[k] else ex.layout.spots[k]
    back = ex.layout.box_size / 2 + ex.layout.robot_radius
    points = ex.layout.route((x, y), (sx - back, sy), lane=ex.layout.lane_of[job.box])
    total = 0.0
    for px, py in points:
        total += math.hypot(px - x, py - y)
        x, y = px, py
    return total


def _brake(ex: Executor, robot: RobotState) -> float:
    return robot.speed / ex.settings.accel_time / 2


def go_home(ex: Executor, robot: RobotState) -> None:
    if robot.going_home or robot.at_home:
        return
    points = route(ex.layout, ex.world, robot.index, robot.home, lane=None)
    robot.follow(Travel(points, robot.speed, _brake(ex, robot)))
    robot.going_home = True
    robot.standby = None


def stand_by(ex: Executor, robot: RobotState, lane: int) -> None:
    """Wait, without taking a job up, at the robot's place in front of ``lane``."""
    if robot.standby == lane:
        return
    target = ex.layout.waiting_place(lane, robot.index)
    points = route(ex.layout, ex.world, robot.index, target, lane=None)
    robot.follow(Travel(points, robot.speed, _brake(ex, robot)))
    robot.standby = lane
    robot.going_home = False
    robot.at_home = False


def _release(ex: Executor, attempt: Attempt) -> None:
    if attempt.phase is Phase.PUSH and ex.world.present[attempt.job.box]:
        ex.watch.add(attempt.job.box)  # it may roll on into area 3
    for i in attempt.joined:
        robot = ex.robots[i]
        robot.attempt = None
        robot.follow(Stand())
    if attempt in ex.attempts:
        ex.attempts.remove(attempt)
    attempt.job.attempt = None
    ex.dirty = True


def _record(ex: Executor, attempt: Attempt, result: str) -> None:
    job = attempt.job
    ex.records.append(
        AttemptRecord(
            task=ex.box_names[job.box],
            team=tuple(ex.names[i] for i in job.team),
            dispatched=attempt.dispatched,
            reached=attempt.reached,
            pushing=attempt.pushing,
            ended=ex.t,
            result=result,
            broken=tuple(ex.names[i] for i in attempt.broken),
        )
    )


def end(ex: Executor, attempt: Attempt, result: str) -> None:
    """The attempt is over with ``result``; a failed task is forwarded (or given up
    after ``max_attempts``)."""
    job = attempt.job
    _record(ex, attempt, result)
    _release(ex, attempt)
    ex.drop_job(job)
    ex.task_attempts[job.box] += 1
    for i in job.team:
        robot = ex.robots[i]
        robot.attempts += 1
        if result == "delivered":
            robot.successes += 1
        else:
            robot.failures += 1
        if i in attempt.broken:
            robot.breakdowns += 1
    if result == "delivered":
        ex.successes += 1
        return
    ex.failures += 1
    ex.retry(job)


def withdraw(ex: Executor, job: Job, result: str) -> None:
    """Take ``job`` back without rating anyone (``withdrawn``: not picked up in its
    period; ``circular wait``, ``stuck``: a deadlock resolved) and reallocate it."""
    if job.attempt is not None:
        attempt = job.attempt
        _record(ex, attempt, result)
        _release(ex, attempt)
    else:  # a queued job: recorded as an attempt that never left
        team = tuple(ex.names[i] for i in job.team)
        ex.records.append(
            AttemptRecord(ex.box_names[job.box], team, ex.t, None, None, ex.t, result)
        )
    ex.drop_job(job)
    ex.task_attempts[job.box] += 1
    if result == "withdrawn":
        ex.withdrawals += 1
    else:
        ex.deadlocks += 1
    ex.retry(job)


def suspend(ex: Executor, attempt: Attempt) -> None:
    _record(ex, attempt, "suspended")
    for i in attempt.joined:
        ex.robots[i].suspended += 1
    _release(ex, attempt)


def _start_push(ex: Executor, attempt: Attempt) -> None:
    job = attempt.job
    k = job.box
    ex.emit(ev.pushing(ex.team_label(job), ex.box_names[k]))
    ex.last_team[k] = tuple(ex.names[i] for i in job.team)
    attempt.phase = Phase.PUSH
    attempt.pushing = ex.t
    x, y = ex.world.box_position(k)
    attempt.on_x, attempt.on_y = x, y
    # the stall clock starts once the push has leaned in to its full force
    attempt.ref_x, attempt.ref_y = x, y
    attempt.ref_t = ex.t + ex.settings.accel_time
    if job.deadline is not None:
        attempt.deadline = job.deadline
    elif ex.window is not None:
        attempt.deadline = ex.t + ex.window  # Table 2: r_e = r_b + 30 s
    if ex.failures_on:
        remaining = max(0.0, ex.layout.x3 - x)
        for i in job.team:
            robot = ex.robots[i]
            fails, where = robot.rng.random(), robot.rng.random()
            if fails >= robot.reliability:
                attempt.breaks[i] = where * remaining
    _push(ex, attempt, min(ex.robots[i].speed for i in job.team))


def _push(ex: Executor, attempt: Attempt, speed: float) -> None:
    job = attempt.job
    for i in job.team:
        push = Push(ex.layout, job.box, attempt.offsets[i], speed, ex.dt / ex.settings.accel_time)
        push.dead = i in attempt.broken
        ex.robots[i].follow(push)


def advance(ex: Executor, attempt: Attempt) -> None:
    """One step of the state machine (see the module docs)."""
    t = ex.t
    world = ex.world
    job = attempt.job
    k = job.box
    if attempt.deadline is None and job.deadline is not None:
        attempt.deadline = job.deadline
    if attempt.deadline is not None and t > attempt.deadline + 1e-9 and not attempt.held:
        end(ex, attempt, "overdue")
        ex.rate(attempt, {i: False for i in job.team})
        return
    phase = attempt.phase
    if phase is Phase.TRAVEL:
        if attempt.pickup_by is not None and t > attempt.pickup_by + 1e-9:
            withdraw(ex, job, "withdrawn")
            return
        if not world.present[k]:
            return
        if not attempt.box_seen:  # the box has been put down: go to it
            attempt.box_seen = True
            for i in attempt.joined:
                _head_for(ex, ex.robots[i], job)
        if len(attempt.joined) < len(job.team):
            return
        arrived = True
        here = world.box_position(k)
        moved = here != attempt.placed_at
        for i in job.team:
            robot = ex.robots[i]
            behaviour = robot.behaviour
            if not isinstance(behaviour, Travel):
                return
            if behaviour.k == len(behaviour.points) - 1 and (moved or not behaviour.final):
                behaviour.final = True
                ex.coasting.discard(i)
                if behaviour.retarget(place(world, ex.layout, k, attempt.offsets[i])):
                    robot.moving = True
            arrived = arrived and behaviour.arrived
        attempt.placed_at = here
        if not arrived:
            _idle(ex, attempt)
        if arrived:
            event = ev.reached(ex.team_label(job), ex.box_names[k])
            if not _ready(ex, attempt, event):
                return  # at the places, waiting for the automata to allow the event
            ex.emit(event)
            attempt.phase = Phase.DOCK
            attempt.reached = t
            speed = min(ex.robots[i].speed for i in job.team)
            for i in job.team:
                ex.robots[i].follow(Dock(ex.layout, k, attempt.offsets[i], speed))
    elif phase is Phase.DOCK:
        if all(_touching(ex.robots[i]) for i in job.team):
            if _ready(ex, attempt, ev.pushing(ex.team_label(job), ex.box_names[k])):
                _start_push(ex, attempt)
        elif attempt.reached is not None and t - attempt.reached > DOCK_LIMIT:
            end(ex, attempt, "stalled")
    else:
        x, y = world.box_position(k)
        if x >= ex.layout.x3:
            _deliver(ex, attempt)
            return
        if ex.gate is not None and _hold_short(ex, attempt, x):
            return
        if attempt.breaks:
            progress = math.hypot(x - attempt.on_x, y - attempt.on_y)
            for i, at in attempt.breaks.items():
                behaviour = ex.robots[i].behaviour
                if i not in attempt.broken and progress >= at and isinstance(behaviour, Push):
                    attempt.broken.append(i)
                    behaviour.dead = True
        if math.hypot(x - attempt.ref_x, y - attempt.ref_y) >= ex.settings.progress:
            attempt.ref_x, attempt.ref_y, attempt.ref_t = x, y, t
            attempt.decided = True
        elif t - attempt.ref_t >= ex.settings.stall_time:
            broken = bool(attempt.broken)
            end(ex, attempt, "broke down" if broken else "stalled")
            if broken:
                ex.rate(attempt, {i: i not in attempt.broken for i in job.team})


def _ready(ex: Executor, attempt: Attempt, event: str) -> bool:
    """May ``event`` happen now (:meth:`sim.executor.gating.Gate.ready`)?  If not, the attempt
    is held: it waits where it is, and the dock limit does not run."""
    gate = ex.gate
    ready = gate is None or gate.ready(event)
    attempt.held = not ready
    if not ready:
        assert gate is not None
        gate.waiting = True
    return ready


def _hold_short(ex: Executor, attempt: Attempt, x: float) -> bool:
    """A push whose delivery the automata do not allow yet stops short of x3 (the
    members stand; a box pushed at speed v comes to rest within v × accel_time) and
    goes on once they allow it.  True while it holds (no stall test then)."""
    job = attempt.job
    gate = ex.gate
    assert gate is not None
    event = ev.delivered(ex.box_names[job.box])
    if not gate.owns(event):
        return False
    speed = min(ex.robots[i].speed for i in job.team)
    if not attempt.held and x < ex.layout.x3 - speed * ex.settings.accel_time - HOLD_MARGIN:
        return False
    if gate.ready(event):
        if attempt.held:  # lean in again, the stall clock from full force
            attempt.held = False
            if attempt.deadline is not None:  # the wait is not the team's: it does not count
                attempt.deadline += ex.t - attempt.held_at
            attempt.ref_x, attempt.ref_y = ex.world.box_position(job.box)
            attempt.ref_t = ex.t + ex.settings.accel_time
            _push(ex, attempt, speed)
        return False
    if not attempt.held:
        attempt.held = True
        attempt.held_at = ex.t
        for i in job.team:
            ex.robots[i].follow(Stand())
    gate.waiting = True
    return True


def _idle(ex: Executor, attempt: Attempt) -> None:
    """Set ``attempt.idle_until``: while its box sleeps (it cannot move) and each
    member coasts (it cannot arrive: :meth:`Travel.cruise_steps`) or holds its place,
    parked, and no deadline can pass, the travelling attempt's look changes nothing.
    A touch of a member ends this early (the executor's step loop)."""
    until = None  # the first step at which a member is asked for a velocity again
    for i in attempt.job.team:
        robot = ex.robots[i]
        behaviour = robot.behaviour
        if not isinstance(behaviour, Travel):
            return
        if i in ex.coasting:
            if behaviour.k == len(behaviour.points) - 1 and not behaviour.final:
                return
            until = behaviour.until if until is None else min(until, behaviour.until)
        elif not (behaviour.arrived and not robot.moving):
            return
    if until is None:
        return
    for t_e in (attempt.deadline, attempt.pickup_by):
        if t_e is not None:
            until = min(until, int(t_e / ex.dt) - 1)
    attempt.idle_until = until


def _touching(robot: RobotState) -> bool:
    behaviour = robot.behaviour
    return isinstance(behaviour, Dock) and behaviour.touching


def _deliver(ex: Executor, attempt: Attempt) -> None:
    job = attempt.job
    k = job.box
    ex.emit(ev.delivered(ex.box_names[k]))
    ex.world.remove_box(k)
    ex.set_box(k, BoxState.DELIVERED)
    ex.delivered_at[k] = ex.t
    ex.delivered_by[k] = tuple(ex.names[i] for i in job.team)
    end(ex, attempt, "delivered")
    ex.rate(attempt, {i: i not in attempt.broken for i in job.team})


def watch_boxes(ex: Executor) -> None:
    """Boxes moved outside a push (released with momentum, or nudged by a robot on
    its way) are watched until they rest: one that enters area 3 is delivered."""
    world = ex.world
    if world.touched:
        ex.watch |= world.touched
        world.touched.clear()
    if not ex.watch:
        return
    pushed = {a.job.box for a in ex.attempts if a.phase is Phase.PUSH}
    for k in sorted(ex.watch):
        if not world.present[k] or k in pushed:
            ex.watch.discard(k)
        elif world.box_position(k)[0] >= ex.layout.x3:
            ex.watch.discard(k)
            _settle_box(ex, k)
        elif world.box_speed(k) < 1e-4 and not world.in_contact(k):
            ex.watch.discard(k)


def _settle_box(ex: Executor, k: int) -> None:
    """Box k entered area 3 outside a push: the task is done (no one is rated)."""
    ex.emit(ev.delivered(ex.box_names[k]))
    ex.world.remove_box(k)
    ex.set_box(k, BoxState.DELIVERED)
    ex.delivered_at[k] = ex.t
    ex.delivered_by[k] = ex.last_team[k]
    ex.forwarding.discard_box(k)
    for job in ex.jobs:
        if job.box == k:
            if job.attempt is not None:
                attempt = job.attempt
                _record(ex, attempt, "superseded")
                _release(ex, attempt)
            ex.drop_job(job)
