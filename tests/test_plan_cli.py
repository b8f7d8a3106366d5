"""``ltlkit plan`` on the bundled planning missions (``specs/plans``): exit statuses, the
fixed JSON shape, costs recomputed from the workspace, words that satisfy the tasks;
``-o FILE``, the text format, bad input, warnings, ``ltlkit draw`` and the help."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import pytest

from ltlkit.automata.alphabet import Propositional
from ltlkit.cli import EXIT_STATUS_HELP, main
from ltlkit.ltl.parser import parse
from ltlkit.ltl.semantics import Lasso, satisfies
from ltlkit.planning.workspace import Workspace
from ltlkit.planning.workspace_read import workspace_from_mission
from ltlkit.spec import load_mission
from ltlkit.spec.values import Mission

PLANS = Path(__file__).resolve().parents[1] / "specs" / "plans"
SPECS = sorted(PLANS.glob("*.toml"))

#: The specs with a robot that has no plan; every other one plans (exit status 0).
IMPOSSIBLE = {"impossible.toml"}

#: The plan costs that the specs' comment headers explain (specs/plans/README.md).
COSTS: dict[str, dict[str, float | None]] = {
    "office_coverage.toml": {"R1": 29.0, "R2": 19.0},
    "warehouse_patrol.toml": {"R1": 2 * (13**0.5 + 23.0), "R2": 44.0},
    "hospital_avoidance.toml": {"R1": 19.0 + 4 * 13**0.5, "R2": 20.0},
    "grid_bounded.toml": {"S1": 26.0},
    "lab_trigger.toml": {"R1": 15.5 + 18**0.5, "R2": 9.0 + 17**0.5},
    "paper_yard.toml": {"R1": 27.0, "R2": 22.0},
    "impossible.toml": {"R1": None, "R2": 10.0},
}

PLAN_KEYS = {"prefix", "suffix", "prefix_cost", "suffix_cost", "cost"}


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def plan_doc(capsys: pytest.CaptureFixture[str], spec: Path, *extra: str) -> tuple[int, Any]:
    code, out, err = run(capsys, "plan", str(spec), "--format", "json", *extra)
    assert "Traceback" not in err
    return code, json.loads(out)


def recomputed(ws: Workspace, prefix: list[str], suffix: list[str]) -> tuple[float, float]:
    """The prefix's steps and the step on to the suffix; the suffix's steps and the step
    back to its first region."""
    i = [ws.index[name] for name in prefix]
    j = [ws.index[name] for name in suffix]
    walk = [*i, j[0]]
    ring = [*j, j[0]]
    pre = sum(ws.cost(a, b) for a, b in zip(walk, walk[1:], strict=False))
    suf = sum(ws.cost(a, b) for a, b in zip(ring, ring[1:], strict=False))
    return pre, suf


def word_holds(mission: Mission, ws: Workspace, robot: int, plan: dict[str, Any]) -> bool:
    task = mission.robots[robot].task
    assert task is not None
    formula = parse(task)
    sigma = Propositional(tuple(formula.atoms()))
    names = set(sigma.names)

    def letters(regions: list[str]) -> tuple[int, ...]:
        return tuple(sigma.letter_of(ws.regions[ws.index[r]].atoms & names) for r in regions)

    return satisfies(formula, Lasso(letters(plan["prefix"]), letters(plan["suffix"])), sigma)


def spec_beta(mission: Mission) -> float:
    return float((getattr(mission, "plan", None) or {}).get("suffix_weight", 1.0))


# --------------------------------------------------------------------------- every spec


def test_the_specs_are_there_and_listed() -> None:
    assert len(SPECS) >= 7
    assert {s.name for s in SPECS} == set(COSTS)
    readme = (PLANS / "README.md").read_text(encoding="utf-8")
    for spec in SPECS:
        assert f"| `{spec.name}`" in readme, spec.name
    for spec in SPECS:
        assert spec.read_text(encoding="utf-8").startswith("# "), "a comment header"


@pytest.mark.parametrize("spec", SPECS, ids=lambda p: p.stem)
def test_plan_json_has_the_fixed_shape_and_the_exit_status(
    capsys: pytest.CaptureFixture[str], spec: Path
) -> None:
    code, doc = plan_doc(capsys, spec)
    mission = load_mission(str(spec))
    planned = doc["robots"]
    assert list(planned) == [r.name for r in mission.robots if r.task is not None]
    reasons = doc.get("reasons", {})
    assert set(reasons) == {name for name, p in planned.items() if p is None}
    for name, why in reasons.items():
        assert why and all(isinstance(x, str) and x for x in why), name
    assert code == (0 if all(p is not None for p in planned.values()) else 1)
    assert code == (1 if spec.name in IMPOSSIBLE else 0)
    ws = workspace_from_mission(mission)
    assert ws is not None
    for robot in mission.robots:
        p = planned[robot.name]
        if p is None:
            continue
        assert PLAN_KEYS <= set(p)
        assert p["prefix"] and p["suffix"]
        assert p["prefix"][0] == robot.start
        assert set(p["prefix"]) | set(p["suffix"]) <= set(ws.names)


@pytest.mark.parametrize("spec", SPECS, ids=lambda p: p.stem)
def test_costs_recompute_from_the_workspace(capsys: pytest.CaptureFixture[str], spec: Path) -> None:
    _, doc = plan_doc(capsys, spec)
    mission = load_mission(str(spec))
    ws = workspace_from_mission(mission)
    assert ws is not None
    beta = spec_beta(mission)
    assert doc["suffix_weight"] == beta
    for name, p in doc["robots"].items():
        expected = COSTS[spec.name][name]
        if p is None:
            assert expected is None
            continue
        pre, suf = recomputed(ws, p["prefix"], p["suffix"])
        assert p["prefix_cost"] == pytest.approx(pre)
        assert p["suffix_cost"] == pytest.approx(suf)
        assert p["cost"] == pytest.approx(pre + beta * suf)
        assert p["cost"] == pytest.approx(expected), name


@pytest.mark.parametrize("spec", SPECS, ids=lambda p: p.stem)
def test_every_word_satisfies_its_task(capsys: pytest.CaptureFixture[str], spec: Path) -> None:
    _, doc = plan_doc(capsys, spec)
    mission = load_mission(str(spec))
    ws = workspace_from_mission(mission)
    assert ws is not None
    for i, robot in enumerate(mission.robots):
        p = doc["robots"][robot.name]
        if p is not None:
            assert word_holds(mission, ws, i, p), robot.name


@pytest.mark.parametrize("spec", SPECS, ids=lambda p: p.stem)
def test_text_shows_each_robot(capsys: pytest.CaptureFixture[str], spec: Path) -> None:
    code, out, err = run(capsys, "plan", str(spec), "--format", "text")
    assert code == (1 if spec.name in IMPOSSIBLE else 0) and "Traceback" not in err
    lines = out.splitlines()
    assert lines[0].startswith(f"mission {load_mission(str(spec)).name}: ")
    for robot in load_mission(str(spec)).robots:
        assert any(re.match(rf"{robot.name}: (cost |no plan)", line) for line in lines)


def test_the_impossible_task_names_its_atom(capsys: pytest.CaptureFixture[str]) -> None:
    code, doc = plan_doc(capsys, PLANS / "impossible.toml")
    assert code == 1
    assert doc["robots"]["R1"] is None and doc["robots"]["R2"] is not None
    assert any("'archive'" in reason for reason in doc["reasons"]["R1"])
    code, out, _ = run(capsys, "plan", str(PLANS / "impossible.toml"))
    assert code == 1 and "R1: no plan" in out and "'archive'" in out


def test_suffix_weight_on_the_command_line_wins(capsys: pytest.CaptureFixture[str]) -> None:
    spec = PLANS / "warehouse_patrol.toml"
    code, doc = plan_doc(capsys, spec, "--suffix-weight", "0.5")
    assert code == 0 and doc["suffix_weight"] == 0.5
    ws = workspace_from_mission(load_mission(str(spec)))
    assert ws is not None
    for p in doc["robots"].values():
        pre, suf = recomputed(ws, p["prefix"], p["suffix"])
        assert p["cost"] == pytest.approx(pre + 0.5 * suf)


# --------------------------------------------------------------------------- output


def test_output_file_is_written_whole(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec = PLANS / "hospital_avoidance.toml"
    _, printed, _ = run(capsys, "plan", str(spec), "--format", "json")
    target = tmp_path / "plan.json"
    code, out, _ = run(capsys, "plan", str(spec), "--format", "json", "-o", str(target))
    assert code == 0 and out == ""
    text = target.read_text(encoding="utf-8")
    assert text == printed and json.loads(text)["robots"]["R2"]["cost"] == pytest.approx(20.0)
    # A robot without a plan is a result, not a mistake: the file is written too.
    target = tmp_path / "impossible.txt"
    code, out, _ = run(capsys, "plan", str(PLANS / "impossible.toml"), "-o", str(target))
    assert code == 1 and out == ""
    assert "R1: no plan" in target.read_text(encoding="utf-8")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["impossible.txt", "plan.json"]


def test_draw_writes_the_plan_picture(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("matplotlib")
    code, out, err = run(capsys, "draw", str(PLANS / "lab_trigger.toml"), "--output-dir",
                         str(tmp_path))
    assert code == 0, err
    picture = tmp_path / "lab_trigger-plan.png"
    assert picture.is_file() and "lab_trigger-plan.png" in out
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_help_ends_with_the_exit_statuses(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as stop:
        main(["plan", "--help"])
    assert stop.value.code == 0
    out = capsys.readouterr().out
    assert " ".join(out.split()).endswith(" ".join(EXIT_STATUS_HELP.split()))


# --------------------------------------------------------------------------- bad input

ROBOT = """\
[[robots]]
name = "R1"
start = "{start}"
task = "{task}"
"""

MAP = """\
[workspace]

