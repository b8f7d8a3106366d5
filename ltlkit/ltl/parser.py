"""Parse LTL formulas (Spot syntax and the paper's symbols) into :class:`Formula`.

The grammar is ``grammars/ltl.lark``.  Every syntax error is one
:class:`~ltlkit.errors.LtlSyntaxError` carrying the line, the column, the source
line with a caret under the offending character, and what was expected.  Lines
end at ``\n`` only, as lark counts them, so line, column and caret agree for any
text; formulas longer than :data:`MAX_LENGTH` characters or nested deeper than
:data:`MAX_DEPTH` operators are refused (``docs/cli.md``).

Examples
--------
>>> str(parse('□(◇ "R1 to D1" ∧ ◇b)'))
'G(F"R1 to D1" & Fb)'
"""

from __future__ import annotations

import re
from collections.abc import Callable

from lark import Lark, Token, Tree
from lark.exceptions import (
    UnexpectedCharacters,
    UnexpectedEOF,
    UnexpectedInput,
    UnexpectedToken,
)

from ltlkit.errors import LtlSyntaxError
from ltlkit.grammars import load, split_lines
from ltlkit.ltl.formula import (
    FALSE,
    TRUE,
    And,
    Equiv,
    F,
    Formula,
    G,
    Implies,
    M,
    Not,
    Or,
    R,
    U,
    W,
    X,
    Xor,
    ap,
)

__all__ = ["parse", "parse_many", "MAX_DEPTH", "MAX_LENGTH"]

_SPLIT = re.compile(r"([FGX]+)([a-z_][A-Za-z0-9_]*)\Z")
_PREFIX = {"F": F, "G": G, "X": X}

# What each terminal means, for "expected ..." in error messages.
_TERMINAL_NAMES = {
    "IMPLIES": "'->'",
    "EQUIV": "'<->'",
    "OR": "'|'",
    "XOR": "'xor'",
    "AND": "'&'",
    "UNTIL": "'U'",
    "RELEASE": "'R'",
    "RELEASE_V": "'V'",
    "WEAK": "'W'",
    "STRONG": "'M'",
    "NOT": "'!'",
    "EVENTUALLY": "'F'",
    "ALWAYS": "'G'",
    "NEXT": "'X'",
    "PREFIXES": "'F', 'G' or 'X'",
    "TRUE": "'true'",
    "TRUE_SYMBOL": "'true'",
    "FALSE": "'false'",
    "FALSE_SYMBOL": "'false'",
    "XOR_SYMBOL": "'xor'",
    "WORD": "an atomic proposition",
    "STRING": "a quoted atom",
    "LPAR": "'('",
    "RPAR": "')'",
    "$END": "the end of the formula",
}
_OPERAND_START = {
    "NOT",
    "EVENTUALLY",
    "ALWAYS",
    "NEXT",
    "PREFIXES",
    "TRUE",
    "FALSE",
    "WORD",
    "TRUE_SYMBOL",
    "FALSE_SYMBOL",
    "STRING",
    "LPAR",
}


def _apply_prefixes(letters: str, f: Formula) -> Formula:
    for letter in reversed(letters):
        f = _PREFIX[letter](f)
    return f


def _operands(items: tuple[Formula | Token, ...]) -> list[Formula]:
    """The operands of a flat chain ``a OP b OP c`` (every other child)."""
    return [f for f in items[::2] if isinstance(f, Formula)]


def _word(tok: Token) -> Formula:
    split = _SPLIT.match(tok)
    if split:
        tail = split.group(2)
        operand = {"true": TRUE, "false": FALSE}.get(tail) or ap(tail)
        return _apply_prefixes(split.group(1), operand)
    return ap(str(tok))


def _quoted(tok: Token) -> Formula:
    text = re.sub(r"\\(.)", r"\1", tok[1:-1])
    if not text:
        raise ValueError("an atom cannot be the empty string")
    return ap(text)


