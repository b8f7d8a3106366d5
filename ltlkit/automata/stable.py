"""Automata known to be fixpoints of a reduction, remembered by structure for the process.

A reduction such as :func:`~ltlkit.automata.cosimulation.iterated_simulations`
decides by the structure of its input alone (states, initial states, edges, marks;
names are only carried along), so an automaton equal in structure to one it
returned unchanged is returned unchanged too.  The translator's post-processing
often builds such automata again (a one-set TGBA read back from its BA is most
often the TGBA itself), so the reduction keeps a bounded set of the structures it
has shown stable.  Only bitset labels are remembered: the labels of two BDD
managers do not compare.
"""

from __future__ import annotations

from ltlkit.automata.automaton import Automaton

__all__ = ["StableShapes", "shape_of"]


def shape_of(aut: Automaton, flag: bool) -> tuple[object, ...] | None:
    """What a reduction (called with the option ``flag``) decides ``aut`` by, or
    ``None`` for BDD labels."""
    if aut.alphabet.symbolic:
        return None
    return (flag, aut.alphabet, aut.semantics, aut.num_states, aut.initial, aut.num_sets,
            aut.state_marks, aut.edges)


class StableShapes:
    """The structures that one reduction returned unchanged (at most ``limit``; all
    are forgotten when that many are kept)."""

    def __init__(self, limit: int = 4096) -> None:
        self.limit = limit
        self.known: dict[tuple[object, ...], None] = {}

    def knows(self, aut: Automaton, flag: bool) -> bool:
        """Was an automaton of ``aut``'s structure returned unchanged?"""
        key = shape_of(aut, flag)
        return key is not None and key in self.known

    def remember(self, aut: Automaton, flag: bool) -> None:
        """``aut`` (reduced with option ``flag``) came back unchanged."""
        key = shape_of(aut, flag)
        if key is None:
            return
        if len(self.known) >= self.limit:
            self.known.clear()
        self.known[key] = None

    def forget(self) -> None:
        """Forget every structure (for tests)."""
        self.known.clear()
