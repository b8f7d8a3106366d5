"""The seed paper's experiments as data, and the runner of seeded comparisons.

A comparison runs every method on the same seeds ``seed, seed + 1, …`` (common random
numbers: run k of every method sees the same draws where the methods agree), through
:func:`ltlkit.parallel.run_many`, and summarises the completion times with
:mod:`sim.experiments.stats` into the values of :mod:`sim.experiments.comparison`.  Each run is one
:class:`RunParams` → :func:`run_one` → :class:`~sim.experiments.comparison.RunRecord`; the
parameters carry the spec's *text*, so a worker (a local process or a Dask worker on
another machine) rebuilds the mission without the file.

:data:`SCENARIOS` holds the paper's two comparisons:

- ``b``, §4.1: seven robots, 14 boxes (``specs/seven_robots.toml``): sequence, auction
  (bid matrix eq. 16) and reputation (eq. 17, DRM eq. 18); the paper averages six runs
  and reports 635.71 / 591.63 / 525.15 s.  We run 30 and give a 95 % interval.
- ``c``, §4.2: three robots, N = 9, 33, 180 tasks (``specs/three_robots_tasks.toml``):
  random, order (sequence), simultaneous, reputation; the paper drops the max and the
  min and averages the rest, and reports reputation +4.35 % (N = 33) and +3.57 %
  (N = 180) over the second best.  The N tasks come from the spec's one template box
  by :func:`generate_tasks`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING

from ltlkit.errors import LtlkitError
from ltlkit.parallel import run_many
from ltlkit.spec import BoxSpec, Mission, load_mission, parse_mission
from reputation.allocators import METHODS
from sim.experiments.comparison import Comparison, MethodRuns, RunRecord
from sim.experiments.variants import UNRELATED, unrelated_reliabilities

if TYPE_CHECKING:
    from sim.executor.result import SimulationResult

__all__ = [
    "PAPER_NAMES",
    "Scenario",
    "SCENARIOS",
    "RunParams",
    "RunRecord",
    "MethodRuns",
    "Comparison",
    "generate_tasks",
    "build_mission",
    "run_one",
    "record_of",
    "default_methods",
    "scenario_spec",
    "compare",
    "run_experiment",
    "UNRELATED",
    "unrelated_reliabilities",
]

#: The paper's names of our methods where they differ (§4.2 "order distribution").
PAPER_NAMES: Mapping[str, str] = MappingProxyType({"sequence": "order"})

_PROTOCOLS = ("mean", "trimmed")


@dataclass(frozen=True, kw_only=True)
class Scenario:
    """One of the paper's comparisons: its spec (a file under ``specs/``), methods,
    task counts (``None``: the spec's boxes), our number of runs, the paper's
    statistic (``"mean"`` of all runs or ``"trimmed"``: drop the max and the min) and
    the paper's figures: completion times by method, improvements of ``focus`` over
    the second best by task count."""

    key: str
    title: str
    spec: str
    methods: tuple[str, ...]
    task_counts: tuple[int | None, ...] = (None,)
    runs: int = 30
    protocol: str = "mean"
    paper_runs: int | None = None
    paper_times: Mapping[str, float] = field(default_factory=lambda: MappingProxyType({}))
    paper_improvement: Mapping[int, float] = field(default_factory=lambda: MappingProxyType({}))
    focus: str = "reputation"


SCENARIOS: Mapping[str, Scenario] = MappingProxyType(
    {
        "b": Scenario(
            key="b",
            title="Seed §4.1: seven robots, 14 boxes",
            spec="seven_robots.toml",
            methods=("sequence", "auction", "reputation"),
            runs=30,
            protocol="mean",
            paper_runs=6,
            paper_times=MappingProxyType(
                {"sequence": 635.71, "auction": 591.63, "reputation": 525.15}
            ),
        ),
        "c": Scenario(
            key="c",
            title="Seed §4.2: three robots, N tasks",
            spec="three_robots_tasks.toml",
            methods=("random", "sequence", "simultaneous", "reputation"),
            task_counts=(9, 33, 180),
            runs=30,
            protocol="trimmed",
            paper_improvement=MappingProxyType({33: 0.0435, 180: 0.0357}),
        ),
    }
)


# ------------------------------------------------------------------------------ one run


@dataclass(frozen=True, kw_only=True)
class RunParams:
    """One seeded run: the spec's text (and file name, for messages), the method, the
    seed, for generated missions the number of tasks, and hidden reliabilities that
    replace the spec's (in robot order; the ``unrelated`` priors variant)."""

    spec_text: str
    spec_file: str | None
    method: str
    seed: int
    n_tasks: int | None = None
    reliabilities: tuple[float, ...] | None = None


def generate_tasks(template: BoxSpec, n: int) -> tuple[BoxSpec, ...]:
    """N tasks ``O1..ON`` from one template box (§4.2: "the tasks numbered O_1, …,
    O_N"): the template's need, window and distance; no position (the simulator lays
    the boxes out in area 2)."""
    if n < 1:
        raise LtlkitError(f"the number of tasks must be at least 1, not {n}")
    return tuple(
        replace(template, name=f"{template.name}{k}", position=None) for k in range(1, n + 1)
    )


def build_mission(text: str, file: str | None = None, n_tasks: int | None = None) -> Mission:
    """The mission of a spec text; with ``n_tasks``, its one box copied into N tasks."""
    mission = parse_mission(text, file=file)
    if n_tasks is None:
        return mission
    if len(mission.boxes) != 1:
        raise mission.spec_error(
            f"generating {n_tasks} tasks needs exactly one template box, not {len(mission.boxes)}",
            "boxes",
        )
    if mission.bids is not None:
        raise mission.spec_error("a bid matrix cannot follow generated tasks", "bids")
    return replace(mission, boxes=generate_tasks(mission.boxes[0], n_tasks))


def record_of(params: RunParams, n_tasks: int, result: SimulationResult) -> RunRecord:
    """The :class:`RunRecord` of a :class:`sim.SimulationResult` (``accepted``: the
    runtime monitor's verdict, None when nothing was monitored)."""
    return RunRecord(
        method=params.method,
        seed=params.seed,
        n_tasks=n_tasks,
        completion_time=float(result.completion_time),
        successes=int(result.successes),
        failures=int(result.failures),
        reallocations=int(result.reallocations),
        accepted=result.accepted,
        deadlocks=int(result.deadlocks),
    )


def run_one(params: RunParams) -> RunRecord:
    """Simulate one run (the job that :func:`compare` sends to the workers)."""
    from sim.runner import simulate  # the simulator core, imported where the job runs

    mission = build_mission(params.spec_text, params.spec_file, params.n_tasks)
    if params.reliabilities is not None:
        mission = replace(
            mission,
            robots=tuple(
                replace(r, reliability=x)
                for r, x in zip(mission.robots, params.reliabilities, strict=True)
            ),
        )
    result = simulate(mission, method=params.method, seed=params.seed)
    return record_of(params, len(mission.boxes), result)


# ------------------------------------------------------------------------------ running


def default_methods(mission: Mission) -> tuple[str, ...]:
    """random, sequence, simultaneous, reputation, and auction when the spec has bids."""
    base = ("random", "sequence", "simultaneous")
    return (*base, "auction", "reputation") if mission.bids is not None else (*base, "reputation")


def _check_methods(methods: Sequence[str]) -> tuple[str, ...]:
    out = tuple(dict.fromkeys(methods))
    if not out:
        raise LtlkitError("no method to compare")
    for m in out:
        if m not in METHODS:
            raise LtlkitError(f"unknown method '{m}'; choose among {', '.join(METHODS)}")
    return out


def scenario_spec(scenario: Scenario) -> Path:
    """The scenario's spec file in the source tree's ``specs/`` folder."""
    path = Path(__file__).resolve().parents[2] / "specs" / scenario.spec
    if not path.is_file():
        raise LtlkitError(
            f"scenario {scenario.key}'s spec specs/{scenario.spec} is not here "
            "(an installed copy has no specs/); give the spec file explicitly"
        )
    return path


def _read(spec: str | Path) -> tuple[str, str]:
    load_mission(spec)  # every mistake reported with its line, before any worker starts
    return Path(spec).read_text(encoding="utf-8"), str(spec)


def _comparisons(
    text: str,
    file: str,
    methods: tuple[str, ...],
    task_counts: Sequence[int | None],
    runs: int,
    seed: int,
    *,
    job: Callable[[RunParams], RunRecord] | None,
    workers: int | None,
    scheduler: str | None,
    progress: bool,
    scenario: Scenario | None,
    reliabilities: tuple[float, ...] | None = None,
) -> tuple[Comparison, ...]:
    if runs < 1:
        raise LtlkitError(f"the number of runs must be at least 1, not {runs}")
    missions = {n: build_mission(text, file, n) for n in task_counts}
    seeds = tuple(range(seed, seed + runs))
    params = [
        RunParams(
            spec_text=text,
            spec_file=file,
            method=m,
            seed=s,
            n_tasks=n,
            reliabilities=reliabilities,
        )
        for n in task_counts
        for m in methods
        for s in seeds
    ]
    records = run_many(
        run_one if job is None else job,
        params,
        workers=workers,
        scheduler=scheduler,
        progress=progress,
        label="compare",
    )
    out = []
    for i, n in enumerate(task_counts):
        mission = missions[n]
        block = records[i * len(methods) * runs : (i + 1) * len(methods) * runs]
        count = len(mission.boxes)
        out.append(
            Comparison(
                mission=mission.name,
                title=scenario.title
                if scenario
                else mission.description.rstrip(". ") or mission.name,
                n_tasks=count,
                seeds=seeds,
                methods=tuple(
                    MethodRuns(
                        method=m, n_tasks=count, records=tuple(block[j * runs : (j + 1) * runs])
                    )
                    for j, m in enumerate(methods)
                ),
                protocol=scenario.protocol if scenario else "mean",
                focus=scenario.focus if scenario else "reputation",
                paper_runs=scenario.paper_runs if scenario else None,
                paper_times=scenario.paper_times if scenario else MappingProxyType({}),
                paper_improvement=scenario.paper_improvement.get(count) if scenario else None,
            )
        )
    return tuple(out)


def compare(
    spec: str | Path,
    *,
    methods: Sequence[str] | None = None,
    runs: int = 30,
    seed: int = 0,
    n_tasks: int | None = None,
    protocol: str = "mean",
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = True,
    job: Callable[[RunParams], RunRecord] | None = None,
) -> Comparison:
    """Run every method ``runs`` times on the mission ``spec`` (seeds ``seed`` …
    ``seed + runs − 1``) and summarise; ``n_tasks`` generates that many tasks from the
    spec's one box; ``protocol`` is the statistic of the improvement (mean/trimmed);
    ``job`` replaces :func:`run_one` (looked up when called)."""
    if protocol not in _PROTOCOLS:
        raise LtlkitError(f"unknown protocol '{protocol}'; choose mean or trimmed")
    text, file = _read(spec)
    mission = build_mission(text, file, n_tasks)
    chosen = _check_methods(methods if methods else default_methods(mission))
    (result,) = _comparisons(
        text,
        file,
        chosen,
        (n_tasks,),
        runs,
        seed,
        job=job,
        workers=workers,
        scheduler=scheduler,
        progress=progress,
        scenario=None,
    )
    return replace(result, protocol=protocol)


def run_experiment(
    scenario: Scenario | str,
    *,
    spec: str | Path | None = None,
    runs: int | None = None,
    seed: int = 0,
    methods: Sequence[str] | None = None,
    task_counts: Sequence[int | None] | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = True,
    job: Callable[[RunParams], RunRecord] | None = None,
    priors: str = "spec",
) -> tuple[Comparison, ...]:
    """Run the paper's scenario (``"b"`` or ``"c"``, or a :class:`Scenario`) by its
    protocol: one :class:`Comparison` per task count, all runs in one parallel batch.
    ``spec``, ``runs``, ``methods`` and ``task_counts`` override the scenario's.
    ``priors="unrelated"``: the hidden reliabilities permuted against the initial
    reputations (:func:`unrelated_reliabilities`), without the paper's figures."""
    if priors not in ("spec", "unrelated"):
        raise LtlkitError(f"unknown priors '{priors}'; choose spec or unrelated")
    if isinstance(scenario, str):
        try:
            scenario = SCENARIOS[scenario]
        except KeyError:
            raise LtlkitError(
                f"unknown experiment '{scenario}'; choose {' or '.join(SCENARIOS)}"
            ) from None
    text, file = _read(spec if spec is not None else scenario_spec(scenario))
    reliabilities = None
    if priors == "unrelated":
        reliabilities = unrelated_reliabilities(build_mission(text, file))
        scenario = replace(
            scenario,
            title=scenario.title + ", hidden reliabilities unrelated to the priors",
            paper_times=MappingProxyType({}),
            paper_improvement=MappingProxyType({}),
        )
    return _comparisons(
        text,
        file,
        _check_methods(methods if methods else scenario.methods),
        tuple(task_counts) if task_counts else scenario.task_counts,
        scenario.runs if runs is None else runs,
        seed,
        job=job,
        workers=workers,
        scheduler=scheduler,
        progress=progress,
        scenario=scenario,
        reliabilities=reliabilities,
    )
