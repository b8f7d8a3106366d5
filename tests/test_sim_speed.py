"""The simulator's shortcuts change nothing that is simulated (docs/simulation.md, "Speed").

Parked robots sleep, cruising robots coast over decisions that would repeat, a
travelling attempt whose box sleeps is not looked at until something can happen, and
a docking robot asks the solver's contacts only near its box.
Each shortcut is checked against the plain way: the same runs, event for event.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest

import sim.executor.executor
import sim.executor.phases
import sim.executor.stepping
import sim.physics.behaviours
from ltlkit.spec import BoxSpec, RobotSpec, load_mission
from sim import simulate
from sim.executor.run import RunState
from sim.physics.behaviours import TOUCH_GAP, Push, Travel
from sim.physics.layout import make_layout
from sim.physics.steering import drive_push, drive_travel
from sim.physics.world import World
from sim.settings import SimSettings

SPECS = Path(__file__).resolve().parent.parent / "specs"


def two_robots(settings: SimSettings) -> World:
    robots = [
        RobotSpec(name="A", thrust=4.0, speed=0.3),
        RobotSpec(name="B", thrust=2.0, speed=0.3),
    ]
    layout = make_layout(robots, [BoxSpec(name="D", need=1.0)], [5.0], settings)
    world = World(layout, [4.0, 2.0], [0.3, 0.3], [1.0], settings)
    world.teleport(0, (0.0, 0.0))
    world.teleport(1, (1.0, 0.0))
    return world


def test_a_parked_robot_sleeps_and_is_pushed_like_one_held_at_rest() -> None:
    """B parked (its drive's joints on the floor, asleep) and B commanded to stand
    still every step give way alike to the stronger A driving into it."""
    settings = SimSettings()
    held, parked = two_robots(settings), two_robots(settings)
    parked.park(1)
    paths: list[list[tuple[float, float]]] = [[], []]
    slept = False
    for _ in range(150):
        held.drive(0, 0.3, 0.0)
        held.drive(1, 0.0, 0.0)
        parked.drive(0, 0.3, 0.0)
        held.step()
        parked.step()
        slept = slept or parked.robots[1].is_sleeping
        paths[0].append(held.robot_position(1))
        paths[1].append(parked.robot_position(1))
    assert slept and not parked.robots[1].is_sleeping  # asleep, then woken by A
    assert paths[1][-1][0] > 1.05  # A (4 N) pushes B (2 N) away
    for (x0, y0), (x1, y1) in zip(paths[0], paths[1], strict=True):
        assert x1 == pytest.approx(x0, abs=1e-9) and y1 == pytest.approx(y0, abs=1e-9)


def test_the_world_knows_which_boxes_sleep() -> None:
    """World.asleep (asked of pymunk once per order of the bodies) agrees with pymunk
    at every step while a box rests, falls asleep, is pushed and rests again."""
    settings = SimSettings()
    robots = [RobotSpec(name="A", thrust=4.0, speed=0.3)]
    layout = make_layout(robots, [BoxSpec(name="D", need=1.0)], [5.0], settings)
    world = World(layout, [4.0], [0.3], [1.0], settings)
    world.place_box(0, layout.spots[0])
    x, y = layout.spots[0]
    world.teleport(0, (x - 1.0, y))
    states = set()
    for step in range(300):
        world.drive(0, 0.3 if 40 <= step < 160 else 0.0, 0.0)
        world.step()
        asleep = world.asleep(0)
        assert asleep == world.boxes[0].is_sleeping
        states.add(asleep)
    assert states == {True, False}


def fingerprint(spec: str, method: str, seed: int) -> tuple[object, ...]:
    r = simulate(load_mission(SPECS / spec), method=method, seed=seed)
    return (r.trace, r.completion_time, [(a.task, a.team, a.result) for a in r.attempts])


@pytest.mark.parametrize(
    ("spec", "method", "seed"),
    [("seven_robots.toml", "reputation", 0), ("box_pushing.toml", "sequence", 0)],
)
def test_coasting_and_idle_attempts_change_no_run(
    spec: str, method: str, seed: int, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A run with the shortcuts and one that decides every robot and looks at every
    attempt at every step have the same trace, times and attempts."""
    coasted: list[int] = []
    cruise_steps = Travel.cruise_steps

    def counted(self: Travel, world: World, i: int) -> int:
        coasted.append(cruise_steps(self, world, i))
        return coasted[-1]

    monkeypatch.setattr(Travel, "cruise_steps", counted)
    fast = fingerprint(spec, method, seed)
    assert sum(coasted) > 1000  # the shortcut was taken
    monkeypatch.setattr(Travel, "cruise_steps", lambda self, world, i: 0)
    monkeypatch.setattr(sim.executor.phases, "_idle", lambda run, attempt: None)
    assert fingerprint(spec, method, seed) == fast


def plain_push(world: World, i: int, push: Push) -> None:
    world.drive(i, *push.velocity(world, i), push.effort)


def plain_travel(world: World, i: int, travel: Travel) -> bool:
    return world.drive(i, *travel.velocity(world, i), travel.effort)


@pytest.mark.parametrize(
    ("spec", "method", "seed", "failures"),
    [("seven_robots.toml", "reputation", 0, True), ("box_pushing.toml", "sequence", 0, False)],
)
def test_pushes_driven_in_one_and_quiet_pushes_passed_over_change_no_run(
    spec: str, method: str, seed: int, failures: bool, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The pushing and travelling robots driven by drive_push and drive_travel and
    the pushes' steps written out give the same trace, times, attempts and final
    reputations as the behaviours' velocity with World.drive at every step and every
    push advanced (box_pushing without its automata, which would advance its pushes
    the plain way: two of its pushes stall)."""
    mission = dataclasses.replace(load_mission(SPECS / spec), task=None)
    pushed: list[int] = []

    def counted(world: World, i: int, push: Push) -> None:
        pushed.append(i)
        drive_push(world, i, push)

    def run() -> tuple[object, ...]:
        r = simulate(mission, method=method, seed=seed, failures=failures)
        attempts = [(a.task, a.team, a.result, a.ended) for a in r.attempts]
        return (r.trace, r.completion_time, attempts, r.state.omega.tolist())

    monkeypatch.setattr(sim.executor.stepping, "drive_push", counted)
    fast = run()
    assert len(pushed) > 1000  # the written-out drive was taken
    monkeypatch.setattr(sim.executor.stepping, "drive_push", plain_push)
    monkeypatch.setattr(sim.executor.stepping, "drive_travel", plain_travel)
    monkeypatch.setattr(sim.executor.stepping, "QUIET_PUSHES", False)
    assert run() == fast


def test_drive_push_writes_what_push_velocity_and_drive_write() -> None:
    """A robot off its lateral offset leaning into a box, then broken down: drive_push
    and Push.velocity with World.drive command the same velocities and forces."""
    settings = SimSettings()
    robots = [RobotSpec(name="A", thrust=4.0, speed=0.3)]
    layout = make_layout(robots, [BoxSpec(name="D", need=1.0)], [5.0], settings)
    worlds = [World(layout, [4.0], [0.3], [1.0], settings) for _ in range(2)]
    x, y = layout.spots[0]
    pushes = [Push(layout, 0, 0.05, 0.25, lean=0.05) for _ in worlds]
    for world in worlds:
        world.place_box(0, (x, y))
        world.teleport(0, (x - layout.box_size / 2 - settings.robot_radius - 0.01, y - 0.1))
    writes: list[list[tuple[float, float, float]]] = [[], []]
    for step in range(200):
        for push in pushes:
            push.dead = step >= 150
        drive_push(worlds[0], 0, pushes[0])
        plain_push(worlds[1], 0, pushes[1])
        for world, log in zip(worlds, writes, strict=True):
            world.step()
            log.append((*world.command[0], world.force[0]))
    assert writes[0] == writes[1]
    assert len({w[1] for w in writes[0]}) > 10  # the lateral correction was at work
    assert len({w[2] for w in writes[0]}) > 10  # and the force followed the line


def test_drive_travel_writes_what_travel_velocity_and_drive_write() -> None:
    """A robot travelling through waypoints onto its place: drive_travel and
    Travel.velocity with World.drive make the same writes, the same answers and the
    same progress along the waypoints."""
    settings = SimSettings()
    worlds = [two_robots(settings) for _ in range(2)]
    points = [(1.0, 1.0), (2.0, 1.2), (2.5, 0.4)]
    travels = [Travel(list(points), 0.3, 0.1) for _ in worlds]
    log: list[list[tuple[object, ...]]] = [[], []]
    for _ in range(400):
        answers = (drive_travel(worlds[0], 0, travels[0]), plain_travel(worlds[1], 0, travels[1]))
        for world, travel, answer, entries in zip(worlds, travels, answers, log, strict=True):
            world.step()
            entries.append((answer, *world.command[0], world.force[0], travel.k, travel.ahead))
    assert log[0] == log[1]
    assert travels[0].arrived and travels[0].k == 2
    assert {entry[0] for entry in log[0]} == {True, False}  # cruising, and not


def test_the_attempts_look_ahead_changes_no_run(monkeypatch: pytest.MonkeyPatch) -> None:
    """The step loop passing over the travelling attempts it found idle (until the
    bodies' order changes, an attempt begins or ends, a touch or housekeeping) and
    the step loop looking at every attempt at every step run alike."""
    mission = load_mission(SPECS / "seven_robots.toml")
    look_ahead = sim.executor.stepping._look_ahead
    passed: list[int] = []

    def counted(run: RunState) -> None:
        look_ahead(run)
        passed.append(len(run.work.attempts) - len(run.work.awake))

    def every_step(run: RunState) -> None:
        look_ahead(run)
        work = run.work
        work.awake = list(work.attempts)
        work.awake_at = list(range(len(work.attempts)))
        work.awake_until = run.clock.step_count + 1

    def run() -> tuple[object, ...]:
        r = simulate(mission, method="reputation", seed=1)
        return (r.trace, r.completion_time, [(a.task, a.team, a.ended) for a in r.attempts])

    monkeypatch.setattr(sim.executor.stepping, "_look_ahead", counted)
    fast = run()
    assert sum(passed) > 100  # idle attempts were passed over
    monkeypatch.setattr(sim.executor.stepping, "_look_ahead", every_step)
    assert run() == fast


def test_docking_asks_the_contacts_only_near_the_box(monkeypatch: pytest.MonkeyPatch) -> None:
    """Asked at every step of docking, the solver's contacts never hold a robot
    TOUCH_GAP or farther from its box; and a run that asks them at every step of
    docking and one that asks them only nearer the box are the same."""
    asked: list[tuple[float, bool]] = []
    touching = World.touching

    def recorded(self: World, i: int, k: int) -> bool:
        asked.append((self.gap(i, k), touching(self, i, k)))
        return asked[-1][1]

    monkeypatch.setattr(World, "touching", recorded)
    fast = fingerprint("seven_robots.toml", "reputation", 0)
    near = len(asked)
    asked.clear()
    monkeypatch.setattr(sim.physics.behaviours, "TOUCH_GAP", math.inf)
    assert fingerprint("seven_robots.toml", "reputation", 0) == fast
    assert len(asked) > 5 * near  # the shortcut was taken
    assert any(touched for _, touched in asked)
    assert not any(touched for gap, touched in asked if gap >= TOUCH_GAP)


def test_the_driven_robots_are_the_movers_that_do_not_coast(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """After every step of a run, Motion.driven is exactly the movers that do not
    coast, with robots starting, stopping, coasting and being woken on the way."""
    after_step = sim.executor.stepping.after_step
    seen = {"steps": 0, "coasting": 0, "driven": 0}

    def checked(run: RunState) -> None:
        after_step(run)
        motion = run.motion
        assert motion.driven == motion.movers - motion.coasting
        assert motion.coasting <= motion.movers
        seen["steps"] += 1
        seen["coasting"] += bool(motion.coasting)
        seen["driven"] += bool(motion.driven)

    monkeypatch.setattr(sim.executor.executor, "after_step", checked)
    simulate(load_mission(SPECS / "seven_robots.toml"), method="reputation", seed=0)
    assert seen["steps"] > 1000
    assert seen["coasting"] > 100 and seen["driven"] > 100  # both kinds were there
