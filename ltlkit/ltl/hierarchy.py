"""Syntactic classes of the temporal hierarchy (Manna & Pnueli; Černá & Pelánek,
MFCS 2003): safety, guarantee and obligation formulas recognised from their operators
alone, in negation normal form.  An obligation's language is recognised by a weak
deterministic Büchi automaton, which the translator then tries first
(docs/translator.md).
"""

from __future__ import annotations

from ltlkit.ltl.formula import Formula, Op

__all__ = ["is_syntactic_safety", "is_syntactic_guarantee", "is_syntactic_obligation"]

_SAFETY = frozenset({Op.AND, Op.OR, Op.X, Op.G, Op.R, Op.W})
_GUARANTEE = frozenset({Op.AND, Op.OR, Op.X, Op.F, Op.U, Op.M})


def is_syntactic_safety(f: Formula) -> bool:
    """An NNF formula built from Boolean ones with ``&``, ``|``, ``X``, ``G``, ``R``, ``W``."""
    return all(n.is_boolean or n.op in _SAFETY for n in f.walk())


def is_syntactic_guarantee(f: Formula) -> bool:
    """An NNF formula built from Boolean ones with ``&``, ``|``, ``X``, ``F``, ``U``, ``M``."""
    return all(n.is_boolean or n.op in _GUARANTEE for n in f.walk())


def is_syntactic_obligation(f: Formula) -> bool:
    """An NNF formula built from syntactic safety and guarantee formulas with ``&``,
    ``|`` and ``X`` (Černá & Pelánek, *Relating hierarchy of temporal properties to
    model checking*, MFCS 2003): its language is WDBA-recognisable."""
    if is_syntactic_safety(f) or is_syntactic_guarantee(f):
        return True
    if f.op in (Op.AND, Op.OR, Op.X):
        return all(is_syntactic_obligation(a) for a in f.args)
    return False
