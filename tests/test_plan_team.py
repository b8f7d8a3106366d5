"""Many robots, one global task (``docs/planning-team.md``): bindings, per-robot routes,
joint timing, the team product, the split of a conjunction and the re-check."""

from __future__ import annotations

import itertools
import math
import pickle
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.decomposition.checker import decompose
from ltlkit.errors import SpecError
from ltlkit.ltl.parser import parse
from ltlkit.planning.schedule import accepts
from ltlkit.planning.team import RECHECKED, global_task, plan_global, plan_group, robot_starts
from ltlkit.planning.values import NoPlan, Plan, RobotPlan
from ltlkit.planning.workspace import Move, Region, Workspace
from ltlkit.planning.workspace_read import grid_workspace, workspace_from_mission
from ltlkit.spec import load_mission, parse_mission
from ltlkit.translation.task import task_automaton

SPECS = Path(__file__).resolve().parent.parent / "specs"
EPS = 1e-9


def line(n: int, *, cost: float = 1.0) -> Workspace:
    regions = tuple(Region(f"p{i}", (float(i), 0.0)) for i in range(n))
    return Workspace(regions, tuple(Move(i, i + 1, cost) for i in range(n - 1)))


def mission(robots: list[tuple[str, float]], formula: str, events: str = "") -> str:
    text = 'name = "m"\n'
    for name, speed in robots:
        text += f'[[robots]]\nname = "{name}"\nthrust = 1\nspeed = {speed}\n'
    return text + f"[task]\nformula = '''{formula}'''\n" + events


def meet(name: str, robots: list[str], region: str) -> str:
    who = ", ".join(f'"{r}"' for r in robots)
    return f'[[task.events]]\nname = "{name}"\nrobots = [{who}]\nregion = "{region}"\n'


def sequence(events: list[str]) -> str:
    """``F(e1 & F(e2 & ...))``."""
    text = f'"{events[-1]}"'
    for e in reversed(events[:-1]):
        text = f'("{e}" & F {text})'
    return f"F {text}"


def walk(p: RobotPlan) -> tuple[str, ...]:
    names = p.prefix + p.suffix
    return names[:-1] if len(p.prefix) == 1 and p.prefix == p.suffix else names


def check_plan(plan: Plan, ws: Workspace, text: str, *, subtasks: bool = True) -> None:
    """The invariants of a finished (co-safe) joint plan."""
    m = parse_mission(text, file="x.toml")
    formula = m.task["formula"]  # type: ignore[index]
    events_of: dict[str, list[tuple[float, str, str]]] = {}
    for name, p in plan.robots.items():
        assert isinstance(p, RobotPlan), (name, p)
        regions = walk(p)
        times = p.times[: len(regions)]
        speed = p.speed
        assert times[0] == 0.0
        cost = 0.0
        for k in range(1, len(regions)):
            a, b = ws.index[regions[k - 1]], ws.index[regions[k]]
            cost += ws.cost(a, b)
            assert times[k] >= times[k - 1] + ws.distance(a, b) / speed - EPS
        assert math.isclose(p.cost, cost, abs_tol=1e-9) and p.suffix_cost == 0.0
        last = 0.0
        for e in p.events:
            assert e.wait >= -EPS and e.time >= last - EPS
            last = e.time
            # the robot is at the event's region at its time
            ok = False
            for k, r in enumerate(regions):
                if r != e.region or times[k] > e.time + EPS:
                    continue
                if k + 1 == len(regions):
                    ok = True
                else:
                    a, b = ws.index[r], ws.index[regions[k + 1]]
                    ok = ok or times[k + 1] - ws.distance(a, b) / speed >= e.time - EPS
            assert ok, (name, e, regions, times)
        events_of[name] = [(e.time, e.event, e.region) for e in p.events]
    trace = plan.extra["trace"]
    assert all(a[0] <= b[0] for a, b in itertools.pairwise(trace))
    word = [e for _, e in trace]
    atoms = parse(formula).atoms()
    a_s = task_automaton(formula, atoms).automaton if word else None
    if a_s is not None:
        assert accepts(a_s, word)
    # each robot's events are the trace's events bound to it, at the same times
    for evs in events_of.values():
        mine = {e for _, e, _ in evs}
        assert [(t, e) for t, e in trace if e in mine] == [(t, e) for t, e, _ in evs]
    # a rendezvous: every partner takes it at the same times and region
    seen: dict[str, list[list[tuple[float, str]]]] = {}
    for evs in events_of.values():
        for e in {e for _, e, _ in evs}:
            seen.setdefault(e, []).append([(t, r) for t, x, r in evs if x == e])
    assert all(all(x == v[0] for x in v) for v in seen.values())
    if subtasks and a_s is not None:
        local = [[e for _, e, _ in evs] for evs in events_of.values()]
        sets = [list(dict.fromkeys(x)) for x in local]
        if all(sets):
            report = decompose(a_s, sets, agents=list(events_of))
            if report.decomposable:
                for s, word_i in zip(report.subtasks, local, strict=True):
                    assert accepts(s.automaton, word_i)
    assert any(RECHECKED in n for n in plan.notes)


