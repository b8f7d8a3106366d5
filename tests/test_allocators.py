"""The allocators: one interface, the paper's examples, and plan invariants."""

from __future__ import annotations

import itertools
import random
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.errors import LimitError, LtlkitError
from ltlkit.spec import load_mission
from reputation.allocators import (
    METHODS,
    AuctionAllocator,
    OptimalAllocator,
    PaperReputationAllocator,
    Problem,
    RandomAllocator,
    Robot,
    SequenceAllocator,
    Task,
    allocate,
    auction_winners,
    minimal_coalition,
    sequence_robot,
)
from reputation.allocators import optimal as optimal_module
from reputation.fleet import params_from_mission, problem_from_mission, state_from_mission
from reputation.queries import overall_row
from reputation.state import ReputationState

SPECS = Path(__file__).resolve().parents[1] / "specs"


def _mission(name):
    mission = load_mission(SPECS / name)
    state = state_from_mission(mission, params_from_mission(mission))
    return mission, problem_from_mission(mission), state


# ---------------------------------------------------------------- the paper's data


def test_auction_winners_of_bid_matrix_16():
    mission, problem, state = _mission("seven_robots.toml")
    plan = AuctionAllocator().allocate(problem, state)
    winners = [a.robots for a in plan.assignments]
    first = [("R5",), ("R6",), ("R1",), ("R7",), ("R4",), ("R2",), ("R3",)]
    assert winners == first + first  # columns 08-14 repeat 01-07
    bids = np.array(mission.bids)
    assert [a.score for a in plan.assignments] == list(bids.max(axis=0))


def test_sequence_n_mod_7_for_seven_robots():
    _, problem, state = _mission("seven_robots.toml")
    plan = SequenceAllocator(interval=30.0).allocate(problem, state)
    names = [r.name for r in problem.robots]
    assert [a.robots[0] for a in plan.assignments] == (names * 2)
    assert [a.start for a in plan.assignments] == [30.0 * k for k in range(14)]


def test_three_robot_story_of_section_4_1():
    """R2 (the commander) pushes D1, R1 + R3 push D2 (7 N > 6 N), then R3 pushes D3:
    the paper's rule (highest Γ among the earliest free), in either dynamics."""
    _, problem, state = _mission("three_robots.toml")
    plan = PaperReputationAllocator().allocate(problem, state)
    by = plan.by_task
    assert by["D1"].robots == ("R2",)
    assert by["D2"].robots == ("R1", "R3") and by["D2"].is_coalition
    assert by["D3"].robots == ("R3",) and by["D3"].start == pytest.approx(by["D2"].end)
    assert by["D1"].deadline == pytest.approx(by["D1"].start + 30.0)  # Table 2 window


def test_no_single_robot_moves_d2_and_need_must_be_exceeded_strictly():
    assert minimal_coalition([2, 3, 5], 6, score=[0.0, 0.0, 0.0]) == (0, 2)  # first best
    assert minimal_coalition([2, 3, 5], 6, score=[0.0, 1.0, 0.0]) == (1, 2)
    assert minimal_coalition([3, 3], 6) is None  # 6 N is not more than 6 N
    assert minimal_coalition([3, 3, 1], 6) == (0, 1, 2)
    assert minimal_coalition([2, 3, 5], 2) == (1,)  # R1's 2 N cannot move 2 N


# ---------------------------------------------------------------- coalitions


@settings(max_examples=80)
@given(
    st.lists(st.integers(0, 6), min_size=1, max_size=7),
    st.integers(0, 20),
    st.data(),
)
def test_minimal_coalition_is_minimal_feasible_and_best(thrusts, need, data):
    n = len(thrusts)
    score = data.draw(st.lists(st.integers(0, 5), min_size=n, max_size=n))
    team = minimal_coalition(thrusts, need, score)
    feasible = [
        c
        for size in range(1, n + 1)
        for c in itertools.combinations(range(n), size)
        if sum(thrusts[i] for i in c) > need
    ]
    if not feasible:
        assert team is None
        return
    assert team is not None and sum(thrusts[i] for i in team) > need
    smallest = min(len(c) for c in feasible)
    assert len(team) == smallest
    best = max(np.mean([score[i] for i in c]) for c in feasible if len(c) == smallest)
    assert np.mean([score[i] for i in team]) == pytest.approx(best)


@settings(max_examples=40)
@given(st.lists(st.floats(0.5, 10.0), min_size=8, max_size=40), st.floats(5.0, 60.0), st.data())
def test_greedy_coalition_beyond_the_enumeration_limit_is_feasible_and_minimal(th, need, data):
    score = data.draw(st.lists(st.floats(0, 1), min_size=len(th), max_size=len(th)))
    team = minimal_coalition(th, need, score, exact_limit=0)
    if sum(th) <= need:
        assert team is None
        return
    assert team is not None and sum(th[i] for i in team) > need
    size = int(np.flatnonzero(np.cumsum(sorted(th, reverse=True)) > need)[0]) + 1
    assert len(team) == size == len(set(team))


