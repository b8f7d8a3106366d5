"""Printers: Spot syntax (ASCII) and Unicode, both re-readable by :mod:`ltlkit.ltl.parser`.

Parentheses are emitted only where precedence and associativity need them, so
``parse(to_spot(f)) is f`` and ``parse(to_unicode(f)) is f`` for every formula.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from ltlkit.ltl.formula import FALSE, TRUE, And, Formula, Op, sort_key

__all__ = [
    "to_spot",
    "conjunction_text",
    "to_unicode",
    "to_spin",
    "atom_text",
    "Syntax",
    "SPOT",
    "UNICODE",
    "SPIN",
]

# Binding strength, loosest first, as in Spot's grammar.
_PREC = {
    Op.IMPLIES: 1,
    Op.EQUIV: 1,
    Op.OR: 2,
    Op.XOR: 3,
    Op.AND: 4,
    Op.U: 5,
    Op.R: 5,
    Op.W: 5,
    Op.M: 5,
    Op.NOT: 6,
    Op.X: 6,
    Op.F: 6,
    Op.G: 6,
}
_ATOMIC = 7
_RIGHT_ASSOC = frozenset({Op.IMPLIES, Op.EQUIV, Op.U, Op.R, Op.W, Op.M})

_KEYWORDS = frozenset({"true", "false", "xor", "U", "R", "V", "W", "M", "X", "F", "G"})
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
_SPLITS = re.compile(r"[FGX]*[a-z_]")
_OP_RUN = re.compile(r"[FGX]+")


@dataclass(frozen=True)
class Syntax:
    """Spellings of the operators for one printer."""

    true: str
    false: str
    ops: dict[Op, str]
    glue_unary: bool  # write "Fa" rather than "F a" when it reads back the same


SPOT = Syntax(
    true="true",
    false="false",
    ops={
        Op.NOT: "!",
        Op.AND: " & ",
        Op.OR: " | ",
        Op.XOR: " xor ",
        Op.IMPLIES: " -> ",
        Op.EQUIV: " <-> ",
        Op.X: "X",
        Op.F: "F",
        Op.G: "G",
        Op.U: " U ",
        Op.R: " R ",
        Op.W: " W ",
        Op.M: " M ",
    },
    glue_unary=True,
)

UNICODE = Syntax(
    true="⊤",
    false="⊥",
    ops={
        Op.NOT: "¬",
        Op.AND: " ∧ ",
        Op.OR: " ∨ ",
        Op.XOR: " ⊕ ",
        Op.IMPLIES: " → ",
        Op.EQUIV: " ↔ ",
        Op.X: "○",
        Op.F: "◇",
        Op.G: "□",
        Op.U: " U ",
        Op.R: " R ",
        Op.W: " W ",
        Op.M: " M ",
    },
    glue_unary=True,
)


#: Spin's (and ltl2ba's) spelling; it has no W, M or xor (see :func:`to_spin`).
SPIN = Syntax(
    true="true",
    false="false",
    ops={
        Op.NOT: "!",
        Op.AND: " && ",
        Op.OR: " || ",
        Op.IMPLIES: " -> ",
        Op.EQUIV: " <-> ",
        Op.X: "X",
        Op.F: "<>",
        Op.G: "[]",
        Op.U: " U ",
        Op.R: " V ",
    },
    glue_unary=False,  # "Xa" is an identifier for Spin: write "X a"
)


def atom_text(name: str) -> str:
    """An atom as it must be written to be read back: bare when possible, else quoted."""
    if (
        _IDENT.match(name)
        and name not in _KEYWORDS
        and not _OP_RUN.fullmatch(name)
        and not re.match(r"[FGX]+[a-z_]", name)
    ):
        return name
    return '"' + name.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _prec(f: Formula) -> int:
    return _PREC.get(f.op, _ATOMIC)


def _render(f: Formula, syn: Syntax) -> str:
    if syn is not SPOT:
        return _render_node(f, syn)
    text = f.spot_text  # state names render the same subformulas over and over
    if text is None:
        text = _render_node(f, syn)
        object.__setattr__(f, "spot_text", text)
    return text


def _render_node(f: Formula, syn: Syntax) -> str:
    op = f.op
    if op is Op.TRUE:
        return syn.true
    if op is Op.FALSE:
        return syn.false
    if op is Op.AP:
        assert f.name is not None
        return atom_text(f.name)
    prec = _PREC[op]
    if len(f.args) == 1:
        (arg,) = f.args
        text = _render(arg, syn)
        if _prec(arg) < prec:
            text = "(" + text + ")"
        op_text = syn.ops[op]
        glue = (
            not (text[0].isalnum() or text[0] == "_")
            or not op_text[-1].isalnum()
            or (syn.glue_unary and _glues(op_text, text))
        )
        return op_text + ("" if glue else " ") + text
    return _join(op, f.args, syn)


def _join(op: Op, args: Sequence[Formula], syn: Syntax) -> str:
    """The operands of a binary or n-ary ``op``, parenthesised where needed, joined."""
    prec = _PREC[op]
    parts = []
    last = len(args) - 1
    for i, arg in enumerate(args):
        text = _render(arg, syn)
        ap = _prec(arg)
        if op is Op.OR and arg.op is Op.AND:
            needs = True  # (a & b) | c reads better than a & b | c, as in Spot
        elif _prec(arg) == 5 and prec < 5:
            needs = True  # (a U b) & c, as in Spot: binary temporal operands in parentheses
        elif ap != prec:
            needs = ap < prec
        elif op in _RIGHT_ASSOC:
            # a U (b U c) prints as a U b U c; (a U b) U c and a U (b R c) keep theirs.
            needs = i < last or arg.op is not op
        else:
            needs = i > 0 or arg.op is not op
        parts.append("(" + text + ")" if needs else text)
    return syn.ops[op].join(parts)


def _glues(op_text: str, operand: str) -> bool:
    """Would ``op_text + operand`` lex back as the operator applied to the operand?"""
    if op_text not in ("X", "F", "G"):
        return not op_text[-1].isalnum()
    word = re.match(r"[A-Za-z0-9_]*", operand)
    assert word is not None
    w = word.group(0)
    if _OP_RUN.fullmatch(w):
        return True
    split = _SPLITS.match(w)
    if split is None:
        return False
    return w[split.end() - 1 :] not in _KEYWORDS


def to_spot(f: Formula) -> str:
    """The formula in Spot's ASCII syntax, e.g. ``G(a -> F b)`` is ``G(a -> Fb)``."""
    return _render(f, SPOT)


