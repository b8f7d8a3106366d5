"""Language-preserving reductions of automata: trim, normalise marks, merge bisimilar states.

:func:`reduce_automaton` is what the translator applies to every TGBA and BA:

1. keep the states reachable from an initial state (:func:`reachable_part`);
2. keep the *useful* ones, from which an accepting cycle (ω-words) or a marked
   state (finite words) can be reached (:func:`useful_part`);
3. merge states that are bisimilar with marks respected (:func:`bisimulation_quotient`);
4. normalise the marks that never matter — all sets on edges between SCCs, none
   inside non-accepting SCCs — so that more states look alike, and merge again;
5. drop acceptance sets implied by another one (:func:`drop_redundant_sets`);
6. join edges with the same source, target and marks into one label.
"""

from __future__ import annotations

from collections.abc import Iterable

from ltlkit.automata.automaton import Automaton, Edge, renumber

__all__ = [
    "reachable_part",
    "useful_part",
    "scc_info",
    "normalize_transient_marks",
    "bisimulation_quotient",
    "drop_redundant_sets",
    "merge_parallel_edges",
    "reduce_automaton",
]


def reachable_part(aut: Automaton) -> Automaton:
    """The states reachable from the initial states (in BFS order from them)."""
    order: list[int] = []
    seen: set[int] = set()
    for q in aut.initial:
        if q not in seen:
            seen.add(q)
            order.append(q)
    k = 0
    while k < len(order):
        for e in aut.out[order[k]]:
            if e.dst not in seen:
                seen.add(e.dst)
                order.append(e.dst)
        k += 1
    if len(order) == aut.num_states and order == list(range(aut.num_states)):
        return aut
    return renumber(aut, order)


def scc_info(aut: Automaton) -> tuple[list[int], list[bool]]:
    """``(scc_of_state, accepting_scc)``: SCC index of each state and whether that SCC
    holds a cycle visiting every acceptance set (finite words: a marked state)."""
    comps = aut.sccs()  # without networkx: the translator's hot path
    scc_of = [0] * aut.num_states
    for i, comp in enumerate(comps):
        for q in comp:
            scc_of[q] = i
    want = (1 << aut.num_sets) - 1
    got = [0] * len(comps)
    cyclic = [False] * len(comps)
    for e in aut.edges:
        c = scc_of[e.src]
        if scc_of[e.dst] == c:
            cyclic[c] = True
            got[c] |= e.marks | aut.state_marks[e.src]
    if aut.semantics == "finite":
        accepting = [False] * len(comps)
        for q, m in enumerate(aut.state_marks):
            if m & 1:
                accepting[scc_of[q]] = True
        return scc_of, accepting
    return scc_of, [cyclic[c] and got[c] & want == want for c in range(len(comps))]


def useful_part(aut: Automaton) -> Automaton:
    """The states from which some word can still be accepted.

    When no state is useful the result keeps one initial state without edges, so
    that the automaton of ``false`` has a state, as in HOA and Spot.
    """
    scc_of, accepting = scc_info(aut)
    good = {q for q in range(aut.num_states) if accepting[scc_of[q]]}
    if not good:
        init = aut.initial[:1]
        return aut.replace(
            num_states=len(init),
            initial=tuple(range(len(init))),
            edges=(),
            state_marks=tuple(0 for _ in init),
            state_names=tuple(aut.state_label(q) for q in init) if aut.state_names else None,
        )
    preds: list[list[int]] = [[] for _ in range(aut.num_states)]
    for e in aut.edges:
        preds[e.dst].append(e.src)
    useful: set[int] = set(good)
    stack = list(good)
    while stack:  # one backward search from all the good states at once
        for p in preds[stack.pop()]:
            if p not in useful:
                useful.add(p)
                stack.append(p)
    if len(useful) == aut.num_states:
        return aut
    keep = [q for q in range(aut.num_states) if q in useful]
    return renumber(aut, keep)


def normalize_transient_marks(aut: Automaton) -> Automaton:
    """Normalise marks that cannot matter: all sets on edges between two different
    SCCs (taken at most once), none on edges inside SCCs that are not accepting.

    Only for transition-based automata (no state marks): a state-based automaton
    stays state-based.  A non-accepting SCC stays non-accepting as long as one set
    is left, which :func:`drop_redundant_sets` ensures.
    """
    if aut.semantics != "omega" or aut.num_sets == 0 or any(aut.state_marks):
        return aut
    scc_of, accepting = scc_info(aut)
    full = (1 << aut.num_sets) - 1

    def marks(e: Edge) -> int:
        c = scc_of[e.src]
        if scc_of[e.dst] != c:
            return full
        return e.marks if accepting[c] else 0

    edges = tuple(e if marks(e) == e.marks else e._replace(marks=marks(e)) for e in aut.edges)
    return aut.replace(edges=edges)


