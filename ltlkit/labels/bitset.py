"""Bitsets: an ``int`` whose set bits are the members of a set (letters, atoms, states).

A cover of a label is a list of :data:`Cube`, each a pair of such bitsets.
"""

from __future__ import annotations

from collections.abc import Iterator

__all__ = ["Cube", "bits", "popcount"]

#: A conjunction of literals: (bits of the positive atoms, bits of the negated atoms).
Cube = tuple[int, int]


def popcount(x: int) -> int:
    """Number of set bits."""
    return x.bit_count()


def bits(x: int) -> Iterator[int]:
    """Indices of the set bits of ``x``, lowest first."""
    while x:
        low = x & -x
        yield low.bit_length() - 1
        x ^= low
