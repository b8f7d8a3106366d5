"""Backward direct simulation (cosimulation): merge states that co-simulate each
other, and prune the edges whose source another source strictly dominates.

``q`` *co-simulates* ``p`` when ``q`` is initial if ``p`` is, carries at least
the state marks of ``p``, and every edge ``p' --a, M--> p`` into ``p`` is matched
by edges ``q' --a, M'--> q`` into ``q`` with ``M ⊆ M'`` and ``q'`` co-simulating
``p'``: the direct simulation of the reversed automaton, initial states marked.
Two reductions follow (Somenzi & Bloem, *Efficient Büchi automata from LTL
formulae*, CAV 2000, "reverse simulation"; Clemente & Mayr, LMCS 2019, backward
direct simulation; Spot alternates both with forward simulation):

* states that co-simulate each other are merged (the quotient keeps every edge);
* on each letter an edge ``p --a, M--> d`` is dropped when another edge
  ``p' --a, M'--> d`` into the same state has ``M ⊆ M'`` and a source ``p'`` that
  strictly co-simulates ``p`` (Clemente & Mayr's pruning with the pair (strict
  backward direct simulation, identity); docs/translator.md, step 4, says why
  the language stays the same).

The two are applied one after the other, each on the relation of the automaton it
changes; pruning with a backward and a forward relation at once is not sound.
"""

from __future__ import annotations

from ltlkit.automata.alphabet import Label
from ltlkit.automata.automaton import Automaton, new_edge
from ltlkit.automata.reduce import normalize_transient_marks, reduce_automaton
from ltlkit.automata.simulation import (
    MAX_SIMULATION_STATES,
    class_relation,
    direct_simulation,
    mutual_classes,
    simulation_reduce,
)
from ltlkit.automata.stable import StableShapes

__all__ = [
    "cosimulation",
    "cosimulation_quotient",
    "cosimulation_reduce",
    "iterated_simulations",
    "STABLE",
]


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
    return _cosimulation_round(aut, prune=False)


def cosimulation_reduce(aut: Automaton) -> Automaton:
    """The quotient of ``aut`` by mutual cosimulation, then its edges pruned where a
    strictly co-simulating source has an edge to the same state with at least the
    marks (one round; ``aut`` itself when nothing changes)."""
    return _cosimulation_round(aut, prune=True)


def _cosimulation_round(aut: Automaton, *, prune: bool) -> Automaton:
    if aut.semantics != "omega" or aut.num_states < 2:
        return aut
    if aut.is_deterministic:
        # Each reachable state is reached by one run per word, so a reachable state
        # co-simulates no other one: nothing to merge or prune (property-tested).
        return aut
    n = aut.num_states
    may_prune = prune and _may_prune(aut)
    if not may_prune and not _may_merge(aut):
        return aut
    relation = cosimulation(aut)
    cls, reps = mutual_classes(relation)
    k = len(reps)
    if k == n and not may_prune:
        return aut
    sigma = aut.alphabet
    grouped: dict[tuple[int, int, int], Label] = {}
    disj = sigma.disj
    for src, label, dst, marks in aut.edges:
        key = (cls[src], cls[dst], marks)
        found = grouped.get(key)
        grouped[key] = label if found is None else disj(found, label)
    pruned = False
    if may_prune:
        # The relation between classes (members of a class co-simulate the same
        # states): a co-simulation of the quotient, so it prunes the quotient.
        above = relation if k == n else class_relation(relation, cls, reps)
        grouped, pruned = _prune_sources(aut, grouped, above)
    if k == n and not pruned:
        return aut
    return aut.replace_unchecked(
        num_states=k,
        initial=tuple(dict.fromkeys(cls[q] for q in aut.initial)),
        edges=tuple(new_edge((s, label, d, m)) for (s, d, m), label in grouped.items()),
        state_marks=tuple(aut.state_marks[p] for p in reps),
        state_names=tuple(aut.state_label(p) for p in reps) if aut.state_names else None,
    )


