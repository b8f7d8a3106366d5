"""Expected durations include the robot's way to the box and back (docs/simulation.md)."""

from __future__ import annotations

from pathlib import Path

import pytest

from reputation.allocators import Problem, Robot, Task, allocate
from sim.runner import prepare

SPEC = Path(__file__).resolve().parent.parent / "specs" / "seven_robots.toml"


def test_task_way_adds_the_approach() -> None:
    task = Task(name="T", need=1.0, distance=20.0, approach=8.0)
    assert task.way == 28.0
    problem = Problem(tasks=(task,), robots=(Robot(name="R", thrust=2.0, speed=0.5),))
    for method in ("greedy", "optimal", "sequence"):
        plan = allocate(problem, method)
        assert plan.assignments[0].end - plan.assignments[0].start == pytest.approx(56.0)


def test_the_simulators_problem_counts_the_way_out_and_back() -> None:
    setup = prepare(SPEC, method="greedy", seed=0, monitor=False).setup
    for task in setup.problem.tasks:
        # at least out to area 2 and back from area 3: more than the moving distance
        assert task.approach > task.distance
    speed = {r.name: r.speed for r in setup.problem.robots}
    ways = {t.name: t.way for t in setup.problem.tasks}
    for a in setup.plan.assignments:
        assert a.end - a.start == pytest.approx(ways[a.task] / speed[a.robots[0]])
