"""Minimisation of deterministic event automata (Hopcroft's algorithm).

The minimal trim DFA of (L, L_m): trim the automaton, then merge the states with
the same future by Hopcroft's n log n partition refinement, in the
formulation of Valmari & Lehtinen for *partial* transition functions (no dead
state is added).  The result is numbered canonically (breadth-first from the
initial state, events in alphabet order), so two DFAs with the same L and L_m
minimise to equal automata up to state names.
"""

from __future__ import annotations

from ltlkit.automata.automaton import Automaton
from ltlkit.automata.lts import LTS, require_event_automaton
from ltlkit.automata.quotient import quotient_by
from ltlkit.automata.refinement import hopcroft
from ltlkit.automata.trim import trim
from ltlkit.errors import AutomatonError

__all__ = ["minimize", "nondeterminism"]


def nondeterminism(aut: Automaton) -> str | None:
    """Why ``aut`` is not deterministic (a sentence naming states and events), or None.

    Unlike :attr:`Automaton.is_deterministic`, repeated edges to the same target
    do not count: only two different successors on one event do.
    """
    if len(aut.initial) > 1:
        names = ", ".join(aut.state_label(q) for q in aut.initial)
        return f"it has {len(aut.initial)} initial states ({names})"
    for q, edges in enumerate(aut.out):
        seen: dict[int, int] = {}
        for e in edges:
            label = e.label
            while label:
                low = label & -label  # type: ignore[operator]
                label ^= low  # type: ignore[operator]
                if seen.get(low, e.dst) != e.dst:
                    ev = aut.alphabet.letter_text(low.bit_length() - 1)
                    return (
                        f"state {aut.state_label(q)} has two successors on {ev}: "
                        f"{aut.state_label(seen[low])} and {aut.state_label(e.dst)}"
                    )
                seen[low] = e.dst
    return None


def minimize(dfa: Automaton) -> Automaton:
    """The minimal trim deterministic automaton with the L_m of ``dfa`` (and L = its prefixes).

    Parameters
    ----------
    dfa:
        A deterministic event automaton, possibly partial (a missing transition
        means the event is forbidden).

    Returns
    -------
    Automaton
        Trim (every state reachable and co-reachable), deterministic, with the
        fewest states: two states are merged iff they have the same future
        (Myhill-Nerode).  L_m is kept; L becomes the prefixes of L_m (trimming
        removes blocking states; a ``dfa`` without reachable marked states gives
        one unmarked state).  States are numbered breadth-first from the initial
        state and named after the first state of their class.

    Raises
    ------
    AutomatonError
        If ``dfa`` is not deterministic (the message names the state and event).

    Notes
    -----
    O(m log n) for n states and m transitions (Hopcroft 1971; Valmari & Lehtinen
    2008 for partial transition functions), after an O(n + m) trim.

    Examples
    --------
    >>> from ltlkit.automata.alphabet import Events
    >>> from ltlkit.automata.automaton import Edge
    >>> a = Automaton(alphabet=Events(("a",)), num_states=3, initial=(0,),
    ...               edges=(Edge(0, 1, 1), Edge(1, 1, 2), Edge(2, 1, 1)),
    ...               state_marks=(1, 1, 1), semantics="finite")
    >>> minimize(a).num_states
    1
    """
    require_event_automaton(dfa, "minimize()")
    why = nondeterminism(dfa)
    if why is not None:
        raise AutomatonError(f"minimize() needs a deterministic automaton, but {why}; "
                             "determinize() it first")
    lts = LTS.from_automaton(trim(dfa))
    classes = hopcroft(lts, lts.marked.astype(int))
    return quotient_by(lts, classes, canonical=True)
