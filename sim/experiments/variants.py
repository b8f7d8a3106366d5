"""Variants of the paper's scenarios (docs/simulation.md, "Scenario (b) with unrelated
priors").

In the paper's scenario (b) every robot's hidden reliability equals its initial
reputation (eq. 17), so an allocator that trusts the priors starts from the answer.
The ``unrelated`` variant keeps the spec's values but permutes the reliabilities
against the priors.
"""

from __future__ import annotations

from ltlkit.errors import LtlkitError
from ltlkit.spec import Mission

__all__ = ["UNRELATED", "unrelated_reliabilities"]

#: The ``unrelated`` priors variant of scenario (b): the robot whose initial reputation
#: has rank k (1 = lowest) gets the hidden reliability of rank UNRELATED[k - 1] of the
#: spec's (a permutation chosen once, Spearman's rho = 0.04 against the identity).
UNRELATED = (3, 6, 1, 7, 4, 2, 5)


def unrelated_reliabilities(mission: Mission) -> tuple[float, ...]:
    """The spec's hidden reliabilities permuted against the priors by :data:`UNRELATED`
    (fleets of seven robots; ties in the priors broken by robot order)."""
    robots = mission.robots
    if len(robots) != len(UNRELATED):
        raise LtlkitError(
            f"the unrelated priors variant is defined for {len(UNRELATED)} robots, "
            f"not {len(robots)}"
        )
    rel = sorted(1.0 if r.reliability is None else r.reliability for r in robots)
    by_prior = sorted(range(len(robots)), key=lambda i: (robots[i].reputation, i))
    out = [0.0] * len(robots)
    for rank, i in enumerate(by_prior):
        out[i] = rel[UNRELATED[rank] - 1]
    return tuple(out)
