"""The calibrated dynamics' two rules: who observes an outcome, and the self term.

docs/reputation.md, "Who rates whom" and "No self-preference".
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reputation.observers import collaboration_outcomes, observers, successor
from reputation.params import ReputationParams
from reputation.queries import overall
from reputation.state import ReputationState
from reputation.update import Outcome, observe_round

GROUPS = (None, "G", "H")


@st.composite
def fleets(draw: st.DrawFn, dynamics: str = "calibrated") -> ReputationState:
    """A random state: 2-6 robots, random groups, Ω and DRM, and a random history."""
    n = draw(st.integers(2, 6))
    names = [f"R{k + 1}" for k in range(n)]
    groups = [draw(st.sampled_from(GROUPS)) for _ in names]
    unit = st.floats(0.0, 1.0, allow_nan=False)
    omega = [draw(unit) for _ in names]
    drm = np.array([[draw(unit) for _ in names] for _ in names])
    np.fill_diagonal(drm, 1.0)
    s = ReputationState.initial(
        names, groups=groups, omega=omega, drm=drm, params=ReputationParams(dynamics=dynamics)
    )
    t = 0.0
    for _ in range(draw(st.integers(0, 6))):
        t += draw(st.floats(0.0, 200.0))
        commander = draw(st.sampled_from(names))
        team = draw(st.lists(st.sampled_from(names), min_size=1, max_size=3, unique=True))
        s = observe_round(s, collaboration_outcomes(s, commander, team, draw(st.booleans())), t)
    return s


@settings(max_examples=60)
@given(fleets(), st.data())
def test_every_outcome_is_counted_once_per_acting_robot(state, data):
    """The rater set: each robot that acted is rated, by the commander (unless it is
    the commander) and its team mates; a robot that acted alone is rated exactly once,
    so no outcome is counted by a whole group; no pair twice, nobody rates itself."""
    names = state.robots
    commander = data.draw(st.sampled_from(names))
    team = tuple(data.draw(st.lists(st.sampled_from(names), min_size=1, max_size=4, unique=True)))
    pairs = observers(state, commander, team)
    assert len(set(pairs)) == len(pairs)
    assert all(a != b for a, b in pairs)
    assert {b for _, b in pairs} == set(team)
    for m in team:
        raters = {a for a, b in pairs if b == m}
        expected = ({commander} - {m}) | (set(team) - {m})
        if team == (commander,):
            expected = {successor(state, commander)}
        assert raters == expected
    if len(team) == 1:
        assert len(pairs) == 1
    after = observe_round(state, collaboration_outcomes(state, commander, team, True), 1e4)
    for m in team:  # at least one rating of each robot that acted moved to this outcome
        j = state.index(m)
        assert any(after.last[i, j] == 1e4 for i in range(len(names)) if i != j)
        assert after.evidence[j].sum() == pytest.approx(
            state.evidence[j].sum() * state.params.forgetting ** (1e4 - state.clock) + 1.0
        )


def test_the_successor_has_the_next_highest_omega_ties_by_fleet_order():
    s = ReputationState.initial(["A", "B", "C", "D"], omega=[0.9, 0.7, 0.9, 0.7])
    assert successor(s, "A") == "C"
    assert successor(s, "C") == "A"
    assert successor(s, "B") == "A"
    assert successor(ReputationState.initial(["A"]), "A") is None


def test_paper_keeps_the_group_as_raters():
    s = ReputationState.initial(
        ["R1", "R2", "R3"], groups=["G"] * 3, params=ReputationParams(dynamics="paper")
    )
    assert observers(s, "R1", ("R1",)) == (("R2", "R1"), ("R3", "R1"))


def _with_equal_peer(state: ReputationState, i: int) -> ReputationState:
    """``state`` plus a robot P that i knows exactly as it knows itself: Ω_P = Ω_i,
    DRM[i][P] = Ω_i, the same freshness (t_iP = i's own latest outcome), in i's group
    if that has other members, else alone in a unit of its own whose Ψ with i's unit
    was reset to Ω_i at i's latest outcome."""
    n = len(state.robots)
    size = int(np.sum(state.unit_of == state.unit_of[i]))
    group = state.groups[i] if size > 1 else None
    own = state.last[i, i]
    omega = np.append(state.omega, state.omega[i])
    drm = np.pad(state.drm, ((0, 1), (0, 1)), constant_values=0.5)
    drm[i, n], drm[n, n] = state.omega[i], 1.0
    last = np.pad(state.last, ((0, 1), (0, 1)), constant_values=np.nan)
    last[i, n] = own
    gamma = np.pad(state.gamma, ((0, 1), (0, 1)), constant_values=1.0)
    opinion = np.pad(state.opinion, ((0, 1), (0, 1)), constant_values=np.nan)
    u = len(state.units)
    extra = 0 if group is not None else 1
    psi = np.pad(state.psi, ((0, extra), (0, extra)), constant_values=0.5)
    psi_time = np.pad(state.psi_time, ((0, extra), (0, extra)), constant_values=state.t0)
    if extra:
        a = state.unit_of[i]
        psi[a, u] = state.omega[i]
        psi_time[a, u] = state.t0 if math.isnan(own) else own
    return ReputationState(
        params=state.params,
        robots=(*state.robots, "P"),
        groups=(*state.groups, group),
        drm=drm,
        gamma=gamma,
        last=last,
        omega=omega,
        psi=psi,
        psi_time=psi_time,
        opinion=opinion,
        prior=np.append(state.prior, state.prior[i]),
        evidence=np.vstack([state.evidence, [0.0, 0.0]]),
        t0=state.t0,
        clock=state.clock,
        rounds=state.rounds,
    )


@settings(max_examples=120)
@given(fleets(), st.data(), st.floats(0.0, 1e6))
def test_no_robot_prefers_itself(state, data, idle):
    """Γ(i, i) equals Γ(i, P) for an equal peer P (same Ω, DRM, freshness), grouped or
    not, idle or not: the self term of eq. 7 and Ψ of eq. 9 treat i as that peer."""
    i = data.draw(st.integers(0, len(state.robots) - 1))
    name = state.robots[i]
    t = state.clock + idle
    peer = _with_equal_peer(state, i)
    assert overall(state, name, name, t) == pytest.approx(overall(peer, name, name, t), abs=1e-12)
    assert overall(peer, name, name, t) == pytest.approx(overall(peer, name, "P", t), abs=1e-12)


@pytest.mark.parametrize("groups", [["G", "G"], [None, None]])
@pytest.mark.parametrize("later", [0.0, 1e6])
def test_an_idle_robot_scores_itself_as_an_equal_peer(groups, later):
    """The figures of the independent check: Γ(i, i) was 0.417 against 0.333 for an
    equal peer after 10^6 s, and 0.115 above it at t = 0 without a group."""
    s = ReputationState.initial(
        ["R1", "R2"], groups=groups, omega=[1.0, 1.0], drm=[[1.0, 1.0], [1.0, 1.0]]
    )
    assert overall(s, "R1", "R1", later) == pytest.approx(overall(s, "R1", "R2", later))
    s = observe_round(s, [Outcome("R2", "R1", True), Outcome("R1", "R2", True)], 5.0)
    assert overall(s, "R1", "R1", 5.0 + later) == pytest.approx(
        overall(_with_equal_peer(s, 0), "R1", "P", 5.0 + later)
    )
