"""Postponed suspendable obligations (translation.alternating.postponed) against the semantics.

A state made of a suspendable ``F u`` and of ``F p`` obligations with Boolean ``p``
lets ``F u`` wait until the ``F p`` are fulfilled.  Checked on random formulas of
exactly that shape, in both alphabets, with the ltlcross-style self-check (the
automata of φ and ¬φ have an empty product and agree with the evaluator on random
lasso words), and on the Somenzi & Bloem formula that motivated it.
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.ltl.formula import And, F, Formula, G, Not, Or, ap
from ltlkit.ltl.parser import parse
from ltlkit.translation.translator import translate
from tests.crosscheck import crosscheck
from tests.formula_strategies import nested_formulas

SETTINGS = settings(max_examples=settings().max_examples // 2)
ATOMS = ("a", "b", "c")
LITERALS = st.sampled_from([ap(x) for x in ATOMS] + [Not(ap(x)) for x in ATOMS])


@st.composite
def postponing(draw: st.DrawFn) -> Formula:
    """F p_1 & ... & F p_k & F(G x | G y ...) with Boolean p_i and random x, y."""
    ps = draw(st.lists(st.tuples(LITERALS, LITERALS), min_size=1, max_size=3))
    eventual = [F(And(p, q) if draw(st.booleans()) else Or(p, q)) for p, q in ps]
    univ = draw(st.lists(nested_formulas(ATOMS, min_size=1, max_size=6), min_size=1, max_size=2))
    return And(*eventual, F(Or(*(G(u) for u in univ))))


@SETTINGS
@given(postponing(), st.sampled_from(["propositional", "events"]), st.integers(0, 2**16))
def test_postponed_suspendable_obligations_keep_the_language(
    f: Formula, alphabet: str, seed: int
) -> None:
    assert crosscheck(f, alphabet, ATOMS, words=30, seed=seed) == []


def test_the_somenzi_bloem_formula_is_as_small_as_spots() -> None:
    f = parse("!(Gp1 | Gp2 | (G(p1 | GFp0) & G(p2 | GF!p0)))")
    assert crosscheck(f, "propositional", f.atoms(), words=100) == []
    assert translate(f).num_states == 6
