"""Pruning with backward direct simulation (automata.cosimulation.cosimulation_reduce).

An edge ``p --a, M--> d`` loses the letters that an edge ``p' --a, M'--> d`` with
``M ⊆ M'`` reads from a source ``p'`` strictly co-simulating ``p``.  Checked against
the definition, by brute force on tiny random automata (every lasso of up to three
letters before and three in the cycle is judged alike before and after), and on
translated automata in both polarities: the automata of ``f`` and of ``!f`` share no
word (product emptiness) and each random lasso is accepted by exactly one of them,
so a lost word shows as a word neither accepts.
"""

from __future__ import annotations

from itertools import product as cartesian

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.compose import product
from ltlkit.automata.cosimulation import (
    _may_prune,
    cosimulation,
    cosimulation_quotient,
    cosimulation_reduce,
    iterated_simulations,
)
from ltlkit.automata.emptiness import is_empty
from ltlkit.automata.reduce import reduce_automaton
from ltlkit.automata.trim import reachable_part
from ltlkit.ltl.formula import Formula, Not
from ltlkit.ltl.nnf import nnf
from ltlkit.ltl.semantics import Lasso
from ltlkit.translation.degeneralize import degeneralize
from ltlkit.translation.translator import translate_tgba
from tests.automaton_strategies import automata
from tests.formula_strategies import lassos, nested_formulas

ATOMS = ("a", "b", "c")


def _all_lassos(letters: int, longest: int = 3) -> list[Lasso]:
    out = []
    for p in range(longest + 1):
        for prefix in cartesian(range(letters), repeat=p):
            for c in range(1, longest + 1):
                for cycle in cartesian(range(letters), repeat=c):
                    out.append(Lasso(prefix, cycle))
    return out


_SMALL_ALPHABETS = st.sampled_from(
    [Propositional(("a",)), Events(("a", "b")), Events(("a", "b", "c"))]
)


@settings(max_examples=300, deadline=None)
@given(st.data())
def test_pruning_keeps_every_short_lasso_of_tiny_random_automata(data: st.DataObject) -> None:
    sigma = data.draw(_SMALL_ALPHABETS)
    aut = data.draw(
        automata(alphabet=sigma, max_states=5, max_edges=14, num_sets=None,
                 state_based=None, max_initial=2)
    )
    small = cosimulation_reduce(aut)
    assert small.num_states <= aut.num_states
    for w in _all_lassos(sigma.num_letters):
        assert accepts(small, w) == accepts(aut, w), w.text(sigma)


def _automaton(f: Formula, kind: str, ba: bool) -> Automaton:
    sigma = Propositional(ATOMS) if kind == "propositional" else Events(ATOMS)
    aut = reduce_automaton(translate_tgba(nnf(f), sigma))
    return reduce_automaton(degeneralize(aut), keep_acceptance=True) if ba else aut


@settings(max_examples=120, deadline=None)
@given(nested_formulas(ATOMS, max_size=18), st.sampled_from(["propositional", "events"]),
       st.booleans(), st.data())
def test_pruned_automata_of_a_formula_and_its_negation_split_the_words(
    f: Formula, kind: str, ba: bool, data: st.DataObject
) -> None:
    pos, neg = _automaton(f, kind, ba), _automaton(Not(f), kind, ba)
    for reduce in (cosimulation_reduce, lambda a: iterated_simulations(a, keep_acceptance=ba)):
        small_pos, small_neg = reduce(pos), reduce(neg)
        if ba:
            assert small_pos.is_state_based and small_neg.is_state_based
        assert is_empty(product(small_pos, small_neg)), str(f)
        for _ in range(25):
            w = data.draw(lassos(pos.alphabet, max_prefix=5, max_cycle=5))
            assert accepts(small_pos, w) != accepts(small_neg, w), (str(f), w.text(pos.alphabet))


def _labels_by_key(aut: Automaton) -> dict[tuple[int, int, int], int]:
    out: dict[tuple[int, int, int], int] = {}
    for e in aut.edges:
        out[(e.src, e.dst, e.marks)] = out.get((e.src, e.dst, e.marks), 0) | e.label
    return out


