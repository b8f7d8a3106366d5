"""Attempts begun and ended: a team takes a job up, goes home or stands by, and an
attempt ends (delivered, failed, withdrawn, suspended, superseded).

The phases in between (travel, dock, push) are :mod:`sim.executor.phases`'
(docs/simulation.md, "Attempts").  An ended attempt that did not deliver is
forwarded (:mod:`sim.executor.forwarding`).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from sim.executor import events as ev
from sim.executor.jobs import Attempt, BoxState, Job, Phase, RobotState, Source
from sim.executor.result import AttemptRecord
from sim.physics.behaviours import Stand, Travel, offsets, place
from sim.physics.routes import route

if TYPE_CHECKING:
    from sim.executor.executor import Executor

__all__ = [
    "join",
    "head_for",
    "go_home",
    "stand_by",
    "end",
    "suspend",
    "withdraw",
    "watch_boxes",
]


def join(ex: Executor, robot: RobotState, job: Job) -> None:
    """``robot`` takes ``job`` up (the first member opens the attempt)."""
    attempt = job.attempt
    if attempt is None:
        team_offsets = offsets(len(job.team), ex.layout.box_size)
        attempt = Attempt(job, ex.clock.t, dict(zip(job.team, team_offsets, strict=True)))
        ex.world.wake(job.box)
        job.attempt = attempt
        ex.attempts.append(attempt)
        if job.delegated_from is not None and not job.forwarded:
            job.forwarded = True
            ex.tally.forwards += 1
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
    head_for(ex, robot, job)


def head_for(ex: Executor, robot: RobotState, job: Job) -> None:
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
    ex.motion.follow(robot, Travel(points, robot.speed, _brake(ex, robot)))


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
    ex.motion.follow(robot, Travel(points, robot.speed, _brake(ex, robot)))
    robot.going_home = True
    robot.standby = None


def stand_by(ex: Executor, robot: RobotState, lane: int) -> None:
    """Wait, without taking a job up, at the robot's place in front of ``lane``."""
    if robot.standby == lane:
        return
    target = ex.layout.waiting_place(lane, robot.index)
    points = route(ex.layout, ex.world, robot.index, target, lane=None)
    ex.motion.follow(robot, Travel(points, robot.speed, _brake(ex, robot)))
    robot.standby = lane
    robot.going_home = False
    robot.at_home = False


def _release(ex: Executor, attempt: Attempt) -> None:
    if attempt.phase is Phase.PUSH and ex.world.present[attempt.job.box]:
        ex.boxes.watch.add(attempt.job.box)  # it may roll on into area 3
    for i in attempt.joined:
        robot = ex.robots[i]
        robot.attempt = None
        ex.motion.follow(robot, Stand())
    if attempt in ex.attempts:
        ex.attempts.remove(attempt)
    attempt.job.attempt = None
    ex.clock.dirty = True


def _record(ex: Executor, attempt: Attempt, result: str) -> None:
    job = attempt.job
    ex.log.records.append(
        AttemptRecord(
            task=ex.box_names[job.box],
            team=tuple(ex.names[i] for i in job.team),
            dispatched=attempt.dispatched,
            reached=attempt.reached,
            pushing=attempt.pushing,
            ended=ex.clock.t,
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
    ex.boxes.attempts[job.box] += 1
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
        ex.tally.successes += 1
        return
    ex.tally.failures += 1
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
        ex.log.records.append(
            AttemptRecord(ex.box_names[job.box], team, ex.clock.t, None, None, ex.clock.t, result)
        )
    ex.drop_job(job)
    ex.boxes.attempts[job.box] += 1
    if result == "withdrawn":
        ex.tally.withdrawals += 1
    else:
        ex.tally.deadlocks += 1
    ex.retry(job)


def suspend(ex: Executor, attempt: Attempt) -> None:
    _record(ex, attempt, "suspended")
    for i in attempt.joined:
        ex.robots[i].suspended += 1
    _release(ex, attempt)


def watch_boxes(ex: Executor) -> None:
    """Boxes moved outside a push (released with momentum, or nudged by a robot on
    its way) are watched until they rest: one that enters area 3 is delivered."""
    world = ex.world
    if world.touched:
        ex.boxes.watch |= world.touched
        world.touched.clear()
    if not ex.boxes.watch:
        return
    pushed = {a.job.box for a in ex.attempts if a.phase is Phase.PUSH}
    for k in sorted(ex.boxes.watch):
        if not world.present[k] or k in pushed:
            ex.boxes.watch.discard(k)
        elif world.box_position(k)[0] >= ex.layout.x3:
            ex.boxes.watch.discard(k)
            _settle_box(ex, k)
        elif world.box_speed(k) < 1e-4 and not world.in_contact(k):
            ex.boxes.watch.discard(k)


def _settle_box(ex: Executor, k: int) -> None:
    """Box k entered area 3 outside a push: the task is done (no one is rated)."""
    ex.emit(ev.delivered(ex.box_names[k]))
    ex.world.remove_box(k)
    ex.set_box(k, BoxState.DELIVERED)
    ex.boxes.delivered_at[k] = ex.clock.t
    ex.boxes.delivered_by[k] = ex.boxes.last_team[k]
    ex.forwarding.discard_box(k)
    for job in ex.jobs:
        if job.box == k:
            if job.attempt is not None:
                attempt = job.attempt
                _record(ex, attempt, "superseded")
                _release(ex, attempt)
            ex.drop_job(job)
