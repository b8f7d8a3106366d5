"""The phases of an attempt, one function each (docs/simulation.md, "Attempts").

:func:`advance` is one step of the state machine, run once per physics step for
every attempt (:mod:`sim.executor.stepping`): first the delivery deadline
(:func:`overdue`), then the function of the attempt's phase
(:class:`sim.executor.jobs.Phase`):

- :func:`travel` (``TRAVEL``): each member goes to its place behind the box (or,
  while the box waits for its lane, to the lane's entrance).  Once the box is there
  and every member has arrived: event ``<team> to <box>``, ``DOCK``.  Not picked up
  by ``pickup_by`` (the periodical constraint, §3.2): ``withdrawn``.
- :func:`dock` (``DOCK``): every member closes in until it touches the box:
  ``<team> on <box>``, ``PUSH``.  Not docked within :data:`DOCK_LIMIT`: ``stalled``.
- :func:`push` (``PUSH``): the box's centre crosses x3: ``delivered``.  No
  ``progress`` for ``stall_time`` at full force: ``stalled`` (no one's fault), or
  ``broke down`` if a member broke down on the way.  Past the delivery deadline:
  ``overdue``.

Taking a job up and ending an attempt are :mod:`sim.executor.attempts`'.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from sim.executor import events as ev
from sim.executor.attempts import end, head_for, withdraw
from sim.executor.jobs import Attempt, BoxState, Phase, RobotState
from sim.executor.trace import emit, rate_members, team_label
from sim.executor.work import set_box
from sim.physics.behaviours import Dock, Push, Stand, Travel, place
from sim.physics.routes import in_front_of

if TYPE_CHECKING:
    from sim.executor.run import RunState

__all__ = ["DOCK_LIMIT", "HOLD_MARGIN", "advance", "overdue", "travel", "dock", "push"]

_TRAVEL, _PUSH = Phase.TRAVEL, Phase.PUSH

#: s a team may spend docking before the attempt counts as stalled.
DOCK_LIMIT = 20.0
#: m, besides the way a push needs to stop, by which a held push stops short of x3.
HOLD_MARGIN = 0.05


def advance(run: RunState, attempt: Attempt) -> None:
    """One step of the state machine: the delivery deadline, then the phase's step."""
    if (attempt.deadline is not None or attempt.job.deadline is not None) and overdue(
        run, attempt
    ):
        return  # (without a deadline, overdue() has nothing to look at)
    phase = attempt.phase
    if phase is _PUSH:
        push(run, attempt)
    elif phase is _TRAVEL:
        travel(run, attempt)
    else:
        dock(run, attempt)


def overdue(run: RunState, attempt: Attempt) -> bool:
    """Past its delivery deadline (and not held by the automata), the attempt ends
    ``overdue`` and its members are rated as failing: True."""
    job = attempt.job
    if attempt.deadline is None and job.deadline is not None:
        attempt.deadline = job.deadline
    if attempt.deadline is not None and run.clock.t > attempt.deadline + 1e-9 and not attempt.held:
        end(run, attempt, "overdue")
        rate_members(run, attempt, {i: False for i in job.team})
        return True
    return False


