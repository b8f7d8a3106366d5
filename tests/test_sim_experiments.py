"""sim.experiments.paper, .tables, .plots: the paper's scenarios and their machinery,
run with a stand-in job; the real simulator only where it is installed."""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, replace
from pathlib import Path
from types import MappingProxyType

import pytest

from ltlkit.errors import LtlkitError
from ltlkit.spec import load_mission
from sim.experiments.paper import (
    SCENARIOS,
    Comparison,
    MethodRuns,
    RunParams,
    RunRecord,
    build_mission,
    compare,
    generate_tasks,
    record_of,
    run_experiment,
    scenario_spec,
)
from sim.experiments.plots import plot_comparisons
from sim.experiments.tables import comparison_dict, format_comparison, format_comparisons, verdict

SPECS = Path(__file__).resolve().parent.parent / "specs"
SPEED = {"sequence": 640.0, "auction": 590.0, "reputation": 530.0, "random": 700.0,
         "simultaneous": 600.0}  # fmt: skip


def stand_in_job(p: RunParams) -> RunRecord:
    """A seeded stand-in for the simulator: time grows with the tasks, noise from the seed."""
    n = len(build_mission(p.spec_text, p.spec_file, p.n_tasks).boxes)
    rng = random.Random(f"{p.method}/{p.seed}")
    return RunRecord(
        method=p.method,
        seed=p.seed,
        n_tasks=n,
        completion_time=SPEED[p.method] * n / 14 + rng.gauss(0.0, 10.0),
        successes=n,
        failures=rng.randint(0, 3),
        reallocations=rng.randint(0, 3),
        accepted=True,
    )


def records(method: str, times: list[float]) -> MethodRuns:
    return MethodRuns(
        method=method,
        n_tasks=14,
        records=tuple(
            RunRecord(
                method=method,
                seed=i,
                n_tasks=14,
                completion_time=t,
                successes=14,
                failures=0,
                reallocations=0,
            )  # fmt: skip
            for i, t in enumerate(times)
        ),
    )


# --------------------------------------------------------------------------- scenarios


def test_scenario_b_is_the_papers_section_4_1() -> None:
    b = SCENARIOS["b"]
    assert b.methods == ("sequence", "auction", "reputation")
    assert b.runs >= 30 and b.paper_runs == 6 and b.protocol == "mean"
    assert dict(b.paper_times) == {"sequence": 635.71, "auction": 591.63, "reputation": 525.15}
    mission = load_mission(scenario_spec(b))
    assert len(mission.robots) == 7 and len(mission.boxes) == 14
    assert mission.bids is not None and mission.drm is not None
    assert [r.reputation for r in mission.robots] == [0.81, 0.61, 0.55, 0.48, 0.83, 0.46, 0.72]


def test_scenario_c_is_the_papers_section_4_2() -> None:
    c = SCENARIOS["c"]
    assert c.methods == ("random", "sequence", "simultaneous", "reputation")
    assert c.task_counts == (9, 33, 180) and c.protocol == "trimmed" and c.runs >= 30
    assert dict(c.paper_improvement) == {33: 0.0435, 180: 0.0357}
    mission = load_mission(scenario_spec(c))
    assert mission.robot_names() == ("S1", "S2", "S3")
    assert len(mission.boxes) == 1 and mission.boxes[0].distance == 0.6
    assert mission.allocation.window == 30.0 and mission.allocation.interval == 30.0
    assert dict(mission.reputation)["m0"] == 0.6 and dict(mission.reputation)["m1"] == 0.5
    # every method may give any task to any robot, as in the paper
    assert all(r.thrust > mission.boxes[0].need for r in mission.robots)


@pytest.mark.parametrize("n", [1, 9, 33, 180])
def test_generate_tasks_copies_the_template(n: int) -> None:
    template = load_mission(SPECS / "three_robots_tasks.toml").boxes[0]
    tasks = generate_tasks(template, n)
    assert [t.name for t in tasks] == [f"O{k}" for k in range(1, n + 1)]
    assert all(replace(t, name=template.name) == template for t in tasks)


def test_generate_tasks_needs_a_positive_count() -> None:
    with pytest.raises(LtlkitError, match="at least 1"):
        generate_tasks(load_mission(SPECS / "three_robots_tasks.toml").boxes[0], 0)


def test_generated_tasks_need_one_template_box() -> None:
    text = (SPECS / "seven_robots.toml").read_text(encoding="utf-8")
    with pytest.raises(LtlkitError, match="one template box"):
        build_mission(text, "seven_robots.toml", 9)


