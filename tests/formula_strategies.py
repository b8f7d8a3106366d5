"""Hypothesis strategies for LTL formulas and lasso words (shared by the tests)."""

from __future__ import annotations

from hypothesis import strategies as st

from ltlkit.automata.alphabet import Alphabet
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
from ltlkit.ltl.semantics import Lasso

ATOMS = ("a", "b", "c", "d")

_UNARY = (Not, X, F, G)
_BINARY = (And, Or, U, R, W, M, Implies, Equiv, Xor)


def formulas(atoms: tuple[str, ...] = ATOMS, max_leaves: int = 7) -> st.SearchStrategy[Formula]:
    """Random LTL formulas over ``atoms`` with all operators (size about 2x leaves)."""
    leaves = st.sampled_from([ap(a) for a in atoms] + [TRUE, FALSE]) | st.sampled_from(
        [ap(a) for a in atoms]
    )

    def extend(children: st.SearchStrategy[Formula]) -> st.SearchStrategy[Formula]:
        unary = st.tuples(st.sampled_from(_UNARY), children).map(lambda t: t[0](t[1]))
        binary = st.tuples(st.sampled_from(_BINARY), children, children).map(
            lambda t: t[0](t[1], t[2])
        )
        return unary | binary

    return st.recursive(leaves, extend, max_leaves=max_leaves)


def lassos(alphabet: Alphabet, max_prefix: int = 4, max_cycle: int = 4) -> st.SearchStrategy[Lasso]:
    """Random ultimately periodic words over the alphabet's letters."""
    letter = st.integers(0, alphabet.num_letters - 1)
    return st.builds(
        lambda p, c: Lasso(tuple(p), tuple(c)),
        st.lists(letter, max_size=max_prefix),
        st.lists(letter, min_size=1, max_size=max_cycle),
    )


# Temporal operators weigh more (repeated entries), so eventualities nest under X
# and inside each other: the shape of the translator bugs that small uniform
# formulas never reached.
_NESTED_UNARY = (X, X, F, F, G, G, Not)
_NESTED_BINARY = (U, U, R, R, W, M, And, Or, Implies, Equiv, Xor)
FIVE_ATOMS = ("a", "b", "c", "d", "e")


def nested_formulas(
    atoms: tuple[str, ...] = FIVE_ATOMS, min_size: int = 5, max_size: int = 25
) -> st.SearchStrategy[Formula]:
    """Random formulas of ``min_size``..``max_size`` nodes, biased towards temporal operators.

    The size is drawn first and then split top-down (as Spot's ``randltl`` does),
    so large formulas are as likely as small ones, unlike ``st.recursive``.
    """
    leaves = [ap(a) for a in atoms] * 4 + [TRUE, FALSE]

    @st.composite
    def sized(draw: st.DrawFn, n: int) -> Formula:
        if n == 1:
            return draw(st.sampled_from(leaves))
        if n == 2 or draw(st.integers(0, 2)) == 0:
            op = draw(st.sampled_from(_NESTED_UNARY))
            return op(draw(sized(n - 1)))
        op2 = draw(st.sampled_from(_NESTED_BINARY))
        left = draw(st.integers(1, n - 2))
        return op2(draw(sized(left)), draw(sized(n - 1 - left)))

    return st.integers(min_size, max_size).flatmap(sized)
