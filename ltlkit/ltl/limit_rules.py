"""Rules of Spot's simplifier for operands whose finite prefix does not matter
(docs/translator.md, step 1), in the form of :data:`ltlkit.ltl.simplify.RULES`.

Under ``G F`` and ``F G`` a finite shift does not change the truth of an operand, a
pure universality under ``F`` only has to hold once, and a suspendable formula holds
at every position or at none:

* ``G F(a | X b) = G F(a | b)`` and ``F G(a & X b) = F G(a & b)``;
* ``F(a | X u) = F(a | u)``, ``F(a | G(b | u)) = F(a | G b | u)`` and ``F(a | G F(b
  | u)) = F(a | G F b | u)`` for a pure universality ``u`` (``X u`` is one as well,
  and is stripped to ``u``);
* ``q U X b = X(q U b)`` and ``q R X b = X(q R b)`` for a suspendable ``q``;
* ``F G a & F G b = F G(a & b)`` (as ``G F a | G F b = G F(a | b)``).
"""

from __future__ import annotations

from ltlkit.ltl.eventual import is_suspendable, is_universal
from ltlkit.ltl.formula import And, F, Formula, G, Op, Or, R, U, X

__all__ = ["LIMIT_RULES"]


def _unshifted(f: Formula) -> Formula | None:
    """G F(a | X b) = G F(a | b); F G(a & X b) = F G(a & b)."""
    op = f.op
    if (op is Op.G or op is Op.F) and f.args[0].op is (Op.F if op is Op.G else Op.G):
        inner = f.args[0].args[0]
        if inner.op is (Op.OR if op is Op.G else Op.AND) and any(
            x.op is Op.X for x in inner.args
        ):
            parts = (x.args[0] if x.op is Op.X else x for x in inner.args)
            return G(F(Or(*parts))) if op is Op.G else F(G(And(*parts)))
    return None


def _unshifted_universality(u: Formula) -> Formula:
    while u.op is Op.X:
        u = u.args[0]
    return u


def _universal_once(f: Formula) -> Formula | None:
    """F(a | X u) = F(a | u); F(a | G(b | u)) = F(a | G b | u); F(a | G F(b | u)) =
    F(a | G F b | u) (u a pure universality)."""
    if f.op is not Op.F:
        return None
    a = f.args[0]
    parts = a.args if a.op is Op.OR else (a,)
    out: list[Formula] = []
    changed = False
    for x in parts:
        if x.op is Op.X and is_universal(x):
            out.append(_unshifted_universality(x))
            changed = True
            continue
        if x.op is Op.G and x.args[0].op is Op.OR:
            inner = x.args[0].args
            univ = [y for y in inner if not y.is_boolean and is_universal(y)]
            if univ and len(univ) < len(inner):
                out.append(G(Or(*(y for y in inner if y not in univ))))
                out.extend(_unshifted_universality(y) for y in univ)
                changed = True
                continue
        if x.op is Op.G and x.args[0].op is Op.F and x.args[0].args[0].op is Op.OR:
            inner = x.args[0].args[0].args  # G F(b | u) = G F b | F u, and F u is u here
            univ = [y for y in inner if not y.is_boolean and is_universal(y)]
            if univ and len(univ) < len(inner):
                out.append(G(F(Or(*(y for y in inner if y not in univ)))))
                out.extend(_unshifted_universality(y) for y in univ)
                changed = True
                continue
        out.append(x)
    return F(Or(*out)) if changed else None


def _suspended_left(f: Formula) -> Formula | None:
    """q U X b = X(q U b); q R X b = X(q R b) (q suspendable)."""
    if (f.op is Op.U or f.op is Op.R) and f.args[1].op is Op.X:
        q = f.args[0]
        if not q.is_boolean and is_suspendable(q):
            return X((U if f.op is Op.U else R)(q, f.args[1].args[0]))
    return None


def _fg_merged(f: Formula) -> Formula | None:
    """F G a & F G b = F G(a & b)."""
    if f.op is not Op.AND:
        return None
    fgs = [x for x in f.args if x.op is Op.F and x.args[0].op is Op.G]
    if len(fgs) < 2:
        return None
    return And(F(G(And(*(x.args[0].args[0] for x in fgs)))), *(x for x in f.args if x not in fgs))


#: The rules of this module, in the form of :data:`ltlkit.ltl.simplify.RULES`.
LIMIT_RULES = (_unshifted, _universal_once, _suspended_left, _fg_merged)
