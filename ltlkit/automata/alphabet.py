"""Alphabets: what a letter is, and the label algebra of each kind of alphabet.

A *label* stands for a set of letters and is combined only through the alphabet's
label operations (``conj``, ``disj``, ``diff``, ``negate``, ``implies``,
``is_false``, ...), which are those of its :attr:`Alphabet.algebra`
(:class:`~ltlkit.labels.algebra.LabelAlgebra`; docs/translator.md, "Labels").  Two
alphabets:

* :class:`Propositional` — a letter is a valuation of the atoms, written as an
  ``int`` whose bit ``i`` says whether atom ``i`` is true.  Up to
  :data:`TABLE_ATOMS` atoms a label is a truth table
  (:class:`~ltlkit.labels.tables.TruthTables`); above, a node of a reduced ordered
  BDD (:class:`~ltlkit.labels.bdd.BddAlgebra`, on the pure-Python ``dd`` package,
  both imported only then), so that hundreds of atoms cost what their conditions need.
* :class:`Events` — a letter is one event (exactly one happens per step); a
  label is the set of events it allows (:class:`~ltlkit.labels.tables.EventSets`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any, Literal

from ltlkit.automata.cached import cached_property
from ltlkit.errors import LimitError
from ltlkit.labels.algebra import (
    MAX_TABLE_ATOMS,
    TABLE_ATOMS,
    Label,
    LabelAlgebra,
    propositional_algebra,
)
from ltlkit.labels.bitset import Cube, bits, popcount
from ltlkit.labels.tables import EventSets, TruthTables
from ltlkit.ltl.boolean_labels import BooleanLabels
from ltlkit.ltl.formula import FALSE, TRUE, And, Formula, Not, Or, ap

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

Binary = Callable[[Label, Label], Label]
Test = Callable[[Label, Label], bool]


@dataclass(frozen=True)
class Alphabet:
    """Common part of both alphabets.  ``names`` are the atoms or the events.

    Each label operation is the one of :attr:`algebra`, looked up once per alphabet
    (hot loops call it without a Python frame of the alphabet's own).
    """

    names: tuple[str, ...]
    kind: Literal["propositional", "events"] = field(init=False)
    #: The label algebra (set by each kind of alphabet when it is built).
    algebra: LabelAlgebra[Any] = field(init=False, repr=False, compare=False)

    @property
    def num_letters(self) -> int:
        raise NotImplementedError

    @cached_property
    def index(self) -> dict[str, int]:
        """Position of each name."""
        return {name: i for i, name in enumerate(self.names)}

    @cached_property
    def formula_labels(self) -> BooleanLabels[Any]:
        """The labels of Boolean formulas over this alphabet (see :func:`label_of_formula`)."""
        return BooleanLabels(self.algebra, self.atom)

    # The label algebra: the algebra's own values and functions ------------------

    @cached_property
    def true(self) -> Label:
        """The label ``true`` (every letter)."""
        return self.algebra.true  # type: ignore[no-any-return]

    @property
    def full(self) -> Label:
        """The label ``true`` (another name of :attr:`true`)."""
        return self.true

    @cached_property
    def false(self) -> Label:
        """The empty label."""
        return self.algebra.false  # type: ignore[no-any-return]

    @cached_property
    def conj(self) -> Binary:
        """``conj(a, b)``: ``a ∧ b``."""
        return self.algebra.conj

    @cached_property
    def disj(self) -> Binary:
        """``disj(a, b)``: ``a ∨ b``."""
        return self.algebra.disj

    @cached_property
    def xor(self) -> Binary:
        """``xor(a, b)``: ``a ⊕ b``."""
        return self.algebra.xor

    @cached_property
    def diff(self) -> Binary:
        """``diff(a, b)``: ``a ∧ ¬b``."""
        return self.algebra.diff

    @cached_property
    def negate(self) -> Callable[[Label], Label]:
        """``negate(a)``: the complement of a label."""
        return self.algebra.negate

    @cached_property
    def implies(self) -> Test:
        """``implies(a, b)``: every letter of ``a`` is in ``b``."""
        return self.algebra.implies

    @cached_property
    def overlaps(self) -> Test:
        """``overlaps(a, b)``: ``a`` and ``b`` share a letter."""
        return self.algebra.overlaps

    @cached_property
    def is_false(self) -> Callable[[Label], bool]:
        """``is_false(a)``: is the label empty?"""
        return self.algebra.is_false

    @cached_property
    def is_label(self) -> Callable[[object], bool]:
        """``is_label(value)``: is ``value`` a label of this alphabet (possibly empty)?"""
        return self.algebra.is_label

    @cached_property
    def is_edge_label(self) -> Callable[[object], bool]:
        """``is_edge_label(value)``: is ``value`` a non-empty label of this alphabet?"""
        return self.algebra.is_edge_label

    @cached_property
    def conj_all(self) -> Callable[[Iterable[Label]], Label]:
        """``conj_all(labels)``: the conjunction (``true`` for none)."""
        return self.algebra.conj_all

    @cached_property
    def disj_all(self) -> Callable[[Iterable[Label]], Label]:
        """``disj_all(labels)``: the disjunction (``false`` for none)."""
        return self.algebra.disj_all

    @cached_property
    def contains(self) -> Callable[[Label, int], bool]:
        """``contains(label, letter)``: does ``label`` hold ``letter``?"""
        return self.algebra.contains

    @cached_property
    def pick(self) -> Callable[[Label], int]:
        """``pick(label)``: the least letter of a non-empty label (a witness, the same in
        every backend)."""
        return self.algebra.pick

    @cached_property
    def letters_of(self) -> Callable[[Label], Iterator[int]]:
        """``letters_of(label)``: the letters of a label, least first (all of them: for
        explicit alphabets)."""
        return self.algebra.letters_of

    @cached_property
    def count(self) -> Callable[[Label], int]:
        """``count(label)``: how many letters the label holds."""
        return self.algebra.count

    @cached_property
    def cubes(self) -> Callable[[Label], list[Cube]]:
        """``cubes(label)``: a small sum of products equal to the label (index bits as in
        :data:`Cube`)."""
        return self.algebra.cubes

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
    :data:`TABLE_ATOMS` atoms and BDDs above, or as ``symbolic_labels`` says."""

    kind: Literal["propositional", "events"] = field(default="propositional", init=False)
    symbolic_labels: bool | None = None

    def __post_init__(self) -> None:
        if len(set(self.names)) != len(self.names):
            raise ValueError("duplicate atomic propositions")
        algebra = propositional_algebra(len(self.names), self.symbolic_labels)
        object.__setattr__(self, "algebra", algebra)
        object.__setattr__(self, "symbolic_labels", not isinstance(algebra, TruthTables))

    @property
    def symbolic(self) -> bool:
        return bool(self.symbolic_labels)

    @property
    def num_letters(self) -> int:
        return 1 << len(self.names)

    def _position(self, name: str) -> int:
        try:
            return self.index[name]
        except KeyError:
            raise LimitError(f"atom {name!r} is not in the alphabet {list(self.names)}") from None

    def atom(self, name: str) -> Label:
        return self.algebra.atoms[self._position(name)]  # type: ignore[no-any-return]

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


@dataclass(frozen=True)
class Events(Alphabet):
    """Letters are events, exactly one per step; labels are sets of events (``k`` bits)."""

    kind: Literal["propositional", "events"] = field(default="events", init=False)

    def __post_init__(self) -> None:
        if not self.names:
            raise ValueError("an event alphabet needs at least one event")
        if len(set(self.names)) != len(self.names):
            raise ValueError("duplicate events")
        object.__setattr__(self, "algebra", EventSets(len(self.names)))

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
        return self.atom(name).bit_length() - 1  # type: ignore[union-attr]

    def holds(self, name: str, letter: int) -> bool:
        return self.index.get(name) == letter

    def letter_names(self, letter: int) -> frozenset[str]:
        return frozenset({self.names[letter]})

    def letter_text(self, letter: int) -> str:
        return self.names[letter]


def label_of_formula(alphabet: Alphabet, f: Formula) -> Label:
    """The label of a Boolean formula over the alphabet's names (kept per alphabet:
    the translator asks for the same subformulas' labels again and again)."""
    return alphabet.formula_labels(f)  # type: ignore[no-any-return]
