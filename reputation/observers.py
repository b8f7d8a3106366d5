"""Who observes an outcome, and so who rates whom (``docs/reputation.md``).

After a task done by ``team`` (one robot or a coalition) for the allocating robot
``commander``:

- the commander rates every member of the team except itself;
- the members of a coalition rate each other;
- when the commander acted alone, ``calibrated``: exactly one robot rates it, the one
  that would allocate in its place (the highest Ω among the others, ties by fleet
  order); ``paper``: every other robot of its group, or, if it has no group or is
  alone in it, every other robot of the fleet.

Each ordered (rater, ratee) pair appears at most once per outcome, and every robot
of the team is rated by at least one robot (in any fleet of two or more), so every
outcome changes at least one rating of each robot that acted.  In ``calibrated`` a
robot that acted alone is rated exactly once, and no outcome is counted by a whole
group (the group rule weighed a solo commander's outcomes six times in a
seven-robot fleet).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ltlkit.errors import LtlkitError
from reputation.state import ReputationState
from reputation.update import Outcome

__all__ = ["observers", "collaboration_outcomes", "successor"]


def successor(state: ReputationState, commander: str) -> str | None:
    """The robot that would allocate in ``commander``'s place: the highest Ω among the
    others, ties by fleet order; None in a fleet of one."""
    c = state.index(commander)
    if len(state.robots) < 2:
        return None
    omega = np.array(state.omega, dtype=float)
    omega[c] = -np.inf
    return state.robots[int(np.argmax(omega))]


def observers(
    state: ReputationState, commander: str, team: Sequence[str]
) -> tuple[tuple[str, str], ...]:
    """The (rater, ratee) pairs of one task, each once, in a fixed order.

    >>> s = ReputationState.initial(["R1", "R2", "R3"], groups=["G", "G", "G"])
    >>> observers(s, "R2", ("R2", "R3"))  # the commander in its coalition
    (('R2', 'R3'), ('R3', 'R2'))
    >>> observers(s, "R2", ("R2",))  # a solo commander, rated by its successor
    (('R1', 'R2'),)
    """
    members = tuple(dict.fromkeys(team))
    for name in (commander, *members):
        state.index(name)  # an unknown robot is an LtlkitError
    if not members:
        raise LtlkitError("a task outcome needs at least one robot that acted")
    pairs: dict[tuple[str, str], None] = {}
    for m in members:
        if m != commander:
            pairs[(commander, m)] = None
    for a in members:
        for b in members:
            if a != b:
                pairs[(a, b)] = None
    if members == (commander,):
        if state.params.calibrated:
            rater = successor(state, commander)
            raters = [] if rater is None else [rater]
        else:
            group = state.groups[state.index(commander)]
            peers = [r for r in state.robots if r != commander]
            same = [r for r in peers if group is not None and state.groups[state.index(r)] == group]
            raters = same or peers
        for r in raters:
            pairs[(r, commander)] = None
    return tuple(pairs)


def collaboration_outcomes(
    state: ReputationState,
    commander: str,
    team: Sequence[str],
    success: bool | Mapping[str, bool],
    task: str | None = None,
) -> tuple[Outcome, ...]:
    """The outcomes of one task: :func:`observers`, each with the ratee's S
    (``success`` for all, or per member of the team)."""
    ok = success if isinstance(success, Mapping) else {m: bool(success) for m in team}
    return tuple(Outcome(a, b, bool(ok[b]), task) for a, b in observers(state, commander, team))
