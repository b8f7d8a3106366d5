"""The physics of sim.physics.world: the moving condition comes out of the constraint solver.

Seed §4.1: "The moving condition is that the thrust provided by the robot is greater
than the needed thrust of the box."  Each test docks real robots behind a real box
with the executor's behaviours and pushes; nothing here checks thrust against need.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import pytest

from ltlkit.spec import BoxSpec, RobotSpec
from sim.physics.behaviours import Dock, Push, offsets, place
from sim.physics.layout import make_layout
from sim.physics.world import World
from sim.settings import SimSettings

#: How far a box may settle when it cannot be moved: 2 mm, under 1 % of its side.
HOLD = 0.002


class Pushed(NamedTuple):
    """The box's displacement, final speed, speed at every step and final heading."""

    moved: float
    speed: float
    speeds: list[float]
    angle: float


def push(
    thrusts: list[float],
    need: float,
    *,
    speed: float = 0.05,
    seconds: float = 20.0,
    dt: float = 0.05,
    release: float | None = None,
) -> Pushed:
    """Dock robots of ``thrusts`` behind a box of ``need`` and push for ``seconds``
    (stopping at ``release``)."""
    settings = SimSettings(dt=dt)
    robots = [RobotSpec(name=f"R{i}", thrust=t, speed=speed) for i, t in enumerate(thrusts)]
    layout = make_layout(robots, [BoxSpec(name="D", need=need)], [50.0], settings)
    world = World(layout, thrusts, [speed] * len(thrusts), [need], settings)
    world.place_box(0, layout.spots[0])
    lateral = offsets(len(thrusts), settings.box_size)
    for i, o in enumerate(lateral):
        world.teleport(i, place(world, layout, 0, o))
    docks = [Dock(layout, 0, o, speed) for o in lateral]
    pushes = [Push(layout, 0, o, speed, dt / settings.accel_time) for o in lateral]
    start = world.box_position(0)
    pushing = False
    speeds = []
    for step in range(round(seconds / dt)):
        t = step * dt
        pushing = pushing or all(d.touching for d in docks)
        for i in range(len(thrusts)):
            if release is not None and t >= release:
                world.drive(i, -speed, 0.0)  # back away
            else:
                b = pushes[i] if pushing else docks[i]
                world.drive(i, *b.velocity(world, i), b.effort)
        world.step()
        speeds.append(world.box_speed(0))
    x, y = world.box_position(0)
    moved = math.hypot(x - start[0], y - start[1])
    return Pushed(moved, world.box_speed(0), speeds, world.box_angle(0))


@pytest.mark.parametrize("speed", [0.05, 0.5])
def test_a_3_N_robot_cannot_move_a_6_N_box(speed: float) -> None:
    moved, v, *_ = push([3.0], 6.0, speed=speed)
    assert moved < HOLD and v < 1e-6


@pytest.mark.parametrize("speed", [0.05, 0.5])
def test_a_2_N_and_a_5_N_robot_together_move_a_6_N_box(speed: float) -> None:
    seconds = 20.0
    moved, v, *_ = push([2.0, 5.0], 6.0, speed=speed, seconds=seconds)
    # 7 N > 6 N: the box travels at the robots' speed once under way (docking takes
    # a few seconds of the twenty)
    assert moved > 0.6 * speed * seconds
    assert v == pytest.approx(speed, rel=0.05)


def test_either_robot_alone_cannot_move_the_6_N_box() -> None:
    for thrust in (2.0, 5.0):
        moved, *_ = push([thrust], 6.0)
        assert moved < HOLD


