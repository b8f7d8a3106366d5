"""The robots act on their subtasks, so a verified mission is accepted by construction.

Random decomposable box-pushing missions (2-5 robots, each owning some boxes; tasks
of orders ``F(a & F b)``, choices ``F a | F b``, coverage ``F a & F b`` and a
rendezvous, a box that needs a coalition of two robots whose events both hold), run
with failures on: every completed run's trace is accepted by A_S and by every P_i,
and nearly every run completes.  A run that cannot complete says why and is never
reported as a rejected trace.  docs/simulation.md, "Gating".
"""

from __future__ import annotations

import math
import random
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.cli import main
from ltlkit.decomposition import DecompositionReport, decompose
from ltlkit.spec import Mission, parse_mission
from sim import simulate
from sim.executor.monitor import check_trace, task_monitor, task_of
from sim.report import format_summary

SPECS = Path(__file__).resolve().parents[1] / "specs"
METHODS = ("reputation", "greedy", "sequence", "random")
RUNS = 200


def _q(event: str) -> str:
    return f'"{event}"'


def _formula(rng: random.Random, owned: dict[str, list[str]], rendezvous: str | None) -> str:
    """One to three patterns over the boxes' deliveries, orders within one robot's
    boxes (an order across robots does not decompose), and the rendezvous."""
    parts = []
    robots = [r for r, boxes in owned.items() if boxes]
    for _ in range(rng.randint(1, 3)):
        kind = rng.choice(("order", "choice", "coverage"))
        robot = rng.choice(robots)
        boxes = owned[robot]
        if kind == "order" and len(boxes) >= 2:
            a, b = rng.sample(boxes, 2)
            parts.append(f"F({_q(a + ' to 3')} & F {_q(b + ' to 3')})")
            continue
        every = [b for r in robots for b in owned[r]]
        a, b = rng.sample(every, 2) if len(every) >= 2 else (every[0], every[0])
        op = " | " if kind == "choice" else " & "
        parts.append(f"(F {_q(a + ' to 3')}{op}F {_q(b + ' to 3')})")
    if rendezvous is not None:
        parts.append(f"F {_q(rendezvous + ' to 3')}")
    return " & ".join(parts)


def random_mission(seed: int) -> Mission:
    """A box-pushing mission of 2-5 robots (5 N, 0.5 m/s, reliability 0.6-0.95), each
    owning one or two boxes (1-3 N), perhaps a rendezvous box of 7 N for two of them."""
    rng = random.Random(f"guarantee:{seed}")
    n = rng.randint(2, 5)
    names = [f"R{i + 1}" for i in range(n)]
    owned: dict[str, list[str]] = {r: [] for r in names}
    events: dict[str, list[str]] = {r: [] for r in names}
    boxes: list[tuple[str, float]] = []
    for r in names:
        for _ in range(rng.randint(1, 2)):
            b = f"D{len(boxes) + 1}"
            boxes.append((b, rng.choice((1.0, 2.0, 3.0))))
            owned[r].append(b)
            events[r] += [f"{r} to {b}", f"{r} on {b}", f"{b} to 3"]
    rendezvous = None
    if rng.random() < 0.5:
        pair = sorted(rng.sample(range(n), 2))
        team = "".join(names[i] for i in pair)
        rendezvous = f"D{len(boxes) + 1}"
        boxes.append((rendezvous, 7.0))
        for i in pair:
            events[names[i]] += [f"{team} to {rendezvous}", f"{team} on {rendezvous}",
                                 f"{rendezvous} to 3"]  # fmt: skip
    lines = [f'name = "guarantee-{seed}"', "[allocation]", "distance = 2.0", "window = 60.0"]
    for r in names:
        lines += [
            "[[robots]]",
            f'name = "{r}"',
            "thrust = 5.0",
            "speed = 0.5",
            f"reliability = {rng.choice((0.6, 0.75, 0.9, 0.95))}",
            f"reputation = {rng.choice((0.5, 0.6, 0.7, 0.8))}",
            'group = "G"',
            "events = [" + ", ".join(_q(e) for e in events[r]) + "]",
        ]
    for b, need in boxes:
        lines += ["[[boxes]]", f'name = "{b}"', f"need = {need}"]
    lines += ["[task]", f"formula = '{_formula(rng, owned, rendezvous)}'"]
    return parse_mission("\n".join(lines) + "\n")


