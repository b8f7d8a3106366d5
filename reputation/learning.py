"""The learning experiment of ``docs/reputation.md``, without the simulator.

Seven robots with hidden reliabilities evenly spread over [0.3, 0.95] (in a random
order per seed), equal priors (Ω⁰ = 0.5, DRM 0.5, one group), and a stream of random
single-robot outcomes: each outcome draws an acting robot uniformly and a commander
(uniformly, or the allocating robot: ``commander``), succeeds with the actor's
reliability, and is rated as
:func:`reputation.observers.collaboration_outcomes` says, 5-60 s after the previous
one.  At each checkpoint it records Spearman's ρ between the reliabilities and

- ``row``: Γ(c, ·) of the allocating robot c (the highest Ω, ties by fleet order; its
  own entry by the self rule), the ranking that allocation uses (eq. 6), read at the
  time of the last outcome;
- ``gamma``: the mean Γ over raters (eq. 6), read at the same time;
- ``beta``: the beta baseline's E (Jøsang & Ismail 2002, evidence forgotten by λ);
- ``ideal``: the ideal estimator of the same outcomes, each robot's posterior mean
  (s + 1)/(n + 2) of its successes s in n attempts (a uniform prior, every outcome
  counted once, nothing forgotten).  It bounds what any learner of these outcomes can
  be expected to reach, so a figure of ``gamma`` can be read against it.

``solo=False`` is a diagnostic variant: when the draw makes the commander the actor,
another robot (drawn from a second generator, so the actors and outcomes are those of
``solo=True``) commands instead.  With the ``calibrated`` rater set every outcome has
one rater either way (a solo commander is rated by its successor); with the
``paper`` one a solo commander's outcome is rated by the whole group, and so weighs
six times as much in the mean over raters (``docs/reputation.md``).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from reputation.observers import collaboration_outcomes
from reputation.params import ReputationParams
from reputation.queries import overall_row
from reputation.ranking import beta_expectation, spearman, standing
from reputation.state import ReputationState
from reputation.update import observe_round

__all__ = ["LOW", "HIGH", "LearningPoint", "learning_run"]

LOW, HIGH = 0.3, 0.95


class LearningPoint(NamedTuple):
    """Spearman's ρ against the hidden reliabilities at one checkpoint."""

    gamma: float
    beta: float
    ideal: float
    row: float


def learning_run(
    seed: int,
    dynamics: str = "calibrated",
    checkpoints: Sequence[int] = (50, 100, 300),
    robots: int = 7,
    solo: bool = True,
    commander: str = "uniform",
) -> dict[int, LearningPoint]:
    """Checkpoint → :class:`LearningPoint` for one seeded run (see the module docs).

    ``commander``: ``"uniform"``, each outcome's commander drawn uniformly; or
    ``"allocator"``, the allocating robot (the highest Ω, ties by fleet order) commands
    every outcome, as in allocation (the draws are the same either way)."""
    rng = np.random.default_rng(seed)
    other = np.random.default_rng([seed, 1])  # only for solo=False: the same outcomes
    names = [f"R{i + 1}" for i in range(robots)]
    reliability = rng.permutation(np.linspace(LOW, HIGH, robots))
    state = ReputationState.initial(
        names, groups=["G"] * robots, params=ReputationParams(dynamics=dynamics)
    )
    wins = np.zeros(robots)
    tries = np.zeros(robots)
    t = 0.0
    out: dict[int, LearningPoint] = {}
    marks = set(checkpoints)
    for k in range(1, max(checkpoints) + 1):
        t += rng.uniform(5.0, 60.0)
        actor, c = int(rng.integers(robots)), int(rng.integers(robots))
        if commander == "allocator":
            c = int(np.argmax(state.omega))
        ok = bool(rng.random() < reliability[actor])
        if not solo and c == actor:
            c = (actor + 1 + int(other.integers(robots - 1))) % robots
        rated = collaboration_outcomes(state, names[c], (names[actor],), ok)
        state = observe_round(state, rated, t)
        wins[actor] += ok
        tries[actor] += 1
        if k in marks:
            out[k] = LearningPoint(
                spearman(standing(state, t), reliability),
                spearman(beta_expectation(state, t), reliability),
                spearman((wins + 1) / (tries + 2), reliability),
                spearman(overall_row(state, int(np.argmax(state.omega)), t), reliability),
            )
    return out
