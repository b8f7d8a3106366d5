"""``plan(mission)``: every robot's plan for a planning mission (``docs/planning.md``).

A mission whose robots carry their own ``task`` (LTL over atoms) is planned robot by
robot (:func:`~ltlkit.planning.single.optimal_walk`), in parallel on local worker
processes or a Dask cluster for many robots (:func:`ltlkit.parallel.run_many`).  A
mission with one global ``[task]`` over events and no robot tasks goes to
:func:`ltlkit.planning.team.plan_global`.  Every plan is certified before it is
returned: its word satisfies the task on lasso semantics.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from ltlkit.errors import LimitError, LtlkitError, LtlSyntaxError, SpecError
from ltlkit.ltl.formula import Formula
from ltlkit.planning.lasso import lasso_costs, recut
from ltlkit.planning.single import MAX_STATES, NoWalk, Walk, optimal_walk
from ltlkit.planning.values import NoPlan, Plan, RobotPlan
from ltlkit.planning.workspace import Workspace
from ltlkit.spec.schema import check_integer, check_keys, check_number

if TYPE_CHECKING:
    from ltlkit.spec import Mission

__all__ = ["plan", "plan_robot", "RobotJob", "PlanSettings", "plan_settings"]

_PLAN_KEYS = ("suffix_weight", "max_states")

#: Robots planned in this process below this many (a worker pool costs more to start).
PARALLEL_FROM = 8


@dataclass(frozen=True)
class PlanSettings:
    """The ``[plan]`` table: the suffix weight β and the bound on the product's states."""

    suffix_weight: float = 1.0
    max_states: int = MAX_STATES


def plan_settings(mission: Mission) -> PlanSettings:
    """The mission's ``[plan]`` table, checked (mistakes name the key and line)."""
    table: Mapping[str, Any] = getattr(mission, "plan", None) or {}
    check_keys(table, _PLAN_KEYS, "plan", mission.spec_error)
    beta = check_number(
        table.get("suffix_weight", 1.0), "plan.suffix_weight", mission.spec_error, low=0.0,
        what="the weight of the suffix's cost",
    )
    states = check_integer(
        table.get("max_states", MAX_STATES), "plan.max_states", mission.spec_error, low=1
    )
    return PlanSettings(beta, states)


@dataclass(frozen=True)
class RobotJob:
    """One robot's planning problem, picklable for a worker process."""

    robot: str
    workspace: Workspace
    start: int
    task: Formula
    speed: float
    suffix_weight: float
    max_states: int


def plan_robot(job: RobotJob) -> RobotPlan | NoPlan:
    """The least-cost certified plan of one robot, or why there is none."""
    from ltlkit.translation.translator import translate

    ws = job.workspace
    try:
        automaton = translate(job.task)
        found = optimal_walk(
            ws, automaton, job.start, beta=job.suffix_weight, max_states=job.max_states
        )
    except LimitError as exc:
        exc.message = f"{job.robot}: {exc.message}"
        raise
    if isinstance(found, NoWalk):
        return NoPlan(
            robot=job.robot,
            reasons=found.reasons + _atom_reasons(job),
            product_states=found.product_states,
        )
    _certify(job, found)
    return _robot_plan(job, _without_stays(job, found))


def _holds(job: RobotJob, prefix: tuple[int, ...], cycle: tuple[int, ...]) -> bool:
    """Does the walk ``prefix · cycle^ω`` satisfy the task (lasso semantics)?"""
    from ltlkit.automata.alphabet import Propositional
    from ltlkit.ltl.semantics import Lasso, satisfies

    sigma = Propositional(job.task.atoms())
    regions = job.workspace.regions
    names = set(sigma.names)

    def letters(path: tuple[int, ...]) -> tuple[int, ...]:
        return tuple(sigma.letter_of(regions[i].atoms & names) for i in path)

    return satisfies(job.task, Lasso(letters(prefix), letters(cycle)), sigma)


