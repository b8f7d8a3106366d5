"""Bisimulation classes and quotients, for event automata and ω-automata alike.

Two states are *bisimilar* when they carry the same marks and each move of one is
matched by a move of the other with the same letters and marks into bisimilar
states (Milner, *Communication and Concurrency*, 1989; marking as in
discrete-event systems).  Bisimilar states accept the same words, so the quotient
preserves the languages (L and L_m of an event automaton; the ω-language of a
Büchi automaton, whose edge marks are part of the move).

One definition, two implementations: :func:`signature_classes` refines by it
directly (any label algebra, edge marks included), and event automata, which can
be large (``docs/decomposition.md``), go to the partition refinement engine of
:mod:`ltlkit.automata.refinement` (vectorised signature rounds, then Valmari's
O(m log n) algorithm); a property test checks that the two agree.  The engine
needs numpy, imported only on that path, so that the translator does not load it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from ltlkit.automata.automaton import Automaton, new_edge
from ltlkit.automata.trim import TRIMMED

if TYPE_CHECKING:
    from ltlkit.automata.lts import LTS

__all__ = [
    "bisimulation_classes",
    "quotient",
    "signature_classes",
    "mark_width",
    "REDUCED",
    "JOINED",
    "MAX_SIGNATURE_BITS",
]

#: The :attr:`~ltlkit.automata.automaton.Automaton.memo` key of the fact "no two states
#: are bisimilar" (set on each quotient, so that reducing it again costs nothing).
REDUCED = "bisimulation_reduced"

#: The :attr:`~ltlkit.automata.automaton.Automaton.memo` key of the fact "no two edges
#: share their source, target and marks" (set on each quotient of labelled edges and by
#: :func:`~ltlkit.automata.reduce.merge_parallel_edges`, which then has nothing to join).
JOINED = "parallel_edges_joined"

#: The largest signature (in bits) built as one integer, here and in
#: :mod:`ltlkit.automata.simulation`.
MAX_SIGNATURE_BITS = 1 << 16


def mark_width(aut: Automaton) -> int:
    """The bits that the sets an edge visits can take: the acceptance sets, or bit 0
    of the state marks of a finite-word automaton (which has no sets)."""
    return max(aut.num_sets, max(aut.state_marks, default=0).bit_length())


def bisimulation_classes(aut: Automaton | LTS, *, max_rounds: int = 8) -> list[int]:
    """The class of each state under the coarsest bisimulation respecting marks.

    Classes are numbered 0, 1, … in order of their first state.  An event
    automaton (or its :class:`~ltlkit.automata.lts.LTS`) goes to the partition
    refinement engine: ``max_rounds`` vectorised signature rounds, then Valmari's
    algorithm (0: Valmari alone), O(max_rounds · m log m + m log n) for n states and
    m transitions (one per event of an edge label).  Any other automaton (an
    ω-automaton, or one over propositions) goes to :func:`signature_classes`.

    Examples
    --------
    >>> from ltlkit.automata.alphabet import Events
    >>> from ltlkit.automata.automaton import Edge
    >>> a = Automaton(alphabet=Events(("a",)), num_states=3, initial=(0,),
    ...               edges=(Edge(0, 1, 1), Edge(0, 1, 2)), state_marks=(0, 1, 1),
    ...               semantics="finite")
    >>> bisimulation_classes(a)
    [0, 1, 1]
    """
    if isinstance(aut, Automaton) and not _is_event_automaton(aut):
        return signature_classes(aut)
    import numpy as np

    from ltlkit.automata.lts import as_lts
    from ltlkit.automata.refinement import coarsest_partition

    lts = as_lts(aut, "bisimulation")
    return coarsest_partition(lts, lts.marked.astype(np.int64), max_rounds=max_rounds)


def quotient(aut: Automaton | LTS) -> Automaton:
    """``aut`` with bisimilar states merged (the same languages).

    Each class keeps the name and marks of its first state; the states are the
    classes in order of first state.  An event automaton gets one event per edge;
    any other automaton one edge per (class, target class, marks), its label the
    union of theirs.  The quotient of a nondeterministic automaton may stay
    nondeterministic.
    """
    if isinstance(aut, Automaton) and not _is_event_automaton(aut):
        if aut.memo.get(REDUCED):
            return aut
        result = _labelled_quotient(aut, signature_classes(aut))
        result.memo[REDUCED] = True  # a quotient has no two bisimilar states
        if result is not aut and aut.memo.get(TRIMMED):
            # The classes of a trimmed automaton, in order of first state, are in
            # breadth-first order, and each is useful: trim() returns the quotient as
            # it is (property-tested).
            result.memo[TRIMMED] = True
        return result
    from ltlkit.automata.lts import as_lts
    from ltlkit.automata.quotient import quotient_by

    lts = as_lts(aut, "bisimulation")
    return quotient_by(lts, bisimulation_classes(lts))


def _is_event_automaton(aut: Automaton) -> bool:
    return aut.alphabet.kind == "events" and aut.semantics == "finite"


def signature_classes(aut: Automaton) -> list[int]:
    """Bisimulation classes by naive signature refinement, labels compared as unions.

    The initial partition puts together the states with the same state marks; a
    round splits a class by the signature of each state: for each (class of the
    target, sets the edge visits: its marks and its source's), the union of the
    labels of the edges towards it.  Two
    states whose edges cover the same letters towards the same classes with the
    same marks stay together even when their edges are split differently.  For an
    event automaton this is strong bisimulation with marking (a label is the set of
    its events), which the engine computes faster on large automata; for an
    ω-automaton, language preserving.  Labels are used only through the alphabet's
    ``disj`` and equality, so any label algebra of :mod:`ltlkit.automata.alphabet` serves;
    bitset labels take :func:`_bitset_signature_classes` (the same classes, faster).
    """
    sigma = aut.alphabet
    stride = (1 << mark_width(aut)) * sigma.num_letters
    if not sigma.symbolic and aut.num_states * stride <= MAX_SIGNATURE_BITS:
        return _bitset_signature_classes(aut, stride)
    return _labelled_signature_classes(aut)


def _labelled_signature_classes(aut: Automaton) -> list[int]:
    """:func:`signature_classes` for any label algebra (labels joined with ``disj``)."""
    sm = aut.state_marks
    block = list(sm)
    count = len(set(block))
    disj = aut.alphabet.disj
    # Each state's edges as (target, the sets the edge visits: its marks and its source's, label).
    outs = [[(e.dst, e.marks | sm[q], e.label) for e in edges] for q, edges in enumerate(aut.out)]
    while True:
        sigs: dict[tuple[object, ...], int] = {}
        new = []
        for q, edges in enumerate(outs):
            grouped: dict[tuple[int, int], Any] = {}
            for dst, visited, label in edges:
                key = (block[dst], visited)
                grouped[key] = disj(grouped[key], label) if key in grouped else label
            sig = (block[q], frozenset(grouped.items()))
            new.append(sigs.setdefault(sig, len(sigs)))
        if len(sigs) == count or len(sigs) == len(outs):  # stable, or nothing left to split
            return new
        block, count = new, len(sigs)


def _bitset_signature_classes(aut: Automaton, stride: int) -> list[int]:
    """:func:`signature_classes` on bitset labels: a state's signature is one integer,
    the label towards class ``c`` with visited sets ``V`` shifted to bit
    ``c * stride + V * letters`` (OR-ing them is the union per key)."""
    sm = aut.state_marks
    n = aut.num_states
    width = aut.alphabet.num_letters
    first: dict[int, int] = {}
    block = [first.setdefault(m, len(first)) for m in sm]
    count = len(first)
    outs: list[list[tuple[int, int, int]]] = [[] for _ in range(n)]
    for src, label, dst, marks in aut.edges:
        outs[src].append((dst, (marks | sm[src]) * width, label))  # type: ignore[arg-type]
    while True:
        sigs: dict[tuple[int, int], int] = {}
        new = []
        for q, edges in enumerate(outs):
            s = 0
            for dst, offset, label in edges:
                s |= label << (block[dst] * stride + offset)
            new.append(sigs.setdefault((block[q], s), len(sigs)))
        if len(sigs) == count or len(sigs) == n:  # stable, or nothing left to split
            return new
        block, count = new, len(sigs)


def _labelled_quotient(aut: Automaton, cls: list[int]) -> Automaton:
    n = max(cls, default=-1) + 1
    if n == aut.num_states:
        return aut
    rep = [-1] * n
    for q, c in enumerate(cls):
        if rep[c] < 0:
            rep[c] = q
    edges: dict[tuple[int, int, int], Any] = {}
    disj = aut.alphabet.disj
    for src, label, dst, marks in aut.edges:
        if rep[cls[src]] != src:
            continue
        key = (cls[src], cls[dst], marks)
        found = edges.get(key)
        edges[key] = label if found is None else disj(found, label)
    result = aut.replace_unchecked(
        num_states=n,
        initial=tuple(dict.fromkeys(cls[q] for q in aut.initial)),
        edges=tuple(new_edge((s, label, d, m)) for (s, d, m), label in edges.items()),
        state_marks=tuple(aut.state_marks[rep[c]] for c in range(n)),
        state_names=tuple(aut.state_label(rep[c]) for c in range(n)) if aut.state_names else None,
    )
    result.memo[JOINED] = True  # one edge per (source class, target class, marks)
    return result
