"""Alphabets and edge labels: a label is a set of letters stored as an ``int`` bitmask.

Two alphabets share one representation, so every automaton algorithm works on
both:

* :class:`Propositional` — a letter is a valuation of the atoms (bit ``i`` of the
  letter's index says whether atom ``i`` is true); a label is the truth table of
  a Boolean condition, ``2**k`` bits for ``k`` atoms.
* :class:`Events` — a letter is one event (exactly one happens per step); a
  label is the set of events it allows, ``k`` bits for ``k`` events.

Labels are canonical (equal conditions are equal ints) and the Boolean
operations are the integer ones: ``&``, ``|`` and ``alphabet.full & ~label``.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import Literal

from ltlkit.errors import LimitError
from ltlkit.ltl.formula import FALSE, TRUE, And, Formula, Not, Op, Or, ap

__all__ = [
    "Alphabet",
    "Propositional",
    "Events",
    "Cube",
    "MAX_ATOMS",
    "popcount",
    "bits",
    "label_of_formula",
]

#: Largest number of atoms of a propositional alphabet (labels hold 2**k bits).
MAX_ATOMS = 16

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
    """Common part of both alphabets.  ``names`` are the atoms or the events."""

    names: tuple[str, ...]
    kind: Literal["propositional", "events"] = field(init=False)

    @property
    def num_letters(self) -> int:
        raise NotImplementedError

    @cached_property
    def full(self) -> int:
        """The label ``true`` (every letter)."""
        return (1 << self.num_letters) - 1

    @cached_property
    def index(self) -> dict[str, int]:
        """Position of each name."""
        return {name: i for i, name in enumerate(self.names)}

    def letters(self) -> range:
        """All letters, as indices."""
        return range(self.num_letters)

    def atom(self, name: str) -> int:
        """The label where atom (or event) ``name`` holds."""
        raise NotImplementedError

    def cube(self, positive: Iterable[str], negative: Iterable[str]) -> int:
        """The label of a conjunction of literals."""
        label = self.full
        for name in positive:
            label &= self.atom(name)
        for name in negative:
            label &= ~self.atom(name)
        return label

    def negate(self, label: int) -> int:
        """The complement of a label."""
        return self.full & ~label

    def implies(self, a: int, b: int) -> bool:
        """Every letter of ``a`` is in ``b``."""
        return a & ~b == 0

    def holds(self, name: str, letter: int) -> bool:
        """Is atom ``name`` true at ``letter``?"""
        return bool(self.atom(name) >> letter & 1)

    def letter_names(self, letter: int) -> frozenset[str]:
        """The atoms true at ``letter`` (for events: the event itself)."""
        raise NotImplementedError

    def cubes(self, label: int) -> list[Cube]:
        """A small sum of products equal to ``label`` (index bits as in :class:`Cube`)."""
        raise NotImplementedError

    def to_formula(self, label: int) -> Formula:
        """The label as a Boolean formula over the names."""
        if label == self.full:
            return TRUE
        if label == 0:
            return FALSE
        terms = []
        for pos, neg in self.cubes(label):
            lits = [ap(self.names[i]) for i in bits(pos)]
            lits += [Not(ap(self.names[i])) for i in bits(neg)]
            terms.append(And(*lits))
        return Or(*terms)

    def format(self, label: int) -> str:
        """The label in readable Spot syntax, e.g. ``a & !b``."""
        from ltlkit.ltl.printer import to_spot

        return to_spot(self.to_formula(label))

    def letter_text(self, letter: int) -> str:
        """A letter for people: the event name, or ``{a, b}`` for a valuation."""
        raise NotImplementedError


@dataclass(frozen=True)
class Propositional(Alphabet):
    """Letters are valuations of ``names``; labels are truth tables (``2**k`` bits)."""

    kind: Literal["propositional", "events"] = field(default="propositional", init=False)

    def __post_init__(self) -> None:
        if len(self.names) > MAX_ATOMS:
            raise LimitError(
                f"{len(self.names)} atomic propositions is more than the {MAX_ATOMS} a "
                "propositional alphabet supports (labels are truth tables); "
                "use the event alphabet if exactly one of them holds at a time"
            )
        if len(set(self.names)) != len(self.names):
            raise ValueError("duplicate atomic propositions")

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

    def atom(self, name: str) -> int:
        try:
            return self._atom_tables[self.index[name]]
        except KeyError:
            raise LimitError(f"atom {name!r} is not in the alphabet {list(self.names)}") from None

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

    def cubes(self, label: int) -> list[Cube]:
        cover, _ = _isop(label, label, len(self.names) - 1, self._atom_tables, self.full)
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

    def atom(self, name: str) -> int:
        try:
            return 1 << self.index[name]
        except KeyError:
            raise LimitError(f"event {name!r} is not in the alphabet {list(self.names)}") from None

    def event(self, name: str) -> int:
        """The letter (index) of event ``name``."""
        return self.atom(name).bit_length() - 1

    def letter_names(self, letter: int) -> frozenset[str]:
        return frozenset({self.names[letter]})

    def letter_text(self, letter: int) -> str:
        return self.names[letter]

    def cubes(self, label: int) -> list[Cube]:
        """Either a disjunction of events or, when shorter, a conjunction of negations."""
        if label == self.full:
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


def label_of_formula(alphabet: Alphabet, f: Formula) -> int:
    """The label of a Boolean formula over the alphabet's names."""
    if not f.is_boolean:
        raise ValueError(f"{f} is not a Boolean formula")
    op = f.op
    if op is Op.TRUE:
        return alphabet.full
    if op is Op.FALSE:
        return 0
    if op is Op.AP:
        assert f.name is not None
        return alphabet.atom(f.name)
    args = [label_of_formula(alphabet, a) for a in f.args]
    if op is Op.NOT:
        return alphabet.negate(args[0])
    if op is Op.AND:
        out = alphabet.full
        for a in args:
            out &= a
        return out
    if op is Op.OR:
        out = 0
        for a in args:
            out |= a
        return out
    a, b = args
    if op is Op.XOR:
        return a ^ b
    if op is Op.IMPLIES:
        return alphabet.negate(a) | b
    if op is Op.EQUIV:
        return alphabet.negate(a ^ b)
    raise AssertionError(op)
