"""Statistics of repeated seeded runs: our interval and the seed paper's protocol.

- :func:`mean_ci`: the sample mean with a two-sided Student-t confidence interval
  (95 % by default), ``mean ± t_{(1+c)/2, n-1} · s / sqrt(n)``, ``s`` the sample
  standard deviation (ddof 1).  This is what we report beside the paper's figures.
- :func:`trimmed_mean`: the paper's protocol of §4.2, "the arithmetic mean value of
  the maximum time and minimum time are removed": drop one largest and one smallest
  run, average the rest.
- :func:`relative_improvement`: how much more *efficient* a method is than another,
  efficiency being the reciprocal of the completion time (tasks per second):
  ``t_other / t − 1``.  The paper says "the efficiency of task allocation by
  reputation is 4.35 % higher than the second high method" without a formula; this
  is our reading, fixed once.
- :func:`improvement_over_second_best`: that improvement of one method over the best
  of the others (the second best when the method is the best; negative otherwise),
  by the paper's protocol, with our interval from :func:`improvement_ci`.

All functions are pure; none draws random numbers.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import stats as _scipy_stats

from ltlkit.errors import LtlkitError

__all__ = [
    "Interval",
    "Improvement",
    "mean_ci",
    "trimmed_mean",
    "relative_improvement",
    "improvement_ci",
    "second_best",
    "improvement_over_second_best",
]


@dataclass(frozen=True, kw_only=True)
class Interval:
    """An estimate ``value`` with a confidence interval [``low``, ``high``] at level
    ``confidence`` from ``n`` observations (infinite bounds when it cannot be estimated)."""

    value: float
    low: float
    high: float
    n: int
    confidence: float = 0.95

    @property
    def half_width(self) -> float:
        """The larger distance from the estimate to a bound."""
        return max(self.value - self.low, self.high - self.value)

    def __contains__(self, x: object) -> bool:
        return isinstance(x, int | float) and self.low <= x <= self.high

    def format(self, digits: int = 2, scale: float = 1.0, unit: str = "") -> str:
        """``value ± half`` (symmetric) or ``value [low, high]``, each times ``scale``."""
        v, lo, hi = (scale * x for x in (self.value, self.low, self.high))
        if math.isclose(v - lo, hi - v, rel_tol=1e-9, abs_tol=1e-12):
            return f"{v:.{digits}f} ± {hi - v:.{digits}f}{unit}"
        return f"{v:.{digits}f}{unit} [{lo:.{digits}f}, {hi:.{digits}f}]"


def _array(values: Sequence[float], minimum: int, what: str) -> np.ndarray:
    data = np.asarray(values, dtype=float)
    if data.ndim != 1 or data.size < minimum:
        raise LtlkitError(f"{what} needs at least {minimum} value(s), got {data.size}")
    if not np.all(np.isfinite(data)):
        raise LtlkitError(f"{what} needs finite values")
    return data


def _check_confidence(confidence: float) -> None:
    if not 0.0 < confidence < 1.0:
        raise LtlkitError(f"the confidence level must lie in (0, 1), not {confidence}")


def _t(confidence: float, df: float) -> float:
    return float(_scipy_stats.t.ppf(0.5 + confidence / 2.0, df))


def mean_ci(values: Sequence[float], confidence: float = 0.95) -> Interval:
    """The mean of ``values`` with its Student-t confidence interval.

    One value gives infinite bounds (no spread can be estimated); identical values
    give a zero-width interval.

    >>> mean_ci([1.0, 2.0, 3.0, 4.0, 5.0]).format(3)
    '3.000 ± 1.963'
    """
    _check_confidence(confidence)
    data = _array(values, 1, "a mean")
    mean = float(data.mean())
    n = int(data.size)
    if n == 1:
        return Interval(value=mean, low=-math.inf, high=math.inf, n=1, confidence=confidence)
    half = _t(confidence, n - 1) * float(data.std(ddof=1)) / math.sqrt(n)
    return Interval(value=mean, low=mean - half, high=mean + half, n=n, confidence=confidence)


def trimmed_mean(values: Sequence[float]) -> float:
    """The paper's protocol (§4.2): drop one maximum and one minimum, average the rest.

    >>> trimmed_mean([10.0, 1.0, 4.0, 7.0, 100.0])
    7.0
    """
    data = np.sort(_array(values, 3, "the paper's protocol (drop the max and the min)"))
    return float(data[1:-1].mean())


def relative_improvement(time: float, other_time: float) -> float:
    """How much more efficient (1 / completion time) a method taking ``time`` is than
    one taking ``other_time``: ``other_time / time − 1`` (0.05 = 5 % more efficient).

    >>> round(relative_improvement(100.0, 104.35), 4)
    0.0435
    """
    if not (time > 0 and other_time > 0):
        raise LtlkitError("completion times must be positive to compare efficiencies")
    return other_time / time - 1.0


def improvement_ci(
    times: Sequence[float],
    other_times: Sequence[float],
    confidence: float = 0.95,
    *,
    paired: bool = True,
) -> Interval:
    """:func:`relative_improvement` of the mean of ``times`` over the mean of
    ``other_times``, with a confidence interval from the delta method on the log ratio.

    ``paired``: run i of both lists used the same seed (common random numbers), so
    they are correlated; the variance of ``log(mean_b / mean_a)`` is estimated from
    the linearised per-run terms ``b_i / mean_b − a_i / mean_a`` with n − 1 degrees of
    freedom.  Unpaired: the two variances add, Welch–Satterthwaite degrees of freedom.
    The interval is computed for the log ratio and mapped back, so it is asymmetric.
    """
    _check_confidence(confidence)
    a = _array(times, 2, "an improvement interval")
    b = _array(other_times, 2, "an improvement interval")
    ma, mb = float(a.mean()), float(b.mean())
    point = relative_improvement(ma, mb)
    if paired:
        if a.size != b.size:
            raise LtlkitError("paired runs need as many runs of each method")
        n = int(a.size)
        var = float((b / mb - a / ma).var(ddof=1)) / n
        df = float(n - 1)
    else:
        n = int(min(a.size, b.size))
        va = float(a.var(ddof=1)) / (a.size * ma * ma)
        vb = float(b.var(ddof=1)) / (b.size * mb * mb)
        var = va + vb
        denominator = va * va / (a.size - 1) + vb * vb / (b.size - 1)
        df = var * var / denominator if denominator > 0 else float(n - 1)
    half = _t(confidence, df) * math.sqrt(var)  # on the log ratio
    return Interval(
        value=point,
        low=(1.0 + point) * math.exp(-half) - 1.0,
        high=(1.0 + point) * math.exp(half) - 1.0,
        n=n,
        confidence=confidence,
    )


def second_best(scores: Mapping[str, float], method: str) -> str:
    """The method other than ``method`` with the lowest completion time (ties: the
    first in ``scores``' order)."""
    others = [m for m in scores if m != method]
    if method not in scores or not others:
        raise LtlkitError(f"need '{method}' and at least one other method to compare")
    return min(others, key=lambda m: scores[m])


@dataclass(frozen=True, kw_only=True)
class Improvement:
    """``method`` against ``versus`` (the best of the others): the paper's statistic
    (``protocol``, by :func:`trimmed_mean` unless told) and our interval."""

    method: str
    versus: str
    protocol: float
    interval: Interval


def improvement_over_second_best(
    times: Mapping[str, Sequence[float]],
    method: str,
    *,
    statistic: Callable[[Sequence[float]], float] = trimmed_mean,
    confidence: float = 0.95,
    paired: bool = True,
) -> Improvement:
    """The improvement of ``method`` over the best other method in ``times``.

    The other method is chosen, and the improvement computed, by ``statistic`` (the
    paper's protocol by default); the interval is :func:`improvement_ci` of the plain
    means over all runs.
    """
    scores = {m: statistic(v) for m, v in times.items()}
    versus = second_best(scores, method)
    return Improvement(
        method=method,
        versus=versus,
        protocol=relative_improvement(scores[method], scores[versus]),
        interval=improvement_ci(times[method], times[versus], confidence, paired=paired),
    )
