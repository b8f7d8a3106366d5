"""Building the pymunk world of :mod:`sim.physics.world`: its space, the robots' and boxes'
bodies and joints, and the collision handlers that report touches.

A robot is a dynamic disc that follows a kinematic control body through a pivot and a
gear joint (``max_bias`` 0: on velocities only), capped at its thrust; a second pair of
joints to the floor (``space.static_body``), built here and used by
:meth:`sim.physics.drive.Drive.park`, holds it when it is parked.  A box is a dynamic square
tied to the floor the same way, for friction: the pivot's cap is its need, the gear's
need × :data:`FRICTION_ARM` × side.  Robots go into the space at once; boxes only when
they are put down (:meth:`sim.physics.world.World.place_box`).
"""

from __future__ import annotations

from typing import NamedTuple

import pymunk

from sim.settings import SimSettings

__all__ = [
    "ROBOT_CATEGORY",
    "BOX_CATEGORY",
    "FRICTION_ARM",
    "SLEEP_TIME",
    "IDLE_SPEED",
    "RobotParts",
    "BoxParts",
    "new_space",
    "add_robot",
    "new_box",
    "report_touches",
]

ROBOT_CATEGORY = 0b01
BOX_CATEGORY = 0b10
ROBOT_TYPE, BOX_TYPE = 1, 2
#: Mean distance from the centre of a unit square to its points: a square of side s
#: pressed uniformly on the floor with friction force F resists turning with F·0.383·s.
FRICTION_ARM = 0.3826
#: s a body joined only to the floor (a parked robot, a box) must be idle before
#: pymunk puts it to sleep (out of the solver until something touches it).
SLEEP_TIME = 0.25
#: m/s under which such a body counts as idle (parked robots and resting boxes are
#: at 0 exactly: their joints take the last of their velocity in one step).
IDLE_SPEED = 1e-6

Point = tuple[float, float]

_ROBOT_FILTER = pymunk.ShapeFilter(categories=ROBOT_CATEGORY, mask=ROBOT_CATEGORY | BOX_CATEGORY)
_BOX_FILTER = pymunk.ShapeFilter(categories=BOX_CATEGORY, mask=ROBOT_CATEGORY | BOX_CATEGORY)


class RobotParts(NamedTuple):
    """A robot's body, its drive (control body, pivot, gear) and its hold (the pivot
    and gear to the floor that replace the drive while it is parked)."""

    body: pymunk.Body
    control: pymunk.Body
    pivot: pymunk.PivotJoint
    gear: pymunk.GearJoint
    hold: pymunk.PivotJoint
    hold_turn: pymunk.GearJoint


class BoxParts(NamedTuple):
    """A box's body, its square and its floor friction (pivot and gear): what goes
    into the space and out of it together."""

    body: pymunk.Body
    shape: pymunk.Poly
    floor: pymunk.PivotJoint
    turn: pymunk.GearJoint


def new_space(settings: SimSettings) -> pymunk.Space:
    """An empty space: no gravity, the solver pinned, bodies at rest allowed to sleep."""
    space = pymunk.Space()
    space.gravity = (0.0, 0.0)
    space.iterations = settings.iterations
    space.collision_slop = settings.robot_radius / 100
    if hasattr(pymunk, "SolverMode"):  # pymunk >= 7.4: pin the solver for determinism
        space.solver_mode = pymunk.SolverMode.BASELINE
    # sleeping: a body held still by joints to the floor only (a parked robot, a
    # box at rest) leaves the solver and is woken, within the step, by a touch
    space.sleep_time_threshold = SLEEP_TIME
    space.idle_speed_threshold = IDLE_SPEED
    return space


def add_robot(space: pymunk.Space, home: Point, thrust: float, settings: SimSettings) -> RobotParts:
    """A robot at ``home`` driven with at most ``thrust``, added to ``space`` with its
    drive (its hold is built, not added)."""
    r = settings.robot_radius
    body = pymunk.Body()
    body.position = home
    shape = pymunk.Circle(body, r)
    shape.mass = settings.robot_mass
    shape.friction = 0.0
    shape.filter = _ROBOT_FILTER
    shape.collision_type = ROBOT_TYPE
    control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
    control.position = home
    pivot = pymunk.PivotJoint(control, body, (0.0, 0.0), (0.0, 0.0))
    pivot.max_bias = 0.0
    pivot.max_force = thrust
    gear = pymunk.GearJoint(control, body, 0.0, 1.0)
    gear.max_bias = 0.0
    gear.max_force = thrust * r
    space.add(body, shape, control, pivot, gear)
    hold = pymunk.PivotJoint(space.static_body, body, (0.0, 0.0), (0.0, 0.0))
    hold.max_bias = 0.0
    hold_turn = pymunk.GearJoint(space.static_body, body, 0.0, 1.0)
    hold_turn.max_bias = 0.0
    hold_turn.max_force = gear.max_force
    return RobotParts(body, control, pivot, gear, hold, hold_turn)


def new_box(space: pymunk.Space, need: float, settings: SimSettings) -> BoxParts:
    """A box that moves only when pushed with more than ``need`` (not yet in ``space``)."""
    s = settings.box_size
    box = pymunk.Body()
    square = pymunk.Poly.create_box(box, (s, s))
    square.mass = settings.box_mass
    square.friction = 0.0
    square.filter = _BOX_FILTER
    square.collision_type = BOX_TYPE
    floor = pymunk.PivotJoint(space.static_body, box, (0.0, 0.0), (0.0, 0.0))
    floor.max_bias = 0.0
    floor.max_force = need
    turn = pymunk.GearJoint(space.static_body, box, 0.0, 1.0)
    turn.max_bias = 0.0
    turn.max_force = need * FRICTION_ARM * s
    return BoxParts(box, square, floor, turn)


def report_touches(
    space: pymunk.Space,
    robots: list[pymunk.Body],
    box_shapes: list[pymunk.Poly],
    touched: set[int],
    bumped: set[int],
) -> None:
    """When a robot starts touching a box, add the box to ``touched`` and the robot to
    ``bumped``; when two robots start touching, add both to ``bumped``."""
    box_of: dict[pymunk.Shape, int] = {shape: k for k, shape in enumerate(box_shapes)}
    robot_of: dict[pymunk.Shape, int] = {
        shape: i for i, body in enumerate(robots) for shape in body.shapes
    }

    def begin(arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        for shape in arbiter.shapes:
            k = box_of.get(shape)
            if k is not None:
                touched.add(k)
            else:
                bumped.add(robot_of[shape])

    def meet(arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        for shape in arbiter.shapes:
            bumped.add(robot_of[shape])

    space.on_collision(ROBOT_TYPE, BOX_TYPE, begin=begin)
    space.on_collision(ROBOT_TYPE, ROBOT_TYPE, begin=meet)
