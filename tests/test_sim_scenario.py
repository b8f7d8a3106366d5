"""Scenario (a), seed §4.1: the run of specs/box_pushing.toml tells the paper's story
and its trace is accepted by A_S (Figure 3, rebuilt) and by every robot's P_i."""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np
import pytest

from ltlkit.spec import load_mission
from sim import simulate

SPECS = Path(__file__).resolve().parents[1] / "specs"

#: Each robot's own events in the story, as the spec's header lists them.
STORY = {
    "R1": ["h1", "R1 to D1", "R1 on D1", "FWD", "R1R3 to D2", "R1R3 on D2", "D2 to 3", "r"],
    "R2": ["h2", "R2 to D2", "R2 on D2", "FWD", "R2 to D1", "R2 on D1", "D1 to 3", "r"],
    "R3": ["h3", "R3 to D3", "R3 on D3", "FWD", "R1R3 to D2", "R1R3 on D2", "D2 to 3",
           "R3 to D3", "R3 on D3", "D3 to 3", "r"],
}  # fmt: skip


@pytest.fixture(scope="module")
def mission():
    return load_mission(SPECS / "box_pushing.toml")


@pytest.fixture(scope="module")
def run(mission):
    return simulate(mission, seed=0, frame_interval=0.5)


def test_the_trace_is_accepted_by_A_S_and_every_subtask(run) -> None:
    assert run.monitor is not None
    assert run.accepted, run.monitor.text()
    assert run.monitor.task.state == "q8.8.11"
    assert run.completed and run.completion_time == run.trace[-1][0]


def test_each_robot_lives_the_story(mission, run) -> None:
    for robot in mission.robots:
        own = set(robot.events or ())
        assert [e for e in run.events() if e in own] == STORY[robot.name], robot.name


def test_the_attempts_are_the_story(run) -> None:
    """R1 cannot push D1 and R2 cannot push D2 (the physics: 2 N is not more than
    2 N, 3 N is less than 6 N); R2 forwards D2 to R1 + R3 and takes D1; R3 leaves
    D3 to help, then returns to it."""
    got = [(a.task, a.team, a.result) for a in run.attempts]
    assert got == [
        ("D1", ("R1",), "stalled"),
        ("D2", ("R2",), "stalled"),
        ("D3", ("R3",), "suspended"),
        ("D1", ("R2",), "delivered"),
        ("D2", ("R1", "R3"), "delivered"),
        ("D3", ("R3",), "delivered"),
    ]
    assert (run.successes, run.failures, run.reallocations, run.forwards) == (3, 2, 2, 1)
    assert {t.name: t.team for t in run.tasks} == {
        "D1": ("R2",),
        "D2": ("R1", "R3"),
        "D3": ("R3",),
    }
    assert run.undone == ()


def test_the_events_happen_when_the_physics_says(run) -> None:
    at = {e: t for t, e in reversed(run.trace)}  # first occurrence of each event
    assert at["h1"] == at["h2"] == at["h3"] == 0.0
    # the three robots walk the same 0.93 m to their places at the same speed
    assert at["R1 to D1"] == at["R2 to D2"] == at["R3 to D3"] > 0.93 / 0.05
    # the forward waits for every push under way to be decided: after stall_time
    assert at["FWD"] >= at["R1 on D1"] + 2.0
    d1 = [f.boxes[0] for f in run.frames if f.time <= at["R2 on D1"]]
    assert all(b is not None for b in d1)
    x0 = d1[0][0]
    assert max(abs(b[0] - x0) for b in d1) < 0.01  # R1 never moved D1
    # D2 is pushed 0.6 m at 0.05 m/s by R1 + R3, who lean in and speed up for ~1 s
    assert 0.6 / 0.05 < at["D2 to 3"] - at["R1R3 on D2"] < 0.6 / 0.05 + 2.0
    assert run.trace[-1][1] == "r"