[[workspace.regions]]
name = "dock"
position = [0.0, 0.0]

[[workspace.regions]]
name = "{second}"
position = [3.0, 4.0]
atoms = ["goal"]

[[workspace.edges]]
between = ["dock", "{edge}"]
"""


def mission_text(
    *,
    start: str = "dock",
    task: str = "F goal",
    second: str = "shelf",
    edge: str = "shelf",
    plan: str = "",
) -> str:
    return ROBOT.format(start=start, task=task) + plan + "\n" + MAP.format(second=second, edge=edge)


BAD = [
    # (id, spec text, line of the mistake, key)
    ("unknown-edge-region", mission_text(edge="shelve"), 18, "workspace.edges[0].between[1]"),
    ("duplicate-region", mission_text(second="dock", edge="dock"), 13, "workspace.regions[1].name"),
    ("unknown-start", mission_text(start="charger"), 3, "robots[0].start"),
    ("malformed-task", mission_text(task="F (goal"), 4, "robots[0].task"),
    (
        "negative-suffix-weight",
        mission_text(plan="\n[plan]\nsuffix_weight = -1\n"),
        7,
        "plan.suffix_weight",
    ),
]


@pytest.mark.parametrize(("text", "line", "key"), [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_bad_input_names_file_line_and_key(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, line: int, key: str
) -> None:
    spec = tmp_path / "bad.toml"
    spec.write_text(text, encoding="utf-8")
    assert re.sub(r"\[\d+\]", "", key.split(".")[-1]) in text.splitlines()[line - 1]
    target = tmp_path / "never.json"
    code, out, err = run(capsys, "plan", str(spec), "--format", "json", "-o", str(target))
    assert code == 2 and out == "" and not target.exists()
    assert "Traceback" not in err
    first = err.splitlines()[0]
    assert first.startswith(f"ltlkit plan: error: {spec}:{line}: ")
    assert f"(key '{key}')" in err
    if key != "robots[0].task":  # a formula's syntax error shows the formula and a caret
        assert len(err.strip().splitlines()) == 1


def test_toml_syntax_error_names_file_line_and_column(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = tmp_path / "broken.toml"
    spec.write_text(mission_text().replace('name = "shelf"', 'name = "shelf'), encoding="utf-8")
    code, out, err = run(capsys, "plan", str(spec))
    assert code == 2 and out == "" and "Traceback" not in err
    assert re.match(rf"ltlkit plan: error: {re.escape(str(spec))}:13:\d+: TOML syntax error", err)
    assert len(err.strip().splitlines()) == 1


def test_too_small_a_state_bound_is_bad_input(capsys: pytest.CaptureFixture[str]) -> None:
    spec = PLANS / "office_coverage.toml"
    code, out, err = run(capsys, "plan", str(spec), "--max-states", "1")
    assert code == 2 and out == "" and "Traceback" not in err
    # The bound came from the command line, so the message blames it, and names the robot.
    assert err.startswith("ltlkit plan: error: command line: R1: ") and "--max-states" in err
    assert len(err.strip().splitlines()) == 1
    code, _, err = run(capsys, "plan", str(spec), "--max-states", "0")
    assert code == 2 and "--max-states" in err


def test_a_missing_atom_is_a_warning_on_stderr(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = tmp_path / "warn.toml"
    spec.write_text(mission_text(task="F goal & G !stairs"), encoding="utf-8")
    code, doc = plan_doc(capsys, spec)
    assert code == 0 and doc["robots"]["R1"]["suffix"] == ["shelf"]
    assert any("'stairs'" in w for w in doc.get("warnings", []))
    code, out, err = run(capsys, "plan", str(spec))
    assert code == 0 and "stairs" not in out
    assert err.startswith(f"ltlkit plan: warning: {spec}: robots[0].task (line 4): ")
    assert "no region carries the atom 'stairs'" in err


def test_an_infinite_suffix_weight_is_bad_input(capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run(
        capsys, "plan", str(PLANS / "warehouse_patrol.toml"), "--suffix-weight", "inf"
    )
    assert code == 2 and "--suffix-weight" in err
