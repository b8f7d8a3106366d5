"""Many lasso words evaluated at once, one bit per position (bit-parallel semantics).

The positions of every word of a bundle, laid end to end, are the bits of one
integer; the truth of a formula at every position of every word is one such
integer, so ``&``, ``|`` and ``!`` are single operations and ``X`` is a shift
(with each word's last position reading its cycle's first).  ``U``, ``W``, ``R``,
``M``, ``F`` and ``G`` are the fixpoints of :func:`ltlkit.ltl.semantics.satisfies`
iterated on whole integers: at most as many rounds as the longest word has
positions.  The translator's containment checks evaluate the same 32 short words
on every subformula they meet (docs/translator.md, step 1); this does it in a
few dozen integer operations per operator instead of a loop over the words and
their positions.
"""

from __future__ import annotations

from collections.abc import Sequence

from ltlkit.ltl.formula import Formula, Op
from ltlkit.ltl.semantics import Lasso, Letters

__all__ = ["WordBundle"]


class WordBundle:
    """The truth of formulas on a fixed sequence of lasso words.

    ``bundle.models(f)`` has bit ``k`` set iff the ``k``-th word satisfies ``f``
    (as :func:`ltlkit.ltl.semantics.satisfies` decides); values are kept between
    calls, so shared subformulas are evaluated once."""

    def __init__(self, words: Sequence[Lasso], alphabet: Letters) -> None:
        self._alphabet = alphabet
        letters: list[int] = []
        starts: list[int] = []
        not_last = 0
        #: cycle length -> the bits of the cycles' first positions of that length
        loops: dict[int, int] = {}
        for w in words:
            first = len(letters)
            starts.append(first)
            letters.extend(w.prefix + w.cycle)
            last = len(letters) - 1
            not_last |= ((1 << (last - first)) - 1) << first
            loop = first + len(w.prefix)
            loops[len(w.cycle)] = loops.get(len(w.cycle), 0) | 1 << loop
        self._letters = letters
        self._starts = starts
        self._start_bits = sum(1 << p for p in starts)
        self._not_last = not_last
        self._loops = tuple(loops.items())
        self._all = (1 << len(letters)) - 1
        self._rounds = max((len(w) for w in words), default=0) + 1
        self._memo: dict[Formula, int] = {}
        self._atoms: dict[str, int] = {}

    def models(self, f: Formula) -> int:
        """Bit ``k`` set iff the ``k``-th word satisfies ``f``."""
        v = self.values(f)
        return sum(1 << k for k, p in enumerate(self._starts) if v >> p & 1)

    def at_start(self, f: Formula) -> int:
        """The bits of the words' first positions where ``f`` holds: which words
        satisfy ``f``, at the bits of :meth:`values` (for comparing verdicts)."""
        return self.values(f) & self._start_bits

    def values(self, f: Formula) -> int:
        """The truth of ``f`` at every position of every word, as bits."""
        found = self._memo.get(f)
        if found is None:
            found = self._memo[f] = self._evaluate(f)
        return found

    def _next(self, v: int) -> int:
        """``X``: each position takes its successor's value."""
        out = (v >> 1) & self._not_last
        for length, loop in self._loops:  # a word's last position reads its cycle's first
            out |= (v & loop) << (length - 1)
        return out

    def _least(self, stay: int, done: int) -> int:
        """The least fixpoint of ``y = done | (stay & X y)`` (``stay U done``)."""
        return self._fixpoint(stay, done, done)

    def _greatest(self, stay: int, done: int) -> int:
        """The greatest fixpoint of ``y = done | (stay & X y)`` (``stay W done``)."""
        return self._fixpoint(stay, done, self._all)

    def _fixpoint(self, stay: int, done: int, y: int) -> int:
        """``y = done | (stay & X y)`` iterated from ``y`` until it is stable."""
        for _ in range(self._rounds):
            nxt = done | (stay & self._next(y))
            if nxt == y:
                break
            y = nxt
        return y

    def _evaluate(self, f: Formula) -> int:
        op = f.op
        if op is Op.TRUE:
            return self._all
        if op is Op.FALSE:
            return 0
        if op is Op.AP:
            assert f.name is not None
            return self._atom(f.name)
        args = [self.values(a) for a in f.args]
        if op is Op.NOT:
            return self._all & ~args[0]
        if op is Op.AND:
            out = self._all
            for a in args:
                out &= a
            return out
        if op is Op.OR:
            out = 0
            for a in args:
                out |= a
            return out
        if op is Op.XOR:
            return args[0] ^ args[1]
        if op is Op.IMPLIES:
            return (self._all & ~args[0]) | args[1]
        if op is Op.EQUIV:
            return self._all & ~(args[0] ^ args[1])
        if op is Op.X:
            return self._next(args[0])
        if op is Op.F:
            return self._least(self._all, args[0])
        if op is Op.G:
            return self._greatest(args[0], 0)
        if op is Op.U:
            return self._least(args[0], args[1])
        if op is Op.W:
            return self._greatest(args[0], args[1])
        if op is Op.R:  # b & (a | X y): greatest, with b staying and a & b ending it
            return self._greatest(args[1], args[0] & args[1])
        if op is Op.M:
            return self._least(args[1], args[0] & args[1])
        raise AssertionError(op)  # pragma: no cover

    def _atom(self, name: str) -> int:
        found = self._atoms.get(name)
        if found is None:
            holds = self._alphabet.holds
            found = sum(1 << i for i, x in enumerate(self._letters) if holds(name, x))
            self._atoms[name] = found
        return found
