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
  node of a reduced ordered BDD (:mod:`ltlkit.automata.bdd_labels`, on the
  pure-Python ``dd`` package, both imported only then), so that hundreds of atoms
  cost what their conditions need.  Their ``cubes`` come from
  :mod:`ltlkit.automata.label_cover`.
* :class:`Events` — a letter is one event (exactly one happens per step); a
  label is the set of events it allows, ``k`` bits for ``k`` events.

Algorithms never iterate over every letter of a propositional alphabet (there
may be ``2**500``): they pick a letter of a label (:meth:`Alphabet.pick`), test
one (:meth:`Alphabet.contains`) or split labels by what they lead to (the subset
construction of :mod:`ltlkit.translation.wdba`).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from functools import cached_property, reduce
from operator import and_, not_, or_, xor
from typing import Any, Literal, TypeAlias

from ltlkit.automata.label_cover import table_cover
from ltlkit.errors import LimitError
from ltlkit.ltl.formula import FALSE, TRUE, And, Formula, Not, Op, Or, ap

__all__ = [
    "Alphabet",
    "Propositional",
    "Events",
    "Cube",
    "Label",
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
#: (an ``int`` bitset, or a :class:`~ltlkit.automata.bdd_labels.BddLabel`).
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
    def labels_of_formulas(self) -> dict[Formula, Label]:
        """The labels :func:`label_of_formula` has computed over this alphabet."""
        return {}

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
            from ltlkit.automata.bdd_labels import SYMBOLIC_METHODS, BddAlgebra

            ops = BddAlgebra(len(self.names))
            for name in SYMBOLIC_METHODS:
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
        # A pure function of the label, asked for the same labels again and again
        # (every edge printed, every label turned back into a formula): kept.
        found = self._covers.get(label)
        if found is None:
            full: int = self.true  # type: ignore[assignment]
            found = self._covers[label] = table_cover(label, self._atom_tables, full)
        return list(found)

    @cached_property
    def _covers(self) -> dict[int, list[Cube]]:
        return {}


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


def label_of_formula(alphabet: Alphabet, f: Formula) -> Label:
    """The label of a Boolean formula over the alphabet's names (kept per alphabet:
    the translator asks for the same subformulas' labels again and again)."""
    known = alphabet.labels_of_formulas
    found = known.get(f)
    if found is None:
        found = known[f] = _label_of_formula(alphabet, f)
    return found


def _label_of_formula(alphabet: Alphabet, f: Formula) -> Label:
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
