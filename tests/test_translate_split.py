"""Conjunctions over disjoint atoms translated apart (ltlkit.translation.split) against
the lasso oracle, the split forced on small alphabets."""

from __future__ import annotations

from unittest import mock

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Propositional
from ltlkit.ltl.formula import And, Formula
from ltlkit.ltl.nnf import nnf
from ltlkit.ltl.parser import parse
from ltlkit.ltl.semantics import satisfies
from ltlkit.translation import split
from ltlkit.translation.translator import translate
from tests.formula_strategies import formulas, lassos


def test_groups_join_conjuncts_that_share_atoms() -> None:
    f = nnf(parse("G(a -> F b) & GF c & (b U d) & G e & F(c & X e)"))
    groups = split.atom_groups(f)
    assert sorted(sorted(g.atoms()) for g in groups) == [["a", "b", "d"], ["c", "e"]]
    assert split.atom_groups(nnf(parse("G(a -> F b) & F(b | c)"))) == [
        nnf(parse("G(a -> F b) & F(b | c)"))
    ]


def test_sixteen_atoms_are_split_to_the_same_size() -> None:
    f = (
        "G(p0 -> F p1) & G(p2 -> F p3) & G(p4 -> F p5) & G(p6 -> F p7) & (p8 U p9) & "
        "G(p10 -> X p11) & FG(p12 | p13) & GF(p14 & p15)"
    )
    # 96 states for the tableau of the whole formula too (187 s on 2026-12-23).
    assert translate(f).num_states == 96


def _check(parts: list[Formula], kind: str, data: st.DataObject) -> None:
    f = And(*parts)
    names = ("a", "b", "c", "d", "e")
    sigma = Propositional(names)
    with mock.patch.object(split, "MIN_SPLIT_ATOMS", 0):
        aut = translate(f, kind=kind, events=names)  # type: ignore[arg-type]
    assert aut.alphabet == sigma
    if kind == "ba":
        assert aut.num_sets == 1 and aut.is_state_based
    for _ in range(8):
        word = data.draw(lassos(sigma))
        assert accepts(aut, word) == satisfies(f, word, sigma), (str(f), word.text(sigma))


_PARTS = st.tuples(
    formulas(("a", "b"), max_leaves=5),
    formulas(("c", "d"), max_leaves=5),
    formulas(("e",), max_leaves=3),
)


@settings(deadline=None)
@given(_PARTS, st.data())
def test_split_tgba_agrees_with_semantics(parts: tuple[Formula, ...], data: st.DataObject) -> None:
    _check(list(parts), "tgba", data)


@settings(deadline=None)
@given(_PARTS, st.data())
def test_split_ba_agrees_with_semantics(parts: tuple[Formula, ...], data: st.DataObject) -> None:
    _check(list(parts), "ba", data)


def test_many_gf_are_left_to_the_tableau() -> None:
    # Thirty parts of two edges each: 2**30 edges on the product's one state.
    f = nnf(parse(" & ".join(f"GFp{i}" for i in range(30))))
    sigma = Propositional(f.atoms())
    assert split.translate_split(f, sigma, "tgba", translate) is None
    assert len(translate(f).edges) == 31
