"""Recurrence groups of a global task executed in pymunk (docs/navigation.md,
"Recurrence groups"): the lasso driven for ``turns`` turns, the trace checked against
A_S on lasso semantics, replans from the robot's A_S state."""

from __future__ import annotations

import pytest

from ltlkit.ltl.parser import parse
from ltlkit.planning.mission import plan
from ltlkit.spec import parse_mission
from ltlkit.translation.task import task_automaton
from sim.navigation.cli import run_mission
from sim.navigation.monitor import check_recurrence

PATROL = """
name = "patrol-events"

[[robots]]
name = "R1"
start = "r0c0"

[task]
formula = 'GF "R1 at r2c2" & GF "R1 at r0c3"'

[workspace]

[workspace.grid]
rows = 3
columns = 4
cell = 1.5
"""


@pytest.mark.parametrize("turns", [1, 3])
def test_a_recurrence_group_is_driven_for_its_turns_and_accepted(turns: int) -> None:
    _, result = run_mission(parse_mission(PATROL), turns=turns)
    assert result.completed, result.reason
    assert result.accepted, result.verdict
    run = result.robot("R1")
    assert run.turns == turns
    visits = [e.event for e in result.events]
    assert visits.count("R1 at r2c2") >= turns and visits.count("R1 at r0c3") >= turns


def test_a_recurrence_group_replans_after_failures_and_stays_accepted() -> None:
    text = PATROL + "\n[simulation]\nblock_rate = 0.15\nrepair_time = 1.0\n"
    replans = 0
    for seed in range(4):
        _, result = run_mission(parse_mission(text), seed=seed, failures=True)
        assert result.completed and result.accepted, (seed, result.reason, result.verdict)
        replans += result.robot("R1").count("replan")
    assert replans > 0


TWO_PATROLS = PATROL.replace(
    """[task]""",
    """[[robots]]
name = "R2"
start = "r2c3"

[task]""",
).replace(
    """formula = 'GF "R1 at r2c2" & GF "R1 at r0c3"'""",
    """formula = 'GF "R1 at r2c2" & GF "R1 at r0c3" & GF "R2 at r2c0" & GF "R2 at r0c1"'""",
)


@pytest.mark.parametrize("failures", [False, True])
def test_two_robots_patrol_as_two_groups_and_are_accepted(failures: bool) -> None:
    for seed in range(3 if failures else 1):
        mission = parse_mission(TWO_PATROLS)
        plans, result = run_mission(mission, seed=seed, turns=2, failures=failures)
        assert sorted(plans.extra["groups"]) == [("R1",), ("R2",)]
        assert result.completed and result.accepted, (seed, result.reason, result.verdict)
        assert result.robot("R1").turns == 2 and result.robot("R2").turns == 2


def test_the_recurrence_check_wants_a_cycle_through_an_accepting_state() -> None:
    aut = task_automaton(parse('GF "R1 at a" & GF "R1 at b"'), ["R1 at a", "R1 at b"]).automaton
    a, b = "R1 at a", "R1 at b"
    ok, line = check_recurrence("A_S", aut, [(1.0, a), (2.0, b), (3.0, a), (4.0, b)])
    assert ok, line
    ok, line = check_recurrence("A_S", aut, [(1.0, a), (2.0, a), (3.0, a)])  # never b again
    assert not ok and "REJECTED" in line and "not an accepting state" in line
    ok, line = check_recurrence("A_S", aut, [(1.0, b), (2.0, a), (3.0, b)])
    assert ok and "the last 3 repeated" in line
    once = task_automaton(parse('F "R1 at b" & GF "R1 at a"'), [a, b]).automaton
    ok, line = check_recurrence("A_S", once, [(1.0, b)])  # accepting, but no cycle closed
    assert not ok and "before" in line, line
    ok, line = check_recurrence("A_S", once, [(1.0, b), (2.0, a)])
    assert ok, line


def test_the_plan_of_a_recurrence_group_is_the_lasso_driven() -> None:
    mission = parse_mission(PATROL)
    p = plan(mission).robots["R1"]
    _, result = run_mission(mission, turns=2)
    driven = [s.region for s in result.robot("R1").steps]
    assert set(p.suffix) <= set(driven)
