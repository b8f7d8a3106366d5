"""Negation normal form: ``!`` pushed down to the atoms, no ``->``, ``<->`` or ``xor``."""

from __future__ import annotations

from ltlkit.ltl.formula import FALSE, TRUE, And, F, Formula, G, M, Not, Op, Or, R, U, W, X, make

__all__ = ["nnf", "negation_nnf"]


def nnf(f: Formula) -> Formula:
    """The negation normal form: ``!`` only on atoms, no ``->``, ``<->``, ``xor``.

    >>> from ltlkit.ltl.parser import parse
    >>> str(nnf(parse("!(a U b)")))
    '!a R !b'
    """
    return _nnf(f, False)


def negation_nnf(f: Formula) -> Formula:
    """``nnf(Not(f))``, without making ``!f`` (the form is kept with ``f``)."""
    return _nnf(f, True)


def _nnf(f: Formula, neg: bool) -> Formula:
    # Both forms are pure functions of the formula: kept with it (Formula.nnf_of...).
    found = f.nnf_of_negation if neg else f.nnf_of
    if found is not None:
        return found
    op = f.op
    args = f.args
    if op is Op.TRUE:
        out = FALSE if neg else TRUE
    elif op is Op.FALSE:
        out = TRUE if neg else FALSE
    elif op is Op.AP:
        out = Not(f) if neg else f
    elif op is Op.NOT:
        out = _nnf(args[0], not neg)
    elif op in (Op.AND, Op.OR):
        parts = [_nnf(a, neg) for a in args]
        out = And(*parts) if (op is Op.AND) != neg else Or(*parts)
    elif op is Op.IMPLIES:
        a, b = args
        # a -> b  =  !a | b
        out = (And if neg else Or)(_nnf(a, not neg), _nnf(b, neg))
    elif op in (Op.EQUIV, Op.XOR):
        a, b = args
        same = (op is Op.EQUIV) != neg  # true: (a & b) | (!a & !b)
        pa, na = _nnf(a, False), _nnf(a, True)
        pb, nb = _nnf(b, False), _nnf(b, True)
        out = Or(And(pa, pb), And(na, nb)) if same else Or(And(pa, nb), And(na, pb))
    elif op is Op.X:
        out = X(_nnf(args[0], neg))
    elif op is Op.F:
        inner = _nnf(args[0], neg)
        out = G(inner) if neg else F(inner)
    elif op is Op.G:
        inner = _nnf(args[0], neg)
        out = F(inner) if neg else G(inner)
    else:
        a, b = (_nnf(x, neg) for x in args)
        if not neg:
            out = make(op, (a, b))
        elif op is Op.U:  # !(a U b) = !a R !b
            out = R(a, b)
        elif op is Op.R:  # !(a R b) = !a U !b
            out = U(a, b)
        elif op is Op.W:  # !(a W b) = !a M !b
            out = M(a, b)
        else:  # !(a M b) = !a W !b
            out = W(a, b)
    object.__setattr__(f, "nnf_of_negation" if neg else "nnf_of", out)
    if out.nnf_of is None:
        object.__setattr__(out, "nnf_of", out)  # a negation normal form is its own
    return out
