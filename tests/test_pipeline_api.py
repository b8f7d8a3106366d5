"""The whole pipeline from Python in a few lines: load, check, allocate, simulate, monitor."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import ltlkit
import reputation
import sim

ROOT = Path(__file__).resolve().parent.parent
SPEC = ROOT / "specs" / "box_pushing.toml"


def _readme_session() -> str:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## From Python", 1)[1]
    found = re.search(r"```python\n(.+?)\n```", section, re.S)
    assert found is not None
    return found.group(1)


def test_readme_python_session_runs_in_under_ten_lines(capsys) -> None:  # type: ignore[no-untyped-def]
    code = _readme_session()
    assert len([line for line in code.splitlines() if line.strip()]) < 10
    exec(compile(code, "README.md", "exec"), {})
    # the robots act on their P_i: the plan's first jobs are not in the story, the run stops
    assert capsys.readouterr().out.split() == ["True", "False", "False"]


def test_a_given_plan_and_check_are_used_not_recomputed(monkeypatch: pytest.MonkeyPatch) -> None:
    import ltlkit.decomposition.checker as checker

    mission = ltlkit.load_mission(SPEC)
    report = ltlkit.check(mission)
    calls = []
    original = checker.decompose
    monkeypatch.setattr(checker, "decompose", lambda *a, **k: calls.append(1) or original(*a, **k))
    import ltlkit.decomposition as package

    monkeypatch.setattr(package, "decompose", checker.decompose)
    given = sim.simulate(mission, plan=sim.homologous_plan(mission), check=report, seed=0)
    assert calls == []  # the monitor was built from the report
    default = sim.simulate(mission, seed=0)
    assert given.trace == default.trace and given.monitor.accepted


def test_run_decomposes_once(monkeypatch: pytest.MonkeyPatch) -> None:
    import sim.executor.monitor
    import sim.pipeline

    calls = []
    original = sim.pipeline.decompose
    monkeypatch.setattr(sim.pipeline, "decompose",
                        lambda *a, **k: calls.append(1) or original(*a, **k))
    import ltlkit.decomposition

    monkeypatch.setattr(ltlkit.decomposition, "decompose",
                        lambda *a, **k: calls.append(2) or original(*a, **k))
    report = sim.pipeline.run_mission(SPEC)
    assert calls == [1] and report.result is not None and report.result.monitor.accepted
    assert reputation.METHODS  # the methods a plan can come from
