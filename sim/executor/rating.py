"""Who rates whom after an attempt (seed §4.1; docs/simulation.md, "Reputation").

The one place where the executor turns an attempt's outcome into reputation
observations, by the rule of :func:`reputation.collaboration_outcomes`: the allocating
robot rates each member other than itself, the members of a coalition rate each other,
and a commander that acted alone is rated by exactly one robot, the one that would
allocate in its place (under the ``calibrated`` dynamics; docs/reputation.md); each pair
once.
``ok`` says, per member, whether it did its part (it did not break down, and the task
was not overdue).  With a ledger the round is one atomic read-modify-write of the stored
state (:meth:`reputation.ledger.Ledger.observe`).  The executor calls :func:`rate` and
keeps the returned state.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from reputation.ledger import Ledger
from reputation.observers import collaboration_outcomes
from reputation.state import ReputationState
from reputation.update import Outcome, observe_round

__all__ = ["observations", "rate"]


def observations(
    state: ReputationState,
    commander: str,
    team: Sequence[str],
    ok: Mapping[str, bool],
    task: str,
) -> tuple[Outcome, ...]:
    """The outcomes of one attempt (:func:`reputation.collaboration_outcomes`)."""
    return collaboration_outcomes(state, commander, team, ok, task)


def rate(
    state: ReputationState,
    *,
    commander: str,
    team: Sequence[str],
    ok: Mapping[str, bool],
    task: str,
    now: float,
    ledger: Ledger | None = None,
    mission: str = "",
) -> ReputationState:
    """``state`` after the attempt's observations at ``now`` (written to ``ledger`` too
    when one is given); unchanged when there is nobody to rate."""
    outcomes = observations(state, commander, team, ok, task)
    if not outcomes:
        return state
    if ledger is not None:
        return ledger.observe(state, outcomes, now, mission=mission)
    return observe_round(state, outcomes, now)
