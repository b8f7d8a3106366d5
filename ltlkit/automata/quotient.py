"""The quotient of an event automaton's array view by a partition of its states.

Shared by bisimulation (:mod:`ltlkit.automata.bisimulation`), minimisation
(:mod:`ltlkit.automata.minimize`) and the ε-views of the decomposition checker:
the partition must be a bisimulation (bisimilar states have the same
(event, class) successors, so one member of each class suffices).
"""

from __future__ import annotations

import numpy as np

from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.lts import LTS

__all__ = ["quotient_by"]


def quotient_by(lts: LTS, classes: list[int], *, canonical: bool = False) -> Automaton:
    """The quotient of ``lts`` by a partition that is a bisimulation.

    Class ``c`` keeps the name and marking of its first state; transitions become
    ``(class, event, class)``; the initial classes are those of the initial
    states.  ``canonical`` renumbers the classes breadth-first from the initial
    ones (events in order) and drops the unreachable ones.
    """
    k = max(classes, default=-1) + 1
    rep = [-1] * k
    for q, c in enumerate(classes):
        if rep[c] < 0:
            rep[c] = q
    cls = np.asarray(classes, dtype=np.int64)
    # Bisimilar states have the same (event, class) successors: one member suffices.
    own = np.asarray(rep, dtype=np.int64)[cls[lts.src]] == lts.src if k else lts.src < 0
    succ: list[dict[int, set[int]]] = [{} for _ in range(k)]
    for c, e, d in zip(
        cls[lts.src[own]].tolist(), lts.event[own].tolist(), cls[lts.dst[own]].tolist(), strict=True
    ):
        succ[c].setdefault(e, set()).add(d)
    initial = list(dict.fromkeys(classes[q] for q in lts.initial))
    if canonical:
        order = list(initial)
        seen = set(order)
        pos = 0
        while pos < len(order):
            row = succ[order[pos]]
            for e in sorted(row):
                for d in sorted(row[e]):
                    if d not in seen:
                        seen.add(d)
                        order.append(d)
            pos += 1
    else:
        order = list(range(k))
    number = {c: i for i, c in enumerate(order)}
    edges = tuple(
        Edge(number[c], 1 << e, number[d])
        for c in order
        for e in sorted(succ[c])
        for d in sorted(succ[c][e], key=number.__getitem__)
    )
    marked = lts.marked.tolist()
    return Automaton(
        alphabet=Events(lts.events),
        num_states=len(order),
        initial=tuple(number[c] for c in initial),
        edges=edges,
        state_marks=tuple(int(marked[rep[c]]) for c in order),
        semantics="finite",
        state_names=tuple(lts.state_label(rep[c]) for c in order),
        name=lts.name,
    )
