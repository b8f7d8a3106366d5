"""Does an automaton accept a word?  Lasso words u·v^ω for ω-automata, finite words otherwise.

With :func:`ltlkit.ltl.semantics.satisfies` this is the oracle the translator is
tested against.  Letters are indices of the automaton's alphabet.
"""

from __future__ import annotations

from collections.abc import Sequence

from ltlkit.automata.automaton import Automaton
from ltlkit.automata.scc import strongly_connected_components
from ltlkit.ltl.semantics import Lasso

__all__ = ["accepts", "accepts_finite"]


def accepts(aut: Automaton, word: Lasso) -> bool:
    """Does the ω-automaton ``aut`` have an accepting run on ``word``?

    The product of the automaton with the word's positions is a finite graph; the
    word is accepted iff a reachable strongly connected component of it lies on
    the cycle positions, has an edge, and visits every acceptance set.
    """
    if aut.semantics != "omega":
        raise ValueError("accepts() is for ω-automata; use accepts_finite() for finite words")
    number: dict[tuple[int, int], int] = {}
    succ: list[dict[int, int]] = []  # product node -> {successor: marks}
    todo: list[tuple[int, int]] = []
    for q in aut.initial:
        key = (q, 0)
        if key not in number:
            number[key] = len(succ)
            succ.append({})
            todo.append(key)
    letters = word.prefix + word.cycle  # position i reads letters[i]
    after = [*range(1, len(letters)), len(word.prefix)]  # the position after i
    contains = aut.alphabet.contains
    bitsets = not aut.alphabet.symbolic
    out_of, state_marks = aut.out, aut.state_marks
    while todo:
        key = todo.pop()
        q, i = key
        out = succ[number[key]]
        letter, j = letters[i], after[i]
        own = state_marks[q]
        for _, label, dst, marks in out_of[q]:
            held = (label >> letter & 1) if bitsets else contains(label, letter)  # type: ignore[operator]
            if held:
                to = (dst, j)
                there = number.get(to)
                if there is None:
                    there = number[to] = len(succ)
                    succ.append({})
                    todo.append(to)
                out[there] = out.get(there, 0) | marks | own
    want = (1 << aut.num_sets) - 1
    for comp in strongly_connected_components([list(d) for d in succ]):
        if len(comp) == 1:  # the usual case: cyclic by a self-loop only
            u = comp[0]
            loop = succ[u].get(u)
            if loop is not None and loop & want == want:
                return True
            continue
        members = set(comp)
        cyclic, got = False, 0
        for u in comp:
            for v, marks in succ[u].items():
                if v in members:
                    cyclic = True
                    got |= marks
        if cyclic and got & want == want:
            return True
    return False


def accepts_finite(aut: Automaton, word: Sequence[int]) -> bool:
    """Does the finite-word automaton ``aut`` accept ``word`` (end in a marked state)?"""
    current = set(aut.initial)
    for letter in word:
        current = {e.dst for q in current for e in aut.successors(q, letter)}
        if not current:
            return False
    return any(aut.state_marks[q] & 1 for q in current)
