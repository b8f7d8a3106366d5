"""Executing a planning mission's plan in the pymunk world (``docs/navigation.md``,
"Execution"): :func:`simulate_plan`.

Each robot follows its plan (the prefix, then ``turns`` turns of the suffix; the
route of a global task) and is driven by its own automaton (:mod:`sim.navigation.gates`).
The loop: wake the robots whose wait is over, command the robots that drive
(:mod:`sim.navigation.motion`), step the physics, record a frame now and then.  The run
ends when every robot is done, when it cannot go on (the reason is kept), or at
``max_time``.
"""

from __future__ import annotations

import heapq
import random
import time
from collections.abc import Mapping
from typing import TYPE_CHECKING

from ltlkit.planning.values import NoPlan, Plan, RobotPlan
from ltlkit.planning.workspace import Workspace
from sim.navigation.gates import AtomGate, EventTask, atom_gate, event_task
from sim.navigation.motion import drive
from sim.navigation.phases import decide, stop
from sim.navigation.recurrence import recurrence_agenda
from sim.navigation.replan import atom_path, replan
from sim.navigation.result import Frame, NavigationResult, RobotRun, Step
from sim.navigation.settings import NavSettings
from sim.navigation.state import Clock, RunState, Setup, Walker
from sim.navigation.world import build_world

if TYPE_CHECKING:
    from ltlkit.spec import Mission

__all__ = ["simulate_plan", "agenda_of"]


def agenda_of(
    p: RobotPlan, ws: Workspace
) -> tuple[tuple[int, ...], tuple[tuple[str, ...], ...]]:
    """A global task's route as regions and the events to take at each: the plan's
    events matched, in order, to the first visits of their regions."""
    index = ws.index
    names = list(p.prefix) + ([] if p.prefix == p.suffix else list(p.suffix))
    path = tuple(index[n] for n in names)
    at: list[list[str]] = [[] for _ in path]
    k = 0
    for e in p.events:
        while names[k] != e.region:
            k += 1
        at[k].append(e.event)
    return path, tuple(tuple(x) for x in at)


def _max_time(plan: Plan, settings: NavSettings) -> float:
    if settings.max_time is not None:
        return settings.max_time
    longest = max((p.prefix_time + settings.turns * p.suffix_time
                   for p in plan.robots.values() if isinstance(p, RobotPlan)), default=0.0)
    return 600.0 + 20.0 * longest


def _walkers(mission: Mission, plan: Plan, ws: Workspace, starts: list[int],
             gates: Mapping[str, AtomGate], task: EventTask | None,
             turns: int, beta: float, max_states: int) -> list[Walker]:
    out = []
    for i, robot in enumerate(mission.robots):
        p = plan.robots.get(robot.name)
        start = starts[i]
        w = Walker(i, robot.name, robot.speed, (start,), (), 0, (start,), start)
        if isinstance(p, RobotPlan) and task is None:
            prefix = tuple(ws.index[n] for n in p.prefix)
            suffix = tuple(ws.index[n] for n in p.suffix)
            w.path, w.cycle_from, w.suffix = atom_path(prefix, suffix, turns), len(prefix), suffix
            w.before = gates[robot.name].initial
        elif isinstance(p, RobotPlan) and task is not None and robot.name in task.gates:
            gate = task.gates[robot.name]
            if task.groups[gate.group].kind == "deterministic-büchi":
                agenda = recurrence_agenda(ws, gate.automaton, task.bindings.offers[robot.name],
                                           start, turns, beta=beta, max_states=max_states)
                assert agenda is not None, f"{robot.name} has a plan but no lasso"
                w.path, w.events_at = agenda.path, agenda.events_at
                w.cycle_from, w.suffix = agenda.cycle_from, agenda.suffix
            else:
                w.path, w.events_at = agenda_of(p, ws)
                w.cycle_from, w.suffix = len(w.path) - 1, w.path[-1:]
            w.q = gate.initial
        w.steps.append(Step(0.0, ws.names[start], "start"))
        out.append(w)
    return out


