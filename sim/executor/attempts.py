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
from sim.executor.trace import emit
from sim.executor.work import discard_pending, drop_job, retry, set_box
from sim.physics.behaviours import Stand, Travel, offsets, place
from sim.physics.routes import route

if TYPE_CHECKING:
    from sim.executor.run import RunState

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


def join(run: RunState, robot: RobotState, job: Job) -> None:
    """``robot`` takes ``job`` up (the first member opens the attempt)."""
    attempt = job.attempt
    if attempt is None:
        team_offsets = offsets(len(job.team), run.setup.layout.box_size)
        attempt = Attempt(job, run.clock.t, dict(zip(job.team, team_offsets, strict=True)))
        run.world.wake(job.box)
        job.attempt = attempt
        run.work.attempts.append(attempt)
        run.work.changes += 1
        if job.delegated_from is not None and not job.forwarded:
            job.forwarded = True
            run.tally.forwards += 1
            emit(run, ev.FORWARD)
    if job.source is Source.PLAN and robot.index not in job.announced:
        job.announced.add(robot.index)
        emit(run, ev.received(robot.index))
    attempt.joined.append(robot.index)
    attempt.idle_until = 0
    robot.standby = None
    if job.deadline is None and run.setup.window is not None:
        # §3.2: the allocation is valid from t_b (taken up) to t_e: the way to the box
        # at the robot's speed, plus the window for waiting (for its lane, its team)
        way = _way(run, robot, job) / robot.speed + run.setup.settings.accel_time
        by = attempt.dispatched + way + run.setup.window
        attempt.pickup_by = by if attempt.pickup_by is None else max(attempt.pickup_by, by)
    robot.attempt = attempt
    robot.going_home = False
    robot.at_home = False
    head_for(run, robot, job)


def head_for(run: RunState, robot: RobotState, job: Job) -> None:
    """Travel to the member's place behind the box or, while the box waits for its
    lane, to the lane's entrance in front of area 2 (standing in the lane would
    block the box now in it)."""
    k = job.box
    lane = run.setup.layout.lane_of[k]
    if run.world.present[k]:
        assert job.attempt is not None
        job.attempt.box_seen = True
        target = place(run.world, run.setup.layout, k, job.attempt.offsets[robot.index])
    else:
        target = run.setup.layout.waiting_place(lane, robot.index)
    points = route(run.setup.layout, run.world, robot.index, target, lane=lane)
    run.motion.follow(robot, Travel(points, robot.speed, _brake(run, robot)))


def _way(run: RunState, robot: RobotState, job: Job) -> float:
    """The length of the robot's route to its place behind the box's spot."""
    x, y = run.world.robot_position(robot.index)
    k = job.box
    sx, sy = run.world.box_position(k) if run.world.present[k] else run.setup.layout.spots[k]
    back = run.setup.layout.box_size / 2 + run.setup.layout.robot_radius
    points = run.setup.layout.route((x, y), (sx - back, sy), lane=run.setup.layout.lane_of[job.box])
    total = 0.0
    for px, py in points:
        total += math.hypot(px - x, py - y)
        x, y = px, py
    return total


def _brake(run: RunState, robot: RobotState) -> float:
    return robot.speed / run.setup.settings.accel_time / 2


def go_home(run: RunState, robot: RobotState) -> None:
    if robot.going_home or robot.at_home:
        return
    points = route(run.setup.layout, run.world, robot.index, robot.home, lane=None)
    run.motion.follow(robot, Travel(points, robot.speed, _brake(run, robot)))
    robot.going_home = True
    robot.standby = None


def stand_by(run: RunState, robot: RobotState, lane: int) -> None:
    """Wait, without taking a job up, at the robot's place in front of ``lane``."""
    if robot.standby == lane:
        return
    target = run.setup.layout.waiting_place(lane, robot.index)
    points = route(run.setup.layout, run.world, robot.index, target, lane=None)
    run.motion.follow(robot, Travel(points, robot.speed, _brake(run, robot)))
    robot.standby = lane
    robot.going_home = False
    robot.at_home = False


