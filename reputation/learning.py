"""The learning experiment of ``docs/reputation.md``, without the simulator.

Seven robots with hidden reliabilities evenly spread over [0.3, 0.95] (in a random
order per seed), equal priors (Ω⁰ = 0.5, DRM 0.5, one group), and a stream of random
single-robot outcomes: each outcome draws a commander and an acting robot uniformly,
succeeds with the actor's reliability, and is rated as
:func:`reputation.observers.collaboration_outcomes` says, 5-60 s after the previous
one.  At each checkpoint it records Spearman's ρ between the reliabilities and (a) the
mean Γ over raters (the dynamics under test) and (b) the beta baseline's E.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from reputation.observers import collaboration_outcomes
from reputation.params import ReputationParams
from reputation.ranking import beta_expectation, spearman, standing
from reputation.state import ReputationState
from reputation.update import observe_round

__all__ = ["LOW", "HIGH", "learning_run"]

LOW, HIGH = 0.3, 0.95


def learning_run(
    seed: int,
    dynamics: str = "calibrated",
    checkpoints: Sequence[int] = (50, 100, 300),
    robots: int = 7,
) -> dict[int, tuple[float, float]]:
    """Checkpoint → (ρ of mean Γ, ρ of the beta E) for one seeded run."""
    rng = np.random.default_rng(seed)
    names = [f"R{i + 1}" for i in range(robots)]
    reliability = rng.permutation(np.linspace(LOW, HIGH, robots))
    state = ReputationState.initial(
        names, groups=["G"] * robots, params=ReputationParams(dynamics=dynamics)
    )
    t = 0.0
    out: dict[int, tuple[float, float]] = {}
    marks = set(checkpoints)
    for k in range(1, max(checkpoints) + 1):
        t += rng.uniform(5.0, 60.0)
        actor, commander = int(rng.integers(robots)), int(rng.integers(robots))
        ok = bool(rng.random() < reliability[actor])
        rated = collaboration_outcomes(state, names[commander], (names[actor],), ok)
        state = observe_round(state, rated, t)
        if k in marks:
            out[k] = (
                spearman(standing(state, t), reliability),
                spearman(beta_expectation(state, t), reliability),
            )
    return out
