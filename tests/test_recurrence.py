"""``G F ψ`` restarted from a terminal automaton of ``F ψ`` (ltlkit.translation.recurrence).

Checked: the shapes read as a recurrence; which automata are terminal; on random
guarantee formulas ψ, every variant of the construction (transition- or
state-based, from the minimal WDBA with and without replayed histories, and
from the tableau when that is terminal) accepts exactly the lassos of ``G F ψ``; every
state of a deterministic result accepts the same lassos (what lets the initial
state move); the translator's automata of random ``G F`` formulas pass the
ltlcross-style self-check, and so do conjunctions with such a conjunct (the
product of the restarted automaton and the others); and the sizes this
construction gives where the tableau gave more (Spot 2.12's sizes; its BA of
``GF(a <-> XXb) & G(c -> Fd)`` has 15 states).
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.automata.reduce import reduce_automaton
from ltlkit.ltl.formula import And, F, Formula, G, M, Or, U, X, ap
from ltlkit.ltl.nnf import nnf
from ltlkit.ltl.parser import parse
from ltlkit.ltl.semantics import satisfies
from ltlkit.translation.recurrence import is_terminal, recurrence_goal, restarted
from ltlkit.translation.translator import translate, translate_tgba
from ltlkit.translation.wdba import minimize_wdba
from tests.crosscheck import crosscheck
from tests.formula_strategies import lassos, nested_formulas

ATOMS = ("a", "b", "c")


def guarantees(atoms: tuple[str, ...] = ATOMS) -> st.SearchStrategy[Formula]:
    """Random syntactic guarantee formulas (literals, ``& | X F U M``)."""
    literals = st.sampled_from([ap(a) for a in atoms] + [nnf(parse(f"!{a}")) for a in atoms])

    def extend(children: st.SearchStrategy[Formula]) -> st.SearchStrategy[Formula]:
        unary = st.tuples(st.sampled_from((X, X, F)), children).map(lambda t: t[0](t[1]))
        binary = st.tuples(st.sampled_from((And, Or, U, M)), children, children).map(
            lambda t: t[0](t[1], t[2])
        )
        return unary | binary

    return st.recursive(literals, extend, max_leaves=6)


def test_the_shapes_of_a_recurrence() -> None:
    a, b = ap("a"), ap("b")
    assert recurrence_goal(G(F(And(a, X(b))))) is F(And(a, X(b)))
    assert recurrence_goal(G(And(F(a), F(X(b))))) is F(And(a, F(X(b))))
    assert recurrence_goal(G(F(a))) is None  # Boolean: the tableau's own G F a
    assert recurrence_goal(G(And(F(a), F(b)))) is None
    assert recurrence_goal(F(G(a))) is None
    assert recurrence_goal(G(And(F(a), b))) is None
    assert recurrence_goal(G(Or(F(a), F(b)))) is None


def test_terminal_automata() -> None:
    sigma = Propositional(ATOMS)
    for text, terminal in (("F(a & XXb)", True), ("a U b", True), ("Ga", False),
                           ("FGa", False), ("GFa", False)):
        dfa = minimize_wdba(translate(text, events=ATOMS))
        assert dfa is not None
        assert is_terminal(dfa.over(sigma)) == terminal, text


@settings(max_examples=150, deadline=None)
@given(guarantees(), st.sampled_from(["propositional", "events"]), st.data())
def test_every_variant_accepts_the_recurrence(
    psi: Formula, kind: str, data: st.DataObject
) -> None:
    sigma = Propositional(ATOMS) if kind == "propositional" else Events(ATOMS)
    goal = nnf(F(psi))
    tableau = reduce_automaton(translate_tgba(goal, sigma, names=False))
    dfa = minimize_wdba(tableau)
    assert dfa is not None
    if not dfa.edges:  # F ψ is unsatisfiable: no terminal state, no construction
        assert not is_terminal(dfa)
        return
    assert is_terminal(dfa)  # the minimal WDBA of a guarantee
    sources = [dfa, tableau] if is_terminal(tableau) else [dfa]
    variants = [
        restarted(source, state_based=based, replay=replay)
        for source in sources
        for based in (False, True)
        for replay in (False, True)
    ]
    gf = G(goal)
    for _ in range(25):
        w = data.draw(lassos(sigma))
        want = satisfies(gf, w, sigma)
        for aut in variants:
            assert accepts(aut, w) == want, (str(psi), w.text(sigma))


@settings(max_examples=60, deadline=None)
@given(guarantees(), st.data())
def test_every_state_of_a_deterministic_restart_accepts_the_same_words(
    psi: Formula, data: st.DataObject
) -> None:
    sigma = Propositional(ATOMS)
    dfa = minimize_wdba(reduce_automaton(translate_tgba(nnf(F(psi)), sigma, names=False)))
    assert dfa is not None
    if not dfa.edges:
        return
    aut = restarted(dfa, state_based=False)
    assert aut.is_deterministic
    for _ in range(15):
        w = data.draw(lassos(sigma))
        verdicts = {accepts(aut.replace_unchecked(initial=(q,)), w)
                    for q in range(aut.num_states)}
        assert len(verdicts) == 1, (str(psi), w.text(sigma))


@settings(max_examples=80, deadline=None)
@given(nested_formulas(ATOMS, max_size=12), st.sampled_from(["propositional", "events"]))
def test_random_recurrences_pass_the_self_check(psi: Formula, kind: str) -> None:
    assert crosscheck(G(F(psi)), kind, ATOMS, words=40) == []


@settings(max_examples=60, deadline=None)
@given(nested_formulas(ATOMS, max_size=8), nested_formulas(ATOMS, max_size=8),
       st.sampled_from(["propositional", "events"]))
def test_conjunctions_with_a_recurrence_pass_the_self_check(
    psi: Formula, rest: Formula, kind: str
) -> None:
    assert crosscheck(And(G(F(psi)), rest), kind, ATOMS, words=40) == []


@pytest.mark.parametrize(
    ("text", "tgba", "ba"),
    [
        # Spot 2.12's sizes (ltl2tgba, ltl2tgba -B); the tableau gave 9/9, 4/4, 6/6, 4/5.
        ("GF(a <-> XXb)", 4, 6),
        ("GF(a & XXb)", 3, 4),
        ("GF((a & Xb) | (b & XXa))", 4, 5),
        ("GX(p3 U F!(p3 <-> FXX(!p3 U p3)))", 2, 3),
        # conjunctions: the product with the other conjuncts (15/15 and 4/6 before)
        ("GF(a <-> XXb) & G(c -> Fd)", 8, 14),
        ("GF(a & XXb) & GFc", 3, 6),
    ],
)
def test_sizes_of_recurrences(text: str, tgba: int, ba: int) -> None:
    assert translate(text).num_states == tgba
    assert translate(text, kind="ba").num_states == ba
