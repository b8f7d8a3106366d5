"""Language-preserving reductions of automata: trim, normalise marks, merge bisimilar states.

:func:`reduce_automaton` is what the translator applies to every TGBA and BA:

1. keep the states reachable from an initial state and, of those, the *useful*
   ones, from which an accepting cycle (ω-words) or a marked state (finite words)
   can be reached (:func:`~ltlkit.automata.trim.trim`);
3. merge states that are bisimilar with marks respected
   (:func:`~ltlkit.automata.bisimulation.quotient`);
4. normalise the marks that never matter — all sets on edges between SCCs, none
   inside non-accepting SCCs — so that more states look alike, and merge again;
5. drop acceptance sets implied by another one (:func:`drop_redundant_sets`);
6. join edges with the same source, target and marks into one label.
"""

from __future__ import annotations

from typing import Literal

from ltlkit.automata.alphabet import Label
from ltlkit.automata.automaton import Automaton, Edge, new_edge
from ltlkit.automata.bisimulation import JOINED, REDUCED, quotient
from ltlkit.automata.trim import TRIMMED, scc_info, trim

__all__ = [
    "normalize_transient_marks",
    "drop_redundant_sets",
    "renumber_sets_per_scc",
    "implied_sets_per_scc",
    "merge_parallel_edges",
    "reduce_automaton",
]


def normalize_transient_marks(
    aut: Automaton, *, transient: Literal["all", "none"] = "all"
) -> Automaton:
    """Normalise marks that cannot matter: all sets (or none, ``transient="none"``) on
    edges between two different SCCs (taken at most once), none on edges inside SCCs
    that are not accepting.

    Only for transition-based automata (no state marks): a state-based automaton
    stays state-based.  A non-accepting SCC stays non-accepting as long as one set
    is left, which :func:`drop_redundant_sets` ensures.
    """
    if aut.semantics != "omega" or aut.num_sets == 0 or any(aut.state_marks):
        return aut
    scc_of, accepting = scc_info(aut)
    full = (1 << aut.num_sets) - 1 if transient == "all" else 0

    edges = []
    changed = False
    for e in aut.edges:
        src, label, dst, marks = e
        c = scc_of[src]
        normal = full if scc_of[dst] != c else marks if accepting[c] else 0
        if normal != marks:
            e = new_edge((src, label, dst, normal))
            changed = True
        edges.append(e)
    if not changed:
        return aut
    return _same_sccs(aut, aut.replace_unchecked(edges=tuple(edges)))


def _keeping(aut: Automaton, changed: Automaton, facts: tuple[str, ...]) -> Automaton:
    """``changed`` with those of ``aut``'s memo ``facts`` that it has (they still hold)."""
    for fact in facts:
        if fact in aut.memo:
            changed.memo[fact] = aut.memo[fact]
    return changed


#: The cached views of an automaton that its edges' marks do not change.
_MARK_FREE_VIEWS = ("is_deterministic", "targets")


def _same_sccs(aut: Automaton, changed: Automaton) -> Automaton:
    """``changed`` (``aut`` with other marks, its SCCs and their acceptance the same)
    with the facts of ``aut`` that still hold: its SCC information, being trimmed, and
    the views that marks do not change (determinism, the targets of each state)."""
    views = aut.__dict__
    for view in _MARK_FREE_VIEWS:
        if view in views:
            changed.__dict__[view] = views[view]
    return _keeping(aut, changed, ("scc_info", TRIMMED))


def merge_parallel_edges(aut: Automaton) -> Automaton:
    """One edge per (source, target, marks), its label the union of theirs."""
    if not aut.edges or aut.memo.get(JOINED):
        return aut
    srcs, _, dsts, marks = zip(*aut.edges, strict=True)
    if len(set(zip(srcs, dsts, marks, strict=True))) == len(aut.edges):
        aut.memo[JOINED] = True
        return aut  # no two edges to join (the usual case, checked in C)
    disj = aut.alphabet.disj
    joined: dict[tuple[int, int, int], Label] = {}
    for src, label, dst, m in aut.edges:
        key = (src, dst, m)
        found = joined.get(key)
        joined[key] = label if found is None else disj(found, label)
    edges = tuple(new_edge((s, label, d, m)) for (s, d, m), label in joined.items())
    # The same graph, and the same signature of each state: these facts still hold.
    merged = _keeping(aut, aut.replace_unchecked(edges=edges), ("scc_info", REDUCED, TRIMMED))
    merged.memo[JOINED] = True
    return merged


