"""Allocation by the expected completion of the remaining work: ``tail``, ``thompson``
and ``clairvoyant``.

The expected-completion rule of :mod:`.expected` judges one task at a time: a robot
of success chance p costs (1 − p)/p retries of its own, so it loads the few reliable
robots and leaves the others idle, and the mission waits.  These methods judge the
whole plan instead.  A failure costs the mission time only if it extends the
mission: early in a plan another robot takes the task up while the rest of the work
goes on; near the end it delays the last delivery.  So each task, in order, goes to
the capable robot j of least

    e_j + (1 − p_j) · max(0, e_j + R + d_j − M)

e_j = wait_j + d_j its planned end (as greedy: the earliest end keeps every robot
busy), d_j = way / speed_j, R the reallocation delay (:mod:`.expected`), and M the
expected end of the remaining work, the fluid bound

    M = t + (n_tasks + Σ_j r_j · (free_j − t)) / Σ_j r_j,   r_j = p_j / d̄_j,

every robot working at its expected rate of successes r_j (d̄_j its mean duration
over the tasks).  The failure term is 0 for a task that ends early enough for a
retry (R + d) before M, and grows to (1 − p_j)·(R + d_j) in the tail, so the last
tasks go to the reliable robots and the first ones to whoever ends them first.  A
task no robot moves alone goes to the minimal coalition T of least expected
completion s_T + d_T + (1/P_T − 1)·(R + d_T), P_T the product of its members' p
(:func:`place_team`).

The methods differ only in p:

- ``tail``: p_j the posterior mean (r_j + 1)/(r_j + s_j + 2) of the state's success
  and failure evidence (each task one piece of evidence, forgotten by λ per second,
  ``params.forgetting``: what the reputation state counts of each robot);
- ``thompson``: p_j drawn from that posterior, Beta(r_j + 1, s_j + 1), once per plan
  (Thompson sampling: a robot with little evidence is sometimes drawn high and so
  tried); the draw uses ``numpy.random.default_rng(seed)`` only;
- ``clairvoyant``: p_j the hidden reliability (the same rule knowing what the others
  learn: the bound the learning methods are measured against).

Nothing here is tuned: R is the problem's window (Table 2's 30 s) as in
:mod:`.expected`, M is the fluid bound, and the posterior's prior is uniform.
"""

from __future__ import annotations

import bisect
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ltlkit.errors import LtlkitError
from reputation.allocators.base import Plan, Problem
from reputation.allocators.by_reputation import fleet_index
from reputation.allocators.coalition import GrowingCoalitions, minimal_coalition
from reputation.allocators.expected import (
    P_FLOOR,
    oracle_success,
    place_each,
    reallocation_delay,
)
from reputation.allocators.schedule import Schedule
from reputation.state import ReputationState

__all__ = [
    "TailAllocator",
    "posterior",
    "posterior_mean",
    "thompson_draw",
    "fluid_end",
    "place_team",
    "place_team_plain",
    "TailRuleAllocator",
    "ThompsonAllocator",
    "ClairvoyantAllocator",
]

FloatArray = NDArray[np.float64]
#: Up to this many candidate coalitions :func:`place_team` compares them all; beyond,
#: :func:`minimal_coalition`'s greedy fill by p (the search's cost for 10,000 tasks
#: and 1,000 robots: docs/reputation.md, "Speed").
EXACT_TEAMS = 100
Predict = Callable[[Problem, ReputationState | None, int | None], FloatArray]


def posterior(problem: Problem, state: ReputationState | None) -> tuple[FloatArray, FloatArray]:
    """Beta(a, b) per fleet robot: a = r + 1, b = s + 1, the state's evidence forgotten
    to the plan's time (uniform prior; a robot never seen has Beta(1, 1))."""
    if state is None:
        raise LtlkitError("this method needs a reputation state (its evidence)")
    ev = state.evidence[fleet_index(problem, state)]
    ev = ev * state.params.forgetting ** max(0.0, problem.time - state.clock)
    return ev[:, 0] + 1.0, ev[:, 1] + 1.0


def posterior_mean(
    problem: Problem, state: ReputationState | None, seed: int | None = None
) -> FloatArray:
    """p_j = (r + 1)/(r + s + 2), floored at :data:`~.expected.P_FLOOR`."""
    a, b = posterior(problem, state)
    return np.maximum(a / (a + b), P_FLOOR)


def thompson_draw(
    problem: Problem, state: ReputationState | None, seed: int | None = None
) -> FloatArray:
    """p_j ~ Beta(r + 1, s + 1) from ``numpy.random.default_rng(seed)`` (seed 0 if
    none), floored at :data:`~.expected.P_FLOOR`."""
    a, b = posterior(problem, state)
    rng = np.random.default_rng(0 if seed is None else seed)
    return np.maximum(rng.beta(a, b), P_FLOOR)


def _clairvoyant(
    problem: Problem, state: ReputationState | None, seed: int | None = None
) -> FloatArray:
    return oracle_success(problem, state)


def fluid_end(problem: Problem, p: FloatArray, free: FloatArray) -> float:
    """M: the expected end of the remaining work if every robot works at its expected
    rate of successes p_j / d̄_j (module docs)."""
    if not problem.tasks:
        return problem.time
    way = float(np.mean([t.way for t in problem.tasks]))
    speed = np.array([r.speed for r in problem.robots], dtype=float)
    rate = p * speed / max(way, 1e-9)
    t = problem.time
    return t + (len(problem.tasks) + float(np.sum(rate * (free - t)))) / float(np.sum(rate))


