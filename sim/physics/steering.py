"""A travelling or pushing robot's step, written out: the behaviour's velocity
(:meth:`sim.physics.behaviours.Travel.velocity`, :meth:`~sim.physics.behaviours.Push.velocity`)
followed by :meth:`sim.physics.drive.Drive.drive`, the same arithmetic in the same
order, without the calls and the tuples between them.

Every pushing robot is driven at every step (a push cannot coast: its force follows
the robot's actual speed, read each step), and so is every travelling robot that is
not coasting: these are the step loop's hottest paths (docs/simulation.md, "Speed");
``tests/test_sim_speed.py`` checks them against the plain way, write for write.
"""

from __future__ import annotations

from math import copysign, hypot, sqrt
from typing import TYPE_CHECKING

from sim.physics.behaviours import (
    ARRIVE,
    ARRIVE_GAIN,
    LATERAL_GAIN,
    MAX_TURN,
    PASS,
    face_on,
)

if TYPE_CHECKING:
    from sim.physics.behaviours import Push, Travel
    from sim.physics.world import World

__all__ = ["drive_push", "drive_travel"]


def drive_push(world: World, i: int, push: Push) -> None:
    """Robot i asks ``push`` for its velocity and is driven with it:
    ``world.drive(i, *push.velocity(world, i), push.effort)``, written out."""
    if world.parked[i]:  # (the plain way's rare case)
        world.drive(i, *push.velocity(world, i), push.effort)
        return
    state = world._state
    at = world._robot_at[i]
    speed = world.speed[i]
    if push.dead:
        vx = vy = 0.0
        effort = push.effort
    else:
        effort = push.effort + push.lean
        effort = push.effort = effort if effort < 1.0 else 1.0
        box = push.box
        if world.present[box]:
            bat = world._box_at[box]
            if bat < 0:
                angle, bx, by = world._still[box]
            else:
                angle = state[bat]
                bx = state[bat + 1]
                by = state[bat + 2]
        else:
            angle = 0.0
            bx, by = push.layout.spots[box]
        gx, gy = push._goal
        dx = gx - bx
        dy = gy - by
        if dx > 0.0 and abs(dy) > MAX_TURN * dx:
            dy = copysign(MAX_TURN * dx, dy)
        d = hypot(dx, dy) or 1.0
        ux, uy = face_on(dx / d, dy / d, angle)
        side = (state[at + 1] - bx) * -uy + (state[at + 2] - by) * ux
        pace = push.speed
        half = pace / 2
        v = LATERAL_GAIN * (push.offset - side)
        v = v if v < half else half
        v = v if v > -half else -half
        vx = ux * pace + -uy * v
        vy = uy * pace + ux * v
        norm = hypot(vx, vy)
        if norm > speed:
            vx, vy = vx * speed / norm, vy * speed / norm
    world.write_drive(i, vx, vy, effort)


def drive_travel(world: World, i: int, travel: Travel) -> bool:
    """Robot i asks ``travel`` for its velocity and is driven with it:
    ``world.drive(i, *travel.velocity(world, i))``, written out; True if nothing was
    written (as :meth:`~sim.physics.drive.Drive.drive`)."""
    if world.parked[i]:  # (the plain way's rare case)
        return world.drive(i, *travel.velocity(world, i), travel.effort)
    state = world._state
    at = world._robot_at[i]
    x = state[at + 1]
    y = state[at + 2]
    points = travel.points
    last = len(points) - 1
    k = travel.k
    dx = dy = d = 0.0
    while True:
        tx, ty = points[k]
        dx, dy = tx - x, ty - y
        d = hypot(dx, dy)
        if k < last and d < PASS:
            k += 1
            continue
        break
    travel.k = k
    if k == last and d < ARRIVE:
        travel.arrived = True
    if d < 1e-9:
        travel.ahead = 0.0
        vx = vy = 0.0
    else:
        pace = travel.speed
        v = min(
            pace,
            sqrt(2.0 * travel.brake * d),
            ARRIVE_GAIN * d + (0.0 if k == last else PASS * ARRIVE_GAIN),
        )
        near = travel._onto if k == last else travel._through
        travel.ahead = d - near if v == pace else 0.0
        vx, vy = dx / d * v, dy / d * v
        speed = world.speed[i]
        norm = hypot(vx, vy)
        if norm > speed:
            vx, vy = vx * speed / norm, vy * speed / norm
    return world.write_drive(i, vx, vy, travel.effort)
