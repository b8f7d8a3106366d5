"""Pure eventualities, pure universalities and the rewriting rules they allow.

Etessami & Holzmann (*Optimizing Büchi automata*, CONCUR 2000) and Somenzi &
Bloem (CAV 2000) call a formula a *pure eventuality* when it is equivalent to
``F`` of itself (whether it holds does not depend on any finite prefix being
skipped), and a *pure universality* when it is equivalent to ``G`` of itself;
Babiak, Křetínský, Řehák & Strejček (*LTL to Büchi automata translation: fast and
more deterministic*, TACAS 2012) add *suspendable* formulas, both at once (such as
``G F a`` and ``F G a``), which may be moved in and out of any temporal context.
The syntactic classes (sound, not complete) are those of Spot's
``is_eventual`` / ``is_universal``.

The rules, each an LTL equivalence, in the orientation that gives the translator
fewer states (``G F a`` costs no state at all, only an acceptance set):

* ``G(a & e) = G a & G F e`` and ``G X e = G F X e`` for a pure eventuality ``e``;
* ``F X u = F G X u`` for a pure universality ``u``;
* ``G F(a & e) = G F a & G F e``, ``F G(a | e) = F G a | G F e`` and ``G F(a & u) =
  G F a & F u`` (a pure universality needs to hold only once, and then holds for
  good);
* ``G F X a = G F a``, ``F G X a = F G a`` (``X`` is suspended under ``GF``/``FG``),
  ``G F(a U b) = G F b``;
* ``X s = s``, ``F(a & s) = F a & s``, ``G(a | s) = G a | s`` for a suspendable ``s``;
* last (:func:`first_occurrences`, outside ``G F``): ``F(a & e) = !a U (a & e)``
  for a Boolean ``a`` (its first occurrence will do), and ``G a | (a U b) = a W b``.
"""

from __future__ import annotations

from ltlkit.ltl.formula import And, F, Formula, G, Not, Op, Or, U, W, X, rebuild

__all__ = ["is_eventual", "is_universal", "is_suspendable", "EVENTUAL_RULES", "first_occurrences"]


def is_eventual(f: Formula) -> bool:
    """A pure eventuality (``f`` ≡ ``F f``), shown syntactically."""
    op = f.op
    if op is Op.F:
        return True
    if op in (Op.AND, Op.OR):
        return all(is_eventual(a) for a in f.args)
    if op is Op.X:
        return is_eventual(f.args[0])
    if op is Op.U or op is Op.M:  # a U e = e; a M e holds from the start if ever, as e
        return is_eventual(f.args[1])  # holds up to any position where it will hold
    if op is Op.G:  # G e for an eventuality e is G F ..., a suspendable formula
        return is_eventual(f.args[0])
    if op is Op.R or op is Op.W:  # both operands hold from the start if ever
        return is_eventual(f.args[0]) and is_eventual(f.args[1])
    return False


def is_universal(f: Formula) -> bool:
    """A pure universality (``f`` ≡ ``G f``), shown syntactically."""
    op = f.op
    if op is Op.G:
        return True
    if op in (Op.AND, Op.OR):
        return all(is_universal(a) for a in f.args)
    if op is Op.X:
        return is_universal(f.args[0])
    if op is Op.R or op is Op.U:  # a R u = u; a U u holds forever once it holds, as u
        return is_universal(f.args[1])  # holds on from any position where it holds
    if op is Op.F:  # F u for a universality u is F G ..., a suspendable formula
        return is_universal(f.args[0])
    if op is Op.W or op is Op.M:  # both operands hold forever once they hold
        return is_universal(f.args[0]) and is_universal(f.args[1])
    return False


def is_suspendable(f: Formula) -> bool:
    """Both a pure eventuality and a pure universality (e.g. ``G F a``, ``F G a``)."""
    return is_eventual(f) and is_universal(f)


def _temporal(f: Formula) -> bool:
    return not f.is_boolean


