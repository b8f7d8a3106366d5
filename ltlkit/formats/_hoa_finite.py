"""Decoding ltlkit's (and Spot's LTLf) finite-word encoding in HOA.

A finite-word automaton is written as an ω-automaton with one more atomic
proposition, ``alive``, true along the word and false for ever after it (see
:mod:`ltlkit.formats.hoa`).  The reader splits each edge label into its
``alive`` part and its ``!alive`` part and gives both to :func:`decode_finite`.
"""

from __future__ import annotations

from ltlkit.automata.alphabet import Alphabet
from ltlkit.automata.automaton import Automaton, Edge

__all__ = ["decode_finite"]


def decode_finite(alphabet: Alphabet, n: int, initial: tuple[int, ...], live: list[Edge],
                   dead: list[Edge], state_marks: list[int], num_sets: int,
                   names: tuple[str, ...] | None) -> Automaton:
    """Undo the 'alive' encoding of a finite-word automaton.

    A state is marked (accepting at the end of a word) iff from it some infinite
    run over letters where ``alive`` is false is accepting.  States entered only
    on such letters (the sink of the encoding) are dropped.
    """
    import networkx as nx

    g = nx.DiGraph()
    g.add_nodes_from(range(n))
    for e in dead:
        g.add_edge(e.src, e.dst)
    all_sets = (1 << num_sets) - 1
    good: set[int] = set()
    for scc in nx.strongly_connected_components(g):
        inner = [e for e in dead if e.src in scc and e.dst in scc]
        if not inner:
            continue
        seen = 0
        for e in inner:
            seen |= e.marks | state_marks[e.src]
        if seen & all_sets == all_sets:
            good |= scc
    final = set(good)
    for q in good:
        final |= nx.ancestors(g, q)
    entered_live = {e.dst for e in live} | set(initial)
    entered_dead = {e.dst for e in dead}
    keep = [q for q in range(n) if q in entered_live or q not in entered_dead]
    new = {q: i for i, q in enumerate(keep)}
    return Automaton(
        alphabet=alphabet,
        num_states=len(keep),
        initial=tuple(new[q] for q in initial),
        edges=tuple(Edge(new[e.src], e.label, new[e.dst]) for e in live
                    if e.src in new and e.dst in new),
        state_marks=tuple(1 if q in final else 0 for q in keep),
        semantics="finite",
        state_names=None if names is None else tuple(names[q] for q in keep),
    )
