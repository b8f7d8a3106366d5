"""Robot behaviours (seed §4.1): go to a box, dock, push it to area 3, return, wait.

A behaviour turns the world's state into the velocity the robot asks of its control
body (:meth:`sim.physics.world.World.drive` caps it at the robot's speed and acceleration;
the physics caps the force at its thrust).  The executor (:mod:`sim.executor.executor`)
decides which behaviour each robot follows; behaviours only steer.

The geometry of pushing: box b is pushed towards its goal beyond x3 in its lane
(unit direction u from the box's centre, at most 15° from straight ahead; n is u
turned left).  A team member with
lateral offset o has its *place* behind the box at
``centre - u·(extent + radius + STANDOFF) + n·o``; it reaches the place (``Travel``),
closes in along u at a creeping speed until the solver holds a contact (``Dock``:
arriving gently, so no momentum is handed to the box), then drives along u at the
team's speed, correcting its offset and building its force up over a second or so
(``Push``).  A robot that has broken down stands
still.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from math import copysign, hypot

from sim.physics.drive import NO_OP
from sim.physics.layout import Layout
from sim.physics.world import World

__all__ = [
    "Behaviour",
    "STANDOFF",
    "CREEP",
    "TOUCH_GAP",
    "Stand",
    "Travel",
    "Dock",
    "Push",
    "aim",
    "frame",
    "place",
    "offsets",
]

Point = tuple[float, float]

#: m between a robot's rim and the box when it waits at its place.
STANDOFF = 0.02
#: m/s: the speed a docking robot touches the box with.
CREEP = 0.002
#: m: a docking robot's rim this far from the box or farther touches nothing of it
#: (a contact needs the shapes to overlap), so :class:`Dock` asks the solver's
#: contacts only nearer (a margin far above the rounding of the two distances).
TOUCH_GAP = 1e-3
#: 1/s: gains of the final approach, the docking and the lateral correction.
ARRIVE_GAIN = 2.0
DOCK_GAIN = 1.0
LATERAL_GAIN = 2.0
#: m: a waypoint counts as passed within this distance; a place as reached.
PASS = 0.05
ARRIVE = 0.01
#: tan of the steepest turn of a push from straight ahead (15°; chosen once: a seeded
#: run whose box sat 19 cm off its lane 9 cm before x3 was pushed at 29° and stalled
#: 50 times, docs/simulation.md "Attempts").
MAX_TURN = math.tan(math.radians(15.0))
#: cos of the largest angle between a push and the normal of the box face it pushes
#: (20°, chosen once: 5° beyond MAX_TURN, so a box that is not turned keeps the aim;
#: a box left turned by 28° near x3 stalled at every push, docs/simulation.md
#: "Attempts").
FACE_ON = math.cos(math.radians(20.0))


def aim(bx: float, by: float, gx: float, gy: float) -> Point:
    """The direction from a box at (bx, by) towards its goal (gx, gy), turned at most
    :data:`MAX_TURN` from straight ahead (+x): a box that has drifted off its lane
    close to x3 is pushed back towards it gently, not across its rear face (the team
    slides off the face at a steep angle and the push stalls, again and again)."""
    dx, dy = gx - bx, gy - by
    if dx > 0.0 and abs(dy) > MAX_TURN * dx:
        dy = math.copysign(MAX_TURN * dx, dy)
    return dx, dy


def face_on(ux: float, uy: float, angle: float) -> Point:
    """The direction a box turned by ``angle`` is pushed in, given the aim (ux, uy) (a
    unit vector): the aim itself if it is within 20° of the normal of one of the box's
    faces (:data:`FACE_ON`), else that face's normal.  Across a face slanted further
    than that the team slides off the face and the push stalls, again and again."""
    c, s = math.cos(angle), math.sin(angle)
    a = ux * c + uy * s  # the aim in the box's frame
    b = uy * c - ux * s
    if abs(a) >= abs(b):
        if abs(a) >= FACE_ON:
            return ux, uy
        return (c, s) if a > 0.0 else (-c, -s)
    if abs(b) >= FACE_ON:
        return ux, uy
    return (-s, c) if b > 0.0 else (s, -c)


def frame(world: World, layout: Layout, box: int) -> tuple[float, float, float, float]:
    """The box's centre (x, y) and the unit direction (ux, uy) it is pushed in."""
    present = world.present[box]
    bx, by = world.box_position(box) if present else layout.spots[box]
    gx, gy = layout.goal(box)
    dx, dy = aim(bx, by, gx, gy)
    d = math.hypot(dx, dy) or 1.0
    ux, uy = face_on(dx / d, dy / d, world.box_angle(box) if present else 0.0)
    return bx, by, ux, uy


