"""ReputationState, observe and the queries (eqs. 6-11, 13) as properties."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.errors import LtlkitError
from reputation.observers import collaboration_outcomes
from reputation.params import ReputationParams
from reputation.queries import (
    direct,
    direct_matrix,
    gamma,
    group,
    group_matrix,
    individual,
    overall,
    overall_matrix,
    overall_row,
    self_tau,
    tau,
)
from reputation.state import ReputationState
from reputation.update import Outcome, observe, observe_round

unit = st.floats(0.0, 1.0)


@st.composite
def params(draw, dynamics=None):
    a = draw(unit)
    b = draw(st.floats(0.0, 1.0 - a))
    k0 = draw(st.floats(0.05, 1.0))
    return ReputationParams(
        alpha=a,
        beta=b,
        theta=1.0 - a - b,
        k0=k0,
        k1=draw(st.floats(0.01, 1.0)),
        k2=draw(st.floats(0.01, 1.0)),
        k3=draw(st.floats(0.01, 1.0)),
        k=draw(st.floats(0.01, 2.0)),
        T=draw(st.floats(0.5, 100.0)),
        m0=draw(st.floats(0.01, 1.0)),
        m1=draw(st.floats(0.01, 1.0)),
        newcomer_tau=draw(st.floats(0.5, 0.8)),
        rho=draw(st.floats(-0.5, 0.5)),
        w0=draw(st.floats(0.01, 5.0)),
        dynamics=draw(st.sampled_from(["calibrated", "paper"]) if dynamics is None else dynamics),
    )


@st.composite
def states(draw, groups=None, p=None, dynamics=None):
    groups = st.sampled_from(["A", "B", None]) if groups is None else groups
    n = draw(st.integers(2, 5))
    names = [f"R{i + 1}" for i in range(n)]
    drm = np.array(draw(st.lists(unit, min_size=n * n, max_size=n * n))).reshape(n, n)
    np.fill_diagonal(drm, 1.0)
    return ReputationState.initial(
        names,
        groups=draw(st.lists(groups, min_size=n, max_size=n)),
        omega=draw(st.lists(unit, min_size=n, max_size=n)),
        drm=drm,
        params=(draw(params()) if dynamics is None else draw(params(st.just(dynamics))))
        if p is None
        else p,
    )


@st.composite
def history(draw, state, max_rounds=6):
    """A sequence of rounds applied to ``state``: times never go backwards."""
    n = len(state.robots)
    pair = st.tuples(st.integers(0, n - 1), st.integers(0, n - 2), st.booleans()).map(
        lambda x: Outcome(state.robots[x[0]], state.robots[(x[0] + 1 + x[1]) % n], x[2])
    )
    t = state.clock
    for _ in range(draw(st.integers(0, max_rounds))):
        t += draw(st.floats(0.0, 50.0))
        state = observe_round(state, draw(st.lists(pair, min_size=1, max_size=3)), t)
    return state


def _all_values(state, t):
    yield state.drm
    yield state.gamma
    yield state.omega
    yield state.psi
    yield direct_matrix(state, t)
    yield overall_matrix(state, t)
    yield group_matrix(state, t)


@settings(max_examples=60)
@given(states().flatmap(history), st.floats(0.0, 1e3))
def test_every_value_stays_in_the_unit_interval(state, later):
    for values in _all_values(state, state.clock + later):
        assert np.all((values >= 0.0) & (values <= 1.0))
    for i in state.robots:
        for j in state.robots:
            assert 0.0 <= tau(state, i, j) <= 1.0
            assert 0.0 <= gamma(state, i, j, state.clock + later) <= 1.0


@settings(max_examples=40)
@given(states().flatmap(history), st.data())
def test_overall_is_eq_6(state, data):
    i, j = data.draw(st.sampled_from(state.robots)), data.draw(st.sampled_from(state.robots))
    t = state.clock + data.draw(st.floats(0.0, 100.0))
    p = state.params
    gi, gj = state.units[state.unit_of[state.index(i)]], state.units[state.unit_of[state.index(j)]]
    expected = p.alpha * direct(state, i, j, t) + p.beta * individual(state, j)
    expected += p.theta * group(state, gi, gj, t)
    assert overall(state, i, j, t) == pytest.approx(min(1.0, expected), abs=1e-12)
    assert overall_row(state, i, t)[state.index(j)] == pytest.approx(overall(state, i, j, t))


@settings(max_examples=40)
@given(states().flatmap(history), st.data())
def test_direct_is_eq_7(state, data):
    i, j = data.draw(st.sampled_from(state.robots)), data.draw(st.sampled_from(state.robots))
    t = state.clock + data.draw(st.floats(0.0, 100.0))
    d = state.drm[state.index(i), state.index(j)]
    if i == j and state.params.calibrated:  # Θ(i, i): i as an equal peer (DRM entry Ω_i)
        own = individual(state, i) * gamma(state, i, i, t) * self_tau(state)[state.index(i)]
        assert direct(state, i, j, t) == pytest.approx(own)
    else:
        assert direct(state, i, j, t) == pytest.approx(d * gamma(state, i, j, t) * tau(state, i, j))


@settings(max_examples=40)
@given(states(), st.data())
def test_characteristic_1_pair_gamma_decays_in_time(state, data):
    p = state.params
    i, j = data.draw(st.permutations(state.robots))[:2]
    horizon = 20.0 / p.k
    t1 = data.draw(st.floats(0.0, horizon * 0.9))
    t2 = data.draw(st.floats(t1 + horizon * 0.01, horizon))
    g1, g2 = gamma(state, i, j, t1), gamma(state, i, j, t2)
    assert g1 >= g2
    if p.k3 <= p.k0:
        assert g1 > g2


@settings(max_examples=60)
@given(states().flatmap(history), st.data())
def test_characteristic_3_success_beats_failure_at_every_later_time(state, data):
    """History relatedness, for any groups (the argument is in reputation.update)."""
    i, j = data.draw(st.permutations(state.robots))[:2]
    t = state.clock + data.draw(st.floats(0.0, 50.0))
    win = observe(state, Outcome(i, j, True), t)
    loss = observe(state, Outcome(i, j, False), t)
    horizon = 20.0 / state.params.k
    for later in data.draw(st.lists(st.floats(0.0, horizon), min_size=1, max_size=5)):
        gw, gl = overall(win, i, j, t + later), overall(loss, i, j, t + later)
        assert gw >= gl
        if state.params.alpha >= 0.05 and gamma(loss, i, j, t + later) > 1e-6 and gw < 1.0:
            assert gw > gl


@settings(max_examples=60)
@given(states(dynamics="paper").flatmap(history), st.data())
def test_success_never_lowers_and_failure_never_raises_direct_reputation(state, data):
    """The sign fix of eq. 11.  At the outcome, the stored γ (eq. 11 with S) is at
    least / at most what eq. 11 gives without an outcome; DRM moves the same way; and
    at every later time the pair's γ and, within a group (τ = 1), Θ after a success
    are at least those after a failure."""
    i, j = data.draw(st.permutations(state.robots))[:2]
    t = state.clock + data.draw(st.floats(0.0, 50.0))
    a, b = state.index(i), state.index(j)
    no_outcome = gamma(state, i, j, t)
    win = observe(state, Outcome(i, j, True), t)
    loss = observe(state, Outcome(i, j, False), t)
    assert win.drm[a, b] >= state.drm[a, b] >= loss.drm[a, b]
    assert win.drm[a, b] > loss.drm[a, b]
    assert win.gamma[a, b] >= no_outcome >= loss.gamma[a, b]
    same_group = state.groups[a] is not None and state.groups[a] == state.groups[b]
    for later in data.draw(st.lists(st.floats(0.0, 100.0), min_size=1, max_size=4)):
        assert gamma(win, i, j, t + later) >= gamma(loss, i, j, t + later)
        if same_group:
            assert direct(win, i, j, t + later) >= direct(loss, i, j, t + later)


@settings(max_examples=40)
@given(
    states(p=ReputationParams(k1=0.7, k2=0.9, r_plus=0.8, r_minus=0.6, dynamics="paper")).flatmap(
        history
    ),
    st.data(),
)
def test_with_k0_one_success_never_lowers_theta_at_the_outcome(state, data):
    """With k0 = 1 (continuous eq. 11), compare with the state before the outcome."""
    i, j = data.draw(st.permutations(state.robots))[:2]
    t = state.clock + data.draw(st.floats(0.0, 50.0))
    win = observe(state, Outcome(i, j, True), t)
    loss = observe(state, Outcome(i, j, False), t)
    assert gamma(win, i, j, t) >= gamma(state, i, j, t) >= gamma(loss, i, j, t)
    a, b = state.index(i), state.index(j)
    if state.groups[a] is not None and state.groups[a] == state.groups[b]:
        assert direct(win, i, j, t) >= direct(state, i, j, t) >= direct(loss, i, j, t)


@settings(max_examples=40)
@given(states(groups=st.just(None)), st.data())
def test_characteristic_4_newcomer_reward(state, data):
    """Robots without a group history get τ = newcomer ∈ [0.5, 0.8] (eq. 13)."""
    i, j = data.draw(st.permutations(state.robots))[:2]
    assert tau(state, i, j) == state.params.newcomer_tau
    assert 0.5 <= tau(state, i, j) <= 0.8
    after = observe(state, Outcome(i, j, True), state.clock + 1.0)
    oi, oj = after.omega[after.index(i)], after.omega[after.index(j)]
    expected = state.params.m0 / (1 + state.params.m1 * math.sqrt((oi + oj) / 2))
    assert tau(after, i, j) == pytest.approx(expected)  # history now known


def test_tau_is_one_within_a_group_and_newcomer_across_without_history():
    s = ReputationState.initial(["R1", "R2", "R3"], groups=["G", "G", "H"])
    assert tau(s, "R1", "R2") == 1.0
    assert tau(s, "R1", "R3") == tau(s, "R3", "R1") == s.params.newcomer_tau
    s = observe(s, Outcome("R2", "R3", True), 1.0)
    # R3 has now collaborated with a member of G: seen from G it is no newcomer
    assert tau(s, "R1", "R3") != s.params.newcomer_tau
    assert tau(s, "R1", "R3") == tau(s, "R2", "R3")


@settings(max_examples=50)
@given(states(dynamics="paper").flatmap(history), st.data())
def test_observe_follows_eqs_8_9_10_11(state, data):
    n = len(state.robots)
    k = data.draw(st.integers(1, 3))
    outcomes = [
        Outcome(*data.draw(st.permutations(state.robots))[:2], data.draw(st.booleans()))
        for _ in range(k)
    ]
    t = state.clock + data.draw(st.floats(0.0, 50.0))
    before = {name: getattr(state, name).copy() for name in ("drm", "gamma", "omega", "psi")}
    new = observe_round(state, outcomes, t)
    # observe is pure
    for name, value in before.items():
        assert np.array_equal(getattr(state, name), value)
    assert new.rounds == state.rounds + 1 and new.clock == t
    p = state.params
    # eq. 10 steps, applied in order
    drm = state.drm.copy()
    for o in outcomes:
        a, b = state.index(o.rater), state.index(o.ratee)
        drm[a, b] = min(1, max(0, drm[a, b] + (p.drm_success if o.success else -p.drm_failure)))
    assert np.allclose(new.drm, drm)
    # Ψ reset to the mean DRM over member pairs (eq. 9, docs/reputation.md)
    for o in outcomes:
        ua = state.unit_of[state.index(o.rater)]
        ub = state.unit_of[state.index(o.ratee)]
        pairs = [
            drm[x, y]
            for x in range(n)
            for y in range(n)
            if x != y and state.unit_of[x] == ua and state.unit_of[y] == ub
        ]
        assert new.psi[ua, ub] == pytest.approx(np.mean(pairs))
        assert new.psi_time[ua, ub] == t
    # eq. 8 with the previous round's Γ and τ: only the rated robots change
    rated = {o.ratee for o in outcomes}
    for j in state.robots:
        b = state.index(j)
        if j not in rated:
            assert new.omega[b] == state.omega[b]
            continue
        raters = [i for i in state.robots if i != j and not np.isnan(new.last[state.index(i), b])]
        terms = [
            min(1.0, max(0.0, p.rho + overall(state, i, j, t)))
            * gamma(new, i, j, t)
            * tau(state, i, j)
            for i in raters
        ]
        assert new.omega[b] == pytest.approx(np.mean(terms))


def test_a_robot_never_rated_keeps_its_initial_reputation():
    s = ReputationState.initial(["R1", "R2", "R3"], omega=[0.81, 0.61, 0.55], groups=["G"] * 3)
    s = observe(s, Outcome("R1", "R2", False), 10.0)
    assert np.array_equal(s.prior, [0.81, 0.61, 0.55])
    assert individual(s, "R3") == 0.55 and individual(s, "R1") == 0.81
    assert individual(s, "R2") != 0.61


def test_observe_rejects_bad_input():
    s = ReputationState.initial(["R1", "R2"])
    s = observe(s, Outcome("R1", "R2", True), 5.0)
    with pytest.raises(LtlkitError, match="backwards"):
        observe(s, Outcome("R1", "R2", True), 4.0)
    with pytest.raises(LtlkitError, match="itself"):
        observe(s, Outcome("R1", "R1", True), 6.0)
    with pytest.raises(LtlkitError, match="unknown robot"):
        observe(s, Outcome("R1", "R9", True), 6.0)
    assert observe_round(s, [], 9.0) is s


def test_state_arrays_are_read_only_and_validated():
    s = ReputationState.initial(["R1", "R2"])
    with pytest.raises(ValueError):
        s.drm[0, 1] = 0.3
    with pytest.raises(LtlkitError, match="diagonal"):
        ReputationState.initial(["R1", "R2"], drm=[[0.9, 0.5], [0.5, 1.0]])
    with pytest.raises(LtlkitError, match=r"\[0, 1\]"):
        ReputationState.initial(["R1", "R2"], omega=[1.5, 0.2])
    with pytest.raises(LtlkitError, match="name of a robot"):
        ReputationState.initial(["R1", "R2"], groups=[None, "R1"])


def test_collaboration_outcomes_of_a_coalition():
    s = ReputationState.initial(["R1", "R2", "R3"], groups=["G"] * 3)
    out = collaboration_outcomes(s, "R2", ("R1", "R3"), True, task="D2")
    assert [(o.rater, o.ratee) for o in out] == [
        ("R2", "R1"),
        ("R2", "R3"),
        ("R1", "R3"),
        ("R3", "R1"),
    ]
    assert all(o.success and o.task == "D2" for o in out)


def test_a_commander_in_its_coalition_is_rated_once_per_pair():
    """The issue's example: R2 commands R2 + R3; each ordered pair once (a list, not a set)."""
    s = ReputationState.initial(["R1", "R2", "R3"], groups=["G"] * 3)
    out = collaboration_outcomes(s, "R2", ("R2", "R3"), False)
    assert [(o.rater, o.ratee) for o in out] == [("R2", "R3"), ("R3", "R2")]
    after = observe_round(s, out, 5.0)
    assert after.drm[1, 2] == pytest.approx(s.drm[1, 2] - s.params.drm_failure)


