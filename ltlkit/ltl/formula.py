"""LTL formulas: an immutable, hash-consed abstract syntax tree.

Equal formulas are one object (as in Spot), so ``f is g`` is structural equality
and formulas are cheap dictionary keys.  The constructors normalise only what is
free and obviously equivalent: n-ary ``&`` and ``|`` are flattened, their operands
sorted and deduplicated, ``true``/``false`` absorbed, ``x & !x`` and ``x | !x``
folded, and ``!!x`` is ``x``.  Every other rewriting lives in
:mod:`ltlkit.ltl.simplify`, one tested rule at a time.

Examples
--------
>>> a, b = ap("a"), ap("b")
>>> And(b, a) is And(a, And(b, a))
True
>>> str(U(a, F(b)))
'a U Fb'
"""

from __future__ import annotations

import weakref
from collections.abc import Iterable, Iterator
from operator import is_
from typing import ClassVar

__all__ = [
    "Op",
    "OPERATORS",
    "Formula",
    "TRUE",
    "FALSE",
    "ap",
    "Not",
    "And",
    "Or",
    "Xor",
    "Implies",
    "Equiv",
    "X",
    "F",
    "G",
    "U",
    "R",
    "W",
    "M",
    "make",
    "rebuild",
]


class Op:
    """An operator of LTL: ``Op.AND``, ``Op.U``, ...; ``value`` is its Spot spelling.

    Each operator is one object (compared with ``is``, hashed by identity).  A plain
    class of constants rather than an :class:`enum.Enum`: in Python 3.11 reading a
    member of an Enum class (``Op.AND``) takes ten times longer than reading a plain
    class attribute (the Enum metaclass's ``__getattr__`` turns off the fast lookup),
    and the rewriting rules and the translator read them on every step (7 % of the
    translator's instructions; docs/translator.md).
    """

    __slots__ = ("name", "value")

    TRUE: ClassVar[Op]
    FALSE: ClassVar[Op]
    AP: ClassVar[Op]
    NOT: ClassVar[Op]
    AND: ClassVar[Op]
    OR: ClassVar[Op]
    XOR: ClassVar[Op]
    IMPLIES: ClassVar[Op]
    EQUIV: ClassVar[Op]
    X: ClassVar[Op]
    F: ClassVar[Op]
    G: ClassVar[Op]
    U: ClassVar[Op]
    R: ClassVar[Op]
    W: ClassVar[Op]
    M: ClassVar[Op]

    def __init__(self, name: str, value: str) -> None:
        self.name = name
        self.value = value

    def __repr__(self) -> str:
        return f"<Op.{self.name}: {self.value!r}>"

    def __reduce__(self) -> tuple[object, ...]:
        return (getattr, (Op, self.name))  # the one object of that operator


#: Every operator, in the order above.
OPERATORS: tuple[Op, ...] = tuple(
    Op(name, value)
    for name, value in (
        ("TRUE", "true"),
        ("FALSE", "false"),
        ("AP", "ap"),
        ("NOT", "!"),
        ("AND", "&"),
        ("OR", "|"),
        ("XOR", "xor"),
        ("IMPLIES", "->"),
        ("EQUIV", "<->"),
        ("X", "X"),
        ("F", "F"),
        ("G", "G"),
        ("U", "U"),
        ("R", "R"),
        ("W", "W"),
        ("M", "M"),
    )
)
for _op in OPERATORS:
    setattr(Op, _op.name, _op)
del _op


UNARY_OPS = frozenset({Op.NOT, Op.X, Op.F, Op.G})
BINARY_OPS = frozenset({Op.XOR, Op.IMPLIES, Op.EQUIV, Op.U, Op.R, Op.W, Op.M})
NARY_OPS = frozenset({Op.AND, Op.OR})
TEMPORAL_OPS = frozenset({Op.X, Op.F, Op.G, Op.U, Op.R, Op.W, Op.M})

