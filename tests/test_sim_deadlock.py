"""Issue 10, point 2: no deadlock, ever.

Scenario (c) with N = 9 used to deadlock under ``optimal`` (O8 queued before O2 on
S2, O8 behind O2 in the same lane).  Now a lane puts down the box the plan needs
first, a task not picked up within its period is withdrawn (§3.2), a circular wait
is broken by reallocation and so is a wait with no event for ``wait_limit``.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from ltlkit.mission import parse_mission
from reputation.allocators import METHODS
from sim import settings_from_mission, simulate
from sim.experiments import build_mission

SPECS = Path(__file__).resolve().parents[1] / "specs"


@pytest.fixture(scope="module")
def nine():
    text = (SPECS / "three_robots_tasks.toml").read_text(encoding="utf-8")
    return build_mission(text, "three_robots_tasks.toml", 9)


@pytest.mark.parametrize("method", [m for m in METHODS if m != "auction"])
def test_scenario_c_with_nine_tasks_completes_under_every_method(nine, method: str) -> None:
    done = [simulate(nine, method=method, seed=s) for s in range(10)]
    assert [r.completed for r in done] == [True] * 10, [r.undone for r in done]


def test_a_circular_wait_is_broken_by_reallocation(nine) -> None:
    """Put down in spec order, lane 2 holds O8 back behind O2, which S2 is to do
    after O8: the executor finds the cycle and reallocates O2 (the box holding the
    lane), reported as a ``circular wait``; the run completes."""
    spec_order = replace(settings_from_mission(nine), placement="spec")
    for seed in range(3):
        r = simulate(nine, method="optimal", seed=seed, settings=spec_order)
        assert r.completed and r.deadlocks >= 1
        first = next(a for a in r.attempts if a.result == "circular wait")
        assert (first.task, first.team) == ("O2", ("S2",))
        assert r.tasks[1].reallocations >= 1


def test_a_wait_without_events_is_broken_after_wait_limit() -> None:
    """P (first in the one lane) may start only at 500 s; B waits for Q behind it.
    After 60 s without an event the executor reallocates P, reported ``stuck``; B
    leaves Q to push P (forwarded tasks come first) and then does Q."""
    m = parse_mission(
        """name = "t"
[simulation]
lanes = 1
placement = "spec"
wait_limit = 60.0
failures = false
[[robots]]
name = "A"
thrust = 3.0
speed = 0.2
[[robots]]
name = "B"
thrust = 3.0
speed = 0.2
[[boxes]]
name = "P"
need = 1.0
distance = 0.5
window = [500.0, 2000.0]
[[boxes]]
name = "Q"
need = 1.0
distance = 0.5
""",
        file="t.toml",
    )
    r = simulate(m, method="simultaneous", seed=0)
    assert r.completed and r.deadlocks == 1 and r.completion_time < 200.0
    stuck = [a for a in r.attempts if a.result == "stuck"]
    assert [(a.task, a.ended) for a in stuck] == [("P", pytest.approx(60.0, abs=0.1))]
    assert r.events()[1] == "FWD"
    # without the watchdog (a limit beyond P's start), B waits for P until 500 s
    late = simulate(m, method="simultaneous", seed=0, settings=replace(
        settings_from_mission(m), wait_limit=1000.0))  # fmt: skip
    assert late.completed and late.deadlocks == 0 and late.completion_time > 500.0


def test_a_task_not_picked_up_in_its_period_is_withdrawn() -> None:
    """Window 5 s: B's Q waits behind A's long push of P in the one lane for longer
    than the way there plus the window; Q is withdrawn (no one rated) and given again."""
    m = parse_mission(
        """name = "t"
[allocation]
window = 5.0
[simulation]
lanes = 1
failures = false
[[robots]]
name = "A"
thrust = 3.0
speed = 0.05
[[robots]]
name = "B"
thrust = 3.0
speed = 0.2
[[boxes]]
name = "P"
need = 1.0
distance = 0.2
[[boxes]]
name = "Q"
need = 1.0
distance = 0.5
""",
        file="t.toml",
    )
    r = simulate(m, method="simultaneous", seed=0)
    results = [(a.task, a.result) for a in r.attempts]
    assert ("Q", "withdrawn") in results and r.withdrawals >= 1
    assert r.completed
