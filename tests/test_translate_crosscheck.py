"""The translator checked as ltlcross checks a rival: φ against ¬φ, and both against the evaluator.

Three independent oracles (see :mod:`tests.crosscheck`): emptiness of A(φ) × A(¬φ),
the LTL evaluator on random lasso words, and the never claim read back.  The
formulas are the ones once found translated wrongly, every formula of the three
benchmark families and of the paper's patterns, and random formulas of size up to
25 over up to 5 atoms biased towards nested temporal operators.
``LTLKIT_EXAMPLES`` sets the number of random examples (CI: the default; locally
run it with 2000 or more).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest
from hypothesis import example, given, reject, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.automata.compose import product
from ltlkit.automata.emptiness import is_empty
from ltlkit.errors import LimitError
from ltlkit.formats.never import to_never
from ltlkit.ltl.formula import Formula, Not
from ltlkit.ltl.parser import parse, parse_many
from ltlkit.ltl.printer import to_spin
from ltlkit.ltl.semantics import Lasso
from ltlkit.patterns.paper import coverage, reach_avoid, recurrence, sequence
from ltlkit.translation.translator import translate
from tests.crosscheck import crosscheck
from tests.formula_strategies import FIVE_ATOMS, nested_formulas
from tests.never_reader import read_never

FAMILIES = Path(__file__).resolve().parent.parent / "bench" / "families"

#: Translated wrongly before a fix (an eventuality nested under X or
#: inside another eventuality got no mark on edges built before it was discovered).
ISSUE_8 = [
    "G(a -> XF(b & Fc))",
    "G((p0 & XFp1) -> XF(p1 & Fp2))",
    "Fp0 -> (((p1 & X(!p0 U p2)) -> X(!p0 U (p2 & Fp3))) U p0)",
    "G(p0 -> G((p1 & XFp2) -> X(!p2 U (p2 & Fp3))))",
    "G((p0 & Fp1) -> (((p2 & X(!p1 U p3)) -> X(!p1 U (p3 & Fp4))) U p1))",
    "!(!l1 U (l1 & X(!l1 U (l1 & X G !l1))))",
    "!l1 U (l1 & X(!l1 U (l1 & X G !l1)))",
    "b R (!b | X(b R (!b | XFb)))",
]

RANDOM = settings()


def _family(name: str) -> list[Formula]:
    text = (FAMILIES / f"{name}.ltl").read_text(encoding="utf-8")
    return [f for _, f in parse_many(text) if isinstance(f, Formula)]


def _paper_patterns() -> list[Formula]:
    out = []
    for n in (1, 2, 3):
        ev = [f"e{i}" for i in range(1, n + 2)]
        out += [reach_avoid(ev[:-1], ev[-1]), sequence(ev), coverage(ev), recurrence(ev)]
    return out


@pytest.mark.parametrize("text", ISSUE_8)
@pytest.mark.parametrize("alphabet", ["propositional", "events"])
def test_issue_8_formulas_agree_with_semantics(text: str, alphabet: str) -> None:
    f = parse(text)
    names = f.atoms() if alphabet == "propositional" else f.atoms() + ("other",)
    assert crosscheck(f, alphabet, names, words=200, with_never=True) == []


def test_response_with_chained_eventuality_accepts_a_word_without_the_trigger() -> None:
    sigma = Propositional(("a", "b", "c"))
    never_a = Lasso((), (sigma.letter_of(()),))
    for kind in ("tgba", "ba"):
        aut = translate("G(a -> XF(b & Fc))", kind=kind)  # type: ignore[arg-type]
        assert accepts(aut, never_a), kind
    claim = read_never(to_never(translate("G(a -> XF(b & Fc))", kind="ba")), sigma)
    assert accepts(claim, never_a)


def test_an_implication_with_a_satisfiable_premise_is_not_empty() -> None:
    f = "Fp0 -> (((p1 & X(!p0 U p2)) -> X(!p0 U (p2 & Fp3))) U p0)"
    for kind in ("tgba", "ba"):
        assert not is_empty(translate(f, kind=kind))  # type: ignore[arg-type]


@pytest.mark.parametrize("family", ["dwyer", "eh", "sb"])
def test_every_family_formula_passes_the_self_check(family: str) -> None:
    failures = {}
    for f in _family(family):
        problems = crosscheck(f, "propositional", f.atoms(), words=50)
        if problems:
            failures[str(f)] = problems
    assert failures == {}


@pytest.mark.parametrize("alphabet", ["propositional", "events"])
def test_every_paper_pattern_passes_the_self_check(alphabet: str) -> None:
    failures = {}
    for f in _paper_patterns():
        names = f.atoms() if alphabet == "propositional" else f.atoms() + ("idle",)
        problems = crosscheck(f, alphabet, names, words=50, with_never=True)
        if problems:
            failures[str(f)] = problems
    assert failures == {}


@pytest.mark.parametrize("family", ["dwyer", "eh", "sb"])
def test_families_in_spin_syntax_read_as_the_same_languages(family: str) -> None:
    for f in _family(family):
        g = parse(to_spin(f))
        names = f.atoms()
        for left, right in ((f, Not(g)), (g, Not(f))):
            a = translate(left, events=names)
            b = translate(right, events=names)
            assert is_empty(product(a, b)), (str(f), to_spin(f))


def test_ltl2ba_release_syntax() -> None:
    assert parse("[]<>l1 && [](l1 -> X(l2 V (!l1 || l2)))") is parse(
        "GF l1 & G(l1 -> X(l2 R (!l1 | l2)))"
    )
    assert parse("p /\\ q \\/ r") is parse("(p & q) | r")


def _within_limits(run: Callable[[], list[str]]) -> list[str]:
    """The self-check's findings; a formula over the translator's state limit (a
    documented LimitError, e.g. deep X nesting under xor) is no verdict: rejected."""
    try:
        return run()
    except LimitError:
        reject()
        raise AssertionError("unreachable") from None


@RANDOM
@given(nested_formulas(), st.integers(1, 5), st.integers(0, 2**16))
@example(parse("G(a -> XF(b & Fc))"), 3, 0)
@example(parse("b R (!b | X(b R (!b | XFb)))"), 2, 0)
def test_random_nested_formulas_propositional(f: Formula, k: int, seed: int) -> None:
    names = tuple(dict.fromkeys(f.atoms() + FIVE_ATOMS[:k]))
    assert _within_limits(lambda: crosscheck(f, "propositional", names, words=12, seed=seed)) == []


@RANDOM
@given(nested_formulas(), st.integers(0, 2**16))
@example(parse("G(a -> XF(b & Fc))"), 0)
def test_random_nested_formulas_events(f: Formula, seed: int) -> None:
    names = FIVE_ATOMS
    assert Events(names).num_letters == 5
    problems = _within_limits(
        lambda: crosscheck(f, "events", names, words=12, seed=seed, with_never=True)
    )
    assert problems == []
