"""The label algebra on BDDs: labels of propositional alphabets with many atoms.

Above :data:`~ltlkit.labels.algebra.TABLE_ATOMS` atoms (or when asked to), a
propositional alphabet's labels are :class:`BddLabel`, nodes of one
:class:`BddAlgebra`'s reduced ordered BDD (the pure-Python ``dd`` package).  Its
covers are Minato–Morreale on BDD nodes (Minato, "Fast generation of
prime-irredundant covers from binary decision diagrams", IEICE 1993), splitting on
the highest atom first as :class:`~ltlkit.labels.tables.TruthTables` does, so a
label gets the same cover, hence the same HOA text, in both backends.

The algebra imports ``dd`` only when it is built: the start-up of
``ltlkit translate a`` does not load it (``tests/test_cli_startup.py``).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import TYPE_CHECKING

from ltlkit.labels.bitset import Cube

if TYPE_CHECKING:
    from dd.bdd import BDD

__all__ = ["BddLabel", "BddAlgebra"]


class BddLabel:
    """A label of a symbolic alphabet: a signed node reference of its BDD manager.

    Labels compare and hash by node (canonical: equal sets, equal nodes) and have
    no truth value and no integer operations, so that code treating them as
    bitsets fails loudly instead of computing nonsense.
    """

    __slots__ = ("ref", "owner")

    def __init__(self, ref: int, owner: BddAlgebra) -> None:
        self.ref = ref
        self.owner = owner

    def __eq__(self, other: object) -> bool:
        if isinstance(other, BddLabel):
            return self.ref == other.ref and self.owner is other.owner
        return NotImplemented

    def __hash__(self) -> int:
        return hash(self.ref)

    def __bool__(self) -> bool:
        raise TypeError("a BDD label has no truth value: use the alphabet's is_false()")

    def __repr__(self) -> str:
        return f"<BDD label {self.ref}>"


class BddAlgebra:
    """The label algebra with labels as nodes of one ``dd.bdd.BDD`` manager.

    A label wraps the manager's signed node reference (``-u`` is the complement of
    ``u``; ``1`` is true, ``-1`` false), canonical for a fixed variable order.
    Atom ``i`` is the variable at level ``k - 1 - i``, so that the walk from the
    root meets the highest atoms first: :meth:`pick` then returns the least letter
    and :meth:`cubes` the cover of the truth-table Minato–Morreale, as the tables do.
    Nodes are never freed before the manager (no reordering, no reference counts).
    """

    def __init__(self, k: int) -> None:
        from dd.bdd import BDD

        self.k = k
        self.bdd: BDD = BDD()  # type: ignore[abstract]
        self.bdd.declare(*(f"v{i}" for i in reversed(range(k))))
        self._apply = self.bdd.apply
        self._succ = self.bdd._succ  # node -> (level, low, high), read only
        self.true = BddLabel(1, self)
        self.false = BddLabel(-1, self)
        self.atoms = tuple(self._wrap(self.bdd.var(f"v{i}")) for i in range(k))

    def _wrap(self, ref: int) -> BddLabel:
        return BddLabel(ref, self)

    def _ref(self, label: BddLabel) -> int:
        if label.owner is not self:
            raise ValueError("a label of another alphabet (use Alphabet.transfer)")
        return label.ref

    def conj(self, a: BddLabel, b: BddLabel) -> BddLabel:
        return BddLabel(self._apply("and", self._ref(a), self._ref(b)), self)

    def disj(self, a: BddLabel, b: BddLabel) -> BddLabel:
        return BddLabel(self._apply("or", self._ref(a), self._ref(b)), self)

    def diff(self, a: BddLabel, b: BddLabel) -> BddLabel:
        return BddLabel(self._apply("and", self._ref(a), -self._ref(b)), self)

    def xor(self, a: BddLabel, b: BddLabel) -> BddLabel:
        return BddLabel(self._apply("xor", self._ref(a), self._ref(b)), self)

    def negate(self, a: BddLabel) -> BddLabel:
        return BddLabel(-self._ref(a), self)

    def implies(self, a: BddLabel, b: BddLabel) -> bool:
        return self._apply("and", self._ref(a), -self._ref(b)) == -1  # type: ignore[no-any-return]

    def overlaps(self, a: BddLabel, b: BddLabel) -> bool:
        return self._apply("and", self._ref(a), self._ref(b)) != -1  # type: ignore[no-any-return]

    def is_false(self, a: BddLabel) -> bool:
        return self._ref(a) == -1

    def is_label(self, value: object) -> bool:
        return isinstance(value, BddLabel) and value.owner is self

    def is_edge_label(self, value: object) -> bool:
        return self.is_label(value) and value.ref != -1  # type: ignore[attr-defined]

    def conj_all(self, labels: Iterable[BddLabel]) -> BddLabel:
        out = self.true
        for x in labels:
            out = self.conj(out, x)
        return out

    def disj_all(self, labels: Iterable[BddLabel]) -> BddLabel:
        out = self.false
        for x in labels:
            out = self.disj(out, x)
        return out

    def _children(self, u: int) -> tuple[int, int, int]:
        level, low, high = self._succ[abs(u)]
        return (level, -low, -high) if u < 0 else (level, low, high)  # type: ignore[operator, return-value]

    def top(self, u: int) -> tuple[int, int, int]:
        """(level, low, high) of ``u``; a constant has level ``k`` and itself as children."""
        return (self.k, u, u) if abs(u) == 1 else self._children(u)

    def contains(self, label: BddLabel, letter: int) -> bool:
        u, k = self._ref(label), self.k
        while abs(u) != 1:
            level, low, high = self._children(u)
            u = high if letter >> (k - 1 - level) & 1 else low
        return u == 1

    def pick(self, label: BddLabel) -> int:
        u, k, letter = self._ref(label), self.k, 0
        if u == -1:
            raise ValueError("an empty label has no letter")
        while u != 1:
            level, low, high = self._children(u)
            if low != -1:
                u = low
            else:
                u = high
                letter |= 1 << (k - 1 - level)
        return letter

    def letters_of(self, label: BddLabel) -> Iterator[int]:
        k = self.k

        def walk(u: int, level: int, prefix: int) -> Iterator[int]:
            if u == -1:
                return
            if level == k:
                yield prefix
                return
            top, low, high = self.top(u)
            if top > level:
                low = high = u
            bit = 1 << (k - 1 - level)
            yield from walk(low, level + 1, prefix)
            yield from walk(high, level + 1, prefix | bit)

        return iter(sorted(walk(self._ref(label), 0, 0)))

    def count(self, label: BddLabel) -> int:
        return int(self.bdd.count(self._ref(label), nvars=self.k))

    def cubes(self, label: BddLabel) -> list[Cube]:
        memo: dict[tuple[int, int], tuple[list[Cube], int]] = {}
        return self._isop(self._ref(label), self._ref(label), memo)[0]

    def _isop(
        self, lower: int, upper: int, memo: dict[tuple[int, int], tuple[list[Cube], int]]
    ) -> tuple[list[Cube], int]:
        """Minato–Morreale on nodes (as on truth tables in :mod:`ltlkit.labels.tables`):
        a cover of some f with lower <= f <= upper, and f."""
        if lower == -1:
            return [], -1
        if upper == 1:
            return [(0, 0)], 1
        found = memo.get((lower, upper))
        if found is not None:
            return found
        apply = self._apply
        top_l, l0, l1 = self.top(lower)
        top_u, u0, u1 = self.top(upper)
        level = min(top_l, top_u)
        if top_l != level:
            l0 = l1 = lower
        if top_u != level:
            u0 = u1 = upper
        c0, f0 = self._isop(apply("and", l0, -u1), u0, memo)
        c1, f1 = self._isop(apply("and", l1, -u0), u1, memo)
        rest = apply("or", apply("and", l0, -f0), apply("and", l1, -f1))
        cd, fd = self._isop(rest, apply("and", u0, u1), memo)
        bit = 1 << (self.k - 1 - level)
        x = self.atoms[self.k - 1 - level].ref
        cover = [(p, n | bit) for p, n in c0] + [(p | bit, n) for p, n in c1] + cd
        result = apply("or", apply("or", apply("and", f0, -x), apply("and", f1, x)), fd)
        memo[(lower, upper)] = (cover, result)
        return cover, result
