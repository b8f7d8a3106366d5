"""The two dynamics over multi-round histories: no collapse,
monotone in outcomes, one rating per (rater, ratee) per outcome, no self-preference;
and the literal ``paper`` reading's collapse, kept on purpose (docs/reputation.md)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reputation.learning import learning_run
from reputation.observers import collaboration_outcomes
from reputation.params import ReputationParams
from reputation.queries import direct, gamma, individual, overall
from reputation.ranking import spearman
from reputation.state import ReputationState
from reputation.update import Outcome, observe, observe_round

CAL = ReputationParams()
PAPER = ReputationParams(dynamics="paper")


def _pair(params, omega=(0.81, 0.61), drm=0.65):
    return ReputationState.initial(
        ["R1", "R2"], omega=omega, drm=[[1.0, drm], [drm, 1.0]], params=params
    )


def _successes(state, n, gap=40.0):
    t = state.clock
    for _ in range(n):
        t += gap
        state = observe(state, Outcome("R1", "R2", True), t)
    return state, t


def test_calibrated_is_the_default():
    assert ReputationParams().dynamics == "calibrated"


def test_the_paper_reading_collapses():
    """Kept on purpose: the figures of docs/reputation.md.  Ten successes of R1 → R2,
    40 s apart, drive γ and Ω_R2 to almost 0 in the paper's reading, not in ours."""
    paper, t = _successes(_pair(PAPER), 10)
    assert gamma(paper, "R1", "R2", t) < 0.01 and individual(paper, "R2") < 0.001
    first = observe(_pair(PAPER), Outcome("R1", "R2", True), 40.0)
    assert individual(first, "R2") < 0.61  # one success lowers Ω (eq. 8's product)
    calibrated, t = _successes(_pair(CAL), 10)
    assert gamma(calibrated, "R1", "R2", t) == 1.0 and individual(calibrated, "R2") > 0.5


@settings(max_examples=40)
@given(st.lists(st.floats(0.45, 1.0), min_size=2, max_size=2), st.floats(0.45, 1.0))
def test_no_collapse_after_20_successes_40_s_apart(omega, drm):
    """Starts within the range of the paper's values (eqs. 15, 17, 18: 0.46-0.9), in
    Table 2's single group G.  (Without a group or across groups eq. 13's τ ≈ 0.42
    scales Θ down: from Ω = DRM = 0.5, Γ ends at 0.497; from the paper's R1, R2 at
    0.606, test_no_collapse_figures_beside_the_paper.)"""
    groups = ("G", "G")
    start = ReputationState.initial(
        ["R1", "R2"], omega=omega, drm=[[1.0, drm], [drm, 1.0]], groups=groups, params=CAL
    )
    state, t = _successes(start, 20)
    value = overall(state, "R1", "R2", t)
    assert value >= 0.5
    # idle time: Γ falls towards a positive floor (γ → k0 − k3), never to 0
    later = [overall(state, "R1", "R2", t + d) for d in (1.0, 10.0, 100.0, 1e4, 1e7)]
    assert all(a >= b for a, b in zip([value, *later], later, strict=False))
    p = state.params
    fresh_floor = p.k0 - p.k3
    floor = (
        p.alpha * state.drm[0, 1] * fresh_floor * (direct(state, "R1", "R2", t) / state.drm[0, 1])
        + p.beta * state.omega[1]
    )
    assert later[-1] >= floor > 0.0


def test_no_collapse_figures_beside_the_paper():
    """20 successes R1 → R2, 40 s apart: Γ stays above 0.5 calibrated, not on the paper's rules."""
    cal, t = _successes(_pair(CAL), 20)
    pap, _ = _successes(_pair(PAPER), 20)
    c, p = overall(cal, "R1", "R2", t), overall(pap, "R1", "R2", t)
    assert c >= 0.5 > p, f"Γ calibrated {c:.3f}, paper {p:.3f}"


@st.composite
def fleets(draw, params=CAL):
    n = draw(st.integers(2, 5))
    names = [f"R{i + 1}" for i in range(n)]
    groups = draw(st.lists(st.sampled_from(["A", "B", None]), min_size=n, max_size=n))
    drm = np.array(draw(st.lists(st.floats(0.0, 1.0), min_size=n * n, max_size=n * n)))
    drm = drm.reshape(n, n)
    np.fill_diagonal(drm, 1.0)
    omega = draw(st.lists(st.floats(0.0, 1.0), min_size=n, max_size=n))
    return ReputationState.initial(names, groups=groups, omega=omega, drm=drm, params=params)


@st.composite
def tasks(draw, state, size=(1, 12)):
    """A history of tasks: (commander, team, success, gap in s)."""
    names = state.robots
    one = st.tuples(
        st.sampled_from(names),
        st.lists(st.sampled_from(names), min_size=1, max_size=2, unique=True),
        st.booleans(),
        st.floats(0.0, 60.0),
    )
    return draw(st.lists(one, min_size=size[0], max_size=size[1]))


