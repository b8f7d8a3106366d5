"""Observing collaboration outcomes: ``observe(state, outcome, t) -> new state``.

One call of :func:`observe_round` is one collaboration round at time t (a single
:func:`observe` is a round of one outcome).  Who rates whom after a task is
:func:`collaboration_outcomes` (:mod:`reputation.observers`).  The two dynamics of
``params.dynamics`` (``docs/reputation.md``) share steps 2 and 3.

For each outcome (rater i, ratee j, S):

1. ``paper``: γ_ij by eq. 11 from its reference time to t, with the reward on
   success and the penalty on failure (sign fixed, see :mod:`reputation.calibration`);
   ``calibrated``: γ_ij is the freshness of the pair's information and only its
   reference time moves (t_ij = t, so γ_ij(t) = 1; Characteristics 1-2, no compounding).
2. DRM[i][j] moves (§4.1: +0.01 / −0.05, clamped to [0, 1]).  ``paper``: by
   ``drm_success`` / ``drm_failure``; ``calibrated``: by r⁺·k1·``drm_success`` /
   r⁻·k2·``drm_failure``, where eq. 11's reward and penalty act on the history
   (Characteristic 3; the same steps with the default k1 = k2 = r⁺ = r⁻ = 1).
   ``calibrated`` also records t as the ratee's own latest outcome (``last[j, j]``),
   from which its self term Θ(j, j) = Ω_j·γ_jj(t) is as fresh as a peer's.
3. Ψ(D_i, D_j) is reset to the mean DRM over the member pairs of the two units and
   its time set to t (eq. 9).

Then Ω (eq. 8) is recomputed for every robot j rated in this round, over the robots
i ≠ j that have rated j:

- ``paper``: Ω_j = (1/n) Σ_i S(ρ + Γ_prev(i, j, t)) · γ_ij(t) · τ_prev(l_i, l_j), with
  Γ_prev, τ_prev those of the state before the round (the recursion of eq. 8 broken
  by one round).  A product of factors ≤ 1: it shrinks at every round.
- ``calibrated``: Ω_j = (w0·Ω_j⁰ + Σ_i w_ij·S(ρ + Γ'(i, j))) / (w0 + Σ_i w_ij),
  w_ij = γ_ij(t)·τ(l_i, l_j), with Γ'(i, j) i's opinion: Γ just after i's latest
  outcome with j (DRM updated, γ_ij = 1, the previous Ω_j); a confidence-weighted mean
  in which freshness weighs an opinion and does not lower it.

Both dynamics also keep the beta baseline's evidence (Jøsang & Ismail 2002): the
counts r_j, s_j are forgotten by λ^Δt (``params.forgetting``), then each robot rated
in the round adds one observation, its mean S over the round's ratings (a task seen by
several raters is one piece of evidence, not several).

S clamps to [0, 1] and ρ is one offset (``params.rho``, default 0).  Robots not rated
keep their Ω; one never rated keeps its initial value (eq. 17).  Times must not go
backwards: ``t`` must be at least ``state.clock``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from ltlkit.errors import LtlkitError
from reputation.calibration import time_calibration, unit_interval
from reputation.queries import gamma_block, overall_block, tau_block
from reputation.state import ReputationState

__all__ = ["Outcome", "observe", "observe_round"]


@dataclass(frozen=True)
class Outcome:
    """``rater`` collaborated with ``ratee`` (allocated it a task, or pushed a box
    beside it) and the collaboration succeeded (S = 1) or failed (S = 0)."""

    rater: str
    ratee: str
    success: bool
    task: str | None = None


def observe(state: ReputationState, outcome: Outcome, t: float) -> ReputationState:
    """The state after one outcome at time t: a round of one (see the module docs)."""
    return observe_round(state, (outcome,), t)


def observe_round(state: ReputationState, outcomes: Iterable[Outcome], t: float) -> ReputationState:
    """The state after a collaboration round at time ``t`` (see the module docs).

    Raises :class:`LtlkitError` for an unknown robot, a robot rating itself, or a
    time before ``state.clock``.  An empty round returns ``state`` unchanged.
    """
    items = tuple(outcomes)
    if not items:
        return state
    t = float(t)
    if not math.isfinite(t) or t < state.clock:
        raise LtlkitError(
            f"an outcome at t = {t} is before the reputation state's clock {state.clock}: "
            "times must not go backwards"
        )
    pairs = []
    for o in items:
        i, j = state.index(o.rater), state.index(o.ratee)
        if i == j:
            raise LtlkitError(f"robot '{o.rater}' cannot rate itself: DRM[i][i] is fixed at 1")
        pairs.append((i, j, bool(o.success)))
    mid = _pairs_and_groups(state, pairs, t).evolved(evidence=_evidence(state, pairs, t))
    if state.params.calibrated:
        new = _calibrated_omega(state, mid, pairs, t)
    else:
        new = _paper_omega(state, mid, pairs, t)
    return new.evolved(rounds=state.rounds + 1)


def _pairs_and_groups(
    state: ReputationState, pairs: list[tuple[int, int, bool]], t: float
) -> ReputationState:
    """Steps 1-3 of the module docs: γ_ij, t_ij, DRM[i][j], then Ψ of the unit pairs."""
    p = state.params
    drm = state.drm.copy()
    gamma = state.gamma.copy()
    last = state.last.copy()
    if p.calibrated:
        up, down = p.r_plus * p.k1 * p.drm_success, p.r_minus * p.k2 * p.drm_failure
    else:
        up, down = p.drm_success, p.drm_failure
    for i, j, success in pairs:
        if p.calibrated:
            gamma[i, j] = 1.0  # freshness restarts (the reference time is t)
        else:
            ref = state.t0 if np.isnan(last[i, j]) else last[i, j]
            gamma[i, j] = time_calibration(gamma[i, j], t - ref, p, success)  # eq. 11
        drm[i, j] = min(1.0, max(0.0, drm[i, j] + (up if success else -down)))  # §4.1
        last[i, j] = t
        if p.calibrated:
            last[j, j] = t  # j's own latest outcome: the reference of γ_jj (queries)
    psi = state.psi.copy()
    psi_time = state.psi_time.copy()
    unit_of = state.unit_of
    members = [np.flatnonzero(unit_of == u) for u in range(len(state.units))]
    for a, b in {(unit_of[i], unit_of[j]) for i, j, _ in pairs}:
        psi[a, b] = _pair_mean(drm, members[a], members[b])  # eq. 9 reset
        psi_time[a, b] = t
    return state.evolved(drm=drm, gamma=gamma, last=last, psi=psi, psi_time=psi_time, clock=t)


def _evidence(state: ReputationState, pairs: list[tuple[int, int, bool]], t: float) -> np.ndarray:
    """The beta baseline's (r, s) per robot at t: forgotten, plus this round's."""
    out = state.evidence * state.params.forgetting ** (t - state.clock)
    n = len(state.robots)
    hits = np.bincount([j for _, j, _ in pairs], minlength=n).astype(float)
    wins = np.bincount([j for _, j, _ in pairs], [float(s) for *_, s in pairs], minlength=n)
    rated = hits > 0
    share = np.divide(wins, hits, out=np.zeros(n), where=rated)
    out[rated, 0] += share[rated]
    out[rated, 1] += 1.0 - share[rated]
    return out


def _paper_omega(
    state: ReputationState, mid: ReputationState, pairs: list[tuple[int, int, bool]], t: float
) -> ReputationState:
    p = state.params
    omega = state.omega.copy()
    for j in sorted({j for _, j, _ in pairs}):
        raters = np.flatnonzero(~np.isnan(mid.last[:, j]))
        raters = raters[raters != j]
        g_prev = overall_block(state, t, raters, [j])[:, 0]
        support = unit_interval(p.rho + g_prev)  # S(ρ + Γ)
        g_now = gamma_block(mid, t, raters, [j])[:, 0]
        tau_prev = tau_block(state, raters, [j])[:, 0]
        omega[j] = float(unit_interval(np.mean(support * g_now * tau_prev)))  # eq. 8
    return mid.evolved(omega=omega)


def _calibrated_omega(
    state: ReputationState, mid: ReputationState, pairs: list[tuple[int, int, bool]], t: float
) -> ReputationState:
    p = state.params
    opinion = state.opinion.copy()
    for i, j in {(i, j) for i, j, _ in pairs}:
        opinion[i, j] = overall_block(mid, t, [i], [j])[0, 0]  # Γ'(i, j), eq. 6 just after
    omega = state.omega.copy()
    for j in sorted({j for _, j, _ in pairs}):
        raters = np.flatnonzero(~np.isnan(opinion[:, j]))
        raters = raters[raters != j]
        weight = gamma_block(mid, t, raters, [j])[:, 0] * tau_block(mid, raters, [j])[:, 0]
        support = unit_interval(p.rho + opinion[raters, j])  # S(ρ + Γ')
        total = p.w0 * state.prior[j] + float(np.sum(weight * support))
        omega[j] = float(unit_interval(total / (p.w0 + float(np.sum(weight)))))  # eq. 8
    return mid.evolved(omega=omega, opinion=opinion)


def _pair_mean(drm: np.ndarray, rows: np.ndarray, cols: np.ndarray) -> float:
    block = drm[np.ix_(rows, cols)]
    mask = rows[:, None] != cols[None, :]
    return float(unit_interval(block[mask].mean())) if mask.any() else 1.0
