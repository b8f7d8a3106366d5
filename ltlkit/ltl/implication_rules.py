"""Rewriting rules folded by syntactic implication (Somenzi & Bloem, CAV 2000, §3).

When :class:`~ltlkit.ltl.syntactic_implication.Implication` shows ``a -> b`` the following are
equivalences of LTL, each making the formula smaller:

* ``a & b = a`` and ``a | b = b``;
* ``a & (b | c) = a & c`` when ``a -> !b``; ``a | (b & c) = a | c`` when ``!a -> b``;
* ``a & ((b & c) | d) = a & (c | d)`` when ``a -> b`` (``b`` is known in ``a``'s context);
* ``a U b = b`` and ``a W b = b`` when ``a -> b``; ``a R b = b`` and ``a M b = b``
  when ``b -> a``; ``a U b = F b`` (and ``a W b = true``) when ``!a -> b``;
  ``a R b = G b`` (and ``a M b = false``) when ``b -> !a``;
* ``e U b = F b`` for a pure eventuality ``e`` with ``b -> e``, ``u R b = G b`` for a
  pure universality ``u`` with ``u -> b``, and Spot's ``a U (b U c) = b U c`` when
  ``a -> b``, ``a U (b U c) = a U c`` when ``b -> a``, with their duals for ``R``;
* ``F(a | d) = F a`` when ``d -> F a`` and ``G(a & c) = G a`` when ``G a -> c``;
  for a pure universality ``u`` with ``u -> a``, ``a U u = G a & F u`` and ``a W u =
  G a``; for a pure eventuality ``e`` with ``a -> e``, ``a M e = F a``, and ``a R e =
  F a`` when also ``G e -> F a`` (``a R e`` is ``F(a & e) | G e``: ``X a R F a`` is
  ``X F a``).

Implications are decided over the valuations of the formula's atoms,
which makes them valid for the event alphabet as well (every event letter is a
valuation).  Formulas with more than :data:`MAX_ATOMS` atoms are left alone.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache

from ltlkit.labels.algebra import propositional_algebra
from ltlkit.ltl.boolean_labels import BooleanLabels
from ltlkit.ltl.eventual import is_eventual, is_universal
from ltlkit.ltl.formula import FALSE, TRUE, And, F, Formula, G, Op, Or, R, U
from ltlkit.ltl.nnf import negation_nnf
from ltlkit.ltl.syntactic_implication import Implication

__all__ = ["IMPLIED_RULES", "binary_by"]

#: Operands of ``&`` / ``|`` beyond which the quadratic rules are not tried.
MAX_OPERANDS = 16

#: Atoms beyond which a formula is left alone (its implications would be decided on BDDs
#: at every rewriting step; the translator's own checks still apply).
MAX_ATOMS = 16


@lru_cache(maxsize=64)
def _checker(atoms: tuple[str, ...]) -> Implication:
    algebra = propositional_algebra(len(atoms))
    label_of_atom = dict(zip(atoms, algebra.atoms, strict=True))
    return Implication(BooleanLabels(algebra, label_of_atom.__getitem__))


def _implies(a: Formula, b: Formula, atoms: tuple[str, ...]) -> bool:
    return _checker(atoms).implies(a, b)


def _atoms(f: Formula) -> tuple[str, ...] | None:
    atoms = tuple(sorted(f.atoms()))
    return atoms if len(atoms) <= MAX_ATOMS else None


def _connective(f: Formula) -> Formula | None:
    """The rules for ``&`` and ``|``."""
    if f.op not in (Op.AND, Op.OR) or len(f.args) > MAX_OPERANDS or f.is_boolean:
        return None
    atoms = _atoms(f)
    if atoms is None:
        return None
    args = list(f.args)
    conj = f.op is Op.AND
    for i, a in enumerate(args):
        for j, b in enumerate(args):
            if i == j:
                continue
            # a & b = a when a -> b;  a | b = b when a -> b (drop a).
            if conj and _implies(a, b, atoms):
                return And(*(x for k, x in enumerate(args) if k != j))
            if not conj and _implies(a, b, atoms):
                return Or(*(x for k, x in enumerate(args) if k != i))
    for i, a in enumerate(args):
        for j, b in enumerate(args):
            if i == j or b.op is not (Op.OR if conj else Op.AND):
                continue
            new = _in_context(a, b, conj, atoms)
            if new is not None:
                return (And if conj else Or)(*(new if k == j else x for k, x in enumerate(args)))
    return None


def _in_context(a: Formula, b: Formula, conj: bool, atoms: tuple[str, ...]) -> Formula | None:
    """``b`` (a ``|`` under ``&``, or a ``&`` under ``|``) simplified knowing ``a`` (or ``!a``)."""
    if conj:
        parts = list(b.args)
        for k, c in enumerate(parts):
            if _implies(a, negation_nnf(c), atoms):  # a & (c | d) = a & d when a -> !c
                return Or(*(x for m, x in enumerate(parts) if m != k))
            if c.op is Op.AND:  # a & ((c1 & c2) | d) = a & (c2 | d) when a -> c1
                kept = [x for x in c.args if not _implies(a, x, atoms)]
                if len(kept) < len(c.args):
                    return Or(*(And(*kept) if m == k else x for m, x in enumerate(parts)))
        return None
    na = negation_nnf(a)
    parts = list(b.args)
    for k, c in enumerate(parts):
        if _implies(na, c, atoms):  # a | (c & d) = a | d when !a -> c
            return And(*(x for m, x in enumerate(parts) if m != k))
    return None


def _under_f_or_g(f: Formula) -> Formula | None:
    """``F(a | d) = F a`` when ``d -> F a``, and ``G(a & c) = G a`` when ``G a -> c``
    (``F d`` then implies ``F a``, and ``G a`` implies ``G c``)."""
    if f.op not in (Op.F, Op.G) or f.is_boolean:
        return None
    inner = f.args[0]
    if inner.op is not (Op.OR if f.op is Op.F else Op.AND) or len(inner.args) > MAX_OPERANDS:
        return None
    atoms = _atoms(f)
    if atoms is None:
        return None
    parts = inner.args
    for k, d in enumerate(parts):
        rest = (Or if f.op is Op.F else And)(*(x for m, x in enumerate(parts) if m != k))
        if f.op is Op.F and _implies(d, F(rest), atoms):
            return F(rest)
        if f.op is Op.G and _implies(G(rest), d, atoms):
            return G(rest)
    return None


def _binary(f: Formula) -> Formula | None:
    """The rules for ``U``, ``W``, ``R`` and ``M``, by syntactic implication."""
    if f.op not in (Op.U, Op.W, Op.R, Op.M) or f.is_boolean:
        return None
    atoms = _atoms(f)
    if atoms is None:
        return None
    return binary_by(f, lambda a, b: _implies(a, b, atoms))


def binary_by(f: Formula, implies: Callable[[Formula, Formula], bool]) -> Formula | None:
    """The rules for ``U``, ``W``, ``R`` and ``M`` (``f`` one of them), with
    ``implies(a, b)`` a sound test of ``a -> b`` (syntactic here, on automata in
    :mod:`ltlkit.translation.containment`); None when none applies."""
    a, b = f.args
    if f.op in (Op.U, Op.W):
        if implies(a, b):
            return b
        if implies(negation_nnf(a), b):
            return F(b) if f.op is Op.U else TRUE
        if f.op is Op.U and is_eventual(a) and implies(b, a):
            return F(b)
        if is_universal(b) and implies(b, a):
            return And(G(a), F(b)) if f.op is Op.U else G(a)
        return _nested(f, implies)
    if implies(b, a):
        return b
    if implies(b, negation_nnf(a)):
        return G(b) if f.op is Op.R else FALSE
    if f.op is Op.R and is_universal(a) and implies(a, b):
        return G(b)
    if is_eventual(b) and implies(a, b) and (f.op is Op.M or implies(G(b), F(a))):
        return F(a)
    return _nested(f, implies)


def _nested(f: Formula, implies: Callable[[Formula, Formula], bool]) -> Formula | None:
    """Spot's rules for a ``U`` in a ``U`` (and the duals): ``a U (b U c) = b U c`` (also
    with ``b W c``) when ``a -> b``, ``a U (b U c) = a U c`` when ``b -> a``; ``a R (b R c)
    = b R c`` (also with ``b M c``) when ``b -> a``, ``a R (b R c) = a R c`` when ``a -> b``."""
    a, b = f.args
    if f.op is Op.U and b.op in (Op.U, Op.W):
        if implies(a, b.args[0]):
            return b
        if b.op is Op.U and implies(b.args[0], a):
            return U(a, b.args[1])
    if f.op is Op.R and b.op in (Op.R, Op.M):
        if implies(b.args[0], a):
            return b
        if b.op is Op.R and implies(a, b.args[0]):
            return R(a, b.args[1])
    return None


#: The rules of this module, in the form of :data:`ltlkit.ltl.simplify.RULES`.
IMPLIED_RULES = (_connective, _under_f_or_g, _binary)
