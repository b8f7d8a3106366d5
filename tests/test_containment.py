"""Rewriting by language containment (translation.containment): equivalence, and the cases it finds.

Checked: the rewritten formula is equivalent to the original on random lasso words
(the LTL evaluator), in both alphabets, with the translator's own emptiness
check; a valid disjunction that syntactic implication misses becomes ``true``;
an unsatisfiable conjunction becomes ``false``; an operand implied by the others
(in ``&``) or implying them (in ``|``) is dropped, and ``U``/``R`` fold by implications
that only automata show; the probe words' verdicts match the semantics; and under the event alphabet
``F a & F b`` stays (two events can happen at different steps) while ``a & b``
at one step is unsatisfiable.
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Alphabet, Events, Propositional
from ltlkit.automata.emptiness import is_empty
from ltlkit.ltl.formula import FALSE, TRUE, Formula
from ltlkit.ltl.nnf import nnf
from ltlkit.ltl.parser import parse
from ltlkit.ltl.semantics import Lasso, satisfies
from ltlkit.ltl.simplify import simplify
from ltlkit.translation.containment import (
    MAX_SIZE,
    PROBE_WORDS,
    Probe,
    probe_words,
    simplify_by_containment,
)
from ltlkit.translation.translator import translate_tgba, unsatisfiable_over
from tests.formula_strategies import lassos, nested_formulas

SETTINGS = settings(max_examples=settings().max_examples // 2)
ATOMS = ("a", "b", "c")


def _rewrite(f: Formula, sigma: Alphabet) -> Formula:
    return simplify_by_containment(nnf(f), lambda g: is_empty(translate_tgba(simplify(g), sigma)))


@SETTINGS
@given(nested_formulas(ATOMS, max_size=15), st.sampled_from(["propositional", "events"]),
       st.data())
def test_the_rewritten_formula_is_equivalent(f: Formula, kind: str, data: st.DataObject) -> None:
    sigma = Propositional(ATOMS) if kind == "propositional" else Events(ATOMS)
    g = _rewrite(f, sigma)
    for _ in range(20):
        w = data.draw(lassos(sigma))
        assert satisfies(g, w, sigma) == satisfies(f, w, sigma), (str(f), str(g))


def test_a_valid_disjunction_is_true() -> None:
    sigma = Propositional(("p0", "p1"))
    assert _rewrite(parse("(Xp0 U p1) | !X(p0 U (p0 & p1))"), sigma) is TRUE
    g = _rewrite(parse("G(p0 -> Fp1) & (!X(p0 U p1) | (Xp0 U Xp1))"), sigma)
    assert g is nnf(parse("G(p0 -> Fp1)"))


def test_an_unsatisfiable_conjunction_is_false() -> None:
    sigma = Propositional(("a", "b"))
    assert _rewrite(parse("G a & X(F !a | b) & X !b & XG a"), sigma) is FALSE


def test_the_event_alphabet_decides_its_own_implications() -> None:
    events = Events(("a", "b"))
    assert _rewrite(parse("F(a & b) & G(a | b)"), events) is FALSE
    assert _rewrite(parse("F a & F b"), events) is parse("F a & F b")
    assert _rewrite(parse("F(a & b) & G(a | b)"), Propositional(("a", "b"))) is not FALSE


@SETTINGS
@given(nested_formulas(ATOMS, max_size=12), st.sampled_from(["propositional", "events"]))
def test_the_unsatisfiability_test_agrees_with_emptiness(f: Formula, kind: str) -> None:
    # unsatisfiable_over answers from probe words when one is a model: the answer
    # must be the automaton's all the same.
    sigma: Alphabet = Propositional(ATOMS) if kind == "propositional" else Events(ATOMS)
    g = nnf(f)
    assert unsatisfiable_over(sigma)(g) == is_empty(translate_tgba(simplify(g), sigma)), str(f)


def test_the_probe_words_are_fixed_and_valid() -> None:
    for sigma in (Propositional(ATOMS), Events(ATOMS), Propositional(("a",))):
        words = probe_words(sigma)
        assert words == probe_words(sigma)
        assert len(set(words)) == len(words) == PROBE_WORDS
        for w in words:
            assert all(0 <= x < sigma.num_letters for x in w.prefix + w.cycle)


def test_an_operand_implied_on_automata_is_dropped() -> None:
    sigma = Propositional(("p1", "p2"))
    # G p1 R X p1 is X G p1, and implies G F p1: neither is seen syntactically
    assert simplify(_rewrite(parse("XXX((Gp1 R Xp1) | XG(Fp1 U p1))"), sigma)) is nnf(parse("GFp1"))
    assert simplify(_rewrite(nnf(parse("(Gp1 R Xp1) & GFp1")), sigma)) is nnf(parse("XGp1"))
    assert _rewrite(nnf(parse("(Gp1 R Xp1) | FGp1 | p2")), sigma) is nnf(parse("FGp1 | p2"))


def test_a_valid_or_unsatisfiable_temporal_subformula_is_a_constant() -> None:
    # F(p | G !p): p some day, or never again; G(p & F !p): p always and not always
    sigma = Propositional(("p", "q"))
    assert _rewrite(parse("q & XF(p | G!p)"), sigma) is parse("q")
    assert _rewrite(parse("q | XG(p & F!p)"), sigma) is parse("q")
    assert _rewrite(parse("(Fq R p) M (q & FX(!p xor Fp))"), sigma) is nnf(parse("(Fq R p) M q"))


def test_an_operand_is_dropped_from_a_formula_of_50_nodes() -> None:
    # p3 & XX(p1 M ...) implies the first disjunct (p3 now, and p2 or X p3 later):
    # Spot drops it too; the whole disjunction has 50 nodes
    sigma = Propositional(("p1", "p2", "p3"))
    a = "(XF(p2 | Xp3) & (Fp3 | G!p2))"
    b = "(!p3 & XX(!p1 W ((p3 & Gp2) | (!p3 & F!p2))))"
    f = nnf(parse(f"{a} | (p3 & XX(p1 M ((!p3 & Gp2) | (p3 & F!p2)))) | {b}"))
    assert 50 == f.size <= MAX_SIZE
    assert _rewrite(f, sigma) is nnf(parse(f"{a} | {b}"))


def test_of_two_equivalent_operands_the_smaller_stays() -> None:
    # F p1 W X p1 is X F p1: each implies the other, and the smaller one is kept
    # whichever comes first
    sigma = Propositional(("p1",))
    for text in ("XFp1 & (Fp1 W Xp1)", "(Fp1 W Xp1) & XFp1", "XFp1 | (Fp1 W Xp1)"):
        assert _rewrite(nnf(parse(text)), sigma) is nnf(parse("XFp1")), text


def test_until_and_release_fold_by_implications_on_automata() -> None:
    sigma = Propositional(("p1",))
    assert _rewrite(nnf(parse("(Gp1 R Xp1) U GFp1")), sigma) is nnf(parse("GFp1"))
    assert simplify(_rewrite(nnf(parse("GFp1 R (Gp1 R Xp1)")), sigma)) is nnf(parse("XGp1"))


@SETTINGS
@given(nested_formulas(ATOMS, max_size=12), st.sampled_from(["propositional", "events"]))
def test_the_probe_answers_as_the_semantics(f: Formula, kind: str) -> None:
    sigma: Alphabet = Propositional(ATOMS) if kind == "propositional" else Events(ATOMS)
    g = nnf(f)
    models = any(satisfies(g, w, sigma) for w in _suffixes(probe_words(sigma)))
    assert (Probe(sigma)(g) != 0) == models, str(f)


def _suffixes(words: list[Lasso]) -> list[Lasso]:
    """Every word starting at some position of one of ``words``."""
    out = []
    for w in words:
        out += [Lasso(w.prefix[i:], w.cycle) for i in range(len(w.prefix))]
        out += [Lasso((), w.cycle[j:] + w.cycle[:j]) for j in range(len(w.cycle))]
    return out


def test_the_probe_refutes_at_later_positions() -> None:
    sigma = Propositional(("a",))
    probe = Probe(sigma)
    # no probe word satisfies a & X a & X X !a at its first position (prefixes of at
    # most 2 letters, cycles of at most 3), but a later position of one does
    assert probe(parse("X(a & X(a & X !a))")) != 0


def test_the_stronger_checks_keep_the_right_operand() -> None:
    sigma = Propositional(("a", "b"))
    cases = {
        "a U (a R Fb)": "a R Fb",  # a U b -> b, and a -> b does not hold
        "GF!a R Fa": "Fa",  # b -> a R b
        "F(Fb R Fa)": "Fb R Fa",  # F a -> a
        "G(Fa U Gb)": "Fa U Gb",  # a -> G a
    }
    for before, after in cases.items():
        assert _rewrite(nnf(parse(before)), sigma) is nnf(parse(after)), before
