"""Ultimately periodic words u·v^ω and the semantics oracles on them.

:func:`accepts` decides whether an automaton accepts a lasso word; :func:`satisfies`
evaluates an LTL formula on it directly from the semantics.  Together they are
the oracle that the translator is tested against.  Letters are indices of the
automaton's alphabet (see :mod:`ltlkit.alphabet`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ltlkit.alphabet import Alphabet
from ltlkit.automaton import Automaton
from ltlkit.formula import Formula, Op

__all__ = ["Lasso", "accepts", "satisfies", "accepts_finite"]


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

    def text(self, alphabet: Alphabet) -> str:
        """``a; b; (c; d)^ω`` for people."""
        pre = "; ".join(alphabet.letter_text(x) for x in self.prefix)
        cyc = "; ".join(alphabet.letter_text(x) for x in self.cycle)
        return (pre + "; " if pre else "") + "(" + cyc + ")^ω"


def accepts(aut: Automaton, word: Lasso) -> bool:
    """Does the ω-automaton ``aut`` have an accepting run on ``word``?

    The product of the automaton with the word's positions is a finite graph; the
    word is accepted iff a reachable strongly connected component of it lies on
    the cycle positions, has an edge, and visits every acceptance set.
    """
    if aut.semantics != "omega":
        raise ValueError("accepts() is for ω-automata; use accepts_finite() for finite words")
    from ltlkit.scc import strongly_connected_components

    number: dict[tuple[int, int], int] = {}
    succ: list[dict[int, int]] = []  # product node -> {successor: marks}

    def node(q: int, i: int) -> int:
        key = (q, i)
        found = number.get(key)
        if found is None:
            found = number[key] = len(succ)
            succ.append({})
            todo.append(key)
        return found

    todo: list[tuple[int, int]] = []
    for q in aut.initial:
        node(q, 0)
    while todo:
        q, i = todo.pop()
        here = number[(q, i)]
        letter = word.letter(i)
        j = word.successor(i)
        for e in aut.successors(q, letter):
            there = node(e.dst, j)
            out = succ[here]
            out[there] = out.get(there, 0) | e.marks | aut.state_marks[q]
    want = (1 << aut.num_sets) - 1
    for comp in strongly_connected_components([list(d) for d in succ]):
        members = set(comp)
        cyclic, got = False, 0
        for u in comp:
            for v, marks in succ[u].items():
                if v in members:
                    cyclic = True
                    got |= marks
        if cyclic and got & want == want:
            return True
    return False


def accepts_finite(aut: Automaton, word: Sequence[int]) -> bool:
    """Does the finite-word automaton ``aut`` accept ``word`` (end in a marked state)?"""
    current = set(aut.initial)
    for letter in word:
        current = {e.dst for q in current for e in aut.successors(q, letter)}
        if not current:
            return False
    return any(aut.state_marks[q] & 1 for q in current)


def satisfies(f: Formula, word: Lasso, alphabet: Alphabet) -> bool:
    """Does ``word`` satisfy ``f`` (standard LTL semantics on infinite words)?

    Each subformula is evaluated at every position of the folded word; U and M are
    least fixpoints, R and W greatest ones, computed by iterating backwards.
    """
    return _values(f, word, alphabet, {})[0]


def _values(
    f: Formula, word: Lasso, alphabet: Alphabet, memo: dict[Formula, list[bool]]
) -> list[bool]:
    if f in memo:
        return memo[f]
    n = len(word)
    op = f.op
    succ = [word.successor(i) for i in range(n)]
    if op is Op.TRUE:
        out = [True] * n
    elif op is Op.FALSE:
        out = [False] * n
    elif op is Op.AP:
        assert f.name is not None
        out = [alphabet.holds(f.name, word.letter(i)) for i in range(n)]
    else:
        args = [_values(a, word, alphabet, memo) for a in f.args]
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
        elif op is Op.F:
            out = _fixpoint(n, succ, [False] * n, lambda i, nxt: args[0][i] or nxt)
        elif op is Op.G:
            out = _fixpoint(n, succ, [True] * n, lambda i, nxt: args[0][i] and nxt)
        elif op is Op.U:
            a, b = args
            out = _fixpoint(n, succ, [False] * n, lambda i, nxt: b[i] or (a[i] and nxt))
        elif op is Op.W:
            a, b = args
            out = _fixpoint(n, succ, [True] * n, lambda i, nxt: b[i] or (a[i] and nxt))
        elif op is Op.R:
            a, b = args
            out = _fixpoint(n, succ, [True] * n, lambda i, nxt: b[i] and (a[i] or nxt))
        elif op is Op.M:
            a, b = args
            out = _fixpoint(n, succ, [False] * n, lambda i, nxt: b[i] and (a[i] or nxt))
        else:  # pragma: no cover
            raise AssertionError(op)
    memo[f] = out
    return out


def _fixpoint(n: int, succ: list[int], init: list[bool], step) -> list[bool]:  # type: ignore[no-untyped-def]
    """Iterate ``val[i] = step(i, val[succ(i)])`` from ``init`` until it is stable."""
    val = list(init)
    changed = True
    while changed:
        changed = False
        for i in range(n - 1, -1, -1):
            v = step(i, val[succ[i]])
            if v != val[i]:
                val[i] = v
                changed = True
    return val
