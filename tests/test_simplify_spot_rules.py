"""The rewriting rules taken from Spot's simplifier for the random formulas of
``bench/`` (docs/translator.md, step 1): each checked as an equivalence on random
lasso words, on random operands of its shape, and through the translator."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Propositional
from ltlkit.ltl.eventual import is_eventual, is_universal
from ltlkit.ltl.formula import And, F, Formula, G, M, Or, R, U, W, X
from ltlkit.ltl.nnf import nnf
from ltlkit.ltl.parser import parse
from ltlkit.ltl.semantics import satisfies
from ltlkit.ltl.simplify import simplify
from ltlkit.ltl.syntactic_implication import Implication
from ltlkit.translation.translator import translate
from tests.formula_strategies import ATOMS, formulas, lassos

NAMES = ATOMS[:3]
SIGMA = Propositional(NAMES)


@pytest.mark.parametrize(
    ("before", "after"),
    [
        ("X a W X b", "X(a W b)"),
        ("X a M X b", "X(a M b)"),
        ("F a M b", "b & F a"),
        ("G a W b", "b | G a"),
        ("(F a & X F b) M c", "c & F a & X F b"),
        ("F X a", "X F a"),
        ("G X a", "X G a"),
        ("F(X a & X X b)", "X F(a & X b)"),
        ("F a | X F b", "F(a | X b)"),
        ("F G a & F X a", "F G a"),  # F G a -> X F a: a pure universality holds next
        ("a W F b", "F b | G a"),
        ("a M G b", "G b & F a"),
        ("G F(a | G F b)", "G F(a | b)"),
        ("G F(a | F G b)", "G F(a | G b)"),  # F(a | F b) = F(a | b) comes first
        ("G F(a | G b)", "G F(a | G b)"),  # G b is not suspendable: F(G b | G F a) is larger
        ("X a W (b | G X a)", "X a W b"),  # G X a is X G a by then
        ("a U G a", "G a"),
        ("a W G a", "G a"),
        ("a R F a", "F a"),
        ("a M F a", "F a"),
        ("F X G a", "F G a"),  # kept to _f_universal
        ("G X F a", "G F a"),  # kept to _g_eventual
        ("F(a W b)", "F(b | G a)"),
        ("F a U (a & b)", "F(a & b)"),
        ("G a R (a | b)", "G(a | b)"),
        ("(a & c) U (a U b)", "a U b"),
        ("(a | c) U (a U b)", "(a | c) U b"),
        ("(a | c) R (a R b)", "a R b"),
        ("(a & c) R (a R b)", "(a & c) R b"),
        ("G(a M b)", "G b & G F a"),
        ("G F(a | X b)", "G F(a | b)"),
        ("F G(a & X(b U c))", "F G(a & (b U c))"),
        ("F(a | X G b)", "F(a | G b)"),
        ("F(a | G(b | X G c))", "F(a | G b | G c)"),
        ("F G(b | G c)", "F(G b | G c)"),
        ("F G a U X(b U c)", "X(F G a U (b U c))"),
        ("G F a R X(b U c)", "X(G F a R (b U c))"),
        ("a U X b", "a U X b"),  # a is not suspendable
        ("F G a & c & F G b", "c & F G(a & b)"),
    ],
)
def test_each_rule(before: str, after: str) -> None:
    assert simplify(parse(before)) is parse(after)


operands = formulas(NAMES, max_leaves=5).map(nnf)
# Shapes of pure eventualities and universalities (ltlkit.ltl.eventual).
EVENTUAL: tuple[Callable[[Formula, Formula], Formula], ...] = (
    lambda a, b: F(a), lambda a, b: X(F(a)), lambda a, b: U(a, F(b)), lambda a, b: G(F(a)),
)
UNIVERSAL: tuple[Callable[[Formula, Formula], Formula], ...] = (
    lambda a, b: G(a), lambda a, b: X(G(a)), lambda a, b: R(a, G(b)), lambda a, b: F(G(a)),
)
SUSPENDABLE: tuple[Callable[[Formula, Formula], Formula], ...] = (
    lambda a, b: G(F(a)), lambda a, b: F(G(a)), lambda a, b: Or(G(F(a)), F(G(b))),
)
RULES: dict[str, Callable[[Callable[..., Any]], tuple[Formula, Formula]]] = {
    "X a W X b = X(a W b)": lambda d: (W(X(a := d(operands)), X(b := d(operands))), X(W(a, b))),
    "X a M X b = X(a M b)": lambda d: (M(X(a := d(operands)), X(b := d(operands))), X(M(a, b))),
    "e M b = e & b": lambda d: (
        M(e := d(st.sampled_from(EVENTUAL))(d(operands), d(operands)), b := d(operands)),
        And(e, b),
    ),
    "u W b = u | b": lambda d: (
        W(u := d(st.sampled_from(UNIVERSAL))(d(operands), d(operands)), b := d(operands)),
        Or(u, b),
    ),
    "a W e = e | G a": lambda d: (
        W(a := d(operands), e := d(st.sampled_from(EVENTUAL))(d(operands), d(operands))),
        Or(e, G(a)),
    ),
    "a M u = u & F a": lambda d: (
        M(a := d(operands), u := d(st.sampled_from(UNIVERSAL))(d(operands), d(operands))),
        And(u, F(a)),
    ),
    "G F(a | s) = G F a | s": lambda d: (
        G(F(Or(a := d(operands), s := G(F(d(operands)))))), Or(G(F(a)), s)
    ),
    "a U G a = G a": lambda d: (U(a := d(operands), G(a)), G(a)),
    "a W G a = G a": lambda d: (W(a := d(operands), G(a)), G(a)),
    "a R F a = F a": lambda d: (R(a := d(operands), F(a)), F(a)),
    "a M F a = F a": lambda d: (M(a := d(operands), F(a)), F(a)),
    "F X a = X F a": lambda d: (F(X(a := d(operands))), X(F(a))),
    "G X a = X G a": lambda d: (G(X(a := d(operands))), X(G(a))),
    "F(a W b) = F(b | G a)": lambda d: (F(W(a := d(operands), b := d(operands))), F(Or(b, G(a)))),
    "G(a M b) = G b & G F a": lambda d: (
        G(M(a := d(operands), b := d(operands))), And(G(b), G(F(a)))
    ),
    "e U b = F b when b -> e": lambda d: (
        U(F(x := d(operands)), b := And(x, d(operands))), F(b)
    ),
    "u R b = G b when u -> b": lambda d: (
        R(G(x := d(operands)), b := Or(x, d(operands))), G(b)
    ),
    "a U (b U c) = b U c when a -> b": lambda d: (
        U(And(b := d(operands), d(operands)), u := U(b, d(operands))), u
    ),
    "a U (b U c) = a U c when b -> a": lambda d: (
        U(a := Or(b := d(operands), d(operands)), U(b, c := d(operands))), U(a, c)
    ),
    "a R (b R c) = b R c when b -> a": lambda d: (
        R(Or(b := d(operands), d(operands)), r := R(b, d(operands))), r
    ),
    "a R (b R c) = a R c when a -> b": lambda d: (
        R(a := And(b := d(operands), d(operands)), R(b, c := d(operands))), R(a, c)
    ),
    "G F(a | X b) = G F(a | b)": lambda d: (
        G(F(Or(a := d(operands), X(b := d(operands))))), G(F(Or(a, b)))
    ),
    "F G(a & X b) = F G(a & b)": lambda d: (
        F(G(And(a := d(operands), X(b := d(operands))))), F(G(And(a, b)))
    ),
    "F(a | X u) = F(a | u)": lambda d: (
        F(Or(a := d(operands), X(u := d(st.sampled_from(UNIVERSAL))(d(operands), d(operands))))),
        F(Or(a, u)),
    ),
    "F(a | G(b | u)) = F(a | G b | u)": lambda d: (
        F(Or(a := d(operands), G(Or(b := d(operands), u := d(st.sampled_from(UNIVERSAL))(
            d(operands), d(operands)))))),
        F(Or(a, G(b), u)),
    ),
    "q U X b = X(q U b)": lambda d: (
        U(q := d(st.sampled_from(SUSPENDABLE))(d(operands), d(operands)), X(b := d(operands))),
        X(U(q, b)),
    ),
    "q R X b = X(q R b)": lambda d: (
        R(q := d(st.sampled_from(SUSPENDABLE))(d(operands), d(operands)), X(b := d(operands))),
        X(R(q, b)),
    ),
    "F G a & F G b = F G(a & b)": lambda d: (
        And(F(G(a := d(operands))), F(G(b := d(operands)))), F(G(And(a, b)))
    ),
    "F a | X F b = F(a | X b)": lambda d: (
        Or(F(a := d(operands)), X(F(b := d(operands)))), F(Or(a, X(b)))
    ),
}


@settings(max_examples=300)
@given(st.sampled_from(sorted(RULES)), st.data())
def test_rules_are_equivalences(name: str, data: st.DataObject) -> None:
    before, after = RULES[name](data.draw)
    if "e M b" in name:
        assert is_eventual(before.args[0])
    if "u W b" in name:
        assert is_universal(before.args[0])
    done = simplify(before)
    for _ in range(8):
        word = data.draw(lassos(SIGMA))
        truth = satisfies(before, word, SIGMA)
        assert satisfies(after, word, SIGMA) == truth, (name, str(before), str(after))
        assert satisfies(done, word, SIGMA) == truth, (str(before), str(done))


@settings(max_examples=100, deadline=None)
@given(st.sampled_from(sorted(RULES)), st.sampled_from(("tgba", "ba")), st.data())
def test_translated_shapes_agree_with_semantics(
    name: str, kind: str, data: st.DataObject
) -> None:
    before, _ = RULES[name](data.draw)
    aut = translate(before, kind=kind, events=NAMES)  # type: ignore[arg-type]
    for _ in range(6):
        word = data.draw(lassos(SIGMA))
        assert accepts(aut, word) == satisfies(before, word, SIGMA), (str(before), kind)


@settings(max_examples=300)
@given(st.sampled_from(UNIVERSAL), operands, operands, operands, st.data())
def test_a_universality_implies_what_it_implies_next(
    shape: Callable[[Formula, Formula], Formula], a: Formula, b: Formula, g: Formula,
    data: st.DataObject,
) -> None:
    u = shape(a, b)
    if not Implication(SIGMA.formula_labels).implies(u, X(g)):
        return
    for _ in range(8):
        word = data.draw(lassos(SIGMA))
        assert not satisfies(u, word, SIGMA) or satisfies(X(g), word, SIGMA), (str(u), str(g))