def simulate_plan(
    mission: Mission, plan: Plan, settings: NavSettings, *, seed: int = 0
) -> NavigationResult:
    """Drive ``plan`` (``ltlkit.planning.mission.plan(mission)``) in the pymunk world."""
    from ltlkit.planning.mission import plan_settings
    from ltlkit.planning.team import robot_starts
    from ltlkit.planning.workspace_read import workspace_from_mission

    wall = time.perf_counter()
    ws = workspace_from_mission(mission)
    assert ws is not None
    where = robot_starts(mission, ws, None)
    starts = [where[r.name] for r in mission.robots]
    kind = plan.kind
    task = event_task(mission, ws) if kind == "global" else None
    gates = {} if task is not None else {
        r.name: atom_gate(_formula(mission, i), ws)
        for i, r in enumerate(mission.robots) if isinstance(plan.robots.get(r.name), RobotPlan)
    }
    world = build_world(ws, starts, [r.thrust for r in mission.robots], settings)
    setup = Setup(
        mission.name, kind, ws, settings, tuple(mission.robot_names()),
        tuple(r.speed for r in mission.robots), tuple(r.reliability for r in mission.robots),
        gates, task, world.region_radius + world.radius, _max_time(plan, settings), seed,
        plan_settings(mission).suffix_weight,
    )
    chosen = plan_settings(mission)
    st = RunState(setup, world, random.Random(seed), Clock(),
                  _walkers(mission, plan, ws, starts, gates, task, settings.turns,
                           chosen.suffix_weight, chosen.max_states))
    missing = [(n, p) for n, p in plan.robots.items() if isinstance(p, NoPlan)]
    if missing:
        stop(st, "; ".join(f"{n} has no plan: {'; '.join(p.reasons)}" for n, p in missing))
    else:
        for w in st.robots:
            decide(st, w)
        _loop(st)
    return _result(st, plan, time.perf_counter() - wall)


def _formula(mission: Mission, i: int):  # type: ignore[no-untyped-def]
    from ltlkit.ltl.parser import parse

    text = mission.robots[i].task
    assert text is not None
    return parse(text)


def _wake_due(st: RunState) -> None:
    while st.pending and st.pending[0][0] <= st.clock.t + 1e-12:
        _, i = heapq.heappop(st.pending)
        w = st.robots[i]
        if w.mode in ("repair", "lane", "idle") and w.until <= st.clock.t + 1e-12:
            if w.mode == "repair":  # after a failure, plan again from where it is
                replan(st, w, set(), "repaired")
            w.mode = "idle"
            decide(st, w)


def _loop(st: RunState) -> None:
    s = st.setup.settings
    dt = s.dt
    every = s.frame_interval
    next_frame = 0.0
    while not st.stop:
        _wake_due(st)
        if all(w.mode == "done" for w in st.robots):
            return
        if st.stop:
            return
        if st.clock.t >= st.setup.max_time:
            stop(st, f"the time limit of {st.setup.max_time:g} s passed; still going: "
                 + ", ".join(w.name for w in st.robots if w.mode != "done"))
            return
        if every is not None and st.clock.t >= next_frame - 1e-9:
            st.frames.append(_frame(st))
            next_frame += every
        drive(st)
        st.world.step(dt)
        st.clock.steps += 1
        st.clock.t = st.clock.steps * dt


def _frame(st: RunState) -> Frame:
    w = st.world
    return Frame(st.clock.t, tuple(w.position(i) for i in range(len(st.robots))),
                 tuple(r.mode for r in st.robots))


def _result(st: RunState, plan: Plan, wall: float) -> NavigationResult:
    ws = st.setup.workspace
    robots = tuple(
        RobotRun(w.name, tuple(w.steps), tuple(w.events), tuple(w.incidents), w.distance,
                 tuple(ws.names[s] for s in w.suffix), w.turns(), w.mode == "done")
        for w in st.robots
    )
    if st.setup.settings.frame_interval is not None and not st.stop:
        st.frames.append(_frame(st))
    done = not st.stop and all(w.mode == "done" for w in st.robots)
    return NavigationResult(
        mission=st.setup.mission, kind=plan.kind, seed=st.setup.seed,
        failures=st.setup.settings.failures, turns=st.setup.settings.turns, completed=done,
        reason="" if done else (st.stop or "stopped"), end_time=st.clock.t,
        steps=st.clock.steps, robots=robots, events=tuple(st.log),
        contacts=st.world.contacts[0],
        min_gap=st.min_gap,
        radius=st.world.radius, region_radius=st.world.region_radius,
        frames=tuple(st.frames), wall_time=wall,
    )