def _xor(*items: Formula | Token) -> Formula:
    first, *rest = _operands(items)
    for f in rest:
        first = Xor(first, f)
    return first


# How each node of the parse tree (named by the aliases of the grammar) becomes a
# formula, given its children (subformulas, and the tokens of its operators).
_BUILD: dict[str, Callable[..., Formula]] = {
    "word": _word,
    "quoted": _quoted,
    "true": lambda _tok: TRUE,
    "false": lambda _tok: FALSE,
    "not_": lambda _op, f: Not(f),
    "eventually": lambda _op, f: F(f),
    "always": lambda _op, f: G(f),
    "next_": lambda _op, f: X(f),
    "prefixes": lambda ops, f: _apply_prefixes(str(ops), f),
    "and_": lambda *items: And(*_operands(items)),
    "or_": lambda *items: Or(*_operands(items)),
    "xor": _xor,
    "implies": lambda a, _op, b: Implies(a, b),
    "equiv": lambda a, _op, b: Equiv(a, b),
    "until": lambda a, _op, b: U(a, b),
    "release": lambda a, _op, b: R(a, b),
    "weak_until": lambda a, _op, b: W(a, b),
    "strong_release": lambda a, _op, b: M(a, b),
}


def _to_formula(tree: Tree[Token], max_depth: int) -> Formula | int:
    """The hash-consed formula of a parse tree, children first, without recursion; or
    the tree's nesting depth when it passes ``max_depth`` (nothing is built then)."""
    order = []
    stack = [(tree, 1)]
    deepest = 0
    while stack:  # pre-order: every node before its descendants
        node, depth = stack.pop()
        order.append(node)
        if depth > deepest:
            deepest = depth
        stack.extend((c, depth + 1) for c in node.children if isinstance(c, Tree))
    if deepest > max_depth:
        return deepest
    value: dict[int, Formula] = {}
    for node in reversed(order):
        args = [value[id(c)] if isinstance(c, Tree) else c for c in node.children]
        value[id(node)] = _BUILD[node.data](*args)
    return value[id(tree)]


def _lark() -> Lark:
    return load(
        "ltl",
        lexer="basic",
        propagate_positions=False,
        maybe_placeholders=False,
    )


def _describe(expected: set[str]) -> str:
    names = sorted({_TERMINAL_NAMES.get(t, repr(t)) for t in expected})
    if expected and expected <= _OPERAND_START | {"$END"} and expected & _OPERAND_START:
        return "an operand (an atom, 'true', 'false', '(' or a unary operator)"
    if len(names) > 6:
        names = names[:6] + ["..."]
    return ", ".join(names)


def _visible(line: str) -> str:
    """The line with every unprintable character shown as one '?' (the caret stays put)."""
    return "".join(c if c.isprintable() else "?" for c in line)


def _error(text: str, exc: UnexpectedInput, source: str | None, line_offset: int) -> LtlSyntaxError:
    line = getattr(exc, "line", None)
    column = getattr(exc, "column", None)
    if isinstance(exc, UnexpectedEOF) or line is None or line < 1:
        lines = split_lines(text)
        line = len(lines)
        column = len(lines[-1]) + 1
        what = "the formula ends too early"
        tokens = getattr(exc, "expected", None)
        expected = _describe(set(tokens)) if tokens else "more input"
    elif isinstance(exc, UnexpectedToken):
        tok = exc.token
        if tok.type == "$END":
            what = "the formula ends too early"
            lines = split_lines(text)
            line, column = len(lines), len(lines[-1]) + 1
        else:
            what = f"unexpected {tok!s:.20}"
            if tok.type == "RPAR":
                what = "unbalanced ')'"
        expected = _describe(set(exc.expected))
    else:
        assert isinstance(exc, UnexpectedCharacters)
        pos = exc.pos_in_stream or 0
        char = text[pos] if pos < len(text) else "?"
        what = f"unexpected character {char!r}"
        expected = _describe(set(exc.allowed or ()))
    assert column is not None
    lines = split_lines(text)
    source_line = _visible(lines[line - 1] if line <= len(lines) else "")
    caret = " " * (column - 1) + "^"
    message = f"syntax error: {what}; expected {expected}\n  {source_line}\n  {caret}"
    if "(" in text and text.count("(") > text.count(")") and what.endswith("too early"):
        message = f"syntax error: unbalanced '(': a ')' is missing\n  {source_line}\n  {caret}"
    return LtlSyntaxError(message, file=source, line=line + line_offset, column=column)


