"""Eqs. 11-13 as properties: Characteristics 1, 2 and 4, the [0, 1] bounds, the sign
fix of eq. 11's penalty."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from reputation.calibration import (
    attenuation_curve,
    correction,
    decay_factor,
    group_calibration,
    time_calibration,
)
from reputation.params import ReputationParams

unit = st.floats(0.0, 1.0)
positive_unit = st.floats(0.01, 1.0)
times = st.floats(0.0, 1e4)


@st.composite
def params(draw, *, k3_at_most_k0: bool = False):
    k0 = draw(positive_unit)
    k3 = draw(st.floats(0.01, k0)) if k3_at_most_k0 else draw(positive_unit)
    return ReputationParams(
        k0=k0,
        k1=draw(positive_unit),
        k2=draw(positive_unit),
        k3=k3,
        k=draw(st.floats(0.01, 5.0)),
        T=draw(st.floats(0.1, 1e3)),
        r_plus=draw(unit),
        r_minus=draw(unit),
        m0=draw(positive_unit),
        m1=draw(positive_unit),
        newcomer_tau=draw(st.floats(0.5, 0.8)),
    )


@settings(max_examples=80)
@given(params(), unit, times, st.sampled_from([None, True, False]))
def test_time_calibration_stays_in_unit_interval(p, g, delta, success):
    assert 0.0 <= time_calibration(g, delta, p, success) <= 1.0
    assert 0.0 <= decay_factor(delta, p) <= 1.0
    assert correction(delta, p) >= 0.0


@settings(max_examples=80)
@given(params(k3_at_most_k0=True), st.floats(0.01, 1.0), st.data())
def test_characteristic_1_gamma_strictly_decreases_without_outcomes(p, g0, data):
    # eq. 12; stay where e^{-kt} is not yet 0 in floating point
    horizon = 20.0 / p.k
    t1 = data.draw(st.floats(0.0, horizon * 0.9))
    t2 = data.draw(st.floats(t1 + horizon * 0.01, horizon))
    g1, g2 = time_calibration(g0, t1, p), time_calibration(g0, t2, p)
    assert g1 > g2
    expected = p.k3 * g0 * (math.exp(-p.k * t1) - math.exp(-p.k * t2))  # eq. 12
    assert g1 - g2 == pytest.approx(expected, rel=1e-6, abs=1e-12)


@settings(max_examples=60)
@given(params(), unit, times, times)
def test_gamma_never_rises_without_outcomes(p, g0, a, b):
    t1, t2 = sorted((a, b))
    assert time_calibration(g0, t1, p) >= time_calibration(g0, t2, p)


@settings(max_examples=60)
@given(st.floats(1e-3, 60.0))
def test_characteristic_2_curves_are_ordered(t):
    curves = [attenuation_curve(np.array([t]), k)[0] for k in (0.1, 0.2, 0.3, 0.4)]
    assert curves[0] > curves[1] > curves[2] > curves[3]  # larger k attenuates faster
    assert all(0.5 < c < 1.0 for c in curves)


def test_characteristic_2_endpoints():
    for k in (0.1, 0.2, 0.3, 0.4):
        start, end = attenuation_curve(np.array([0.0, 1e4]), k)
        assert start == 1.0 and end == pytest.approx(0.5)  # k0·γ0 and (k0 − k3)·γ0


@settings(max_examples=80)
@given(params(), unit, times)
@example(ReputationParams(), 0.8, 5.0)
def test_sign_fix_success_rewards_failure_penalises(p, g, delta):
    decay = time_calibration(g, delta, p)
    win = time_calibration(g, delta, p, True)
    loss = time_calibration(g, delta, p, False)
    assert loss <= decay <= win
    c = correction(delta, p)
    raw_decay = g * (p.k0 - p.k3 * (1 - math.exp(-p.k * delta)))
    # the paper's (S − 1) would make a failure *add* k2·c·r⁻; the fix subtracts it
    if 0 < raw_decay - p.k2 * c * p.r_minus and p.k2 * c * p.r_minus > 1e-12:
        assert loss < decay
        assert loss == pytest.approx(raw_decay - p.k2 * c * p.r_minus)
    if 0 < raw_decay and raw_decay + p.k1 * c * p.r_plus < 1 and p.k1 * c * p.r_plus > 1e-12:
        assert win > decay


def test_reward_and_penalty_vanish_at_zero_elapsed_time():
    p = ReputationParams()
    assert time_calibration(0.7, 0.0, p, True) == time_calibration(0.7, 0.0, p, False) == 0.7


@settings(max_examples=80)
@given(params(), unit, unit, st.booleans(), st.booleans())
def test_group_calibration(p, oa, ob, same, known):
    t = group_calibration(same, oa, ob, p, known=known)
    assert 0.0 <= t <= 1.0
    if same:
        assert t == 1.0
    elif not known:  # Characteristic 4: newcomer reward
        assert 0.5 <= t <= 0.8 and t == p.newcomer_tau
    else:
        assert t == pytest.approx(p.m0 / (1 + p.m1 * math.sqrt((oa + ob) / 2)))


@settings(max_examples=50)
@given(params(), unit, unit, unit)
def test_group_calibration_falls_as_group_reputations_rise(p, oa, ob, more):
    # the paper's formula, kept (docs/reputation.md): τ is non-increasing in Ω_D
    low = group_calibration(False, oa, ob, p)
    high = group_calibration(False, max(oa, more), ob, p)
    assert high <= low + 1e-12


def test_functions_broadcast_over_arrays():
    p = ReputationParams()
    out = time_calibration(np.array([1.0, 0.5]), np.array([[0.0], [10.0]]), p, True)
    assert out.shape == (2, 2)
    assert out[0, 0] == 1.0 and out[0, 1] == 0.5
