"""Time calibration (eq. 11, 12) and group calibration (eq. 13), as pure functions.

Each function accepts floats or numpy arrays (broadcast together) and returns the
same kind.  Every result is clamped to [0, 1] (every update clamps).
A negative elapsed time Δ is read as 0: the state knows nothing before its last
collaboration.

The sign of eq. 11
------------------
The paper writes the penalty as ``− k2·e^{−kΔ}·(Δ/T)·r⁻·(S − 1)``; with S = 0 on a
failure that is ``+ k2·…``, i.e. a failure *adds* reputation.  That contradicts the
stated intent (k2 "the reputation penalty coefficient"), so (``docs/reputation.md``)
the failure term here is subtracted: ``− k2·e^{−kΔ}·(Δ/T)·r⁻·(1 − S)``.

k0 and continuity
-----------------
The ``paper`` dynamics uses eq. 11 as written both between collaborations (pure
decay) and at an outcome; the ``calibrated`` one uses only :func:`decay_factor`, the
freshness of a pair's information, and moves the DRM instead of γ. At Δ = 0 eq. 11
gives ``k0·γ(t_ab)``, so it is continuous only for k0 = 1 (the paper's "generally,
k0 is 1" and the default): with k0 < 1 each evaluation weighs the history by k0
once, and γ just after a collaboration is k0 times the value stored at it. This is
kept as the paper's formula; the properties "a success never lowers γ" etc. compare
evaluations from the same reference time.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reputation.params import ReputationParams

__all__ = [
    "decay_factor",
    "correction",
    "time_calibration",
    "group_calibration",
    "attenuation_curve",
    "unit_interval",
]

_EXP_LIMIT = 700.0  # e^{-u} underflows to 0 beyond this: the term is 0


def unit_interval(x: ArrayLike) -> NDArray[np.float64]:
    """``x`` clamped to [0, 1] elementwise, NaN kept: the S of eqs. 8 and 11.

    The same values as ``np.clip(x, 0.0, 1.0)`` at under half its cost on the tiny
    blocks that one outcome reads."""
    return np.minimum(np.maximum(x, 0.0), 1.0)


def _result(x: NDArray[np.float64]) -> NDArray[np.float64] | float:
    return float(x) if x.ndim == 0 else x


def _elapsed(delta: ArrayLike) -> NDArray[np.float64]:
    return np.maximum(np.asarray(delta, dtype=float), 0.0)


def decay_factor(delta: ArrayLike, params: ReputationParams) -> NDArray[np.float64] | float:
    """Eq. 11 without an outcome, divided by γ(t_ab): ``k0 − k3·(1 − e^{−kΔ})``, clamped.

    This is also the factor γ(t − t_ab) by which group reputation decays (eq. 9).
    With k3 > 0 it strictly decreases in Δ while positive (Characteristic 1, eq. 12).
    """
    d = _elapsed(delta)
    raw = params.k0 - params.k3 * -np.expm1(-params.k * d)
    return _result(unit_interval(raw))


def correction(delta: ArrayLike, params: ReputationParams) -> NDArray[np.float64] | float:
    """The correction operator of eq. 11 times the time ratio: ``e^{−kΔ}·Δ/T`` (≥ 0)."""
    d = _elapsed(delta)
    u = params.k * d
    with np.errstate(over="ignore", invalid="ignore"):
        value = np.where(u < _EXP_LIMIT, np.exp(-np.minimum(u, _EXP_LIMIT)) * (d / params.T), 0.0)
    return _result(np.asarray(value, dtype=float))


def time_calibration(
    gamma_last: ArrayLike,
    delta: ArrayLike,
    params: ReputationParams,
    success: ArrayLike | None = None,
) -> NDArray[np.float64] | float:
    """γ(t) of eq. 11 from γ(t_ab) = ``gamma_last`` after Δ = t − t_ab.

    ``success=None``: no outcome, pure decay ``k0·γ − k3·(1 − e^{−kΔ})·γ`` (eq. 12).
    ``success`` true (S = 1): plus the reward ``k1·e^{−kΔ}·(Δ/T)·r⁺``.
    ``success`` false (S = 0): minus the penalty ``k2·e^{−kΔ}·(Δ/T)·r⁻`` — the paper's
    ``(S − 1)`` would add it; see the module docstring (sign fix).
    """
    g = np.asarray(gamma_last, dtype=float)
    d = _elapsed(delta)
    value = g * (params.k0 - params.k3 * -np.expm1(-params.k * d))
    if success is not None:
        s = np.asarray(success, dtype=float)
        c = np.asarray(correction(d, params))
        value = value + params.k1 * c * params.r_plus * s - params.k2 * c * params.r_minus * (1 - s)
    return _result(unit_interval(value))


def group_calibration(
    same_group: ArrayLike,
    omega_a: ArrayLike,
    omega_b: ArrayLike,
    params: ReputationParams,
    known: ArrayLike = True,
) -> NDArray[np.float64] | float:
    """τ(l_a, l_b) of eq. 13.

    1 within a group; across groups ``m0 / (1 + m1·sqrt((Ω_Da + Ω_Db)/2))`` with Ω_D
    a group's reputation (the mean individual reputation of its members);
    where a group reputation is NULL (``known`` false) the newcomer value
    ``params.newcomer_tau`` ∈ [0.5, 0.8] (Characteristic 4).  τ falls as the group
    reputations rise: that is the paper's formula, kept as written.
    """
    same = np.asarray(same_group, dtype=bool)
    mean = (np.asarray(omega_a, dtype=float) + np.asarray(omega_b, dtype=float)) / 2
    across = params.m0 / (1 + params.m1 * np.sqrt(unit_interval(mean)))
    value = np.where(
        same, 1.0, np.where(np.asarray(known, dtype=bool), across, params.newcomer_tau)
    )
    return _result(unit_interval(np.asarray(value, dtype=float)))


def attenuation_curve(
    times: ArrayLike, k: float, k3: float = 0.5, k0: float = 1.0, gamma0: float = 1.0
) -> NDArray[np.float64]:
    """Characteristic 2: γ(t) = k0·γ0 − k3·(1 − e^{−kt})·γ0, no outcome, from t0 = 0.

    The paper draws it for k = 0.1, 0.2, 0.3, 0.4 with k3 = 0.5 and k0·γ0 = 1; the
    curve with k = 0.2, k3 = 0.5 is the "natural attenuation curve".  A larger k
    falls faster; every curve starts at k0·γ0 and tends to (k0 − k3)·γ0.
    """
    params = ReputationParams(k=k, k3=k3, k0=k0)
    return np.asarray(time_calibration(np.full(np.shape(times), gamma0), times, params))
