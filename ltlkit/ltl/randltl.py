"""Random LTL formulas of an exact size, in the manner of Spot's ``randltl``.

A formula of size ``n`` is an atom (``n = 1``), a unary operator over a formula
of size ``n - 1``, or a binary operator over two formulas whose sizes add up to
``n - 1``.  Operators are drawn with weights; :data:`TEMPORAL_BIAS` weighs the
temporal operators four times as much as the Boolean ones, so that eventualities
nest under ``X`` and inside each other, which is where translators go wrong.
Randomness is an argument (a :class:`random.Random`); nothing global is touched.

Examples
--------
>>> import random
>>> f = random_formula(random.Random(1), 15, ("a", "b", "c"))
>>> f.size <= 15
True
"""

from __future__ import annotations

import random
from collections.abc import Callable, Mapping, Sequence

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

__all__ = ["random_formula", "random_formulas", "UNIFORM", "TEMPORAL_BIAS"]

Unary = Callable[[Formula], Formula]
Binary = Callable[[Formula, Formula], Formula]

#: Every operator once (Spot's default priorities are all 1).
UNIFORM: Mapping[str, int] = {
    "!": 1, "X": 1, "F": 1, "G": 1,
    "&": 1, "|": 1, "->": 1, "<->": 1, "xor": 1, "U": 1, "R": 1, "W": 1, "M": 1,
}  # fmt: skip

#: Temporal operators four times as likely as Boolean ones.
TEMPORAL_BIAS: Mapping[str, int] = {
    "!": 1, "X": 4, "F": 4, "G": 4,
    "&": 2, "|": 2, "->": 1, "<->": 1, "xor": 1, "U": 4, "R": 3, "W": 2, "M": 2,
}  # fmt: skip

_UNARY: dict[str, Unary] = {"!": Not, "X": X, "F": F, "G": G}
_BINARY: dict[str, Binary] = {
    "&": lambda a, b: And(a, b),
    "|": lambda a, b: Or(a, b),
    "->": Implies,
    "<->": Equiv,
    "xor": Xor,
    "U": U,
    "R": R,
    "W": W,
    "M": M,
}


def random_formula(
    rng: random.Random,
    size: int,
    atoms: Sequence[str],
    weights: Mapping[str, int] = TEMPORAL_BIAS,
    *,
    constants: float = 0.05,
) -> Formula:
    """A random formula of ``size`` nodes (before the constructors' free folding).

    ``constants`` is the chance that a leaf is ``true`` or ``false`` rather than an
    atom.  The constructors of :mod:`ltlkit.ltl.formula` fold ``a & a`` and the like, so
    the result may be smaller than ``size``, never larger.
    """
    if size < 1:
        raise ValueError("a formula has at least one node")
    if not atoms:
        raise ValueError("random_formula needs at least one atom")
    unary = [(op, w) for op, w in weights.items() if op in _UNARY and w > 0]
    binary = [(op, w) for op, w in weights.items() if op in _BINARY and w > 0]

    def leaf() -> Formula:
        if rng.random() < constants:
            return rng.choice((TRUE, FALSE))
        return ap(rng.choice(atoms))

    def pick(choices: list[tuple[str, int]]) -> str:
        return rng.choices([op for op, _ in choices], [w for _, w in choices])[0]

    def build(n: int) -> Formula:
        if n == 1:
            return leaf()
        if n == 2 or not binary or (unary and rng.random() < _unary_share(unary, binary)):
            if not unary:
                return build(n - 1)
            return _UNARY[pick(unary)](build(n - 1))
        left = rng.randint(1, n - 2)
        return _BINARY[pick(binary)](build(left), build(n - 1 - left))

    return build(size)


def _unary_share(unary: list[tuple[str, int]], binary: list[tuple[str, int]]) -> float:
    u = sum(w for _, w in unary)
    return u / (u + sum(w for _, w in binary))


def random_formulas(
    count: int,
    size: int,
    atoms: Sequence[str],
    *,
    seed: int = 0,
    weights: Mapping[str, int] = TEMPORAL_BIAS,
) -> list[Formula]:
    """``count`` random formulas of at most ``size`` nodes, reproducible from ``seed``."""
    rng = random.Random(seed)
    return [random_formula(rng, size, atoms, weights) for _ in range(count)]
