"""Trimming: the reachable states, and of those the useful ones.

One job for both kinds of automata.  A state is *useful* when some word can still
be accepted from it: for an event automaton, when it reaches a marked state
(*co-accessible*, Cassandras & Lafortune, *Introduction to Discrete Event
Systems*, 2nd ed., §2.3.1, "Trim operation"); for an ω-automaton, when it
reaches a cycle visiting every acceptance set.  Trimming keeps the languages
(L_m and the ω-language); for event automata it restricts L to the prefixes of
L_m, which removes blocking.
"""

from __future__ import annotations

from ltlkit.automata.automaton import Automaton, renumber

__all__ = ["reachable_part", "scc_info", "useful_states", "useful_part", "trim", "TRIMMED"]

#: The :attr:`~ltlkit.automata.automaton.Automaton.memo` key of the fact "trim() returns
#: this automaton as it is" (set on what trim returns).
TRIMMED = "trimmed"


def reachable_part(aut: Automaton) -> Automaton:
    """The states reachable from the initial states (in BFS order from them)."""
    order: list[int] = []
    seen: set[int] = set()
    for q in aut.initial:
        if q not in seen:
            seen.add(q)
            order.append(q)
    succ = aut.targets
    k = 0
    while k < len(order):
        for dst in succ[order[k]]:
            if dst not in seen:
                seen.add(dst)
                order.append(dst)
        k += 1
    if len(order) == aut.num_states and order == list(range(aut.num_states)):
        return aut
    return renumber(aut, order)


def scc_info(aut: Automaton) -> tuple[list[int], list[bool]]:
    """``(scc_of_state, accepting_scc)``: SCC index of each state and whether that SCC
    holds a cycle visiting every acceptance set (finite words: a marked state).
    Computed once per automaton (:attr:`Automaton.memo`); the lists are not to be
    changed."""
    found = aut.memo.get("scc_info")
    if found is None:
        found = aut.memo["scc_info"] = _scc_info(aut)
    return found


def _scc_info(aut: Automaton) -> tuple[list[int], list[bool]]:
    comps = aut.sccs()  # without networkx: the translator's hot path
    scc_of = [0] * aut.num_states
    for i, comp in enumerate(comps):
        for q in comp:
            scc_of[q] = i
    want = (1 << aut.num_sets) - 1
    got = [0] * len(comps)
    cyclic = [False] * len(comps)
    sm = aut.state_marks
    for src, _, dst, marks in aut.edges:
        c = scc_of[src]
        if scc_of[dst] == c:
            cyclic[c] = True
            got[c] |= marks | sm[src]  # the sets the edge visits
    if aut.semantics == "finite":
        accepting = [False] * len(comps)
        for q, m in enumerate(aut.state_marks):
            if m & 1:
                accepting[scc_of[q]] = True
        return scc_of, accepting
    return scc_of, [cyclic[c] and got[c] & want == want for c in range(len(comps))]


def useful_states(aut: Automaton) -> list[bool]:
    """For each state, whether some word can still be accepted from it: it reaches a
    cycle visiting every acceptance set (ω-words) or a marked state (finite words).

    One backward search from the accepting SCCs, O(n + m).
    """
    scc_of, accepting = scc_info(aut)
    useful = [accepting[c] for c in scc_of]
    if all(useful):
        return useful
    preds: list[list[int]] = [[] for _ in range(aut.num_states)]
    for src, _, dst, _ in aut.edges:
        preds[dst].append(src)
    stack = [q for q in range(aut.num_states) if useful[q]]
    while stack:
        for p in preds[stack.pop()]:
            if not useful[p]:
                useful[p] = True
                stack.append(p)
    return useful


def useful_part(aut: Automaton) -> Automaton:
    """The sub-automaton on the :func:`useful_states` (in their order).

    When no state is useful the result keeps the first initial state, unmarked and
    without edges, so that the automaton of ``false`` (or of the empty marked
    language) still has a state to print and draw, as in HOA and Spot.  An
    automaton without initial states gives one without states.
    """
    useful = useful_states(aut)
    keep = [q for q in range(aut.num_states) if useful[q]]
    if not keep:
        init = aut.initial[:1]
        return aut.replace_unchecked(
            num_states=len(init),
            initial=tuple(range(len(init))),
            edges=(),
            state_marks=tuple(0 for _ in init),
            state_names=tuple(aut.state_label(q) for q in init) if aut.state_names else None,
        )
    if len(keep) == aut.num_states:
        return aut
    return renumber(aut, keep)


def trim(aut: Automaton) -> Automaton:
    """The reachable and useful part of ``aut`` (states in BFS order from the initial ones).

    For an event automaton: the accessible and co-accessible part.  When no marked
    state (no accepting cycle) is reachable, the result keeps the first initial
    state, unmarked and without edges: its L is {ε} and its L_m is empty, and it
    still has an initial state to draw.  Linear time.

    Examples
    --------
    >>> from ltlkit.automata.alphabet import Events
    >>> from ltlkit.automata.automaton import Edge
    >>> a = Automaton(alphabet=Events(("a", "b")), num_states=4, initial=(0,),
    ...               edges=(Edge(0, 1, 1), Edge(0, 2, 2)), state_marks=(0, 1, 0, 1),
    ...               semantics="finite")
    >>> trim(a).num_states  # state 2 is a dead end, state 3 unreachable
    2
    """
    if aut.memo.get(TRIMMED):
        return aut
    reachable = reachable_part(aut)
    result = useful_part(reachable)
    if result is reachable:  # in BFS order, every state useful: trim() returns it as it is
        result.memo[TRIMMED] = True
    return result
