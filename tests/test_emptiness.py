"""Products, complements of deterministic automata and Büchi emptiness, against brute force."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Alphabet, Events, Propositional
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.compose import product
from ltlkit.automata.emptiness import (
    accepting_lasso,
    complement_deterministic,
    is_empty,
    shortest_form,
)
from ltlkit.errors import AutomatonError
from ltlkit.ltl.formula import Formula, Not
from ltlkit.ltl.semantics import Lasso
from ltlkit.translation.translator import translate
from tests.automaton_strategies import automata
from tests.formula_strategies import formulas, lassos

SETTINGS = settings(max_examples=settings().max_examples * 100 // 150)

#: Alphabets of at most two letters, so that brute force over lassos stays small.
SMALL = st.sampled_from([Events(("a",)), Events(("a", "b")), Propositional(("p",))])


def _all_lassos(alphabet: Alphabet, max_prefix: int, max_cycle: int) -> list[Lasso]:
    letters = list(alphabet.letters())
    out = []
    for p in range(max_prefix + 1):
        for prefix in itertools.product(letters, repeat=p):
            for c in range(1, max_cycle + 1):
                for cycle in itertools.product(letters, repeat=c):
                    out.append(Lasso(prefix, cycle))
    return out


@st.composite
def small_automata(draw: st.DrawFn) -> Automaton:
    """Random generalized Büchi automata, ≤ 3 states, ≤ 2 sets on states and edges."""
    alphabet = draw(SMALL)
    sets = draw(st.integers(0, 2))
    return draw(
        automata(alphabet=alphabet, max_states=3, num_sets=sets, state_based=None,
                 max_edges=6, max_initial=2)
    )


@st.composite
def deterministic_automata(draw: st.DrawFn, alphabet: Alphabet | None = None) -> Automaton:
    """Random deterministic (possibly incomplete) automata: one target or none per letter."""
    ab = alphabet if alphabet is not None else draw(SMALL)
    n = draw(st.integers(1, 3))
    k = draw(st.integers(0, 2))
    edges = []
    for q in range(n):
        for letter in ab.letters():
            dst = draw(st.none() | st.integers(0, n - 1))
            if dst is not None:
                edges.append(Edge(q, 1 << letter, dst, draw(st.integers(0, (1 << k) - 1))))
    marks = tuple(draw(st.lists(st.integers(0, (1 << k) - 1), min_size=n, max_size=n)))
    return Automaton(alphabet=ab, num_states=n, initial=(0,), edges=tuple(edges), num_sets=k,
                     state_marks=marks)


def test_emptiness_of_known_automata() -> None:
    ev = ["a", "b"]
    gfa = translate("GFa", alphabet="events", events=ev)
    assert accepting_lasso(gfa) == Lasso((), (0,))
    assert is_empty(product(gfa, translate("FG!a", alphabet="events", events=ev)))
    assert is_empty(translate("false", alphabet="events", events=ev))
    word = accepting_lasso(translate("GFa & GFb", alphabet="events", events=ev))
    assert word is not None and set(word.cycle) == {0, 1}


@SETTINGS
@given(small_automata())
def test_accepting_lasso_is_accepted(aut: Automaton) -> None:
    word = accepting_lasso(aut)
    assert (word is None) == is_empty(aut)
    if word is not None:
        assert accepts(aut, word), word.text(aut.alphabet)


@SETTINGS
@given(small_automata())
@example(  # an accepting SCC that needs a state mark and an edge mark
    Automaton(alphabet=Events(("a",)), num_states=2, initial=(0,), num_sets=2,
              edges=(Edge(0, 1, 1, 0), Edge(1, 1, 0, 2)), state_marks=(1, 0))
)
def test_emptiness_agrees_with_brute_force_over_lassos(aut: Automaton) -> None:
    # A non-empty automaton with n states and k sets accepts a lasso with a prefix of
    # at most n - 1 letters and a cycle of at most (k + 1)·n - 1 (k = 0: a simple cycle,
    # at most n): reach the SCC, then one leg per set and one back, each under n edges.
    n, k = aut.num_states, aut.num_sets
    cycle = (k + 1) * n - 1 if k else n
    some = any(accepts(aut, w) for w in _all_lassos(aut.alphabet, n - 1, cycle))
    assert is_empty(aut) == (not some)


@SETTINGS
@given(st.data())
def test_product_language_is_intersection(data: st.DataObject) -> None:
    left = data.draw(small_automata())
    right = data.draw(automata(alphabet=left.alphabet, max_states=3, num_sets=None,
                               state_based=None, max_edges=6, max_initial=2))
    both = product(left, right)
    for _ in range(5):
        w = data.draw(lassos(left.alphabet))
        assert accepts(both, w) == (accepts(left, w) and accepts(right, w)), w


@SETTINGS
@given(deterministic_automata(), st.data())
def test_complement_deterministic_language_is_complement(aut: Automaton,
                                                         data: st.DataObject) -> None:
    co = complement_deterministic(aut)
    assert co.num_sets == 1 and co.is_state_based
    assert co.num_states <= (max(aut.num_sets, 1) + 1) * (aut.num_states + 1)
    for _ in range(6):
        w = data.draw(lassos(aut.alphabet))
        assert accepts(co, w) != accepts(aut, w), w.text(aut.alphabet)


@SETTINGS
@given(formulas(("a", "b"), max_leaves=5))
def test_formula_and_its_negation_have_empty_product(f: Formula) -> None:
    ev = ["a", "b", "c"]
    aut = translate(f, alphabet="events", events=ev)
    neg = translate(Not(f), alphabet="events", events=ev, kind="ba")
    assert is_empty(product(aut, neg))


def test_errors_name_the_problem() -> None:
    a = translate("Fa", alphabet="events", events=["a", "b"])
    b = translate("Fa", alphabet="events", events=["a", "c"])
    with pytest.raises(AutomatonError, match="one alphabet"):
        product(a, b)
    nd = translate("FGa", alphabet="events", events=["a", "b"])
    with pytest.raises(AutomatonError, match="deterministic"):
        complement_deterministic(nd)
    with pytest.raises(AutomatonError, match="finite-word"):
        is_empty(a.replace(semantics="finite", num_sets=0, edges=(), state_marks=(0,) * 2))


@SETTINGS
@given(lassos(Events(("a", "b")), max_prefix=5, max_cycle=6))
def test_shortest_form_is_the_same_word_and_no_longer(word: Lasso) -> None:
    short = shortest_form(word)
    assert len(short) <= len(word)
    assert _unroll(short, 20) == _unroll(word, 20)
    assert shortest_form(short) == short
    assert shortest_form(Lasso((0, 1, 0, 1), (0, 1, 0, 1))) == Lasso((), (0, 1))


def _unroll(word: Lasso, n: int) -> list[int]:
    out = list(word.prefix)
    while len(out) < n:
        out += word.cycle
    return out[:n]
