"""The choices of translation.postprocess: a BA read as a one-set TGBA, and the result's size.

Checked: a state-based BA read as a TGBA (edges leaving accepting states marked)
accepts exactly the words the BA accepts (lasso oracle) on random formulas in
both alphabets; a Dwyer et al. pattern whose BA is smaller than its TGBA now gets
a TGBA no larger than that BA, and it passes the ltlcross-style self-check; a BA
degeneralised from the one-set TGBA, when that has fewer states, agrees with the
semantics of the formula.
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.ltl.formula import Formula
from ltlkit.ltl.parser import parse
from ltlkit.ltl.semantics import satisfies
from ltlkit.translation.postprocess import _as_tgba
from ltlkit.translation.translator import translate
from tests.crosscheck import crosscheck
from tests.formula_strategies import lassos, nested_formulas

SETTINGS = settings(max_examples=settings().max_examples // 2)
ATOMS = ("a", "b", "c")


@SETTINGS
@given(nested_formulas(ATOMS, max_size=15), st.sampled_from(["propositional", "events"]),
       st.data())
def test_a_ba_read_as_a_tgba_accepts_the_same_words(
    f: Formula, kind: str, data: st.DataObject
) -> None:
    sigma = Propositional(ATOMS) if kind == "propositional" else Events(ATOMS)
    ba = translate(f, alphabet=kind, kind="ba", events=ATOMS)  # type: ignore[arg-type]
    tgba = _as_tgba(ba)
    assert tgba.num_sets <= 1
    assert not any(tgba.state_marks)
    for _ in range(20):
        w = data.draw(lassos(sigma))
        assert accepts(tgba, w) == accepts(ba, w), (str(f), w.text(sigma))


def test_a_tgba_is_no_larger_than_the_ba() -> None:
    f = parse("G(p1 -> ((p0 -> (!p2 U (p3 & !p2 & X(!p2 U p4)))) U (p2 | G(p0 -> p3 & XFp4))))")
    tgba, ba = translate(f), translate(f, kind="ba")
    assert tgba.num_states <= ba.num_states < 12
    assert crosscheck(f, "propositional", f.atoms(), words=100) == []


def test_a_ba_is_also_degeneralised_from_the_one_set_tgba() -> None:
    # three sets, 9 TGBA states; its transition-based degeneralisation has 4, and
    # their BA 5 where the BA of the three sets has 8
    f = parse("FGFF((GFGp0 U X(p0 M p3)) R p3)")
    assert translate(f).num_states == 4
    assert translate(f, kind="ba").num_states == 5
    assert crosscheck(f, "propositional", f.atoms(), words=100) == []


@SETTINGS
@given(nested_formulas(ATOMS, max_size=15), st.data())
def test_a_ba_by_the_one_set_tgba_accepts_the_formula(f: Formula, data: st.DataObject) -> None:
    sigma = Propositional(ATOMS)
    ba = translate(f, kind="ba", events=ATOMS)
    assert ba.num_sets <= 1
    for _ in range(20):
        w = data.draw(lassos(sigma))
        assert accepts(ba, w) == satisfies(f, w, sigma), (str(f), w.text(sigma))


def test_a_ba_read_back_as_a_smaller_tgba_is_degeneralised_again() -> None:
    # The tableau's 6-state BA read as a TGBA simulates down to 5 states, whose BA
    # has 5 (Spot 2.12's ltl2tgba -B: 5).
    f = "!X(((Fp3 R (p1 W 0)) W F!GXp2) <-> (Fp2 U ((p0 xor !p0) R (!p3 -> p2))))"
    assert translate(f, kind="ba").num_states == 5
    assert crosscheck(parse(f), "propositional", ("p0", "p1", "p2", "p3"), kinds=("ba",)) == []
