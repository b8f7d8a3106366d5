"""sim.experiments.stats: the definitions as properties (hypothesis) and a few worked examples."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from ltlkit.errors import LtlkitError
from sim.experiments.stats import (
    improvement_ci,
    improvement_over_second_best,
    mean_ci,
    relative_improvement,
    second_best,
    trimmed_mean,
)

# Completion times: positive, integer-valued milliseconds keep the arithmetic exact enough.
times = st.integers(1, 10**7).map(lambda ms: ms / 1000.0)
samples = st.lists(times, min_size=2, max_size=40)
samples3 = st.lists(times, min_size=3, max_size=40)


def close(a: float, b: float) -> bool:
    return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-9)


# ----------------------------------------------------------------------------- mean_ci


@given(samples)
def test_ci_contains_the_mean(xs: list[float]) -> None:
    ci = mean_ci(xs)
    assert ci.low <= ci.value <= ci.high
    assert ci.value in ci
    assert close(ci.value, sum(xs) / len(xs))


@given(samples)
@example([1.0, 2.0])
@example([14.945, 14.945, 14.945])
def test_ci_shrinks_with_n(xs: list[float]) -> None:
    """The same sample twice over: the same mean, a narrower (or still empty) interval."""
    once, twice = mean_ci(xs), mean_ci(xs + xs)
    assert close(once.value, twice.value)
    assert twice.half_width <= once.half_width * (1 + 1e-9) + 1e-12 * max(xs)
    if once.half_width > 1e-6 * max(xs):
        assert twice.half_width < once.half_width


@given(samples, st.integers(-1000, 1000))
def test_ci_is_shift_equivariant(xs: list[float], shift: int) -> None:
    a, b = mean_ci(xs), mean_ci([x + shift for x in xs])
    tol = 1e-6 * (max(xs) + abs(shift))
    assert abs(b.value - a.value - shift) <= tol
    assert abs(b.half_width - a.half_width) <= tol


@given(samples)
def test_ci_widens_with_confidence(xs: list[float]) -> None:
    assert mean_ci(xs, 0.90).half_width <= mean_ci(xs, 0.95).half_width
    assert mean_ci(xs, 0.95).half_width <= mean_ci(xs, 0.99).half_width


@given(times, st.integers(2, 30))
def test_ci_of_identical_runs_is_a_point(x: float, n: int) -> None:
    ci = mean_ci([x] * n)
    assert ci.half_width <= 1e-9 * x


def test_ci_worked_example() -> None:
    ci = mean_ci([1.0, 2.0, 3.0, 4.0, 5.0])
    # t_{0.975, 4} = 2.776445..., s = sqrt(2.5)
    assert ci.value == 3.0
    assert math.isclose(ci.half_width, 2.7764451051977987 * math.sqrt(2.5) / math.sqrt(5))
    assert ci.format(3) == "3.000 ± 1.963"


def test_ci_of_one_run_is_unbounded() -> None:
    ci = mean_ci([7.0])
    assert ci.value == 7.0 and math.isinf(ci.low) and math.isinf(ci.high)


def test_ci_covers_the_true_mean_about_95_percent_of_the_time() -> None:
    rng = np.random.default_rng(20240501)
    draws = rng.normal(600.0, 40.0, size=(2000, 8))
    covered = sum(600.0 in mean_ci(list(row)) for row in draws)
    assert 0.93 <= covered / len(draws) <= 0.97


@pytest.mark.parametrize("bad", [[], [1.0, math.nan], [1.0, math.inf]])
def test_ci_rejects_empty_or_nonfinite_samples(bad: list[float]) -> None:
    with pytest.raises(LtlkitError):
        mean_ci(bad)


def test_ci_rejects_bad_confidence() -> None:
    with pytest.raises(LtlkitError, match="confidence"):
        mean_ci([1.0, 2.0], 1.0)


# ------------------------------------------------------------------------ trimmed_mean


@given(st.lists(times, min_size=3, max_size=40).flatmap(st.permutations), samples3)
def test_trimmed_mean_of_a_permutation_is_the_same(perm: list[float], xs: list[float]) -> None:
    assert close(trimmed_mean(perm), trimmed_mean(sorted(perm)))
    assert close(trimmed_mean(xs), trimmed_mean(list(reversed(xs))))


@given(samples3)
def test_trimmed_mean_lies_between_the_inner_extremes(xs: list[float]) -> None:
    s = sorted(xs)
    assert s[1] - 1e-9 <= trimmed_mean(xs) <= s[-2] + 1e-9


@given(samples3, times)
def test_trimmed_mean_ignores_how_extreme_the_extremes_are(xs: list[float], far: float) -> None:
    s = sorted(xs)
    wilder = [s[0] / (1 + far), *s[1:-1], s[-1] + far]
    assert close(trimmed_mean(wilder), trimmed_mean(xs))


@given(times, times, times)
def test_trimmed_mean_of_three_is_the_median(a: float, b: float, c: float) -> None:
    assert trimmed_mean([a, b, c]) == sorted([a, b, c])[1]


@given(samples3)
def test_trimmed_mean_is_the_mean_of_the_rest(xs: list[float]) -> None:
    s = sorted(xs)
    assert close(trimmed_mean(xs), sum(s[1:-1]) / (len(s) - 2))


def test_trimmed_mean_needs_three_runs() -> None:
    with pytest.raises(LtlkitError, match="at least 3"):
        trimmed_mean([1.0, 2.0])


# ------------------------------------------------------------------------- improvement


@given(times)
def test_improvement_over_itself_is_zero(t: float) -> None:
    assert relative_improvement(t, t) == 0.0


@given(times, times)
def test_improvement_is_positive_exactly_when_faster(t: float, u: float) -> None:
    imp = relative_improvement(t, u)
    assert (imp > 0) == (t < u) and (imp < 0) == (t > u)


@given(times, times)
def test_improvements_both_ways_are_reciprocal(t: float, u: float) -> None:
    assert close((1 + relative_improvement(t, u)) * (1 + relative_improvement(u, t)), 1.0)


def test_improvement_rejects_nonpositive_times() -> None:
    with pytest.raises(LtlkitError):
        relative_improvement(0.0, 1.0)


@given(
    samples.flatmap(
        lambda a: st.tuples(st.just(a), st.lists(times, min_size=len(a), max_size=len(a)))
    )
)
def test_improvement_ci_contains_the_point(pair: tuple[list[float], list[float]]) -> None:
    a, b = pair
    for paired in (True, False):
        ci = improvement_ci(a, b, paired=paired)
        assert ci.low <= ci.value <= ci.high
        assert close(ci.value, relative_improvement(sum(a) / len(a), sum(b) / len(b)))


@given(samples, st.integers(2, 5))
def test_improvement_ci_of_a_constant_speedup_is_a_point(a: list[float], factor: int) -> None:
    """Paired runs where the other method is exactly ``factor`` times slower each time."""
    ci = improvement_ci(a, [factor * x for x in a])
    assert math.isclose(ci.low, factor - 1, rel_tol=1e-6)
    assert math.isclose(ci.high, factor - 1, rel_tol=1e-6)


def test_paired_interval_is_narrower_under_common_random_numbers() -> None:
    rng = np.random.default_rng(7)
    base = rng.normal(500.0, 50.0, size=30)
    a, b = base, base * 1.04 + rng.normal(0.0, 2.0, size=30)
    paired, unpaired = improvement_ci(a, b, paired=True), improvement_ci(a, b, paired=False)
    assert paired.half_width < unpaired.half_width
    assert 0.0 not in unpaired or paired.low > 0.0


def test_paired_needs_equal_lengths() -> None:
    with pytest.raises(LtlkitError, match="paired"):
        improvement_ci([1.0, 2.0], [1.0, 2.0, 3.0])


@given(st.dictionaries(st.sampled_from("abcdef"), times, min_size=2))
def test_second_best_is_the_best_of_the_others(scores: dict[str, float]) -> None:
    method = next(iter(scores))
    other = second_best(scores, method)
    assert other != method
    assert scores[other] == min(v for m, v in scores.items() if m != method)


def test_second_best_needs_another_method() -> None:
    with pytest.raises(LtlkitError):
        second_best({"reputation": 1.0}, "reputation")


def test_improvement_over_second_best_uses_the_paper_protocol() -> None:
    runs = {
        "reputation": [100.0, 95.0, 105.0, 50.0, 400.0],  # trimmed: 100
        "order": [110.0, 108.0, 112.0, 1.0, 999.0],  # trimmed: 110
        "random": [130.0, 120.0, 125.0, 121.0, 119.0],
    }
    imp = improvement_over_second_best(runs, "reputation")
    assert imp.versus == "order"
    assert math.isclose(imp.protocol, 0.10)
    assert imp.interval.n == 5


def test_docstring_examples() -> None:
    import doctest

    import sim.experiments.stats

    assert doctest.testmod(sim.experiments.stats).failed == 0