# --------------------------------------------------------------------------- examples


def test_rendezvous_partner_waits() -> None:
    ws = line(5)
    text = mission([("R1", 1.0), ("R2", 0.5), ("R3", 1.0)],
                   'F("R1 at p4" & F meet) & F("R2 at p0" & F meet)',
                   meet("meet", ["R1", "R2"], "p2"))
    plan = plan_global(parse_mission(text, file="x.toml"), ws,
                       starts={"R1": "p0", "R2": "p4", "R3": 1})
    assert plan.ok and plan.kind == "global"
    r1, r2, r3 = (plan.robots[r] for r in ("R1", "R2", "R3"))
    assert isinstance(r1, RobotPlan) and isinstance(r2, RobotPlan) and isinstance(r3, RobotPlan)
    m1 = [e for e in r1.events if e.event == "meet"][0]
    m2 = [e for e in r2.events if e.event == "meet"][0]
    assert m1.time == m2.time == 12.0 and m1.wait == 6.0 and m2.wait == 0.0
    assert r3.prefix == r3.suffix == ("p1",) and r3.cost == 0.0
    check_plan(plan, ws, text)


def test_passing_a_region_without_taking_its_event() -> None:
    ws = line(3)
    text = mission([("R1", 1.0)], 'F("R1 at p2" & F "R1 at p1")')
    plan = plan_global(parse_mission(text, file="x.toml"), ws, starts={"R1": "p0"})
    p = plan.robots["R1"]
    assert isinstance(p, RobotPlan)
    assert p.prefix + p.suffix == ("p0", "p1", "p2", "p1")
    assert [(e.event, e.time) for e in p.events] == [("R1 at p2", 2.0), ("R1 at p1", 3.0)]


def test_conflicting_orders_of_shared_events_are_resolved() -> None:
    ws = line(4)
    text = mission([("R1", 1.0), ("R2", 1.0)], "F(m1 & F m2) & F(m2 & F m1)",
                   meet("m1", ["R1", "R2"], "p0") + meet("m2", ["R1", "R2"], "p3"))
    plan = plan_global(parse_mission(text, file="x.toml"), ws, starts={"R1": "p0", "R2": "p3"})
    assert plan.ok
    assert any("conflicted" in n for n in plan.notes)
    check_plan(plan, ws, text)


def test_non_decomposable_pair_on_the_team_product() -> None:
    ws = line(5)
    formula = 'F "R2 at p3" & (!"R2 at p3" U "R1 at p0")'
    text = mission([("R1", 1.0), ("R2", 1.0)], formula)
    plan = plan_global(parse_mission(text, file="x.toml"), ws, starts={"R1": "p4", "R2": "p3"})
    assert plan.ok and any("team product" in n for n in plan.notes)
    r1, r2 = plan.robots["R1"], plan.robots["R2"]
    assert isinstance(r1, RobotPlan) and isinstance(r2, RobotPlan)
    assert r1.events[0].time == 4.0 and r2.events[0].time == 4.0 and r2.events[0].wait == 4.0
    assert [e for _, e in plan.extra["trace"]] == ["R1 at p0", "R2 at p3"]
    check_plan(plan, ws, text, subtasks=False)


