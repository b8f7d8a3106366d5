"""The seed paper's four task patterns over n events (§3.1 of the seed paper).

Reachability while avoiding, sequence, coverage and recurrence, as constructors.

>>> str(sequence(["a", "b", "c"]))
'F(a & F(b & Fc))'
"""

from __future__ import annotations

from collections.abc import Sequence

from ltlkit.errors import LtlkitError
from ltlkit.ltl.formula import And, F, Formula, G, Not, Or, U, ap

__all__ = ["reach_avoid", "sequence", "coverage", "recurrence"]

def _events(events: Sequence[str], what: str) -> list[Formula]:
    if isinstance(events, str):
        raise LtlkitError(f"{what} takes a sequence of event names, not one string")
    if not events:
        raise LtlkitError(f"{what} needs at least one event")
    return [ap(_atom_name(e, what)) for e in events]


def _atom_name(value: object, what: str) -> str:
    if not isinstance(value, str) or not value:
        raise LtlkitError(f"{what}: an event name must be a non-empty string, got {value!r}")
    return value


def reach_avoid(avoid: Sequence[str], target: str) -> Formula:
    """Reachability while avoiding: ``!(e1 | ... | e_{n-1}) U e_n``.

    With nothing to avoid this is ``true U target`` (that is, ``F target``).
    Seed paper §3.1, "the reachability while avoiding some events".
    """
    if isinstance(avoid, str):
        raise LtlkitError("reach_avoid takes a sequence of events to avoid, not one string")
    bad = [ap(_atom_name(e, "reach_avoid")) for e in avoid]
    return U(Not(Or(*bad)), ap(_atom_name(target, "reach_avoid")))


def sequence(events: Sequence[str]) -> Formula:
    """Sequence: ``F(e1 & F(e2 & ... F en))``.  Seed paper §3.1."""
    atoms = _events(events, "sequence")
    f = F(atoms[-1])
    for a in reversed(atoms[:-1]):
        f = F(And(a, f))
    return f


def coverage(events: Sequence[str]) -> Formula:
    """Coverage: ``F e1 & F e2 & ... & F en``.  Seed paper §3.1."""
    return And(*(F(a) for a in _events(events, "coverage")))


def recurrence(events: Sequence[str]) -> Formula:
    """Recurrence: ``G(F e1 & F e2 & ... & F en)``.  Seed paper §3.1."""
    return G(And(*(F(a) for a in _events(events, "recurrence"))))
