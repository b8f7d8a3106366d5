"""Partition refinement on labelled transition arrays: Hopcroft and Valmari.

The engine behind :func:`~ltlkit.automata.minimize.minimize` (deterministic
automata) and :mod:`~ltlkit.automata.bisimulation` (nondeterministic ones):

* :class:`RefinablePartition` — Valmari & Lehtinen's refinable partition: the
  elements of a set are contiguous in one array, marking an element is O(1) and
  splitting a set costs the size of its *smaller* part.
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

from array import array

import numpy as np
import numpy.typing as npt

from ltlkit.automata.lts import LTS, IntArray

__all__ = [
    "RefinablePartition",
    "hopcroft",
    "valmari",
    "signature_round",
    "coarsest_partition",
    "canonical_numbering",
]


def _ints(values: npt.ArrayLike) -> array[int]:
    """A flat machine-integer array: random access without chasing pointers to int objects."""
    return array("q", np.ascontiguousarray(values, dtype=np.int64).tobytes())


class RefinablePartition:
    """A partition of ``0..size-1`` into sets that can only be split.

    ``elems[first[s]:end[s]]`` are the elements of set ``s``; ``loc`` inverts
    ``elems``; ``sidx[x]`` is the set of ``x``.  Marked elements of ``s`` sit in
    ``elems[first[s]:mid[s]]``; the hot loops of :func:`hopcroft` and
    :func:`valmari` inline the O(1) marking, :meth:`split` then cuts the set.
    ``alone[x]`` says whether ``x`` is alone in its set (it can never be split off).
    """

    __slots__ = ("elems", "loc", "sidx", "first", "end", "mid", "sets", "alone")

    def __init__(self, block_of: npt.ArrayLike, num_sets: int) -> None:
        blocks = np.asarray(block_of, dtype=np.int64)
        size = len(blocks)
        order = np.argsort(blocks, kind="stable")
        counts = np.bincount(blocks, minlength=num_sets)
        ends = np.cumsum(counts)
        loc = np.empty(size, dtype=np.int64)
        loc[order] = np.arange(size)
        self.elems = _ints(order)
        self.loc = _ints(loc)
        self.sidx = _ints(blocks)
        self.end = _ints(ends)
        self.first = _ints(ends - counts)
        self.mid = _ints(ends - counts)
        self.sets = num_sets
        self.alone = bytearray((counts[blocks] == 1).astype(np.uint8).tobytes())

    def split(self, s: int) -> int:
        """Cut set ``s`` into its marked and unmarked parts; the smaller becomes a new set.

        Returns the new set, or -1 when all or none of ``s`` was marked.  Unmarks all.
        """
        first, mid, end = self.first, self.mid, self.end
        f, md, e = first[s], mid[s], end[s]
        mid[s] = f
        if md == e or md == f:
            return -1
        new = self.sets
        self.sets = new + 1
        if md - f < e - md:
            lo, hi = f, md
            first[s] = md
            mid[s] = md
        else:
            lo, hi = md, e
            end[s] = md
        first.append(lo)
        end.append(hi)
        mid.append(lo)
        sidx, elems = self.sidx, self.elems
        for i in range(lo, hi):
            sidx[elems[i]] = new
        if hi - lo == 1:
            self.alone[elems[lo]] = True
        if end[s] - first[s] == 1:
            self.alone[elems[first[s]]] = True
        return new


def _by_target(lts: LTS) -> tuple[IntArray, IntArray, IntArray, array[int]]:
    """The transitions renumbered by target, as ``(src, event, dst, start)``: those
    entering ``q`` are ``start[q]:start[q+1]``, so the hot loops read them in order."""
    order = np.argsort(lts.dst, kind="stable")
    dst = lts.dst[order]
    start = np.searchsorted(dst, np.arange(lts.num_states + 1))
    return lts.src[order], lts.event[order], dst, _ints(start)


def canonical_numbering(block_of: npt.ArrayLike) -> list[int]:
    """Blocks renumbered 0, 1, … in order of their first state."""
    seen: dict[int, int] = {}
    return [seen.setdefault(x, len(seen)) for x in np.asarray(block_of).tolist()]


def _compact(block_of: npt.ArrayLike) -> tuple[IntArray, int]:
    uniq, inverse = np.unique(np.asarray(block_of, dtype=np.int64), return_inverse=True)
    return inverse.astype(np.int64).reshape(-1), len(uniq)


def hopcroft(lts: LTS, block_of: npt.ArrayLike) -> list[int]:
    """The coarsest refinement of ``block_of`` stable for a *deterministic* ``lts``.

    Language equivalence when ``block_of`` separates marked from unmarked states
    (and every state is co-reachable, else missing transitions are a hidden dead
    state).  Requires at most one transition per (state, event).  O(m log n).
    """
    blocks, k = _compact(block_of)
    n, m = lts.num_states, lts.num_transitions
    if m == 0 or n == 0:
        return canonical_numbering(blocks)
    src, event, _, start = _by_target(lts)
    tail = _ints(src)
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
    blocks, k = _compact(block_of)
    n, m = lts.num_states, lts.num_transitions
    if m == 0 or n == 0:
        return canonical_numbering(blocks)
    src, event, dst, start = _by_target(lts)
    if coarser is None:
        # Cords: transitions by label; counters: per (state, label); nothing processed.
        key = event
        B = RefinablePartition(blocks, k)
        b = 1
        c = 0
    else:
        outer, k0 = _compact(coarser)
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
    count = _ints(np.bincount(link_arr))
    link = _ints(link_arr)
    tail = _ints(src)
    scount = _ints(np.zeros(n, dtype=np.int64))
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
    blocks, k = _compact(block_of)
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