def test_outcomes_update_the_reputation_state(mission, run) -> None:
    """R2 (the allocating robot) rates R1 and R3 after D2 and R3 after D3; R1 and R3
    rate each other; R2, alone on D1, is rated by its successor alone (R3, the highest
    Ω after it: reputation.collaboration_outcomes); capability stalls are forwards, not failures
    (+0.01 each, §4.1)."""
    names = run.state.robots
    i = {n: names.index(n) for n in names}
    drm = np.array(mission.drm)
    expected = drm.copy()
    expected[i["R2"], i["R1"]] += 0.01
    expected[i["R2"], i["R3"]] += 0.02
    expected[i["R1"], i["R3"]] += 0.01
    expected[i["R3"], i["R1"]] += 0.01
    expected[i["R3"], i["R2"]] += 0.01
    assert np.allclose(run.state.drm, expected)
    assert run.state.rounds == 3
    assert run.state.clock == pytest.approx(run.tasks[2].delivered)


def test_the_run_is_deterministic_and_pickles(mission, run) -> None:
    again = simulate(mission, seed=0, frame_interval=0.5)
    assert again.trace == run.trace and again.attempts == run.attempts
    assert np.array_equal(again.state.drm, run.state.drm)
    copy = pickle.loads(pickle.dumps(run))
    assert copy.trace == run.trace and copy.accepted and copy.frames == run.frames


def test_breakdowns_the_story_has_no_room_for_stop_the_run_with_a_reason(mission) -> None:
    """With the robots' hidden reliabilities (0.5, 0.9, 0.7) drawn, a run whose
    robots all hold tells the story.  A_S has one FWD, so after a breakdown the
    robots' automata allow no second one: the run waits, stops and says why; its
    trace is incomplete, never rejected (the robots act on their P_i)."""
    kinds = set()
    for seed in range(8):
        r = simulate(mission, seed=seed, failures=True)
        broke = any(a.result == "broke down" for a in r.attempts)
        kinds.add(broke)
        assert r.monitor is not None and r.monitor.first_rejection is None, seed
        if not broke:
            assert r.accepted, (seed, r.monitor.text())
            continue
        assert not r.completed and not r.accepted
        assert r.reason is not None and "does not allow 'FWD'" in r.reason, (seed, r.reason)
    assert kinds == {True, False}


@pytest.mark.parametrize(
    "change",
    [{"dt": 1 / 30}, {"iterations": 30}, {"approach": 2.0}, {"lane": 1.0}, {"stall_time": 4.0}],
)
def test_the_story_does_not_hang_on_the_chosen_settings(mission, change) -> None:
    from dataclasses import replace

    from sim import settings_from_mission

    r = simulate(mission, settings=replace(settings_from_mission(mission), **change))
    assert r.accepted, (change, r.monitor and r.monitor.text())


@pytest.mark.parametrize("method", ["sequence", "simultaneous", "optimal"])
def test_the_forward_goes_the_same_way_with_other_methods(mission, method) -> None:
    """Away from the robots that failed, D1 can only go to R2 or R3 and D2 only to
    R1 + R3; the methods that do not draw at random all send D1 to R2."""
    r = simulate(mission, method=method)
    assert r.accepted and [a.result for a in r.attempts][:3] == ["stalled", "stalled", "suspended"]


def test_the_core_never_imports_the_renderer() -> None:
    import os
    import subprocess
    import sys

    code = (
        "import sys, sim; from ltlkit.spec import load_mission; "
        f"sim.simulate(load_mission({str(SPECS / 'box_pushing.toml')!r}), frame_interval=5.0); "
        "print('sim.render' in sys.modules, 'matplotlib' in sys.modules)"
    )
    root = str(Path(__file__).resolve().parents[1])
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=root,
        env={**os.environ, "PYTHONPATH": root},
    )  # fmt: skip
    assert out.stdout.split() == ["False", "False"]


def test_robots_never_pass_through_each_other(mission) -> None:
    """In every frame of the story (every 0.1 s), no two robots
    overlap by more than a step's pressing (10 % of a diameter)."""
    import itertools
    import math

    r = simulate(mission, seed=0, frame_interval=0.1)
    diameter = 2 * r.layout.robot_radius
    closest = min(
        math.dist(p, q) for f in r.frames for p, q in itertools.combinations(f.robots, 2)
    )
    assert closest > 0.9 * diameter
