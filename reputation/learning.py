"""The learning experiment of ``docs/reputation.md``, without the simulator.

Seven robots with hidden reliabilities evenly spread over [0.3, 0.95] (in a random
order per seed), equal priors (Ω⁰ = 0.5, DRM 0.5, one group), and a stream of random
single-robot outcomes: each outcome draws a commander and an acting robot uniformly,
succeeds with the actor's reliability, and is rated as
:func:`reputation.observers.collaboration_outcomes` says, 5-60 s after the previous
one.  At each checkpoint it records Spearman's ρ between the reliabilities and

- ``gamma``: the mean Γ over raters (eq. 6; the dynamics under test), read at the time
  of the last outcome;
- ``beta``: the beta baseline's E (Jøsang & Ismail 2002, evidence forgotten by λ);
- ``ideal``: the ideal estimator of the same outcomes, each robot's posterior mean
  (s + 1)/(n + 2) of its successes s in n attempts (a uniform prior, every outcome
  counted once, nothing forgotten).  It bounds what any learner of these outcomes can
  be expected to reach, so a figure of ``gamma`` can be read against it.

``solo=False`` is a diagnostic variant: when the draw makes the commander the actor,
another robot (drawn from a second generator, so the actors and outcomes are those of
``solo=True``) commands instead; every outcome then has exactly one rater.  With
``solo=True`` about one outcome in seven is a solo commander's, which every other
robot of the group rates, so it weighs six times as much in the mean over raters as
an outcome seen by one commander (``docs/reputation.md``).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from reputation.observers import collaboration_outcomes
from reputation.params import ReputationParams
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


def learning_run(
    seed: int,
    dynamics: str = "calibrated",
    checkpoints: Sequence[int] = (50, 100, 300),
    robots: int = 7,
    solo: bool = True,
) -> dict[int, LearningPoint]:
    """Checkpoint → :class:`LearningPoint` for one seeded run (see the module docs)."""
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
        actor, commander = int(rng.integers(robots)), int(rng.integers(robots))
        ok = bool(rng.random() < reliability[actor])
        if not solo and commander == actor:
            commander = (actor + 1 + int(other.integers(robots - 1))) % robots
        rated = collaboration_outcomes(state, names[commander], (names[actor],), ok)
        state = observe_round(state, rated, t)
        wins[actor] += ok
        tries[actor] += 1
        if k in marks:
            out[k] = LearningPoint(
                spearman(standing(state, t), reliability),
                spearman(beta_expectation(state, t), reliability),
                spearman((wins + 1) / (tries + 2), reliability),
            )
    return out
