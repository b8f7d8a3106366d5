"""Language inclusion and equivalence against deterministic automata, by products.

``L(A) ⊆ L(D)`` for a deterministic ``D`` iff ``A × complement(D)`` is empty (the
complement of a deterministic automaton is cheap:
:func:`ltlkit.automata.emptiness.complement_deterministic`); the translator's WDBA step
(docs/translator.md) keeps a weak deterministic candidate only after both inclusions.
"""

from __future__ import annotations

from ltlkit.automata.automaton import Automaton
from ltlkit.automata.compose import product
from ltlkit.automata.emptiness import complement_deterministic, is_empty

__all__ = ["included", "equivalent"]


def included(small: Automaton, big: Automaton, *, disjoint: bool = False) -> bool:
    """``L(small) ⊆ L(big)`` for a deterministic ``big``; with ``disjoint``,
    ``L(small) ∩ L(big) = ∅`` instead (``big`` then accepts a complement)."""
    if disjoint:
        return is_empty(product(small, big))
    return is_empty(product(small, complement_deterministic(big)))


def equivalent(candidate: Automaton, positive: Automaton, negative: Automaton) -> bool:
    """Does the deterministic ``candidate`` accept exactly ``L(positive)``, where
    ``negative`` accepts the complement of ``L(positive)``?

    ``L(candidate) ⊆ L(positive)`` iff ``candidate × negative`` is empty, and
    ``L(positive) ⊆ L(candidate)`` iff ``positive × complement(candidate)`` is empty.
    """
    return included(positive, candidate) and included(candidate, negative, disjoint=True)