def _certify(job: RobotJob, walk: Walk) -> None:
    """The plan's word satisfies the task on lasso semantics, or this is a bug."""
    if not _holds(job, walk.prefix, walk.cycle):
        raise AssertionError(f"the plan of {job.robot} does not satisfy its task {job.task}")


def _without_stays(job: RobotJob, walk: Walk) -> Walk:
    """``walk`` without the free stays it can do without: a search may wait a step where
    waiting costs nothing; the plan reads better without, at the same cost."""
    ws = job.workspace
    prefix, cycle = walk.prefix, walk.cycle
    changed = True
    while changed:
        changed = False
        ring = [*prefix, *cycle, cycle[0]]
        for i in range(len(ring) - 1):
            if ring[i] != ring[i + 1] or ws.cost(ring[i], ring[i]) != 0:
                continue
            if i < len(prefix):  # a stay inside the prefix, or into the cycle's first region
                u, v = prefix[:i] + prefix[i + 1 :], cycle
            elif len(cycle) > 1:
                k = i - len(prefix)
                v = cycle[:k] + cycle[k + 1 :] if k + 1 < len(cycle) else cycle[:-1]
                u = prefix
            else:
                continue
            if u and _holds(job, u, v):
                u, v = recut(u, v)
                prefix, cycle, changed = u, v, True
                break
    if (prefix, cycle) == (walk.prefix, walk.cycle):
        return walk
    pre, suf = lasso_costs(ws, prefix, cycle)
    assert abs(pre + job.suffix_weight * suf - walk.cost) <= 1e-9 * max(1.0, walk.cost)
    return Walk(prefix, cycle, pre, suf, walk.cost, walk.product_states, walk.exact)


def _robot_plan(job: RobotJob, walk: Walk) -> RobotPlan:
    ws = job.workspace
    path = [*walk.prefix, *walk.cycle, walk.cycle[0]]
    times = [0.0]
    for a, b in zip(path, path[1:], strict=False):
        times.append(times[-1] + ws.distance(a, b) / job.speed)
    k = len(walk.prefix)
    return RobotPlan(
        robot=job.robot,
        prefix=tuple(ws.names[i] for i in walk.prefix),
        suffix=tuple(ws.names[i] for i in walk.cycle),
        prefix_cost=walk.prefix_cost,
        suffix_cost=walk.cycle_cost,
        cost=walk.cost,
        times=tuple(times[:-1]),
        prefix_time=times[k],
        suffix_time=times[-1] - times[k],
        speed=job.speed,
        exact=walk.exact,
        product_states=walk.product_states,
    )


def _atom_reasons(job: RobotJob) -> tuple[str, ...]:
    """Sentences naming the task's atoms that the robot cannot see."""
    ws = job.workspace
    reach = ws.reachable_from(job.start)
    out = []
    for atom in job.task.atoms():
        where = [i for i, r in enumerate(ws.regions) if atom in r.atoms]
        if not where:
            out.append(f"no region carries the atom '{atom}'")
        elif not any(i in reach for i in where):
            names = ", ".join(ws.names[i] for i in where[:5])
            out.append(
                f"the atom '{atom}' holds only at regions that {job.robot} cannot reach "
                f"from {ws.names[job.start]} ({names}{', ...' if len(where) > 5 else ''})"
            )
    return tuple(out)