def _release(run: RunState, attempt: Attempt) -> None:
    if attempt.phase is Phase.PUSH and run.world.present[attempt.job.box]:
        run.boxes.watch.add(attempt.job.box)  # it may roll on into area 3
    for i in attempt.joined:
        robot = run.robots[i]
        robot.attempt = None
        run.motion.follow(robot, Stand())
    if attempt in run.work.attempts:
        run.work.attempts.remove(attempt)
        run.work.changes += 1
    attempt.job.attempt = None
    run.clock.dirty = True


def _record(run: RunState, attempt: Attempt, result: str) -> None:
    job = attempt.job
    run.log.records.append(
        AttemptRecord(
            task=run.setup.box_names[job.box],
            team=tuple(run.setup.names[i] for i in job.team),
            dispatched=attempt.dispatched,
            reached=attempt.reached,
            pushing=attempt.pushing,
            ended=run.clock.t,
            result=result,
            broken=tuple(run.setup.names[i] for i in attempt.broken),
        )
    )


def end(run: RunState, attempt: Attempt, result: str) -> None:
    """The attempt is over with ``result``; a failed task is forwarded (or given up
    after ``max_attempts``)."""
    job = attempt.job
    _record(run, attempt, result)
    _release(run, attempt)
    drop_job(run, job)
    run.boxes.attempts[job.box] += 1
    for i in job.team:
        robot = run.robots[i]
        robot.attempts += 1
        if result == "delivered":
            robot.successes += 1
        else:
            robot.failures += 1
        if i in attempt.broken:
            robot.breakdowns += 1
    if result == "delivered":
        run.tally.successes += 1
        return
    run.tally.failures += 1
    retry(run, job)


def withdraw(run: RunState, job: Job, result: str) -> None:
    """Take ``job`` back without rating anyone (``withdrawn``: not picked up in its
    period; ``circular wait``, ``stuck``: a deadlock resolved) and reallocate it."""
    if job.attempt is not None:
        attempt = job.attempt
        _record(run, attempt, result)
        _release(run, attempt)
    else:  # a queued job: recorded as an attempt that never left
        team = tuple(run.setup.names[i] for i in job.team)
        run.log.records.append(
            AttemptRecord(
                run.setup.box_names[job.box], team, run.clock.t, None, None, run.clock.t, result
            )
        )
    drop_job(run, job)
    run.boxes.attempts[job.box] += 1
    if result == "withdrawn":
        run.tally.withdrawals += 1
    else:
        run.tally.deadlocks += 1
    retry(run, job)


def suspend(run: RunState, attempt: Attempt) -> None:
    _record(run, attempt, "suspended")
    for i in attempt.joined:
        run.robots[i].suspended += 1
    _release(run, attempt)


def watch_boxes(run: RunState) -> None:
    """Boxes moved outside a push (released with momentum, or nudged by a robot on
    its way) are watched until they rest: one that enters area 3 is delivered."""
    world = run.world
    if world.touched:
        run.boxes.watch |= world.touched
        world.touched.clear()
    if not run.boxes.watch:
        return
    pushed = {a.job.box for a in run.work.attempts if a.phase is Phase.PUSH}
    for k in sorted(run.boxes.watch):
        if not world.present[k] or k in pushed:
            run.boxes.watch.discard(k)
        elif world.box_position(k)[0] >= run.setup.layout.x3:
            run.boxes.watch.discard(k)
            _settle_box(run, k)
        elif world.box_speed(k) < 1e-4 and not world.in_contact(k):
            run.boxes.watch.discard(k)


def _settle_box(run: RunState, k: int) -> None:
    """Box k entered area 3 outside a push: the task is done (no one is rated)."""
    emit(run, ev.delivered(run.setup.box_names[k]))
    run.world.remove_box(k)
    set_box(run, k, BoxState.DELIVERED)
    run.boxes.delivered_at[k] = run.clock.t
    run.boxes.delivered_by[k] = run.boxes.last_team[k]
    discard_pending(run, k)
    for job in run.work.jobs:
        if job.box == k:
            if job.attempt is not None:
                attempt = job.attempt
                _record(run, attempt, "superseded")
                _release(run, attempt)
            drop_job(run, job)
