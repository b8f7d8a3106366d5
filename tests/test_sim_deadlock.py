"""No deadlock, ever.

Scenario (c) with N = 9 used to deadlock under ``optimal`` (O8 queued before O2 on
S2, O8 behind O2 in the same lane).  Now a lane puts down the box the plan needs
first, a robot takes up only jobs whose box is in the world, a task not picked up
within its period is withdrawn (§3.2), and a circular wait is broken by reallocation,
as is a wait with no event for ``wait_limit``.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from ltlkit.spec import parse_mission
from reputation.allocators import METHODS
from sim import settings_from_mission, simulate
from sim.executor.jobs import BoxState
from sim.experiments.paper import build_mission

SPECS = Path(__file__).resolve().parents[1] / "specs"


@pytest.fixture(scope="module")
def nine():
    text = (SPECS / "three_robots_tasks.toml").read_text(encoding="utf-8")
    return build_mission(text, "three_robots_tasks.toml", 9)


@pytest.mark.parametrize("method", [m for m in METHODS if m != "auction"])
def test_scenario_c_with_nine_tasks_completes_under_every_method(nine, method: str) -> None:
    done = [simulate(nine, method=method, seed=s) for s in range(10)]
    assert [r.completed for r in done] == [True] * 10, [r.undone for r in done]


def test_a_lane_never_holds_a_robot_back(nine) -> None:
    """Even with the boxes put down in spec order (O8 behind O2, which S2 is to do
    after O8), a robot takes up only jobs whose box is in the world: no one takes O8
    up before O2 is delivered, nothing waits in a cycle, no deadlock needs breaking."""
    spec_order = replace(settings_from_mission(nine), placement="spec")
    for seed in range(3):
        r = simulate(nine, method="optimal", seed=seed, settings=spec_order)
        assert r.completed and r.deadlocks == 0
        at = {e: t for t, e in r.trace}
        assert all(a.dispatched >= at["O2 to 3"] for a in r.attempts if a.task == "O8")
        plan = r.plan.by_task
        assert plan["O8"].start < plan["O2"].start  # the plan wants O8 first: it waits


PAIRS = """name = "pairs"
[simulation]
failures = false
[[robots]]
name = "A"
thrust = 3.0
speed = 0.2
[[robots]]
name = "B"
thrust = 3.0
speed = 0.2
[[robots]]
name = "C"
thrust = 3.0
speed = 0.2
[[boxes]]
name = "X"
need = 4.0
distance = 0.3
[[boxes]]
name = "Y"
need = 4.0
distance = 0.3
[[boxes]]
name = "Z"
need = 4.0
distance = 0.3
"""


def test_a_circular_wait_is_broken_by_reallocation() -> None:
    """Three pairs in a ring: A waits for B on X, B for C on Y, C for A on Z (a state
    the dispatcher reaches only with unlucky timing, set up here by hand).  The
    executor finds the cycle, withdraws the job that comes last (Z) as a ``circular
    wait`` and reallocates it; every box is delivered."""
    from reputation.allocators import Assignment
    from sim.executor.attempts import join
    from sim.executor.executor import execute
    from sim.executor.forwarding import find_cycle
    from sim.executor.jobs import Source
    from sim.executor.work import drop_job, new_job, set_box
    from sim.runner import prepare

    run = prepare(parse_mission(PAIRS, file="pairs.toml"), method="simultaneous", seed=0)
    for job in list(run.work.jobs):
        drop_job(run, job)
    ring = {0: (0, 1), 1: (1, 2), 2: (2, 0)}  # box: team
    names, boxes, layout = run.setup.names, run.setup.box_names, run.setup.layout
    for k, team in ring.items():
        a = Assignment(task=boxes[k], robots=tuple(names[i] for i in team), start=0.0, end=1.5)
        new_job(run, k, team, 0.0, (1.0, 0.0, float(k)), None, Source.PLAN, a)
        run.world.place_box(k, layout.spots[k])
        set_box(run, k, BoxState.PRESENT)
    for k, (first, _) in ring.items():
        join(run, run.robots[first], run.work.box_jobs[k][0])
    assert find_cycle(run) is not None
    r = execute(run)
    assert [(a.task, a.result) for a in r.attempts][0] == ("Z", "circular wait")
    assert r.deadlocks == 1 and r.completed and r.successes == 3


def test_a_wait_without_events_is_broken_after_wait_limit() -> None:
    """B is slow (0.01 m/s): A waits for it at X with no event.  With wait_limit 30 s
    the executor withdraws the attempt every 30 s without an event (``stuck``) and
    gives X again (only A + B can move it); B keeps its progress and the pair
    delivers.  With the default limit nothing is withdrawn."""
    slow = 'name = "B"\nthrust = 3.0\nspeed = 0.01'
    text = PAIRS.replace('name = "B"\nthrust = 3.0\nspeed = 0.2', slow)
    text = text.split('[[robots]]\nname = "C"')[0]
    text += '[[boxes]]\nname = "X"\nneed = 4.0\ndistance = 0.3\n'
    m = parse_mission(text, file="slow.toml")
    patient = simulate(m, method="simultaneous", seed=0)
    assert patient.completed and patient.deadlocks == 0
    hasty = simulate(m, method="simultaneous", seed=0, settings=replace(
        settings_from_mission(m), wait_limit=30.0))  # fmt: skip
    stuck = [a for a in hasty.attempts if a.result == "stuck"]
    assert stuck and hasty.deadlocks == len(stuck) and hasty.completed
    assert stuck[0].ended == pytest.approx(30.0, abs=0.1)


def test_a_task_not_picked_up_in_its_period_is_withdrawn() -> None:
    """Window 5 s (the periodical constraint from the time the team takes the task
    up, plus the way there): the pair's first push of X is overdue (0.3 m at
    0.05 m/s takes 6 s), and regrouping behind the box takes the pair longer than
    the way plus the window, so the next attempt is withdrawn before the pick-up (no
    one is rated) and X is given again; the pair then delivers it."""
    m = parse_mission(
        """name = "t"
[allocation]
window = 5.0
[simulation]
failures = false
[[robots]]
name = "A"
thrust = 3.0
speed = 0.2
[[robots]]
name = "B"
thrust = 3.0
speed = 0.05
[[boxes]]
name = "K"
need = 1.0
distance = 0.2
[[boxes]]
name = "X"
need = 4.0
distance = 0.3
""",
        file="t.toml",
    )
    r = simulate(m, method="simultaneous", seed=0)
    results = [(a.task, a.result) for a in r.attempts]
    assert results[:3] == [("K", "delivered"), ("X", "overdue"), ("X", "withdrawn")]
    withdrawn = r.attempts[2]
    assert withdrawn.reached is None and withdrawn.pushing is None
    assert r.withdrawals == 1 and r.completed
