"""Does a group's formula ignore the other groups' events? (``docs/planning-team.md``,
"Splitting").

A group's plan is a word over its own events; the team's word interleaves it with
the other groups' events, which the group's formula reads as one event τ.  For a
recurrence group the split is exact when the formula cannot tell the two apart: on
every word with infinitely many own events, φ holds of the word with τ exactly when
it holds of the word's projection onto the own events.

:func:`relativise` writes the projection's reading as a formula over the word with
τ: ``ρ(φ)`` holds at an own event exactly when φ holds at the matching position of
the projection (``X`` moves to the next own event, ``U`` and its kin count own
events only).  :func:`ignores_foreign_events` then asks the translator whether
``GF ¬τ ∧ ¬(φ ↔ τ U (¬τ ∧ ρ(φ)))`` is unsatisfiable over the own events and τ.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cache

from ltlkit.automata.alphabet import Events
from ltlkit.ltl.formula import (
    And,
    Equiv,
    F,
    Formula,
    G,
    Implies,
    M,
    Not,
    Op,
    R,
    U,
    W,
    X,
    ap,
    make,
)
from ltlkit.ltl.nnf import nnf
from ltlkit.translation.translator import unsatisfiable_over

__all__ = ["relativise", "projection_reading", "ignores_foreign_events"]


def relativise(f: Formula, other: str) -> Formula:
    """ρ(f): at an event other than ``other``, f read on the word without ``other``."""
    tau = ap(other)
    own = Not(tau)

    @cache
    def rho(g: Formula) -> Formula:
        op = g.op
        if op in (Op.TRUE, Op.FALSE, Op.AP):
            return g
        args = tuple(rho(a) for a in g.args)
        if op in (Op.NOT, Op.AND, Op.OR, Op.XOR, Op.IMPLIES, Op.EQUIV):
            return make(op, args)
        if op is Op.X:
            return X(U(tau, And(own, args[0])))
        if op is Op.F:
            return F(And(own, args[0]))
        if op is Op.G:
            return G(Implies(own, args[0]))
        a, b = args
        if op is Op.U:
            return U(Implies(own, a), And(own, b))
        if op is Op.W:
            return W(Implies(own, a), And(own, b))
        if op is Op.R:
            return R(And(own, a), Implies(own, b))
        if op is Op.M:
            return M(And(own, a), Implies(own, b))
        raise ValueError(f"unknown operator {op!r}")

    return rho(f)


def projection_reading(f: Formula, other: str) -> Formula:
    """f read on the projection, as a formula over the word with ``other``: the first
    own event satisfies ρ(f)."""
    tau = ap(other)
    return U(tau, And(Not(tau), relativise(f, other)))


def ignores_foreign_events(f: Formula, events: Sequence[str], other: str) -> bool:
    """Whether f, over ``events`` and ``other``, agrees with its projection reading on
    every word with infinitely many own events (False when the check gives up)."""
    tau = ap(other)
    differs = And(G(F(Not(tau))), Not(Equiv(f, projection_reading(f, other))))
    return unsatisfiable_over(Events((*events, other)))(nnf(differs))

