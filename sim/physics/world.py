"""The pymunk world of seed §4.1: robots that push boxes on a floor with friction.

Top-down, gravity 0, SI units (m, kg, N, s).  The bodies follow pymunk's
``examples/tank.py``:

- a **robot** is a dynamic disc driven through a kinematic *control body*: a
  ``PivotJoint`` and a ``GearJoint`` between the two with ``max_bias = 0`` (no
  position correction: they act on velocities only) make the robot follow the
  control body's velocity with at most its thrust (N) and a bounded torque.  The
  behaviours set the control velocity, capped at the robot's speed and changed by at
  most speed / ``accel_time`` per second.  The drive force falls linearly with the
  robot's speed, from the thrust at rest to 0 at ``no_load`` × its speed (a DC
  motor's torque line).
- a **box** is a dynamic square tied to ``space.static_body`` the same way for floor
  friction: the pivot's ``max_force`` is the box's needed thrust and the gear's the
  friction torque of a uniformly loaded square, need × 0.383 × side.

So a box moves only when the robots pushing it give more than its need: the paper's
moving condition (strictly greater, §4.1) comes out of the constraint solver.  Why
the drive curve: with a constant cap, a push of exactly the need is neutral (any
velocity a contact or the solver's residual leaves is kept for ever, and a 2 N robot
drags a 2 N box along); with the curve, any motion at equality lowers the drive below
the need and the box returns to rest.  With the behaviours' gentle docking and
leaning in (:mod:`sim.physics.behaviours`), equality holds a box within a millimetre.  The
tests check both sides of the threshold.

Robots collide with boxes and with each other (frictionless discs: robots that
meet slide past each other or stop, pressed by at most their thrust; see
:mod:`sim.physics.layout` for the routes and the places where robots wait, which keep them
out of each other's way).  The world keeps no global state; :meth:`World.step`
advances by the fixed dt.

Split by job: :mod:`sim.physics.bodies` builds the space and the bodies,
:mod:`sim.physics.body_state` reads the bodies' state once per step, :mod:`sim.physics.drive` drives
and parks the robots.  This module keeps the world: the boxes on the floor (put down,
taken away, dozing), the contacts, and the step.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import pymunk

from sim.physics.bodies import BoxParts, add_robot, new_box, new_space, report_touches
from sim.physics.drive import Drive
from sim.physics.layout import Layout
from sim.settings import SimSettings

__all__ = ["World"]

Point = tuple[float, float]

# The distance from a point to a shape: Chipmunk's point query, called on the shape's
# handle (what ``Shape.point_query`` calls, without the query's record); pymunk's
# own where its binding is not at hand.
try:
    from pymunk._chipmunk_cffi import ffi as _ffi
    from pymunk._chipmunk_cffi import lib as _lib

    def _point_distance(shape: pymunk.Shape, point: Point) -> float:
        return float(_lib.cpShapePointQuery(shape._shape, point, _ffi.NULL))

except (ImportError, AttributeError):  # pragma: no cover - another pymunk binding

    def _point_distance(shape: pymunk.Shape, point: Point) -> float:
        return float(shape.point_query(point).distance)


class World(Drive):
    """The physics of one run: robots (by fleet index) and boxes (by box index).

    Boxes are in the space only between :meth:`place_box` and :meth:`remove_box`.
    """

    def __init__(
        self,
        layout: Layout,
        thrusts: Sequence[float],
        speeds: Sequence[float],
        needs: Sequence[float],
        settings: SimSettings,
    ) -> None:
        self.layout = layout
        self.dt = settings.dt
        space = new_space(settings)
        robots = [
            add_robot(space, home, float(thrusts[i]), settings)
            for i, home in enumerate(layout.homes)
        ]
        self.needs = [float(x) for x in needs]
        self._box_parts: list[BoxParts] = [new_box(space, need, settings) for need in self.needs]
        super().__init__(
            space, robots, [parts.body for parts in self._box_parts], thrusts, speeds, settings
        )
        self.radius = settings.robot_radius
        self.box_size = settings.box_size
        self.box_shapes: list[pymunk.Poly] = [parts.shape for parts in self._box_parts]
        self.present = [False] * len(needs)
        #: present boxes taken out of the solver while nothing touches them (doze)
        self.dozing = [False] * len(needs)
        #: the boxes in the world
        self._on_floor: set[int] = set()
        #: Boxes a robot has started touching since the executor last looked.
        self.touched: set[int] = set()
        #: Robots that have started touching a box or a robot since the executor looked.
        self.bumped: set[int] = set()
        report_touches(space, self.robots, self.box_shapes, self.touched, self.bumped)
        self.refresh()

    # -- boxes

    def place_box(self, k: int, position: Point) -> None:
        """Put box k down at rest at ``position``."""
        body, shape, pivot, gear = self._box_parts[k]
        body.position = position
        body.velocity = (0.0, 0.0)
        body.angular_velocity = 0.0
        body.angle = 0.0
        self.space.add(body, shape, pivot, gear)
        self.present[k] = True
        self._on_floor.add(k)
        self._box_enters(k)
        self.refresh()

    def remove_box(self, k: int) -> None:
        """Take box k out of the world (delivered: taken away from area 3)."""
        if self.present[k]:
            if not self.dozing[k]:
                self.space.remove(*self._box_parts[k])
            self.present[k] = False
            self.dozing[k] = False
            self._on_floor.discard(k)
            self._box_leaves(k)
            self.refresh()

    def doze(self, k: int) -> None:
        """Take box k, at rest and untouched, out of the solver: it stays in the world
        where it is (its pose is still read) until :meth:`wake`.  No robot's route
        crosses a box it is not working on, so nothing can hit a dozing box."""
        if self.present[k] and not self.dozing[k]:
            self._box_rests(k)
            self.space.remove(*self._box_parts[k])
            self.dozing[k] = True
            self.refresh()

    def wake(self, k: int) -> None:
        """Put a dozing box k back into the solver, at rest where it was."""
        if self.dozing[k]:
            body = self._box_parts[k].body
            body.velocity = (0.0, 0.0)
            body.angular_velocity = 0.0
            self.space.add(*self._box_parts[k])
            self.dozing[k] = False
            self._box_enters(k)
            self.refresh()

    def asleep(self, k: int) -> bool:
        """Box k (present) is out of the solver: dozing, or asleep in pymunk (it cannot
        move until something touches it).  Asked of pymunk once per order of the
        bodies: a body that falls asleep or wakes changes it (:meth:`refresh`)."""
        if self.dozing[k]:
            return True
        known = self._sleeping.get(k)
        if known is None:
            known = self._sleeping[k] = self._box_parts[k].body.is_sleeping
        return known

    def spot_clear(self, position: Point) -> bool:
        """No robot or box overlaps a box put down at ``position``."""
        half = self.box_size / 2 + self.radius
        x, y = position
        for i in range(len(self.robots)):
            px, py = self.robot_position(i)
            if abs(px - x) < half and abs(py - y) < half:
                return False
        for k in self._on_floor:
            px, py = self.box_position(k)
            if abs(px - x) < 2 * half and abs(py - y) < 2 * half:
                return False
        return True

    def extent(self, k: int, ux: float, uy: float) -> float:
        """Half the box's extent along the unit direction (ux, uy)."""
        a = self.box_angle(k)
        c, s = math.cos(a), math.sin(a)
        return self.box_size / 2 * (abs(ux * c + uy * s) + abs(uy * c - ux * s))

    # -- contacts

    def touching(self, i: int, k: int) -> bool:
        """Robot i and box k are in contact (the solver holds a contact between them)."""
        shape = self.box_shapes[k]
        found: list[bool] = []
        self.robots[i].each_arbiter(lambda arbiter: found.append(shape in arbiter.shapes))
        return any(found)

    def in_contact(self, k: int) -> bool:
        """Box k touches something."""
        found: list[int] = []
        self.boxes[k].each_arbiter(lambda arbiter: found.append(1))
        return bool(found)

    def free(self, i: int) -> bool:
        """Robot i touches nothing (the solver holds no contact of it)."""
        found: list[int] = []
        self.robots[i].each_arbiter(lambda arbiter: found.append(1))
        return not found

    def gap(self, i: int, k: int) -> float:
        """Distance between robot i's rim and box k (negative when pressed into it)."""
        return _point_distance(self.box_shapes[k], self.robot_position(i)) - self.radius

    # -- robots

    def teleport(self, i: int, position: Point) -> None:
        """Put robot i at ``position`` (at rest); for setting up tests and scenes."""
        self.robots[i].position = position
        self.robots[i].velocity = (0.0, 0.0)
        self.refresh()

    # -- time

    def step(self) -> None:
        """Advance by the fixed dt, then read every body's state once."""
        self.space.step(self.dt)
        self.refresh()

    def snapshot(self) -> tuple[tuple[Point, ...], tuple[tuple[float, float, float] | None, ...]]:
        """Robot positions and (x, y, angle) of the boxes in the world (None: absent)."""
        robots = tuple(self.robot_position(i) for i in range(len(self.robots)))
        boxes = tuple(
            (*self.box_position(k), self.box_angle(k)) if self.present[k] else None
            for k in range(len(self.boxes))
        )
        return robots, boxes