def plan(
    mission: Mission | str,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    max_states: int | None = None,
    suffix_weight: float | None = None,
    progress: bool = False,
) -> Plan:
    """Every robot's plan (see the module doc); ``max_states`` and ``suffix_weight``
    override the spec's ``[plan]`` table.  Raises :class:`SpecError` for a mission
    that is not a planning mission or has bad planning keys.

    ``mission`` is a loaded :class:`~ltlkit.spec.Mission` or the path of its spec.
    """
    if isinstance(mission, str):
        from ltlkit.spec import load_mission

        mission = load_mission(mission)
    settings = plan_settings(mission)
    if suffix_weight is not None and not (math.isfinite(suffix_weight) and suffix_weight >= 0):
        raise LtlkitError(f"the suffix weight must be a finite number >= 0, not {suffix_weight}")
    beta = settings.suffix_weight if suffix_weight is None else suffix_weight
    bound = settings.max_states if max_states is None else max_states
    try:
        return _plan(mission, beta, bound, workers, scheduler, progress)
    except LimitError as exc:
        if exc.key == "plan.max_states":  # say where the bound that was passed came from
            if max_states is not None:
                exc.message += " (the bound given: --max-states)"
                exc.file, exc.key = "command line", None
            elif "max_states" in mission.plan:
                exc.file, exc.line = mission.file, mission.source.line_of("plan.max_states")
            else:
                exc.message += f" (the default bound, {MAX_STATES:,}; set [plan] max_states)"
                exc.key = None
        raise


def _plan(
    mission: Mission,
    beta: float,
    bound: int,
    workers: int | None,
    scheduler: str | None,
    progress: bool,
) -> Plan:
    from ltlkit.planning.workspace_read import start_of, workspace_from_mission

    workspace = workspace_from_mission(mission)
    if workspace is None:
        raise mission.spec_error(
            "the mission has no [workspace]: a planning mission needs regions to plan over",
            "workspace",
        )
    tasks = [(i, r) for i, r in enumerate(mission.robots) if r.task is not None]
    if not tasks:
        if mission.task is None:
            raise mission.spec_error(
                "nothing to plan: give the robots a 'task' (LTL over atoms) or the mission "
                "a global [task] over events",
                "robots",
            )
        from ltlkit.planning.team import plan_global

        return plan_global(mission, workspace, max_states=bound, suffix_weight=beta)
    jobs = []
    warnings = []
    for i, robot in tasks:
        formula = _task_formula(mission, i)
        for atom in formula.atoms():
            if atom not in workspace.atoms:
                key = f"robots[{i}].task"
                line = mission.source.line_of(key)
                warnings.append(
                    f"{key}{f' (line {line})' if line else ''}: no region carries the atom "
                    f"'{atom}' (the task may still hold, e.g. where it only forbids it)"
                )
        jobs.append(
            RobotJob(
                robot.name, workspace, start_of(mission, workspace, i), formula,
                robot.speed, beta, bound,
            )
        )
    results = _run(jobs, workers, scheduler, progress)
    notes = []
    idle = [r.name for r in mission.robots if r.task is None]
    if idle:
        notes.append(f"robots without a task, not planned: {', '.join(idle)}")
    return Plan(
        mission=mission.name,
        robots={job.robot: result for job, result in zip(jobs, results, strict=True)},
        suffix_weight=beta,
        kind="independent",
        notes=tuple(notes),
        warnings=tuple(warnings),
    )


def _run(
    jobs: list[RobotJob], workers: int | None, scheduler: str | None, progress: bool
) -> list[RobotPlan | NoPlan]:
    if scheduler is None and (workers == 1 or (workers is None and len(jobs) < PARALLEL_FROM)):
        return [plan_robot(job) for job in jobs]
    from ltlkit.parallel import run_many

    return run_many(
        plan_robot, jobs, workers=workers, scheduler=scheduler, progress=progress, label="robots"
    )


def _task_formula(mission: Mission, i: int) -> Formula:
    from ltlkit.ltl.parser import parse

    key = f"robots[{i}].task"
    text = mission.robots[i].task
    assert text is not None
    try:
        return parse(text, source=key)
    except LtlSyntaxError as exc:
        line = mission.source.line_of(key)
        raise SpecError(
            f"the task is not a formula: {exc.message}", file=mission.file, line=line, key=key
        ) from None
    except LtlkitError as exc:
        raise mission.spec_error(exc.message, key) from None