def _play(state, history):
    t = state.clock
    for commander, team, ok, gap in history:
        t += gap
        state = observe_round(state, collaboration_outcomes(state, commander, team, ok), t)
    return state, t


@settings(max_examples=150)
@given(fleets().flatmap(lambda s: st.tuples(st.just(s), tasks(s))), st.data())
def test_monotone_in_outcomes(case, data):
    """Replacing one failure by a success never lowers the final Γ of the robots that
    acted, from any rater of their own group (τ = 1), now or later."""
    state, history = case
    failures = [k for k, h in enumerate(history) if not h[2]]
    if not failures:
        return
    k = data.draw(st.sampled_from(failures))
    better = list(history)
    better[k] = (*history[k][:2], True, history[k][3])
    worse_state, t = _play(state, history)
    better_state, _ = _play(state, better)
    for j in history[k][1]:
        b = state.index(j)
        peers = [
            i
            for i in state.robots
            if i != j
            and state.groups[b] is not None
            and state.groups[state.index(i)] == state.groups[b]
        ]
        for i in peers:
            for later in (0.0, 5.0, 500.0):
                assert (
                    overall(better_state, i, j, t + later)
                    >= overall(worse_state, i, j, t + later) - 1e-12
                )


@settings(max_examples=150)
@given(
    st.sampled_from([CAL, PAPER])
    .flatmap(fleets)
    .flatmap(lambda s: st.tuples(st.just(s), tasks(s))),
    st.data(),
)
def test_each_outcome_rates_each_pair_once_and_every_actor_at_least_once(case, data):
    state, history = case
    state, t = _play(state, history)
    names = state.robots
    commander = data.draw(st.sampled_from(names))
    team = data.draw(st.lists(st.sampled_from(names), min_size=1, max_size=3, unique=True))
    ok = data.draw(st.booleans())
    outcomes = collaboration_outcomes(state, commander, team, ok)
    pairs = [(o.rater, o.ratee) for o in outcomes]
    assert len(pairs) == len(set(pairs))
    new = observe_round(state, outcomes, t + 1.0)
    p = state.params
    up = p.drm_success * (p.k1 * p.r_plus if p.calibrated else 1.0)
    down = p.drm_failure * (p.k2 * p.r_minus if p.calibrated else 1.0)
    for m in team:
        b = state.index(m)
        raters = [a for a in range(len(names)) if a != b and new.last[a, b] == t + 1.0]
        assert raters, f"nobody rated {m}"
        for a in range(len(names)):
            step = new.drm[a, b] - state.drm[a, b]
            if a in raters:  # exactly one step (clamped), never two
                expected = (
                    min(1.0, state.drm[a, b] + up) if ok else max(0.0, state.drm[a, b] - down)
                )
                assert new.drm[a, b] == pytest.approx(expected)
            else:
                assert step == 0.0


@settings(max_examples=100)
@given(fleets().flatmap(lambda s: st.tuples(st.just(s), tasks(s, (0, 8)))), st.data())
def test_no_self_preference(case, data):
    """Calibrated: a robot scores itself as it scores an equal robot of its group (same Ω,
    direct experience no worse than that Ω), never higher; the paper's Θ(i, i) = 1 does."""
    state, history = case
    state, t = _play(state, history)
    t += data.draw(st.floats(0.0, 100.0))
    for i in state.robots:
        for j in state.robots:
            a, b = state.index(i), state.index(j)
            if i == j or state.groups[a] is None or state.groups[a] != state.groups[b]:
                continue
            if state.omega[a] <= state.omega[b] and direct(state, i, j, t) >= state.omega[b]:
                assert overall(state, i, i, t) <= overall(state, i, j, t) + 1e-12


def _alone(state, robot):
    """True when ``robot`` is a unit of one: no group, or alone in its group."""
    g = state.groups[state.index(robot)]
    return g is None or state.groups.count(g) == 1


@settings(max_examples=200)
@given(
    fleets().flatmap(lambda s: st.tuples(st.just(s), tasks(s, (0, 8)))),
    st.floats(0.0, 1.0),
    st.data(),
)
def test_no_self_preference_without_a_group(case, omega, data):
    """Calibrated: a robot without a group (or alone in its group) scores itself no
    higher than an equal robot in the same position: another robot alone in its unit,
    of the same Ω, that it knows no worse than that Ω (Θ(i, j) ≥ Ω_j).  Its own Ψ(D_i,
    D_i) is Ω_i (its DRM entry replaced as in Θ(i, i)), not the paper's 1."""
    state, history = case
    state, t = _play(state, history)
    t += data.draw(st.floats(0.0, 100.0))
    alone = [r for r in state.robots if _alone(state, r)]
    if len(alone) < 2:
        return
    i, j = data.draw(st.permutations(alone).map(lambda p: p[:2]))
    a, b = state.index(i), state.index(j)
    om = state.omega.copy()
    om[a] = om[b] = omega
    equal = replace(state, omega=om)
    if direct(equal, i, j, t) >= omega:
        assert overall(equal, i, i, t) <= overall(equal, i, j, t) + 1e-12
    assert overall(equal, i, i, t) <= omega + 1e-12  # Γ(i, i) = Ω_i·(α + β) + θ·Ω_i


