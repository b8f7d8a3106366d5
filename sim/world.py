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
leaning in (:mod:`sim.behaviours`), equality holds a box within a millimetre.  The
tests check both sides of the threshold.

Robots collide with boxes and with each other (frictionless discs: robots that
meet slide past each other or stop, pressed by at most their thrust; see
:mod:`sim.layout` for the routes and the places where robots wait, which keep them
out of each other's way).  The world keeps no global state; :meth:`World.step`
advances by the fixed dt.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import pymunk

from sim.layout import Layout
from sim.settings import SimSettings

__all__ = [
    "World",
    "ROBOT_CATEGORY",
    "BOX_CATEGORY",
    "FRICTION_ARM",
    "SLEEP_TIME",
    "IDLE_SPEED",
    "NO_OP",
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
#: m/s (and fraction of the thrust): :meth:`World.drive` does not write a command (a
#: drive force) this close to the one in effect.
NO_OP = 1e-9

Point = tuple[float, float]

# The setters of the two properties written every step, taken from pymunk's classes
# (a plain call, without pymunk's attribute hook: the drive's hot path).
_SET_VELOCITY: Callable[[pymunk.Body, Point], None] = vars(pymunk.Body)["velocity"].fset
_SET_MAX_FORCE: Callable[[pymunk.Constraint, float], None] = vars(pymunk.Constraint)[
    "max_force"
].fset


class World:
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
        self.space = space
        r = settings.robot_radius
        self.radius = r
        self.thrust = [float(t) for t in thrusts]
        self.speed = [float(v) for v in speeds]
        self.no_load = [settings.no_load * v for v in self.speed]
        self.dv = [v / settings.accel_time * settings.dt for v in self.speed]
        self.command: list[list[float]] = [[0.0, 0.0] for _ in thrusts]
        self.robots: list[pymunk.Body] = []
        self.controls: list[pymunk.Body] = []
        self.drives: list[pymunk.PivotJoint] = []
        self._drive_parts: list[tuple[pymunk.Body, pymunk.Constraint, pymunk.Constraint]] = []
        #: the joints that hold a parked robot: to the floor, as its control at rest did
        self._holds: list[tuple[pymunk.PivotJoint, pymunk.GearJoint]] = []
        #: robots parked (see :meth:`park`)
        self.parked = [False] * len(thrusts)
        robot_filter = pymunk.ShapeFilter(
            categories=ROBOT_CATEGORY, mask=ROBOT_CATEGORY | BOX_CATEGORY
        )
        for i, home in enumerate(layout.homes):
            body = pymunk.Body()
            body.position = home
            shape = pymunk.Circle(body, r)
            shape.mass = settings.robot_mass
            shape.friction = 0.0
            shape.filter = robot_filter
            shape.collision_type = ROBOT_TYPE
            control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
            control.position = home
            pivot = pymunk.PivotJoint(control, body, (0.0, 0.0), (0.0, 0.0))
            pivot.max_bias = 0.0
            pivot.max_force = self.thrust[i]
            gear = pymunk.GearJoint(control, body, 0.0, 1.0)
            gear.max_bias = 0.0
            gear.max_force = self.thrust[i] * r
            space.add(body, shape, control, pivot, gear)
            self.robots.append(body)
            self.controls.append(control)
            self.drives.append(pivot)
            self._drive_parts.append((control, pivot, gear))
            hold = pymunk.PivotJoint(space.static_body, body, (0.0, 0.0), (0.0, 0.0))
            hold.max_bias = 0.0
            hold_turn = pymunk.GearJoint(space.static_body, body, 0.0, 1.0)
            hold_turn.max_bias = 0.0
            hold_turn.max_force = gear.max_force
            self._holds.append((hold, hold_turn))
        s = settings.box_size
        self.box_size = s
        self.needs = [float(x) for x in needs]
        self.boxes: list[pymunk.Body] = []
        self.box_shapes: list[pymunk.Poly] = []
        self._box_parts: list[tuple[pymunk.Body, pymunk.Poly, pymunk.Constraint, pymunk.Constraint]]
        self._box_parts = []
        self.present = [False] * len(needs)
        #: present boxes taken out of the solver while nothing touches them (doze)
        self.dozing = [False] * len(needs)
        box_filter = pymunk.ShapeFilter(categories=BOX_CATEGORY, mask=ROBOT_CATEGORY | BOX_CATEGORY)
        for need in self.needs:
            box = pymunk.Body()
            square = pymunk.Poly.create_box(box, (s, s))
            square.mass = settings.box_mass
            square.friction = 0.0
            square.filter = box_filter
            square.collision_type = BOX_TYPE
            floor = pymunk.PivotJoint(space.static_body, box, (0.0, 0.0), (0.0, 0.0))
            floor.max_bias = 0.0
            floor.max_force = need
            turn = pymunk.GearJoint(space.static_body, box, 0.0, 1.0)
            turn.max_bias = 0.0
            turn.max_force = need * FRICTION_ARM * s
            self.boxes.append(box)
            self.box_shapes.append(square)
            self._box_parts.append((box, square, floor, turn))
        #: Boxes a robot has started touching since the executor last looked.
        self.touched: set[int] = set()
        #: Robots that have started touching a box or a robot since the executor looked.
        self.bumped: set[int] = set()
        box_of: dict[pymunk.Shape, int] = {shape: k for k, shape in enumerate(self.box_shapes)}
        robot_of: dict[pymunk.Shape, int] = {
            shape: i for i, body in enumerate(self.robots) for shape in body.shapes
        }

        def begin(arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
            for shape in arbiter.shapes:
                k = box_of.get(shape)
                if k is not None:
                    self.touched.add(k)
                else:
                    self.bumped.add(robot_of[shape])

        def meet(arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
            for shape in arbiter.shapes:
                self.bumped.add(robot_of[shape])

        space.on_collision(ROBOT_TYPE, BOX_TYPE, begin=begin)
        space.on_collision(ROBOT_TYPE, ROBOT_TYPE, begin=meet)
        self.force = list(self.thrust)
        #: every body's (angle, x, y, vx, vy), read once per step (see :meth:`refresh`)
        self._state: Sequence[float] = []
        self._ids = b""
        #: (angle, x, y) of the dozing boxes
        self._still: dict[int, tuple[float, float, float]] = {}
        #: the boxes in the world, and those of them in the solver (not dozing)
        self._on_floor: set[int] = set()
        self._awake: set[int] = set()
        self._robot_ids = [b.id for b in self.robots]
        #: pymunk's is_sleeping of boxes, as asked since the bodies' order last changed
        self._sleeping: dict[int, bool] = {}
        self._box_ids = [b.id for b in self.boxes]
        self._robot_at: list[int] = []
        self._box_at: list[int] = [-1] * len(self.boxes)
        self._reindex = True
        self._batch: tuple[Any, Any, Any] | None = None
        try:
            import pymunk.batch as batch

            fields = (
                batch.BodyFields.BODY_ID
                | batch.BodyFields.ANGLE
                | batch.BodyFields.POSITION
                | batch.BodyFields.VELOCITY
            )
            self._batch = (batch, fields, batch.Buffer())
        except ImportError:  # pragma: no cover - pymunk < 6.6 has no batch API
            pass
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
        self._awake.add(k)
        self._reindex = True
        self.refresh()

    def remove_box(self, k: int) -> None:
        """Take box k out of the world (delivered: taken away from area 3)."""
        if self.present[k]:
            if not self.dozing[k]:
                self.space.remove(*self._box_parts[k])
            self.present[k] = False
            self.dozing[k] = False
            self._on_floor.discard(k)
            self._awake.discard(k)
            self._still.pop(k, None)
            self._box_at[k] = -1
            self._reindex = True
            self.refresh()

    def doze(self, k: int) -> None:
        """Take box k, at rest and untouched, out of the solver: it stays in the world
        where it is (its pose is still read) until :meth:`wake`.  No robot's route
        crosses a box it is not working on, so nothing can hit a dozing box."""
        if self.present[k] and not self.dozing[k]:
            self._still[k] = (self.box_angle(k), *self.box_position(k))
            self.space.remove(*self._box_parts[k])
            self.dozing[k] = True
            self._awake.discard(k)
            self._box_at[k] = -2
            self._reindex = True
            self.refresh()

    def wake(self, k: int) -> None:
        """Put a dozing box k back into the solver, at rest where it was."""
        if self.dozing[k]:
            body = self._box_parts[k][0]
            body.velocity = (0.0, 0.0)
            body.angular_velocity = 0.0
            self.space.add(*self._box_parts[k])
            self.dozing[k] = False
            self._awake.add(k)
            del self._still[k]
            self._reindex = True
            self.refresh()

    def teleport(self, i: int, position: Point) -> None:
        """Put robot i at ``position`` (at rest); for setting up tests and scenes."""
        self.robots[i].position = position
        self.robots[i].velocity = (0.0, 0.0)
        self.refresh()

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

    def asleep(self, k: int) -> bool:
        """Box k (present) is out of the solver: dozing, or asleep in pymunk (it cannot
        move until something touches it).  Asked of pymunk once per order of the
        bodies: a body that falls asleep or wakes changes it (:meth:`refresh`)."""
        if self.dozing[k]:
            return True
        known = self._sleeping.get(k)
        if known is None:
            known = self._sleeping[k] = self._box_parts[k][0].is_sleeping
        return known

    def box_position(self, k: int) -> Point:
        """Box k's centre (box k must be present)."""
        at = self._box_at[k]
        if at < 0:
            _, x, y = self._still[k]
            return (x, y)
        state = self._state
        return (state[at + 1], state[at + 2])

    def box_angle(self, k: int) -> float:
        at = self._box_at[k]
        return self._still[k][0] if at < 0 else self._state[at]

    def box_speed(self, k: int) -> float:
        at = self._box_at[k]
        if at < 0:
            return 0.0
        return math.hypot(self._state[at + 3], self._state[at + 4])

    def extent(self, k: int, ux: float, uy: float) -> float:
        """Half the box's extent along the unit direction (ux, uy)."""
        a = self.box_angle(k)
        c, s = math.cos(a), math.sin(a)
        return self.box_size / 2 * (abs(ux * c + uy * s) + abs(uy * c - ux * s))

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

    def robot_velocity(self, i: int) -> Point:
        at = self._robot_at[i]
        state = self._state
        return (state[at + 3], state[at + 4])

    def free(self, i: int) -> bool:
        """Robot i touches nothing (the solver holds no contact of it)."""
        found: list[int] = []
        self.robots[i].each_arbiter(lambda arbiter: found.append(1))
        return not found

    def gap(self, i: int, k: int) -> float:
        """Distance between robot i's rim and box k (negative when pressed into it)."""
        query = self.box_shapes[k].point_query(self.robot_position(i))
        return float(query.distance) - self.radius

    # -- robots

    def robot_position(self, i: int) -> Point:
        at = self._robot_at[i]
        state = self._state
        return (state[at + 1], state[at + 2])

    def robot_speed(self, i: int) -> float:
        at = self._robot_at[i]
        return math.hypot(self._state[at + 3], self._state[at + 4])

    def drive(self, i: int, vx: float, vy: float, effort: float = 1.0) -> bool:
        """Command robot i's velocity: capped at its speed and at most one step of its
        acceleration cap away from its actual velocity (so a blocked robot does not
        wind its command up); the drive force follows the motor line, scaled by
        ``effort`` in [0, 1] (a push leans in gradually).  Changes under
        :data:`NO_OP` are not written; True if nothing was written."""
        unchanged = True
        if self.parked[i]:
            self._unpark(i)
            unchanged = False
        speed = self.speed[i]
        norm = math.hypot(vx, vy)
        if norm > speed:
            vx, vy = vx * speed / norm, vy * speed / norm
        at = self._robot_at[i]
        state = self._state
        rx, ry = state[at + 3], state[at + 4]
        dx, dy = vx - rx, vy - ry
        step = math.hypot(dx, dy)
        limit = self.dv[i]
        if step > limit:
            dx, dy = dx * limit / step, dy * limit / step
        command = self.command[i]
        cx, cy = rx + dx, ry + dy
        if abs(cx - command[0]) + abs(cy - command[1]) > NO_OP:  # skip no-op writes
            command[0], command[1] = cx, cy
            _SET_VELOCITY(self.controls[i], (cx, cy))
            unchanged = False
        force = effort * self.thrust[i] * max(0.0, 1.0 - math.hypot(rx, ry) / self.no_load[i])
        if abs(force - self.force[i]) > NO_OP * self.thrust[i]:
            self.force[i] = force
            _SET_MAX_FORCE(self.drives[i], force)
            unchanged = False
        return unchanged

    def park(self, i: int) -> None:
        """Command robot i to stand still and hold it there until it is driven again:
        its drive's joints go from the control body (now at rest) to the floor, with
        the same force caps, so the robot, joined to nothing that moves, can sleep."""
        if self.parked[i]:
            return
        self.drive(i, 0.0, 0.0)
        control, pivot, gear = self._drive_parts[i]
        hold, hold_turn = self._holds[i]
        hold.max_force = pivot.max_force
        self.space.remove(control, pivot, gear)
        self.space.add(hold, hold_turn)
        self.parked[i] = True
        self._reindex = True

    def _unpark(self, i: int) -> None:
        control, pivot, gear = self._drive_parts[i]
        self.space.remove(*self._holds[i])
        control.velocity = (0.0, 0.0)  # = self.command[i] (see park)
        self.space.add(control, pivot, gear)
        self.parked[i] = False
        self._reindex = True

    def stopped(self, i: int) -> bool:
        """Robot i is commanded to stand still and has stopped."""
        c = self.command[i]
        return abs(c[0]) + abs(c[1]) < 1e-9 and self.robot_speed(i) < 1e-6

    # -- time

    def step(self) -> None:
        """Advance by the fixed dt, then read every body's state once."""
        self.space.step(self.dt)
        self.refresh()

    def refresh(self) -> None:
        """Read every body's angle, position and velocity: one batch call per step,
        kept as a view of pymunk's buffer (floats are made only where they are read)."""
        if self._batch is None:  # the same layout, read body by body
            self._read_bodies()
            return
        batch, fields, buffer = self._batch
        buffer.clear()
        batch.get_space_bodies(self.space, fields, buffer)
        self._state = memoryview(buffer.float_buf()).cast("d")
        ids = bytes(buffer.int_buf())
        if self._reindex or ids != self._ids:  # bodies added, removed, asleep or woken
            self._ids = ids
            self._sleeping.clear()
            order = memoryview(ids).cast("q").tolist()
            where = {body_id: 5 * n for n, body_id in enumerate(order)}
            self._robot_at = [where[b] for b in self._robot_ids]
            at, box_ids = self._box_at, self._box_ids
            for k in self._awake:  # the others are absent (-1) or dozing (-2)
                at[k] = where[box_ids[k]]
            self._reindex = False

    def _read_bodies(self) -> None:  # pragma: no cover - pymunk < 6.6 has no batch API
        """:meth:`refresh` without the batch API: body by body, robots then boxes."""
        self._sleeping.clear()
        n = len(self.robots)
        self._state = [
            x
            for b in [*self.robots, *self.boxes]
            for x in (b.angle, b.position.x, b.position.y, b.velocity.x, b.velocity.y)
        ]
        self._robot_at = [5 * i for i in range(n)]
        for k in self._awake:
            self._box_at[k] = 5 * (n + k)

    def snapshot(self) -> tuple[tuple[Point, ...], tuple[tuple[float, float, float] | None, ...]]:
        """Robot positions and (x, y, angle) of the boxes in the world (None: absent)."""
        robots = tuple(self.robot_position(i) for i in range(len(self.robots)))
        boxes = tuple(
            (*self.box_position(k), self.box_angle(k)) if self.present[k] else None
            for k in range(len(self.boxes))
        )
        return robots, boxes
