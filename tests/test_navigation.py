"""Planning missions executed in pymunk (docs/navigation.md): completion, acceptance,
collisions, rendezvous, failures and replanning, the monitor on its own."""

from __future__ import annotations

import itertools
import math
import os
import random
from pathlib import Path

import pytest

from ltlkit.ltl.parser import parse
from ltlkit.planning.workspace_read import grid_workspace
from ltlkit.spec import load_mission, parse_mission
from sim.navigation.cli import run_mission
from sim.navigation.examples import random_global_mission, random_mission
from sim.navigation.gates import atom_gate
from sim.navigation.monitor import check_events, check_walk
from sim.navigation.report import format_summary, result_dict

SPECS = Path(__file__).resolve().parent.parent / "specs"
BUNDLED = sorted(p for p in (SPECS / "plans").glob("*.toml") if p.name != "impossible.toml")
#: m two discs may overlap (docs/navigation.md, "Measured": -25 mm over 200 seeds)
OVERLAP = 0.04

CROSSING = """
name = "crossing"
[[robots]]
name = "R1"
start = "w"
task = "F east"
[[robots]]
name = "R2"
start = "e"
task = "F west"
[[robots]]
name = "R3"
start = "s"
task = "F north"
[[robots]]
name = "R4"
start = "n"
task = "F south"
[workspace]
""" + "".join(
    f'[[workspace.regions]]\nname = "{n}"\nposition = [{x}, {y}]\natoms = ["{a}"]\n'
    for n, x, y, a in (("w", -2.0, 0.0, "west"), ("e", 2.0, 0.0, "east"),
                       ("s", 0.0, -2.0, "south"), ("n", 0.0, 2.0, "north"))
) + '[[workspace.regions]]\nname = "hub"\nposition = [0.0, 0.0]\n' + "".join(
    f'[[workspace.edges]]\nbetween = ["{n}", "hub"]\n' for n in "wesn"
)


@pytest.mark.parametrize("path", [*BUNDLED, SPECS / "warehouse.toml"], ids=lambda p: p.name)
def test_bundled_missions_complete_and_are_accepted(path: Path) -> None:
    mission = load_mission(path)
    _, result = run_mission(mission)
    assert result.completed, result.reason
    assert result.accepted, result.verdict
    assert "ACCEPTED" in format_summary(result)


@pytest.mark.parametrize("seed", [1, 2])
def test_bundled_missions_complete_with_failures(seed: int) -> None:
    for path in [*BUNDLED, SPECS / "warehouse.toml"]:
        _, result = run_mission(load_mission(path), seed=seed, failures=True)
        assert result.completed and result.accepted, (path.name, result.reason)


def test_robots_collide_but_never_overlap_much() -> None:
    _, result = run_mission(parse_mission(CROSSING), frame_interval=0.05)
    assert result.completed and result.accepted
    assert result.contacts > 0  # real pymunk contacts between robots
    assert result.min_gap > -OVERLAP
    yields = [x for r in result.robots for x in r.incidents if x.kind == "yield"]
    assert yields and all(x.detail.startswith("gave way to R") for x in yields)
    assert not [x for x in result.robot("R1").incidents if x.kind == "yield"]  # first in fleet
    for frame in result.frames:
        for a, b in itertools.combinations(frame.positions, 2):
            assert math.dist(a, b) > 2 * result.radius - OVERLAP, frame.time


def test_a_rendezvous_partner_waits_and_the_event_is_emitted_once() -> None:
    _, result = run_mission(load_mission(SPECS / "warehouse.toml"))
    handover = [e for e in result.events if e.event == "handover"]
    assert len(handover) == 1
    event = handover[0]
    assert set(event.robots) == {"R3", "R4"} and event.region == "r6c5"
    assert max(event.waits) > 1.0  # R4 comes first and waits for R3
    waits = [x for x in result.robot("R4").incidents if x.kind == "partner"]
    assert waits and waits[0].duration == pytest.approx(max(event.waits))
    arrived = [s.time for s in result.robot("R4").steps if s.region == "r6c5"]
    assert arrived[0] < event.time - 1.0


def _random(seed: int) -> str:
    rng = random.Random(seed)
    return random_mission(rng) if seed % 2 == 0 else random_global_mission(rng)


#: random missions run by the guarantee test: 200 with LTLKIT_NAV_SEEDS=200 (the figure of
#: docs/navigation.md, "Measured", printed by ``python bench/navigation.py --random 200``)
SEEDS = int(os.environ.get("LTLKIT_NAV_SEEDS", "24"))


def test_random_missions_with_failures_complete_and_are_accepted() -> None:
    completed, failures = 0, 0
    for seed in range(SEEDS):
        _, result = run_mission(parse_mission(_random(seed)), seed=seed, failures=True)
        failures += sum(r.count("breakdown") + r.count("blocked") for r in result.robots)
        if result.completed:
            completed += 1
            assert result.accepted, (seed, result.verdict)  # A_S, each P_i, each φ_i
            assert result.min_gap > -OVERLAP, seed
        else:  # never judged, never a rejected trace
            assert result.verdict is None and result.reason, seed
            assert "DID NOT COMPLETE" in format_summary(result)
    assert completed >= 0.99 * SEEDS
    assert failures > SEEDS  # the failures did happen


