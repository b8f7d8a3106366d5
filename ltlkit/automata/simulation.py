"""Direct simulation: merge simulation-equivalent states and prune dominated edges.

A state ``q`` *directly simulates* ``p`` (``p ≤ q``) when ``q`` carries at least
the state marks of ``p`` and every edge ``p --a, M--> p'`` is matched, letter by
letter, by edges ``q --a, M'--> q'`` with ``M ⊆ M'`` and ``p' ≤ q'`` (marks of an
edge include its source's state marks).  The relation is the greatest fixpoint
of that condition (Dill, Hu & Wong-Toi 1991; for transition-based generalized
Büchi automata as in Somenzi & Bloem, *Efficient Büchi automata from LTL
formulae*, CAV 2000, and Spot's iterated simulation, Babiak et al., TACAS 2013).

Two reductions follow, both language preserving for direct simulation:

* states that simulate each other are merged (the quotient keeps every edge of
  every member);
* on each letter an edge is dropped when another edge of the same state goes to
  a state that strictly simulates its target with at least its marks, or to the
  same target with strictly more marks ("little brothers", Somenzi & Bloem §4;
  Clemente & Mayr, *Efficient reduction of nondeterministic automata with
  application to language inclusion testing*, LMCS 2019, pruning with the
  strict direct simulation on targets).

A third step, in :mod:`ltlkit.automata.transient`, merges a transient state into a
state of a cycle that simulates it and that it simulates with the marks of its first
step aside, when that state does not reach it (Spot merges trivial SCCs the same
way).

:func:`simulation_reduce` applies them, trims, and iterates until nothing changes.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Sequence

from ltlkit.automata.alphabet import Label, bits
from ltlkit.automata.automaton import Automaton, Edge, new_edge
from ltlkit.automata.bisimulation import MAX_SIGNATURE_BITS, mark_width, quotient
from ltlkit.automata.reduce import normalize_transient_marks, reduce_automaton
from ltlkit.automata.transient import may_merge_transient, merge_transient_state

__all__ = [
    "class_relation",
    "direct_simulation",
    "mutual_classes",
    "simulation_quotient",
    "simulation_reduce",
]

#: Automata larger than this are left alone (the fixpoint is quadratic in states).
MAX_SIMULATION_STATES = 400


def direct_simulation(aut: Automaton) -> list[int]:
    """For each state ``p`` the bitset of the states ``q`` with ``p ≤ q``.

    By signatures (:func:`_signature_simulation`) when the labels are bitsets and a
    signature fits in :data:`MAX_SIGNATURE_BITS` bits, else by a worklist of pairs
    (:func:`_worklist_simulation`); the two give the same relation (property-tested).
    """
    sigma = aut.alphabet
    if sigma.symbolic:
        return _worklist_simulation(aut)
    bits_needed = aut.num_states * (1 << mark_width(aut)) * sigma.num_letters
    if bits_needed > MAX_SIGNATURE_BITS:
        return _worklist_simulation(aut)
    return _signature_simulation(aut)


def _first_approximation(aut: Automaton, enabled: Sequence[Label]) -> list[int]:
    """``q`` above ``p`` when it has at least ``p``'s state marks and letters
    (``enabled``).  States are grouped by the two, so the check runs once per pair
    of groups."""
    sigma = aut.alphabet
    sm = aut.state_marks
    groups: dict[tuple[int, Label], int] = {}
    for p in range(aut.num_states):
        key = (sm[p], enabled[p])
        groups[key] = groups.get(key, 0) | 1 << p
    sim = [0] * aut.num_states
    for (marks, letters), members in groups.items():
        above = 0
        for (marks2, letters2), members2 in groups.items():
            if marks & ~marks2 == 0 and sigma.implies(letters, letters2):
                above |= members2
        for p in bits(members):
            sim[p] = above
    return sim


def _submask_shifts(marks: int, width: int) -> tuple[int, ...]:
    """``s * width`` for every subset ``s`` of ``marks`` (the empty one included)."""
    shifts = []
    s = marks
    while True:
        shifts.append(s * width)
        if s == 0:
            return tuple(shifts)
        s = (s - 1) & marks


def _signature_simulation(aut: Automaton) -> list[int]:
    """:func:`direct_simulation` on bitset labels, by signatures of big integers.

    With ``K = 2**sets`` (:func:`~.bisimulation.mark_width`) and ``L`` letters, bit
    ``(r*K + S)*L + a`` of the
    signature of ``q`` says: ``q`` has an edge on letter ``a``, with at least the
    marks ``S``, to a state that simulates ``r``.  The requirement of ``p`` has bit
    ``(d*K + M)*L + a`` for each of its edges ``(a, M, d)``.  Then ``q`` still
    simulates ``p`` iff the requirement of ``p`` lies within the signature of ``q``:
    one integer operation per pair.  Only the signatures of the predecessors of a
    state that lost a simulated state are computed again, until nothing changes.
    """
    n = aut.num_states
    sm = aut.state_marks
    width = aut.alphabet.num_letters
    stride = (1 << mark_width(aut)) * width  # the bits of one state's block
    # For each state, its edges (label, target) grouped by the sets they visit (as shifts).
    out: list[dict[tuple[int, ...], list[tuple[Label, int]]]] = [{} for _ in range(n)]
    enabled = [0] * n
    req = [0] * n
    preds = [0] * n
    shifts_of: dict[int, tuple[int, ...]] = {}
    for src, label, dst, marks in aut.edges:
        m = marks | sm[src]
        shifts = shifts_of.get(m)
        if shifts is None:
            shifts = shifts_of[m] = _submask_shifts(m, width)
        group = out[src].get(shifts)
        if group is None:
            out[src][shifts] = [(label, dst)]
        else:
            group.append((label, dst))
        enabled[src] |= label  # type: ignore[operator]
        req[src] |= label << (dst * stride + m * width)  # type: ignore[operator]
        preds[dst] |= 1 << src
    groups = [tuple(o.items()) for o in out]
    sim, spread = _first_approximation_spread(aut, enabled, stride)
    missing = [0] * n  # missing[q]: the complement of q's signature
    dirty = (1 << n) - 1  # the states whose signature is computed again
    while True:
        x = dirty
        while x:
            low = x & -x
            x ^= low
            q = low.bit_length() - 1
            s = 0
            for shifts, edges in groups[q]:  # the edges visiting the same sets
                block = 0
                for label, d in edges:
                    # the label copied into the block of each r
                    block |= label * spread[d]  # type: ignore[operator]
                for shift in shifts:
                    s |= block << shift
            missing[q] = ~s
        changed = 0
        for p in range(n):
            x = sim[p] & dirty & ~(1 << p)
            if not x:
                continue
            need = req[p]
            lost = 0
            one = 1 << (p * stride)
            while x:
                low = x & -x
                x ^= low
                q = low.bit_length() - 1
                if need & missing[q]:  # q no longer simulates p
                    lost |= low
                    spread[q] ^= one
            if lost:
                sim[p] ^= lost
                changed |= lost
        if not changed:
            return sim
        dirty = 0
        while changed:
            low = changed & -changed
            changed ^= low
            dirty |= preds[low.bit_length() - 1]


def _first_approximation_spread(
    aut: Automaton, enabled: Sequence[int], stride: int
) -> tuple[list[int], list[int]]:
    """:func:`_first_approximation` on bitset labels, and with it ``spread``: for each
    state ``d``, bit ``r * stride`` for each state ``r`` that ``d`` simulates there
    (built once per group of states rather than once per pair)."""
    n = aut.num_states
    sm = aut.state_marks
    groups: dict[tuple[int, int], int] = {}
    for p in range(n):
        key = (sm[p], enabled[p])
        groups[key] = groups.get(key, 0) | 1 << p
    items = list(groups.items())
    sim = [0] * n
    spread = [0] * n
    for (marks, letters), members in items:
        above = 0
        for (marks2, letters2), members2 in items:
            if marks & ~marks2 == 0 and letters & ~letters2 == 0:
                above |= members2
        block = 0
        x = members
        while x:
            low = x & -x
            x ^= low
            r = low.bit_length() - 1
            sim[r] = above
            block |= 1 << (r * stride)
        x = above
        while x:
            low = x & -x
            x ^= low
            spread[low.bit_length() - 1] |= block
    return sim, spread


def _worklist_simulation(aut: Automaton) -> list[int]:
    """:func:`direct_simulation` for any label algebra: a pair is checked again only
    when a pair of successors of its two states has just been removed (the usual
    worklist refinement of the greatest fixpoint)."""
    n = aut.num_states
    sm = aut.state_marks
    sigma = aut.alphabet
    disj = sigma.disj
    out = [[(e.label, e.marks | sm[e.src], e.dst) for e in aut.out[p]] for p in range(n)]
    preds: list[set[int]] = [set() for _ in range(n)]
    for e in aut.edges:
        preds[e.dst].add(e.src)
    enabled = [sigma.disj_all(label for label, _, _ in out[p]) for p in range(n)]
    sim = _first_approximation(aut, enabled)

    false = sigma.false
    work = deque((p, q) for p in range(n) for q in range(n) if q != p and sim[p] >> q & 1)
    queued = [sim[p] & ~(1 << p) for p in range(n)]
    while work:
        p, q = work.popleft()
        queued[p] &= ~(1 << q)
        out_q = out[q]
        for label, marks, dst in out[p]:  # is every edge of p matched by edges of q?
            better = sim[dst]
            cover = false
            for label2, marks2, dst2 in out_q:
                if better >> dst2 & 1 and not marks & ~marks2:
                    cover = disj(cover, label2)
            if disj(label, cover) != cover:  # some letter of label is not covered
                break
        else:
            continue
        sim[p] &= ~(1 << q)
        for p2 in preds[p]:
            for q2 in preds[q]:
                if p2 != q2 and sim[p2] >> q2 & 1 and not queued[p2] >> q2 & 1:
                    queued[p2] |= 1 << q2
                    work.append((p2, q2))
    return sim


def mutual_classes(sim: list[int]) -> tuple[list[int], list[int]]:
    """The classes of mutual simulation (``p`` and ``q`` simulate each other) of a
    preorder given as bitsets (``sim[p] >> q & 1``: ``q`` simulates ``p``):
    ``(class of each state, the smallest member of each class)``."""
    n = len(sim)
    cls = [-1] * n
    reps: list[int] = []
    for p in range(n):
        if cls[p] >= 0:
            continue
        cls[p] = len(reps)
        for q in bits(sim[p] >> (p + 1) << (p + 1)):  # the states above p after it
            if cls[q] < 0 and sim[q] >> p & 1:
                cls[q] = len(reps)
        reps.append(p)
    return cls, reps


def class_relation(sim: list[int], cls: list[int], reps: list[int]) -> list[int]:
    """The preorder ``sim`` between the classes of :func:`mutual_classes` (``cls``,
    ``reps``), as bitsets of classes: the members of a class are related to the
    same states, so its smallest member speaks for it."""
    above = [0] * len(reps)
    for c, p in enumerate(reps):
        for q in bits(sim[p]):
            above[c] |= 1 << cls[q]
    return above


def simulation_quotient(aut: Automaton) -> Automaton:
    """Merge mutually simulating states and prune dominated edges (one round)."""
    return _simulation_quotient(aut)[0]


def _simulation_quotient(aut: Automaton) -> tuple[Automaton, list[int]]:
    """:func:`simulation_quotient`, and the relation of ``aut`` it was taken with."""
    sim = direct_simulation(aut)
    n = aut.num_states
    cls, reps = mutual_classes(sim)
    k = len(reps)
    # The simulation between classes (members of a class simulate the same states).
    above = sim if k == n else class_relation(sim, cls, reps)  # (k == n: one state each)
    sigma = aut.alphabet
    disj = sigma.disj
    sm = aut.state_marks
    grouped: dict[tuple[int, int, int], Label] = {}
    for src, label, dst, marks in aut.edges:
        key = (cls[src], cls[dst], marks | sm[src])
        found = grouped.get(key)
        grouped[key] = label if found is None else disj(found, label)
    by_src: list[list[tuple[Label, int, int]]] = [[] for _ in range(k)]
    for (s, d, m), label in grouped.items():
        by_src[s].append((label, d, m))
    prune = _prune_bitsets if not sigma.symbolic else _prune_labels
    edges, pruned = prune(aut, by_src, above, [sm[p] for p in reps])
    if k == n and not pruned and len(edges) == len(aut.edges):
        return aut, sim  # nothing merged, nothing pruned
    return aut.replace_unchecked(
        num_states=k,
        initial=tuple(dict.fromkeys(cls[q] for q in aut.initial)),
        edges=tuple(edges),
        state_marks=tuple(aut.state_marks[p] for p in reps),
        state_names=tuple(aut.state_label(p) for p in reps) if aut.state_names else None,
    ), sim


_Rows = list[list[tuple[Label, int, int]]]


def _prune_labels(
    aut: Automaton, by_src: _Rows, above: list[int], marks_of: list[int]
) -> tuple[list[Edge], bool]:
    """The edges of each class once the dominated letters are removed ("little
    brothers"), and whether any letter was; any label algebra."""
    sigma = aut.alphabet
    edges: list[Edge] = []
    pruned = False
    for s, row in enumerate(by_src):
        own = marks_of[s]
        for label, d, m in row:
            if len(row) == 1:
                edges.append(new_edge((s, label, d, m & ~own)))
                continue
            better = above[d]
            for label2, d2, m2 in row:
                if m & ~m2 or not better >> d2 & 1 or (d2 == d and m2 == m):
                    continue
                # (d2, m2) dominates (d, m): d2 simulates d, and the pair differs.
                if sigma.overlaps(label, label2):
                    label = sigma.diff(label, label2)
                    pruned = True
            if not sigma.is_false(label):
                edges.append(new_edge((s, label, d, m & ~own)))
    return edges, pruned


def _prune_bitsets(
    aut: Automaton, by_src: _Rows, above: list[int], marks_of: list[int]
) -> tuple[list[Edge], bool]:
    """:func:`_prune_labels` on bitset labels (the same edges, by integer operations)."""
    edges: list[Edge] = []
    append = edges.append
    pruned = False
    for s, row in enumerate(by_src):
        own = marks_of[s]
        if len(row) == 1:
            label, d, m = row[0]
            append(new_edge((s, label, d, m & ~own)))
            continue
        for label, d, m in row:
            better = above[d]
            for label2, d2, m2 in row:
                if m & ~m2 or not better >> d2 & 1 or (d2 == d and m2 == m):
                    continue
                if label & label2:  # type: ignore[operator]
                    label &= ~label2  # type: ignore[operator]
                    pruned = True
            if label:
                append(new_edge((s, label, d, m & ~own)))
    return edges, pruned


def simulation_reduce(
    aut: Automaton, *, keep_acceptance: bool = False, max_states: int = MAX_SIMULATION_STATES
) -> Automaton:
    """Alternate :func:`simulation_quotient` and :func:`~.reduce.reduce_automaton` while the
    clean-up after a round removes states (a round whose clean-up removed none left
    nothing for another round to find on the 1,000 random formulas and the 94 of the
    families of ``bench/``: 486 rounds spared, the same automata).

    The simulation is computed with no marks on the edges between SCCs (they lie on
    no cycle, so the language is the same): an edge that needs no marks is matched
    by any edge, so a transient state, such as an initial one, is simulated by more
    states and merges more often.  (:func:`~.reduce.reduce_automaton` puts every set
    there instead, which suits bisimulation.)  On the 1,000 random formulas of
    ``bench/`` this gives 12 % fewer TGBA states than computing it with every set.

    When a round leaves the automaton unchanged, a transient state may still go
    into a state of a cycle
    (:func:`~ltlkit.automata.transient.merge_transient_state`), with the round's
    relation; a round whose clean-up removed no state is followed by another when
    the automaton has a transient state and no state marks.
    """
    if aut.semantics != "omega":
        return aut
    while aut.num_states <= max_states:
        normal = normalize_transient_marks(aut, transient="none")
        # On a deterministic automaton each edge can only be matched by the one edge
        # of the other state on each letter, so mutual direct simulation is
        # bisimulation, and no two edges of a state share a letter to prune: the
        # bisimulation quotient is the same result, without the quadratic fixpoint.
        # A transient state may still go into a state of a cycle: the relation is
        # computed for that only when there is one.
        if normal.is_deterministic:
            reduced = quotient(normal)
            if reduced is normal and may_merge_transient(normal):
                reduced = merge_transient_state(normal, direct_simulation(normal))
        else:
            reduced, sim = _simulation_quotient(normal)
            if reduced is normal:
                reduced = merge_transient_state(normal, sim)
        if reduced is normal:
            break
        aut = reduce_automaton(reduced, keep_acceptance=keep_acceptance)
        if aut.num_states == reduced.num_states and not may_merge_transient(aut):
            break
    return aut
