"""Queries of a :class:`ReputationState` at any time t: γ, τ, Θ, Ω, Ψ, Γ.

Scalar functions take robot (or group) names; the ``*_block`` functions take index
arrays ``rows`` × ``cols`` (raters × ratees) and return a matrix, which is how the
allocators and :mod:`reputation.update` use them.  All values lie in [0, 1].

- γ_ij(t), eq. 11 without an outcome, from the pair's reference time (its last
  collaboration, or ``t0`` if none).  The diagonal: ``paper`` 1; ``calibrated`` γ_ii,
  the freshness since i's own latest outcome (``last[i, i]``, or ``t0`` if none).
  ``calibrated`` dynamics: the freshness k0 − k3·(1 − e^{−kΔ}), reset to 1 at each
  collaboration; ``paper``: the stored γ_ij times that factor (it compounds).
  See ``docs/reputation.md``.
- τ(l_i, l_j), eq. 13: 1 within a group; NULL group reputation → newcomer value.
  ``docs/reputation.md`` reads Characteristic 4 ("a robot [that] does not belong to a group or has
  no collaboration with any robot in the group"): the group reputation is NULL for
  the pair (i, j) when the ratee j has no recorded collaboration, in either
  direction, with any member of the rater's unit (a groupless rater is its own unit).
- Θ(i, j, t) = DRM[i][j] · γ_ij(t) · τ(l_i, l_j), eq. 7.  For i = j the calibrated
  dynamics scores i as an equal peer (same Ω, DRM entry Ω_i, same freshness):
  Θ(i, i) = Ω_i · γ_ii(t) · τ_ii, τ_ii = 1 in a group with other members, else the τ
  of eq. 13 between two units of reputation Ω_i (the newcomer value until i has an
  outcome); so no robot prefers itself.  The paper's is DRM[i][i] = 1.
- Ω_j, eq. 8: state, constant between rounds; see :mod:`reputation.update`.
- Ψ(D_a, D_b, t) = Ψ(D_a, D_b, t_ab) · γ(t − t_ab), eq. 9, with γ(·) the decay factor
  of eq. 11 (γ(t_ab) = 1).  For a unit of one robot i with itself the calibrated
  dynamics uses Ω_i reset at i's latest outcome, Ω_i · γ_ii(t) (its own DRM entry
  replaced as in Θ(i, i), decayed as any Ψ): no self-preference.
- Γ(i, j, t) = α·Θ(i, j, t) + β·Ω_j + θ·Ψ(D_i, D_j, t), eq. 6.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reputation.calibration import (
    decay_factor,
    group_calibration,
    time_calibration,
    unit_interval,
)
from reputation.state import ReputationState

__all__ = [
    "gamma",
    "tau",
    "direct",
    "individual",
    "group",
    "overall",
    "gamma_block",
    "tau_block",
    "direct_block",
    "group_block",
    "overall_block",
    "overall_row",
    "overall_matrix",
    "direct_matrix",
    "group_matrix",
    "self_tau",
]

FloatArray = NDArray[np.float64]


def _grid(state: ReputationState, rows: ArrayLike | None, cols: ArrayLike | None):
    n = len(state.robots)
    r = np.arange(n) if rows is None else np.atleast_1d(np.asarray(rows, dtype=np.intp))
    c = np.arange(n) if cols is None else np.atleast_1d(np.asarray(cols, dtype=np.intp))
    return r[:, None], c[None, :]


def gamma_block(
    state: ReputationState, t: float, rows: ArrayLike | None = None, cols: ArrayLike | None = None
) -> FloatArray:
    """γ_ij(t) (eq. 11, no outcome) for raters ``rows`` × ratees ``cols``."""
    r, c = _grid(state, rows, cols)
    last = state.last[r, c]
    ref = np.where(np.isnan(last), state.t0, last)
    if state.params.calibrated:  # freshness, reset at each collaboration (no compounding)
        value = np.asarray(decay_factor(t - ref, state.params), dtype=float)
    else:  # eq. 11 as written: γ(t_ab) carried over
        value = np.asarray(time_calibration(state.gamma[r, c], t - ref, state.params))
        return np.where(r == c, 1.0, value)
    return value  # γ_ii: the freshness since i's own latest outcome (last[i, i])


def tau_block(
    state: ReputationState, rows: ArrayLike | None = None, cols: ArrayLike | None = None
) -> FloatArray:
    """τ(l_i, l_j) (eq. 13) for raters ``rows`` × ratees ``cols``."""
    r, c = _grid(state, rows, cols)
    ur, uc = state.unit_of[r], state.unit_of[c]
    rater_units = np.unique(ur)
    # history[k, j]: ratee j has collaborated with some member of rater unit k
    if rater_units.size == 1:  # one rater unit (a row): look at its members only
        members = state.collaborated[state.unit_of == rater_units[0]]
        counts = (members if cols is None else members[:, c[0]]).any(axis=0)[None, :]
    else:
        history = state.collaborated_counts if cols is None else state.collaborated_counts[:, c[0]]
        counts = state.membership[rater_units] @ history
    known = counts[np.searchsorted(rater_units, ur[:, 0])] > 0
    same = ur == uc  # one group, or one robot without a group (its own unit)
    om = state.unit_omega
    return np.asarray(
        group_calibration(same, om[ur], om[uc], state.params, known=known), dtype=float
    )


def direct_block(
    state: ReputationState, t: float, rows: ArrayLike | None = None, cols: ArrayLike | None = None
) -> FloatArray:
    """Θ(i, j, t) = DRM[i][j] · γ_ij(t) · τ(l_i, l_j) (eq. 7); calibrated: Θ(i, i) = Ω_i."""
    r, c = _grid(state, rows, cols)
    g = gamma_block(state, t, rows, cols)
    value = state.drm[r, c] * g * tau_block(state, rows, cols)
    if state.params.calibrated:  # departs from eq. 10's DRM[i][i] = 1: no self-preference
        value = np.where(r == c, state.omega[c] * g * self_tau(state)[c], value)
    return np.asarray(value, dtype=float)


def self_tau(state: ReputationState) -> FloatArray:
    """τ_ii of the calibrated Θ(i, i), per robot: the τ (eq. 13) i gives an equal peer.

    1 when i's group has other members (a peer of the same group); for a robot alone
    in its unit, the τ between two units of reputation Ω_i, the newcomer value while
    i has no outcome (a peer that never collaborated with i)."""
    sizes = state.membership.sum(axis=1)[state.unit_of]
    known = ~np.isnan(np.diag(state.last))
    across = group_calibration(False, state.omega, state.omega, state.params, known=known)
    return np.where(sizes > 1, 1.0, np.asarray(across, dtype=float))


def group_block(
    state: ReputationState, t: float, rows: ArrayLike | None = None, cols: ArrayLike | None = None
) -> FloatArray:
    """Ψ(D_i, D_j, t) (eq. 9) for the units of raters ``rows`` × ratees ``cols``;
    calibrated: Ψ(D_i, D_i) = Ω_i for a unit of one robot (:func:`_psi_at`)."""
    r, c = _grid(state, rows, cols)
    a, b = state.unit_of[r], state.unit_of[c]
    return _psi_at(state, t, a, b)


def _psi_at(
    state: ReputationState, t: float, a: NDArray[np.intp], b: NDArray[np.intp]
) -> FloatArray:
    """Ψ(D_a, D_b, t) = Ψ(D_a, D_b, t_ab) · γ(t − t_ab) (eq. 9) for unit indices a, b.

    Ψ is reset to the mean DRM over the member pairs of the two units.  A unit of one
    robot i (no group, or alone in its group) has, with itself, only the pair (i, i),
    whose DRM entry is 1 by eq. 10: the paper's Ψ(D_i, D_i) = 1, a term in which i
    scores itself as perfect.  The calibrated dynamics scores i as an equal peer in
    another unit (``docs/reputation.md``): the reset value is Ω_i (its own DRM entry
    replaced as in Θ(i, i)), reset at i's latest outcome, so Ψ(D_i, D_i) = Ω_i · γ_ii(t).
    """
    value = np.asarray(state.psi[a, b] * decay_factor(t - state.psi_time[a, b], state.params))
    if state.params.calibrated:
        own, fresh = _singleton_self(state, t)  # per unit; NaN unless a unit of one
        self_unit = (a == b) & ~np.isnan(own[a])
        value = np.where(self_unit, own[a] * fresh[a], value)
    return np.asarray(value, dtype=float)


def _singleton_self(state: ReputationState, t: float) -> tuple[FloatArray, FloatArray]:
    """Per unit: Ω of its only member and γ_ii(t) of it if it has one member, else NaN."""
    sizes = state.membership.sum(axis=1)
    member = np.argmax(state.membership, axis=1)
    own = np.diag(state.last)[member]
    ref = np.where(np.isnan(own), state.t0, own)
    fresh = np.asarray(decay_factor(t - ref, state.params), dtype=float)
    return np.where(sizes == 1, state.omega[member], np.nan), fresh


def overall_block(
    state: ReputationState, t: float, rows: ArrayLike | None = None, cols: ArrayLike | None = None
) -> FloatArray:
    """Γ(i, j, t) = α·Θ + β·Ω_j + θ·Ψ (eq. 6) for raters ``rows`` × ratees ``cols``."""
    p = state.params
    _, c = _grid(state, rows, cols)
    value = (
        p.alpha * direct_block(state, t, rows, cols)
        + p.beta * state.omega[c]
        + p.theta * group_block(state, t, rows, cols)
    )
    return unit_interval(value)


def overall_row(state: ReputationState, rater: str | int, t: float) -> FloatArray:
    """Γ(rater, j, t) for every robot j, in state order (eq. 6)."""
    i = rater if isinstance(rater, int) else state.index(rater)
    return overall_block(state, t, [i])[0]


def overall_matrix(state: ReputationState, t: float) -> FloatArray:
    """Γ(i, j, t) for every ordered pair (eq. 6)."""
    return overall_block(state, t)


def direct_matrix(state: ReputationState, t: float) -> FloatArray:
    """Θ(i, j, t) for every ordered pair (eq. 7)."""
    return direct_block(state, t)


def group_matrix(state: ReputationState, t: float) -> FloatArray:
    """Ψ(D_a, D_b, t) for every ordered pair of units, in ``state.units`` order (eq. 9)."""
    u = np.arange(len(state.units))
    return _psi_at(state, t, u[:, None], u[None, :])


def _pair(state: ReputationState, rater: str, ratee: str) -> tuple[int, int]:
    return state.index(rater), state.index(ratee)


def gamma(state: ReputationState, rater: str, ratee: str, t: float) -> float:
    """γ(t − t_ab) of the pair (eq. 11 without an outcome)."""
    i, j = _pair(state, rater, ratee)
    return float(gamma_block(state, t, [i], [j])[0, 0])


def tau(state: ReputationState, rater: str, ratee: str) -> float:
    """τ(l_rater, l_ratee) (eq. 13); it depends on t only through the state."""
    i, j = _pair(state, rater, ratee)
    return float(tau_block(state, [i], [j])[0, 0])


def direct(state: ReputationState, rater: str, ratee: str, t: float) -> float:
    """Θ(rater, ratee, t) (eq. 7)."""
    i, j = _pair(state, rater, ratee)
    return float(direct_block(state, t, [i], [j])[0, 0])


def individual(state: ReputationState, robot: str) -> float:
    """Ω_robot (eq. 8): state, recomputed after each round the robot is rated in."""
    return float(state.omega[state.index(robot)])


def group(state: ReputationState, group_a: str, group_b: str, t: float) -> float:
    """Ψ(D_a, D_b, t) (eq. 9) between two units (group names, or the name of a
    robot without a group)."""
    a, b = state.unit_index(group_a), state.unit_index(group_b)
    return float(_psi_at(state, t, np.array([a]), np.array([b]))[0])


def overall(state: ReputationState, rater: str, ratee: str, t: float) -> float:
    """Γ(rater, ratee, t) (eq. 6)."""
    i, j = _pair(state, rater, ratee)
    return float(overall_block(state, t, [i], [j])[0, 0])
