"""Experiment ``learning`` (docs/simulation.md, "The learning
experiment") and the unrelated-priors variant of scenario (b)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import sim.runner
from ltlkit.cli import main
from ltlkit.errors import LtlkitError
from ltlkit.spec import load_mission
from reputation.ranking import spearman
from sim.experiments.learning import (
    LEARNING_METHODS,
    ROUND_STRIDE,
    LearningParams,
    parse_label,
    run_learning,
    run_learning_one,
)
from sim.experiments.learning_report import (
    format_learning,
    learning_dict,
    plot_learning,
    recommendation,
)
from sim.experiments.paper import build_mission, unrelated_reliabilities

SPECS = Path(__file__).resolve().parent.parent / "specs"
LEARNING = SPECS / "learning.toml"


def test_the_spec_hides_different_reliabilities_behind_equal_priors() -> None:
    mission = load_mission(LEARNING)
    assert len(mission.robots) == 7 and len(mission.boxes) == 14
    rel = [r.reliability for r in mission.robots]
    assert min(rel) == pytest.approx(0.35) and max(rel) == pytest.approx(0.95)
    assert len(set(rel)) == 7
    assert abs(spearman(range(7), rel)) < 0.5  # shuffled against the robot order
    assert {r.reputation for r in mission.robots} == {0.5}
    assert mission.bids is not None and len(mission.bids) == 7


def test_labels_name_a_method_and_optionally_the_dynamics() -> None:
    assert parse_label("reputation@paper") == ("reputation", "paper")
    assert parse_label("beta") == ("beta", None)
    with pytest.raises(LtlkitError):
        parse_label("reputation@literal")
    with pytest.raises(LtlkitError):
        parse_label("nobody")
    assert {"reputation", "reputation@paper", "auction", "oracle"} <= set(LEARNING_METHODS)


def test_the_state_is_carried_over_rounds(monkeypatch: pytest.MonkeyPatch) -> None:
    seen: list[tuple[int, float, float]] = []
    real = sim.runner.simulate

    def spy(mission, **kw):  # type: ignore[no-untyped-def]
        state = kw["state"]
        seen.append((kw["seed"], state.clock, float(state.evidence.sum())))
        return real(mission, **kw)

    monkeypatch.setattr(sim.runner, "simulate", spy)
    text = LEARNING.read_text(encoding="utf-8")
    run = run_learning_one(
        LearningParams(spec_text=text, spec_file=None, label="greedy", seed=3, rounds=3)
    )
    assert [s for s, _, _ in seen] == [3 * ROUND_STRIDE + r for r in range(3)]
    assert seen[0][1:] == (0.0, 0.0)  # the first round starts from the priors
    assert seen[1][1] > 0.0 and seen[2][1] > seen[1][1]  # the clock goes on
    assert seen[2][2] > seen[1][2] > 0.0  # the evidence accumulates
    assert len(run.rounds) == 3
    for r in run.rounds:
        assert 0.0 <= r.success_rate <= 1.0 and -1.0 <= r.rho <= 1.0


def test_a_small_experiment_reports_every_measure(tmp_path: Path) -> None:
    result = run_learning(
        rounds=2, runs=2, methods=["reputation", "greedy", "oracle"], workers=1, progress=False
    )
    oracle = result.ratio("oracle", "oracle")
    assert oracle is not None and oracle.value == pytest.approx(1.0)
    greedy = result.curve("greedy")
    mine = result.curve("reputation")
    pairs = zip(mine.last("completion_time"), greedy.last("completion_time"), strict=True)
    expected = [a / b for a, b in pairs]
    ratio = result.ratio("reputation", "greedy")
    assert ratio is not None and ratio.value == pytest.approx(sum(expected) / 2)  # paired
    text = format_learning(result)
    assert "time / oracle" in text and "Spearman" in text and "reputation" in text
    data = learning_dict(result)
    assert [m["method"] for m in data["methods"]] == ["reputation", "greedy", "oracle"]
    assert len(data["methods"][0]["per_round"]["rho"]) == 2
    out = plot_learning(result, tmp_path / "curves.png")
    assert out.read_bytes()[:4] == b"\x89PNG"


def test_the_table_names_the_fastest_method_and_the_fewest_failures() -> None:
    result = run_learning(
        rounds=1, runs=2, methods=["thompson", "greedy", "clairvoyant"], workers=1, progress=False
    )
    times = {m.label: float(np.mean(m.last("completion_time"))) for m in result.methods}
    fails = {m.label: float(np.mean(m.last("failures"))) for m in result.methods}
    sentence = recommendation(result)
    assert sentence.startswith(
        f"On {result.mission} the fastest method is {min(times, key=times.get)} ("
    )
    assert f"and {min(fails, key=fails.__getitem__)} has the fewest failures" in sentence
    text = format_learning(result, per_round=False)
    assert text.rstrip().endswith(sentence)
    assert "time / clairvoyant" in text and "time / random" not in text
    assert "recommendation" in learning_dict(result)


def test_runs_are_reproducible_and_common_to_the_methods() -> None:
    text = LEARNING.read_text(encoding="utf-8")
    p = LearningParams(spec_text=text, spec_file=None, label="random", seed=1, rounds=2)
    assert run_learning_one(p) == run_learning_one(p)


def test_cli_runs_the_learning_experiment(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    plot = tmp_path / "curves.png"
    code = main(["compare", "--experiment", "learning", "--rounds", "1", "--runs", "2",
                 "-m", "greedy,reputation@paper", "-j", "1", "--no-progress",
                 "--format", "json", "--plot", str(plot)])  # fmt: skip
    assert code == 0
    data = json.loads(capsys.readouterr().out)
    assert data["experiment"] == "learning" and data["rounds"] == 1
    assert [m["method"] for m in data["methods"]] == ["greedy", "reputation@paper"]
    assert plot.is_file()


def test_unrelated_priors_permute_the_reliabilities() -> None:
    mission = build_mission((SPECS / "seven_robots.toml").read_text(encoding="utf-8"))
    spec = [r.reliability for r in mission.robots]
    priors = [r.reputation for r in mission.robots]
    assert spec == priors  # the paper's protocol: reliability = initial reputation
    new = unrelated_reliabilities(mission)
    assert sorted(new) == sorted(spec) and list(new) != spec
    assert abs(spearman(priors, new)) < 0.1
    assert not math.isnan(spearman(priors, new))


def test_scenario_b_runs_with_unrelated_priors() -> None:
    from sim.experiments.paper import RunParams, RunRecord, run_experiment

    seen: list[tuple[float, ...] | None] = []

    def job(p: RunParams) -> RunRecord:
        seen.append(p.reliabilities)
        return RunRecord(method=p.method, seed=p.seed, n_tasks=14, completion_time=500.0,
                         successes=14, failures=0, reallocations=0, accepted=True)  # fmt: skip

    (c,) = run_experiment("b", runs=2, methods=["greedy"], workers=1, progress=False, job=job,
                          priors="unrelated")  # fmt: skip
    mission = build_mission((SPECS / "seven_robots.toml").read_text(encoding="utf-8"))
    assert seen == [unrelated_reliabilities(mission)] * 2
    assert "unrelated" in c.title and not c.paper_times
    (d,) = run_experiment("b", runs=1, methods=["greedy"], workers=1, progress=False, job=job)
    assert seen[-1] is None and d.paper_times
