"""Who rates whom after an attempt (seed §4.1; docs/simulation.md, "Reputation").

The one place where the executor turns an attempt's outcome into reputation
observations: the allocating robot rates each member other than itself, and the
members of a coalition rate each other; ``ok`` says, per member, whether it did its
part (it did not break down, and the task was not overdue).  The executor calls
:func:`rate` and keeps the returned state.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from reputation.ledger import Ledger
from reputation.state import ReputationState
from reputation.update import Outcome, observe_round

__all__ = ["observations", "rate"]


def observations(
    commander: str, team: Sequence[str], ok: Mapping[str, bool], task: str
) -> list[Outcome]:
    """The outcomes of one attempt: commander → each other member, member → member."""
    outcomes = [Outcome(commander, m, ok[m], task) for m in team if m != commander]
    outcomes += [Outcome(a, b, ok[b], task) for a in team for b in team if a != b]
    return outcomes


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
    outcomes = observations(commander, team, ok, task)
    if not outcomes:
        return state
    if ledger is not None:
        return ledger.observe(state, outcomes, now, mission=mission)
    return observe_round(state, outcomes, now)
