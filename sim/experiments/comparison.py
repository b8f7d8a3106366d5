"""The results of a comparison: runs, per-method summaries, the improvement.

A :class:`RunRecord` is what a comparison keeps of one simulation; a
:class:`MethodRuns` holds one method's runs at one task count with our statistic
(mean and 95 % interval) and the paper's (§4.2: drop the max and the min); a
:class:`Comparison` holds every method's runs on one mission, with the paper's
figures, and gives the improvement of the focus method over the second best.
Plain frozen values: picklable, comparable, no behaviour beyond :mod:`sim.experiments.stats`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType

from sim.experiments.stats import (
    Improvement,
    Interval,
    improvement_over_second_best,
    mean_ci,
    trimmed_mean,
)

__all__ = ["RunRecord", "MethodRuns", "Comparison"]


@dataclass(frozen=True, kw_only=True)
class RunRecord:
    """What a comparison keeps of one simulation (:class:`sim.SimulationResult`)."""

    method: str
    seed: int
    n_tasks: int
    completion_time: float
    successes: int
    failures: int
    reallocations: int
    accepted: bool | None = None
    deadlocks: int = 0

    @property
    def completed(self) -> bool:
        return math.isfinite(self.completion_time)


@dataclass(frozen=True, kw_only=True)
class MethodRuns:
    """The runs of one method at one task count."""

    method: str
    n_tasks: int
    records: tuple[RunRecord, ...]

    @property
    def times(self) -> tuple[float, ...]:
        """Completion times of the runs that completed."""
        return tuple(r.completion_time for r in self.records if r.completed)

    @property
    def incomplete(self) -> int:
        return sum(not r.completed for r in self.records)

    @property
    def never_completed(self) -> bool:
        """No run of this method completed (``DID NOT COMPLETE`` in the tables)."""
        return bool(self.records) and not self.times

    @property
    def rejected(self) -> int:
        """Runs whose trace the runtime monitor rejected."""
        return sum(r.accepted is False for r in self.records)

    @property
    def interval(self) -> Interval:
        """Our statistic: the mean with its 95 % Student-t interval."""
        return mean_ci(self.times)

    @property
    def trimmed(self) -> float | None:
        """The paper's §4.2 statistic (None with fewer than 3 completed runs)."""
        return trimmed_mean(self.times) if len(self.times) >= 3 else None

    def mean_of(self, attribute: str) -> float:
        values = [getattr(r, attribute) for r in self.records]
        return sum(values) / len(values) if values else math.nan


@dataclass(frozen=True, kw_only=True)
class Comparison:
    """Every method's runs on one mission (one task count), with the paper's figures."""

    mission: str
    title: str
    n_tasks: int
    seeds: tuple[int, ...]
    methods: tuple[MethodRuns, ...]
    protocol: str = "mean"
    focus: str = "reputation"
    paper_runs: int | None = None
    paper_times: Mapping[str, float] = field(default_factory=lambda: MappingProxyType({}))
    paper_improvement: float | None = None

    def runs_of(self, method: str) -> MethodRuns:
        for m in self.methods:
            if m.method == method:
                return m
        raise KeyError(method)

    def statistic(self, method: str) -> float | None:
        """The paper's statistic of ``method``'s runs (its mean, or trimmed mean)."""
        runs = self.runs_of(method)
        if self.protocol == "trimmed":
            return runs.trimmed
        return runs.interval.value if runs.times else None

    @property
    def improvement(self) -> Improvement | None:
        """``focus`` over the second best, by the paper's statistic, with our interval
        (None if ``focus`` did not run, is alone, or has too few complete runs)."""
        names = [m.method for m in self.methods]
        if self.focus not in names or len(names) < 2:
            return None
        times = {m.method: m.times for m in self.methods}
        need = 3 if self.protocol == "trimmed" else 2
        if any(len(t) < need for t in times.values()):
            return None
        paired = len({len(t) for t in times.values()}) == 1
        statistic = trimmed_mean if self.protocol == "trimmed" else _plain_mean
        return improvement_over_second_best(times, self.focus, statistic=statistic, paired=paired)


def _plain_mean(values: Sequence[float]) -> float:
    return sum(values) / len(values)
