"""Partition refinement on labelled transition arrays: Hopcroft and Valmari.

The engine behind :func:`~ltlkit.automata.minimize.minimize` (deterministic
automata) and :mod:`~ltlkit.automata.bisimulation` (nondeterministic ones):

* :class:`~ltlkit.automata.partition.RefinablePartition` — Valmari & Lehtinen's
  refinable partition (its own module).
* :func:`hopcroft` — Hopcroft's O(m log n) DFA minimisation in the
  formulation of Valmari & Lehtinen for partial transition functions: a second
  refinable partition holds the transitions ("cords", grouped by label and by
  the block of their target), and a cord is used as a splitter once.
* :func:`valmari` — Valmari's O(m log n) coarsest stable partition for
  nondeterministic labelled transition systems (strong bisimulation); per
  (state, compound splitter) counters give Paige and Tarjan's three-way split.
* :func:`signature_round` — one round of naive signature refinement, vectorised
  with numpy; :func:`coarsest_partition` runs a few of them first and hands the
  (already stable with respect to the previous round's splitters) partition to
  :func:`valmari` when they stop making progress.

All functions take integer arrays and return the block of each state; the
loops run over flat machine-integer arrays (``array('q')``), none stores a Python
object per transition.

References
----------
J. Hopcroft, "An n log n algorithm for minimizing states in a finite
automaton", Theory of Machines and Computations, 1971.
R. Paige and R. E. Tarjan, "Three partition refinement algorithms", SIAM J.
Comput. 16(6), 1987.
A. Valmari and P. Lehtinen, "Efficient minimization of DFAs with partial
transition functions", STACS 2008.
A. Valmari, "Simple bisimilarity minimization in O(m log n) time", Fundamenta
Informaticae 105(3), 2010.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from ltlkit.automata.lts import LTS, IntArray
from ltlkit.automata.partition import (
    RefinablePartition,
    by_target,
    canonical_numbering,
    compact_blocks,
    int_array,
)

__all__ = [
    "hopcroft",
    "valmari",
    "signature_round",
    "coarsest_partition",
]


def hopcroft(lts: LTS, block_of: npt.ArrayLike) -> list[int]:
    """The coarsest refinement of ``block_of`` stable for a *deterministic* ``lts``.

    Language equivalence when ``block_of`` separates marked from unmarked states
    (and every state is co-reachable, else missing transitions are a hidden dead
    state).  Requires at most one transition per (state, event).  O(m log n).
    """
    blocks, k = compact_blocks(block_of)
    n, m = lts.num_states, lts.num_transitions
    if m == 0 or n == 0:
        return canonical_numbering(blocks)
    src, event, _, start = by_target(lts)
    tail = int_array(src)
    _, cord_of = np.unique(event, return_inverse=True)
    B = RefinablePartition(blocks, k)
    C = RefinablePartition(cord_of.reshape(-1), int(cord_of.max()) + 1)
    B_elems, B_loc, B_sidx, B_first, B_mid = B.elems, B.loc, B.sidx, B.first, B.mid
    C_elems, C_loc, C_sidx, C_first, C_mid = C.elems, C.loc, C.sidx, C.first, C.mid
    alone = B.alone
    b, c = 1, 0
    while True:
        while b < B.sets:
            touched = []
            for s in B_elems[B_first[b] : B.end[b]]:
                for t in range(start[s], start[s + 1]):
                    if alone[tail[t]]:
                        continue  # its tail can never be split: t is useless as a splitter
                    x = C_sidx[t]
                    i = C_loc[t]
                    j = C_mid[x]
                    C_mid[x] = j + 1
                    u = C_elems[j]
                    C_elems[i] = u
                    C_loc[u] = i
                    C_elems[j] = t
                    C_loc[t] = j
                    if j == C_first[x]:
                        touched.append(x)
            for x in touched:
                C.split(x)
            b += 1
        if c >= C.sets:
            break
        touched = []
        for t in C_elems[C_first[c] : C.end[c]]:
            s = tail[t]
            x = B_sidx[s]
            i = B_loc[s]
            j = B_mid[x]
            B_mid[x] = j + 1
            u = B_elems[j]
            B_elems[i] = u
            B_loc[u] = i
            B_elems[j] = s
            B_loc[s] = j
            if j == B_first[x]:
                touched.append(x)
        for x in touched:
            B.split(x)
        c += 1
    return canonical_numbering(B.sidx)


def signature_round(lts: LTS, blocks: IntArray, num_blocks: int) -> tuple[IntArray, int]:
    """One round of signature refinement: the new block of ``q`` is the pair of its block
    and the set of its ``(event, block of target)``.  Numbered in order of first state."""
    n = lts.num_states
    pair = lts.event * num_blocks + blocks[lts.dst]
    width = len(lts.events) * num_blocks
    if n * width < 2**62:  # one integer key sorts faster than two
        order = np.argsort(lts.src * width + pair)
    else:
        order = np.lexsort((pair, lts.src))
    s_sorted = lts.src[order]
    p_sorted = pair[order]
    if len(p_sorted) > 1:
        keep = np.ones(len(p_sorted), dtype=bool)
        keep[1:] = (s_sorted[1:] != s_sorted[:-1]) | (p_sorted[1:] != p_sorted[:-1])
        s_sorted, p_sorted = s_sorted[keep], p_sorted[keep]
    # Row q of the signature table: [block of q, its sorted pairs...], as bytes.
    offsets = np.searchsorted(s_sorted, np.arange(n + 1))
    table = np.insert(p_sorted, offsets[:-1], blocks)
    ends = (offsets[1:] + np.arange(1, n + 1)) * 8
    starts = np.concatenate(([0], ends[:-1]))
    raw = table.tobytes()
    ids: dict[bytes, int] = {}
    spans = zip(starts.tolist(), ends.tolist(), strict=True)
    new = [ids.setdefault(raw[a:z], len(ids)) for a, z in spans]
    return np.asarray(new, dtype=np.int64), len(ids)


def valmari(
    lts: LTS,
    block_of: npt.ArrayLike,
    *,
    coarser: npt.ArrayLike | None = None,
) -> list[int]:
    """The coarsest refinement of ``block_of`` that is a strong bisimulation of ``lts``.

    Parameters
    ----------
    block_of:
        Initial partition (any integers).
    coarser:
        Optional: a partition that ``block_of`` refines and with respect to whose
        splitters (event, block) it is already stable — e.g. ``block_of`` is one
        :func:`signature_round` of ``coarser``.  The refinement then starts from
        there, processing only the non-largest pieces of each block of ``coarser``.

    Returns
    -------
    list[int]
        The block of each state, numbered in order of first state.

    Notes
    -----
    O(m log n) time (Valmari 2010): each transition enters a newly created, hence
    at most half-sized, cord O(log m) times, and each state a new block O(log n)
    times.
    """
    blocks, k = compact_blocks(block_of)
    n, m = lts.num_states, lts.num_transitions
    if m == 0 or n == 0:
        return canonical_numbering(blocks)
    src, event, dst, start = by_target(lts)
    if coarser is None:
        # Cords: transitions by label; counters: per (state, label); nothing processed.
        key = event
        B = RefinablePartition(blocks, k)
        b = 1
        c = 0
    else:
        outer, k0 = compact_blocks(coarser)
        # Blocks: the largest piece of each coarser block gets a low number and is
        # never used as a splitter; the other pieces are the pending splitters.
        sizes = np.bincount(blocks, minlength=k)
        parent = np.zeros(k, dtype=np.int64)
        parent[blocks] = outer
        by_size = np.lexsort((-sizes, parent))  # grouped by parent, largest piece first
        leads = np.ones(k, dtype=bool)
        leads[1:] = parent[by_size[1:]] != parent[by_size[:-1]]
        is_largest = np.zeros(k, dtype=bool)
        is_largest[by_size[leads]] = True
        rank = np.empty(k, dtype=np.int64)
        big = np.flatnonzero(is_largest)
        small = np.flatnonzero(~is_largest)
        rank[big] = np.arange(len(big))
        rank[small] = len(big) + np.arange(len(small))
        B = RefinablePartition(rank[blocks], k)
        b = len(big)
        # Cords: transitions by (label, coarser block of target), all already used.
        key = event * k0 + outer[dst]
    _, cord_of = np.unique(key, return_inverse=True)
    cord_of = cord_of.reshape(-1)
    C = RefinablePartition(cord_of, int(cord_of.max()) + 1)
    if coarser is not None:
        c = C.sets
    # Counters: one per (cord, tail), counting the tail's transitions in the cord.
    group = np.lexsort((src, cord_of))
    g_cord, g_tail = cord_of[group], src[group]
    new_run = np.ones(m, dtype=bool)
    new_run[1:] = (g_cord[1:] != g_cord[:-1]) | (g_tail[1:] != g_tail[:-1])
    link_arr = np.empty(m, dtype=np.int64)
    link_arr[group] = np.cumsum(new_run) - 1
    count = int_array(np.bincount(link_arr))
    link = int_array(link_arr)
    tail = int_array(src)
    scount = int_array(np.zeros(n, dtype=np.int64))
    B_elems, B_loc, B_sidx, B_first, B_mid = B.elems, B.loc, B.sidx, B.first, B.mid
    C_elems, C_loc, C_sidx, C_first, C_mid = C.elems, C.loc, C.sidx, C.first, C.mid
    alone = B.alone
    while True:
        # New blocks split the cords that enter them.
        while b < B.sets:
            touched = []
            for s in B_elems[B_first[b] : B.end[b]]:
                for t in range(start[s], start[s + 1]):
                    if alone[tail[t]]:
                        continue  # its tail can never be split: t is useless as a splitter
                    x = C_sidx[t]
                    i = C_loc[t]
                    j = C_mid[x]
                    C_mid[x] = j + 1
                    u = C_elems[j]
                    C_elems[i] = u
                    C_loc[u] = i
                    C_elems[j] = t
                    C_loc[t] = j
                    if j == C_first[x]:
                        touched.append(x)
            for x in touched:
                C.split(x)
            b += 1
        if c >= C.sets:
            break
        # Cord c splits blocks three ways: states with all of their transitions of
        # the compound splitter in c, with some, with none.
        f = C_first[c]
        if C.end[c] - f == 1:
            # One transition (common late in the refinement): its tail leaves its block,
            # and its counter splits unless the cord held all of the compound's.
            c += 1
            t = C_elems[f]
            s = tail[t]
            if alone[s]:
                continue
            x = B_sidx[s]
            i = B_loc[s]
            j = B_mid[x]
            B_mid[x] = j + 1
            u = B_elems[j]
            B_elems[i] = u
            B_loc[u] = i
            B_elems[j] = s
            B_loc[s] = j
            B.split(x)
            k = link[t]
            if count[k] > 1:
                count[k] -= 1
                link[t] = len(count)
                count.append(1)
            continue
        cord = C_elems[f : C.end[c]]
        c += 1
        for t in cord:
            scount[tail[t]] += 1
        touched = []
        for t in cord:
            s = tail[t]
            if scount[s] == count[link[t]]:
                scount[s] = 0
                x = B_sidx[s]
                i = B_loc[s]
                j = B_mid[x]
                B_mid[x] = j + 1
                u = B_elems[j]
                B_elems[i] = u
                B_loc[u] = i
                B_elems[j] = s
                B_loc[s] = j
                if j == B_first[x]:
                    touched.append(x)
        for x in touched:
            B.split(x)
        touched = []
        for t in cord:
            s = tail[t]
            sc = scount[s]
            if sc < 0:
                link[t] = ~sc
            elif sc > 0:
                x = B_sidx[s]
                i = B_loc[s]
                j = B_mid[x]
                B_mid[x] = j + 1
                u = B_elems[j]
                B_elems[i] = u
                B_loc[u] = i
                B_elems[j] = s
                B_loc[s] = j
                if j == B_first[x]:
                    touched.append(x)
                fresh = len(count)
                count.append(sc)
                count[link[t]] -= sc
                scount[s] = ~fresh
                link[t] = fresh
        for t in cord:
            scount[tail[t]] = 0
        for x in touched:
            B.split(x)
    return canonical_numbering(B.sidx)


def coarsest_partition(
    lts: LTS,
    block_of: npt.ArrayLike,
    *,
    max_rounds: int = 8,
    min_growth: float = 0.02,
) -> list[int]:
    """The coarsest strong bisimulation of ``lts`` refining ``block_of``.

    Runs up to ``max_rounds`` vectorised :func:`signature_round` rounds while each
    adds at least ``min_growth · n`` blocks (random automata are usually stable
    after a handful), then finishes with :func:`valmari` from the last two
    partitions.  ``max_rounds=0`` runs Valmari's algorithm alone.  Either way the
    result is the same; the bound is O(max_rounds · m log m + m log n).
    """
    blocks, k = compact_blocks(block_of)
    n = lts.num_states
    if lts.num_transitions == 0 or n == 0 or max_rounds <= 0:
        return valmari(lts, blocks)
    for _ in range(max_rounds):
        new, k_new = signature_round(lts, blocks, k)
        if k_new == k:
            return canonical_numbering(new)
        grew = k_new - k
        old, blocks, k = blocks, new, k_new
        if grew < min_growth * n:
            break
    return valmari(lts, blocks, coarser=old)
