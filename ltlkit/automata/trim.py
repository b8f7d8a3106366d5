"""The trim part of an event automaton: reachable and co-reachable states.

A state is *accessible* when some initial state reaches it and *co-accessible*
when it reaches a marked state (Cassandras & Lafortune, *Introduction to Discrete
Event Systems*, 2nd ed., §2.3.1, "Trim operation").  Trimming keeps both
languages L_m, and restricts L to the prefixes of L_m (it removes blocking).
"""

from __future__ import annotations

from ltlkit.automata.automaton import Automaton, renumber
from ltlkit.automata.lts import require_event_automaton
from ltlkit.automata.reduce import reachable_part

__all__ = ["trim", "coreachable_states"]


def coreachable_states(aut: Automaton) -> list[bool]:
    """For each state, whether it reaches a marked state (backward search, O(n + m))."""
    n = aut.num_states
    preds: list[list[int]] = [[] for _ in range(n)]
    for e in aut.edges:
        preds[e.dst].append(e.src)
    seen = [bool(m & 1) for m in aut.state_marks]
    stack = [q for q in range(n) if seen[q]]
    while stack:
        q = stack.pop()
        for p in preds[q]:
            if not seen[p]:
                seen[p] = True
                stack.append(p)
    return seen


def trim(aut: Automaton) -> Automaton:
    """The accessible and co-accessible part of ``aut`` (states in BFS order).

    Parameters
    ----------
    aut:
        An event automaton (:func:`~ltlkit.automata.lts.require_event_automaton`).

    Returns
    -------
    Automaton
        The sub-automaton on the states reachable from an initial state that can
        reach a marked state.  When no marked state is reachable, the result keeps
        the first initial state, unmarked and without edges: its L is {ε} and its
        L_m is empty, and it still has an initial state to draw.  An automaton
        without initial states gives one without states.

    Notes
    -----
    Linear time.  Uses :func:`ltlkit.automata.reduce.reachable_part` for the forward part.
    """
    require_event_automaton(aut, "trim()")
    reach = reachable_part(aut)
    co = coreachable_states(reach)
    keep = [q for q in range(reach.num_states) if co[q]]
    if not keep:
        first = reach.initial[:1]
        return renumber(reach, list(first)).replace(edges=())
    if len(keep) == reach.num_states:
        return reach
    return renumber(reach, keep)
