"""Alphabets and the label algebra: what a letter is, and how edge labels combine.

A *label* is an opaque, hashable value standing for a set of letters.  Equal sets
are equal labels (the representations are canonical), and labels are combined
only through the alphabet's operations (``conj``, ``disj``, ``diff``, ``negate``,
``implies``, ``is_false``, ...; see ``docs/translator.md``, "Labels").  Two
alphabets:

* :class:`Propositional` — a letter is a valuation of the atoms, written as an
  ``int`` whose bit ``i`` says whether atom ``i`` is true.  Up to
  :data:`TABLE_ATOMS` atoms a label is the truth table of a Boolean condition
  (``2**k`` bits of an ``int``, operations are integer operations); above, it is a
  node of a reduced ordered BDD (the pure-Python ``dd`` package, imported only
  then), so that hundreds of atoms cost what their conditions need.
* :class:`Events` — a letter is one event (exactly one happens per step); a
  label is the set of events it allows, ``k`` bits for ``k`` events.

Algorithms never iterate over every letter of a propositional alphabet (there
may be ``2**500``): they pick a letter of a label (:meth:`Alphabet.pick`), test
one (:meth:`Alphabet.contains`) or split labels by what they lead to (the subset
construction of :mod:`ltlkit.translation.wdba`).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from functools import cached_property, reduce
from operator import and_, not_, or_, xor
from typing import TYPE_CHECKING, Any, Literal, TypeAlias

from ltlkit.errors import LimitError
from ltlkit.ltl.formula import FALSE, TRUE, And, Formula, Not, Op, Or, ap

if TYPE_CHECKING:
    from dd.bdd import BDD

__all__ = [
    "Alphabet",
    "Propositional",
    "Events",
    "Cube",
    "Label",
    "BddLabel",
    "TABLE_ATOMS",
    "MAX_TABLE_ATOMS",
    "popcount",
    "bits",
    "label_of_formula",
]

#: Above this many atoms a propositional alphabet's labels are BDDs rather than truth
#: tables (``bench/translate.py --section labels`` measures both; see docs/translator.md).
TABLE_ATOMS = 14

#: Largest alphabet whose labels may be forced to be truth tables (2**k bits each).
MAX_TABLE_ATOMS = 20

#: An edge label: opaque, hashable, canonical, combined only by the alphabet's methods
#: (an ``int`` bitset, or a :class:`BddLabel`).
Label: TypeAlias = Any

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


@dataclass(frozen=True)
class Alphabet:
    """Common part of both alphabets.  ``names`` are the atoms or the events.

    The methods below are the label algebra; this class implements it with labels
    as ``int`` bitsets over the letters (events, or truth tables), and
    :class:`Propositional` replaces it by BDDs for many atoms.
    """

    names: tuple[str, ...]
    kind: Literal["propositional", "events"] = field(init=False)

    @property
    def num_letters(self) -> int:
        raise NotImplementedError

    @cached_property
    def true(self) -> Label:
        """The label ``true`` (every letter)."""
        return (1 << self.num_letters) - 1

    @property
    def full(self) -> Label:
        """The label ``true`` (another name of :attr:`true`)."""
        return self.true

    @cached_property
    def false(self) -> Label:
        """The empty label."""
        return 0

    @cached_property
    def index(self) -> dict[str, int]:
        """Position of each name."""
        return {name: i for i, name in enumerate(self.names)}

    # The label algebra ------------------------------------------------------------

    # On bitsets the hottest operations are the integer operators themselves (no
    # Python frame per call): ``conj`` is ``a ∧ b``, ``disj`` ``a ∨ b``, ``xor`` ``a ⊕ b``
    # and ``is_false`` tells the empty label.
    conj = staticmethod(and_)
    disj = staticmethod(or_)
    xor = staticmethod(xor)
    is_false = staticmethod(not_)

    def diff(self, a: Any, b: Any) -> Label:
        """``a ∧ ¬b``."""
        return a & ~b  # type: ignore[no-any-return]

    def negate(self, label: Any) -> Label:
        """The complement of a label."""
        return self.true ^ label  # type: ignore[no-any-return, operator]

    def implies(self, a: Any, b: Any) -> bool:
        """Every letter of ``a`` is in ``b``."""
        return a & ~b == 0  # type: ignore[no-any-return]

    def overlaps(self, a: Any, b: Any) -> bool:
        """``a`` and ``b`` share a letter."""
        return a & b != 0  # type: ignore[no-any-return]

    def is_label(self, value: object) -> bool:
        """Is ``value`` a label of this alphabet (possibly empty)?"""
        return isinstance(value, int) and 0 <= value <= self.true  # type: ignore[operator]

    def is_edge_label(self, value: object) -> bool:
        """Is ``value`` a non-empty label of this alphabet?"""
        return type(value) is int and 0 < value <= self.true  # type: ignore[operator]

    def contains(self, label: Any, letter: int) -> bool:
        """Does ``label`` hold ``letter``?"""
        return bool(label >> letter & 1)

    def pick(self, label: Any) -> int:
        """The least letter of a non-empty label (a witness, the same in every backend)."""
        if not label:
            raise ValueError("an empty label has no letter")
        return (label & -label).bit_length() - 1  # type: ignore[no-any-return]

    def letters_of(self, label: Any) -> Iterator[int]:
        """The letters of a label, least first (all of them: for explicit alphabets)."""
        return bits(label)

    def count(self, label: Any) -> int:
        """How many letters the label holds."""
        return popcount(label)

    def conj_all(self, labels: Iterable[Label]) -> Label:
        """The conjunction of ``labels`` (``true`` for none)."""
        return reduce(and_, labels, self.true)  # bitsets: one C loop

    def disj_all(self, labels: Iterable[Label]) -> Label:
        """The disjunction of ``labels`` (``false`` for none)."""
        return reduce(or_, labels, 0)

    def transfer(self, label: Label, source: Alphabet) -> Label:
        """``label`` of an equal alphabet ``source``, as a label of this one (the two may
        keep their labels apart, as two BDD managers do)."""
        if source is self or (source == self and not self.symbolic):
            return label
        return self.disj_all(
            self.cube([source.names[i] for i in bits(p)], [source.names[i] for i in bits(n)])
            for p, n in source.cubes(label)
        )

    @property
    def symbolic(self) -> bool:
        """Are the labels BDDs (rather than bitsets)?"""
        return False

    # Letters and names ----------------------------------------------------------

    def letters(self) -> range:
        """All letters, as indices (only for alphabets small enough to enumerate)."""
        return range(self.num_letters)

    def atom(self, name: str) -> Label:
        """The label where atom (or event) ``name`` holds."""
        raise NotImplementedError

    def cube(self, positive: Iterable[str], negative: Iterable[str]) -> Label:
        """The label of a conjunction of literals."""
        label = self.true
        for name in positive:
            label = self.conj(label, self.atom(name))
        for name in negative:
            label = self.diff(label, self.atom(name))
        return label

    def holds(self, name: str, letter: int) -> bool:
        """Is atom ``name`` true at ``letter``?"""
        raise NotImplementedError

    def letter_names(self, letter: int) -> frozenset[str]:
        """The atoms true at ``letter`` (for events: the event itself)."""
        raise NotImplementedError

    def cubes(self, label: Label) -> list[Cube]:
        """A small sum of products equal to ``label`` (index bits as in :class:`Cube`)."""
        raise NotImplementedError

    def to_formula(self, label: Label) -> Formula:
        """The label as a Boolean formula over the names."""
        if label == self.true:
            return TRUE
        if self.is_false(label):
            return FALSE
        terms = []
        for pos, neg in self.cubes(label):
            lits = [ap(self.names[i]) for i in bits(pos)]
            lits += [Not(ap(self.names[i])) for i in bits(neg)]
            terms.append(And(*lits))
        return Or(*terms)

    def format(self, label: Label) -> str:
        """The label in readable Spot syntax, e.g. ``a & !b``."""
        from ltlkit.ltl.printer import to_spot

        return to_spot(self.to_formula(label))

    def letter_text(self, letter: int) -> str:
        """A letter for people: the event name, or ``{a, b}`` for a valuation."""
        raise NotImplementedError


#: The methods of the label algebra that :class:`_Bdds` provides for a symbolic alphabet.
_SYMBOLIC = (
    "true", "false", "conj", "disj", "diff", "xor", "negate", "implies", "overlaps", "is_false",
    "is_label", "is_edge_label", "conj_all", "disj_all", "contains", "pick", "letters_of",
    "count", "cubes",
)


@dataclass(frozen=True)
class Propositional(Alphabet):
    """Letters are valuations of ``names``; labels are truth tables (``2**k`` bits) up to
    :data:`TABLE_ATOMS` atoms and BDDs above, or as ``symbolic`` says."""

    kind: Literal["propositional", "events"] = field(default="propositional", init=False)
    symbolic_labels: bool | None = None

    def __post_init__(self) -> None:
        if len(set(self.names)) != len(self.names):
            raise ValueError("duplicate atomic propositions")
        symbolic = self.symbolic_labels
        if symbolic is None:
            symbolic = len(self.names) > TABLE_ATOMS
            object.__setattr__(self, "symbolic_labels", symbolic)
        if not symbolic and len(self.names) > MAX_TABLE_ATOMS:
            raise LimitError(
                f"{len(self.names)} atomic propositions is more than the {MAX_TABLE_ATOMS} "
                "whose labels can be truth tables; let them be BDDs"
            )
        if symbolic:
            ops = _Bdds(len(self.names))
            for name in _SYMBOLIC:
                object.__setattr__(self, name, getattr(ops, name))
            object.__setattr__(self, "_bdds", ops)

    @property
    def symbolic(self) -> bool:
        return bool(self.symbolic_labels)

    @property
    def num_letters(self) -> int:
        return 1 << len(self.names)

    @cached_property
    def _atom_tables(self) -> tuple[int, ...]:
        n = len(self.names)
        tables = []
        for i in range(n):
            block = (1 << (1 << i)) - 1  # 2**i ones
            period = block << (1 << i)  # 2**i zeros then 2**i ones
            table = 0
            for start in range(0, 1 << n, 1 << (i + 1)):
                table |= period << start
            tables.append(table)
        return tuple(tables)

    def _position(self, name: str) -> int:
        try:
            return self.index[name]
        except KeyError:
            raise LimitError(f"atom {name!r} is not in the alphabet {list(self.names)}") from None

    def atom(self, name: str) -> Label:
        i = self._position(name)
        if self.symbolic:
            return self._bdds.atoms[i]  # type: ignore[attr-defined]
        return self._atom_tables[i]

    def holds(self, name: str, letter: int) -> bool:
        return bool(letter >> self._position(name) & 1)

    def letter_names(self, letter: int) -> frozenset[str]:
        return frozenset(self.names[i] for i in bits(letter))

    def letter_of(self, true_atoms: Iterable[str]) -> int:
        """The letter (valuation index) where exactly ``true_atoms`` hold."""
        letter = 0
        for name in true_atoms:
            letter |= 1 << self.index[name]
        return letter

    def letter_text(self, letter: int) -> str:
        return "{" + ", ".join(sorted(self.letter_names(letter))) + "}"

    def cubes(self, label: Any) -> list[Cube]:
        full: int = self.true  # type: ignore[assignment]
        cover, _ = _isop(label, label, len(self.names) - 1, self._atom_tables, full)
        return cover


@dataclass(frozen=True)
class Events(Alphabet):
    """Letters are events, exactly one per step; labels are sets of events (``k`` bits)."""

    kind: Literal["propositional", "events"] = field(default="events", init=False)

    def __post_init__(self) -> None:
        if not self.names:
            raise ValueError("an event alphabet needs at least one event")
        if len(set(self.names)) != len(self.names):
            raise ValueError("duplicate events")

    @property
    def num_letters(self) -> int:
        return len(self.names)

    def atom(self, name: str) -> Label:
        try:
            return 1 << self.index[name]
        except KeyError:
            raise LimitError(f"event {name!r} is not in the alphabet {list(self.names)}") from None

    def event(self, name: str) -> int:
        """The letter (index) of event ``name``."""
        return self.atom(name).bit_length() - 1  # type: ignore[attr-defined, no-any-return]

    def holds(self, name: str, letter: int) -> bool:
        return self.index.get(name) == letter

    def letter_names(self, letter: int) -> frozenset[str]:
        return frozenset({self.names[letter]})

    def letter_text(self, letter: int) -> str:
        return self.names[letter]

    def cubes(self, label: Any) -> list[Cube]:
        """Either a disjunction of events or, when shorter, a conjunction of negations."""
        if label == self.true:
            return [(0, 0)]
        if popcount(label) * 2 <= self.num_letters + 1:
            return [(1 << e, 0) for e in bits(label)]
        return [(0, self.negate(label))]  # type: ignore[list-item]


class BddLabel:
    """A label of a symbolic alphabet: a signed node reference of its BDD manager.

    Labels compare and hash by node (canonical: equal sets, equal nodes) and have
    no truth value and no integer operations, so that code treating them as
    bitsets fails loudly instead of computing nonsense.
    """

    __slots__ = ("ref", "owner")

    def __init__(self, ref: int, owner: _Bdds) -> None:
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


class _Bdds:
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

    def _top(self, u: int) -> tuple[int, int, int]:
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
            top, low, high = self._top(u)
            if top > level:
                low = high = u
            bit = 1 << (k - 1 - level)
            yield from walk(low, level + 1, prefix)
            yield from walk(high, level + 1, prefix | bit)

        return iter(sorted(walk(self._ref(label), 0, 0)))

    def count(self, label: BddLabel) -> int:
        return int(self.bdd.count(self._ref(label), nvars=self.k))

    def cubes(self, label: BddLabel) -> list[Cube]:
        u = self._ref(label)
        memo: dict[tuple[int, int], tuple[list[Cube], int]] = {}
        return self._isop(u, u, memo)[0]

    def _isop(
        self, lower: int, upper: int, memo: dict[tuple[int, int], tuple[list[Cube], int]]
    ) -> tuple[list[Cube], int]:
        """Minato–Morreale on BDD nodes (as :func:`_isop` on tables): a cover of some f
        with lower <= f <= upper, and f."""
        if lower == -1:
            return [], -1
        if upper == 1:
            return [(0, 0)], 1
        found = memo.get((lower, upper))
        if found is not None:
            return found
        apply = self._apply
        top_l, l0, l1 = self._top(lower)
        top_u, u0, u1 = self._top(upper)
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


def _cofactors(f: int, table: int, shift: int) -> tuple[int, int]:
    """Negative and positive cofactors of ``f`` on a variable (full-width tables)."""
    hi = f & table
    lo = f & ~table
    return lo | (lo << shift), hi | (hi >> shift)


def _isop(
    lower: int, upper: int, var: int, tables: Sequence[int], full: int
) -> tuple[list[Cube], int]:
    """Minato-Morreale irredundant sum of products of some f with lower <= f <= upper.

    Returns the cover and its truth table.  Minato, "Fast generation of prime-
    irredundant covers from binary decision diagrams", IEICE 1993.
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


def label_of_formula(alphabet: Alphabet, f: Formula) -> Label:
    """The label of a Boolean formula over the alphabet's names."""
    if not f.is_boolean:
        raise ValueError(f"{f} is not a Boolean formula")
    op = f.op
    if op is Op.TRUE:
        return alphabet.true
    if op is Op.FALSE:
        return alphabet.false
    if op is Op.AP:
        assert f.name is not None
        return alphabet.atom(f.name)
    args = [label_of_formula(alphabet, a) for a in f.args]
    if op is Op.NOT:
        return alphabet.negate(args[0])
    if op is Op.AND:
        return alphabet.conj_all(args)
    if op is Op.OR:
        return alphabet.disj_all(args)
    a, b = args
    if op is Op.XOR:
        return alphabet.xor(a, b)
    if op is Op.IMPLIES:
        return alphabet.disj(alphabet.negate(a), b)
    if op is Op.EQUIV:
        return alphabet.negate(alphabet.xor(a, b))
    raise AssertionError(op)
