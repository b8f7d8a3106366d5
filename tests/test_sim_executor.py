"""sim.executor.executor through sim.simulate: breakdowns, deadlines, forwards, lanes, the ledger,
bad input.  Small missions written inline; each runs in well under a second."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from ltlkit.errors import LtlkitError, SpecError
from ltlkit.spec import load_mission, parse_mission
from reputation.ledger import Ledger
from sim import SimSettings, simulate

SPECS = Path(__file__).resolve().parents[1] / "specs"


def mission(robots: str, boxes: str, extra: str = "") -> object:
    return parse_mission(f'name = "t"\n{extra}\n{robots}\n{boxes}', file="t.toml")


TWO = """
[[robots]]
name = "A"
thrust = 3.0
speed = 0.2
reliability = 0.0
reputation = 0.9
[[robots]]
name = "B"
thrust = 3.0
speed = 0.2
reliability = 1.0
reputation = 0.5
"""
ONE_BOX = """
[[boxes]]
name = "X"
need = 1.0
distance = 1.0
"""


def test_a_broken_down_robot_is_forwarded_and_rated_down() -> None:
    """A never holds (reliability 0): it breaks down somewhere on the way, the box
    stalls, B (the allocating robot here) forwards X to itself and delivers it; A is
    rated a failure (DRM −0.05, §4.1)."""
    m = mission(TWO, ONE_BOX, '[allocation]\nmethod = "sequence"\nallocator = "B"\n')
    r = simulate(m, seed=3)
    assert [(a.team, a.result, a.broken) for a in r.attempts] == [
        (("A",), "broke down", ("A",)),
        (("B",), "delivered", ()),
    ]
    assert r.completed and r.failures == 1 and r.reallocations == 1
    assert r.events().count("FWD") == 1
    b, a = r.state.robots.index("B"), r.state.robots.index("A")
    assert r.state.drm[b, a] == pytest.approx(0.5 - 0.05)
    assert r.robots[0].breakdowns == 1 and r.robots[1].successes == 1


def test_without_failures_nobody_breaks_down() -> None:
    m = mission(TWO, ONE_BOX, '[allocation]\nmethod = "sequence"\n')
    r = simulate(m, seed=3, failures=False)
    assert [a.result for a in r.attempts] == ["delivered"]


def test_breakdowns_come_from_the_seed_alone() -> None:
    m = load_mission(SPECS / "three_robots.toml")
    first = [simulate(m, seed=s).trace for s in (4, 5)]
    assert simulate(m, seed=4).trace == first[0]
    assert first[0] != first[1]


def test_an_overdue_task_is_withdrawn_and_finally_given_up() -> None:
    """The window of Table 2, r_e = r_b + window with r_b the pick-up: 3 m at 0.2 m/s
    take 15 s, more than three windows of 1 s, so every attempt is withdrawn at its
    deadline and the task reallocated, until the attempts run out."""
    box = ONE_BOX.replace("distance = 1.0", "distance = 3.0")
    extra = (
        '[allocation]\nmethod = "reputation"\nwindow = 1.0\n'
        "[simulation]\nmax_attempts = 3\nfailures = false\n"
    )
    r = simulate(mission(TWO, box, extra), seed=0)
    assert [a.result for a in r.attempts] == ["overdue"] * 3
    for a in r.attempts:
        assert a.ended - a.pushing == pytest.approx(1.0, abs=0.06)
    assert r.undone == ("X",) and not r.completed and math.isinf(r.completion_time)
    assert r.reallocations == 2 and r.events()[-1] == "r"
    # A (highest Ω) allocates: the attempts alternate A, B, A (away from the team that
    # failed); A rates B's overdue attempt a failure, and B (A's successor) rates A's
    # two solo attempts (reputation.observers)
    assert [a.team for a in r.attempts] == [("A",), ("B",), ("A",)]
    assert r.state.rounds == 3 and r.state.drm[0, 1] == pytest.approx(0.5 - 0.05)
    assert r.state.drm[1, 0] == pytest.approx(0.5 - 2 * 0.05)


def test_an_explicit_window_is_a_deadline_from_the_mission_start() -> None:
    box = '[[boxes]]\nname = "X"\nneed = 1.0\ndistance = 1.0\nwindow = [0.0, 3.0]\n'
    extra = "[simulation]\nmax_attempts = 1\nfailures = false\n"
    r = simulate(mission(TWO, box, extra), seed=0)
    (attempt,) = r.attempts
    assert attempt.result == "overdue" and attempt.ended == pytest.approx(3.0, abs=0.06)


def test_a_box_no_coalition_can_move_stays_undone() -> None:
    box = '[[boxes]]\nname = "X"\nneed = 100.0\n'
    r = simulate(mission(TWO, box), seed=0)
    assert r.undone == ("X",) and r.plan.unassigned == ("X",)
    assert r.attempts == () and r.events() == ("r",) and not r.completed


def test_a_robot_that_cannot_move_its_box_forwards_it_at_planning_time() -> None:
    """Sequence allocation asks A for a 4 N box it cannot move alone (3 N): A
    forwards it to the coalition A + B, and the pair delivers it."""
    box = '[[boxes]]\nname = "X"\nneed = 4.0\ndistance = 0.5\n'
    m = mission(TWO, box, '[allocation]\nmethod = "sequence"\n[simulation]\nfailures = false\n')
    r = simulate(m, seed=0)
    assert r.plan.assignments[0].delegated_from == "A"
    assert r.events()[:3] == ("FWD", "h1", "h2")
    assert "AB to X" in r.events() and "AB on X" in r.events() and "X to 3" in r.events()
    assert r.completed


def test_more_boxes_than_lanes_are_put_down_as_lanes_clear() -> None:
    boxes = "".join(f'[[boxes]]\nname = "B{k}"\nneed = 1.0\ndistance = 0.5\n' for k in range(5))
    m = mission(
        TWO.replace("reliability = 0.0", "reliability = 1.0"),
        boxes,
        "[simulation]\nlanes = 2\n",
    )
    r = simulate(m, method="simultaneous", seed=0)
    assert r.completed and r.successes == 5 and r.undone == ()
    delivered = [e for e in r.events() if e.endswith(" to 3")]
    assert sorted(delivered) == [f"B{k} to 3" for k in range(5)]
    assert r.layout.lane_of == (0, 1, 0, 1, 0)


def test_the_ledger_records_every_round(tmp_path: Path) -> None:
    m = load_mission(SPECS / "three_robots.toml")
    with Ledger(tmp_path / "l.sqlite") as ledger:
        r = simulate(m, seed=1, ledger=ledger)
        rows = ledger.outcomes()
        stored = ledger.load_state()
    assert rows and len({row.round for row in rows}) == r.state.rounds
    assert stored is not None and np.array_equal(stored.drm, r.state.drm)


def test_a_run_starts_from_the_given_state_and_its_clock() -> None:
    m = load_mission(SPECS / "three_robots.toml")
    first = simulate(m, seed=2)
    second = simulate(m, seed=2, state=first.state)
    # the second run's outcomes are timed after the first's: its time 0 is the clock
    assert first.state.clock <= first.end_time < second.state.clock
    assert second.state.rounds > first.state.rounds


def test_seven_robots_deliver_all_fourteen_boxes() -> None:
    r = simulate(load_mission(SPECS / "seven_robots.toml"), method="auction", seed=0)
    assert r.completed and r.successes == 14 and r.monitor is None and r.accepted is None
    assert r.completion_time > r.last_delivery > 0


def test_bad_input_is_an_error_that_names_the_key(tmp_path: Path) -> None:
    m = mission(TWO, ONE_BOX, "[simulation]\ndt = 0.05\nstal_time = 2.0\n")
    with pytest.raises(SpecError, match="unknown key 'stal_time'") as info:
        simulate(m)
    assert info.value.line == 4 and info.value.key == "simulation.stal_time"
    with pytest.raises(SpecError, match="opening"):
        simulate(mission(TWO, ONE_BOX, '[simulation]\nopening = "first"\n'))
    with pytest.raises(SpecError, match="unknown allocation method"):
        simulate(mission(TWO, ONE_BOX), method="fastest")
    with pytest.raises(SpecError, match="bid matrix"):
        simulate(mission(TWO, ONE_BOX), method="auction")
    with pytest.raises(LtlkitError, match="does not decompose"):
        simulate(load_mission(SPECS / "exclusive_push.toml"))
    with pytest.raises(SpecError):
        SimSettings(dt=-1.0)


def test_a_robot_waits_for_its_box_outside_the_lane() -> None:
    """One lane, a long push then a short one: the robot given the second box waits
    at the lane's entrance, not where its box will be put down, which is in the way of
    the first box."""
    boxes = (
        '[[boxes]]\nname = "Far"\nneed = 1.0\ndistance = 1.0\n'
        '[[boxes]]\nname = "Near"\nneed = 1.0\ndistance = 0.3\n'
    )
    m = mission(TWO, boxes, "[simulation]\nlanes = 1\nfailures = false\n")
    r = simulate(m, method="simultaneous", seed=0, frame_interval=0.5)
    assert [(a.task, a.team, a.result) for a in r.attempts] == [
        ("Far", ("A",), "delivered"),
        ("Near", ("B",), "delivered"),
    ]
    at = {e: t for t, e in r.trace}
    assert at["Far to 3"] < at["B to Near"]
    waiting = [f.robots[1] for f in r.frames if f.time < at["Far to 3"]]
    assert max(x for x, _ in waiting) < r.layout.entry_x + 0.02