# ----------------------------------------------------------------------------- running


def test_every_method_runs_on_the_same_seeds() -> None:
    c = compare(SPECS / "seven_robots.toml", runs=4, seed=10, job=stand_in_job, workers=1,
                progress=False)  # fmt: skip
    assert [m.method for m in c.methods] == [
        "random", "sequence", "simultaneous", "auction", "reputation"
    ]  # fmt: skip
    assert c.seeds == (10, 11, 12, 13)
    for m in c.methods:
        assert [r.seed for r in m.records] == [10, 11, 12, 13]
        assert {r.method for r in m.records} == {m.method}


def test_experiment_c_groups_runs_by_task_count() -> None:
    out = run_experiment("c", runs=3, task_counts=(2, 5), job=stand_in_job, workers=1,
                         progress=False)  # fmt: skip
    assert [c.n_tasks for c in out] == [2, 5]
    for c in out:
        assert all(r.n_tasks == c.n_tasks for m in c.methods for r in m.records)
        assert c.protocol == "trimmed" and c.paper_improvement is None


def test_results_do_not_depend_on_the_workers() -> None:
    kwargs = dict(runs=3, methods=("sequence", "reputation"), job=stand_in_job, progress=False)
    assert run_experiment("b", workers=1, **kwargs) == run_experiment("b", workers=2, **kwargs)


def test_bad_requests_are_errors() -> None:
    spec = SPECS / "seven_robots.toml"
    with pytest.raises(LtlkitError, match="unknown method"):
        compare(spec, methods=["telepathy"], runs=2, job=stand_in_job, progress=False)
    with pytest.raises(LtlkitError, match="at least 1"):
        compare(spec, runs=0, job=stand_in_job, progress=False)
    with pytest.raises(LtlkitError, match="unknown experiment"):
        run_experiment("z", job=stand_in_job)
    with pytest.raises(LtlkitError, match="protocol"):
        compare(spec, protocol="median", job=stand_in_job)


@dataclass(frozen=True)
class FakeResult:
    """The fields of sim.SimulationResult that a comparison keeps."""

    completion_time: float
    successes: int
    failures: int
    reallocations: int
    accepted: bool | None
    deadlocks: int = 0


def test_record_of_reads_a_simulation_result() -> None:
    p = RunParams(spec_text="", spec_file=None, method="auction", seed=3)
    r = record_of(p, 14, FakeResult(512.5, 14, 1, 2, False, 1))  # type: ignore[arg-type]
    assert r == RunRecord(method="auction", seed=3, n_tasks=14, completion_time=512.5,
                          successes=14, failures=1, reallocations=2, accepted=False,
                          deadlocks=1)  # fmt: skip


# ------------------------------------------------------------------------------ report


def comparison(paper: dict[str, float], **kw: object) -> Comparison:
    methods = (
        records("sequence", [640.0, 645.0, 650.0, 655.0, 660.0]),
        records("reputation", [520.0, 525.0, 530.0, 535.0, 540.0]),
    )
    return Comparison(mission="m", title="t", n_tasks=14, seeds=tuple(range(5)),
                      methods=methods, paper_times=MappingProxyType(paper), **kw)  # type: ignore[arg-type]  # fmt: skip


def test_report_says_where_we_differ_from_the_paper() -> None:
    text = format_comparison(comparison({"sequence": 635.71, "reputation": 525.15}, paper_runs=6))
    assert "reputation: ours 530.00 ± 9.82 s; consistent" in text
    assert (
        "sequence (order): ours 650.00 ± 9.82 s; DIFFERS: the paper's 635.71 s lies below" in text
    )
    assert "the paper's reputation < sequence (same)" in text
    assert "the paper's times give +21.05 % over sequence (order)" in text
    assert "635.71" in text.splitlines()[3]  # title, header, rule, sequence


def test_report_of_the_trimmed_protocol_compares_improvements() -> None:
    text = format_comparison(comparison({}, protocol="trimmed", paper_improvement=0.0435))
    assert "drop max+min (s)" in text
    # ours 650/530 − 1 = +22.64 %, far from the paper's +4.35 %
    assert (
        "reputation over the second best (sequence (order)): ours +22.64 % (drop max+min)" in text
    )
    assert "the paper +4.35 %: DIFFERS" in text


def test_verdict_inside_and_outside() -> None:
    from sim.experiments.stats import mean_ci

    ci = mean_ci([1.0, 2.0, 3.0])
    assert verdict(2.5, ci).startswith("consistent")
    assert "lies above" in verdict(10.0, ci) and "lies below" in verdict(-10.0, ci)