def test_the_paper_reading_prefers_itself():
    s = ReputationState.initial(
        ["R1", "R2"], groups=["G", "G"], omega=[0.7, 0.7], drm=[[1, 0.7], [0.7, 1]]
    )
    paper = ReputationState.initial(
        ["R1", "R2"], groups=["G", "G"], omega=[0.7, 0.7], drm=[[1, 0.7], [0.7, 1]], params=PAPER
    )
    assert overall(s, "R1", "R1", 0.0) == pytest.approx(overall(s, "R1", "R2", 0.0))
    assert overall(paper, "R1", "R1", 0.0) > overall(paper, "R1", "R2", 0.0)


def _learning(seed, dynamics, checkpoints=(50, 100, 300)):
    """Spearman of the mean Γ over raters (reputation.learning: 7 robots, reliabilities
    evenly spread over [0.3, 0.95], equal priors, random single-robot outcomes)."""
    return {k: v.gamma for k, v in learning_run(seed, dynamics, checkpoints).items()}


def _share(values, bound=0.8):
    return float(np.mean(np.nan_to_num(np.array(values)) >= bound))


def test_calibrated_learns_the_ranking():
    """The learning property, asserted as far as it truly holds.

    Measured over seeds 0-999 (docs/reputation.md, ``bench/allocate.py``), after 300
    outcomes with a commander drawn per outcome: the mean Γ over raters has ρ ≥ 0.8 in
    97.8 % of seeds (95 % interval 96.7-98.5 %), Γ(c, ·) of the allocating robot, the
    ranking allocation uses, in 78.2 % (75.5-80.6 %), short of the 90 % aimed at; the
    ideal estimator of the same outcomes in 99.8 % (99.3-99.9 %).

    On seeds 0-199 this asserts what holds of any block of 200 seeds, not of a lucky
    one: the mean Γ reaches 0.8 in at least 90 % of them, Γ(c, ·) in at least 68 % (were
    the rate the interval's lower end, 75.5 %, a block would fall below 68 % with
    probability 0.7 %), the ideal in at least 95 %; and the medians grow with the number
    of outcomes."""
    runs = [learning_run(seed, "calibrated") for seed in range(200)]
    gamma = {k: [r[k].gamma for r in runs] for k in (50, 100, 300)}
    ideal = [r[300].ideal for r in runs]
    assert _share(gamma[300]) >= 0.9
    assert _share([r[300].row for r in runs]) >= 0.68
    assert _share(ideal) >= 0.95
    medians = [np.median(np.nan_to_num(gamma[k])) for k in (50, 100, 300)]
    assert medians[0] < medians[1] < medians[2]
    rows = [np.median(np.nan_to_num([r[k].row for r in runs])) for k in (50, 100, 300)]
    assert rows[0] < rows[1] < rows[2]


def test_a_solo_commander_counts_once_in_the_mean_over_raters():
    """With the calibrated rater set a solo commander is rated by one robot, so moving
    the commander off the actor (``solo=False``) changes the figure little: ρ ≥ 0.8 in
    at least 90 % of seeds 0-99 either way (over seeds 0-999, 97.8 % with solo
    commanders)."""
    for solo in (True, False):
        runs = [learning_run(s, solo=solo, checkpoints=(300,))[300].gamma for s in range(100)]
        assert _share(runs) >= 0.9


def test_the_paper_reading_does_not_learn():
    runs = [_learning(seed, "paper", (300,))[300] for seed in range(20)]
    assert np.median(runs) < 0.8


@pytest.mark.filterwarnings("ignore::scipy.stats.ConstantInputWarning")  # constant draws: NaN
@settings(max_examples=50)
@given(st.lists(st.floats(0.0, 1.0), min_size=2, max_size=9), st.data())
def test_spearman_is_the_correlation_of_the_ranks(x, data):
    from scipy.stats import spearmanr

    y = data.draw(st.lists(st.floats(0.0, 1.0), min_size=len(x), max_size=len(x)))
    expected = spearmanr(x, y).statistic
    got = spearman(x, y)
    assert (np.isnan(got) and np.isnan(expected)) or got == pytest.approx(expected)