class Formula:
    """One node of an LTL formula.  Build formulas with the module's constructors.

    Attributes
    ----------
    op : Op
        The operator at the root.
    args : tuple[Formula, ...]
        The operands (empty for constants and atoms).
    name : str | None
        The atom's name when ``op is Op.AP``.
    """

    __slots__ = (
        "op", "args", "name", "key", "size", "is_boolean", "spot_text",
        "simplified", "nnf_of", "nnf_of_negation", "atom_names", "__weakref__",
    )

    op: Op
    args: tuple[Formula, ...]
    name: str | None
    key: str
    size: int
    #: True when the formula has no temporal operator (a slot, read on every hot path).
    is_boolean: bool
    #: The formula's text in Spot's syntax once :func:`ltlkit.ltl.printer.to_spot` has
    #: rendered it (formulas are immutable, so it never goes stale).
    spot_text: str | None
    #: What the rewriting rules of :mod:`ltlkit.ltl.simplify` make of the formula, once
    #: computed (a pure function of the formula, kept with it).
    simplified: Formula | None
    #: The negation normal forms of the formula and of its negation
    #: (:func:`ltlkit.ltl.simplify.nnf`), once computed.
    nnf_of: Formula | None
    nnf_of_negation: Formula | None
    #: What :meth:`atoms` returns, once computed.
    atom_names: tuple[str, ...] | None

    def __new__(cls, op: Op, args: tuple[Formula, ...] = (), name: str | None = None) -> Formula:
        ident = (op, name, args)
        ref = _TABLE.get(ident)
        if ref is not None:
            found = ref()
            if found is not None:
                return found  # type: ignore[no-any-return]
        self = object.__new__(cls)
        object.__setattr__(self, "op", op)
        object.__setattr__(self, "args", args)
        object.__setattr__(self, "name", name)
        if op is Op.AP:
            key = "a" + repr(name)
        else:
            key = op.value + "(" + ",".join(a.key for a in args) + ")"
        object.__setattr__(self, "key", key)
        object.__setattr__(self, "size", 1 + sum(a.size for a in args))
        boolean = op not in TEMPORAL_OPS and all(a.is_boolean for a in args)
        object.__setattr__(self, "is_boolean", boolean)
        object.__setattr__(self, "spot_text", None)
        object.__setattr__(self, "simplified", None)
        object.__setattr__(self, "nnf_of", None)
        object.__setattr__(self, "nnf_of_negation", None)
        object.__setattr__(self, "atom_names", None)
        _TABLE[ident] = weakref.KeyedRef(self, _forget, ident)
        return self

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("formulas are immutable")

    # Equality is identity (formulas are hash-consed: one object per formula), so the
    # hash and equality of ``object`` serve: C slots, without a Python call for every
    # dict and set of formulas.
    __hash__ = object.__hash__
    __eq__ = object.__eq__

    def __lt__(self, other: Formula) -> bool:
        return sort_key(self) < sort_key(other)

    def __reduce__(self) -> tuple[object, ...]:
        return (Formula, (self.op, self.args, self.name))

    def __repr__(self) -> str:
        return f"Formula({str(self)!r})"

    def __str__(self) -> str:
        from ltlkit.ltl.printer import to_spot

        return to_spot(self)

    # Queries -----------------------------------------------------------------

    @property
    def is_literal(self) -> bool:
        """An atom or a negated atom."""
        return self.op is Op.AP or (self.op is Op.NOT and self.args[0].op is Op.AP)

    def atoms(self) -> tuple[str, ...]:
        """The atomic propositions, in order of first appearance (left to right)."""
        found = self.atom_names
        if found is not None:
            return found
        # Children first (an explicit stack, for deep formulas): each node's atoms are
        # its operands' in order, so every subformula computes them once.
        stack: list[tuple[Formula, bool]] = [(self, False)]
        while stack:
            node, ready = stack.pop()
            if node.atom_names is not None:
                continue
            if not ready:
                stack.append((node, True))
                stack.extend((a, False) for a in reversed(node.args) if a.atom_names is None)
                continue
            if node.op is Op.AP:
                assert node.name is not None
                names: tuple[str, ...] = (node.name,)
            elif len(node.args) == 1:
                names = node.args[0].atom_names  # type: ignore[assignment]
            else:
                merged: dict[str, None] = {}
                for a in node.args:
                    merged.update(dict.fromkeys(a.atom_names))  # type: ignore[arg-type]
                names = tuple(merged)
            object.__setattr__(node, "atom_names", names)
        return self.atom_names  # type: ignore[return-value]

    def walk(self) -> Iterator[Formula]:
        """Every node, pre-order, each distinct subformula once."""
        seen: set[int] = set()
        stack = [self]
        while stack:
            node = stack.pop()
            if id(node) in seen:
                continue
            seen.add(id(node))
            yield node
            stack.extend(reversed(node.args))


#: The hash-consing table of :class:`Formula`: each formula by its (op, name, args),
#: weakly (an entry goes with its formula).  A plain dict of keyed weak references, as
#: inside ``weakref.WeakValueDictionary``, read without its Python-level ``get``.
_TABLE: dict[tuple[object, ...], weakref.KeyedRef] = {}


def _forget(ref: weakref.KeyedRef) -> None:
    """Drop the table entry of a formula that is gone (unless a new one took its key)."""
    if _TABLE.get(ref.key) is ref:
        del _TABLE[ref.key]


