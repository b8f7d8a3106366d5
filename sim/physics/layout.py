"""Where things are: areas 1, 2, 3, the robots' homes, the boxes' lanes (seed §4.1).

The world is top-down, x to the right.  Robots start in area 1 on the line x = 0;
area 2 begins ``approach`` m to the right and holds the boxes, one lane each (lanes
``lane`` m apart along y); area 3 is the band beyond x3, where a box is delivered
once its centre crosses x3.  A box of moving distance D starts D m before x3, so it
is delivered after being pushed exactly its distance.

Robots move only on obstacle-free routes: the corridor at x = ``entry_x`` in front
of area 2, the lanes (a robot enters a lane behind its box) and the corridors
halfway between lanes, which no box reaches.  :meth:`Layout.route` gives the
waypoints.  Robots collide with each other and with boxes (no local avoidance is
modelled: frictionless robots that meet slide past each other); a robot whose boxes
wait for their lanes stands by at :meth:`Layout.waiting_place`, off the corridor.

With more boxes than lanes, box k waits for lane k mod L and is put down at the
lane's place when the lane's previous box has been delivered and the place is clear.
Explicit ``position``s from the spec override the layout (a box placed at x is then
moved x3 - x).
"""

from __future__ import annotations

import math
from bisect import bisect_left
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

from ltlkit.errors import SpecError
from ltlkit.spec import BoxSpec, RobotSpec
from sim.settings import SimSettings

__all__ = ["Rect", "Layout", "make_layout"]

Point = tuple[float, float]


@dataclass(frozen=True)
class Rect:
    """An axis-aligned rectangle [x0, x1] × [y0, y1]."""

    x0: float
    y0: float
    x1: float
    y1: float

    def contains(self, x: float, y: float) -> bool:
        return self.x0 <= x <= self.x1 and self.y0 <= y <= self.y1


@dataclass(frozen=True, kw_only=True)
class Layout:
    """The static geometry of a run (picklable, for the executor and the renderer)."""

    area1: Rect
    area2: Rect
    area3: Rect
    x3: float
    entry_x: float
    homes: tuple[Point, ...]
    lanes: tuple[float, ...]
    spots: tuple[Point, ...]
    lane_of: tuple[int, ...]
    lane_spacing: float
    box_size: float
    robot_radius: float

    def goal(self, box: int, y: float | None = None) -> Point:
        """The point a box is pushed towards: beyond x3 in its lane."""
        return (self.x3 + self.box_size, self.lanes[self.lane_of[box]] if y is None else y)

    def waiting_place(self, lane: int, robot: int) -> Point:
        """Where a robot stands by while its box waits for ``lane``: off the corridor
        in front of area 2 (so robots passing along it are not blocked), one of three
        places across the lane's line by the robot's index (robots collide)."""
        r = self.robot_radius
        x = max(self.area1.x1 + 2 * r, self.entry_x - 3 * r)
        return (x, self.lanes[lane] + ((robot % 3) - 1) * 2.5 * r)

    def in_lanes(self, x: float) -> bool:
        return x > self.entry_x + 1e-6

    @cached_property
    def _ascending(self) -> bool:
        lanes = self.lanes
        return all(a < b for a, b in zip(lanes, lanes[1:], strict=False))

    def nearest_lane(self, y: float) -> int:
        """The lane nearest ``y`` (the first of two as near): by bisection when the
        lanes are in ascending order (the layout's own), else by a scan."""
        lanes = self.lanes
        if not self._ascending:
            return min(range(len(lanes)), key=lambda j: abs(lanes[j] - y))
        j = bisect_left(lanes, y)
        if j == 0:
            return 0
        if j == len(lanes):
            return j - 1
        return j - 1 if abs(lanes[j - 1] - y) <= abs(lanes[j] - y) else j

    def corridor(self, y: float, towards: float) -> float:
        """The y of the corridor next to the lane nearest ``y``, on the side of ``towards``."""
        k = self.nearest_lane(y)
        side = 1.0 if towards >= self.lanes[k] else -1.0
        return self.lanes[k] + side * self.lane_spacing / 2

    def route(self, start: Point, target: Point, *, lane: int | None) -> list[Point]:
        """Waypoints from ``start`` to ``target``; ``lane``: the lane ``target`` lies in
        (None for a target left of area 2, such as a home)."""
        x, y = start
        points: list[Point] = []
        if (
            lane is not None
            and self.in_lanes(x)
            and abs(y - self.lanes[lane])
            < 1e-3 + (self.lane_spacing / 2 - self.box_size / 2 - self.robot_radius)
            and x <= target[0] + 1e-3
        ):
            return [target]  # already in the right lane, behind the box
        if self.in_lanes(x):
            # step back from the box first, then along a corridor out of area 2
            xb = max(self.entry_x, x - 2 * self.robot_radius)
            yc = self.corridor(y, target[1])
            points += [(xb, y), (xb, yc), (self.entry_x, yc)]
        if lane is not None:
            points.append((self.entry_x, self.lanes[lane]))
        points.append(target)
        return points