def merge_parallel_edges(aut: Automaton) -> Automaton:
    """One edge per (source, target, marks), its label the union of theirs."""
    joined: dict[tuple[int, int, int], int] = {}
    for e in aut.edges:
        key = (e.src, e.dst, e.marks)
        joined[key] = joined.get(key, 0) | e.label
    if len(joined) == len(aut.edges):
        return aut
    edges = tuple(Edge(s, label, d, m) for (s, d, m), label in joined.items())
    return aut.replace(edges=edges)


def bisimulation_classes(aut: Automaton, initial: Iterable[int] | None = None) -> list[int]:
    """The coarsest partition into classes of states with the same marks whose edges
    reach the same classes with the same labels and marks (naive signature refinement).

    Labels are compared as unions per (target class, marks), so two states whose
    edges cover the same letters towards the same classes are merged even when the
    edges are split differently.  Returns the class of each state, numbered in order
    of first state.
    """
    block = list(initial) if initial is not None else list(aut.state_marks)
    count = len(set(block))
    while True:
        sigs: dict[tuple[object, ...], int] = {}
        new = []
        for q in range(aut.num_states):
            grouped: dict[tuple[int, int], int] = {}
            for e in aut.out[q]:
                key = (block[e.dst], e.marks)
                grouped[key] = grouped.get(key, 0) | e.label
            sig = (block[q], frozenset(grouped.items()))
            new.append(sigs.setdefault(sig, len(sigs)))
        if len(sigs) == count:
            return new
        block, count = new, len(sigs)


def bisimulation_quotient(aut: Automaton) -> Automaton:
    """The quotient by :func:`bisimulation_classes` (language preserving)."""
    cls = bisimulation_classes(aut)
    n = max(cls, default=-1) + 1
    if n == aut.num_states:
        return aut
    rep = [-1] * n
    for q, c in enumerate(cls):
        if rep[c] < 0:
            rep[c] = q
    edges: dict[tuple[int, int, int], int] = {}
    for e in aut.edges:
        if rep[cls[e.src]] != e.src:
            continue
        key = (cls[e.src], cls[e.dst], e.marks)
        edges[key] = edges.get(key, 0) | e.label
    return aut.replace(
        num_states=n,
        initial=tuple(dict.fromkeys(cls[q] for q in aut.initial)),
        edges=tuple(Edge(s, label, d, m) for (s, d, m), label in edges.items()),
        state_marks=tuple(aut.state_marks[rep[c]] for c in range(n)),
        state_names=tuple(aut.state_label(rep[c]) for c in range(n)) if aut.state_names else None,
    )


def drop_redundant_sets(aut: Automaton) -> Automaton:
    """Remove acceptance sets implied by others.

    Only the edges inside SCCs matter for acceptance.  Set ``i`` is redundant when
    its cyclic edges include those of another kept set ``j`` (visiting ``j``
    infinitely often visits ``i``), or when it holds every cyclic edge.
    """
    if aut.semantics != "omega" or aut.num_sets == 0 or any(aut.state_marks):
        return aut
    scc_of, _ = scc_info(aut)
    cyclic = [i for i, e in enumerate(aut.edges) if scc_of[e.src] == scc_of[e.dst]]
    members = []
    for s in range(aut.num_sets):
        bit = 1 << s
        members.append(
            frozenset(
                i for i in cyclic if (aut.edges[i].marks | aut.state_marks[aut.edges[i].src]) & bit
            )
        )
    all_cyclic = frozenset(cyclic)
    keep: list[int] = []
    for s in range(aut.num_sets):
        if members[s] == all_cyclic:
            continue
        if any(members[s] >= members[j] for j in keep):
            continue
        keep = [j for j in keep if not members[j] >= members[s]]
        keep.append(s)
    keep.sort()
    if len(keep) == aut.num_sets:
        return aut

    def project(m: int) -> int:
        out = 0
        for new, old in enumerate(keep):
            if m >> old & 1:
                out |= 1 << new
        return out

    return aut.replace(
        num_sets=len(keep),
        edges=tuple(e._replace(marks=project(e.marks)) for e in aut.edges),
        state_marks=tuple(project(m) for m in aut.state_marks),
    )


def reduce_automaton(aut: Automaton, *, keep_acceptance: bool = False) -> Automaton:
    """Apply the reductions of this module until the automaton stops shrinking.

    ``keep_acceptance`` keeps the acceptance sets as they are (a BA stays a BA with
    one set even when every cycle is accepting).
    """
    while True:
        before = (aut.num_states, len(aut.edges), aut.num_sets)
        aut = useful_part(reachable_part(aut))
        # Merge before and after normalising transient marks: an initial state may be
        # bisimilar to a cyclic one only while its edges keep their own marks.
        aut = merge_parallel_edges(bisimulation_quotient(aut))
        aut = normalize_transient_marks(aut)
        aut = merge_parallel_edges(bisimulation_quotient(aut))
        if not keep_acceptance:
            aut = drop_redundant_sets(aut)
        if (aut.num_states, len(aut.edges), aut.num_sets) == before:
            return aut
