"""A robot's way out from in front of a box: around it, not through it.

:meth:`sim.physics.layout.Layout.route` steps back from where a robot stands and leaves
area 2 along a corridor.  That is right behind a box or between lanes, but a robot
that has slid past a box's corner during a failed push stands *in front of* it
(between the box and area 3), and its way back runs into the box: it presses the
box (a robot gives less than most boxes need), never arrives, and holds the box
against the next team that pushes it (every push of that box stalls).  A seeded
``greedy`` run of ``specs/learning_one_coalition.toml`` (seed 530000) did not complete
so.  :func:`route` goes around such a box first: sideways out of its band, back
past its rear face, then the layout's way from there.  Everywhere else the way is
the layout's.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from sim.physics.layout import Layout
    from sim.physics.world import World

__all__ = ["CLEARANCE", "box_in_front", "in_front_of", "route"]

Point = tuple[float, float]

#: m kept between a robot going around a box and the box.
CLEARANCE = 0.03


def route(
    layout: Layout, world: World, i: int, target: Point, *, lane: int | None
) -> list[Point]:
    """Waypoints for robot i to ``target`` (``lane``: as :meth:`Layout.route`), around
    the box whose front the robot stands at, if any."""
    start = world.robot_position(i)
    k = box_in_front(layout, world, i)
    if k is None:
        return layout.route(start, target, lane=lane)
    x, y = start
    bx, by = world.box_position(k)
    reach = layout.box_size / 2 + layout.robot_radius + CLEARANCE
    side = 1.0 if (y > by or (y == by and target[1] >= by)) else -1.0
    aside = (x, by + side * reach)
    behind = (bx - reach, by + side * reach)
    return [aside, behind, *layout.route(behind, target, lane=lane)]


def box_in_front(layout: Layout, world: World, i: int) -> int | None:
    """The box whose front robot i stands at, if any: the box that a way back through
    it would push (:func:`in_front_of`)."""
    for k, present in enumerate(world.present):
        if present and in_front_of(layout, world, i, k):
            return k
    return None


def in_front_of(layout: Layout, world: World, i: int, k: int) -> bool:
    """Robot i stands at the front of box k: between it and area 3, within its band,
    close by."""
    x, y = world.robot_position(i)
    bx, by = world.box_position(k)
    half = layout.box_size / 2
    reach = half + layout.robot_radius + CLEARANCE
    return bx < x < bx + half + 3 * layout.robot_radius and abs(y - by) < reach
