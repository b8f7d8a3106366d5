"""The projection reading of a group's formula (ltlkit.planning.foreign_events),
checked against the semantics on random lasso words, both polarities."""

from __future__ import annotations

import itertools

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Events
from ltlkit.ltl.formula import Formula
from ltlkit.ltl.parser import parse
from ltlkit.ltl.semantics import Lasso, satisfies
from ltlkit.planning.foreign_events import ignores_foreign_events, projection_reading
from tests.formula_strategies import formulas

OWN = ("a", "b")
TAU = "t"
WITH_TAU = Events((*OWN, TAU))
ONLY_OWN = Events(OWN)
T = WITH_TAU.event(TAU)


def project(word: Lasso) -> Lasso:
    """The word without τ (its letters renumbered in the alphabet of own events)."""
    keep = lambda part: tuple(ONLY_OWN.event(WITH_TAU.names[x]) for x in part if x != T)  # noqa: E731
    return Lasso(keep(word.prefix), keep(word.cycle))


words = st.builds(
    Lasso,
    st.lists(st.integers(0, 2), max_size=4).map(tuple),
    st.lists(st.integers(0, 2), min_size=1, max_size=4).map(tuple),
).filter(lambda w: any(x != T for x in w.cycle))


@settings(max_examples=settings().max_examples * 2)
@given(formulas(OWN, max_leaves=5), words)
def test_the_projection_reading_is_the_formula_on_the_projection(f: Formula, w: Lasso) -> None:
    assert satisfies(projection_reading(f, TAU), w, WITH_TAU) == satisfies(f, project(w), ONLY_OWN)


def _small_words(n: int) -> list[Lasso]:
    out = []
    for lp in range(n + 1):
        for lc in range(1, n + 1 - lp):
            for letters in itertools.product(range(3), repeat=lp + lc):
                w = Lasso(letters[:lp], letters[lp:])
                if any(x != T for x in w.cycle):
                    out.append(w)
    return out


WORDS = _small_words(5)


def _agrees_everywhere(f: Formula) -> bool:
    return all(satisfies(f, w, WITH_TAU) == satisfies(f, project(w), ONLY_OWN) for w in WORDS)


@settings(max_examples=max(10, settings().max_examples // 3))
@given(formulas(OWN, max_leaves=4))
def test_the_verdict_is_brute_force_on_words_up_to_five_letters(f: Formula) -> None:
    assert ignores_foreign_events(f, OWN, TAU) == _agrees_everywhere(f)


def test_examples_of_both_polarities() -> None:
    for text in ("GF a", "GF a & GF b", "G(a -> F b)", "GF a & FG !b", "F a"):
        assert ignores_foreign_events(parse(text), OWN, TAU), text
    for text in ("G a", "X a", "a U b", "GF(a & X a)", "G(a -> X b)"):
        assert not ignores_foreign_events(parse(text), OWN, TAU), text
        assert not _agrees_everywhere(parse(text)), text