def place(world: World, layout: Layout, box: int, offset: float) -> Point:
    """Where a member with lateral ``offset`` waits behind ``box``."""
    bx, by, ux, uy = frame(world, layout, box)
    extent = world.extent(box, ux, uy) if world.present[box] else layout.box_size / 2
    back = extent + layout.robot_radius + STANDOFF
    return (bx - ux * back - uy * offset, by - uy * back + ux * offset)


def offsets(size: int, box_size: float) -> tuple[float, ...]:
    """Lateral offsets of a team of ``size`` spread evenly across the box's face."""
    if size == 1:
        return (0.0,)
    return tuple((j - (size - 1) / 2) * box_size / size for j in range(size))


def _lateral(
    world: World, i: int, bx: float, by: float, ux: float, uy: float, offset: float, speed: float
) -> tuple[float, float]:
    """A velocity along n that brings robot i to its lateral offset."""
    px, py = world.robot_position(i)
    side = (px - bx) * -uy + (py - by) * ux
    v = max(-speed / 2, min(speed / 2, LATERAL_GAIN * (offset - side)))
    return (-uy * v, ux * v)


@dataclass
class Stand:
    """Stand still (waiting, or broken down)."""

    effort = 1.0

    def velocity(self, world: World, i: int) -> Point:
        return (0.0, 0.0)


@dataclass
class Travel:
    """Follow waypoints at the robot's speed, braking onto each (at half the robot's
    acceleration cap, so it never overshoots); ``arrived`` once within
    :data:`ARRIVE` of the last (then it holds the place)."""

    points: list[Point]
    speed: float
    brake: float
    k: int = 0
    arrived: bool = False
    #: the last point has been set to the place behind the box (see the executor)
    final: bool = False
    #: while it coasts, the step at which the executor asks it again (the decisions
    #: before are known to repeat the last: :meth:`cruise_steps`)
    until: int = 0
    #: m the robot can go on at its speed cap before this segment's answer changes
    ahead: float = field(default=0.0, init=False)
    effort = 1.0

    #: m from a waypoint (the last point) under which the answer is not the speed
    #: cap: braking, the approach gain, or passing the waypoint (arriving)
    _through: float = field(default=0.0, init=False, repr=False)
    _onto: float = field(default=0.0, init=False, repr=False)

    def __post_init__(self) -> None:
        braking = self.speed * self.speed / (2.0 * self.brake)
        self._through = max(braking, self.speed / ARRIVE_GAIN - PASS, PASS)
        self._onto = max(braking, self.speed / ARRIVE_GAIN, ARRIVE)

    def cruise_steps(self, world: World, i: int) -> int:
        """How many of the next decisions are sure to repeat this one, for robot i
        untouched, whose last request (at the speed cap: ``ahead`` > 0) changed nothing
        (:meth:`World.drive`).  The robot goes at its command c, on a line that misses
        the point by ``miss``; at distance d the request, speed × (the unit vector to
        the point), differs from c by f × (speed × miss / d + |speed - |c||) in L1
        (f = |ĉx| + |ĉy|), which is written once over :data:`~sim.physics.drive.NO_OP`: the
        robot coasts while that stays under 0.9 × NO_OP, with ``miss`` widened by
        what the velocity's and the positions' rounding can add on the way."""
        if self.ahead <= 0.0:
            return 0
        cx, cy = world.command[i]
        vx, vy = world.robot_velocity(i)
        c = math.hypot(cx, cy)
        slip = abs(vx - cx) + abs(vy - cy)
        if c == 0.0 or slip > 1e-12:  # not going at its command
            return 0
        x, y = world.robot_position(i)
        tx, ty = self.points[self.k]
        dx, dy = tx - x, ty - y
        d = math.hypot(dx, dy)
        f = (abs(cx) + abs(cy)) / c
        room = 0.9 * NO_OP / f - abs(self.speed - c) - 1e-15
        if room <= 0.0:
            return 0
        miss = abs(dx * cy - dy * cx) / c + (slip + 1e-14 / world.dt) * d / c
        run = min(self.ahead, d - self.speed * miss / room)
        return max(0, int(run / (1.01 * c * world.dt)) - 1)

    def retarget(self, target: Point) -> bool:
        """Move the last point to ``target``; True if the robot must move on again."""
        self.until = 0
        old = self.points[-1]
        self.points[-1] = target
        if self.arrived and math.hypot(target[0] - old[0], target[1] - old[1]) >= ARRIVE / 10:
            self.arrived = False
            return True
        return False

    def velocity(self, world: World, i: int) -> Point:
        x, y = world.robot_position(i)
        last = len(self.points) - 1
        while True:
            tx, ty = self.points[self.k]
            dx, dy = tx - x, ty - y
            d = math.hypot(dx, dy)
            if self.k < last and d < PASS:
                self.k += 1
                continue
            break
        if self.k == last and d < ARRIVE:
            self.arrived = True
        if d < 1e-9:
            self.ahead = 0.0
            return (0.0, 0.0)
        v = min(
            self.speed,
            math.sqrt(2.0 * self.brake * d),
            ARRIVE_GAIN * d + (0.0 if self.k == last else PASS * ARRIVE_GAIN),
        )
        near = self._onto if self.k == last else self._through
        self.ahead = d - near if v == self.speed else 0.0
        return (dx / d * v, dy / d * v)


