"""The navigation world (``docs/navigation.md``, "The world"): a top-down pymunk space
(no gravity) with the workspace's regions as circles at their centres and its moves as
straight lanes between them.

Robots are the discs of :mod:`sim.physics.bodies` (pymunk's tank example: a dynamic disc
dragged by a kinematic control body through a pivot and a gear joint, capped at the
drive's thrust), so two robots that meet collide for real.  Each robot also carries a
*sensor* disc (no physical response): pymunk reports when two sensors start and stop
overlapping, which keeps the set of robots near one another (:attr:`World.near`) up
to date without a Python loop over pairs.  Robot-robot contacts are counted.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import pymunk

from ltlkit.planning.workspace import Workspace
from sim.navigation.settings import REGION_CAP, NavSettings
from sim.physics.bodies import ROBOT_TYPE, RobotParts, add_robot, new_space
from sim.settings import SimSettings

__all__ = ["World", "build_world", "region_radius", "start_slots", "Point"]

Point = tuple[float, float]

# The reads and writes of every step, as the calls pymunk's ``Body.position`` getter and
# ``Body.velocity`` setter make (on the Chipmunk handles, as in sim.physics.drive);
# pymunk's own where its binding is not at hand.
try:
    from pymunk._chipmunk_cffi import lib as _lib

    def _read(body: pymunk.Body) -> Point:
        p = _lib.cpBodyGetPosition(body._body)
        return (p.x, p.y)

    def _write(body: pymunk.Body, v: Point) -> None:
        _lib.cpBodySetVelocity(body._body, v)

except (ImportError, AttributeError):  # pragma: no cover - another pymunk binding

    def _read(body: pymunk.Body) -> Point:
        p = body.position
        return (p.x, p.y)

    def _write(body: pymunk.Body, v: Point) -> None:
        body.velocity = v

SENSOR_TYPE = 7
_SENSOR_FILTER = pymunk.ShapeFilter(categories=0b100, mask=0b100)
#: m beyond the safety distance at which robots start watching one another
LOOKAHEAD = 0.4


def region_radius(workspace: Workspace, settings: NavSettings) -> float:
    """The radius of every region's circle: the setting, else 0.3 × the shortest move
    (capped at :data:`REGION_CAP`, at least the robot's radius)."""
    if settings.region_radius is not None:
        return settings.region_radius
    lengths = [workspace.distance(m.src, m.dst) for m in workspace.moves if m.src != m.dst]
    shortest = min((x for x in lengths if x > 0), default=1.0)
    return max(settings.robot_radius, min(REGION_CAP, 0.3 * shortest))


def start_slots(centre: Point, count: int, spacing: float) -> list[Point]:
    """``count`` places round ``centre``, ``spacing`` apart (the centre itself for one)."""
    if count == 1:
        return [centre]
    ring = spacing / (2 * math.sin(math.pi / count))
    return [
        (centre[0] + ring * math.cos(2 * math.pi * k / count + 0.25),
         centre[1] + ring * math.sin(2 * math.pi * k / count + 0.25))
        for k in range(count)
    ]


@dataclass(eq=False)
class World:
    """The space, each robot's parts and the pairs of robots near one another."""

    space: pymunk.Space
    parts: tuple[RobotParts, ...]
    radius: float
    region_radius: float
    near: dict[int, set[int]] = field(default_factory=dict)
    contacts: list[int] = field(default_factory=lambda: [0])
    #: the positions read since the last step (bodies move only in :meth:`step`; each
    #: robot near another is read several times a step: driving, braking, the gap)
    _at: dict[int, Point] = field(default_factory=dict, repr=False)

    def position(self, i: int) -> Point:
        at = self._at.get(i)
        if at is None:
            at = self._at[i] = _read(self.parts[i].body)
        return at

    def command(self, i: int, vx: float, vy: float) -> None:
        """Drive robot ``i`` at the velocity ``(vx, vy)`` (0, 0: hold still)."""
        _write(self.parts[i].control, (vx, vy))

    def step(self, dt: float) -> None:
        self._at.clear()
        self.space.step(dt)


def build_world(
    workspace: Workspace, starts: Sequence[int], thrusts: Sequence[float], settings: NavSettings
) -> World:
    """Robots at their starts (robots sharing a start stand round its centre)."""
    sim = SimSettings(dt=settings.dt, iterations=settings.iterations,
                      robot_radius=settings.robot_radius)
    space = new_space(sim)
    space.sleep_time_threshold = math.inf  # a held robot is still pushed about
    r = settings.robot_radius
    sharing: dict[int, list[int]] = {}
    for i, s in enumerate(starts):
        sharing.setdefault(s, []).append(i)
    homes: dict[int, Point] = {}
    for s, robots in sharing.items():
        slots = start_slots(workspace.regions[s].position, len(robots), 2 * r + settings.safety)
        homes.update(zip(robots, slots, strict=True))
    parts = []
    for i in range(len(starts)):
        robot = add_robot(space, homes[i], max(settings.thrust, thrusts[i]), sim)
        sensor = pymunk.Circle(robot.body, r + (settings.safety + LOOKAHEAD) / 2)
        sensor.sensor = True
        sensor.filter = _SENSOR_FILTER
        sensor.collision_type = SENSOR_TYPE
        space.add(sensor)
        parts.append(robot)
    world = World(space, tuple(parts), r, region_radius(workspace, settings))
    _watch(world)
    return world


def _watch(world: World) -> None:
    """Keep :attr:`World.near` and the contact count up to date."""
    index = {body: i for i, body in enumerate(p.body for p in world.parts)}
    near = world.near

    def meet(arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        a, b = (index[s.body] for s in arbiter.shapes if s.body is not None)
        near.setdefault(a, set()).add(b)
        near.setdefault(b, set()).add(a)

    def part(arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        bodies = [s.body for s in arbiter.shapes]
        if any(b not in index for b in bodies):  # the space is being taken apart
            return
        a, b = (index[x] for x in bodies if x is not None)
        for x, y in ((a, b), (b, a)):
            found = near.get(x)
            if found is not None:
                found.discard(y)
                if not found:
                    del near[x]

    def touch(arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        world.contacts[0] += 1

    world.space.on_collision(SENSOR_TYPE, SENSOR_TYPE, begin=meet, separate=part)
    world.space.on_collision(ROBOT_TYPE, ROBOT_TYPE, begin=touch)