def test_four_robot_group_that_does_not_decompose_is_refused() -> None:
    ws = line(4)
    formula = sequence([f"R{i} at p{i - 1}" for i in range(1, 5)])
    text = mission([(f"R{i}", 1.0) for i in range(1, 5)], formula)
    starts = {f"R{i}": 0 for i in range(1, 5)}
    plan = plan_global(parse_mission(text, file="x.toml"), ws, starts=starts)
    assert not plan.ok
    for p in plan.robots.values():
        assert isinstance(p, NoPlan)
        why = " ".join(p.reasons)
        assert "does not decompose" in why and "team product" in why
        assert "marking: FAILS" in why and "DC4" not in why
        assert "repair" in why


def test_split_into_groups_and_recheck() -> None:
    ws = grid_workspace(4, 5)
    conj = [sequence([f"R{i} at r{i}c0", f"R{i} at r{i}c4"]) for i in range(4)]
    text = mission([(f"R{i}", 1.0) for i in range(4)], " & ".join(conj + ['F "meet"']),
                   meet("meet", ["R0", "R1"], "r2c2"))
    plan = plan_global(parse_mission(text, file="x.toml"), ws,
                       starts={f"R{i}": f"r{i}c2" for i in range(4)})
    assert plan.ok
    assert plan.extra["groups"] == (("R0", "R1"), ("R2",), ("R3",))
    assert any("split into 3 groups" in n for n in plan.notes)
    check_plan(plan, ws, text)


def test_a_conjunct_reading_foreign_events_is_not_split() -> None:
    ws = line(3)
    text = mission([("R1", 1.0), ("R2", 1.0)], '"R1 at p0" & F "R2 at p2"')
    plan = plan_global(parse_mission(text, file="x.toml"), ws, starts={"R1": "p0", "R2": "p0"})
    assert plan.extra["groups"] == (("R1", "R2"),)
    assert any("not split" in n for n in plan.notes)
    assert plan.ok
    assert [e for _, e in plan.extra["trace"]] == ["R1 at p0", "R2 at p2"]


def test_recurrence_for_one_robot() -> None:
    ws = line(3)
    text = mission([("R1", 2.0)], 'G F "R1 at p0" & G F "R1 at p2"')
    plan = plan_global(parse_mission(text, file="x.toml"), ws, starts={"R1": "p1"})
    p = plan.robots["R1"]
    assert isinstance(p, RobotPlan)
    assert set(p.suffix) == {"p0", "p1", "p2"} and p.suffix_cost == 4.0
    assert p.suffix_time == 2.0 and len(p.times) == len(p.prefix) + len(p.suffix)
    assert {e.event for e in p.events} == {"R1 at p0", "R1 at p2"}


def test_recurrence_groups_of_several_robots_are_split_and_planned() -> None:
    ws = line(4)
    text = mission(
        [("R1", 1.0), ("R2", 1.0), ("R3", 1.0)],
        'GF "R1 at p0" & GF "R1 at p1" & GF "R2 at p3" & GF "R2 at p2" & F "R3 at p3"',
    )
    plan = plan_global(
        parse_mission(text, file="x.toml"), ws, starts={"R1": "p1", "R2": "p2", "R3": "p0"}
    )
    assert plan.ok and sorted(plan.extra["groups"]) == [("R1",), ("R2",), ("R3",)]
    for name, there in (("R1", {"p0", "p1"}), ("R2", {"p2", "p3"})):
        p = plan.robots[name]
        assert isinstance(p, RobotPlan) and there <= set(p.suffix) and p.suffix_cost > 0


def test_a_recurrence_that_reads_the_next_event_is_not_split() -> None:
    ws = line(3)
    text = mission([("R1", 1.0), ("R2", 1.0)], 'GF("R1 at p0" & X "R1 at p1") & GF "R2 at p2"')
    plan = plan_global(parse_mission(text, file="x.toml"), ws, starts={"R1": "p0", "R2": "p2"})
    assert plan.extra["groups"] == (("R1", "R2"),)
    assert any("not split" in n for n in plan.notes)


# --------------------------------------------------------------------------- bindings