def sort_key(f: Formula) -> tuple[int, int, str]:
    """Order of operands inside ``&``/``|``: Boolean first, then by size and text."""
    return (0 if f.is_boolean else 1, f.size, f.key)


TRUE = Formula(Op.TRUE)
FALSE = Formula(Op.FALSE)


def ap(name: str) -> Formula:
    """The atomic proposition (or event) called ``name``."""
    if not isinstance(name, str) or not name:
        raise ValueError("an atomic proposition needs a non-empty name")
    return Formula(Op.AP, (), name)


def Not(f: Formula) -> Formula:
    """``!f``, with ``!true = false``, ``!false = true`` and ``!!f = f``."""
    if f is TRUE:
        return FALSE
    if f is FALSE:
        return TRUE
    if f.op is Op.NOT:
        return f.args[0]
    return Formula(Op.NOT, (f,))


def _nary(op: Op, unit: Formula, zero: Formula, operands: Iterable[Formula]) -> Formula:
    flat: set[Formula] = set()
    for f in operands:
        if f is zero:
            return zero
        if f is unit:
            continue
        if f.op is op:
            flat.update(f.args)
        else:
            flat.add(f)
    for f in flat:
        if f.op is Op.NOT and f.args[0] in flat:
            return zero
    if not flat:
        return unit
    if len(flat) == 1:
        return next(iter(flat))
    return Formula(op, tuple(sorted(flat, key=sort_key)))


def And(*operands: Formula) -> Formula:
    """Conjunction of any number of formulas (``And()`` is ``true``)."""
    return _nary(Op.AND, TRUE, FALSE, operands)


def Or(*operands: Formula) -> Formula:
    """Disjunction of any number of formulas (``Or()`` is ``false``)."""
    return _nary(Op.OR, FALSE, TRUE, operands)


def _ordered(a: Formula, b: Formula) -> tuple[Formula, Formula]:
    return (a, b) if sort_key(a) <= sort_key(b) else (b, a)


def Xor(a: Formula, b: Formula) -> Formula:
    """``a xor b`` (commutative: operands are kept in canonical order)."""
    return Formula(Op.XOR, _ordered(a, b))


def Equiv(a: Formula, b: Formula) -> Formula:
    """``a <-> b`` (commutative: operands are kept in canonical order)."""
    return Formula(Op.EQUIV, _ordered(a, b))


def Implies(a: Formula, b: Formula) -> Formula:
    """``a -> b``."""
    return Formula(Op.IMPLIES, (a, b))


def X(f: Formula) -> Formula:
    """Next: ``X f``."""
    return Formula(Op.X, (f,))


def F(f: Formula) -> Formula:
    """Eventually: ``F f``."""
    return Formula(Op.F, (f,))


def G(f: Formula) -> Formula:
    """Always: ``G f``."""
    return Formula(Op.G, (f,))


def U(a: Formula, b: Formula) -> Formula:
    """Strong until: ``a U b``."""
    return Formula(Op.U, (a, b))


def R(a: Formula, b: Formula) -> Formula:
    """Weak release: ``a R b``, the dual of U."""
    return Formula(Op.R, (a, b))


def W(a: Formula, b: Formula) -> Formula:
    """Weak until: ``a W b = (a U b) | G a``."""
    return Formula(Op.W, (a, b))


def M(a: Formula, b: Formula) -> Formula:
    """Strong release: ``a M b = b U (a & b)``."""
    return Formula(Op.M, (a, b))


_BUILDERS = {
    Op.NOT: Not,
    Op.X: X,
    Op.F: F,
    Op.G: G,
    Op.XOR: Xor,
    Op.EQUIV: Equiv,
    Op.IMPLIES: Implies,
    Op.U: U,
    Op.R: R,
    Op.W: W,
    Op.M: M,
}


def rebuild(f: Formula, args: Iterable[Formula]) -> Formula:
    """``make(f.op, args)``, which is ``f`` itself when the operands are ``f``'s (every
    formula comes from the builders, so rebuilding it over its own operands gives it
    back): rewriters call this on every node, most of which they leave alone."""
    args = tuple(args)
    if len(args) == len(f.args) and all(map(is_, args, f.args)):
        return f
    return make(f.op, args)


def make(op: Op, args: Iterable[Formula]) -> Formula:
    """Rebuild a node of operator ``op`` over new operands (used by rewriters)."""
    args = tuple(args)
    if op is Op.AND:
        return And(*args)
    if op is Op.OR:
        return Or(*args)
    if op in (Op.TRUE, Op.FALSE, Op.AP):
        raise ValueError(f"{op.name} has no operands")
    return _BUILDERS[op](*args)  # type: ignore[operator]
