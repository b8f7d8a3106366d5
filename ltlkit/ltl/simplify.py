"""Equivalence-preserving simplifications of LTL formulas.

:func:`simplify` rewrites bottom-up with the rules of :data:`RULES`
until none applies; each rule is an equivalence of LTL (tested one by one in
``tests/test_simplify.py``) and each makes the formula, or the automaton the
translator builds for it, no larger.  Most are the "basic" rewritings of Spot
(Duret-Lutz, *Manipulating LTL formulas using Spot 1.0*, ATVA 2013) and of
Somenzi & Bloem (CAV 2000).

``F(a | b) = F a | F b`` is used in the merging direction (``Fa | Fb -> F(a | b)``):
one obligation instead of two is a smaller automaton in our translation.  Dually
``G a & G b -> G(a & b)``, except for ``GF`` terms, which are kept apart (and
``G(Fa & Fb) -> GFa & GFb``), because the translator gives each ``GF p`` a single
acceptance set without extra states.
"""

from __future__ import annotations

from collections.abc import Callable

from ltlkit.ltl.eventual import (
    EVENTUAL_RULES,
    first_occurrences,
    is_eventual,
    is_suspendable,
    is_universal,
)
from ltlkit.ltl.formula import (
    FALSE,
    TRUE,
    And,
    F,
    Formula,
    G,
    M,
    Op,
    Or,
    R,
    U,
    W,
    X,
    rebuild,
)
from ltlkit.ltl.implication_rules import IMPLIED_RULES
from ltlkit.ltl.limit_rules import LIMIT_RULES

__all__ = ["simplify", "RULES", "is_gf"]


def is_gf(f: Formula) -> bool:
    """``G F p`` with ``p`` Boolean: the translator's one-set, no-state case."""
    return f.op is Op.G and f.args[0].op is Op.F and f.args[0].args[0].is_boolean


Rule = Callable[[Formula], Formula | None]


def _x_constant(f: Formula) -> Formula | None:
    """X true = true, X false = false."""
    if f.op is Op.X and f.args[0] in (TRUE, FALSE):
        return f.args[0]
    return None


def _f_rules(f: Formula) -> Formula | None:
    """F true = true; F false = false; F F a = F a; F(a U b) = F b; F(a M b) = F(a & b);
    F(a W b) = F(b | G a); F G F a = G F a; F(a | F b) = F(a | b), F(a | (b U c)) =
    F(a | c), F(a | (b M c)) = F(a | (b & c))."""
    if f.op is not Op.F:
        return None
    a = f.args[0]
    if a in (TRUE, FALSE):
        return a
    if a.op in _F_OPENED:  # F F a = F a, F(a U b) = F b, F(a M b) = F(a & b)
        return F(_opened_under_f(a))
    if a.op is Op.W:  # F(a W b) = F(b | G a)
        return F(Or(a.args[1], G(a.args[0])))
    if a.op is Op.G and a.args[0].op is Op.F:
        return a
    if a.op is Op.OR and any(x.op in _F_OPENED for x in a.args):
        return F(Or(*(_opened_under_f(x) for x in a.args)))  # F(a | F b) = F(a | b), ...
    return None


#: The operators a disjunct of ``F``'s operand loses: F(a | F b) = F(a | b),
#: F(a | (b U c)) = F(a | c), F(a | (b M c)) = F(a | (b & c)) (the disjunct holds
#: at some position iff what replaces it does).  ``W`` (F(a | (b W c)) = F(a | c |
#: G b)) was measured with them on 2026-12-24 and left out (docs/translator.md).
_F_OPENED = (Op.F, Op.U, Op.M)


def _opened_under_f(x: Formula) -> Formula:
    if x.op is Op.F:
        return x.args[0]
    if x.op is Op.U:
        return x.args[1]
    if x.op is Op.M:
        return And(*x.args)
    return x


def _g_rules(f: Formula) -> Formula | None:
    """G true = true; G false = false; G G a = G a; G(a R b) = G b; G(a W b) = G(a | b);
    G(a M b) = G b & G F a; G F G a = F G a; G(a & F b & F c) = G a & G F b & G F c;
    G(a & (b R c)) = G(a & c), G(a & (b W c)) = G(a & (b | c))."""
    if f.op is not Op.G:
        return None
    a = f.args[0]
    if a in (TRUE, FALSE):
        return a
    if a.op is Op.G:
        return a
    if a.op is Op.R or a.op is Op.W:  # G(a R b) = G b, G(a W b) = G(a | b)
        return _opened_under_g(a)
    if a.op is Op.M:  # G(a M b) = G b & G F a
        return And(G(a.args[1]), G(F(a.args[0])))
    if a.op is Op.F and a.args[0].op is Op.G:
        return a
    if a.op is Op.AND:
        eventual = [x for x in a.args if x.op is Op.F]
        if eventual:
            rest = [x for x in a.args if x.op is not Op.F]
            return And(G(And(*rest)), *(G(x) for x in eventual))
        if any(x.op is Op.R or x.op is Op.W for x in a.args):  # the duals of _F_OPENED
            return And(*(_opened_under_g(x) for x in a.args))
    return None