def _g_eventual(f: Formula) -> Formula | None:
    """G X e = G F X e = G F e; G(a & e) = G a & G F e (e a pure eventuality)."""
    if f.op is not Op.G:
        return None
    a = f.args[0]
    if a.op is Op.X and is_eventual(a):
        return G(F(a.args[0]))
    if a.op is Op.AND:
        ev = [x for x in a.args if is_eventual(x) and x.op is not Op.G]
        if ev and len(ev) < len(a.args) or len(ev) > 1:
            rest = [x for x in a.args if x not in ev]
            return And(G(And(*rest)), *(G(F(x)) if x.op is not Op.F else G(x) for x in ev))
    return None


def _f_universal(f: Formula) -> Formula | None:
    """F X u = F G X u = F G u (u a pure universality)."""
    if f.op is Op.F and f.args[0].op is Op.X and is_universal(f.args[0]):
        return F(G(f.args[0].args[0]))
    return None


def _gf_fg(f: Formula) -> Formula | None:
    """G F X a = G F a; F G X a = F G a; G F(a U b) = G F b; G F(a & e) = G F a & G F e;
    G F(a & u) = G F a & F u; F G(a | e) = F G a | G F e;
    G F(a | s) = G F a | s for a suspendable ``s``."""
    if f.op not in (Op.G, Op.F) or f.args[0].op not in (Op.F, Op.G) or f.args[0].op is f.op:
        return None
    inner = f.args[0].args[0]
    outer, middle = (G, F) if f.op is Op.G else (F, G)
    if inner.op is Op.X:
        return outer(middle(inner.args[0]))
    if f.op is Op.G and inner.op is Op.U:  # G F(a U b) = G F b
        return G(F(inner.args[1]))
    if f.op is Op.G and inner.op is Op.OR:  # G F(a | s) = G F a | s
        picked = [x for x in inner.args if _temporal(x) and is_suspendable(x)]
        if picked:
            rest = [x for x in inner.args if x not in picked]
            return Or(G(F(Or(*rest))), *picked) if rest else Or(*picked)
    if f.op is Op.G and inner.op is Op.AND:
        picked = [x for x in inner.args if is_eventual(x)]
        if picked and len(picked) < len(inner.args) or len(picked) > 1:
            rest = [x for x in inner.args if x not in picked]
            return And(G(F(And(*rest))), *(G(F(x)) for x in picked))
        held = [x for x in inner.args if _temporal(x) and is_universal(x)]
        if held and len(held) < len(inner.args):  # G F(a & u) = G F a & F u
            rest = [x for x in inner.args if x not in held]
            return And(G(F(And(*rest))), *(F(x) for x in held))
    if f.op is Op.F and inner.op is Op.OR:
        picked = [x for x in inner.args if _temporal(x) and is_eventual(x)]
        if picked and len(picked) < len(inner.args):  # F G(a | e) = F G a | G F e
            rest = [x for x in inner.args if x not in picked]
            return Or(F(G(Or(*rest))), *(G(F(x)) for x in picked))
    return None


def _suspended(f: Formula) -> Formula | None:
    """X s = s; F(a & s) = F a & s; G(a | s) = G a | s (s suspendable)."""
    if f.op is Op.X and is_suspendable(f.args[0]):
        return f.args[0]
    if f.op is Op.F and f.args[0].op is Op.AND:
        s = [x for x in f.args[0].args if _temporal(x) and is_suspendable(x)]
        if s and len(s) < len(f.args[0].args):
            rest = [x for x in f.args[0].args if x not in s]
            return And(F(And(*rest)), *s)
    if f.op is Op.G and f.args[0].op is Op.OR:
        s = [x for x in f.args[0].args if _temporal(x) and is_suspendable(x)]
        if s and len(s) < len(f.args[0].args):
            rest = [x for x in f.args[0].args if x not in s]
            return Or(G(Or(*rest)), *s)
    return None


