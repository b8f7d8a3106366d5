"""The expected-completion methods (reputation, beta, oracle) and the greedy control."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reputation.allocators import METHODS, Problem, Robot, Task, allocate
from reputation.allocators.expected import DEFAULT_DELAY, P_FLOOR
from reputation.params import ReputationParams
from reputation.queries import overall_row
from reputation.state import ReputationState
from reputation.update import Outcome, observe_round
from tests.test_allocators import _state_for, problems


def _expected_completion(p, robots, task, release, free, delay):
    out = []
    for r, pj, f in zip(robots, p, free, strict=True):
        d = task.distance / r.speed
        start = max(f, release)
        out.append(start - release + d + (1 - pj) / pj * (d + delay))
    return np.array(out)


def _check_choices(problem, plan, p, delay):
    free = {r.name: max(r.available, problem.time) for r in problem.robots}
    for task in problem.tasks:
        a = plan.by_task.get(task.name)
        if a is None:
            continue
        release = max(problem.time, task.window[0]) if task.window else problem.time
        if len(a.robots) == 1:
            capable = [k for k, r in enumerate(problem.robots) if r.thrust > task.need]
            cost = _expected_completion(
                p, problem.robots, task, release, [free[r.name] for r in problem.robots], delay
            )
            chosen = [r.name for r in problem.robots].index(a.robots[0])
            assert cost[chosen] == pytest.approx(min(cost[k] for k in capable))
        for r in a.robots:
            free[r] = a.end


@settings(max_examples=60)
@given(problems(), st.integers(0, 3))
def test_reputation_minimises_the_expected_completion_with_p_from_gamma(problem, seed):
    state = _state_for(problem, seed)
    plan = allocate(problem, "reputation", state)
    names = [r.name for r in problem.robots]
    commander = names[int(np.argmax(state.omega))]
    p = np.maximum(overall_row(state, commander, problem.time), P_FLOOR)
    _check_choices(problem, plan, p, DEFAULT_DELAY)


@settings(max_examples=60)
@given(problems(), st.lists(st.floats(0.0, 1.0), min_size=5, max_size=5))
def test_oracle_uses_the_hidden_reliabilities_and_nobody_else_does(problem, rel):
    hidden = replace(
        problem,
        robots=tuple(replace(r, reliability=x) for r, x in zip(problem.robots, rel, strict=False)),
    )
    state = _state_for(problem)
    plan = allocate(hidden, "oracle", state)
    _check_choices(hidden, plan, np.maximum(rel[: len(problem.robots)], P_FLOOR), DEFAULT_DELAY)
    for method in sorted(set(METHODS) - {"oracle", "clairvoyant"}):  # the two that may read it
        assert allocate(hidden, method, state, seed=1) == allocate(problem, method, state, seed=1)


def test_a_busy_reliable_robot_beats_a_free_unreliable_one():
    robots = (
        Robot(name="good", thrust=5.0, available=10.0, reliability=0.95),
        Robot(name="poor", thrust=5.0, available=0.0, reliability=0.3),
    )
    problem = Problem(tasks=(Task(name="T", need=1.0, distance=20.0),), robots=robots)
    state = ReputationState.initial(["good", "poor"], omega=[0.5, 0.5])
    assert allocate(problem, "oracle", state).by_task["T"].robots == ("good",)
    assert allocate(problem, "greedy", state).by_task["T"].robots == ("poor",)
    assert allocate(problem, "reputation-paper", state).by_task["T"].robots == ("poor",)
    # the reputation method, once Γ has learnt the difference, waits too
    names = ["good", "poor", "boss"]
    learnt = ReputationState.initial(names, groups=["G"] * 3, omega=[0.5, 0.5, 0.9])
    t = 0.0
    for k in range(30):
        t += 30.0
        learnt = observe_round(
            learnt, [Outcome("boss", "good", True), Outcome("boss", "poor", k % 3 == 0)], t
        )
    three = Problem(
        tasks=problem.tasks,
        robots=(*robots, Robot(name="boss", thrust=0.5)),
        allocator="boss",
        time=t,
    )
    three = replace(
        three, robots=tuple(replace(r, available=t + r.available) for r in three.robots)
    )
    assert allocate(three, "reputation", learnt).by_task["T"].robots == ("good",)
    assert allocate(three, "reputation-paper", learnt).by_task["T"].robots == ("poor",)


@settings(max_examples=60)
@given(
    st.lists(st.tuples(st.integers(0, 2), st.booleans(), st.floats(0.0, 900.0)), max_size=10),
    st.floats(0.5, 1.0),
    st.floats(0.0, 2000.0),
)
def test_beta_is_josang_ismail_with_forgetting(history, lam, wait):
    """E = (r + 1)/(r + s + 2), r and s discounted by λ per second of age; one piece
    of evidence per robot per round however many robots rated it."""
    names = ["A", "B", "C"]
    params = ReputationParams(forgetting=lam)
    state = ReputationState.initial(names, params=params)
    r, s = np.zeros(3), np.zeros(3)
    t = 0.0
    for j, ok, gap in history:
        t += gap
        raters = [x for x in names if x != names[j]]
        state = observe_round(state, [Outcome(x, names[j], ok) for x in raters], t)
        r, s = r * lam**gap, s * lam**gap
        r[j] += ok
        s[j] += not ok
    now = t + wait
    r, s = r * lam**wait, s * lam**wait
    robots = tuple(Robot(name=n, thrust=5.0, available=now) for n in names)
    problem = Problem(tasks=(Task(name="T", need=1.0),), robots=robots, time=now)
    plan = allocate(problem, "beta", state)
    chosen = names.index(plan.assignments[0].robots[0])
    expected = (r + 1) / (r + s + 2)
    assert plan.assignments[0].score == pytest.approx(expected[chosen], rel=1e-9)
    assert expected[chosen] == pytest.approx(expected.max(), rel=1e-9)  # equal robots otherwise


@settings(max_examples=60)
@given(problems(), st.integers(0, 3), st.integers(0, 3))
def test_greedy_ignores_reputation_and_takes_the_earliest_free(problem, s1, s2):
    plan = allocate(problem, "greedy", _state_for(problem, s1))
    assert plan == allocate(problem, "greedy", _state_for(problem, s2))
    assert plan == allocate(problem, "greedy", None)
    free = {r.name: max(r.available, problem.time) for r in problem.robots}
    for task in problem.tasks:
        a = plan.by_task.get(task.name)
        if a is None:
            continue
        release = max(problem.time, task.window[0]) if task.window else problem.time
        if len(a.robots) == 1:
            capable = [r.name for r in problem.robots if r.thrust > task.need]
            earliest = min(max(free[c], release) for c in capable)
            assert a.start == pytest.approx(earliest)
            first = next(c for c in capable if max(free[c], release) <= earliest)
            assert a.robots == (first,)
        for r in a.robots:
            free[r] = a.end