def _prune_sources(
    aut: Automaton, grouped: dict[tuple[int, int, int], Label], above: list[int]
) -> tuple[dict[tuple[int, int, int], Label], bool]:
    """The edges ``(source, target, marks): label`` with the letters removed that an
    edge into the same target, with at least the marks, from a source strictly
    above (``above[s]``: the sources co-simulating ``s``), also reads; and whether
    any letter was removed.  Every decision is taken on the edges as given, so an
    edge that loses letters still prunes others with them (the argument of
    docs/translator.md, step 4, needs only the edges of the automaton pruned)."""
    sigma = aut.alphabet
    into: dict[int, list[tuple[int, int, Label]]] = {}
    for (s, d, m), label in grouped.items():
        into.setdefault(d, []).append((s, m, label))
    out: dict[tuple[int, int, int], Label] = {}
    pruned = False
    bitset = not sigma.symbolic
    for d, row in into.items():
        for s, m, label in row:
            if len(row) > 1:
                better = above[s] & ~(1 << s)
                for s2, m2, label2 in row:
                    if s2 == s or m & ~m2 or not better >> s2 & 1:
                        continue
                    if bitset:
                        if label & label2:  # type: ignore[operator]
                            label &= ~label2  # type: ignore[operator]
                            pruned = True
                    elif sigma.overlaps(label, label2):
                        label = sigma.diff(label, label2)
                        pruned = True
                if label == 0 if bitset else sigma.is_false(label):
                    continue
            out[(s, d, m)] = label
    return out, pruned


def _may_prune(aut: Automaton) -> bool:
    """Can an edge be pruned?  Only if two edges into the same state share a letter
    and come from sources ``p``, ``p'`` that pass the first approximation of
    ``p'`` co-simulating ``p``: ``p'`` initial if ``p`` is, with at least its state
    marks and the letters of the edges into it."""
    sigma = aut.alphabet
    overlaps, implies, disj = sigma.overlaps, sigma.implies, sigma.disj
    into: list[Label] = [sigma.false] * aut.num_states
    sources: dict[int, dict[int, Label]] = {}
    for src, label, dst, _ in aut.edges:
        into[dst] = disj(into[dst], label)
        row = sources.setdefault(dst, {})
        found = row.get(src)
        row[src] = label if found is None else disj(found, label)
    init = set(aut.initial)
    sm = aut.state_marks

    def below(p: int, q: int) -> bool:
        return (
            (p not in init or q in init)
            and not sm[p] & ~sm[q]
            and implies(into[p], into[q])
        )

    for row in sources.values():
        if len(row) < 2:
            continue
        items = list(row.items())
        for k, (p, a) in enumerate(items):
            for q, b in items[k + 1 :]:
                if overlaps(a, b) and (below(p, q) or below(q, p)):
                    return True
    return False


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


def iterated_simulations(
    aut: Automaton, *, keep_acceptance: bool = False, max_states: int = MAX_SIMULATION_STATES
) -> Automaton:
    """Forward (:func:`~ltlkit.automata.simulation.simulation_reduce`) and backward reductions in
    turn, each followed by :func:`~ltlkit.automata.reduce.reduce_automaton`, until stable.

    An automaton equal in structure to one that both reductions left unchanged before
    is returned at once (:mod:`ltlkit.automata.stable`, property-tested)."""
    if STABLE.knows(aut, keep_acceptance):
        return aut
    while True:
        before = (aut.num_states, len(aut.edges), aut.num_sets)
        start = aut
        aut = simulation_reduce(aut, keep_acceptance=keep_acceptance, max_states=max_states)
        if aut.num_states > max_states:
            return aut
        merged = cosimulation_reduce(aut)
        # The marks of edges between SCCs do not matter; with none there instead of
        # all (step 3's choice), the relation differs: the smaller result is kept.
        normal = normalize_transient_marks(aut, transient="none")
        if normal is not aut:
            other = cosimulation_reduce(normal)
            if other is not normal and (other.num_states, len(other.edges)) < (
                merged.num_states,
                len(merged.edges),
            ):
                merged = other
        if merged is aut:
            if aut is start:  # neither reduction changed it: iterated_simulations returns it
                STABLE.remember(aut, keep_acceptance)
            return aut  # simulation_reduce is already stable
        aut = reduce_automaton(merged, keep_acceptance=keep_acceptance)
        if (aut.num_states, len(aut.edges), aut.num_sets) == before:
            return aut

