"""Syntactic implication between LTL formulas (sound, not complete).

``implies(f, g)`` returning True guarantees that every word satisfying ``f``
satisfies ``g``; False means "not shown".  The rules are those of Somenzi &
Bloem (*Efficient Büchi automata from LTL formulae*, CAV 2000, Table 1) with the
Boolean case decided exactly on the labels of an alphabet's label algebra, so that under event
semantics ``a -> !b`` is known to hold for two different events.  The translator
uses it to drop edges towards obligations that are stronger than those of
another edge (Gastin & Oddoux's simplification, with implication in place of
inclusion of obligation sets).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ltlkit.ltl.boolean_labels import BooleanLabels
from ltlkit.ltl.eventual import is_universal
from ltlkit.ltl.formula import FALSE, TRUE, F, Formula, Op, X

__all__ = ["Implication"]


@dataclass
class Implication:
    """A memoised syntactic implication checker; Boolean formulas are compared by their
    ``labels``."""

    labels: BooleanLabels[Any]
    memo: dict[tuple[Formula, Formula], bool] = field(default_factory=dict)

    def implies(self, f: Formula, g: Formula) -> bool:
        """Is ``f -> g`` valid (shown syntactically)?"""
        key = (f, g)
        found = self.memo.get(key)
        if found is None:
            self.memo[key] = False  # cut cycles: assume "not shown" while deciding
            found = self._decide(f, g)
            self.memo[key] = found
        return found

    def _decide(self, f: Formula, g: Formula) -> bool:
        if f is g or g is TRUE or f is FALSE:
            return True
        if f.is_boolean and g.is_boolean:
            labels = self.labels
            return labels.algebra.implies(labels(f), labels(g))
        imp = self.implies
        fo, go = f.op, g.op
        # Connectives first: these rules are complete for their shape.
        if fo is Op.OR and all(imp(x, g) for x in f.args):
            return True
        if go is Op.AND:
            return all(imp(f, x) for x in g.args)
        if fo is Op.AND and any(imp(x, g) for x in f.args):
            return True
        if go is Op.OR and any(imp(f, x) for x in g.args):
            return True
        # Weakening on the left: what f guarantees now.
        if fo is Op.G and imp(f.args[0], g):
            return True  # G a -> a
        if fo in (Op.R, Op.M) and imp(f.args[1], g):
            return True  # a R b -> b, a M b -> b
        if fo in (Op.U, Op.W) and imp(f.args[0], g) and imp(f.args[1], g):
            return True  # a U b -> a | b
        # Strengthening on the right.
        if go is Op.F:
            (b,) = g.args
            if imp(f, b):
                return True
            if fo in (Op.F, Op.X) and imp(f.args[0], g):
                return True  # F a -> F b and X a -> F b when a -> F b
            if fo is Op.U and imp(f.args[1], g):
                return True  # a U b -> F c when b -> F c
            if fo is Op.M and (imp(f.args[0], g) or imp(f.args[1], g)):
                return True  # a M c -> F(a & c)
            # F X c = X F c (G F a -> F X a, as G F a -> X F a)
            return b.op is Op.X and imp(f, X(F(b.args[0])))
        if go is Op.G:
            (b,) = g.args
            if fo is Op.G and imp(f.args[0], b):
                return True
            return fo is Op.R and f.args[0] is FALSE and imp(f.args[1], b)
        if go is Op.X:
            (b,) = g.args
            if fo is Op.X and imp(f.args[0], b):
                return True
            # G a -> X b when G a -> b; likewise for any pure universality (F G a)
            return (fo is Op.G or is_universal(f)) and imp(f, b)
        if go in (Op.U, Op.W):
            a, b = g.args
            if imp(f, b):
                return True
            if fo in (Op.U, Op.W) and imp(f.args[0], a) and imp(f.args[1], b):
                return fo is Op.U or go is Op.W
            if go is Op.W and fo is Op.G and imp(f.args[0], a):
                return True  # G a -> a W b
            return False
        if go in (Op.R, Op.M):
            a, b = g.args
            if go is Op.R and fo is Op.G and imp(f.args[0], b):
                return True  # G b -> a R b
            if imp(f, a) and imp(f, b):
                return True  # a & b -> a R b, a M b
            if fo in (Op.R, Op.M) and imp(f.args[0], a) and imp(f.args[1], b):
                return fo is Op.M or go is Op.R
            return False
        return False
