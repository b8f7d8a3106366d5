"""The seed paper's four task patterns over n events (§3.1 of the seed paper).

Reachability while avoiding, sequence, coverage and recurrence, as constructors of
the library's family ``paper`` (``ltlkit/patterns/patterns.toml`` holds the
templates; these functions check their events and instantiate them).

>>> str(sequence(["a", "b", "c"]))
'F(a & F(b & Fc))'
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cache

from ltlkit.errors import LtlkitError
from ltlkit.ltl.formula import Formula
from ltlkit.patterns.library import Pattern, load_library

__all__ = ["reach_avoid", "sequence", "coverage", "recurrence"]

@cache
def _paper() -> dict[str, Pattern]:
    """The library's four patterns of family ``paper`` (read once)."""
    return {name: p for name, p in load_library().items() if p.family == "paper"}


def _events(events: Sequence[str], what: str) -> list[str]:
    if isinstance(events, str):
        raise LtlkitError(f"{what} takes a sequence of event names, not one string")
    if not events:
        raise LtlkitError(f"{what} needs at least one event")
    return [_atom_name(e, what) for e in events]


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
    events = [_atom_name(e, "reach_avoid") for e in avoid] + [_atom_name(target, "reach_avoid")]
    return _paper()["reach_avoid"].instantiate(e=events)


def sequence(events: Sequence[str]) -> Formula:
    """Sequence: ``F(e1 & F(e2 & ... F en))``.  Seed paper §3.1."""
    return _paper()["sequence"].instantiate(e=_events(events, "sequence"))


def coverage(events: Sequence[str]) -> Formula:
    """Coverage: ``F e1 & F e2 & ... & F en``.  Seed paper §3.1."""
    return _paper()["coverage"].instantiate(e=_events(events, "coverage"))


def recurrence(events: Sequence[str]) -> Formula:
    """Recurrence: ``G(F e1 & F e2 & ... & F en)``.  Seed paper §3.1."""
    return _paper()["recurrence"].instantiate(e=_events(events, "recurrence"))
