"""Experiment ``learning``: the fair test of the seed paper's claim.

docs/simulation.md, "The learning experiment".  One *run* is ``rounds`` rounds of the
same mission (``specs/learning.toml``: hidden reliabilities that differ, equal
priors), the reputation state carried from one round to the next in memory; each run
starts from the spec's priors.  Every method sees the same seeds: round r of run s is
simulated with seed ``s * ROUND_STRIDE + r`` whatever the method (common random
numbers).  A method label is an allocation method (:data:`reputation.METHODS`),
optionally with ``@paper`` or ``@calibrated`` for the reputation dynamics
(``reputation@paper``: the ``reputation`` rule on the paper's literal eqs. 8 and 11).

Per round the run records the success rate of the attempts, the failures, the
completion time, the reallocations and Spearman's ρ between the hidden reliabilities
and the ranking that allocation uses (:func:`reputation.ranking.spearman`): the
posterior mean of the state's evidence (r + 1)/(r + s + 2) for the methods that
allocate by it (``beta``, ``thompson``, ``tail``), Γ(c, ·) of the allocating robot c
(the highest Ω; eq. 6) for every other method; beside it, ρ of the mean Γ over
raters (:func:`reputation.ranking.standing`).  The state is updated by the outcomes
whatever the method allocates by.  Runs go through :func:`ltlkit.parallel.run_many`,
one job per run (its rounds are sequential); statistics come from :mod:`sim.experiments.stats`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ltlkit.errors import LtlkitError
from ltlkit.parallel import run_many
from ltlkit.spec import Mission, load_mission, parse_mission
from reputation.allocators import METHODS
from reputation.params import DYNAMICS
from reputation.state import ReputationState
from sim.experiments.stats import Interval, mean_ci

__all__ = [
    "LEARNING_METHODS",
    "ROUND_STRIDE",
    "LAST_ROUNDS",
    "LearningParams",
    "RoundRecord",
    "LearningRun",
    "MethodCurve",
    "LearningResult",
    "parse_label",
    "run_learning_one",
    "run_learning",
    "learning_spec",
]

#: The methods the experiment compares by default (labels, see the module docs).
LEARNING_METHODS = (
    "thompson",
    "tail",
    "clairvoyant",
    "reputation",
    "reputation@paper",
    "reputation-paper",
    "reputation-paper@paper",
    "beta",
    "auction",
    "sequence",
    "random",
    "greedy",
    "oracle",
)
#: Seeds of run s are s * ROUND_STRIDE + r, r the round (0-based).
ROUND_STRIDE = 10_000
#: The final table averages each run over its last rounds.
LAST_ROUNDS = 5


def parse_label(label: str) -> tuple[str, str | None]:
    """``"method[@dynamics]"`` → (method, dynamics or None for the spec's)."""
    method, _, dynamics = label.partition("@")
    if method not in METHODS:
        raise LtlkitError(f"unknown method '{method}'; choose among {', '.join(METHODS)}")
    if dynamics and dynamics not in DYNAMICS:
        raise LtlkitError(
            f"unknown dynamics '{dynamics}' in '{label}'; choose {' or '.join(DYNAMICS)}"
        )
    return method, dynamics or None


@dataclass(frozen=True, kw_only=True)
class LearningParams:
    """One run: the spec's text (and file name), a method label, the run's seed and
    the number of rounds."""

    spec_text: str
    spec_file: str | None
    label: str
    seed: int
    rounds: int


@dataclass(frozen=True, kw_only=True)
class RoundRecord:
    """One round of one run: attempts' success rate, failures, completion time (inf:
    the round did not complete), reallocations, ρ(allocation's ranking, hidden
    reliability) and ρ(mean Γ over raters, hidden reliability)."""

    success_rate: float
    completion_time: float
    reallocations: int
    rho: float
    failures: int = 0
    rho_raters: float = 0.0


@dataclass(frozen=True, kw_only=True)
class LearningRun:
    label: str
    seed: int
    rounds: tuple[RoundRecord, ...]


#: Methods that allocate by the posterior mean of the state's evidence.
EVIDENCE_METHODS = frozenset({"beta", "thompson", "tail"})


def _learned(label: str, state: ReputationState, t: float) -> np.ndarray:
    """The ranking allocation uses (module docs)."""
    from reputation.queries import overall_row
    from reputation.ranking import beta_expectation

    method, _ = parse_label(label)
    if method in EVIDENCE_METHODS:
        return beta_expectation(state, t)
    return overall_row(state, int(np.argmax(state.omega)), t)


def run_learning_one(params: LearningParams) -> LearningRun:
    """Simulate the rounds of one run (the job :func:`run_learning` sends out)."""
    from reputation.fleet import params_from_mission, state_from_mission
    from reputation.ranking import spearman, standing
    from sim.runner import simulate

    mission = parse_mission(params.spec_text, file=params.spec_file)
    method, dynamics = parse_label(params.label)
    rep = params_from_mission(mission)
    if dynamics is not None:
        rep = replace(rep, dynamics=dynamics)
    state = state_from_mission(mission, rep)
    hidden = [1.0 if r.reliability is None else r.reliability for r in mission.robots]
    order = [state.index(r.name) for r in mission.robots]
    out = []
    for r in range(params.rounds):
        t0 = state.clock
        result = simulate(mission, method=method, seed=params.seed * ROUND_STRIDE + r, state=state)
        state = result.state
        if math.isfinite(result.completion_time):
            state = replace(state, clock=max(state.clock, t0 + result.completion_time))
        attempts = result.successes + result.failures
        learned = _learned(params.label, state, state.clock)[order]
        rho = spearman(learned, hidden)
        mean = spearman(standing(state, state.clock)[order], hidden)
        out.append(
            RoundRecord(
                success_rate=result.successes / attempts if attempts else math.nan,
                completion_time=float(result.completion_time),
                reallocations=int(result.reallocations),
                rho=0.0 if math.isnan(rho) else rho,  # a constant ranking: no information
                failures=int(result.failures),
                rho_raters=0.0 if math.isnan(mean) else mean,
            )
        )
    return LearningRun(label=params.label, seed=params.seed, rounds=tuple(out))


def _ci(values: Sequence[float]) -> Interval:
    finite = [v for v in values if math.isfinite(v)]
    if not finite:
        return Interval(value=math.nan, low=-math.inf, high=math.inf, n=0)
    return mean_ci(finite)


@dataclass(frozen=True, kw_only=True)
class MethodCurve:
    """A method's runs; per-round intervals over the runs and last-rounds means."""

    label: str
    runs: tuple[LearningRun, ...]

    def per_round(self, attribute: str) -> tuple[Interval, ...]:
        """The 95 % interval over runs of ``attribute`` of each round (rounds that did
        not complete are left out of the completion time)."""
        n = len(self.runs[0].rounds)
        return tuple(
            _ci([float(getattr(run.rounds[r], attribute)) for run in self.runs]) for r in range(n)
        )

    def last(self, attribute: str, last: int = LAST_ROUNDS) -> list[float]:
        """Per run, the mean of ``attribute`` over its last ``last`` rounds (inf if a
        completion time among them is inf)."""
        return [
            float(np.mean([getattr(x, attribute) for x in run.rounds[-last:]])) for run in self.runs
        ]

    @property
    def incomplete(self) -> int:
        """Rounds, over all runs, that did not complete."""
        return sum(not math.isfinite(x.completion_time) for run in self.runs for x in run.rounds)


@dataclass(frozen=True, kw_only=True)
class LearningResult:
    mission: str
    rounds: int
    seeds: tuple[int, ...]
    reliabilities: tuple[tuple[str, float], ...]
    methods: tuple[MethodCurve, ...]

    def curve(self, label: str) -> MethodCurve:
        for m in self.methods:
            if m.label == label:
                return m
        raise LtlkitError(f"method '{label}' is not in this experiment")

    def ratio(self, label: str, to: str, attribute: str = "completion_time") -> Interval | None:
        """The mean over runs of run k's last-rounds mean of ``attribute`` for ``label``
        divided by the same for ``to`` on the same seeds (paired), with its interval;
        None when ``to`` is not in the experiment."""
        if to not in {m.label for m in self.methods}:
            return None
        a, b = self.curve(label).last(attribute), self.curve(to).last(attribute)
        return _ci([x / y for x, y in zip(a, b, strict=True) if y > 0])


def learning_spec() -> Path:
    """``specs/learning.toml`` of the source tree."""
    path = Path(__file__).resolve().parents[2] / "specs" / "learning.toml"
    if not path.is_file():
        raise LtlkitError(
            "the learning experiment's spec specs/learning.toml is not here "
            "(an installed copy has no specs/); give the spec file explicitly"
        )
    return path


def _methods(mission: Mission, labels: Sequence[str] | None) -> tuple[str, ...]:
    if labels:
        chosen = tuple(dict.fromkeys(labels))
    else:
        chosen = tuple(
            m for m in LEARNING_METHODS if mission.bids is not None or not m.startswith("auction")
        )
    for label in chosen:
        method, _ = parse_label(label)
        if method == "auction" and mission.bids is None:
            raise LtlkitError("the auction needs a bid matrix: add 'bids' to the spec")
    return chosen


def run_learning(
    spec: str | Path | None = None,
    *,
    rounds: int = 20,
    runs: int = 10,
    seed: int = 0,
    methods: Sequence[str] | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = True,
) -> LearningResult:
    """Run the experiment: every method ``runs`` times (seeds ``seed`` …), each run
    ``rounds`` rounds with the state carried over (module docs)."""
    if rounds < 1 or runs < 1:
        raise LtlkitError("the learning experiment needs at least one round and one run")
    path = learning_spec() if spec is None else Path(spec)
    mission = load_mission(path)
    text = path.read_text(encoding="utf-8")
    labels = _methods(mission, methods)
    seeds = tuple(range(seed, seed + runs))
    params = [
        LearningParams(spec_text=text, spec_file=str(path), label=m, seed=s, rounds=rounds)
        for m in labels
        for s in seeds
    ]
    done = run_many(
        run_learning_one,
        params,
        workers=workers,
        scheduler=scheduler,
        progress=progress,
        label="learning",
    )
    return LearningResult(
        mission=mission.name,
        rounds=rounds,
        seeds=seeds,
        reliabilities=tuple(
            (r.name, 1.0 if r.reliability is None else r.reliability) for r in mission.robots
        ),
        methods=tuple(
            MethodCurve(label=m, runs=tuple(done[i * runs : (i + 1) * runs]))
            for i, m in enumerate(labels)
        ),
    )
