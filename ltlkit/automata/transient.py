"""Merging a transient state (on no cycle) into a state of a cycle, the step that
:func:`ltlkit.automata.simulation.simulation_reduce` takes when a round of direct
simulation leaves the automaton unchanged (Spot merges trivial SCCs into states of
the same signature, marks aside, the same way; docs/translator.md, step 4, says
why the language stays the same).
"""

from __future__ import annotations

from ltlkit.automata.alphabet import bits
from ltlkit.automata.automaton import Automaton, new_edge
from ltlkit.automata.trim import scc_info, trim

__all__ = ["may_merge_transient", "merge_transient_state", "transient_states"]


def may_merge_transient(aut: Automaton) -> bool:
    """Can :func:`merge_transient_state` apply: no state marks, a transient state?"""
    return not any(aut.state_marks) and any(transient_states(aut))


def transient_states(aut: Automaton) -> list[bool]:
    """Which states lie on no cycle (a trivial SCC without a self-loop)."""
    scc_of, _ = scc_info(aut)
    size = [0] * (max(scc_of, default=-1) + 1)
    for c in scc_of:
        size[c] += 1
    looped = {src for src, _, dst, _ in aut.edges if src == dst}
    return [size[scc_of[q]] == 1 and q not in looped for q in range(aut.num_states)]


def merge_transient_state(aut: Automaton, sim: list[int]) -> Automaton:
    """Send the edges into a transient state ``s`` to a state ``i`` on a cycle instead,
    when ``s ≤ i`` (``sim``: the direct simulation of ``aut``), when every edge of
    ``i`` is matched letter by letter by edges of ``s`` to states that simulate its
    target, marks aside, and when ``i`` does not reach ``s``: Spot's merge of
    trivial SCCs into states of the same signature, marks aside (the marks of a
    transient state's edges are seen once).  The first such pair found is merged;
    ``aut`` itself when there is none.  docs/translator.md, step 4, says why the
    language stays the same.  Transition-based automata only (no state marks)."""
    if aut.num_states < 2 or any(aut.state_marks):
        return aut
    transient = transient_states(aut)
    if not any(transient):
        return aut
    out = aut.out
    sigma = aut.alphabet
    disj, implies = sigma.disj, sigma.implies
    preds: list[int] = [0] * aut.num_states
    for src, _, dst, _ in aut.edges:
        preds[dst] |= 1 << src
    for s in range(aut.num_states):
        if not transient[s]:
            continue
        candidates = sim[s] & ~(1 << s)
        if not candidates:
            continue
        reaching = _reaching(preds, s)
        for i in bits(candidates & ~reaching):
            if transient[i]:
                continue
            for e in out[i]:
                better = sim[e.dst]
                cover = sigma.false
                for f in out[s]:
                    if better >> f.dst & 1:
                        cover = disj(cover, f.label)
                if not implies(e.label, cover):
                    break
            else:
                return _redirect(aut, s, i)
    return aut


def _reaching(preds: list[int], s: int) -> int:
    """The bitset of the states from which ``s`` can be reached (``s`` included)."""
    seen = 1 << s
    todo = preds[s]
    while todo & ~seen:
        new = todo & ~seen
        seen |= new
        todo = 0
        for q in bits(new):
            todo |= preds[q]
    return seen


def _redirect(aut: Automaton, s: int, i: int) -> Automaton:
    """``aut`` with every edge into ``s`` sent to ``i`` (and ``s`` initial: ``i``
    instead), then trimmed."""
    edges = tuple(
        new_edge((src, label, i if dst == s else dst, marks))
        for src, label, dst, marks in aut.edges
        if src != s
    )
    initial = tuple(dict.fromkeys(i if q == s else q for q in aut.initial))
    return trim(aut.replace_unchecked(edges=edges, initial=initial))