def drop_redundant_sets(aut: Automaton) -> Automaton:
    """Remove acceptance sets implied by others.

    Only the edges inside SCCs matter for acceptance.  Set ``i`` is redundant when
    its cyclic edges include those of another kept set ``j`` (visiting ``j``
    infinitely often visits ``i``), or when it holds every cyclic edge.
    """
    if aut.semantics != "omega" or aut.num_sets == 0 or any(aut.state_marks):
        return aut
    scc_of, _ = scc_info(aut)
    # members[s]: the cyclic edges in set s, a bitset over the cyclic edges in order.
    members = [0] * aut.num_sets
    count = 0
    for src, _, dst, marks in aut.edges:
        if scc_of[src] == scc_of[dst]:
            edge = 1 << count
            count += 1
            while marks:
                low = marks & -marks
                marks ^= low
                members[low.bit_length() - 1] |= edge
    all_cyclic = (1 << count) - 1
    keep: list[int] = []
    for s in range(aut.num_sets):
        ms = members[s]
        if ms == all_cyclic:
            continue
        if any(ms & members[j] == members[j] for j in keep):  # ms holds a kept set
            continue
        keep = [j for j in keep if members[j] & ms != ms]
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

    # A dropped set is implied by a kept one or on every cycle: every SCC accepts as before.
    return _same_sccs(
        aut,
        aut.replace_unchecked(
            num_sets=len(keep),
            edges=tuple(Edge(e.src, e.label, e.dst, project(e.marks)) for e in aut.edges),
            state_marks=tuple(project(m) for m in aut.state_marks),
        ),
    )


def implied_sets_per_scc(aut: Automaton) -> dict[int, int]:
    """For each accepting SCC (with inner edges), the mask of the sets that need no
    visit of their own there: set ``i`` when the inner edges of another set ``j``
    all carry ``i`` (visiting ``j`` infinitely often visits ``i``; of sets on the
    same edges the first is kept), a set on every inner edge among them.  Spot's
    ``acc_cond::useless`` computes the same per SCC.  Marks of states count on their
    edges."""
    k = aut.num_sets
    scc_of, accepting = scc_info(aut)
    on: dict[int, list[int]] = {}  # accepting SCC -> per set, its inner edges as a bitset
    for n, e in enumerate(aut.edges):
        c = scc_of[e.src]
        if accepting[c] and scc_of[e.dst] == c:
            per_set = on.setdefault(c, [0] * k)
            marks = aut.visited_sets(e)
            for i in range(k):
                if marks >> i & 1:
                    per_set[i] |= 1 << n
    implied: dict[int, int] = {}
    for c, per_set in on.items():
        mask = 0
        for i, mine in enumerate(per_set):
            for j, other in enumerate(per_set):
                if j != i and other & ~mine == 0 and (other != mine or j < i):
                    mask |= 1 << i  # j visited infinitely often visits i as often
                    break
        implied[c] = mask
    return implied


def renumber_sets_per_scc(aut: Automaton) -> Automaton:
    """Each accepting SCC's own sets, renumbered from 0: in each accepting SCC, the
    sets implied by another set of that SCC are dropped, the others numbered in
    order, and the numbers it does not need put on every inner edge; the automaton
    then needs only as many sets as the most demanding SCC (as Spot's
    ``scc_filter`` does with ``remove_all_useless``).  An accepting run stays in one
    SCC in the end, where the acceptance is the same.  Transition-based only."""
    if aut.semantics != "omega" or aut.num_sets < 2 or any(aut.state_marks):
        return aut
    scc_of, _ = scc_info(aut)
    useful = {
        c: [x for x in range(aut.num_sets) if not mask >> x & 1]
        for c, mask in implied_sets_per_scc(aut).items()
    }
    count = max((len(u) for u in useful.values()), default=0)
    if count in (0, aut.num_sets):
        return aut
    full = (1 << count) - 1
    maps: dict[int, tuple[list[int], int]] = {
        c: (u, full & ~((1 << len(u)) - 1)) for c, u in useful.items()
    }
    edges = []
    for src, label, dst, marks in aut.edges:
        c = scc_of[src]
        if c != scc_of[dst]:
            new = full
        elif c in maps:
            sets, filler = maps[c]
            new = filler
            for i, x in enumerate(sets):
                if marks >> x & 1:
                    new |= 1 << i
        else:
            new = 0
        edges.append(new_edge((src, label, dst, new)))
    return _same_sccs(aut, aut.replace_unchecked(num_sets=count, edges=tuple(edges)))


def reduce_automaton(aut: Automaton, *, keep_acceptance: bool = False) -> Automaton:
    """Apply the reductions of this module until the automaton stops shrinking.

    ``keep_acceptance`` keeps the acceptance sets as they are (a BA stays a BA with
    one set even when every cycle is accepting).
    """
    while True:
        before = (aut.num_states, len(aut.edges), aut.num_sets)
        aut = trim(aut)
        # Merge before and after normalising transient marks: an initial state may be
        # bisimilar to a cyclic one only while its edges keep their own marks.
        aut = merge_parallel_edges(quotient(aut))
        aut = normalize_transient_marks(aut)
        aut = merge_parallel_edges(quotient(aut))
        if not keep_acceptance:
            aut = drop_redundant_sets(aut)
        if (aut.num_states, len(aut.edges), aut.num_sets) == before:
            return aut
