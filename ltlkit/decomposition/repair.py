"""Repair: the fewest (event, robot) additions that make a task decomposable.

In the spirit of Karimadini & Lin, *Communicate only when necessary* (arXiv
1106.3134): a task that does not decompose may decompose once some robots also
observe (share) some events of others.  :func:`propose_repair` searches the
additions by increasing number of (event, robot) pairs, events of the failing
witnesses first, and returns the first set that works, verified by a full run of
:func:`ltlkit.decomposition.decompose`.
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from ltlkit.automata.automaton import Automaton
from ltlkit.decomposition.checker import decompose
from ltlkit.decomposition.verdict import DecompositionReport, Projection

__all__ = ["RepairProposal", "propose_repair"]


@dataclass(frozen=True)
class RepairProposal:
    """Events to add to robots' local sets, and the report that verifies them."""

    additions: tuple[tuple[str, str], ...]  # (event, agent)
    local_event_sets: tuple[tuple[str, ...], ...]
    report: DecompositionReport
    candidates_tried: int

    def to_json(self) -> dict[str, Any]:
        return {
            "additions": [{"event": e, "agent": a} for e, a in self.additions],
            "local_event_sets": [list(s) for s in self.local_event_sets],
            "verified": self.report.decomposable and self.report.direct.holds,
            "projection": self.report.projection,
            "candidates_tried": self.candidates_tried,
        }

    def text(self) -> str:
        adds = ", ".join(f"{e!r} to {a}" for e, a in self.additions)
        ok = "verified: decomposable" if self.report.decomposable else "NOT verified"
        return (
            f"  repair: add {adds} ({len(self.additions)} addition"
            f"{'s' if len(self.additions) != 1 else ''}; {ok}, {self.candidates_tried} "
            "candidates tried)"
        )


def _witness_events(report: DecompositionReport) -> list[str]:
    seen: dict[str, None] = {}
    for c in (*report.conditions, report.marking):
        if c.witness:
            for e in c.witness.events_involved():
                seen.setdefault(e, None)
    for e in report.direct.distinguishing or ():
        seen.setdefault(e, None)
    return list(seen)


def propose_repair(
    task: Automaton,
    local_event_sets: Sequence[Sequence[str]],
    *,
    agents: Sequence[str] | None = None,
    max_additions: int = 3,
    time_budget: float = 60.0,
    projection: Projection = "observer",
) -> RepairProposal | None:
    """The smallest set of (event, agent) additions found that makes ``task`` decomposable.

    Candidates are the pairs (e, i) with e ∉ E_i.  Sizes 1..``max_additions`` are
    tried in order — for each size, the pairs whose event appears in a failing
    witness first, then all — so the first success has the fewest additions.
    Returns None when nothing is found within the bounds (or ``time_budget`` seconds).
    """
    names = (
        tuple(agents)
        if agents is not None
        else tuple(f"agent {i + 1}" for i in range(len(local_event_sets)))
    )
    base = decompose(task, local_event_sets, agents=names, projection=projection)
    if base.decomposable:
        return RepairProposal((), tuple(map(tuple, local_event_sets)), base, 0)
    events = list(base.task.alphabet.names)
    focus = _witness_events(base)
    rest = [e for e in events if e not in focus]
    deadline = time.monotonic() + time_budget
    tried = 0
    tested: set[frozenset[tuple[str, int]]] = set()
    pools = [
        [(e, i) for e in pool for i, s in enumerate(local_event_sets) if e not in s]
        for pool in (focus, focus + rest)
    ]
    for k in range(1, max_additions + 1):
        for pairs in pools:
            for combo in itertools.combinations(pairs, k):
                key = frozenset(combo)
                if key in tested:
                    continue
                tested.add(key)
                if time.monotonic() > deadline:
                    return None
                tried += 1
                sets = [list(s) for s in local_event_sets]
                for e, i in combo:
                    sets[i].append(e)
                report = decompose(task, sets, agents=names, projection=projection)
                if report.decomposable:
                    return RepairProposal(
                        tuple((e, names[i]) for e, i in combo),
                        tuple(tuple(s) for s in sets),
                        report,
                        tried,
                    )
    return None
