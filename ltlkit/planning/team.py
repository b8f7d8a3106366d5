"""Many robots, one global task over events (``docs/planning.md``, "Planning";
``docs/planning-team.md`` for the rules).

:func:`plan_global` binds the task's events to robots and regions
(:mod:`~ltlkit.planning.bindings`), splits the task's conjunction into
independent groups (:mod:`~ltlkit.planning.task_groups`) and plans each group
with :func:`plan_group`:

1. a group that decomposes (``ltlkit.decomposition``) gets one route per robot in
   P_i × workspace (:mod:`~ltlkit.planning.event_search`);
2. the routes are timed jointly, partners of a rendezvous waiting for each other
   (:mod:`~ltlkit.planning.schedule`); when the robots' orders of shared events
   conflict, the routes are planned again under one common order of the shared
   events (the order of the independent routes' times, else that of a shortest
   word of A_S);
3. a group that does not decompose is planned on the team product when it has at
   most :data:`~ltlkit.planning.team_product.TEAM_PRODUCT_ROBOTS` robots, else its
   robots get :class:`NoPlan` naming the failed conditions and a repair;
4. the merged timed trace of every group is run on its A_S; a rejection is a bug
   and raises.

:func:`plan_group` is a pure function of picklable values, so groups can be
planned in other processes (:func:`global_task` and :func:`robot_starts` give its
inputs).  ``Plan.extra`` holds ``"groups"`` (each group's robots) and ``"trace"``
(the merged ``(time, event)`` trace of the co-safe groups).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType
from typing import TYPE_CHECKING

from ltlkit.automata.automaton import Automaton
from ltlkit.decomposition.checker import MAX_STATES as CHECKER_STATES
from ltlkit.decomposition.checker import decompose
from ltlkit.decomposition.verdict import DecompositionReport, Projection
from ltlkit.errors import LimitError, SpecError
from ltlkit.planning.bindings import Bindings, bind_events
from ltlkit.planning.event_search import Route, cosafe_route, lasso_route
from ltlkit.planning.schedule import Deadlock, Schedule, accepts, accepts_lasso, schedule
from ltlkit.planning.single import MAX_STATES
from ltlkit.planning.task_groups import TaskGroup, automaton_group, task_groups
from ltlkit.planning.team_plans import (
    cosafe_plan,
    lasso_plan,
    sequenced,
    shortest_word,
    staying_plan,
    time_order,
)
from ltlkit.planning.team_product import TEAM_PRODUCT_ROBOTS, team_route
from ltlkit.planning.values import NoPlan, Plan, RobotPlan
from ltlkit.planning.workspace import Workspace
from ltlkit.planning.workspace_read import start_of, workspace_from_mission

if TYPE_CHECKING:
    from ltlkit.spec import Mission

__all__ = [
    "plan_global",
    "plan_group",
    "global_task",
    "robot_starts",
    "GroupPlan",
    "RECHECKED",
    "TEAM_PRODUCT_ROBOTS",
]

#: The note of a joint plan whose every group's trace its A_S accepted.
RECHECKED = "joint plan re-checked against A_S: accepted"


@dataclass(frozen=True)
class GroupPlan:
    """The plans of one group's robots (in the group's order) and notes."""

    plans: tuple[RobotPlan | NoPlan, ...]
    notes: tuple[str, ...] = ()
    rechecked: bool = False
    #: The joint trace ``(time, event)`` in firing order (co-safe groups).
    trace: tuple[tuple[float, str], ...] = ()


def _refuse(group: TaskGroup, reasons: Sequence[str]) -> GroupPlan:
    return GroupPlan(tuple(NoPlan(robot=r, reasons=tuple(reasons)) for r in group.robots))


def _recheck(group: TaskGroup, sched: Schedule) -> None:
    word = [e for _, e in sched.trace]
    if not accepts(group.automaton, word):
        raise RuntimeError(
            f"internal error: the joint plan of {group.label} is rejected by its A_S "
            f"(trace {word}); please report it"
        )


def _timed_plans(
    group: TaskGroup, routes: Mapping[str, Route], sched: Schedule, workspace: Workspace,
    speeds: Mapping[str, float], *, exact: bool,
) -> tuple[RobotPlan, ...]:
    return tuple(
        cosafe_plan(sched.timelines[r], workspace, routes[r].cost, speeds[r], exact=exact,
                    states=routes[r].product_states)
        for r in group.robots
    )


def _refusal_reasons(
    group: TaskGroup, report: DecompositionReport, sets: Sequence[Sequence[str]],
    projection: Projection,
) -> list[str]:
    from ltlkit.decomposition.repair import propose_repair

    reasons = [
        f"the task of {group.label} does not decompose, and its {len(group.robots)} robots "
        f"are more than the team product's bound of {TEAM_PRODUCT_ROBOTS}"
    ]
    reasons += [
        c.text() for c in (*report.conditions, report.marking)
        if c.holds is False and not (c.name == "DC4" and projection == "observer")
    ]
    repair = propose_repair(report.task, sets, agents=group.robots, projection=projection,
                            time_budget=20.0)
    if repair is None:
        reasons.append("no repair (events to share) was found within 3 additions")
    else:
        reasons.append(repair.text().strip() + " (those robots would have to observe those "
                       "events: by communication, or bound to them too)")
    return reasons


def _team(
    group: TaskGroup, workspace: Workspace, bindings: Bindings, starts: Mapping[str, int],
    speeds: Mapping[str, float], max_states: int,
) -> GroupPlan:
    team = team_route(workspace, group.automaton, group.robots, starts, bindings,
                      max_states=max_states)
    if team is None:
        return _refuse(group, [f"the team product of {group.label} reaches no marked state "
                               "of A_S: the task cannot be done in this workspace"])
    partners = {e: bindings.partners(e) for e in group.events}
    routes = {r: (team.routes[r].regions, team.routes[r].events) for r in group.robots}
    sched = schedule(routes, speeds, partners, workspace, chain=team.chain)
    assert isinstance(sched, Schedule)
    _recheck(group, sched)
    plans = _timed_plans(group, team.routes, sched, workspace, speeds, exact=False)
    note = (f"{group.label} does not decompose: planned on the team product "
            f"({team.product_states:,} states, at most {TEAM_PRODUCT_ROBOTS} robots), least "
            f"total cost {team.cost:g}")
    return GroupPlan(plans, (note,), True, sched.trace)


def _resolve(
    group: TaskGroup, subtasks: Mapping[str, Automaton], routes: dict[str, Route],
    workspace: Workspace, bindings: Bindings, starts: Mapping[str, int],
    speeds: Mapping[str, float], max_states: int, deadlock: Deadlock,
) -> tuple[dict[str, Route], Schedule] | str:
    """Plan again under one common order of the shared events."""
    shared = {e for e in group.events if bindings.events[e].shared}
    partners = {e: bindings.partners(e) for e in group.events}
    word = shortest_word(group.automaton)
    orders = [time_order(routes, shared, workspace, speeds, group.events)]
    if word is not None:
        orders.append(tuple(e for e in word if e in shared))
    best: tuple[float, dict[str, Route], Schedule] | None = None
    for order in dict.fromkeys(orders):
        again = dict(routes)
        for r in group.robots:
            sub = subtasks[r]
            if shared & set(sub.alphabet.names):
                found = cosafe_route(workspace, sequenced(sub, shared, order),
                                     bindings.offers[r], starts[r], max_states=max_states)
                if found is None:
                    break
                again[r] = found
        else:
            sched = schedule({r: (x.regions, x.events) for r, x in again.items()}, speeds,
                             partners, workspace)
            total = sum(x.cost for x in again.values())
            if isinstance(sched, Schedule) and (best is None or total < best[0]):
                best = (total, again, sched)
    if best is None:
        return f"{deadlock.text()}; no common order of the shared events could be planned"
    return best[1], best[2]


def plan_group(
    group: TaskGroup,
    workspace: Workspace,
    bindings: Bindings,
    starts: Mapping[str, int],
    speeds: Mapping[str, float],
    *,
    max_states: int = MAX_STATES,
    suffix_weight: float = 1.0,
    projection: Projection = "observer",
    checker_states: int = CHECKER_STATES,
) -> GroupPlan:
    """Plan one group of the task (see the module doc)."""
    robots = group.robots
    aut = group.automaton
    if not aut.accepting_states or not aut.initial:
        return _refuse(group, [f"the task of {group.label} can never be done "
                               "(its A_S has no marked state)"])
    try:
        if group.kind == "deterministic-büchi":
            if len(robots) != 1:
                return _refuse(group, [
                    f"{group.label} shares a recurrence task (deterministic Büchi A_S) among "
                    f"{len(robots)} robots; recurrence tasks are planned for one robot only"])
            r = robots[0]
            lasso = lasso_route(workspace, aut, bindings.offers[r], starts[r],
                                beta=suffix_weight, max_states=max_states)
            if lasso is None:
                return _refuse(group, [f"no lasso of {r}'s workspace passes an accepting "
                                       "state of the task's A_S infinitely often"])
            u = [e for _, e in lasso.prefix.events]
            v = [e for _, e in lasso.cycle.events]
            if not accepts_lasso(aut, u, v):
                raise RuntimeError(f"internal error: {r}'s lasso is rejected by A_S")
            plan = lasso_plan(r, lasso, workspace, speeds[r], suffix_weight)
            return GroupPlan((plan,), (), True)
        sets = [bindings.local[r] for r in robots]
        if len(robots) == 1:
            subtasks = {robots[0]: aut}
        else:
            report = decompose(aut, sets, agents=robots, projection=projection,
                               max_states=checker_states)
            if not report.decomposable:
                if len(robots) > TEAM_PRODUCT_ROBOTS:
                    return _refuse(group, _refusal_reasons(group, report, sets, projection))
                return _team(group, workspace, bindings, starts, speeds, max_states)
            subtasks = {s.agent: s.automaton for s in report.subtasks}
        routes: dict[str, Route] = {}
        for r in robots:
            found = cosafe_route(workspace, subtasks[r], bindings.offers[r], starts[r],
                                 max_states=max_states)
            if found is None:
                why = f"no walk of {r} from its start takes its events to a done state of P_i"
                return _refuse(group, [why])
            routes[r] = found
        partners = {e: bindings.partners(e) for e in group.events}
        timed = schedule({r: (x.regions, x.events) for r, x in routes.items()}, speeds,
                         partners, workspace)
        notes: tuple[str, ...] = ()
        exact = True
        if isinstance(timed, Deadlock):
            resolved = _resolve(group, subtasks, routes, workspace, bindings, starts, speeds,
                                max_states, timed)
            if isinstance(resolved, str):
                return _refuse(group, [resolved])
            routes, timed = resolved
            exact = False
            notes = (f"{group.label}: the robots' orders of shared events conflicted; "
                     "planned again under one common order",)
        _recheck(group, timed)
        plans = _timed_plans(group, routes, timed, workspace, speeds, exact=exact)
        return GroupPlan(plans, notes, True, timed.trace)
    except LimitError as exc:
        return _refuse(group, [exc.message])


def robot_starts(
    mission: Mission, workspace: Workspace, given: Mapping[str, int | str] | None
) -> dict[str, int]:
    """Each robot's start region: ``given``, else the spec's ``start``, else the region
    nearest its ``position``."""
    out: dict[str, int] = {}
    for k, robot in enumerate(mission.robots):
        if given is not None and robot.name in given:
            value = given[robot.name]
            index = workspace.index.get(value) if isinstance(value, str) else value
            if not isinstance(index, int) or not 0 <= index < len(workspace):
                raise SpecError(f"the start of {robot.name} is no region: {value!r}")
            out[robot.name] = index
        elif robot.start is None and robot.position is not None:
            x, y = robot.position
            out[robot.name] = min(
                range(len(workspace)),
                key=lambda i: math.dist(workspace.regions[i].position, (x, y)),
            )
        else:
            out[robot.name] = start_of(mission, workspace, k)
    return out


def global_task(
    mission: Mission, workspace: Workspace
) -> tuple[Bindings, tuple[TaskGroup, ...], tuple[str, ...]]:
    """The mission's task: its events' bindings, its groups and notes on the split."""
    task = mission.task
    if task is None:
        raise SpecError(f"mission '{mission.name}' has no [task] to plan", file=mission.file,
                        key="task")
    robots = mission.robot_names()
    if ("formula" in task) == ("automaton" in task):
        raise mission.spec_error("[task] needs exactly one of formula or [task.automaton]", "task")
    if "formula" in task:
        from ltlkit.ltl.parser import parse

        text = task["formula"]
        if not isinstance(text, str):
            raise mission.spec_error("task.formula must be a string", "task.formula")
        line = mission.source.line_of("task.formula")
        formula = parse(text, source=mission.file or mission.name,
                        line_offset=(line or 1) - 1)
        bindings = bind_events(mission, workspace, formula.atoms())
        groups, notes = task_groups(formula, bindings, robots)
        return bindings, groups, notes
    from ltlkit.decomposition.task_input import automaton_from_table

    table = task["automaton"]
    if not isinstance(table, Mapping):
        raise mission.spec_error("[task.automaton] must be a table", "task.automaton")
    aut = automaton_from_table(
        initial=table.get("initial"), transitions=table.get("transitions"),
        marked=table.get("marked"), states=table.get("states"), events=None,
        name=mission.name,
        error=lambda message, key: mission.spec_error(message, f"task.automaton.{key}"),
    )
    bindings = bind_events(mission, workspace, aut.alphabet.names)
    return bindings, (automaton_group(aut, bindings, robots),), ()


def plan_global(
    mission: Mission,
    workspace: Workspace | None = None,
    *,
    starts: Mapping[str, int | str] | None = None,
    max_states: int = MAX_STATES,
    suffix_weight: float = 1.0,
    projection: Projection = "observer",
) -> Plan:
    """Plan the mission's global ``[task]`` over ``workspace`` (default: the
    mission's ``[workspace]``) for every robot.

    ``starts`` maps robots to start regions (index or name); robots it leaves out
    start where the spec says.  ``max_states`` bounds each product searched.
    Raises :class:`SpecError` for a mistake in the task or its bindings.
    """
    if suffix_weight < 0 or not math.isfinite(suffix_weight):
        raise ValueError(f"the suffix weight must be a finite number >= 0, not {suffix_weight}")
    if workspace is None:
        workspace = workspace_from_mission(mission)
        if workspace is None:
            raise mission.spec_error("the mission has no [workspace] to plan in", "workspace")
    bindings, groups, notes = global_task(mission, workspace)
    where = robot_starts(mission, workspace, starts)
    speeds = {r.name: r.speed for r in mission.robots}
    checker = (mission.task or {}).get("max_states") or CHECKER_STATES
    plans: dict[str, RobotPlan | NoPlan] = {}
    extra_notes: list[str] = []
    planned = 0
    trace: list[tuple[float, str]] = []
    for group in groups:
        result = plan_group(group, workspace, bindings, where, speeds, max_states=max_states,
                            suffix_weight=suffix_weight, projection=projection,
                            checker_states=checker)
        plans.update(zip(group.robots, result.plans, strict=True))
        extra_notes += result.notes
        planned += result.rechecked
        trace += result.trace
    for robot in mission.robots:
        if robot.name not in plans:
            plans[robot.name] = staying_plan(robot.name, workspace.names[where[robot.name]],
                                             robot.speed)
    if planned:
        scope = "" if planned == len(groups) == 1 else (
            f" (each of the {planned} groups planned, of {len(groups)}, against its own A_S)")
        extra_notes.insert(0, RECHECKED + scope)
    warnings = tuple(f"event '{e}' is bound in [[task.events]] but the task does not name it"
                     for e in bindings.unused) + tuple(
        f"robot {r.name}'s own task is not planned with a global [task]"
        for r in mission.robots if r.task is not None)
    return Plan(
        mission=mission.name,
        robots=MappingProxyType({r: plans[r] for r in mission.robot_names()}),
        suffix_weight=suffix_weight,
        kind="global",
        notes=(*notes, *extra_notes),
        warnings=warnings,
        extra=MappingProxyType({
            "groups": tuple(g.robots for g in groups),
            "trace": tuple(sorted(trace, key=lambda item: item[0])),
        }),
    )
