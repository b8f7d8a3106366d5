"""Irredundant sums of products of labels: the ``cubes`` of a propositional alphabet.

Minato–Morreale (Minato, "Fast generation of prime-irredundant covers from binary
decision diagrams", IEICE 1993), twice: on truth tables (:func:`table_cover`, the
labels of alphabets of at most
:data:`~ltlkit.automata.alphabet.TABLE_ATOMS` atoms) and on BDD nodes
(:func:`bdd_cover`, for :class:`~ltlkit.automata.bdd_labels.BddAlgebra`).  Both
split on the highest atom first, so a label gets the same cover, hence the same
HOA text, in both backends.  A cover is a list of
:data:`~ltlkit.automata.alphabet.Cube`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ltlkit.automata.alphabet import Cube
    from ltlkit.automata.bdd_labels import BddAlgebra

__all__ = ["table_cover", "bdd_cover"]


def table_cover(label: int, tables: Sequence[int], full: int) -> list[Cube]:
    """A cover of the truth table ``label``; ``tables[i]`` is the table of atom ``i`` and
    ``full`` the table of ``true``."""
    cover, _ = _isop(label, label, len(tables) - 1, tables, full)
    return cover


def _cofactors(f: int, table: int, shift: int) -> tuple[int, int]:
    """Negative and positive cofactors of ``f`` on a variable (full-width tables)."""
    hi = f & table
    lo = f & ~table
    return lo | (lo << shift), hi | (hi >> shift)


def _isop(
    lower: int, upper: int, var: int, tables: Sequence[int], full: int
) -> tuple[list[Cube], int]:
    """Minato-Morreale irredundant sum of products of some f with lower <= f <= upper.

    Returns the cover and its truth table.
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


def bdd_cover(algebra: BddAlgebra, u: int) -> list[Cube]:
    """A cover of the BDD node ``u`` (a signed reference of ``algebra``'s manager)."""
    memo: dict[tuple[int, int], tuple[list[Cube], int]] = {}
    return _bdd_isop(algebra, u, u, memo)[0]


def _bdd_isop(
    algebra: BddAlgebra,
    lower: int,
    upper: int,
    memo: dict[tuple[int, int], tuple[list[Cube], int]],
) -> tuple[list[Cube], int]:
    """Minato–Morreale on BDD nodes (as :func:`_isop` on tables): a cover of some f
    with lower <= f <= upper, and f."""
    if lower == -1:
        return [], -1
    if upper == 1:
        return [(0, 0)], 1
    found = memo.get((lower, upper))
    if found is not None:
        return found
    apply = algebra.bdd.apply
    top_l, l0, l1 = algebra.top(lower)
    top_u, u0, u1 = algebra.top(upper)
    level = min(top_l, top_u)
    if top_l != level:
        l0 = l1 = lower
    if top_u != level:
        u0 = u1 = upper
    c0, f0 = _bdd_isop(algebra, apply("and", l0, -u1), u0, memo)
    c1, f1 = _bdd_isop(algebra, apply("and", l1, -u0), u1, memo)
    rest = apply("or", apply("and", l0, -f0), apply("and", l1, -f1))
    cd, fd = _bdd_isop(algebra, rest, apply("and", u0, u1), memo)
    bit = 1 << (algebra.k - 1 - level)
    x = algebra.atoms[algebra.k - 1 - level].ref
    cover = [(p, n | bit) for p, n in c0] + [(p | bit, n) for p, n in c1] + cd
    result = apply("or", apply("or", apply("and", f0, -x), apply("and", f1, x)), fd)
    memo[(lower, upper)] = (cover, result)
    return cover, result
