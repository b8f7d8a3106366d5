"""What the mechanism has learnt: rankings of the robots and their rank correlation.

The learning measure of ``docs/reputation.md``: a robot's *standing* is its mean Γ
over every other robot as rater (eq. 6), at a time t; the ranking by standing is
compared with the ranking by hidden reliability by Spearman's ρ (Pearson's
correlation of the ranks, ties given their mean rank).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reputation.queries import overall_matrix
from reputation.state import ReputationState

__all__ = ["standing", "beta_expectation", "ranks", "spearman", "Ranking", "learned_ranking"]

FloatArray = NDArray[np.float64]


def standing(state: ReputationState, t: float) -> FloatArray:
    """Mean Γ(i, j, t) over the raters i ≠ j, per robot j (a fleet of one: Ω)."""
    g = overall_matrix(state, t)
    n = len(state.robots)
    if n == 1:
        return np.array(state.omega, dtype=float)
    return np.asarray((g.sum(axis=0) - np.diag(g)) / (n - 1), dtype=float)


def beta_expectation(state: ReputationState, t: float) -> FloatArray:
    """The beta baseline's E = (r + 1)/(r + s + 2), evidence forgotten to time t."""
    ev = state.evidence * state.params.forgetting ** max(0.0, t - state.clock)
    return np.asarray((ev[:, 0] + 1.0) / (ev.sum(axis=1) + 2.0), dtype=float)


def ranks(values: ArrayLike) -> FloatArray:
    """1-based ranks, ascending; tied values share their mean rank."""
    x = np.asarray(values, dtype=float)
    order = np.argsort(x, kind="stable")
    out = np.empty(len(x))
    out[order] = np.arange(1, len(x) + 1)
    for v in np.unique(x):
        tied = x == v
        out[tied] = out[tied].mean()
    return out


def spearman(x: ArrayLike, y: ArrayLike) -> float:
    """Spearman's rank correlation; NaN when either side is constant."""
    rx, ry = ranks(x), ranks(y)
    if np.ptp(rx) == 0 or np.ptp(ry) == 0:
        return float("nan")
    return float(np.corrcoef(rx, ry)[0, 1])


@dataclass(frozen=True)
class Ranking:
    """The robots from the best standing down, with Ω, the beta E and, if known, the
    hidden reliabilities and Spearman's ρ between standing and reliability."""

    robots: tuple[str, ...]
    standing: tuple[float, ...]
    omega: tuple[float, ...]
    beta: tuple[float, ...]
    reliability: tuple[float, ...] | None
    rho: float | None


def learned_ranking(
    state: ReputationState, t: float | None = None, reliability: Sequence[float] | None = None
) -> Ranking:
    """The ranking at ``t`` (default the clock); ``reliability`` in state order."""
    when = state.clock if t is None else t
    s = standing(state, when)
    order = np.argsort(-s, kind="stable")
    beta = beta_expectation(state, when)
    rel = None if reliability is None else np.asarray(reliability, dtype=float)
    return Ranking(
        robots=tuple(state.robots[k] for k in order),
        standing=tuple(float(s[k]) for k in order),
        omega=tuple(float(state.omega[k]) for k in order),
        beta=tuple(float(beta[k]) for k in order),
        reliability=None if rel is None else tuple(float(rel[k]) for k in order),
        rho=None if rel is None else spearman(s, rel),
    )