def conjunction_text(parts: Sequence[Formula]) -> str:
    """``to_spot(And(*parts))`` without making the conjunction (the translator names
    every state of a TGBA by its obligations, and keeps few of those names)."""
    if not parts:
        return SPOT.true
    members = set(parts)
    if len(members) < len(parts) or any(p.op is Op.AND for p in parts):
        return to_spot(And(*parts))  # repeated or nested operands: And() sorts them out
    if any(p.op is Op.NOT and p.args[0] in members for p in parts) or FALSE in members:
        return SPOT.false
    kept = [p for p in parts if p is not TRUE]
    if len(kept) <= 1:
        return to_spot(kept[0]) if kept else SPOT.true
    return _join(Op.AND, sorted(kept, key=sort_key), SPOT)


def _spin_operators(f: Formula) -> Formula:
    """``f`` with W, M and xor rewritten into the operators Spin has."""
    from ltlkit.ltl.formula import Equiv, Not, Or, R, U, make

    args = [_spin_operators(a) for a in f.args]
    if f.op is Op.W:  # a W b = b R (a | b)
        return R(args[1], Or(args[0], args[1]))
    if f.op is Op.M:  # a M b = b U (a & b)
        return U(args[1], And(args[0], args[1]))
    if f.op is Op.XOR:
        return Not(Equiv(args[0], args[1]))
    return make(f.op, args) if args else f


def to_spin(f: Formula) -> str:
    """The formula in Spin's syntax, which ltl2ba reads: ``[]``, ``<>``, ``&&``, ``||``, ``V``.

    Spin has no ``W``, ``M`` or ``xor``; they are rewritten (``a W b`` as
    ``b V (a || b)``, ``a M b`` as ``b U (a && b)``, ``a xor b`` as ``!(a <-> b)``),
    so the text is equivalent to ``f``, not always identical when read back.

    >>> from ltlkit.ltl.parser import parse
    >>> to_spin(parse("G(a -> F b) & (c W d)"))
    '[](a -> <>b) && (d V (c || d))'
    """
    return _render(_spin_operators(f), SPIN)


def to_unicode(f: Formula) -> str:
    """The formula with Unicode operators, e.g. ``□(a → ◇b)``."""
    return _render(f, UNICODE)