def travel(run: RunState, attempt: Attempt) -> None:
    """``TRAVEL``: withdrawn past ``pickup_by``; once the box is there and every member
    has arrived at its place (the places follow the box), ``<team> to <box>`` and
    ``DOCK``."""
    t = run.clock.t
    world = run.world
    job = attempt.job
    k = job.box
    if attempt.pickup_by is not None and t > attempt.pickup_by + 1e-9:
        withdraw(run, job, "withdrawn")
        return
    if not world.present[k]:
        return
    if not attempt.box_seen:  # the box has been put down: go to it
        attempt.box_seen = True
        for i in attempt.joined:
            head_for(run, run.robots[i], job)
    if len(attempt.joined) < len(job.team):
        return
    arrived = True
    here = world.box_position(k)
    moved = here != attempt.placed_at
    for i in job.team:
        robot = run.robots[i]
        behaviour = robot.behaviour
        if not isinstance(behaviour, Travel):
            return
        if moved and in_front_of(run.setup.layout, world, i, k):
            # it has come at its own box from the front and pushes it away from its
            # place: around the box instead (docs/simulation.md, "Attempts")
            run.motion.wake(i)
            head_for(run, robot, job)
            arrived = False
            continue
        if behaviour.k == len(behaviour.points) - 1 and (moved or not behaviour.final):
            behaviour.final = True
            run.motion.wake(i)
            if behaviour.retarget(place(world, run.setup.layout, k, attempt.offsets[i])):
                run.motion.start(i)
        arrived = arrived and behaviour.arrived
    attempt.placed_at = here
    if not arrived:
        _idle(run, attempt)
        return
    event = ev.reached(team_label(run, job), run.setup.box_names[k])
    if not _ready(run, attempt, event):
        return  # at the places, waiting for the automata to allow the event
    emit(run, event)
    attempt.phase = Phase.DOCK
    attempt.reached = t
    speed = min(run.robots[i].speed for i in job.team)
    for i in job.team:
        run.motion.follow(run.robots[i], Dock(run.setup.layout, k, attempt.offsets[i], speed))


def dock(run: RunState, attempt: Attempt) -> None:
    """``DOCK``: once every member touches the box, ``<team> on <box>`` and ``PUSH``;
    not docked within :data:`DOCK_LIMIT`, ``stalled``."""
    job = attempt.job
    if all(_touching(run.robots[i]) for i in job.team):
        if _ready(run, attempt, ev.pushing(team_label(run, job), run.setup.box_names[job.box])):
            _start_push(run, attempt)
    elif attempt.reached is not None and run.clock.t - attempt.reached > DOCK_LIMIT:
        end(run, attempt, "stalled")


def push(run: RunState, attempt: Attempt) -> None:
    """``PUSH``: the box's centre past x3, ``delivered``; held short of x3 while the
    automata do not allow the delivery; members break down on the way as drawn; no
    ``progress`` for ``stall_time``, ``stalled`` or ``broke down``."""
    t = run.clock.t
    job = attempt.job
    x, y = run.world.box_position(job.box)
    if x >= run.setup.layout.x3:
        _deliver(run, attempt)
        return
    if run.gate is not None and _hold_short(run, attempt, x):
        return
    if attempt.breaks:
        progress = math.hypot(x - attempt.on_x, y - attempt.on_y)
        for i, at in attempt.breaks.items():
            behaviour = run.robots[i].behaviour
            if i not in attempt.broken and progress >= at and isinstance(behaviour, Push):
                attempt.broken.append(i)
                behaviour.dead = True
    if math.hypot(x - attempt.ref_x, y - attempt.ref_y) >= run.setup.settings.progress:
        attempt.ref_x, attempt.ref_y, attempt.ref_t = x, y, t
        attempt.decided = True
    elif t - attempt.ref_t >= run.setup.settings.stall_time:
        broken = bool(attempt.broken)
        end(run, attempt, "broke down" if broken else "stalled")
        if broken:
            rate_members(run, attempt, {i: i not in attempt.broken for i in job.team})


def _start_push(run: RunState, attempt: Attempt) -> None:
    job = attempt.job
    k = job.box
    emit(run, ev.pushing(team_label(run, job), run.setup.box_names[k]))
    run.boxes.last_team[k] = tuple(run.setup.names[i] for i in job.team)
    attempt.phase = Phase.PUSH
    attempt.pushing = run.clock.t
    x, y = run.world.box_position(k)
    attempt.on_x, attempt.on_y = x, y
    # the stall clock starts once the push has leaned in to its full force
    attempt.ref_x, attempt.ref_y = x, y
    attempt.ref_t = run.clock.t + run.setup.settings.accel_time
    if job.deadline is not None:
        attempt.deadline = job.deadline
    elif run.setup.window is not None:
        attempt.deadline = run.clock.t + run.setup.window  # Table 2: r_e = r_b + 30 s
    if run.setup.settings.failures:
        remaining = max(0.0, run.setup.layout.x3 - x)
        for i in job.team:
            robot = run.robots[i]
            fails, where = robot.rng.random(), robot.rng.random()
            if fails >= robot.reliability:
                attempt.breaks[i] = where * remaining
    _drive(run, attempt, min(run.robots[i].speed for i in job.team))


