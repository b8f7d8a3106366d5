"""``simulate``: one seeded run of a mission, the entry point of :mod:`sim`.

Pure in the sense the comparisons need: the result depends only on the mission, the
method, the seed and the optional starting state (no global state, no global random
generator; pymunk is deterministic for the same sequence of operations), the input
can be rebuilt in a worker and the :class:`~sim.executor.result.SimulationResult` pickles.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

from ltlkit.decomposition import DecompositionReport, decompose
from ltlkit.errors import LtlkitError
from ltlkit.spec import Mission, load_mission
from reputation.allocators import METHODS, Assignment, Plan, Problem, make_allocator
from reputation.fleet import params_from_mission, problem_from_mission, state_from_mission
from reputation.ledger import Ledger
from reputation.state import ReputationState
from sim.executor.executor import execute, start
from sim.executor.gating import Gate
from sim.executor.monitor import task_monitor, task_of
from sim.executor.result import SimulationResult
from sim.executor.run import RunState
from sim.physics.layout import Layout, make_layout
from sim.settings import SimSettings, settings_from_mission

__all__ = [
    "simulate",
    "prepare",
    "homologous_plan",
    "approach_estimates",
    "with_approach",
    "max_time_bound",
    "commander_of",
]


def approach_estimates(layout: Layout) -> tuple[float, ...]:
    """Per box, a robot's way besides pushing it, m: out from a home in area 1 to the
    place behind the box's spot and back from the box's goal in area 3 to that home
    (route lengths of :meth:`Layout.route`), averaged over the robots' homes.  A robot
    between tasks is on its way back from area 3, so this is its way per task
    (docs/simulation.md, "Expected durations")."""
    back = layout.box_size / 2 + layout.robot_radius

    def length(start: tuple[float, float], points: list[tuple[float, float]]) -> float:
        total, (x, y) = 0.0, start
        for px, py in points:
            total += math.hypot(px - x, py - y)
            x, y = px, py
        return total

    # the way back depends on the box only through its goal (its lane's): one
    # length per goal and home, computed once and added home by home
    back_from: dict[tuple[tuple[float, float], int], float] = {}
    out = []
    for k, (sx, sy) in enumerate(layout.spots):
        place = (sx - back, sy)
        goal = layout.goal(k)
        total = 0.0
        for h, home in enumerate(layout.homes):
            total += length(home, layout.route(home, place, lane=layout.lane_of[k]))
            way_back = back_from.get((goal, h))
            if way_back is None:
                way_back = back_from[goal, h] = length(goal, layout.route(goal, home, lane=None))
            total += way_back
        out.append(total / max(1, len(layout.homes)))
    return tuple(out)


def with_approach(problem: Problem, layout: Layout) -> Problem:
    """``problem`` with each task's ``approach`` from :func:`approach_estimates`, so
    that every method expects a task to take (approach + moving distance) / speed."""
    ways = approach_estimates(layout)
    return replace(
        problem,
        tasks=tuple(replace(t, approach=a) for t, a in zip(problem.tasks, ways, strict=True)),
    )


def homologous_plan(mission: Mission, time: float = 0.0, problem: Problem | None = None) -> Plan:
    """§4.1's first assignment: box k to robot k mod n, all at ``time`` (not before a
    box's t_b), before any allocation; a robot that cannot push its box forwards it.
    The expected ends take the ways of ``problem``'s tasks (default: the spec's)."""
    problem = problem or problem_from_mission(mission, time=time)
    robots = mission.robots
    out = []
    for k, box in enumerate(mission.boxes):
        robot = robots[k % len(robots)]
        start = time if box.window is None else max(time, time + box.window[0])
        out.append(
            Assignment(
                task=box.name,
                robots=(robot.name,),
                start=start,
                end=start + problem.tasks[k].way / robot.speed,
                deadline=None if box.window is None else time + box.window[1],
            )
        )
    return Plan(method="homologous", assignments=tuple(out))


def simulate(
    mission: Mission | str | os.PathLike[str],
    *,
    method: str | None = None,
    seed: int = 0,
    state: ReputationState | None = None,
    ledger: Ledger | None = None,
    failures: bool | None = None,
    max_time: float | None = None,
    frame_interval: float | None = None,
    monitor: bool = True,
    settings: SimSettings | None = None,
    plan: Plan | None = None,
    check: DecompositionReport | None = None,
) -> SimulationResult:
    """Run ``mission`` once: allocate with ``method``, execute in pymunk, monitor.

    The parameters are those of :func:`prepare`, which builds the run; this runs it.
    """
    return execute(
        prepare(
            mission,
            method=method,
            seed=seed,
            state=state,
            ledger=ledger,
            failures=failures,
            max_time=max_time,
            frame_interval=frame_interval,
            monitor=monitor,
            settings=settings,
            plan=plan,
            check=check,
        )
    )


def prepare(
    mission: Mission | str | os.PathLike[str],
    *,
    method: str | None = None,
    seed: int = 0,
    state: ReputationState | None = None,
    ledger: Ledger | None = None,
    failures: bool | None = None,
    max_time: float | None = None,
    frame_interval: float | None = None,
    monitor: bool = True,
    settings: SimSettings | None = None,
    plan: Plan | None = None,
    check: DecompositionReport | None = None,
) -> RunState:
    """The run of ``mission``, allocated with ``method`` and ready to
    :func:`~sim.executor.executor.execute`.

    Parameters
    ----------
    mission:
        A :class:`~ltlkit.spec.Mission` or the path of its spec file.
    method:
        An allocation method (:data:`reputation.METHODS`); default: the spec's.
    seed:
        The run's seed: the random method's draws, reallocations and each robot's
        breakdowns come from ``random.Random`` streams derived from it (one stream per
        robot, so runs of different methods on one seed share the robots' luck).
    state:
        The reputation state to start from (default: the spec's initial state, eqs.
        15-18); its clock is the run's time 0.
    ledger:
        If given, every collaboration round is also written to it.
    failures:
        Draw breakdowns from the hidden reliabilities (default: ``[simulation]
        failures``, true unless the spec says otherwise).
    max_time:
        The simulated-time limit, s (default: ``[simulation] max_time`` or a bound).
    frame_interval:
        Record a :class:`~sim.executor.result.Frame` every so many simulated seconds (for
        :mod:`sim.render`); none by default.
    monitor:
        Check the trace against A_S and each P_i while running (missions with a
        ``[task]``; a task that does not decompose is an error).  A mission whose
        task decomposes is gated either way: each robot acts on its P_i
        (:mod:`sim.executor.gating`).
    settings:
        Override the spec's ``[simulation]`` table.
    plan:
        The first assignment to execute (e.g. from :func:`reputation.allocate`)
        instead of the method's; reallocations still follow ``method``.
    check:
        The mission's decomposition report, if already computed
        (:func:`ltlkit.check`): the monitors are built from it, not decomposed again.

    Raises
    ------
    LtlkitError
        Bad input: an unknown method, an auction without bids, a bad
        ``[simulation]`` table, a task that does not decompose.
    """
    if not isinstance(mission, Mission):
        mission = load_mission(Path(mission))
    name = method or mission.allocation.method
    if name not in METHODS:
        raise mission.spec_error(
            f"unknown allocation method '{name}'; choose one of {', '.join(METHODS)}",
            "allocation.method",
        )
    if name == "auction" and mission.bids is None:
        raise mission.spec_error("the auction needs a bid matrix: add 'bids' to the spec", "bids")
    if not mission.boxes:
        raise mission.spec_error("the mission has no boxes to push", "boxes")
    config = settings or settings_from_mission(mission)
    if failures is not None or max_time is not None:
        values = dict(config.__dict__)
        if failures is not None:
            values["failures"] = failures
        if max_time is not None:
            values["max_time"] = max_time
        config = SimSettings(**values)
    if state is None:
        state = state_from_mission(mission, params_from_mission(mission))
    missing = [r for r in mission.robot_names() if r not in state.robots]
    if missing:
        raise LtlkitError(f"robots not in the reputation state: {', '.join(missing)}")
    t0 = state.clock
    distances = [
        mission.allocation.distance if b.distance is None else b.distance for b in mission.boxes
    ]
    layout = make_layout(mission.robots, mission.boxes, distances, config)
    problem = with_approach(problem_from_mission(mission, time=t0), layout)
    allocator = make_allocator(name, interval=mission.allocation.interval)
    homologous = plan is None and config.opening == "homologous"
    if plan is None:
        plan = (
            homologous_plan(mission, t0, problem)
            if homologous
            else allocator.allocate(problem, state, seed=seed)
        )
    checker = None
    gate = None
    if mission.task is not None:
        found = None if check is not None else task_of(mission)
        if check is None and found is not None:
            check = decompose(found[0], found[1], agents=mission.robot_names())
        checker = task_monitor(mission, report=check) if monitor else None
        if check is not None and check.decomposable:
            gate = Gate(
                [(s.agent, s.automaton, s.events) for s in check.subtasks],
                mission.robot_names(),
                [b.name for b in mission.boxes],
            )
    return start(
        mission,
        method=name,
        seed=seed,
        allocator=allocator,
        problem=problem,
        plan=plan,
        homologous=homologous,
        state=state,
        commander=commander_of(problem, state),
        layout=layout,
        settings=config,
        max_time=max_time_bound(layout, distances, [r.speed for r in mission.robots], config),
        ledger=ledger,
        monitor=checker,
        gate=gate,
        frame_interval=frame_interval,
    )


def max_time_bound(
    layout: Layout, distances: Sequence[float], speeds: Sequence[float], settings: SimSettings
) -> float:
    """A generous simulated-time limit: every box done one after another by the
    slowest robot, three times over, plus 10 minutes."""
    if settings.max_time is not None:
        return settings.max_time
    slow = min(speeds) if speeds else 1.0
    height = max(layout.lanes) - min(layout.lanes) if layout.lanes else 0.0
    trip = [2 * (layout.x3 + height) + d for d in distances]
    return 3 * sum(t / slow + 2 * settings.stall_time + 10 for t in trip) + 600.0


def commander_of(problem: Problem, state: ReputationState) -> str:
    """The allocating robot: the spec's, or the one of highest Ω (§4.1)."""
    from reputation.allocators.by_reputation import default_allocator

    try:
        return problem.robots[default_allocator(problem, state)].name
    except LtlkitError:
        return problem.robots[0].name