@settings(max_examples=200, deadline=None)
@given(automata(max_states=6, max_edges=14, num_sets=None, state_based=None, max_initial=3))
def test_only_edges_dominated_by_a_strictly_co_simulating_source_lose_letters(
    aut: Automaton,
) -> None:
    # On an automaton where no two states co-simulate each other (so the quotient
    # is the automaton itself), every letter removed from an edge is read by
    # another edge into the same state, with at least its marks, from a source
    # that co-simulates the pruned edge's source.  (Reachable states only: a
    # deterministic automaton is left alone, which loses nothing there.)
    aut = reachable_part(aut)
    relation = cosimulation(aut)
    if any(relation[p] >> q & 1 and relation[q] >> p & 1
           for p in range(aut.num_states) for q in range(p)):
        return
    small = cosimulation_reduce(aut)
    if not _may_prune(aut):
        assert small == cosimulation_quotient(aut)
        return
    kept, merged = _labels_by_key(small), _labels_by_key(aut)
    for (s, d, m), label in merged.items():
        lost = label & ~kept.get((s, d, m), 0)
        cover = 0
        for (s2, d2, m2), label2 in merged.items():
            if d2 == d and s2 != s and not m & ~m2 and relation[s] >> s2 & 1:
                cover |= label2
        assert not lost & ~cover


def test_an_edge_from_a_dominated_source_is_pruned() -> None:
    # 0 -a-> 1 and 0 -a,b-> 2, both -a-> 3, an accepting sink: 2 strictly
    # co-simulates 1 (it is entered on a from 0 too, and also on b), so 1 -a-> 3
    # goes, and 1 with it once trimmed.
    sigma = Events(("a", "b"))
    a, b = sigma.atom("a"), sigma.atom("b")
    aut = Automaton(
        alphabet=sigma, num_states=4, initial=(0,), num_sets=1,
        edges=(Edge(0, a, 1, 0), Edge(0, a | b, 2, 0), Edge(1, a, 3, 0), Edge(2, a, 3, 0),
               Edge(3, sigma.full, 3, 1)),
    )
    relation = cosimulation(aut)
    assert relation[1] >> 2 & 1 and not relation[2] >> 1 & 1
    small = cosimulation_reduce(aut)
    assert (1, 3) not in {(e.src, e.dst) for e in small.edges}
    assert reduce_automaton(small).num_states == 3


def test_incomparable_sources_keep_their_edges() -> None:
    # 0 -a-> 1 and 0 -b-> 2, both -a-> 3: 1 and 2 are entered on different letters,
    # so neither co-simulates the other and both edges into 3 stay.
    sigma = Events(("a", "b"))
    a, b = sigma.atom("a"), sigma.atom("b")
    aut = Automaton(
        alphabet=sigma, num_states=4, initial=(0,), num_sets=1,
        edges=(Edge(0, a, 1, 0), Edge(0, b, 2, 0), Edge(1, a, 3, 0), Edge(2, a, 3, 0),
               Edge(3, sigma.full, 3, 1)),
    )
    assert cosimulation_reduce(aut) is aut


def test_the_marks_between_sccs_are_tried_both_ways() -> None:
    # The TGBA of this formula has 30 states before the simulations; with every set
    # on the edges between SCCs the backward relation prunes nothing more than the
    # forward one leaves (28 states), with none there it gets Spot's 24.
    from ltlkit.ltl.parser import parse
    from ltlkit.ltl.simplify import simplify

    f = parse("(Fp3 U (p3 W p2)) W X(XXFp2 U Xp1)")
    sigma = Propositional(tuple(sorted(f.atoms())))
    aut = reduce_automaton(translate_tgba(simplify(nnf(f)), sigma))
    small = iterated_simulations(aut)
    assert small.num_states == 24
    neg = reduce_automaton(translate_tgba(simplify(nnf(Not(f))), sigma))
    assert is_empty(product(small, neg))