def decomposable_missions(count: int) -> list[tuple[Mission, DecompositionReport]]:
    """The first ``count`` random missions that decompose, with their reports."""
    out: list[tuple[Mission, DecompositionReport]] = []
    seed = 0
    while len(out) < count:
        mission = random_mission(seed)
        seed += 1
        found = task_of(mission)
        assert found is not None
        report = decompose(found[0], found[1], agents=mission.robot_names())
        if report.decomposable:
            out.append((mission, report))
    return out


@pytest.fixture(scope="module")
def runs():
    missions = decomposable_missions(RUNS // 4)
    out = []
    for k in range(RUNS):
        mission, report = missions[k // 4]
        method = METHODS[k % 4]
        result = simulate(mission, method=method, seed=k, failures=True, check=report)
        out.append((mission, report, method, result))
    return out


def test_the_missions_are_varied(runs) -> None:
    sizes = {len(m.robots) for m, *_ in runs}
    assert sizes == {2, 3, 4, 5}
    assert any(any(len(r.events or ()) > 6 for r in m.robots) for m, *_ in runs)  # rendezvous
    assert any(a.result == "broke down" for *_, r in runs for a in r.attempts)


def test_every_completed_run_is_accepted_by_A_S_and_every_P_i(runs) -> None:
    for mission, report, method, result in runs:
        if not result.completed:
            continue
        assert result.accepted, (mission.name, method, result.monitor.text())
        monitor = task_monitor(mission, report)
        assert monitor is not None
        again = check_trace(monitor, result.trace)  # independently of the run's monitor
        assert again.accepted and all(v.accepted for v in again.robots)


def test_nearly_every_run_completes(runs) -> None:
    done = sum(r.completed for *_, r in runs)
    assert done >= 0.99 * len(runs), [
        (m.name, method, r.reason) for m, _, method, r in runs if not r.completed
    ]


def test_no_run_is_rejected(runs) -> None:
    for mission, _, method, result in runs:
        assert result.monitor is not None
        assert result.monitor.first_rejection is None, (mission.name, method)
        if not result.completed:
            assert result.reason


NO_WAY = """
name = "no-way"
[simulation]
max_attempts = 3
[[robots]]
name = "R1"
thrust = 5.0
reliability = 0.0
events = ["R1R2 to D1", "R1R2 on D1", "D1 to 3", "R1 to D2", "R1 on D2", "D2 to 3"]
[[robots]]
name = "R2"
thrust = 5.0
reliability = 0.0
events = ["R1R2 to D1", "R1R2 on D1", "D1 to 3"]
[[boxes]]
name = "D1"
need = 11.0
[[boxes]]
name = "D2"
need = 1.0
[task]
formula = 'F "D1 to 3" & F "D2 to 3"'
"""


def test_a_run_that_cannot_complete_says_why_and_is_not_rejected(tmp_path: Path, capsys) -> None:
    """D1 needs more than both robots give (5 + 5 N < 11 N): no team can push it, it is
    given up, and R1's and R2's tasks cannot be done without it.  (Robots that break
    down at every push still move a box part of the way each time, and finish it.)"""
    result = simulate(parse_mission(NO_WAY), seed=0, failures=True)
    assert not result.completed and "D1" in result.undone
    assert result.reason is not None and "D1 was given up" in result.reason
    assert result.monitor is not None and result.monitor.first_rejection is None
    text = format_summary(result)
    assert "DID NOT COMPLETE" in text and "D1 was given up (no robot or coalition" in text
    assert "monitor: trace incomplete (the run did not complete)" in text
    assert "REJECTED" not in text and "NOT accepted" not in text
    spec = tmp_path / "no_way.toml"
    spec.write_text(NO_WAY)
    assert main(["simulate", str(spec), "--failures"]) == 1
    out = capsys.readouterr().out
    assert "DID NOT COMPLETE" in out and "REJECTED" not in out


@pytest.mark.parametrize("spec", ["two_robots_order.toml", "two_robots_order_d1_first.toml"])
def test_the_order_within_one_robot_is_kept_whatever_the_allocation_lists_first(spec) -> None:
    mission = parse_mission((SPECS / spec).read_text())
    result = simulate(mission, seed=0)
    assert result.completed and result.accepted, result.monitor
    events = result.events()
    assert events.index("D1 to 3") < events.index("D2 to 3")
    assert result.monitor is not None and "h1" in result.monitor.left_out


@pytest.mark.parametrize("spec", ["two_robots_order.toml", "two_robots_order_d1_first.toml"])
def test_the_order_holds_with_failures_over_many_seeds(spec) -> None:
    text = (SPECS / spec).read_text().replace("speed = 0.5\n", "speed = 0.5\nreliability = 0.6\n")
    mission = parse_mission(text)
    for seed in range(12):
        method = METHODS[seed % 4]
        result = simulate(mission, seed=seed, failures=True, method=method)
        assert result.completed and result.accepted, (seed, method, result.reason)


# ---------------------------------------------------------------- the learning mission

COALITION = SPECS / "learning_one_coalition.toml"


def test_the_greedy_round_that_stalled_on_the_coalition_box_completes() -> None:
    """Five robots in two groups, box 07 for a coalition: in greedy run 53 of the
    learning experiment (round 0, seed 530000) 07 sat 19 cm off its lane 9 cm before
    x3; pushed towards its lane at 29° the team slid off its rear face, R3 ended up in
    front of the box and, going back through it, held it against every later push:
    the round stopped at the time limit.  Pushes now turn at most 15° and a robot in
    front of a box goes around it."""
    from sim.experiments.learning import LearningParams, run_learning_one

    result = simulate(COALITION, method="greedy", seed=530000)
    assert result.completed, result.reason
    assert result.tasks[6].team and len(result.tasks[6].team) == 2
    run = run_learning_one(
        LearningParams(spec_text=COALITION.read_text(), spec_file=str(COALITION),
                       label="greedy", seed=53, rounds=1)  # fmt: skip
    )
    assert all(r.completion_time < float("inf") for r in run.rounds)


def test_a_robot_that_pushes_its_own_box_away_goes_around_it() -> None:
    """Run 1000 of the learning experiment with ``random``, round 9 (seed 10000008):
    R4, coming back from area 3 for box 06, caught the box's corner, turned it and
    pushed it ahead of itself away from area 3 while chasing its place behind it (the
    place follows the box): 120 m off by the time limit, every later member stuck the
    same way, and the round did not complete.  A member that stands in front of its
    own box once the box has moved now goes around it."""
    from sim.experiments.learning import LearningParams, run_learning_one

    spec = SPECS / "learning.toml"
    run = run_learning_one(
        LearningParams(spec_text=spec.read_text(), spec_file=str(spec),
                       label="random", seed=1000, rounds=9)  # fmt: skip
    )
    assert all(r.completion_time < float("inf") for r in run.rounds)


def test_a_turned_coalition_box_is_pushed_face_on_and_delivered() -> None:
    """Run 1003 of the coalition mission's learning experiment with ``oracle``, round 2
    (seed 10030001): box 05 (7 N, two robots of 5 N) was left turned by 28° 1 m short
    of x3, and every later team pushed it across a slanted face, slid off and stalled,
    50 times, until the box was given up.  A box turned more than 20° from its push is
    now pushed along its face's normal."""
    from sim.experiments.learning import LearningParams, run_learning_one

    spec = SPECS / "learning_coalitions.toml"
    run = run_learning_one(
        LearningParams(spec_text=spec.read_text(), spec_file=str(spec),
                       label="oracle", seed=1003, rounds=2)  # fmt: skip
    )
    assert all(r.completion_time < float("inf") for r in run.rounds)


@settings(max_examples=settings().max_examples // 2)
@given(
    st.floats(-math.pi, math.pi),
    st.floats(-math.radians(15.0), math.radians(15.0)),
)
def test_a_push_is_the_aim_or_the_nearest_face_normal(angle: float, heading: float) -> None:
    from sim.physics.behaviours import FACE_ON, face_on

    ux, uy = math.cos(heading), math.sin(heading)
    vx, vy = face_on(ux, uy, angle)
    assert math.hypot(vx, vy) == pytest.approx(1.0)
    normals = [(math.cos(angle + k * math.pi / 2), math.sin(angle + k * math.pi / 2))
               for k in range(4)]  # fmt: skip
    best = max(ux * nx + uy * ny for nx, ny in normals)
    if best >= FACE_ON:
        assert (vx, vy) == (ux, uy)  # close enough to a face: the aim, unchanged
    else:
        assert ux * vx + uy * vy == pytest.approx(best)  # the nearest face's normal
        assert any(math.isclose(vx, nx, abs_tol=1e-12) and math.isclose(vy, ny, abs_tol=1e-12)
                   for nx, ny in normals)  # fmt: skip


def test_a_push_turns_at_most_15_degrees_towards_its_lane() -> None:
    import math

    from sim.physics.behaviours import aim

    dx, dy = aim(21.035, 0.939, 21.375, 1.125)  # the box of the round above
    assert math.degrees(math.atan2(dy, dx)) == pytest.approx(15.0)
    assert aim(1.0, 1.1, 21.375, 1.125) == (20.375, 1.125 - 1.1)  # far away: unchanged


class _World:
    present = [True]

    def __init__(self, robot: tuple[float, float], box: tuple[float, float]) -> None:
        self.robot, self.box = robot, box

    def robot_position(self, i: int) -> tuple[float, float]:
        return self.robot

    def box_position(self, k: int) -> tuple[float, float]:
        return self.box


def test_a_robot_in_front_of_a_box_goes_around_it() -> None:
    from sim.physics.layout import make_layout
    from sim.physics.routes import route
    from sim.settings import SimSettings

    mission = parse_mission((SPECS / "two_robots_order.toml").read_text())
    layout = make_layout(mission.robots, mission.boxes, [1.0, 1.0, 1.0], SimSettings())
    bx, by = layout.x3 - 0.09, layout.lanes[0]
    world = _World((bx + 0.175, by), (bx, by))
    points = route(layout, world, 0, layout.homes[0], lane=None)  # type: ignore[arg-type]
    half = layout.box_size / 2 + layout.robot_radius
    x, y = world.robot
    for px, py in points[:2]:  # sideways, then back past the rear face, clear of the box
        assert abs(py - by) > half
        for t in (0.25, 0.5, 0.75, 1.0):
            qx, qy = x + t * (px - x), y + t * (py - y)
            assert abs(qx - bx) >= half - 1e-9 or abs(qy - by) >= half - 1e-9
        x, y = px, py
    assert points[1][0] < bx - layout.box_size / 2
    world = _World((bx - 0.3, by), (bx, by))  # behind it: the layout's way
    assert route(layout, world, 0, layout.homes[0], lane=None) == layout.route(  # type: ignore[arg-type]
        (bx - 0.3, by), layout.homes[0], lane=None
    )


# ---------------------------------------------------------------- a push waits at the line

_P1 = {("0", "R1 to D1"): "1", ("1", "R1 on D1"): "2", ("0", "D2 to 3"): "a",
       ("a", "R1 to D1"): "b", ("b", "R1 on D1"): "c", ("1", "D2 to 3"): "b",
       ("2", "D2 to 3"): "c", ("c", "D1 to 3"): "done"}  # fmt: skip
_P2 = {("0", "R2 to D2"): "1", ("1", "R2 on D2"): "2", ("2", "D2 to 3"): "done"}


def _composition() -> str:
    """A_S = P1 ‖ P2 as [task.automaton] rows: R1 goes to D1 and pushes whenever it
    likes, but delivers D1 only after D2 (its E_1 holds ``D2 to 3``)."""
    own1, own2 = {e for _, e in _P1}, {e for _, e in _P2}
    rows, todo, seen = [], [("0", "0")], {("0", "0")}
    while todo:
        s1, s2 = todo.pop()
        for e in sorted(own1 | own2):
            n1 = _P1.get((s1, e)) if e in own1 else s1
            n2 = _P2.get((s2, e)) if e in own2 else s2
            if n1 is None or n2 is None:
                continue
            rows.append(f'["{s1}.{s2}", "{e}", "{n1}.{n2}"],')
            if (n1, n2) not in seen:
                seen.add((n1, n2))
                todo.append((n1, n2))
    return "\n".join(rows)


def test_a_push_whose_delivery_is_not_allowed_yet_waits_short_of_the_line() -> None:
    """R1 pushes D1 (0.5 m) long before the slow R2 delivers D2; R1's automaton allows
    ``D1 to 3`` only after ``D2 to 3``, so the push stops short of x3, waits (no stall)
    and leans in again once D2 is in."""
    spec = f"""
name = "hold"
[simulation]
opening = "homologous"
failures = false
[[robots]]
name = "R1"
thrust = 5.0
speed = 0.5
events = ["R1 to D1", "R1 on D1", "D1 to 3", "D2 to 3"]
[[robots]]
name = "R2"
thrust = 5.0
speed = 0.1
events = ["R2 to D2", "R2 on D2", "D2 to 3"]
[[boxes]]
name = "D1"
need = 1.0
distance = 0.5
[[boxes]]
name = "D2"
need = 1.0
distance = 2.0
[task.automaton]
initial = "0.0"
marked = ["done.done"]
transitions = [
{_composition()}
]
"""
    result = simulate(parse_mission(spec), seed=0)
    assert result.completed and result.accepted, result.reason
    at = {e: t for t, e in result.trace}
    assert at["R1 on D1"] + 10.0 < at["D2 to 3"] < at["D1 to 3"]
    assert [a.result for a in result.attempts] == ["delivered", "delivered"]