@pytest.mark.parametrize("speed", [0.05, 0.2, 0.5])
@pytest.mark.parametrize("dt", [1 / 20, 1 / 30])
@pytest.mark.parametrize(
    ("thrusts", "need"),
    [([2.0], 2.0), ([4.0], 4.0), ([6.0], 6.0), ([1.0, 1.0], 2.0), ([3.0, 3.0], 6.0)],
)
def test_thrust_equal_to_the_need_does_not_move_the_box(
    thrusts: list[float], need: float, speed: float, dt: float
) -> None:
    """Strictly greater: at equality the box stays within 2 mm and at rest, however
    long the robots push (here 40 s)."""
    moved, v, speeds, _ = push(thrusts, need, speed=speed, dt=dt, seconds=40.0)
    assert moved < HOLD
    # not creeping: under 0.1 mm in the last 20 s of the push
    assert sum(speeds[len(speeds) // 2 :]) * dt < 1e-4


@pytest.mark.parametrize("speed", [0.05, 0.5])
def test_a_little_more_than_the_need_moves_the_box(speed: float) -> None:
    """The other side of the threshold: 2.1 N moves a 2 N box, and keeps it moving."""
    moved, v, *_ = push([2.1], 2.0, speed=speed, seconds=40.0)
    assert moved > 0.5  # m in 40 s, and still going
    assert v > 0.0


def test_a_released_box_comes_to_rest() -> None:
    moved_at_release, _, speeds, _ = push([3.0], 2.0, seconds=10.0)
    assert speeds[-1] == pytest.approx(0.05, rel=0.05)  # moving when released
    moved, v, speeds, _ = push([3.0], 2.0, seconds=14.0, release=10.0)
    assert v < 1e-9 and max(speeds[-40:]) < 1e-9  # at rest for the last 2 s
    # friction of 2 N stops a 1 kg box from 0.05 m/s within about 2.5 cm
    assert moved - moved_at_release < 0.03


@pytest.mark.parametrize("thrusts", [[2.0, 5.0], [5.0, 2.0], [3.0, 5.0], [5.0, 3.0]])
def test_unequal_partners_push_the_box_straight(thrusts: list[float]) -> None:
    """The gear joint's friction torque (need × 0.383 × side) holds the box's heading
    against the torque of unequal partners, whichever side the stronger one is on, so
    neither loses contact and the pair pushes at its speed."""
    seconds = 20.0
    moved, v, _, angle = push(thrusts, 6.0, seconds=seconds)
    assert moved > 0.6 * 0.05 * seconds and v == pytest.approx(0.05, rel=0.05)
    assert abs(angle) < 0.005  # radians


def test_the_drive_is_capped_at_the_speed() -> None:
    settings = SimSettings()
    robots = [RobotSpec(name="A", thrust=5.0, speed=0.3)]
    layout = make_layout(robots, [BoxSpec(name="D", need=1.0)], [5.0], settings)
    world = World(layout, [5.0], [0.3], [1.0], settings)
    for _ in range(100):
        world.drive(0, 10.0, 0.0)
        world.step()
    assert world.robot_speed(0) == pytest.approx(0.3, rel=1e-3)


def test_robots_collide_with_each_other() -> None:
    """Two robots driven head-on along one line meet and stop
    against each other (pymunk shapes); neither passes through the other."""
    settings = SimSettings()
    robots = [
        RobotSpec(name="A", thrust=3.0, speed=0.3),
        RobotSpec(name="B", thrust=3.0, speed=0.3),
    ]
    layout = make_layout(robots, [BoxSpec(name="D", need=1.0)], [5.0], settings)
    world = World(layout, [3.0, 3.0], [0.3, 0.3], [1.0], settings)
    world.teleport(0, (0.0, 0.0))
    world.teleport(1, (1.0, 0.0))
    gaps = []
    for _ in range(200):
        world.drive(0, 0.3, 0.0)
        world.drive(1, -0.3, 0.0)
        world.step()
        (ax, _), (bx, _) = world.robot_position(0), world.robot_position(1)
        gaps.append(bx - ax)
    diameter = 2 * settings.robot_radius
    assert min(gaps) > 0.8 * diameter  # they touched (the step may press them a little)
    assert gaps[-1] == pytest.approx(diameter, abs=0.1 * diameter)  # and stay in contact
