"""The remaining-work rule and its three methods: ``tail``, ``thompson``, ``clairvoyant``."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.errors import LtlkitError
from reputation.allocators import METHODS, Problem, Robot, Task, make_allocator
from reputation.allocators import tail as tail_module
from reputation.allocators.coalition import (
    GrowingCoalitions,
    _greedy,
    _greedy_plain,
    minimal_coalition,
)
from reputation.allocators.tail import (
    fluid_end,
    place_team,
    place_team_plain,
    posterior,
    posterior_mean,
    thompson_draw,
)
from reputation.state import ReputationState
from reputation.update import Outcome, observe_round

NEW = ("thompson", "tail", "clairvoyant")


def _fleet(rel=(0.95, 0.35, 0.65), thrust=5.0):
    return tuple(
        Robot(name=f"R{k + 1}", thrust=thrust, speed=0.5, reliability=r) for k, r in enumerate(rel)
    )


def _state(names, wins, losses, t=100.0):
    s = ReputationState.initial(names, groups=["G"] * len(names))
    other = names[0]
    for k, name in enumerate(names):
        rater = names[1] if name == other else other
        for w in range(wins[k] + losses[k]):
            s = observe_round(s, [Outcome(rater, name, w < wins[k])], s.clock + 1.0)
    return observe_round(s, (), t)


def test_the_new_methods_are_listed():
    for m in NEW:
        assert m in METHODS


def test_posterior_counts_each_task_once():
    names = ["R1", "R2", "R3"]
    s = _state(names, wins=[3, 0, 1], losses=[0, 2, 1])
    problem = Problem(tasks=(), robots=_fleet(), time=s.clock)
    a, b = posterior(problem, s)
    assert np.all(a >= 1.0) and np.all(b >= 1.0)  # forgotten a little since: λ per second
    assert a[0] == pytest.approx(1.0 + 3.0, rel=0.1) and b[1] == pytest.approx(3.0, rel=0.1)
    mean = posterior_mean(problem, s)
    assert mean[0] > mean[2] > mean[1]
    with pytest.raises(LtlkitError):
        posterior(problem, None)


def test_thompson_is_seeded_and_draws_from_the_posterior():
    names = ["R1", "R2", "R3"]
    s = _state(names, wins=[8, 1, 4], losses=[0, 7, 4])
    problem = Problem(tasks=(), robots=_fleet(), time=s.clock)
    one = thompson_draw(problem, s, seed=7)
    assert np.array_equal(one, thompson_draw(problem, s, seed=7))
    draws = np.array([thompson_draw(problem, s, seed=k) for k in range(400)])
    a, b = posterior(problem, s)
    assert draws.mean(axis=0) == pytest.approx(a / (a + b), abs=0.03)


def test_clairvoyant_reads_the_hidden_reliabilities_and_keeps_the_tail_reliable():
    """Early tasks go to whoever ends them first (every robot works); in the tail,
    where a failure would extend the mission, the reliable robot is preferred."""
    tasks = tuple(Task(name=f"T{k}", need=2.0, distance=20.0) for k in range(10))
    problem = Problem(tasks=tasks, robots=_fleet(), window=30.0)
    plan = make_allocator("clairvoyant").allocate(problem)
    counts = {r: 0 for r in ("R1", "R2", "R3")}
    for a in plan.assignments:
        counts[a.robots[0]] += 1
    assert all(c >= 1 for c in counts.values())
    assert counts["R1"] > counts["R2"]
    assert plan.assignments[-1].robots == ("R1",)  # a tie on the end: the reliable one


def test_coalitions_are_chosen_by_the_product_of_their_members():
    tasks = (Task(name="heavy", need=7.0, distance=20.0),)
    fleet = _fleet(rel=(0.9, 0.2, 0.8, 0.5))
    plan = make_allocator("clairvoyant").allocate(Problem(tasks=tasks, robots=fleet))
    assert plan.assignments[0].robots == ("R1", "R3")


def test_fluid_end_is_the_bound():
    tasks = tuple(Task(name=f"T{k}", need=1.0, distance=10.0) for k in range(4))
    problem = Problem(tasks=tasks, robots=_fleet(rel=(1.0, 1.0)))
    p = np.array([1.0, 1.0])
    # two robots at 0.05 tasks/s each: four tasks take 40 s
    assert fluid_end(problem, p, np.zeros(2)) == pytest.approx(40.0)


@settings(max_examples=30)
@given(
    st.sampled_from(NEW),
    st.lists(st.floats(0.05, 1.0), min_size=1, max_size=6),
    st.lists(st.floats(0.0, 9.0), min_size=0, max_size=8),
    st.integers(0, 2**31 - 1),
)
def test_every_capable_task_is_placed_once(method, rel, needs, seed):
    fleet = _fleet(rel=tuple(rel), thrust=4.0)
    names = [r.name for r in fleet]
    tasks = tuple(Task(name=f"T{k}", need=n, distance=5.0) for k, n in enumerate(needs))
    state = ReputationState.initial(names)
    plan = make_allocator(method).allocate(Problem(tasks=tasks, robots=fleet), state, seed=seed)
    placed = [a.task for a in plan.assignments]
    assert sorted(placed + list(plan.unassigned)) == sorted(t.name for t in tasks)
    assert len(set(placed)) == len(placed)
    for a in plan.assignments:
        assert sum(fleet[names.index(r)].thrust for r in a.robots) > tasks[int(a.task[1:])].need
    again = make_allocator(method).allocate(Problem(tasks=tasks, robots=fleet), state, seed=seed)
    assert again == plan


@settings(max_examples=100, deadline=None)
@given(
    st.lists(st.floats(0.1, 1.0), min_size=2, max_size=6),
    st.lists(st.sampled_from([0.0, 10.0, 40.0, 90.0, 200.0]), min_size=6, max_size=6),
)
def test_a_coalition_goes_to_the_team_of_least_expected_completion(rel, free):
    """Brute force over every pair and every start time: the clairvoyant rule places a
    box no robot moves alone on the pair of least s + d + (1/(p_a·p_b) − 1)·(R + d)
    (alike robots, so every minimal coalition is a pair and d is the same)."""
    fleet = tuple(
        Robot(name=f"R{k + 1}", thrust=5.0, speed=0.5, available=free[k], reliability=r)
        for k, r in enumerate(rel)
    )
    task = Task(name="D", need=7.0, distance=20.0)
    plan = make_allocator("clairvoyant", interval=30.0).allocate(
        Problem(tasks=(task,), robots=fleet, window=30.0), None
    )
    (a,) = plan.assignments
    d, delay = task.way / 0.5, 30.0

    def cost(i, j):
        return max(free[i], free[j]) + d + (1.0 / (rel[i] * rel[j]) - 1.0) * (delay + d)

    best = min(cost(i, j) for i in range(len(rel)) for j in range(i + 1, len(rel)))
    i, j = (int(name[1:]) - 1 for name in a.robots)
    assert cost(i, j) == pytest.approx(best)
    assert a.start == pytest.approx(max(free[i], free[j]))


def test_a_coalition_waits_for_a_reliable_pair_when_it_pays():
    """R1, R2 (0.9 each) free at 40 s, R3, R4 (0.3) free now: the coalition waits
    (40 + 40 + (1/0.81 − 1)·70 ≈ 96 s expected against 0 + 40 + (1/0.09 − 1)·70 ≈ 748 s);
    the earliest free pair, the rule before 2026-12-23, took R3 + R4."""
    names = ["R1", "R2", "R3", "R4"]
    state = _state(names, [9, 9, 1, 1], [1, 1, 9, 9])
    fleet = tuple(
        Robot(name=n, thrust=5.0, speed=0.5, available=state.clock + f, reliability=r)
        for n, (r, f) in zip(names, [(0.9, 40.0), (0.9, 40.0), (0.3, 0.0), (0.3, 0.0)], strict=True)
    )
    task = Task(name="D", need=7.0, distance=20.0)
    for method in ("clairvoyant", "tail"):
        plan = make_allocator(method, interval=30.0).allocate(
            Problem(tasks=(task,), robots=fleet, window=30.0, time=state.clock), state
        )
        assert plan.assignments[0].robots == ("R1", "R2"), method


# ------------------------------------------------- the fast coalition search


@settings(max_examples=150, deadline=None)
@given(
    st.lists(st.sampled_from([0.5, 1.0, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0]), min_size=1, max_size=40),
    st.floats(0.5, 30.0),
    st.sampled_from([0, 3, 10, 100]),
    st.data(),
)
def test_growing_coalitions_answer_as_minimal_coalition(thrust, need, limit, data):
    """Robots join in a random order; after each batch :class:`GrowingCoalitions` gives
    what :func:`minimal_coalition` gives over the joined robots (ties in thrust and score
    included: both come from small sets)."""
    n = len(thrust)
    score = data.draw(
        st.lists(st.sampled_from([-2.0, -1.0, -0.5, -0.1, 0.0]), min_size=n, max_size=n)
    )
    joining = data.draw(st.permutations(range(n)))
    cuts = sorted(data.draw(st.lists(st.integers(0, n), max_size=6)))
    pool = GrowingCoalitions(thrust, score, exact_limit=limit)
    eligible = np.zeros(n, dtype=bool)
    done = 0
    for cut in [*cuts, n]:
        batch = list(joining[done:cut])
        if batch:
            pool.add(batch)
            eligible[batch] = True
            done = cut
        expected = minimal_coalition(thrust, need, score, eligible, exact_limit=limit)
        assert pool.best(need) == expected


@settings(max_examples=100, deadline=None)
@given(st.lists(st.floats(0.5, 6.0), min_size=3, max_size=60), st.floats(3.0, 25.0), st.data())
def test_the_array_greedy_fill_chooses_as_the_loop(th, need, data):
    """Over the eligible robots and at the minimal size, as :func:`minimal_coalition`
    calls it."""
    score = data.draw(st.lists(st.floats(-3.0, 0.0), min_size=len(th), max_size=len(th)))
    th_a, sc_a = np.array(th), np.array(score)
    idx = np.flatnonzero(data.draw(st.lists(st.booleans(), min_size=len(th), max_size=len(th))))
    reach = np.flatnonzero(np.cumsum(np.sort(th_a[idx])[::-1]) > need)
    if reach.size == 0 or reach[0] == 0:
        return  # no coalition, or one robot alone: the greedy fill is not asked
    size = int(reach[0]) + 1
    assert _greedy(th_a, sc_a, idx, need, size) == _greedy_plain(th_a, sc_a, idx, need, size)


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(NEW), st.integers(0, 2**31 - 1))
def test_the_fast_coalition_search_plans_as_the_plain_one(method, seed):
    """Random fleets of 20-60 robots (more pairs than :data:`EXACT_TEAMS`, so the greedy
    fill is used too) and 30 tasks, a fifth of them for a coalition, with some history in
    the state: the whole plan is the same with :func:`place_team` and with
    :func:`place_team_plain`."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(20, 61))
    names = [f"R{i}" for i in range(n)]
    fleet = tuple(
        Robot(
            name=names[i],
            thrust=float(rng.choice([1.0, 2.0, 3.0, 4.5, 6.0])),
            speed=float(rng.uniform(0.2, 1.0)),
            available=float(rng.choice([0.0, 0.0, 10.0, 25.0, rng.uniform(0, 60)])),
            reliability=float(rng.uniform(0.3, 0.95)),
        )
        for i in range(n)
    )
    needs = rng.uniform(0.5, 5.5, 30)
    heavy = rng.random(30) < 0.2
    needs[heavy] = rng.uniform(6.5, 14.0, int(heavy.sum()))
    tasks = tuple(
        Task(name=f"T{k}", need=float(nd), distance=float(d))
        for k, (nd, d) in enumerate(zip(needs, rng.uniform(1, 20, 30), strict=True))
    )
    state = ReputationState.initial(names)
    pairs = rng.integers(0, n, (60, 2))
    outcomes = [
        Outcome(names[a], names[b], bool(ok))
        for (a, b), ok in zip(pairs, rng.random(60) < 0.7, strict=True)
        if a != b
    ]
    state = observe_round(state, outcomes, 10.0)
    problem = Problem(tasks=tasks, robots=fleet, window=30.0, time=state.clock)
    fast = make_allocator(method, interval=30.0).allocate(problem, state, seed=seed)
    try:
        tail_module.place_team = place_team_plain
        plain = make_allocator(method, interval=30.0).allocate(problem, state, seed=seed)
    finally:
        tail_module.place_team = place_team
    assert any(a.is_coalition for a in plain.assignments) or not heavy.any()
    assert fast == plain