@dataclass(frozen=True)
class TailAllocator:
    """Each task to the capable robot of least planned end plus expected tail cost
    of a failure (module docs)."""

    name: str
    predict: Predict
    reallocation_delay: float | None = None

    def allocate(
        self, problem: Problem, state: ReputationState | None = None, *, seed: int | None = None
    ) -> Plan:
        p = self.predict(problem, state, seed)
        delay = reallocation_delay(problem, self.reallocation_delay)
        schedule = Schedule(problem)
        end = fluid_end(problem, p, schedule.free)

        fail = 1.0 - p
        late = np.empty_like(p)

        def cost(start: FloatArray, release: float, duration: FloatArray) -> FloatArray:
            finish = start + duration
            # finish + (1 − p)·max(0, finish + R + d − M), the same operations in place
            out = np.add(finish, delay, out=late)
            out += duration
            out -= end
            np.maximum(out, 0.0, out=out)
            out *= fail
            out += finish
            return out

        return place_each(
            problem,
            schedule,
            p,
            np.log(p),
            cost,
            self.name,
            team=lambda k, release: place_team(schedule, k, p, delay, release),
        )


def place_team(schedule: Schedule, k: int, p: FloatArray, delay: float, release: float) -> None:
    """Task k, which no robot moves alone, to the minimal coalition T of least expected
    completion s_T + d_T + (1/P_T − 1)·(R + d_T), P_T = Π_{j∈T} p_j (every member must
    succeed), s_T the time its members are free, d_T = way / the slowest member's speed.

    A coalition's retries are again coalitions, and with P_T as low as the product of
    two middling robots the chain of retries, not one retry, sets the task's end: the
    expected-completion rule of :mod:`.expected` on teams.  The candidates: for each
    time s at which another robot becomes free, the minimal coalition of highest P
    among the robots free by s (:func:`minimal_coalition`, by the mean of log p),
    re-sought only when a robot of higher p than the current best team's weakest
    member joins, until s + d alone exceeds the best cost found (every pair compared
    up to :data:`EXACT_TEAMS` of them).  The robots free by s only grow with s, so the
    search keeps them in a :class:`~.coalition.GrowingCoalitions`, which gives
    :func:`minimal_coalition`'s answers without recomputing them over the fleet at
    every s; :func:`place_team_plain` is the same search with
    :func:`minimal_coalition` called at each s (the reference, same plans)."""
    _place_team(schedule, k, p, delay, release, growing=True)


def place_team_plain(
    schedule: Schedule, k: int, p: FloatArray, delay: float, release: float
) -> None:
    """:func:`place_team` with :func:`minimal_coalition` over the robots free by s at
    each s (the reference the fast search is tested against)."""
    _place_team(schedule, k, p, delay, release, growing=False)


def _place_team(
    schedule: Schedule, k: int, p: FloatArray, delay: float, release: float, *, growing: bool
) -> None:
    problem = schedule.problem
    task = problem.tasks[k]
    logp = np.log(p)
    start = np.maximum(schedule.free, release)
    order = np.argsort(start, kind="stable")
    times = start[order]
    last = np.r_[times[1:] != times[:-1], True]  # the last robot free at each time
    joining = np.maximum.reduceat(logp[order], np.r_[0, np.flatnonzero(last)[:-1] + 1])
    fastest = task.way / float(schedule.speed.max())
    pool = GrowingCoalitions(schedule.thrust, logp, exact_limit=EXACT_TEAMS) if growing else None
    speeds, chances, logs = schedule.speed.tolist(), p.tolist(), logp.tolist()
    joined = 0
    free_times = times.tolist()
    by_start = order.tolist()
    best: tuple[float, tuple[int, ...], float] | None = None
    weakest = -np.inf
    for s, top in zip(times[last].tolist(), joining.tolist(), strict=True):
        if best is not None and s + fastest >= best[0]:
            break
        if best is not None and top <= weakest:
            continue  # no robot joining at s can raise the best team's P
        if pool is None:
            team = minimal_coalition(
                schedule.thrust, task.need, logp, start <= s, exact_limit=EXACT_TEAMS
            )
        else:
            now = bisect.bisect_right(free_times, s, joined)
            if now > joined:
                pool.add(by_start[joined:now])
                joined = now
            team = pool.best(task.need)
        if team is None:
            continue
        d = task.way / min(speeds[j] for j in team)
        chance = 1.0
        for j in team:  # as np.prod: in order
            chance *= chances[j]
        cost = s + d + (1.0 / chance - 1.0) * (delay + d)  # expected completion
        if best is None or cost < best[0]:
            best = (cost, team, s)
            weakest = min(logs[j] for j in team)
    if best is None:
        schedule.unassigned.append(k)
        return
    _, team, s = best
    schedule.place(k, team, s, float(np.mean(logp[list(team)])))


def TailRuleAllocator(reallocation_delay: float | None = None) -> TailAllocator:  # noqa: N802
    """``tail``: the remaining-work rule with the posterior mean."""
    return TailAllocator("tail", posterior_mean, reallocation_delay)


def ThompsonAllocator(reallocation_delay: float | None = None) -> TailAllocator:  # noqa: N802
    """``thompson``: the remaining-work rule with p drawn from the posterior."""
    return TailAllocator("thompson", thompson_draw, reallocation_delay)


def ClairvoyantAllocator(reallocation_delay: float | None = None) -> TailAllocator:  # noqa: N802
    """``clairvoyant``: the remaining-work rule with the hidden reliabilities."""
    return TailAllocator("clairvoyant", _clairvoyant, reallocation_delay)
