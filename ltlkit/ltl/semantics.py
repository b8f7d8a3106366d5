"""Ultimately periodic words u·v^ω and the semantics oracles on them.

:func:`accepts` decides whether an automaton accepts a lasso word; :func:`satisfies`
evaluates an LTL formula on it directly from the semantics.  Together they are
the oracle that the translator is tested against.  Letters are indices of the
automaton's alphabet (see :mod:`ltlkit.automata.alphabet`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from ltlkit.ltl.formula import Formula, Op


class Letters(Protocol):
    """What the semantics needs of an alphabet (:class:`ltlkit.automata.alphabet.Alphabet`)."""

    def holds(self, name: str, letter: int) -> bool:
        """Is atom ``name`` true at ``letter``?"""
        ...

    def letter_text(self, letter: int) -> str:
        """A letter for people."""
        ...

__all__ = ["Lasso", "satisfies"]


@dataclass(frozen=True)
class Lasso:
    """The infinite word ``prefix · cycle^ω`` (``cycle`` must not be empty)."""

    prefix: tuple[int, ...]
    cycle: tuple[int, ...]

    def __post_init__(self) -> None:
        if not self.cycle:
            raise ValueError("the cycle of a lasso word cannot be empty")

    def __len__(self) -> int:
        return len(self.prefix) + len(self.cycle)

    def letter(self, i: int) -> int:
        """The letter at position ``i`` (0 <= i < len)."""
        p = len(self.prefix)
        return self.prefix[i] if i < p else self.cycle[i - p]

    def successor(self, i: int) -> int:
        """The position after ``i`` in the folded word."""
        return i + 1 if i + 1 < len(self) else len(self.prefix)

    def text(self, alphabet: Letters) -> str:
        """``a; b; (c; d)^ω`` for people."""
        pre = "; ".join(alphabet.letter_text(x) for x in self.prefix)
        cyc = "; ".join(alphabet.letter_text(x) for x in self.cycle)
        return (pre + "; " if pre else "") + "(" + cyc + ")^ω"


def satisfies(f: Formula, word: Lasso, alphabet: Letters) -> bool:
    """Does ``word`` satisfy ``f`` (standard LTL semantics on infinite words)?

    Each subformula is evaluated at every position of the folded word; U and M are
    least fixpoints, R and W greatest ones, computed by iterating backwards.
    """
    succ = [word.successor(i) for i in range(len(word))]
    return _values(f, word.prefix + word.cycle, succ, alphabet, {})[0]


def _values(
    f: Formula,
    letters: tuple[int, ...],
    succ: list[int],
    alphabet: Letters,
    memo: dict[Formula, list[bool]],
) -> list[bool]:
    """The truth of ``f`` at each position of the folded word (``letters[i]`` read at
    position ``i``, then position ``succ[i]``)."""
    if f in memo:
        return memo[f]
    n = len(letters)
    op = f.op
    if op is Op.TRUE:
        out = [True] * n
    elif op is Op.FALSE:
        out = [False] * n
    elif op is Op.AP:
        assert f.name is not None
        name, holds = f.name, alphabet.holds
        out = [holds(name, x) for x in letters]
    else:
        args = [_values(a, letters, succ, alphabet, memo) for a in f.args]
        if op is Op.NOT:
            out = [not v for v in args[0]]
        elif op is Op.AND:
            out = [all(a[i] for a in args) for i in range(n)]
        elif op is Op.OR:
            out = [any(a[i] for a in args) for i in range(n)]
        elif op is Op.XOR:
            out = [args[0][i] != args[1][i] for i in range(n)]
        elif op is Op.IMPLIES:
            out = [(not args[0][i]) or args[1][i] for i in range(n)]
        elif op is Op.EQUIV:
            out = [args[0][i] == args[1][i] for i in range(n)]
        elif op is Op.X:
            out = [args[0][succ[i]] for i in range(n)]
        elif op is Op.F:  # a U' true: holds now or later
            out = _until(n, succ, [True] * n, args[0], False)
        elif op is Op.G:
            out = _until(n, succ, args[0], [False] * n, True)
        elif op is Op.U:
            out = _until(n, succ, args[0], args[1], False)
        elif op is Op.W:
            out = _until(n, succ, args[0], args[1], True)
        elif op is Op.R:
            out = _release(n, succ, args[0], args[1], True)
        elif op is Op.M:
            out = _release(n, succ, args[0], args[1], False)
        else:  # pragma: no cover
            raise AssertionError(op)
    memo[f] = out
    return out


def _until(n: int, succ: list[int], a: list[bool], b: list[bool], init: bool) -> list[bool]:
    """The fixpoint of ``val[i] = b[i] or (a[i] and val[succ[i]])`` reached from ``init``
    everywhere (``False``: the least, for U; ``True``: the greatest, for W)."""
    val = [init] * n
    changed = True
    while changed:
        changed = False
        for i in range(n - 1, -1, -1):
            v = b[i] or (a[i] and val[succ[i]])
            if v != val[i]:
                val[i] = v
                changed = True
    return val


def _release(n: int, succ: list[int], a: list[bool], b: list[bool], init: bool) -> list[bool]:
    """The fixpoint of ``val[i] = b[i] and (a[i] or val[succ[i]])`` reached from ``init``
    everywhere (``True``: the greatest, for R; ``False``: the least, for M): that of
    :func:`_until` with ``b`` staying and ``a & b`` ending it."""
    return _until(n, succ, b, [x and y for x, y in zip(a, b, strict=True)], init)