def test_a_solo_commander_is_rated_by_its_successor():
    """calibrated: one rater, the robot of highest Ω among the others (ties: fleet order)."""
    s = ReputationState.initial(
        ["R1", "R2", "R3", "R4"], groups=["G", "G", "G", "H"], omega=[0.9, 0.5, 0.7, 0.7]
    )
    assert [(o.rater, o.ratee) for o in collaboration_outcomes(s, "R1", ("R1",), True)] == [
        ("R3", "R1")
    ]
    assert [o.rater for o in collaboration_outcomes(s, "R3", ("R3",), False)] == ["R1"]
    one = ReputationState.initial(["R1"])
    assert collaboration_outcomes(one, "R1", ("R1",), True) == ()


def test_paper_a_solo_commander_is_rated_by_its_group_or_the_fleet():
    s = ReputationState.initial(
        ["R1", "R2", "R3", "R4", "R5"],
        groups=["G", "H", "G", "G", None],
        params=ReputationParams(dynamics="paper"),
    )
    out = collaboration_outcomes(s, "R1", ("R1",), False)
    assert [(o.rater, o.ratee, o.success) for o in out] == [
        ("R3", "R1", False),
        ("R4", "R1", False),
    ]
    alone = collaboration_outcomes(s, "R5", ("R5",), True)
    assert [o.rater for o in alone] == ["R1", "R2", "R3", "R4"]
    only = collaboration_outcomes(s, "R2", ("R2",), True)  # alone in group H
    assert [o.rater for o in only] == ["R1", "R3", "R4", "R5"]
    per_member = collaboration_outcomes(s, "R2", ("R1", "R3"), {"R1": True, "R3": False})
    assert {(o.rater, o.ratee): o.success for o in per_member} == {
        ("R2", "R1"): True,
        ("R2", "R3"): False,
        ("R1", "R3"): False,
        ("R3", "R1"): True,
    }


@settings(max_examples=60)
@given(states().flatmap(history))
def test_an_updated_state_passes_the_checks_and_its_caches_are_fresh(state):
    """``observe_round`` builds its states with the unchecked ``evolved``: each must
    pass ``__post_init__``'s checks when rebuilt the checked way, be equal to the
    rebuilt state, and read the same derived values (no stale cache kept)."""
    checked = dataclasses.replace(state)
    assert checked == state
    for name in ("units", "unit_of", "membership", "unit_omega", "collaborated"):
        assert np.array_equal(getattr(checked, name), getattr(state, name))
    assert not state.drm.flags.writeable and not state.omega.flags.writeable


def test_evolved_keeps_the_robots_groups_and_params():
    state = ReputationState.initial(["R1", "R2"])
    with pytest.raises(ValueError, match="robots"):
        state.evolved(robots=("A", "B"))
