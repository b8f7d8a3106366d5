"""Where a decomposition witness lies on the diagrams: states and edges to highlight."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.decomposition.verdict import DecompositionReport
from ltlkit.decomposition.witnesses import (
    ChoiceWitness,
    LocalDeterminismWitness,
    OrderWitness,
)

__all__ = ["Highlight", "path_of", "witness_highlights"]


@dataclass(frozen=True)
class Highlight:
    """States and edges of one automaton to draw in colour."""

    states: frozenset[int] = frozenset()
    edges: tuple[Edge, ...] = ()


def path_of(aut: Automaton, start: int, string: Sequence[str]) -> Highlight:
    """The states and edges that ``string`` follows from ``start`` (as far as it is defined;
    for a nondeterministic automaton, the first matching edge each step)."""
    index = aut.alphabet.index
    states = {start}
    edges: list[Edge] = []
    q = start
    for name in string:
        if name not in index:
            break
        e = next(iter(aut.successors(q, index[name])), None)
        if e is None:
            break
        edges.append(e)
        q = e.dst
        states.add(q)
    return Highlight(frozenset(states), tuple(edges))


def _local_witness(report: DecompositionReport) -> Highlight | None:
    """The first failing DC1, DC2 or DC4 witness, on A_S."""
    task = report.task
    for cond in report.conditions:
        w = cond.witness
        if cond.holds or w is None:
            continue
        if isinstance(w, ChoiceWitness):
            out = path_of(task, w.state, w.string[:1])
        elif isinstance(w, OrderWitness):
            out = path_of(task, w.state, [*w.events, *w.string])
        elif isinstance(w, LocalDeterminismWitness):
            if report.projection == "observer":
                continue  # DC4 is not part of the observer reading's verdict
            return Highlight(frozenset({w.state}))
        else:
            continue
        return Highlight(out.states | {w.state}, out.edges)
    return None


def _global_string(report: DecompositionReport) -> list[str] | None:
    """A string of the composition that A_S does not allow or mark (DC3, marking, direct)."""
    for cond in (report.condition("DC3"), report.marking):
        if not cond.holds and cond.witness:
            return list(cond.witness.string)
    if not report.direct.holds and report.direct.distinguishing is not None:
        return list(report.direct.distinguishing)
    return None


def witness_highlights(report: DecompositionReport) -> dict[str, Highlight]:
    """What to highlight on A_S (``"task"``) and on the composition (``"composition"``):
    on A_S the first failing local condition (DC1, DC2, DC4), else the path of the
    global witness; on the composition the path of the shortest string it allows and
    A_S does not (DC3, the marking, or the direct check's distinguishing string)."""
    task, comp = report.task, report.composition
    out: dict[str, Highlight] = {}
    string = _global_string(report)
    if string is not None:
        out["composition"] = path_of(comp, comp.initial[0], string)
        out["task"] = path_of(task, task.initial[0], string)
    local = _local_witness(report)
    if local is not None:
        out["task"] = local
    return out