@pytest.mark.parametrize(
    ("formula", "events", "match", "line_no"),
    [
        ('F "R1 at p9"', "", "bound to no robot", 7),
        ('F "R11 at p1"', "", "did you mean robot 'R1'", 7),
        ('F "R1 at p11"', "", "did you mean region 'p1'", 7),
        ("F meet", meet("meet", ["R1", "R11"], "p1"), "names no robot.*did you mean 'R1'", 10),
        ("F meet", meet("meet", ["R1"], "p7"), "names no region", 11),
        ("F meet", meet("meet", ["R1"], "p1") + meet("meet", ["R1"], "p2"), "bound twice", 13),
        ("F meet", meet("meet", ["R1", "R1"], "p1"), "listed twice", 10),
        ("F nothing", "", "'nothing' is bound to no robot", 7),
    ],
)
def test_binding_errors(formula: str, events: str, match: str, line_no: int) -> None:
    text = mission([("R1", 1.0)], formula, events)
    with pytest.raises(SpecError, match=match) as info:
        plan_global(parse_mission(text, file="x.toml"), line(3), starts={"R1": 0})
    assert info.value.line == line_no and info.value.file == "x.toml"


def test_robot_events_must_agree_with_bindings() -> None:
    text = mission([("R1", 1.0)], 'F "R1 at p1"').replace(
        "speed = 1.0\n", 'speed = 1.0\nevents = ["R1 at p2"]\n')
    with pytest.raises(SpecError, match="events bound to it"):
        plan_global(parse_mission(text, file="x.toml"), line(3), starts={"R1": 0})
    ok = text.replace('events = ["R1 at p2"]', 'events = ["R1 at p1"]')
    assert plan_global(parse_mission(ok, file="x.toml"), line(3), starts={"R1": 0}).ok


# --------------------------------------------------------------------------- properties


@st.composite
def workspaces(draw: st.DrawFn, low: int = 3, high: int = 6) -> Workspace:
    n = draw(st.integers(low, high))
    spots = draw(st.lists(st.tuples(st.integers(0, 5), st.integers(0, 5)), min_size=n,
                          max_size=n, unique=True))
    regions = tuple(Region(f"p{i}", (float(x), float(y))) for i, (x, y) in enumerate(spots))
    moves = [Move(draw(st.integers(0, i - 1)), i, float(draw(st.integers(1, 4))))
             for i in range(1, n)]
    for a, b in draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)),
                              max_size=3)):
        if a != b:
            moves.append(Move(a, b, float(draw(st.integers(1, 4)))))
    return Workspace(regions, tuple(moves))


@st.composite
def missions(draw: st.DrawFn) -> tuple[Workspace, str, dict[str, int]]:
    ws = draw(workspaces())
    n = len(ws)
    k = draw(st.integers(2, 4))
    robots = [f"R{i}" for i in range(1, k + 1)]
    seqs = {r: [f"{r} at p{draw(st.integers(0, n - 1))}"
                for _ in range(draw(st.integers(1, 2)))] for r in robots}
    events = ""
    standalone = []
    for j in range(draw(st.integers(0, 2))):
        who = draw(st.lists(st.sampled_from(robots), min_size=2, max_size=2, unique=True))
        name = f"meet{j}"
        events += meet(name, who, f"p{draw(st.integers(0, n - 1))}")
        if draw(st.booleans()):
            for r in who:  # inside the partners' sequences
                seq = seqs[r]
                seq.insert(draw(st.integers(0, len(seq))), name)
        else:
            standalone.append(f'F "{name}"')
    conj = [sequence(list(dict.fromkeys(s))) for s in seqs.values()] + standalone
    speeds = [(r, draw(st.sampled_from([0.5, 1.0, 2.0]))) for r in robots]
    starts = {r: draw(st.integers(0, n - 1)) for r in robots}
    return ws, mission(speeds, " & ".join(conj), events), starts


@settings(max_examples=60)
@given(missions())
def test_random_missions(case: tuple[Workspace, str, dict[str, int]]) -> None:
    ws, text, starts = case
    plan = plan_global(parse_mission(text, file="x.toml"), ws, starts=starts)
    if not plan.ok:
        # only a group above the team product's bound may be refused (connected workspace)
        for p in plan.robots.values():
            if isinstance(p, NoPlan):
                assert any("does not decompose" in r for r in p.reasons), p.reasons
        return
    check_plan(plan, ws, text)


