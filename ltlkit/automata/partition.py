"""Valmari & Lehtinen's refinable partition, and the array helpers of partition refinement.

The elements of a set are contiguous in one array, marking an element is O(1)
and splitting a set costs the size of its *smaller* part (A. Valmari and
P. Lehtinen, "Efficient minimization of DFAs with partial transition
functions", STACS 2008).  The algorithms that use it are in
:mod:`ltlkit.automata.refinement`.
"""

from __future__ import annotations

from array import array

import numpy as np
import numpy.typing as npt

from ltlkit.automata.lts import LTS, IntArray

__all__ = ["RefinablePartition", "int_array", "by_target", "canonical_numbering", "compact_blocks"]


def int_array(values: npt.ArrayLike) -> array[int]:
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
        self.elems = int_array(order)
        self.loc = int_array(loc)
        self.sidx = int_array(blocks)
        self.end = int_array(ends)
        self.first = int_array(ends - counts)
        self.mid = int_array(ends - counts)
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


def by_target(lts: LTS) -> tuple[IntArray, IntArray, IntArray, array[int]]:
    """The transitions renumbered by target, as ``(src, event, dst, start)``: those
    entering ``q`` are ``start[q]:start[q+1]``, so the hot loops read them in order."""
    order = np.argsort(lts.dst, kind="stable")
    dst = lts.dst[order]
    start = np.searchsorted(dst, np.arange(lts.num_states + 1))
    return lts.src[order], lts.event[order], dst, int_array(start)


def canonical_numbering(block_of: npt.ArrayLike) -> list[int]:
    """Blocks renumbered 0, 1, … in order of their first state."""
    seen: dict[int, int] = {}
    return [seen.setdefault(x, len(seen)) for x in np.asarray(block_of).tolist()]


def compact_blocks(block_of: npt.ArrayLike) -> tuple[IntArray, int]:
    uniq, inverse = np.unique(np.asarray(block_of, dtype=np.int64), return_inverse=True)
    return inverse.astype(np.int64).reshape(-1), len(uniq)