def _opened_under_g(x: Formula) -> Formula:
    """G of a conjunct of ``G``'s operand: G(b R c) = G c, G(b W c) = G(b | c) (the
    conjunct holds at every position iff these do)."""
    if x.op is Op.R:
        return G(x.args[1])
    if x.op is Op.W:
        return G(Or(*x.args))
    return G(x)


def _until_rules(f: Formula) -> Formula | None:
    """a U true = true; a U false = false; false U a = a; true U a = F a; a U a = a;
    X a U X b = X(a U b); a U (b | G a) = a W b; a U (a & b) = b M a."""
    if f.op is not Op.U:
        return None
    a, b = f.args
    if b in (TRUE, FALSE):
        return b
    if a is FALSE or a is b:
        return b
    if a is TRUE:
        return F(b)
    if a.op is Op.X and b.op is Op.X:
        return X(U(a.args[0], b.args[0]))
    if b.op is Op.AND and a in b.args:  # a U (a & b) = b M a
        return M(And(*(x for x in b.args if x is not a)), a)
    return _weakened(f)


def _weakened(f: Formula) -> Formula | None:
    """a U (b | G a) = a W b, a W (b | G a) = a W b; a R (b & F a) = a M b,
    a M (b & F a) = a M b (the dual)."""
    a, b = f.args
    if f.op in (Op.U, Op.W) and b.op is Op.OR:
        for g in (G(a), _x_outside(G, a)):
            if g in b.args:
                return W(a, Or(*(x for x in b.args if x is not g)))
    if f.op in (Op.R, Op.M) and b.op is Op.AND:
        for e in (F(a), _x_outside(F, a)):
            if e in b.args:
                return M(a, And(*(x for x in b.args if x is not e)))
    return None


def _x_outside(op: Callable[[Formula], Formula], a: Formula) -> Formula:
    """``G X…X c`` as the rules leave it, ``X…X G c`` (``F`` likewise), unless ``c`` is a
    pure eventuality (a universality for ``F``), where other rules apply."""
    k = 0
    while a.op is Op.X:
        a, k = a.args[0], k + 1
    out = op(a)
    if k == 0 or (is_eventual(a) if op is G else is_universal(a)):
        return out
    for _ in range(k):
        out = X(out)
    return out


def _release_rules(f: Formula) -> Formula | None:
    """a R true = true; a R false = false; true R a = a; false R a = G a; a R a = a;
    X a R X b = X(a R b); a R (a | b) = b W a."""
    if f.op is not Op.R:
        return None
    a, b = f.args
    if b in (TRUE, FALSE):
        return b
    if a is TRUE or a is b:
        return b
    if a is FALSE:
        return G(b)
    if a.op is Op.X and b.op is Op.X:
        return X(R(a.args[0], b.args[0]))
    if b.op is Op.OR and a in b.args:  # a R (a | b) = b W a
        return W(Or(*(x for x in b.args if x is not a)), a)
    return _weakened(f)


def _weak_until_rules(f: Formula) -> Formula | None:
    """a W true = true; false W a = a; a W false = G a; true W a = true; a W a = a;
    X a W X b = X(a W b)."""
    if f.op is not Op.W:
        return None
    a, b = f.args
    if b is TRUE or a is TRUE:
        return TRUE
    if a is FALSE or a is b:
        return b
    if b is FALSE:
        return G(a)
    if a.op is Op.X and b.op is Op.X:
        return X(W(a.args[0], b.args[0]))
    return _weakened(f)


def _strong_release_rules(f: Formula) -> Formula | None:
    """a M false = false; false M a = false; true M a = a; a M true = F a; a M a = a;
    X a M X b = X(a M b)."""
    if f.op is not Op.M:
        return None
    a, b = f.args
    if b is FALSE or a is FALSE:
        return FALSE
    if a is TRUE or a is b:
        return b
    if b is TRUE:
        return F(a)
    if a.op is Op.X and b.op is Op.X:
        return X(M(a.args[0], b.args[0]))
    return _weakened(f)


def _next_left_rules(f: Formula) -> Formula | None:
    """X c M b = b & X(b U c) for a Boolean ``b`` (Spot's rule).

    Spot rewrites ``U``, ``W`` and ``R`` with ``X`` on the left the same way; measured
    on 2026-12-24 (TGBA states), those three grew the reference sets of
    ``bench/translate.py --section random`` (+1 and +8 with all four rules), while
    this one alone took them down by 5 and 3 and the 3,000 formulas of
    ``bench/spot_crosscheck.py`` by 23 (docs/translator.md, step 1)."""
    if f.op is not Op.M:
        return None
    a, b = f.args
    if a.op is not Op.X or not b.is_boolean:
        return None
    return And(b, X(U(b, a.args[0])))


