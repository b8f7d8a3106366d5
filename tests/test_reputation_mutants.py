"""Tests aimed at the mutants that survived the reputation tests:
a robot's γ towards itself decaying, the S() clamp of eq. 8 removed, the reward of
eq. 11 cut off too early.  (The deferred-BEGIN mutant of the ledger is caught in
tests/test_ledger_concurrency.py.)"""

from __future__ import annotations

import math

import pytest

from reputation.calibration import correction, decay_factor, time_calibration
from reputation.params import ReputationParams
from reputation.queries import direct, gamma, overall, tau
from reputation.state import ReputationState
from reputation.update import Outcome, observe

DYNAMICS = ("calibrated", "paper")


@pytest.mark.parametrize("later", [0.0, 7.0, 60.0, 1e5])
def test_paper_a_robot_never_grows_stale_towards_itself(later):
    p = ReputationParams(dynamics="paper")
    s = ReputationState.initial(["R1", "R2"], omega=[0.8, 0.6], params=p)
    s = observe(s, Outcome("R1", "R2", True), 3.0)
    assert gamma(s, "R1", "R1", 3.0 + later) == 1.0
    assert direct(s, "R1", "R1", 3.0 + later) == 1.0  # DRM[i][i] = 1 (eq. 10)


@pytest.mark.parametrize("later", [0.0, 7.0, 60.0, 1e5])
def test_calibrated_self_freshness_runs_from_the_own_latest_outcome(later):
    """γ_ii is the freshness since i's own latest outcome, as a peer's since theirs."""
    p = ReputationParams()
    s = ReputationState.initial(["R1", "R2"], omega=[0.8, 0.6], groups=["G", "G"], params=p)
    s = observe(s, Outcome("R1", "R2", True), 3.0)
    fresh = decay_factor(later, p)
    assert gamma(s, "R2", "R2", 3.0 + later) == pytest.approx(fresh)
    assert gamma(s, "R1", "R1", 3.0 + later) == pytest.approx(decay_factor(3.0 + later, p))
    omega = s.omega[1]
    assert direct(s, "R2", "R2", 3.0 + later) == pytest.approx(omega * fresh)


def test_eq_8_clamps_rho_plus_gamma_calibrated():
    """ρ = 0.5 pushes ρ + Γ' above 1: S clamps it to 1, so Ω = (w0·Ω⁰ + w·1)/(w0 + w)."""
    p = ReputationParams(rho=0.5)
    s = ReputationState.initial(["R1", "R2"], omega=[0.8, 0.6], groups=["G", "G"], params=p)
    after = observe(s, Outcome("R1", "R2", True), 10.0)
    opinion = after.opinion[0, 1]
    assert p.rho + opinion > 1.0
    w = gamma(after, "R1", "R2", 10.0) * tau(after, "R1", "R2")  # = 1 just after
    assert after.omega[1] == pytest.approx((p.w0 * 0.6 + w * 1.0) / (p.w0 + w))
    assert after.omega[1] < 1.0


def test_eq_8_clamps_rho_plus_gamma_paper():
    p = ReputationParams(rho=0.5, dynamics="paper")
    s = ReputationState.initial(
        ["R1", "R2"], omega=[0.8, 0.9], groups=["G", "G"], drm=[[1, 0.9], [0.9, 1]], params=p
    )
    before = overall(s, "R1", "R2", 10.0)
    assert p.rho + before > 1.0
    after = observe(s, Outcome("R1", "R2", True), 10.0)
    # S(ρ + Γ) = 1, τ = 1 in one group: Ω is γ_12 alone (eq. 8 with n = 1)
    assert after.omega[1] == pytest.approx(gamma(after, "R1", "R2", 10.0))
    assert after.omega[1] < 1.0


@pytest.mark.parametrize("k_delta", [5.0, 10.0, 50.0, 300.0])
def test_the_reward_of_eq_11_lives_until_exp_underflows(k_delta):
    p = ReputationParams()
    delta = k_delta / p.k
    expected = math.exp(-k_delta) * delta / p.T  # e^{-kΔ}·Δ/T
    assert correction(delta, p) == pytest.approx(expected, rel=1e-12)
    assert correction(delta, p) > 0.0
    g = 0.2
    base = time_calibration(g, delta, p)
    assert time_calibration(g, delta, p, True) == pytest.approx(base + p.k1 * p.r_plus * expected)
