"""The small template language of the pattern library (``ltlkit/patterns/patterns.toml``).

A template is LTL text in Spot syntax with placeholders and three variadic
constructs, expanded to plain text and then parsed by :func:`ltlkit.ltl.parser.parse`:

``{x}``
    the atom bound to parameter ``x`` (written bare or double-quoted as needed).
``{l[k]}``
    the ``k``-th atom (1-based) of list parameter ``l``; ``k`` is an index expression.
``AND[i=a..b](body)``, ``OR[i=a..b](body)``
    ``body`` once for each ``i`` from ``a`` to ``b``, each copy in parentheses, joined
    by ``&`` (resp. ``|``); an empty range gives ``true`` (resp. ``false``).
``NEST[i=a..b](step; base)``
    a right fold: start from ``base``, then for ``i`` from ``b`` down to ``a`` put the
    text so far, in parentheses, in place of ``@`` in ``step``.  For example
    ``NEST[i=1..n-1](F({l[i]} & @); F {l[n]})`` is ``F(l1 & F(l2 & ... F ln))``.

Index expressions are integers, names and parentheses combined with ``+``, ``-`` and
``%``.  The names are the loop variables in scope, the pattern's count parameters,
and ``n``, the length of the list parameter.  ``%`` wraps around 1-based, as in the
``l_{(i+1)%n}`` of Menghi et al. (2019): ``k % m`` is ``((k - 1) mod m) + 1``, so
``(i+1)%n`` is the successor of ``i`` in the cycle ``1..n``.  Every construct's
output is parenthesised, so templates never depend on precedence across a construct.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from ltlkit.errors import LtlkitError
from ltlkit.ltl.printer import atom_text

__all__ = ["Template", "TemplateError", "compile_template"]


class TemplateError(LtlkitError):
    """A template that does not follow the template language (a bug in the library)."""


# Index expressions -------------------------------------------------------------

_INDEX_TOKEN = re.compile(r"\s*(?:(\d+)|([A-Za-z_]\w*)|([-+%()]))")

# An index expression as a tree: ("int", v) | ("name", s) | (op, left, right) | ("neg", e)
IndexExpr = tuple[object, ...]


def _parse_index(text: str) -> IndexExpr:
    tokens: list[str] = []
    pos = 0
    text = text.rstrip()
    while pos < len(text):
        m = _INDEX_TOKEN.match(text, pos)
        if not m:
            raise TemplateError(f"bad index expression {text!r}")
        tokens.append(m.group(m.lastindex or 0))
        pos = m.end()
    if not tokens:
        raise TemplateError("empty index expression")
    at = 0

    def peek() -> str | None:
        return tokens[at] if at < len(tokens) else None

    def take() -> str:
        nonlocal at
        if at >= len(tokens):
            raise TemplateError(f"index expression {text!r} ends too early")
        at += 1
        return tokens[at - 1]

    def factor() -> IndexExpr:
        tok = take()
        if tok.isdigit():
            return ("int", int(tok))
        if tok == "(":
            inner = expr()
            if take() != ")":
                raise TemplateError(f"unbalanced parenthesis in {text!r}")
            return inner
        if tok == "-":
            return ("neg", factor())
        if re.fullmatch(r"[A-Za-z_]\w*", tok):
            return ("name", tok)
        raise TemplateError(f"unexpected {tok!r} in index expression {text!r}")

    def term() -> IndexExpr:
        left = factor()
        while peek() == "%":
            take()
            left = ("%", left, factor())
        return left

    def expr() -> IndexExpr:
        left = term()
        while peek() in ("+", "-"):
            op = take()
            left = (op, left, term())
        return left

    tree = expr()
    if at != len(tokens):
        raise TemplateError(f"unexpected {tokens[at]!r} in index expression {text!r}")
    return tree


def _names_of(e: IndexExpr) -> set[str]:
    if e[0] == "name":
        return {str(e[1])}
    if e[0] == "int":
        return set()
    return set().union(*(_names_of(x) for x in e[1:]))  # type: ignore[arg-type]


def _eval(e: IndexExpr, env: Mapping[str, int]) -> int:
    kind = e[0]
    if kind == "int":
        return int(e[1])  # type: ignore[call-overload]
    if kind == "name":
        return env[str(e[1])]
    if kind == "neg":
        return -_eval(e[1], env)  # type: ignore[arg-type]
    a = _eval(e[1], env)  # type: ignore[arg-type]
    b = _eval(e[2], env)  # type: ignore[arg-type]
    if kind == "+":
        return a + b
    if kind == "-":
        return a - b
    if b <= 0:
        raise TemplateError("wrap-around % by a number below 1")
    return (a - 1) % b + 1


# Template trees ------------------------------------------------------------------


@dataclass(frozen=True)
class _Text:
    text: str


@dataclass(frozen=True)
class _Atom:
    name: str


@dataclass(frozen=True)
class _Item:
    name: str
    index: IndexExpr


@dataclass(frozen=True)
class _Hole:
    pass


@dataclass(frozen=True)
class _Join:
    op: str  # "&" or "|"
    var: str
    lo: IndexExpr
    hi: IndexExpr
    body: tuple[_Node, ...]


@dataclass(frozen=True)
class _Nest:
    var: str
    lo: IndexExpr
    hi: IndexExpr
    step: tuple[_Node, ...]
    base: tuple[_Node, ...]


_Node = _Text | _Atom | _Item | _Hole | _Join | _Nest

_CONSTRUCT = re.compile(r"\b(AND|OR|NEST)\[\s*([A-Za-z_]\w*)\s*=\s*([^\]]*?)\.\.([^\]]*)\]\s*\(")
_PLACEHOLDER = re.compile(r"\{\s*([A-Za-z_]\w*)\s*(?:\[([^\]]*)\])?\s*\}")


def _closing(text: str, start: int) -> int:
    """The index of the ')' that closes the '(' just before ``start``."""
    depth = 1
    for i in range(start, len(text)):
        if text[i] == "(":
            depth += 1
        elif text[i] == ")":
            depth -= 1
            if depth == 0:
                return i
    raise TemplateError(f"unbalanced '(' in template {text!r}")


def _split_semicolon(text: str) -> tuple[str, str]:
    depth = 0
    for i, ch in enumerate(text):
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch == ";" and depth == 0:
            return text[:i], text[i + 1 :]
    raise TemplateError(f"NEST needs 'step; base', got {text!r}")


def _parse(text: str) -> tuple[_Node, ...]:
    nodes: list[_Node] = []
    pos = 0
    buf: list[str] = []

    def flush() -> None:
        if buf:
            nodes.append(_Text("".join(buf)))
            buf.clear()

    while pos < len(text):
        ch = text[pos]
        m = _CONSTRUCT.match(text, pos) if ch in "AON" else None
        if m:
            flush()
            end = _closing(text, m.end())
            inner = text[m.end() : end]
            kind, var = m.group(1), m.group(2)
            lo, hi = _parse_index(m.group(3)), _parse_index(m.group(4))
            if kind == "NEST":
                step, base = _split_semicolon(inner)
                nodes.append(_Nest(var, lo, hi, _parse(step), _parse(base)))
            else:
                nodes.append(_Join("&" if kind == "AND" else "|", var, lo, hi, _parse(inner)))
            pos = end + 1
        elif ch == "{":
            flush()
            p = _PLACEHOLDER.match(text, pos)
            if not p:
                raise TemplateError(f"bad placeholder at {text[pos:pos + 20]!r}")
            if p.group(2) is None:
                nodes.append(_Atom(p.group(1)))
            else:
                nodes.append(_Item(p.group(1), _parse_index(p.group(2))))
            pos = p.end()
        elif ch == "@":
            flush()
            nodes.append(_Hole())
            pos += 1
        elif ch in "}[];":
            raise TemplateError(f"unexpected {ch!r} in template {text!r}")
        else:
            buf.append(ch)
            pos += 1
    flush()
    return tuple(nodes)


def _check(
    nodes: Sequence[_Node],
    atoms: set[str],
    lists: set[str],
    ints: set[str],
    in_step: bool,
    used: set[str],
) -> None:
    def names_ok(e: IndexExpr) -> None:
        unknown = _names_of(e) - ints
        if unknown:
            raise TemplateError(f"index expression uses unknown name(s) {sorted(unknown)}")
        used.update(_names_of(e))

    for node in nodes:
        if isinstance(node, _Atom):
            if node.name not in atoms:
                raise TemplateError(f"placeholder {{{node.name}}} names no atom parameter")
            used.add(node.name)
        elif isinstance(node, _Item):
            if node.name not in lists:
                raise TemplateError(f"placeholder {{{node.name}[...]}} names no list parameter")
            names_ok(node.index)
            used.add(node.name)
        elif isinstance(node, _Hole):
            if not in_step:
                raise TemplateError("'@' outside the step of a NEST")
        elif isinstance(node, _Join):
            names_ok(node.lo)
            names_ok(node.hi)
            _check(node.body, atoms, lists, ints | {node.var}, False, used)
        elif isinstance(node, _Nest):
            names_ok(node.lo)
            names_ok(node.hi)
            _check(node.step, atoms, lists, ints | {node.var}, True, used)
            _check(node.base, atoms, lists, ints, False, used)


def _expand(
    nodes: Sequence[_Node],
    atoms: Mapping[str, str],
    lists: Mapping[str, Sequence[str]],
    env: Mapping[str, int],
    hole: str | None,
) -> str:
    out: list[str] = []
    for node in nodes:
        if isinstance(node, _Text):
            out.append(node.text)
        elif isinstance(node, _Atom):
            out.append(atom_text(atoms[node.name]))
        elif isinstance(node, _Item):
            items = lists[node.name]
            k = _eval(node.index, env)
            if not 1 <= k <= len(items):
                raise TemplateError(
                    f"index {k} of {node.name} is outside 1..{len(items)}"
                )
            out.append(atom_text(items[k - 1]))
        elif isinstance(node, _Hole):
            assert hole is not None
            out.append("(" + hole + ")")
        elif isinstance(node, _Join):
            lo, hi = _eval(node.lo, env), _eval(node.hi, env)
            parts = [
                "(" + _expand(node.body, atoms, lists, {**env, node.var: i}, None) + ")"
                for i in range(lo, hi + 1)
            ]
            empty = "true" if node.op == "&" else "false"
            out.append("(" + f" {node.op} ".join(parts) + ")" if parts else empty)
        else:
            lo, hi = _eval(node.lo, env), _eval(node.hi, env)
            acc = _expand(node.base, atoms, lists, env, None)
            for i in range(hi, lo - 1, -1):
                acc = _expand(node.step, atoms, lists, {**env, node.var: i}, acc)
            out.append("(" + acc + ")")
    return "".join(out)


@dataclass(frozen=True)
class Template:
    """A compiled template: :meth:`expand` gives the LTL text for bound parameters."""

    source: str
    nodes: tuple[_Node, ...]

    def expand(
        self,
        atoms: Mapping[str, str],
        lists: Mapping[str, Sequence[str]],
        ints: Mapping[str, int],
    ) -> str:
        """The template's text with every placeholder and construct expanded.

        ``atoms`` binds atom parameters, ``lists`` list parameters and ``ints`` the
        index names (count parameters and ``n``).
        """
        return _expand(self.nodes, atoms, lists, ints, None)


def compile_template(
    text: str, *, atoms: set[str], lists: set[str], ints: set[str]
) -> Template:
    """Parse ``text`` and check that it uses exactly the given parameter names.

    Raises
    ------
    TemplateError
        The template is malformed, names an unknown parameter, or leaves a
        declared atom or list parameter unused.
    """
    nodes = _parse(text)
    used: set[str] = set()
    _check(nodes, atoms, lists, ints, False, used)
    unused = (atoms | lists) - used
    if unused:
        raise TemplateError(f"template never uses parameter(s) {sorted(unused)}")
    return Template(text, nodes)
