"""The label algebra on bitsets: truth tables of propositional labels, and sets of events.

A label is an ``int``: bit ``x`` says whether letter ``x`` is in the set.  The hot
operations are the integer operators themselves (no Python frame per call).
:class:`TruthTables` holds the ``2**k`` valuations of ``k`` atoms and writes covers
by Minato–Morreale (Minato, "Fast generation of prime-irredundant covers from binary
decision diagrams", IEICE 1993), splitting on the highest atom first as
:class:`~ltlkit.labels.bdd.BddAlgebra` does, so both print the same cover.
:class:`EventSets` holds ``k`` events, exactly one per step.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from functools import cached_property, reduce
from operator import and_, not_, or_, xor

from ltlkit.labels.bitset import Cube, bits, popcount

__all__ = ["BitsetAlgebra", "TruthTables", "EventSets"]


class BitsetAlgebra:
    """The operations common to both bitset algebras, over ``num_letters`` letters."""

    def __init__(self, num_letters: int) -> None:
        self.num_letters = num_letters
        self.true = (1 << num_letters) - 1
        self.false = 0

    conj = staticmethod(and_)
    disj = staticmethod(or_)
    xor = staticmethod(xor)
    is_false = staticmethod(not_)

    def diff(self, a: int, b: int) -> int:
        return a & ~b

    def negate(self, a: int) -> int:
        return self.true ^ a

    def implies(self, a: int, b: int) -> bool:
        return a & ~b == 0

    def overlaps(self, a: int, b: int) -> bool:
        return a & b != 0

    def is_label(self, value: object) -> bool:
        return isinstance(value, int) and 0 <= value <= self.true

    def is_edge_label(self, value: object) -> bool:
        return type(value) is int and 0 < value <= self.true

    def conj_all(self, labels: Iterable[int]) -> int:
        return reduce(and_, labels, self.true)  # one C loop

    def disj_all(self, labels: Iterable[int]) -> int:
        return reduce(or_, labels, 0)

    def contains(self, label: int, letter: int) -> bool:
        return bool(label >> letter & 1)

    def pick(self, label: int) -> int:
        if not label:
            raise ValueError("an empty label has no letter")
        return (label & -label).bit_length() - 1

    def letters_of(self, label: int) -> Iterator[int]:
        return bits(label)

    def count(self, label: int) -> int:
        return popcount(label)


#: The covers one :class:`TruthTables` keeps at most (all are dropped when it is reached).
MAX_COVERS = 65_536


class TruthTables(BitsetAlgebra):
    """Labels over ``k`` atoms as truth tables: letter ``x`` is the valuation whose atom
    ``i`` is bit ``i`` of ``x``."""

    def __init__(self, k: int) -> None:
        super().__init__(1 << k)
        self.k = k
        self._covers: dict[int, list[Cube]] = {}

    @cached_property
    def atoms(self) -> Sequence[int]:
        """The truth table of each atom (built on first use: ``k * 2**k`` bits)."""
        n = self.k
        tables = []
        for i in range(n):
            block = (1 << (1 << i)) - 1  # 2**i ones
            period = block << (1 << i)  # 2**i zeros then 2**i ones
            table = 0
            for start in range(0, 1 << n, 1 << (i + 1)):
                table |= period << start
            tables.append(table)
        return tuple(tables)

    def cubes(self, label: int) -> list[Cube]:
        # A pure function of the label, asked for the same labels again and again
        # (every edge printed, every label turned back into a formula): kept.
        found = self._covers.get(label)
        if found is None:
            if len(self._covers) >= MAX_COVERS:  # one algebra serves a whole process
                self._covers.clear()
            found = self._covers[label] = _isop(label, label, self.k - 1, self.atoms, self.true)[0]
        return list(found)


class EventSets(BitsetAlgebra):
    """Labels over ``k`` events as sets of events: letter ``e`` is event ``e``."""

    def __init__(self, k: int) -> None:
        super().__init__(k)
        self.atoms: Sequence[int] = tuple(1 << e for e in range(k))

    def cubes(self, label: int) -> list[Cube]:
        """Either a disjunction of events or, when shorter, a conjunction of negations."""
        if label == self.true:
            return [(0, 0)]
        if popcount(label) * 2 <= self.num_letters + 1:
            return [(1 << e, 0) for e in bits(label)]
        return [(0, self.negate(label))]


def _cofactors(f: int, table: int, shift: int) -> tuple[int, int]:
    """Negative and positive cofactors of ``f`` on a variable (full-width tables)."""
    hi = f & table
    lo = f & ~table
    return lo | (lo << shift), hi | (hi >> shift)


def _isop(
    lower: int, upper: int, var: int, tables: Sequence[int], full: int
) -> tuple[list[Cube], int]:
    """Minato–Morreale irredundant sum of products of some f with lower <= f <= upper
    (``tables[i]`` the table of atom ``i``, ``full`` that of ``true``).

    Returns the cover and its truth table.
    """
    if lower == 0:
        return [], 0
    if upper == full:
        return [(0, 0)], full
    while var >= 0:
        shift = 1 << var
        l0, l1 = _cofactors(lower, tables[var], shift)
        u0, u1 = _cofactors(upper, tables[var], shift)
        if l0 != l1 or u0 != u1:
            break
        var -= 1
    assert var >= 0, "lower <= upper and both constant would have returned above"
    table = tables[var]
    c0, f0 = _isop(l0 & ~u1 & full, u0, var - 1, tables, full)
    c1, f1 = _isop(l1 & ~u0 & full, u1, var - 1, tables, full)
    rest_lower = (l0 & ~f0 | l1 & ~f1) & full
    cd, fd = _isop(rest_lower, u0 & u1, var - 1, tables, full)
    bit = 1 << var
    cover = [(p, n | bit) for p, n in c0] + [(p | bit, n) for p, n in c1] + cd
    result = (f0 & ~table & full) | (f1 & table) | fd
    return cover, result