#: The deepest nesting of operators accepted (a chain of one associative operator,
#: ``a & b & …``, is one level however long).
MAX_DEPTH = 1000
#: The longest formula text accepted, in characters (parsing takes about 6 µs each).
MAX_LENGTH = 100_000

_SURROGATE = re.compile("[\ud800-\udfff]")


def parse(text: str, *, source: str | None = None, line_offset: int = 0) -> Formula:
    """Parse one formula.

    Parameters
    ----------
    text:
        The formula, in Spot syntax or with the paper's symbols (``◇ □ ○ ¬ ∧ ∨ → ↔``).
    source:
        The file the text comes from, for error messages.
    line_offset:
        Added to line numbers in error messages (the formula's line in ``source`` minus 1).

    Raises
    ------
    LtlSyntaxError
        The only exception raised for any input string.
    """
    if not isinstance(text, str):
        raise LtlSyntaxError("a formula must be a string", file=source)
    if not text.strip():
        raise LtlSyntaxError(
            "syntax error: the formula is empty", file=source, line=1 + line_offset, column=1
        )
    if len(text) > MAX_LENGTH:
        raise LtlSyntaxError(
            f"the formula is {len(text):,} characters long, more than {MAX_LENGTH:,}; "
            "split it into several formulas",
            file=source,
            line=1 + line_offset,
            column=1,
        )
    bad = _SURROGATE.search(text)
    if bad is not None:
        lines = split_lines(text[: bad.start()])
        raise LtlSyntaxError(
            f"the formula holds a byte that is not UTF-8 text "
            f"(0x{(ord(bad.group()) - 0xDC00) & 0xFF:02x})",
            file=source,
            line=len(lines) + line_offset,
            column=len(lines[-1]) + 1,
        )
    try:
        tree = _lark().parse(text)
        result = _to_formula(tree, MAX_DEPTH)
        if isinstance(result, int):
            raise LtlSyntaxError(
                f"the formula is nested {result} operators deep, more than {MAX_DEPTH}; "
                "split it into several formulas",
                file=source,
                line=1 + line_offset,
                column=1,
            )
    except UnexpectedInput as exc:
        raise _error(text, exc, source, line_offset) from None
    except ValueError as exc:  # an atom that cannot be one
        raise LtlSyntaxError(
            f"syntax error: {exc}", file=source, line=1 + line_offset, column=1
        ) from None
    except RecursionError:
        raise LtlSyntaxError(
            "the formula is nested too deeply", file=source, line=1 + line_offset, column=1
        ) from None
    assert isinstance(result, Formula)
    return result


def parse_many(
    text: str, *, source: str | None = None
) -> list[tuple[int, Formula | LtlSyntaxError]]:
    """Parse one formula per line (blank lines and ``#`` comments skipped).

    Lines end at ``\n`` only, as lark counts them (:func:`ltlkit.grammars.split_lines`).
    Returns ``(line number, formula)`` pairs; a bad line gives its
    :class:`LtlSyntaxError` in place of a formula, so the caller can report it and
    go on with the others.
    """
    out: list[tuple[int, Formula | LtlSyntaxError]] = []
    for number, line in enumerate(split_lines(text), start=1):
        body = line.strip()
        if not body or body.startswith("#"):
            continue
        try:
            out.append((number, parse(line, source=source, line_offset=number - 1)))
        except LtlSyntaxError as exc:
            out.append((number, exc))
    return out