@dataclass
class Dock:
    """Close in on the box along u until in contact, then hold (``touching``)."""

    layout: Layout
    box: int
    offset: float
    speed: float
    touching: bool = False
    effort = 1.0

    def velocity(self, world: World, i: int) -> Point:
        if self.touching:
            return (0.0, 0.0)
        gap = world.gap(i, self.box)
        # the solver's contacts are asked only within TOUCH_GAP of the box: farther,
        # the step's collision found none (the same positions; a contact needs overlap)
        if gap < TOUCH_GAP and world.touching(i, self.box):
            self.touching = True
            return (0.0, 0.0)
        bx, by, ux, uy = frame(world, self.layout, self.box)
        v = min(self.speed, max(CREEP, DOCK_GAIN * gap))
        lx, ly = _lateral(world, i, bx, by, ux, uy, self.offset, self.speed)
        return (ux * v + lx, uy * v + ly)


@dataclass
class Push:
    """Drive along u at the team's ``speed`` behind the box, keeping the offset;
    the drive's ``effort`` leans in from 0 to full by ``lean`` per step (over the
    robot's ``accel_time``), so the push force builds up instead of striking the box;
    a ``dead`` robot (broken down) stands still."""

    layout: Layout
    box: int
    offset: float
    speed: float
    lean: float = 1.0
    dead: bool = False
    effort: float = 0.0
    #: the box's goal (fixed for the run: :meth:`Layout.goal`)
    _goal: Point = field(default=(0.0, 0.0), init=False, repr=False)

    def __post_init__(self) -> None:
        self._goal = self.layout.goal(self.box)

    def velocity(self, world: World, i: int) -> Point:
        # frame(), aim() and _lateral() written out (the same arithmetic): every
        # pushing robot asks this every step
        if self.dead:
            return (0.0, 0.0)
        effort = self.effort + self.lean
        self.effort = effort if effort < 1.0 else 1.0
        box = self.box
        present = world.present[box]
        bx, by = world.box_position(box) if present else self.layout.spots[box]
        gx, gy = self._goal
        dx = gx - bx
        dy = gy - by
        if dx > 0.0 and abs(dy) > MAX_TURN * dx:
            dy = copysign(MAX_TURN * dx, dy)
        d = hypot(dx, dy) or 1.0
        ux, uy = face_on(dx / d, dy / d, world.box_angle(box) if present else 0.0)
        px, py = world.robot_position(i)
        side = (px - bx) * -uy + (py - by) * ux
        speed = self.speed
        half = speed / 2
        v = LATERAL_GAIN * (self.offset - side)
        v = v if v < half else half  # min(half, v)
        v = v if v > -half else -half  # max(-half, v)
        return (ux * speed + -uy * v, uy * speed + ux * v)


#: What a robot can be doing (the executor holds one per robot).
Behaviour = Stand | Travel | Dock | Push
