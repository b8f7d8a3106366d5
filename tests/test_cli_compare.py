"""``ltlkit compare``: options, output, exit statuses, local and Dask runs.

The simulator is replaced by a seeded stand-in (``sim.experiments.run_one`` is
patched); the stand-in is a module-level function, so spawned workers and Dask
workers run it too.
"""

from __future__ import annotations

import io
import json
import random
import sys
from pathlib import Path

import pytest

import sim.experiments.paper
from ltlkit.cli import main
from sim.experiments.paper import RunParams, RunRecord, build_mission

SPECS = Path(__file__).resolve().parent.parent / "specs"
SEVEN = str(SPECS / "seven_robots.toml")


def stand_in(p: RunParams) -> RunRecord:
    n = len(build_mission(p.spec_text, p.spec_file, p.n_tasks).boxes)
    rng = random.Random(f"{p.method}/{p.seed}")
    base = {"sequence": 640.0, "auction": 590.0}.get(p.method, 530.0)
    return RunRecord(method=p.method, seed=p.seed, n_tasks=n,
                     completion_time=base * n / 14 + rng.gauss(0.0, 10.0), successes=n,
                     failures=rng.randint(0, 2), reallocations=0, accepted=True)  # fmt: skip


def rejecting(p: RunParams) -> RunRecord:
    r = stand_in(p)
    return RunRecord(**{**r.__dict__, "accepted": p.seed != 1})


class FakeTTY(io.StringIO):
    def isatty(self) -> bool:
        return True


@pytest.fixture
def fake_sim(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(sim.experiments.paper, "run_one", stand_in)


def test_help_lists_the_options_and_exit_statuses(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["compare", "--help"])
    out = capsys.readouterr().out
    for option in ("--runs", "--methods", "--plot", "--scheduler", "--workers", "--seed",
                   "--experiment", "exit status"):  # fmt: skip
        assert option in out


@pytest.mark.usefixtures("fake_sim")
def test_compare_prints_a_table(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["compare", SEVEN, "--runs", "3", "--methods", "sequence,reputation", "-j", "1"]
    assert main(argv) == 0
    out, err = capsys.readouterr()
    assert "3 seeded runs per method (seeds 0-2" in out
    assert "sequence (order)" in out and "reputation over the second best (sequence" in out
    assert "auction" not in out
    assert err == ""  # not a terminal: no progress bar


@pytest.mark.usefixtures("fake_sim")
def test_experiment_b_is_beside_the_paper(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    chart = tmp_path / "fig8.png"
    assert (
        main(["compare", "--experiment", "b", "--runs", "3", "-j", "1", "--plot", str(chart)]) == 0
    )
    out = capsys.readouterr().out
    for figure in ("635.71", "591.63", "525.15"):
        assert figure in out
    assert "paper (s, 6 runs)" in out and "ranking, fastest first" in out
    assert chart.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.usefixtures("fake_sim")
def test_experiment_c_runs_each_task_count(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["compare", "-x", "c", "--runs", "3", "--tasks", "3,33", "-j", "1"]) == 0
    out = capsys.readouterr().out
    assert "(three-robots-tasks, 3 tasks)" in out and "(three-robots-tasks, 33 tasks)" in out
    assert "drop max+min (s)" in out
    assert "the paper +4.35 %" in out and "the paper gives no figure for this N" in out


@pytest.mark.usefixtures("fake_sim")
def test_json_output_to_a_file(tmp_path: Path) -> None:
    out = tmp_path / "report.json"
    argv = ["compare", SEVEN, "-n", "2", "-m", "auction", "-m", "reputation", "-j", "1",
            "--format", "json", "-o", str(out)]  # fmt: skip
    assert main(argv) == 0
    (data,) = json.loads(out.read_text(encoding="utf-8"))
    assert [m["method"] for m in data["methods"]] == ["auction", "reputation"]
    assert [r["seed"] for r in data["methods"][0]["records"]] == [0, 1]


@pytest.mark.usefixtures("fake_sim")
def test_progress_bar_on_a_terminal(monkeypatch: pytest.MonkeyPatch) -> None:
    tty = FakeTTY()
    monkeypatch.setattr(sys, "stderr", tty)
    assert main(["compare", SEVEN, "-n", "2", "-m", "reputation", "-j", "1"]) == 0
    assert "compare |" in tty.getvalue() and "2/2 100%" in tty.getvalue()
    tty.seek(0)
    tty.truncate()
    assert main(["compare", SEVEN, "-n", "2", "-m", "reputation", "-j", "1", "--no-progress"]) == 0
    assert tty.getvalue() == ""


def test_a_rejected_trace_exits_1(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr(sim.experiments.paper, "run_one", rejecting)
    assert main(["compare", SEVEN, "-n", "3", "-m", "reputation", "-j", "1"]) == 1
    assert "WARNING: the runtime monitor rejected 1 run(s)" in capsys.readouterr().out


@pytest.mark.usefixtures("fake_sim")
@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["compare"], "give a mission spec"),
        (["compare", SEVEN, "--tasks", "x"], "--tasks takes whole numbers"),
        (["compare", SEVEN, "--tasks", "3,4"], "need --experiment c"),
        (
            ["compare", SEVEN, "-m", "telepathy"],
            "command line: --method: unknown allocation method 'telepathy'",
        ),
        (["compare", SEVEN, "--runs", "0"], "at least 1"),
        (["compare", SEVEN, "--workers", "0"], "workers must be at least 1"),
        (["compare", "no/such/spec.toml"], "cannot read the mission spec"),
        (["compare", SEVEN, "--scheduler", "bogus://x:1", "-n", "1"], "scheduler address"),
    ],
)
def test_bad_input_exits_2(
    argv: list[str], message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    if "--scheduler" in argv:
        pytest.importorskip("dask.distributed")
    assert main(argv) == 2
    assert message in capsys.readouterr().err


@pytest.mark.usefixtures("fake_sim")
def test_dask_scheduler_gives_the_local_report(capsys: pytest.CaptureFixture[str]) -> None:
    distributed = pytest.importorskip("dask.distributed")
    argv = ["compare", "-x", "b", "-n", "3", "--format", "json"]
    assert main([*argv, "-j", "2"]) == 0
    local = capsys.readouterr().out
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None
    ) as cluster:
        assert main([*argv, "--scheduler", cluster.scheduler_address]) == 0
    assert capsys.readouterr().out == local
