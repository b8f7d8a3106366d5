"""Deterministic Büchi candidates for a formula, cheapest first (``docs/task-automata.md``).

The translation when it is deterministic, the product of deterministic parts, the
breakpoint construction (Miyano & Hayashi, TCS 32, 1984) and a pruned subset
construction.  Each is only a candidate: :mod:`ltlkit.translation.task_build` proves it.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

from ltlkit.automata.alphabet import Alphabet, Events
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.compose import product
from ltlkit.automata.determinize import determinize
from ltlkit.automata.emptiness import is_empty
from ltlkit.automata.reduce import merge_parallel_edges, reduce_automaton
from ltlkit.automata.simulation import direct_simulation
from ltlkit.automata.trim import useful_states
from ltlkit.errors import LimitError
from ltlkit.ltl.formula import Formula, Not, Op
from ltlkit.ltl.nnf import nnf
from ltlkit.ltl.simplify import simplify
from ltlkit.translation.cosafe import complete_dfa, good_prefix_dfa, never_marked, translated
from ltlkit.translation.degeneralize import degeneralize

__all__ = ["candidates", "as_dba", "TooLarge"]


# ω-words: deterministic Büchi candidates --------------------------------------------


class TooLarge(Exception):
    """A construction exceeded its state budget."""


def as_dba(aut: Automaton) -> Automaton:
    """A deterministic ω-automaton as a reduced state-based Büchi automaton (one set)."""
    if aut.num_sets != 1 or not aut.is_state_based:
        aut = degeneralize(aut)
    reduced = reduce_automaton(aut, keep_acceptance=True)
    return reduced if reduced.is_deterministic and reduced.num_sets == 1 else aut


def _step_table(dfa: Automaton) -> list[list[int]]:
    """``table[q][letter]`` of a complete DFA."""
    table = [[-1] * dfa.alphabet.num_letters for _ in range(dfa.num_states)]
    for e in dfa.edges:
        for letter in dfa.alphabet.letters_of(e.label):
            table[e.src][letter] = e.dst
    return table


def _subset_like(
    sigma: Alphabet,
    start: object,
    step: Callable[[object, int], object | None],
    accepting: Callable[[object], bool],
    limit: int,
) -> Automaton:
    """The deterministic automaton explored from ``start`` by ``step`` (``None``: no edge)."""
    number: dict[object, int] = {start: 0}
    order = [start]
    edges: list[Edge] = []
    k = 0
    while k < len(order):
        here = order[k]
        for letter in sigma.letters():
            there = step(here, letter)
            if there is None:
                continue
            if there not in number:
                if len(order) >= limit:
                    raise TooLarge
                number[there] = len(order)
                order.append(there)
            edges.append(Edge(k, 1 << letter, number[there]))
        k += 1
    aut = Automaton(
        alphabet=sigma,
        num_states=len(order),
        initial=(0,),
        edges=tuple(edges),
        num_sets=1,
        state_marks=tuple(1 if accepting(s) else 0 for s in order),
    )
    return merge_parallel_edges(aut)


def _restart(good: Automaton, limit: int) -> Automaton:
    """A DBA of ``G F ψ`` from the complete DFA ``good`` of ψ's good prefixes, ψ co-safe.

    A state is the set of DFA states of the runs started at each position since
    the last acceptance (those that can still reach a good prefix); when one of
    them reaches a good prefix the automaton visits its accepting state and starts
    afresh.  Infinitely many acceptances happen iff infinitely many suffixes have
    a good prefix, that is iff ``GFψ`` holds.
    """
    good = complete_dfa(good)
    table = _step_table(good)
    marked = [bool(m & 1) for m in good.state_marks]
    live = useful_states(good)
    g0 = good.initial[0]

    def step(state: object, letter: int) -> tuple[bool, frozenset[int]]:
        assert isinstance(state, tuple)
        targets = {table[q][letter] for q in state[1] | {g0}}
        if any(marked[t] for t in targets):
            return True, frozenset()
        return False, frozenset(t for t in targets if live[t])

    def accepting(state: object) -> bool:
        assert isinstance(state, tuple)
        return bool(state[0])

    return _subset_like(good.alphabet, (False, frozenset()), step, accepting, limit)


def _ba_parts(ba: Automaton) -> tuple[list[list[list[int]]], frozenset[int]]:
    """Successor lists per state and letter, and the accepting states, of a state-based BA."""
    succ: list[list[list[int]]] = [
        [[] for _ in ba.alphabet.letters()] for _ in range(ba.num_states)
    ]
    for e in ba.edges:
        for letter in ba.alphabet.letters_of(e.label):
            succ[e.src][letter].append(e.dst)
    return succ, ba.accepting_states


def _pruner(ba: Automaton) -> Callable[[frozenset[int]], frozenset[int]]:
    """Drop from a subset the states simulated by another member (keep one of equals).

    Direct simulation (:func:`~ltlkit.automata.simulation.direct_simulation`): a
    state simulated by another member accepts no word the other does not, so the
    subsets' languages stay the same (as in Spot's determinisation).
    """
    sim = direct_simulation(ba)  # bit p of sim[q]: p simulates q

    def prune(states: frozenset[int]) -> frozenset[int]:
        return frozenset(
            q for q in states
            if not any(p != q and sim[q] >> p & 1 and (not sim[p] >> q & 1 or p < q)
                       for p in states)
        )

    return prune


def _subset(ba: Automaton, limit: int) -> Automaton:
    """Subset construction of a state-based BA, accepting when the subset meets F.

    :func:`~ltlkit.automata.determinize.determinize` of the BA read as a finite-word
    automaton (marked = accepting), subsets pruned by direct simulation, read back
    as a one-set Büchi automaton.  Accepts every word of ``L(ba)`` and maybe more;
    the proof decides.
    """
    as_finite = ba.replace(semantics="finite", num_sets=0,
                           edges=tuple(e._replace(marks=0) for e in ba.edges))
    try:
        dfa = determinize(as_finite, max_states=limit, prune=_pruner(ba))
    except LimitError as exc:
        raise TooLarge from exc
    marks = tuple(m & 1 for m in dfa.state_marks)
    return merge_parallel_edges(
        dfa.replace(semantics="omega", num_sets=1, state_marks=marks, state_names=None)
    )


def _breakpoint(ba: Automaton, limit: int) -> Automaton:
    """The breakpoint construction (after Miyano & Hayashi 1984) of a state-based BA.

    A state is ``(S, T)``: the states reached, and those reached by a run that
    visited F since the last breakpoint; ``T == S`` is a breakpoint (accepting, and
    ``T`` restarts empty).  By König's lemma it accepts only words of ``L(ba)``,
    maybe fewer; the proof decides.  Subsets are pruned by direct simulation, which
    removes runs lagging behind a better one (they would delay every breakpoint).
    """
    succ, final = _ba_parts(ba)
    prune = _pruner(ba)

    def step(state: object, letter: int) -> tuple[frozenset[int], frozenset[int]] | None:
        assert isinstance(state, tuple)
        s, t = state
        s2 = prune(frozenset(x for q in s for x in succ[q][letter]))
        if not s2:
            return None
        base = frozenset() if t == s else t
        t2 = (frozenset(x for q in base for x in succ[q][letter]) | final) & s2
        return s2, t2

    def accepting(state: object) -> bool:
        assert isinstance(state, tuple)
        return bool(state[0]) and state[0] == state[1]

    start = prune(frozenset(ba.initial))
    return _subset_like(ba.alphabet, (start, start & final), step, accepting, limit)


def _intersection(a: Automaton, b: Automaton, limit: int) -> Automaton:
    both = product(a, b)
    if both.num_states > limit:
        raise TooLarge
    return degeneralize(both)


def _union(a: Automaton, b: Automaton, limit: int) -> Automaton:
    """The union of two deterministic BAs: complete both, accept when either accepts."""
    both = product(_complete_omega(a), _complete_omega(b))
    if both.num_states > limit:
        raise TooLarge
    edges = tuple(e._replace(marks=1 if e.marks else 0) for e in both.edges)
    return degeneralize(both.replace(num_sets=1, edges=edges))


def _complete_omega(aut: Automaton) -> Automaton:
    """A deterministic BA completed with a rejecting sink."""
    as_finite = aut.replace(semantics="finite", num_sets=0,
                            edges=tuple(e._replace(marks=0) for e in aut.edges))
    done = complete_dfa(as_finite)
    return done.replace(semantics="omega", num_sets=1)


def _dba_of_part(g: Formula, sigma: Events, limit: int) -> Automaton | None:
    """A deterministic BA of one conjunct or disjunct, when a cheap one exists."""
    ba = translated(g, sigma, "ba")
    if ba.is_deterministic:
        return ba
    neg = translated(Not(g), sigma, "ba")
    good = good_prefix_dfa(neg)
    if is_empty(product(ba, never_marked(good))):  # co-safe: done once G is marked
        return good.replace(semantics="omega", num_sets=1)
    bad = good_prefix_dfa(ba)  # good prefixes of ¬g: bad prefixes of g
    if is_empty(product(neg, never_marked(bad))):  # safety: accept while never bad
        bad = complete_dfa(bad)
        marks = tuple(1 - (m & 1) for m in bad.state_marks)
        return bad.replace(semantics="omega", num_sets=1, state_marks=marks)
    if g.op is Op.G and g.args[0].op is Op.F:
        psi = g.args[0].args[0]
        psi_good = good_prefix_dfa(translated(Not(psi), sigma, "ba"))
        psi_ba = translated(psi, sigma, "tgba")
        if is_empty(product(psi_ba, never_marked(psi_good))):
            return _restart(psi_good, limit)
    return None


def _product_of_parts(f: Formula, sigma: Events, limit: int) -> Automaton | None:
    """Deterministic BAs of the conjuncts and disjuncts of ``f``, combined by products."""
    if f.op in (Op.AND, Op.OR) and not f.is_boolean:
        parts = [_product_of_parts(a, sigma, limit) for a in f.args]
        if any(p is None for p in parts):
            return None
        combine = _intersection if f.op is Op.AND else _union
        out = parts[0]
        assert out is not None
        for p in parts[1:]:
            assert p is not None
            out = as_dba(combine(out, p, limit))
        return out
    return _dba_of_part(f, sigma, limit)


def candidates(
    f: Formula, sigma: Events, tgba: Automaton, limit: int
) -> Iterator[tuple[str, Callable[[], Automaton | None]]]:
    """Deterministic candidate constructions, cheapest first (each may give ``None``).

    ``tgba`` is the translation of ``f``.  The translation and the product of parts
    are exact when they apply; the breakpoint and subset constructions are guesses.
    """
    ba = translated(f, sigma, "ba")
    yield "translation", lambda: ba if ba.is_deterministic else (
        degeneralize(tgba) if tgba.is_deterministic else None
    )
    yield "product of parts", lambda: _product_of_parts(simplify(nnf(f)), sigma, limit)
    yield "breakpoint", lambda: _breakpoint(ba, limit)
    yield "subset", lambda: _subset(ba, limit)