def _drive(run: RunState, attempt: Attempt, speed: float) -> None:
    job = attempt.job
    lean = run.clock.dt / run.setup.settings.accel_time
    for i in job.team:
        push = Push(run.setup.layout, job.box, attempt.offsets[i], speed, lean)
        push.dead = i in attempt.broken
        run.motion.follow(run.robots[i], push)


def _ready(run: RunState, attempt: Attempt, event: str) -> bool:
    """May ``event`` happen now (:meth:`sim.executor.gating.Gate.ready`)?  If not, the attempt
    is held: it waits where it is, and the dock limit does not run."""
    gate = run.gate
    ready = gate is None or gate.ready(event)
    attempt.held = not ready
    if not ready:
        assert gate is not None
        gate.waiting = True
    return ready


def _hold_short(run: RunState, attempt: Attempt, x: float) -> bool:
    """A push whose delivery the automata do not allow yet stops short of x3 (the
    members stand; a box pushed at speed v comes to rest within v × accel_time) and
    goes on once they allow it.  True while it holds (no stall test then)."""
    job = attempt.job
    gate = run.gate
    assert gate is not None
    event = ev.delivered(run.setup.box_names[job.box])
    if not gate.owns(event):
        return False
    speed = min(run.robots[i].speed for i in job.team)
    if (
        not attempt.held
        and x < run.setup.layout.x3 - speed * run.setup.settings.accel_time - HOLD_MARGIN
    ):
        return False
    if gate.ready(event):
        if attempt.held:  # lean in again, the stall clock from full force
            attempt.held = False
            if attempt.deadline is not None:  # the wait is not the team's: it does not count
                attempt.deadline += run.clock.t - attempt.held_at
            attempt.ref_x, attempt.ref_y = run.world.box_position(job.box)
            attempt.ref_t = run.clock.t + run.setup.settings.accel_time
            _drive(run, attempt, speed)
        return False
    if not attempt.held:
        attempt.held = True
        attempt.held_at = run.clock.t
        for i in job.team:
            run.motion.follow(run.robots[i], Stand())
    gate.waiting = True
    return True


def _idle(run: RunState, attempt: Attempt) -> None:
    """Set ``attempt.idle_until``: while its box sleeps (it cannot move) and each
    member coasts (it cannot arrive: :meth:`Travel.cruise_steps`) or holds its place,
    parked, and no deadline can pass, the travelling attempt's look changes nothing.
    A touch of a member ends this early (the executor's step loop)."""
    until = None  # the first step at which a member is asked for a velocity again
    for i in attempt.job.team:
        robot = run.robots[i]
        behaviour = robot.behaviour
        if not isinstance(behaviour, Travel):
            return
        if i in run.motion.coasting:
            if behaviour.k == len(behaviour.points) - 1 and not behaviour.final:
                return
            until = behaviour.until if until is None else min(until, behaviour.until)
        elif not (behaviour.arrived and not run.motion.moving(i)):
            return
    if until is None:
        return
    for t_e in (attempt.deadline, attempt.pickup_by):
        if t_e is not None:
            until = min(until, int(t_e / run.clock.dt) - 1)
    attempt.idle_until = until


def _touching(robot: RobotState) -> bool:
    behaviour = robot.behaviour
    return isinstance(behaviour, Dock) and behaviour.touching


def _deliver(run: RunState, attempt: Attempt) -> None:
    job = attempt.job
    k = job.box
    emit(run, ev.delivered(run.setup.box_names[k]))
    run.world.remove_box(k)
    set_box(run, k, BoxState.DELIVERED)
    run.boxes.delivered_at[k] = run.clock.t
    run.boxes.delivered_by[k] = tuple(run.setup.names[i] for i in job.team)
    end(run, attempt, "delivered")
    rate_members(run, attempt, {i: i not in attempt.broken for i in job.team})
