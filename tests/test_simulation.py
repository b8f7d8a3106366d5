"""Direct simulation (automata.simulation): the relation's definition and language preservation.

Checked: the computed relation satisfies the definition of a direct simulation
(every edge of ``p`` matched letter by letter by edges of ``q`` with at least its
marks towards a simulating target) and is reflexive; the reduced automaton
accepts exactly the words the original does (lasso oracle, and emptiness of the
products with the automaton of the negation) on random formulas, for TGBAs and
state-based BAs, in both alphabets; and it is never larger.
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.bisimulation import signature_classes
from ltlkit.automata.compose import product
from ltlkit.automata.emptiness import is_empty
from ltlkit.automata.reduce import reduce_automaton
from ltlkit.automata.simulation import (
    _signature_simulation,
    _worklist_simulation,
    direct_simulation,
    mutual_classes,
    simulation_reduce,
)
from ltlkit.ltl.formula import Formula, Not
from ltlkit.ltl.nnf import nnf
from ltlkit.ltl.semantics import Lasso
from ltlkit.translation.degeneralize import degeneralize
from ltlkit.translation.translator import translate_tgba
from tests.automaton_strategies import automata, made_deterministic
from tests.formula_strategies import lassos, nested_formulas

SETTINGS = settings(max_examples=settings().max_examples // 2)
ATOMS = ("a", "b", "c")


def _automaton(f: Formula, kind: str, ba: bool) -> Automaton:
    sigma = Propositional(ATOMS) if kind == "propositional" else Events(ATOMS)
    aut = reduce_automaton(translate_tgba(nnf(f), sigma))
    return reduce_automaton(degeneralize(aut), keep_acceptance=True) if ba else aut


def _is_direct_simulation(aut: Automaton, sim: list[int]) -> bool:
    sm = aut.state_marks
    for p in range(aut.num_states):
        if not sim[p] >> p & 1:
            return False
        for q in range(aut.num_states):
            if not sim[p] >> q & 1:
                continue
            if sm[p] & ~sm[q]:
                return False
            for e in aut.out[p]:
                cover = 0
                for f in aut.out[q]:
                    if (e.marks | sm[p]) & ~(f.marks | sm[q]) == 0 and sim[e.dst] >> f.dst & 1:
                        cover |= f.label
                if e.label & ~cover:
                    return False
    return True


@SETTINGS
@given(nested_formulas(ATOMS, max_size=15), st.sampled_from(["propositional", "events"]),
       st.booleans())
def test_the_relation_is_a_direct_simulation(f: Formula, kind: str, ba: bool) -> None:
    aut = _automaton(f, kind, ba)
    assert _is_direct_simulation(aut, direct_simulation(aut))


@SETTINGS
@given(
    automata(max_states=7, max_edges=20, num_sets=None, state_based=None)
    | automata(max_states=7, max_edges=20, semantics="finite", max_initial=3)
)
def test_signatures_and_the_worklist_compute_the_same_relation(aut: Automaton) -> None:
    # Two algorithms for one greatest fixpoint, checked against the definition too.
    sim = _signature_simulation(aut)
    assert sim == _worklist_simulation(aut)
    assert _is_direct_simulation(aut, sim)


@SETTINGS
@given(nested_formulas(ATOMS, max_size=15), st.sampled_from(["propositional", "events"]),
       st.booleans())
def test_signatures_and_the_worklist_agree_on_translated_automata(
    f: Formula, kind: str, ba: bool
) -> None:
    aut = _automaton(f, kind, ba)
    assert _signature_simulation(aut) == _worklist_simulation(aut), str(f)


@SETTINGS
@given(nested_formulas(ATOMS, max_size=15), st.sampled_from(["propositional", "events"]),
       st.booleans(), st.data())
def test_the_reduced_automaton_accepts_the_same_words(
    f: Formula, kind: str, ba: bool, data: st.DataObject
) -> None:
    aut = _automaton(f, kind, ba)
    small = simulation_reduce(aut, keep_acceptance=ba)
    assert small.num_states <= aut.num_states
    if ba:
        assert small.num_sets == 1 and small.is_state_based
    neg = _automaton(Not(f), kind, ba)
    assert is_empty(product(small, neg)), str(f)
    for _ in range(20):
        w = data.draw(lassos(aut.alphabet))
        assert accepts(small, w) == accepts(aut, w), (str(f), w.text(aut.alphabet))


def test_an_edge_to_a_simulated_state_is_pruned() -> None:
    # F a: 0 waits on !a, then -a-> 1 (true loop, accepting) or -a-> 2 (a loop,
    # accepting); 1 simulates 2 and not conversely, so the edge to 2 is a little
    # brother and 2 goes.
    sigma = Propositional(("a",))
    a = sigma.atom("a")
    aut = Automaton(
        alphabet=sigma, num_states=3, initial=(0,), num_sets=1,
        edges=(Edge(0, sigma.full & ~a, 0, 0), Edge(0, a, 1, 0), Edge(0, a, 2, 0),
               Edge(1, sigma.full, 1, 1), Edge(2, a, 2, 1)),
    )
    sim = direct_simulation(aut)
    assert sim[2] >> 1 & 1 and not sim[1] >> 2 & 1
    small = simulation_reduce(aut)
    assert small.num_states == 2
    assert sorted((e.src, e.dst) for e in small.edges) == [(0, 0), (0, 1), (1, 1)]


def test_a_transient_initial_state_merges_into_its_successor() -> None:
    # F G a with a transient initial state: 0 -true, {0}-> 1 and 0 -a, {0}-> 2; 1
    # loops on true and goes to 2 on a; 2 loops on a, marked.  The marks of 0's
    # edges lie on no cycle and cannot matter: read as none, 0 and 1 simulate each
    # other and merge, which mark-respecting bisimulation cannot do.
    sigma = Propositional(("a",))
    a = sigma.atom("a")
    aut = Automaton(
        alphabet=sigma, num_states=3, initial=(0,), num_sets=1,
        edges=(Edge(0, sigma.full, 1, 1), Edge(0, a, 2, 1), Edge(1, sigma.full, 1, 0),
               Edge(1, a, 2, 0), Edge(2, a, 2, 1)),
    )
    assert reduce_automaton(aut).num_states == 3
    small = simulation_reduce(aut)
    assert small.num_states == 2
    (yes,) = sigma.letters_of(a)
    (no,) = sigma.letters_of(sigma.full & ~a)
    words = (Lasso((), (yes,)), Lasso((), (no,)), Lasso((no, yes), (yes,)),
             Lasso((yes,), (no, yes)))
    for word in words:
        assert accepts(small, word) == accepts(aut, word) == (no not in word.cycle)


def _partition(cls: list[int]) -> set[frozenset[int]]:
    return {frozenset(q for q, c in enumerate(cls) if c == k) for k in set(cls)}


@SETTINGS
@given(automata(max_states=6, max_edges=14, num_sets=None, state_based=None))
def test_on_a_deterministic_automaton_mutual_simulation_is_bisimulation(aut: Automaton) -> None:
    # simulation_reduce relies on it to skip the fixpoint on deterministic automata.
    det = made_deterministic(aut)
    assert det.is_deterministic
    classes, _ = mutual_classes(direct_simulation(det))
    assert _partition(classes) == _partition(signature_classes(det))