def _and_rules(f: Formula) -> Formula | None:
    """G a & G b = G(a & b) (not for G F terms); X a & X b = X(a & b)."""
    if f.op is not Op.AND:
        return None
    gs = [x for x in f.args if x.op is Op.G and x.args[0].op is not Op.F]
    xs = [x for x in f.args if x.op is Op.X]
    if len(gs) < 2 and len(xs) < 2:
        return None
    merged = set(gs if len(gs) >= 2 else []) | set(xs if len(xs) >= 2 else [])
    rest = [x for x in f.args if x not in merged]
    if len(gs) >= 2:
        rest.append(G(And(*(g.args[0] for g in gs))))
    if len(xs) >= 2:
        rest.append(X(And(*(x.args[0] for x in xs))))
    return And(*rest)


def _or_rules(f: Formula) -> Formula | None:
    """G F a | G F b = G F(a | b); F a | F b = F(a | b); F a | X F b = F(a | X b);
    X a | X b = X(a | b); X a | s = X(a | s) for a suspendable ``s`` (its dual for
    ``&`` measured worse, docs/translator.md); with no
    ``X`` term, at least one ``F`` term and only suspendable terms beside,
    F a | s = F(a | s) (Spot's rule:
    the automaton of ``F(a | G F b)`` has an initial self-loop, that of
    ``F a | G F b`` a transient initial state)."""
    if f.op is not Op.OR:
        return None
    gfs = [x for x in f.args if x.op is Op.G and x.args[0].op is Op.F]
    if len(gfs) >= 2:  # G F a | G F b = G F(a | b)
        rest = [x for x in f.args if x not in gfs]
        return Or(G(F(Or(*(x.args[0].args[0] for x in gfs)))), *rest)
    fs = [x for x in f.args if x.op is Op.F]
    xs = [x for x in f.args if x.op is Op.X]
    if xs:  # X a | s = X(a | s) for a suspendable s (X s = s)
        held = [x for x in f.args if not x.is_boolean and x.op is not Op.X and is_suspendable(x)]
        if held:
            rest = [x for x in f.args if x not in held and x not in xs]
            return Or(X(Or(*(x.args[0] for x in xs), *held)), *rest)
    xfs = [x for x in xs if x.args[0].op is Op.F]
    if fs and xfs:  # F a | X F b = F(a | X b): one obligation (F X b is X F b, _waiting)
        rest = [x for x in f.args if x not in fs and x not in xfs]
        inner = (*(x.args[0] for x in fs), *(X(x.args[0].args[0]) for x in xfs))
        return Or(F(Or(*inner)), *rest)
    if fs and not xs:
        others = [x for x in f.args if x.op is not Op.F]
        if others and all(not x.is_boolean and is_suspendable(x) for x in others):
            return F(Or(*(x.args[0] for x in fs), *others))
    if len(fs) < 2 and len(xs) < 2:
        return None
    merged = set(fs if len(fs) >= 2 else []) | set(xs if len(xs) >= 2 else [])
    rest = [x for x in f.args if x not in merged]
    if len(fs) >= 2:
        rest.append(F(Or(*(x.args[0] for x in fs))))
    if len(xs) >= 2:
        rest.append(X(Or(*(x.args[0] for x in xs))))
    return Or(*rest)


#: The rewriting rules, each a function returning the rewritten formula or None.
RULES: tuple[Rule, ...] = (
    _x_constant,
    _f_rules,
    _g_rules,
    _until_rules,
    _release_rules,
    _weak_until_rules,
    _strong_release_rules,
    _next_left_rules,
    _and_rules,
    _or_rules,
    *EVENTUAL_RULES,
    *LIMIT_RULES,
    *IMPLIED_RULES,
)


def simplify(f: Formula) -> Formula:
    """Apply :data:`RULES` bottom-up until no rule applies, then
    :func:`ltlkit.ltl.eventual.first_occurrences` (the result is equivalent).

    >>> from ltlkit.ltl.parser import parse
    >>> str(simplify(parse("F F a | F b")))
    'F(a | b)'
    """
    return first_occurrences(_simplify(f))


def _simplify(f: Formula) -> Formula:
    found = f.simplified  # the rules are a pure function of the formula: kept with it
    if found is not None:
        return found
    out = f
    if f.args:
        out = rebuild(f, (_simplify(a) for a in f.args))
    for _ in range(1000):  # every rule shrinks or reshapes towards a normal form
        for rule in RULES:
            new = rule(out)
            if new is not None and new is not out:
                out = _simplify(new) if new.args else new
                break
        else:
            break
    object.__setattr__(f, "simplified", out)
    return out
