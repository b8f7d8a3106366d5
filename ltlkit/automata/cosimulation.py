"""Backward direct simulation (cosimulation): merge states that co-simulate each other.

``q`` *co-simulates* ``p`` when ``q`` is initial if ``p`` is, carries at least
the state marks of ``p``, and every edge ``p' --a, M--> p`` into ``p`` is matched
by edges ``q' --a, M'--> q`` into ``q`` with ``M ⊆ M'`` and ``q'`` co-simulating
``p'``: the direct simulation of the reversed automaton, initial states marked.
States that co-simulate each other can be merged without changing the language
(Somenzi & Bloem, *Efficient Büchi automata from LTL formulae*, CAV 2000,
"reverse simulation"; Clemente & Mayr, LMCS 2019, backward direct simulation;
Spot alternates it with forward simulation).  Only the quotient is used: pruning
edges with a backward simulation is not sound on its own.
"""

from __future__ import annotations

from ltlkit.automata.alphabet import Label
from ltlkit.automata.automaton import Automaton, new_edge
from ltlkit.automata.reduce import reduce_automaton
from ltlkit.automata.simulation import (
    MAX_SIMULATION_STATES,
    direct_simulation,
    mutual_classes,
    simulation_reduce,
)
from ltlkit.automata.stable import StableShapes

__all__ = ["cosimulation", "cosimulation_quotient", "iterated_simulations", "STABLE"]


def cosimulation(aut: Automaton) -> list[int]:
    """For each state ``p`` the bitset of the states that co-simulate it."""
    flag = 1 << aut.num_sets
    init = set(aut.initial)
    reverse = aut.replace_unchecked(
        initial=tuple(range(min(1, aut.num_states))),
        edges=tuple(new_edge((dst, label, src, marks)) for src, label, dst, marks in aut.edges),
        num_sets=aut.num_sets + 1,
        state_marks=tuple(
            m | (flag if q in init else 0) for q, m in enumerate(aut.state_marks)
        ),
        state_names=None,
    )
    return direct_simulation(reverse)


def cosimulation_quotient(aut: Automaton) -> Automaton:
    """The quotient of ``aut`` by mutual cosimulation (every member's edges kept)."""
    if aut.semantics != "omega" or aut.num_states < 2:
        return aut
    if aut.is_deterministic:
        # Each reachable state is reached by one run per word, so two reachable
        # states never co-simulate each other: nothing to merge (property-tested).
        return aut
    n = aut.num_states
    if not _may_merge(aut):
        return aut
    cls, reps = mutual_classes(cosimulation(aut))
    if len(reps) == n:
        return aut
    sigma = aut.alphabet
    grouped: dict[tuple[int, int, int], Label] = {}
    disj = sigma.disj
    for src, label, dst, marks in aut.edges:
        key = (cls[src], cls[dst], marks)
        found = grouped.get(key)
        grouped[key] = label if found is None else disj(found, label)
    return aut.replace_unchecked(
        num_states=len(reps),
        initial=tuple(dict.fromkeys(cls[q] for q in aut.initial)),
        edges=tuple(new_edge((s, label, d, m)) for (s, d, m), label in grouped.items()),
        state_marks=tuple(aut.state_marks[p] for p in reps),
        state_names=tuple(aut.state_label(p) for p in reps) if aut.state_names else None,
    )


def _may_merge(aut: Automaton) -> bool:
    """Can two states co-simulate each other?  Only if they agree on being initial,
    on their state marks and on the letters of the edges into them (the first
    approximation of the fixpoint, which mutual cosimulation needs both ways)."""
    sigma = aut.alphabet
    into: list[Label] = [sigma.false] * aut.num_states
    for e in aut.edges:
        into[e.dst] = sigma.disj(into[e.dst], e.label)
    init = set(aut.initial)
    keys = {(q in init, aut.state_marks[q], into[q]) for q in range(aut.num_states)}
    return len(keys) < aut.num_states


#: The automata, by structure, that :func:`iterated_simulations` returned unchanged.
STABLE = StableShapes()


def iterated_simulations(aut: Automaton, *, keep_acceptance: bool = False) -> Automaton:
    """Forward (:func:`~ltlkit.automata.simulation.simulation_reduce`) and backward reductions in
    turn, each followed by :func:`~ltlkit.automata.reduce.reduce_automaton`, until stable.

    An automaton equal in structure to one that both reductions left unchanged before
    is returned at once (:mod:`ltlkit.automata.stable`, property-tested)."""
    if STABLE.knows(aut, keep_acceptance):
        return aut
    while True:
        before = (aut.num_states, len(aut.edges), aut.num_sets)
        start = aut
        aut = simulation_reduce(aut, keep_acceptance=keep_acceptance)
        if aut.num_states > MAX_SIMULATION_STATES:
            return aut
        merged = cosimulation_quotient(aut)
        if merged is aut:
            if aut is start:  # neither reduction changed it: iterated_simulations returns it
                STABLE.remember(aut, keep_acceptance)
            return aut  # simulation_reduce is already stable
        aut = reduce_automaton(merged, keep_acceptance=keep_acceptance)
        if (aut.num_states, len(aut.edges), aut.num_sets) == before:
            return aut