def _absorbed(f: Formula) -> Formula | None:
    """F e = e and a U e = e for a pure eventuality ``e``; G u = u and a R u = u for a
    pure universality ``u`` (``a U e`` implies ``F e``, which is ``e``; ``a R u``
    implies ``u``, which is ``G u``).  ``F X u`` and ``G X e`` are left to
    :func:`_f_universal` and :func:`_g_eventual`, which do better."""
    op = f.op
    if op is Op.F or op is Op.U:
        last = f.args[-1]
        if op is Op.F and last.op is Op.X and is_universal(last):
            return None  # F X u = F G u (_f_universal)
        return last if is_eventual(last) else None
    if op is Op.G or op is Op.R:
        last = f.args[-1]
        if op is Op.G and last.op is Op.X and is_eventual(last):
            return None  # G X e = G F e (_g_eventual)
        return last if is_universal(last) else None
    return None


def _waiting(f: Formula) -> Formula | None:
    """e M b = e & b for a pure eventuality ``e``; u W b = u | b for a pure
    universality ``u`` (Spot's rules; ``e M b`` holds at 0 iff ``b`` holds up to a
    position where ``e & b`` does, and ``e`` there is ``e`` at 0; the second is the
    dual); a W e = e | G a and a M u = u & F a (``a U e`` is ``e``, ``a R u`` is
    ``u``); a U G a = a W G a = G a and a R F a = a M F a = F a.  Then
    ``F X a = X F a`` and ``G X a = X G a`` (Spot's basic rules), where
    :func:`_f_universal` and :func:`_g_eventual` do not do better
    (docs/translator.md, step 1)."""
    op = f.op
    if op is Op.M and is_eventual(f.args[0]):
        return And(*f.args)
    if op is Op.W and is_universal(f.args[0]):
        return Or(*f.args)
    if op is Op.W and is_eventual(f.args[1]):
        return Or(f.args[1], G(f.args[0]))
    if op is Op.M and is_universal(f.args[1]):
        return And(f.args[1], F(f.args[0]))
    if op in (Op.U, Op.W) and f.args[1].op is Op.G and f.args[1].args[0] is f.args[0]:
        return f.args[1]  # a U G a = a W G a = G a
    if op in (Op.R, Op.M) and f.args[1].op is Op.F and f.args[1].args[0] is f.args[0]:
        return f.args[1]  # a R F a = a M F a = F a
    if op is Op.F and f.args[0].op is Op.X and not is_universal(f.args[0]):
        return X(F(f.args[0].args[0]))
    if op is Op.G and f.args[0].op is Op.X and not is_eventual(f.args[0]):
        return X(G(f.args[0].args[0]))
    return None


def first_occurrences(f: Formula) -> Formula:
    """The last rewriting, top-down, outside ``G F`` (where ``F`` is cheaper):
    ``F(a & e) = !a U (a & e)`` for a Boolean ``a`` and a pure eventuality ``e``
    (the first ``a`` will do, as ``e`` still holds there), which makes the
    automaton wait on ``!a`` deterministically; then ``G a | (a U b) = a W b``."""
    memo: dict[Formula, Formula] = {}

    def walk(g: Formula) -> Formula:
        found = memo.get(g)
        if found is not None:
            return found
        if g.is_boolean or not g.args or (g.op is Op.G and g.args[0].op is Op.F):
            out = g
        else:
            out = g
            if g.op is Op.F and g.args[0].op is Op.AND and not g.args[0].is_boolean:
                parts = g.args[0].args
                boolean = [x for x in parts if x.is_boolean]
                if boolean and all(x.is_boolean or is_eventual(x) for x in parts):
                    out = U(Not(And(*boolean)), g.args[0])  # decided on the original children
            out = rebuild(out, (walk(a) for a in out.args))
            if out.op is Op.OR:
                out = _fold_weak_until(out)
        memo[g] = out
        return out

    return walk(f)


def _fold_weak_until(f: Formula) -> Formula:
    for g in f.args:
        if g.op is Op.G:
            for u in f.args:
                if u.op is Op.U and u.args[0] is g.args[0]:
                    rest = [x for x in f.args if x is not g and x is not u]
                    return Or(W(u.args[0], u.args[1]), *rest)
    return f


#: The rules of this module, in the form of :data:`ltlkit.ltl.simplify.RULES`.
EVENTUAL_RULES = (_absorbed, _suspended, _gf_fg, _g_eventual, _f_universal, _waiting)