# ---------------------------------------------------------------- plan invariants


@st.composite
def problems(draw, *, windows=True):
    n = draw(st.integers(1, 5))
    m = draw(st.integers(0, 8))
    robots = tuple(
        Robot(
            name=f"R{i + 1}",
            thrust=draw(st.sampled_from([1.0, 2.0, 3.0, 5.0])),
            speed=draw(st.sampled_from([0.5, 1.0, 2.0])),
            available=draw(st.sampled_from([0.0, 0.0, 3.0])),
        )
        for i in range(n)
    )
    tasks = []
    for k in range(m):
        window = None
        if windows and draw(st.booleans()):
            tb = draw(st.floats(0.0, 20.0))
            window = (tb, tb + draw(st.floats(1.0, 30.0)))
        tasks.append(
            Task(
                name=f"T{k + 1}",
                need=draw(st.sampled_from([0.5, 1.5, 2.0, 4.0, 6.0, 12.0])),
                window=window,
                distance=draw(st.floats(0.5, 5.0)),
            )
        )
    bids = tuple(tuple(draw(st.integers(0, 20)) for _ in range(m)) for _ in range(n))
    return Problem(tasks=tuple(tasks), robots=robots, bids=bids)


def _state_for(problem, seed=0):
    rng = np.random.default_rng(seed)
    n = len(problem.robots)
    drm = rng.uniform(0, 1, (n, n))
    np.fill_diagonal(drm, 1.0)
    return ReputationState.initial(
        [r.name for r in problem.robots], omega=rng.uniform(0, 1, n), drm=drm, groups=["G"] * n
    )


@settings(max_examples=60)
@given(problems(), st.sampled_from(sorted(METHODS)), st.integers(0, 3))
def test_every_plan_is_feasible(problem, method, seed):
    state = _state_for(problem, seed)
    plan = allocate(problem, method, state, seed=seed)
    thrust = {r.name: r.thrust for r in problem.robots}
    speed = {r.name: r.speed for r in problem.robots}
    available = {r.name: r.available for r in problem.robots}
    tasks = {t.name: t for t in problem.tasks}
    total = sum(thrust.values())
    assert {a.task for a in plan.assignments} | set(plan.unassigned) == set(tasks)
    assert set(plan.unassigned) == {t for t in tasks if tasks[t].need >= total}
    busy = {r: [] for r in thrust}
    for a in plan.assignments:
        task = tasks[a.task]
        assert sum(thrust[r] for r in a.robots) > task.need  # strictly greater
        assert len(set(a.robots)) == len(a.robots)
        if len(a.robots) > 1:  # coalitions only where no single robot can
            assert all(thrust[r] <= task.need for r in thrust)
        if task.window is not None:
            assert a.start >= task.window[0] and a.deadline == task.window[1]
        assert a.end == pytest.approx(a.start + task.distance / min(speed[r] for r in a.robots))
        for r in a.robots:
            assert a.start >= available[r]
            busy[r].append((a.start, a.end))
    for intervals in busy.values():  # a robot does one thing at a time
        intervals.sort()
        for (_, e1), (s2, _) in itertools.pairwise(intervals):
            assert s2 >= e1 - 1e-9


@settings(max_examples=40)
@given(problems(windows=False), st.integers(0, 3))
def test_reputation_paper_picks_the_highest_gamma_among_free_capable_robots(problem, seed):
    state = _state_for(problem, seed)
    plan = PaperReputationAllocator().allocate(problem, state)
    names = [r.name for r in problem.robots]
    commander = names[int(np.argmax(state.omega))]
    row = overall_row(state, commander, problem.time)
    free = {r.name: r.available for r in problem.robots}
    for a in plan.assignments:
        task = next(t for t in problem.tasks if t.name == a.task)
        if len(a.robots) == 1:
            chosen = names.index(a.robots[0])
            rivals = [
                names.index(r.name)
                for r in problem.robots
                if r.thrust > task.need and free[r.name] <= a.start
            ]
            assert a.score == pytest.approx(row[chosen])
            assert row[chosen] >= max(row[i] for i in rivals) - 1e-12
        for r in a.robots:
            free[r] = a.end


@settings(max_examples=40)
@given(problems(windows=False), st.integers(1, 5))
def test_sequence_asks_robot_n_mod_n_and_delegates_when_it_cannot(problem, interval):
    plan = SequenceAllocator(interval=float(interval)).allocate(problem)
    n = len(problem.robots)
    for k, task in enumerate(problem.tasks):
        asked = problem.robots[sequence_robot(k + 1, n)]
        assert sequence_robot(k + 1, n) == k % n  # N mod n, remainder 0 → the last robot
        a = plan.by_task.get(task.name)
        if a is None:
            continue
        assert a.start >= interval * k
        if asked.thrust > task.need:
            assert a.robots == (asked.name,) and a.delegated_from is None
        else:
            assert a.delegated_from == asked.name