def test_a_run_that_cannot_complete_says_why() -> None:
    _, result = run_mission(load_mission(SPECS / "plans" / "impossible.toml"))
    assert not result.completed and result.accepted is None
    assert "R1 has no plan" in result.reason and "archive" in result.reason
    assert "DID NOT COMPLETE" in format_summary(result)
    text = _random(0).replace("reliability = ", "reliability = 0.0 # ", 1)
    _, broken = run_mission(parse_mission(text), failures=True)
    assert not broken.completed and "broke down for good" in broken.reason
    assert result_dict(broken)["reason"] == broken.reason


def test_the_monitor_rejects_a_bad_walk_and_a_bad_event_trace() -> None:
    ws = grid_workspace(1, 3, atoms={"a": [(0, 0)], "c": [(0, 1)]})
    formula = parse("G !c & F a")
    good = [(0.0, "r0c2"), (1.0, "r0c2")]
    assert check_walk("R1", formula, ws, good, ("r0c2",), 1)[0] is False  # never at a
    ok, line = check_walk("R1", formula, ws, [(0.0, "r0c0"), (1.0, "r0c0")], ("r0c0",), 1)
    assert ok, line
    bad = [(0.0, "r0c2"), (1.0, "r0c1"), (2.0, "r0c0"), (2.0, "r0c0")]
    ok, line = check_walk("R1", formula, ws, bad, ("r0c0",), 1)
    assert not ok and "REJECTED" in line and "r0c1" in line and "1.00 s" in line
    jump = [(0.0, "r0c2"), (1.0, "r0c0"), (1.0, "r0c0")]
    assert "no move" in check_walk("R1", formula, ws, jump, ("r0c0",), 1)[1]
    mission = load_mission(SPECS / "warehouse.toml")
    from ltlkit.planning.team import global_task
    from ltlkit.planning.workspace_read import workspace_from_mission

    _, groups, _ = global_task(mission, workspace_from_mission(mission))  # type: ignore[arg-type]
    group = next(g for g in groups if "handover" in g.events)
    ok, line = check_events("A_S", group.automaton, [(1.0, "drop_2"), (2.0, "handover")])
    assert not ok and "drop_2 at 1.00 s" in line
    ok, _ = check_events("A_S", group.automaton,
                         [(1.0, "pick_d"), (2.0, "handover"), (3.0, "drop_2")])
    assert ok


def test_the_gate_refuses_a_move_the_task_forbids() -> None:
    ws = grid_workspace(1, 3, atoms={"a": [(0, 0)], "c": [(0, 1)]})
    gate = atom_gate(parse("G !c & F a"), ws)
    start = gate.initial
    assert start
    assert not gate.allows(start, 2, 1)  # into c
    assert gate.allows(start, 2, 2)


def test_replanning_after_a_blocked_lane_avoids_it_and_is_certified() -> None:
    text = (SPECS / "plans" / "paper_yard.toml").read_text()
    text = text.replace('[workspace]', '[simulation]\nblock_rate = 0.15\nblock_time = 20.0\n'
                        'repair_time = 1.0\n\n[workspace]', 1)
    replanned = 0
    for seed in range(6):
        _, result = run_mission(parse_mission(text), seed=seed, failures=True)
        assert result.completed and result.accepted, result.reason
        for run in result.robots:
            steps = run.steps
            for k, x in enumerate(run.incidents):
                nxt = run.incidents[k + 1] if k + 1 < len(run.incidents) else None
                if x.kind != "blocked" or nxt is None or nxt.kind != "replan":
                    continue
                replanned += 1
                a, b = x.detail.removeprefix("lane ").removesuffix(" blocked").split("–")
                during = [s for s in steps if x.time < s.time < x.time + x.duration]
                pairs = zip([s.region for s in steps if s.time <= x.time][-1:] +
                            [s.region for s in during], [s.region for s in during],
                            strict=False)
                assert {a, b} not in [{u, v} for u, v in pairs]
    assert replanned > 0


def test_a_result_pickles_and_the_command_line_runs(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    import json
    import pickle

    from ltlkit.cli import main

    _, result = run_mission(load_mission(SPECS / "warehouse.toml"), frame_interval=1.0)
    assert pickle.loads(pickle.dumps(result)) == result
    spec = str(SPECS / "plans" / "paper_yard.toml")
    assert main(["simulate", spec, "--turns", "1", "--failures", "--seed", "2"]) == 0
    out = capsys.readouterr().out
    assert "1 turns: completed" in out and "monitor: ACCEPTED" in out and "trace (s)" in out
    assert main(["run", spec, "--format", "json", "--gif", str(tmp_path / "run.gif"),
                 "--max-frames", "5"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["status"] == 0 and doc["run"]["monitor"]["accepted"] and doc["plan"]["robots"]
    assert (tmp_path / "run.gif").stat().st_size > 0
    assert main(["run", str(SPECS / "plans" / "impossible.toml")]) == 1
    assert "DID NOT COMPLETE" in capsys.readouterr().out