def _brute_cost(ws: Workspace, start: int, targets: list[int]) -> float:
    """The least cost of a walk from ``start`` through ``targets`` in order (DFS)."""
    best = math.inf
    depth = len(targets) * (len(ws) - 1)

    def go(s: int, k: int, cost: float, steps: int) -> None:
        nonlocal best
        while k < len(targets) and targets[k] == s:
            k += 1
        if k == len(targets):
            best = min(best, cost)
            return
        if steps == depth or cost >= best:
            return
        for s2, c in ws.out[s]:
            if s2 != s:
                go(s2, k, cost + c, steps + 1)

    go(start, 0, 0.0, 0)
    return best


@settings(max_examples=60)
@given(workspaces(3, 4), st.data())
def test_single_robot_cost_is_least(ws: Workspace, data: st.DataObject) -> None:
    n = len(ws)
    targets = data.draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=3))
    targets = [t for i, t in enumerate(targets) if i == 0 or targets[i - 1] != t]
    start = data.draw(st.integers(0, n - 1))
    names = list(dict.fromkeys(f"R1 at p{t}" for t in targets))
    if len(names) != len(targets):
        return  # a repeated event: F(a & F(b & F a)) is a different task
    text = mission([("R1", 1.0)], sequence(names))
    plan = plan_global(parse_mission(text, file="x.toml"), ws, starts={"R1": start})
    p = plan.robots["R1"]
    assert isinstance(p, RobotPlan)
    assert math.isclose(p.cost, _brute_cost(ws, start, targets), abs_tol=1e-9)


# --------------------------------------------------------------------------- scale, bundle


def test_hundred_robots_on_a_thousand_regions() -> None:
    ws = grid_workspace(25, 40)
    names = ws.names
    k = 100
    conj, events = [], ""
    for i in range(k):
        a, b, c = (names[(37 * i + d) % len(names)] for d in (0, 401, 777))
        conj.append(sequence([f"R{i} at {a}", f"R{i} at {b}", f"R{i} at {c}"]))
    for j in range(10):
        conj.append(f'F "meet{j}"')
        events += meet(f"meet{j}", [f"R{2 * j}", f"R{2 * j + 1}"], names[(53 * j) % len(names)])
    text = mission([(f"R{i}", 1.0) for i in range(k)], " & ".join(conj), events)
    plan = plan_global(parse_mission(text, file="x.toml"), ws,
                       starts={f"R{i}": (7 * i) % len(names) for i in range(k)})
    assert plan.ok and len(plan.extra["groups"]) == k - 10
    assert any(RECHECKED in n for n in plan.notes)


def test_groups_plan_from_pickled_inputs() -> None:
    m = load_mission(SPECS / "warehouse.toml")
    ws = workspace_from_mission(m)
    assert ws is not None
    bindings, groups, _ = global_task(m, ws)
    starts = robot_starts(m, ws, None)
    speeds = {r.name: r.speed for r in m.robots}
    for g in groups:
        args = pickle.loads(pickle.dumps((g, ws, bindings, starts, speeds)))
        assert plan_group(*args) == plan_group(g, ws, bindings, starts, speeds)


def test_warehouse_spec() -> None:
    m = load_mission(SPECS / "warehouse.toml")
    plan = plan_global(m)
    assert plan.ok and plan.kind == "global"
    assert set(plan.robots) == set(m.robot_names())
    assert any(RECHECKED in n for n in plan.notes)
    waits = [e.wait for p in plan.robots.values() if isinstance(p, RobotPlan) for e in p.events]
    assert all(w >= 0 for w in waits)


def test_task_given_as_an_automaton_and_warnings() -> None:
    text = (
        'name = "m"\n[[robots]]\nname = "R1"\ntask = "F a"\n[[robots]]\nname = "R2"\n'
        "[task.automaton]\ninitial = \"q0\"\n"
        'transitions = [["q0", "R1 at p2", "q1"], ["q1", "meet", "q2"]]\nmarked = ["q2"]\n'
        + meet("meet", ["R1", "R2"], "p0") + meet("spare", ["R2"], "p1")
    )
    ws = line(3)
    plan = plan_global(parse_mission(text, file="x.toml"), ws, starts={"R1": 0, "R2": 2})
    assert plan.ok and [e for _, e in plan.extra["trace"]] == ["R1 at p2", "meet"]
    r2 = plan.robots["R2"]
    assert isinstance(r2, RobotPlan) and r2.events[0].wait == 2.0
    assert any("'spare'" in w for w in plan.warnings)
    assert any("R1's own task" in w for w in plan.warnings)