def make_layout(
    robots: Sequence[RobotSpec],
    boxes: Sequence[BoxSpec],
    distances: Sequence[float],
    settings: SimSettings,
) -> Layout:
    """Lay out areas 1-3 for ``robots`` and ``boxes`` (``distances``: each box's moving
    distance, m).  Raises :class:`SpecError` for a box placed inside area 3."""
    n, m = len(robots), len(boxes)
    s, r = settings.box_size, settings.robot_radius
    if settings.lane < s + 4 * r:
        raise SpecError(
            f"'simulation.lane' ({settings.lane:g} m) must leave room for a robot between two "
            f"boxes: at least box_size + 4 robot radii = {s + 4 * r:g} m",
            key="simulation.lane",
        )
    n_lanes = settings.lanes or max(1, min(m, 2 * n))
    if any(b.position is not None for b in boxes):
        n_lanes = m
    n_lanes = max(1, min(n_lanes, m)) if m else 1
    lanes = [(k - (n_lanes - 1) / 2) * settings.lane for k in range(n_lanes)]
    d_max = max(distances, default=0.0)
    x3 = settings.approach + s / 2 + d_max
    spots: list[Point] = []
    lane_of: list[int] = []
    for k, box in enumerate(boxes):
        if box.position is not None:
            spots.append(box.position)
            lanes[k] = box.position[1]
            lane_of.append(k)
        else:
            lane_of.append(k % n_lanes)
            spots.append((x3 - distances[k], lanes[k % n_lanes]))
    for k, (bx, _) in enumerate(spots):
        if bx + s / 2 >= x3:
            raise SpecError(
                f"box '{boxes[k].name}' is placed in area 3 (x3 = {x3:g} m)",
                key=f"boxes[{k}].position",
            )
    homes: list[Point] = []
    for i, robot in enumerate(robots):
        if robot.position is not None:
            homes.append(robot.position)
        elif n <= n_lanes:
            homes.append((0.0, lanes[(i * n_lanes) // n]))
        else:
            homes.append((0.0, (i - (n - 1) / 2) * settings.lane))
    standoff = s / 2 + 3 * r + 0.02
    entry_x = min(x for x, _ in spots) - standoff if spots else settings.approach - standoff
    ys = [y for _, y in homes] + lanes
    y0, y1 = min(ys) - settings.lane / 2, max(ys) + settings.lane / 2
    hx = [x for x, _ in homes]
    area1 = Rect(min(hx) - 2 * r, y0, max(hx) + 2 * r, y1)
    sx = [x for x, _ in spots] or [x3 - s]
    area2 = Rect(min(sx) - s / 2, y0, max(sx) + s / 2, y1)
    area3 = Rect(x3, y0, x3 + 2 * s + 2 * r, y1)
    if entry_x <= area1.x1:
        entry_x = (area1.x1 + min(sx) - s / 2) / 2
    if not math.isfinite(entry_x):  # pragma: no cover - defensive
        raise SpecError("the layout has no room in front of area 2", key="simulation.approach")
    return Layout(
        area1=area1,
        area2=area2,
        area3=area3,
        x3=x3,
        entry_x=entry_x,
        homes=tuple(homes),
        lanes=tuple(lanes),
        spots=tuple(spots),
        lane_of=tuple(lane_of),
        lane_spacing=settings.lane,
        box_size=s,
        robot_radius=r,
    )
