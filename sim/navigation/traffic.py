"""The right-of-way rule (``docs/navigation.md``, "Right of way").

A driving robot heads straight for the centre of the region it is going to.  Another
robot *blocks its way* when it stands in the corridor ahead (in front, less than two
radii plus a small margin to the side) closer than the safety distance (two radii plus
``safety``).  Then:

* the blocker is driving and comes first in the fleet (lower index): the robot
  **waits** (holds still) until the way is clear;
* otherwise (the blocker holds still, or comes later in the fleet and so waits for
  this robot) the robot **goes round it**, steering along the blocker's side (the
  right-hand side when it is dead ahead).

Among driving robots a robot waits only for one earlier in the fleet, so the earliest
driving robot of any cluster never waits: waiting cannot go round in a circle.  A robot
that makes no progress for ``wait_timeout`` replans with its lane treated as blocked
(:mod:`sim.navigation.phases`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable

__all__ = ["steer", "brake", "MARGIN"]

Point = tuple[float, float]
#: m added to two radii for the width of the corridor ahead
MARGIN = 0.05
#: m of gap :func:`brake` keeps in hand for the drive's lag (a step to slow down)
SLACK = 0.01
#: m/s a robot may always close in on another: robots in contact still push one another
#: aside (at most ``CRAWL × dt`` into each other per step)
CRAWL = 0.5


def steer(
    i: int,
    here: Point,
    goal: Point,
    speed: float,
    radius: float,
    safety: float,
    others: Iterable[int],
    where: Callable[[int], Point],
    moving: Callable[[int], bool],
) -> tuple[float, float, int | None]:
    """Robot ``i``'s velocity toward ``goal`` and the robot it waits for (None if it
    drives); ``others`` are the robots near it, ``moving(j)``: j drives (not waiting)."""
    dx, dy = goal[0] - here[0], goal[1] - here[1]
    dist = math.hypot(dx, dy)
    if dist < 1e-9:
        return 0.0, 0.0, None
    ux, uy = dx / dist, dy / dist
    reach = 2 * radius + safety
    width = 2 * radius + MARGIN
    nearest: tuple[float, int, float, float] | None = None
    for j in others:
        px, py = where(j)
        rx, ry = px - here[0], py - here[1]
        along = rx * ux + ry * uy
        side = -rx * uy + ry * ux  # > 0: j is to the left of the way ahead
        gap = math.hypot(rx, ry)
        if along <= 0 or abs(side) >= width or gap >= reach or along > dist + radius:
            continue
        if moving(j) and j < i:
            return 0.0, 0.0, j
        if nearest is None or gap < nearest[0]:
            nearest = (gap, j, rx, ry)
    if nearest is None:
        v = min(speed, dist / 0.2)  # slow down over the last 0.2 s
        return ux * v, uy * v, None
    gap, _, rx, ry = nearest
    # the tangent along the blocker's side, passing it on the side away from it (on its
    # right when it is dead ahead): (rx, ry) turned by -90° or +90°
    side = -rx * uy + ry * ux
    tx, ty = (ry / gap, -rx / gap) if side > -1e-3 * radius else (-ry / gap, rx / gap)
    w = min(1.0, max(0.0, 2 * (reach - gap) / max(safety, 1e-9)))
    vx, vy = (1 - w) * ux + w * tx, (1 - w) * uy + w * ty
    norm = math.hypot(vx, vy) or 1.0
    return vx / norm * speed, vy / norm * speed, None


def brake(
    vx: float, vy: float, here: Point, radius: float, dt: float, accel: float,
    others: Iterable[int], where: Callable[[int], Point],
) -> tuple[float, float]:
    """``(vx, vy)`` without the part that closes in on a robot near it faster than it
    could stop (two steps at that speed, since pymunk moves a body by the velocity of
    the step before, then braking at ``accel``) within half the gap
    (the other robot may close the other half), but never below :data:`CRAWL`: the
    robot slides along its neighbours instead of driving into them.  pymunk finds a
    contact only once the discs overlap, so without this a robot at speed ran up to a
    step of travel into another (55 mm overlaps measured on 2026-12-23)."""
    for j in others:
        px, py = where(j)
        rx, ry = px - here[0], py - here[1]
        dist = math.hypot(rx, ry)
        if dist < 1e-9:
            continue
        ux, uy = rx / dist, ry / dist
        approach = vx * ux + vy * uy
        half = max(0.0, dist - 2 * radius - SLACK) / 2
        limit = max(CRAWL, accel * (math.sqrt(4 * dt * dt + 2 * half / accel) - 2 * dt))
        if approach > limit:
            vx, vy = vx - (approach - limit) * ux, vy - (approach - limit) * uy
    return vx, vy