def test_simultaneous_is_sequence_with_interval_zero():
    _, problem, state = _mission("seven_robots.toml")
    sim = allocate(problem, "simultaneous", state)
    seq = SequenceAllocator(interval=0.0).allocate(problem, state)
    assert sim.assignments == seq.assignments and sim.method == "simultaneous"


def test_random_is_seeded_uniform_and_leaves_the_global_rng_alone():
    robots = tuple(Robot(name=f"S{i}", thrust=5.0) for i in range(3))
    tasks = tuple(Task(name=f"O{k}", need=1.0) for k in range(3000))
    problem = Problem(tasks=tasks, robots=robots)
    before = random.getstate()
    a = RandomAllocator().allocate(problem, seed=7)
    assert random.getstate() == before
    assert a == RandomAllocator().allocate(problem, seed=7)
    b = RandomAllocator().allocate(problem, seed=8)
    assert a != b
    counts = np.bincount([int(x.robots[0][1]) for x in a.assignments], minlength=3)
    expected = len(tasks) / 3
    assert ((counts - expected) ** 2 / expected).sum() < 13.8  # χ², 2 dof, p = 0.001


@settings(max_examples=40)
@given(
    st.lists(st.sampled_from([0.5, 1.0, 2.0, 3.0]), min_size=1, max_size=3),
    st.lists(st.floats(0.5, 4.0), min_size=1, max_size=4),
    st.lists(st.sampled_from([0.0, 0.0, 2.0]), min_size=3, max_size=3),
)
def test_optimal_minimises_total_expected_completion_time(speeds, distances, avail):
    robots = tuple(
        Robot(name=f"R{i}", thrust=5.0, speed=s, available=avail[i]) for i, s in enumerate(speeds)
    )
    tasks = tuple(Task(name=f"T{k}", need=1.0, distance=d) for k, d in enumerate(distances))
    plan = OptimalAllocator().allocate(Problem(tasks=tasks, robots=robots))
    got = sum(a.end for a in plan.assignments)
    best = np.inf
    for assign in itertools.product(range(len(robots)), repeat=len(tasks)):
        total = 0.0
        for r, robot in enumerate(robots):
            durations = sorted(
                d / robot.speed for d, x in zip(distances, assign, strict=True) if x == r
            )
            t = robot.available
            for p in durations:  # shortest first is optimal on one robot
                t += p
                total += t
        best = min(best, total)
    assert got == pytest.approx(best)
    assert all(a.score == a.end for a in plan.assignments)


def test_optimal_refuses_huge_instances(monkeypatch):
    monkeypatch.setattr(optimal_module, "MAX_ENTRIES", 10)
    robots = (Robot(name="R1", thrust=5.0), Robot(name="R2", thrust=5.0))
    tasks = tuple(Task(name=f"T{k}", need=1.0) for k in range(4))
    with pytest.raises(LimitError):
        OptimalAllocator().allocate(Problem(tasks=tasks, robots=robots))


@settings(max_examples=30)
@given(st.integers(1, 6), st.integers(1, 6), st.integers(0, 100))
def test_auction_winner_has_the_highest_bid(n, m, seed):
    bids = np.random.default_rng(seed).integers(0, 10, (n, m))
    winners = auction_winners(bids)
    for k, w in enumerate(winners):
        assert bids[w, k] == bids[:, k].max()
        assert all(bids[i, k] < bids[w, k] for i in range(w))  # ties: the first robot


def test_auction_with_a_bid_function():
    robots = (Robot(name="A", thrust=5.0, speed=1.0), Robot(name="B", thrust=5.0, speed=3.0))
    tasks = (Task(name="T1", need=1.0), Task(name="T2", need=1.0))
    plan = AuctionAllocator(bid=lambda r, t: r.speed).allocate(Problem(tasks=tasks, robots=robots))
    assert [a.robots for a in plan.assignments] == [("B",), ("B",)]


def test_interface_errors():
    robots = (Robot(name="A", thrust=5.0),)
    tasks = (Task(name="T1", need=1.0),)
    with pytest.raises(LtlkitError, match="bid"):
        allocate(Problem(tasks=tasks, robots=robots), "auction")
    with pytest.raises(LtlkitError, match="needs a reputation state"):
        allocate(Problem(tasks=tasks, robots=robots), "reputation")
    with pytest.raises(LtlkitError, match="unknown allocation method"):
        allocate(Problem(tasks=tasks, robots=robots), "telepathy")
    with pytest.raises(LtlkitError, match="bid matrix"):
        Problem(tasks=tasks, robots=robots, bids=((1.0, 2.0),))
    with pytest.raises(LtlkitError, match="not in the reputation state"):
        state = ReputationState.initial(["Z"])
        allocate(Problem(tasks=tasks, robots=robots), "reputation", state)
