"""The periodical constraint (t_b, t_e): withdrawal and reallocation (§2)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reputation.allocators import (
    AuctionAllocator,
    Problem,
    ReputationAllocator,
    Robot,
    SequenceAllocator,
    Task,
)
from reputation.periodic import overdue, reallocate
from reputation.state import ReputationState

ROBOTS = (
    Robot(name="R1", thrust=2.0, speed=1.0),
    Robot(name="R2", thrust=3.0, speed=1.0),
    Robot(name="R3", thrust=5.0, speed=1.0),
)


def _problem(window=30.0):
    tasks = (
        Task(name="D1", need=2.0, window=(0.0, window), distance=6.0),
        Task(name="D2", need=6.0, window=(0.0, window), distance=6.0),
        Task(name="D3", need=4.0, window=(0.0, window), distance=6.0),
    )
    return Problem(tasks=tasks, robots=ROBOTS, allocator="R2")


def _state():
    return ReputationState.initial(
        ["R1", "R2", "R3"],
        groups=["G"] * 3,
        omega=[0.5, 0.9, 0.7],
        drm=[[1, 0.7, 0.4], [0.7, 1, 0.8], [0.4, 0.8, 1]],
    )


def test_overdue_lists_tasks_not_done_by_their_deadline():
    problem, state = _problem(), _state()
    plan = ReputationAllocator().allocate(problem, state)
    assert overdue(plan, {}, 29.9) == ()
    late = overdue(plan, {"D1": 6.0, "D2": 31.0}, 30.0)
    assert {a.task for a in late} == {"D2", "D3"}  # D2 finished after t_e counts as not done


def test_withdrawn_task_goes_to_another_team_with_a_fresh_window():
    problem, state = _problem(), _state()
    plan = ReputationAllocator().allocate(problem, state)
    assert plan.by_task["D1"].robots == ("R2",)
    again = reallocate(ReputationAllocator(), problem, plan, ["D1"], 40.0, state)
    d1 = again.by_task["D1"]
    assert d1.robots == ("R3",)  # R2 failed it; R1 cannot move 2 N; R3 can
    assert d1.start >= 40.0 and d1.deadline == pytest.approx(70.0)  # (40, 40 + 30)
    assert again.by_task["D2"] == plan.by_task["D2"]  # kept assignments unchanged
    assert [a.task for a in again.assignments] == ["D1", "D2", "D3"]


def test_without_the_failed_robot_a_coalition_takes_over():
    problem, state = _problem(), _state()
    plan = ReputationAllocator().allocate(problem, state)
    again = reallocate(ReputationAllocator(), problem, plan, ["D3"], 40.0, state)
    assert again.by_task["D3"].robots == ("R1", "R2")  # 5 N > 4 N without R3


def test_the_failed_team_is_used_again_only_if_nobody_else_can():
    problem, state = _problem(), _state()
    plan = ReputationAllocator().allocate(problem, state)
    assert plan.by_task["D2"].robots == ("R1", "R3")
    again = reallocate(ReputationAllocator(), problem, plan, ["D2"], 40.0, state)
    team = again.by_task["D2"].robots
    assert "R3" in team and len(team) == 2  # R2 alone (3 N) cannot move 6 N


def test_reallocation_waits_for_robots_busy_with_kept_tasks():
    problem = Problem(
        tasks=(
            Task(name="A", need=1.0, window=(0.0, 5.0), distance=10.0),
            Task(name="B", need=1.0, window=(0.0, 5.0), distance=100.0),
        ),
        robots=(Robot(name="X", thrust=5.0), Robot(name="Y", thrust=5.0)),
    )
    plan = SequenceAllocator(interval=0.0).allocate(problem)
    again = reallocate(SequenceAllocator(interval=0.0), problem, plan, ["A"], 6.0)
    a = again.by_task["A"]
    assert a.robots == ("Y",) and a.start == pytest.approx(100.0)  # Y is busy with B until 100


@settings(max_examples=40)
@given(st.lists(st.sampled_from(["D1", "D2", "D3"]), unique=True), st.floats(30.0, 200.0))
def test_reallocation_keeps_every_task_once_and_respects_now(withdrawn, now):
    problem, state = _problem(), _state()
    bids = ((1.0, 2.0, 3.0), (3.0, 2.0, 1.0), (2.0, 3.0, 1.0))
    problem = Problem(tasks=problem.tasks, robots=ROBOTS, bids=bids, allocator="R2")
    for allocator in (ReputationAllocator(), AuctionAllocator(), SequenceAllocator()):
        plan = allocator.allocate(problem, state)
        again = reallocate(allocator, problem, plan, withdrawn, now, state)
        assert sorted(a.task for a in again.assignments) == ["D1", "D2", "D3"]
        for a in again.assignments:
            if a.task in withdrawn:
                assert a.start >= now and a.deadline == pytest.approx(now + 30.0)
                need = next(t.need for t in problem.tasks if t.name == a.task)
                thrust = {r.name: r.thrust for r in ROBOTS}
                assert sum(thrust[r] for r in a.robots) > need
            else:
                assert a == plan.by_task[a.task]
