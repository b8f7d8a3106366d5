"""The tableau's own reductions of its edges against the lasso semantics.

Two reductions of ``ltlkit.translation.translator`` and ``ltlkit.translation.alternating``
(docs/translator.md, step 2): a target set loses an obligation that a smaller
obligation of the set implies, and a conjunction that is a disjunct of a
disjunctive initial state lets its suspendable ``F`` conjuncts wait as a state
does.  The raw TGBA of :func:`translate_tgba` (no rewriting, no reduction, where
such targets abound) must accept exactly the lasso words that satisfy the
formula, and so must the automaton of its negation.
"""

from __future__ import annotations

import random

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.ltl.formula import Formula, Not
from ltlkit.ltl.nnf import nnf
from ltlkit.ltl.parser import parse
from ltlkit.ltl.semantics import satisfies
from ltlkit.translation.translator import translate, translate_tgba
from tests.crosscheck import random_lasso
from tests.formula_strategies import nested_formulas

ATOMS = ("a", "b", "c")
SETTINGS = settings(max_examples=settings().max_examples // 2, deadline=None)


def _disagreements(f: Formula, alphabet: str, seed: int, words: int = 40) -> list[str]:
    sigma = Propositional(ATOMS) if alphabet == "propositional" else Events(ATOMS)
    rng = random.Random(seed)
    out = []
    for g in (f, Not(f)):
        aut = translate_tgba(nnf(g), sigma, max_states=2000, names=False)
        for _ in range(words):
            w = random_lasso(rng, sigma.num_letters)
            if accepts(aut, w) != satisfies(g, w, sigma):
                out.append(f"{g}: {w.text(sigma)}")
                break
    return out


@SETTINGS
@given(
    nested_formulas(ATOMS, min_size=4, max_size=14),
    st.sampled_from(["propositional", "events"]),
    st.integers(0, 2**16),
)
def test_reduced_targets_keep_the_language(f: Formula, alphabet: str, seed: int) -> None:
    assert _disagreements(f, alphabet, seed) == []


def test_an_obligation_never_stands_for_a_smaller_one() -> None:
    # F(b & Fc) implies Fc, but leaves it when fulfilled: dropping Fc for it would
    # accept (a & b)^ω, where c never holds.
    assert _disagreements(parse("G(a -> XF(b & Fc))"), "propositional", 0, words=200) == []
    assert _disagreements(parse("G(a U X(Xa U Ga))"), "events", 0, words=200) == []


def test_a_disjunct_of_the_initial_state_postpones_its_suspendable_obligation() -> None:
    # (F!p3 & FGp2) | (Gp3 & GF!p2): no state Gp2 & F!p3 (Spot 2.12: 5 states too).
    assert translate("Gp3 <-> XG(1 U !p2)").num_states == 5
    assert translate("F(p1 & (Gp4 xor XFG!p2))").num_states == 5