def test_comparison_dict_is_plain_data() -> None:
    import json

    c = comparison({"sequence": 635.71})
    data = json.loads(json.dumps(comparison_dict(c), allow_nan=False))
    assert data["methods"][0]["paper"] == 635.71
    assert data["improvement"]["versus"] == "sequence"


def test_incomplete_runs_are_counted_not_averaged() -> None:
    runs = records("random", [100.0, math.inf, 110.0, 120.0])
    assert runs.times == (100.0, 110.0, 120.0) and runs.incomplete == 1
    assert runs.trimmed == 110.0


# ------------------------------------------------------------------------------- plots


def test_plots_are_written(tmp_path: Path) -> None:
    b = run_experiment("b", runs=3, job=stand_in_job, workers=1, progress=False)
    c = run_experiment("c", runs=3, task_counts=(3, 4), job=stand_in_job, workers=1,
                       progress=False)  # fmt: skip
    for name, comps in (("b.png", b), ("c.svg", c)):
        out = plot_comparisons(comps, tmp_path / name)
        assert out.stat().st_size > 1000
    assert (tmp_path / "b.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "<svg" in (tmp_path / "c.svg").read_text(encoding="utf-8")
    assert format_comparisons(c).count("ranking") == 2


def test_plot_error_names_the_file(tmp_path: Path) -> None:
    b = run_experiment("b", runs=2, job=stand_in_job, workers=1, progress=False)
    with pytest.raises(LtlkitError, match="cannot write the plot"):
        plot_comparisons(b, tmp_path / "chart.nosuchformat")


# ----------------------------------------------------------------- the real simulator


def test_real_runs_are_deterministic_for_a_seed() -> None:
    sim = pytest.importorskip("sim")
    if not hasattr(sim, "simulate"):
        pytest.skip("the simulator core (sim.simulate) is not installed")
    from sim.experiments.paper import run_one

    text = (SPECS / "three_robots_tasks.toml").read_text(encoding="utf-8")
    p = RunParams(spec_text=text, spec_file="three_robots_tasks.toml", method="reputation",
                  seed=5, n_tasks=3)  # fmt: skip
    first, again = run_one(p), run_one(p)
    assert first == again
    assert first.n_tasks == 3 and first.completion_time > 0


def test_report_names_incomplete_runs() -> None:
    c = Comparison(mission="m", title="t", n_tasks=14, seeds=(0, 1, 2, 3),
                   methods=(records("random", [100.0, math.inf, 110.0, 120.0]),
                            records("reputation", [90.0, 95.0, 99.0, 97.0])))  # fmt: skip
    text = format_comparison(c)
    assert "3 + 1 DID NOT COMPLETE" in text
    assert "random: 1 of 4 runs DID NOT COMPLETE" in text


def test_a_method_that_never_completes_is_shown_so() -> None:
    c = Comparison(mission="m", title="t", n_tasks=14, seeds=(0, 1, 2),
                   methods=(records("random", [math.inf] * 3),
                            records("reputation", [90.0, 95.0, 99.0])))  # fmt: skip
    assert c.methods[0].never_completed and not c.methods[1].never_completed
    row = next(line for line in format_comparison(c).splitlines() if line.startswith("random"))
    assert row.split()[1:6] == ["0", "+", "3", "DID", "NOT"]
    assert "DID NOT COMPLETE" in row.split("COMPLETE", 1)[1]


def test_real_runs_agree_across_serial_pool_and_dask() -> None:
    sim = pytest.importorskip("sim")
    if not hasattr(sim, "simulate"):
        pytest.skip("the simulator core (sim.simulate) is not installed")
    distributed = pytest.importorskip("dask.distributed")
    from ltlkit.parallel import run_many
    from sim.experiments.paper import run_one

    text = (SPECS / "three_robots_tasks.toml").read_text(encoding="utf-8")
    params = [
        RunParams(
            spec_text=text, spec_file="three_robots_tasks.toml", method=m, seed=s, n_tasks=3
        )  # fmt: skip
        for m in ("random", "reputation")
        for s in (0, 1)
    ]
    serial = run_many(run_one, params, workers=1, progress=False)
    pool = run_many(run_one, params, workers=2, progress=False)
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None
    ) as cluster:
        remote = run_many(run_one, params, scheduler=cluster.scheduler_address, progress=False)
    assert serial == pool == remote
