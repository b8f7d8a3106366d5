"""Driving (``docs/navigation.md``, "Right of way" and "Speed"): each physics step,
the robots that drive near another robot, or whose check is due, get a new command
from :func:`sim.navigation.traffic.steer`; the others keep theirs and are not looked
at until they could have reached their region.  A robot that enters its region
goes on (:func:`sim.navigation.phases.arrive`); one that makes no progress for the
timeout replans with its lane treated as blocked.
"""

from __future__ import annotations

import math

from sim.navigation.phases import arrive
from sim.navigation.replan import replan
from sim.navigation.result import Incident
from sim.navigation.state import RunState, Walker, lane_of
from sim.navigation.traffic import brake, steer

__all__ = ["drive", "PROGRESS"]

#: m closer to its goal a robot must get to count as making progress
PROGRESS = 0.05


def drive(st: RunState) -> None:
    """Command every robot that needs it for the next step."""
    t = st.clock.t
    near = st.world.near
    for w in st.robots:
        if w.mode == "drive" and (w.check_at <= t or w.index in near):
            _drive_one(st, w)
    for i, others in near.items():  # the closest approach of two robots
        x, y = st.world.position(i)
        for j in others:
            if j > i:
                u, v = st.world.position(j)
                st.min_gap = min(st.min_gap, math.hypot(u - x, v - y) - 2 * st.world.radius)


def _goal(st: RunState, w: Walker) -> tuple[float, float]:
    region = w.region if w.returning else w.target
    return st.setup.workspace.regions[region].position


def _taken(st: RunState, w: Walker, goal: tuple[float, float], dist: float) -> bool:
    """The way into ``w``'s region is taken by a robot standing in it, and ``w`` is
    as close as it can get: it counts as there."""
    world, setup = st.world, st.setup
    if dist > setup.reach + 2 * world.radius + setup.settings.safety:
        return False
    for j in world.near.get(w.index, ()):
        if st.robots[j].mode != "drive":
            x, y = world.position(j)
            if math.hypot(x - goal[0], y - goal[1]) < setup.reach + world.radius:
                return True
    return False


def _drive_one(st: RunState, w: Walker) -> None:
    world, setup, t = st.world, st.setup, st.clock.t
    here = world.position(w.index)
    w.distance += math.dist(here, w.last)
    w.last = here
    goal = _goal(st, w)
    dist = math.dist(here, goal)
    if dist < setup.reach or _taken(st, w, goal, dist):
        arrive(st, w)
        return
    robots = st.robots
    vx, vy, blocker = steer(
        w.index, here, goal, w.speed, world.radius, setup.settings.safety,
        world.near.get(w.index, ()), world.position,
        lambda j: robots[j].mode == "drive" and robots[j].waiting is None,
    )
    if blocker is not None and w.waiting is None:
        w.waiting, w.wait_since = blocker, t
    elif blocker is None and w.waiting is not None:
        w.incidents.append(Incident(w.wait_since, w.name, "yield",
                                    f"gave way to {setup.names[w.waiting]}", t - w.wait_since))
        w.waiting = None
    if dist < w.best - PROGRESS:
        w.best, w.progress_at = dist, t
    elif t - w.progress_at > setup.settings.wait_timeout:
        _stuck(st, w)
        return
    if w.index in world.near:
        parts = world.parts[w.index]
        vx, vy = brake(vx, vy, here, world.radius, setup.settings.dt,
                       parts.pivot.max_force / parts.body.mass, world.near[w.index],
                       world.position)
    world.command(w.index, vx, vy)
    if w.index in world.near:
        w.check_at = t
    else:
        w.check_at = t + max(0.0, (dist - setup.reach) / w.speed - 2 * setup.settings.dt)


def _stuck(st: RunState, w: Walker) -> None:
    """No progress for the timeout: plan again with this lane treated as blocked."""
    names = st.setup.workspace.names
    lane = lane_of(w.region, w.target)
    w.incidents.append(Incident(st.clock.t, w.name, "stuck", f"no progress toward "
                                f"{names[w.target]} for {st.setup.settings.wait_timeout:g} s"))
    w.progress_at = st.clock.t
    w.best = float("inf")
    if w.returning or w.target < 0:
        return
    if replan(st, w, {lane}, f"lane {names[w.region]}–{names[w.target]} congested") is None:
        w.returning = True
