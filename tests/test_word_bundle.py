"""The bit-parallel semantics (ltl.word_bundle) against the plain one (ltl.semantics).

Checked: on random formulas (every operator, ``xor``, ``<->`` and ``->`` included)
and random bundles of lasso words in both alphabets, bit ``k`` of
``WordBundle.models(f)`` is ``satisfies(f, words[k])``, and ``at_start`` agrees with
it; a formula evaluated after its subformulas (kept values) answers as a fresh bundle.
"""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Alphabet, Events, Propositional
from ltlkit.ltl.formula import Formula
from ltlkit.ltl.semantics import satisfies
from ltlkit.ltl.word_bundle import WordBundle
from tests.formula_strategies import formulas, lassos, nested_formulas

ATOMS = ("a", "b", "c")


def _alphabet(kind: str) -> Alphabet:
    return Propositional(ATOMS) if kind == "propositional" else Events(ATOMS)


@given(st.one_of(formulas(ATOMS), nested_formulas(ATOMS, max_size=15)),
       st.sampled_from(["propositional", "events"]), st.data())
def test_the_bundle_agrees_with_the_semantics(f: Formula, kind: str, data: st.DataObject) -> None:
    sigma = _alphabet(kind)
    words = data.draw(st.lists(lassos(sigma, max_prefix=3, max_cycle=4), min_size=1, max_size=8))
    bundle = WordBundle(words, sigma)
    models = bundle.models(f)
    for k, w in enumerate(words):
        assert bool(models >> k & 1) == satisfies(f, w, sigma), (str(f), k)
    assert (bundle.at_start(f) != 0) == (models != 0)


@given(nested_formulas(ATOMS, max_size=12), st.data())
def test_kept_values_change_nothing(f: Formula, data: st.DataObject) -> None:
    sigma = _alphabet("propositional")
    words = data.draw(st.lists(lassos(sigma), min_size=1, max_size=6))
    warm = WordBundle(words, sigma)
    for sub in f.args:
        warm.models(sub)
    assert warm.models(f) == WordBundle(words, sigma).models(f)
