"""The monitor: traces against A_S (Figure 3, rebuilt) and the robots' P_i, step by step."""

from __future__ import annotations

from pathlib import Path

import pytest

from ltlkit.errors import LtlkitError
from ltlkit.spec import load_mission, parse_mission
from sim.executor.monitor import TaskMonitor, check_trace, task_monitor, task_of

SPECS = Path(__file__).resolve().parents[1] / "specs"

#: §4.1's story, one interleaving of it (the order of the spec's header).
STORY = (
    "h1", "h2", "h3",
    "R1 to D1", "R2 to D2", "R3 to D3",
    "R1 on D1", "R2 on D2", "R3 on D3",
    "FWD",
    "R2 to D1", "R1R3 to D2", "R2 on D1", "R1R3 on D2", "D1 to 3", "D2 to 3",
    "R3 to D3", "R3 on D3", "D3 to 3",
    "r",
)  # fmt: skip


TWO_ROBOTS = """
name = "two-robots"
[[robots]]
name = "R1"
thrust = 5.0
events = ["R1 to D1", "R1 on D1", "D1 to 3", "R1 to D2", "R1 on D2", "D2 to 3"]
[[robots]]
name = "R2"
thrust = 5.0
events = ["R2 to D3", "R2 on D3", "D3 to 3"]
[[boxes]]
name = "D1"
need = 1.0
[[boxes]]
name = "D2"
need = 1.0
[[boxes]]
name = "D3"
need = 1.0
[task]
formula = 'F("D1 to 3" & F"D2 to 3") & F "D3 to 3"'
"""


@pytest.fixture(scope="module")
def mission():
    return load_mission(SPECS / "box_pushing.toml")


def timed(events: tuple[str, ...]) -> list[tuple[float, str]]:
    return [(float(k), e) for k, e in enumerate(events)]


def fresh(mission) -> TaskMonitor:
    monitor = task_monitor(mission)
    assert monitor is not None
    return monitor


def test_the_story_is_accepted_by_A_S_and_every_P_i(mission) -> None:
    verdict = check_trace(fresh(mission), timed(STORY))
    assert verdict.accepted, verdict.text()
    assert verdict.task.steps == len(STORY) and verdict.task.state == "q8.8.11"
    steps = {v.name: v.steps for v in verdict.robots}
    assert steps == {"P(R1)": 8, "P(R2)": 8, "P(R3)": 11}


def test_an_event_out_of_order_is_rejected_with_the_event_and_the_state(mission) -> None:
    trace = list(STORY)
    trace[3], trace[6] = trace[6], trace[3]  # R1 pushes D1 before reaching it
    verdict = check_trace(fresh(mission), timed(tuple(trace)))
    assert not verdict.accepted
    r = verdict.task.rejection
    assert r is not None
    assert (r.index, r.event, r.time) == (3, "R1 on D1", 3.0)
    assert r.state == "q1.1.1"
    assert set(r.expected) == {"R1 to D1", "R2 to D2", "R3 to D3"}
    # R1's own subtask sees the same mistake; R2's and R3's do not
    by_robot = {v.name: v for v in verdict.robots}
    assert by_robot["P(R1)"].rejection is not None
    assert by_robot["P(R1)"].rejection.event == "R1 on D1"
    assert by_robot["P(R2)"].rejection is None
    who, first = verdict.first_rejection  # type: ignore[misc]
    assert who == "A_S" and first.event == "R1 on D1"
    assert "REJECTED" in verdict.text() and "'R1 on D1'" in verdict.text()


def test_an_event_outside_the_task_is_left_out_and_named(mission) -> None:
    """An event the task does not name is no task event: A_S leaves it out (as each
    P_i leaves out the events outside E_i) and the verdict says so."""
    trace = (*STORY[:10], "R3 broke down", *STORY[10:])
    verdict = check_trace(fresh(mission), timed(trace))
    assert verdict.accepted and verdict.task.rejection is None
    assert verdict.task.steps == len(STORY)
    assert verdict.left_out == ("R3 broke down",)
    assert "left out (not task events): R3 broke down" in verdict.text()


def test_the_paper_mission_checks_h_fwd_and_r_because_its_task_names_them(mission) -> None:
    trace = (*STORY[:-1], "h2", "r")  # a second h2: A_S names it, so it is checked
    verdict = check_trace(fresh(mission), timed(trace))
    assert verdict.task.rejection is not None and verdict.task.rejection.event == "h2"
    assert verdict.left_out == ()


def test_a_formula_task_leaves_out_the_simulator_s_own_events() -> None:
    mission = parse_mission(TWO_ROBOTS)
    trace = ("h1", "h2", "R1 to D1", "D1 to 3", "FWD", "D2 to 3", "D3 to 3", "r")
    verdict = check_trace(fresh(mission), timed(trace))
    assert verdict.accepted, verdict.text()
    assert verdict.left_out == ("h1", "h2", "FWD", "r")
    assert "left out (not task events): h1, h2, FWD, r" in verdict.text()


def test_a_second_forward_is_rejected(mission) -> None:
    trace = (*STORY[:11], "FWD", *STORY[11:])
    verdict = check_trace(fresh(mission), timed(trace))
    assert verdict.task.rejection is not None and verdict.task.rejection.event == "FWD"
    assert all(v.rejection is not None for v in verdict.robots)  # FWD is everybody's


def test_a_trace_that_stops_early_is_incomplete_not_rejected(mission) -> None:
    verdict = check_trace(fresh(mission), timed(STORY[:-1]))
    assert not verdict.accepted
    assert verdict.task.incomplete and verdict.task.rejection is None
    assert "INCOMPLETE" in verdict.task.text()


def test_a_robot_sees_only_its_own_events(mission) -> None:
    """Interleavings A_S allows are accepted in any order of the robots' private
    events: here R3's first three events come before anyone else's."""
    trace = ("h3", "R3 to D3", "R3 on D3", "h1", "h2", "R1 to D1", "R2 to D2",
             "R1 on D1", "R2 on D2", *STORY[9:])  # fmt: skip
    assert check_trace(fresh(mission), timed(trace)).accepted


def test_task_of_reads_the_explicit_automaton(mission) -> None:
    found = task_of(mission)
    assert found is not None
    automaton, sets = found
    assert automaton.num_states == 93 and automaton.is_deterministic
    assert sets[0] == ("h1", "R1 to D1", "R1 on D1", "FWD", "R1R3 to D2", "R1R3 on D2",
                       "D2 to 3", "r")  # fmt: skip


def test_a_mission_without_a_task_has_no_monitor() -> None:
    assert task_monitor(load_mission(SPECS / "seven_robots.toml")) is None


def test_a_task_that_does_not_decompose_cannot_be_monitored() -> None:
    with pytest.raises(LtlkitError, match="does not decompose"):
        task_monitor(load_mission(SPECS / "exclusive_push.toml"))
