"""Negation normal form and the simplification rules: each rule, and equivalence."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Propositional
from ltlkit.ltl.eventual import is_eventual, is_suspendable, is_universal
from ltlkit.ltl.formula import And, F, Formula, G, Not, Op, Or, X
from ltlkit.ltl.nnf import negation_nnf, nnf
from ltlkit.ltl.parser import parse
from ltlkit.ltl.semantics import satisfies
from ltlkit.ltl.simplify import simplify
from tests.formula_strategies import formulas, lassos

SIGMA = Propositional(("a", "b", "c", "d"))


@pytest.mark.parametrize(
    ("before", "after"),
    [
        ("X true", "true"),
        ("X false", "false"),
        ("F true", "true"),
        ("F false", "false"),
        ("F F a", "F a"),
        ("F(a U b)", "F b"),
        ("F(a M b)", "F(a & b)"),
        ("F G F a", "G F a"),
        ("G true", "true"),
        ("G false", "false"),
        ("G G a", "G a"),
        ("G(a R b)", "G b"),
        ("G(a W b)", "G(a | b)"),
        ("G F G a", "F G a"),
        ("G(a & F b & F c)", "G a & G F b & G F c"),
        ("G(F a & F b)", "G F a & G F b"),
        ("a U true", "true"),
        ("a U false", "false"),
        ("false U a", "a"),
        ("true U a", "F a"),
        ("a U a", "a"),
        ("X a U X b", "X(a U b)"),
        ("a R true", "true"),
        ("a R false", "false"),
        ("true R a", "a"),
        ("false R a", "G a"),
        ("a R a", "a"),
        ("X a R X b", "X(a R b)"),
        ("a U (b | G a)", "a W b"),
        ("X a W (b | G X a)", "X a W b"),
        ("a R (b & F a)", "a M b"),
        ("X a M (b & F X a)", "b & X(b U a)"),  # X a M b, then b Boolean
        ("a W true", "true"),
        ("true W a", "true"),
        ("false W a", "a"),
        ("a W false", "G a"),
        ("a W a", "a"),
        ("a M false", "false"),
        ("false M a", "false"),
        ("true M a", "a"),
        ("a M true", "F a"),
        ("a M a", "a"),
        ("X c M b", "b & X(b U c)"),
        ("X c M (b & G d)", "X c M (b & G d)"),  # b must be Boolean
        ("G a & G b & c", "G(a & b) & c"),
        ("G a & G F b", "G a & G F b"),  # GF terms stay apart
        ("X a & X b", "X(a & b)"),
        ("F a | F b | c", "F(a | b) | c"),
        ("G F a | G F b | X c", "X(c | G F(a | b))"),  # X a | s = X(a | s), s suspendable
        ("G F a | G F X b", "G F(a | b)"),
        ("X a | X b", "X(a | b)"),
        ("F F a | F b", "F(a | b)"),
        ("F(b | F a)", "F(a | b)"),
        ("a U (a & b)", "b M a"),  # Spot's forms of M and W
        ("a R (b | a)", "b W a"),
        ("F(a R (a | b))", "F(a | G b)"),
        ("F(a | (b U c))", "F(a | c)"),  # a disjunct under F: where it holds, c does
        ("F(a | (b M c))", "F(a | (b & c))"),
        ("G(a & (b R c))", "G(a & c)"),
        ("G(a & (b W c))", "G(a & (b | c))"),
        # F and suspendable terms only, no X: one F (an initial self-loop)
        ("F a | G F b", "F(a | G F b)"),
        ("F G a | G F b", "F(G a | G F b)"),
        ("(G F a & F G b) | F c", "F((G F a & F G b) | c)"),
        ("F a | G F b | G c", "F a | G F b | G c"),  # G c is not suspendable
        ("F a | G F b | X c", "F a | X(c | G F b)"),
        ("X a | F G b | c", "c | X(a | F G b)"),
        ("X a & G F b", "X a & G F b"),  # (the dual for & is not made)
        # pure eventualities, universalities, suspendable formulas (ltlkit.ltl.eventual)
        ("G(a & X F b)", "G a & G F b"),
        ("G(a & XF(b & XFc))", "G a & G F b & G F c"),
        ("G X F a", "G F a"),
        ("G F X a", "G F a"),
        ("F G X a", "F G a"),
        ("F X G a", "F G a"),
        ("X G F a", "G F a"),
        ("F(a & G F b)", "F a & G F b"),
        ("G(a | F G b)", "G a | F G b"),
        ("G F(a U b)", "G F b"),
        ("F(a & F b)", "!a U (a & F b)"),
        ("F(a & F(b & F c))", "!a U (a & (!b U (b & F c)))"),
        ("G !a | F(a & F b)", "!a W (a & F b)"),
        ("G F(a & F b)", "G F a & G F b"),
        ("G F(a & X G b)", "G F a & F G b"),  # a pure universality only has to hold once
        ("G F(a & G b & F c)", "G F a & F G b & G F c"),
        ("F G(a | X F b)", "F(G a | G F b)"),
        ("a U F b", "F b"),
        ("a U X F b", "X F b"),
        ("(a M b) U G F c", "G F c"),
        ("a R G b", "G b"),
        ("a R (G b | X G c)", "G b | X G c"),
        ("G(F a R G b)", "G b"),
        ("F(a U (F b & G F c))", "F b & G F c"),
        # folded by syntactic implication (ltlkit.ltl.implication_rules)
        ("G a & F a", "G a"),
        ("F a | G a", "F a"),
        ("G a & (F !a | X b)", "G a & X b"),
        ("G a & ((F a & X b) | X c)", "G a & X(b | c)"),
        ("F a | (G !a & X b)", "F a | X b"),
        ("(X a & X b) U X a", "X a"),
        ("(G a) U (F a)", "F a"),
        ("(F b) R (G b)", "G b"),
        ("(X a) R (X !a)", "X G !a"),
        ("a M (b & a)", "a & b"),
        ("a M (b & !a)", "false"),
        ("F(a | G F a)", "F a"),
        ("F(a | (b & X F a))", "F a"),
        ("G(a & F G a)", "G a"),
        ("X b U G b", "X G b"),
        ("(a | G b) W G b", "G(a | G b)"),
        ("(a | G b) U G b", "F G b & G(a | G b)"),
        ("X a R F a", "X F a"),
        ("(a & F b) M F b", "!a U (a & F b)"),
        ("F(a | G F(b | G c))", "F(a | G c | G F b)"),
    ],
)
def test_each_rule(before: str, after: str) -> None:
    assert simplify(parse(before)) is parse(after)


def _equivalent_on(f: Formula, g: Formula, data: st.DataObject) -> None:
    for _ in range(8):
        word = data.draw(lassos(SIGMA))
        assert satisfies(f, word, SIGMA) == satisfies(g, word, SIGMA), (str(f), str(g))


@settings(max_examples=300)
@given(formulas(max_leaves=8), st.data())
def test_simplify_preserves_semantics(f: Formula, data: st.DataObject) -> None:
    _equivalent_on(f, simplify(f), data)


@settings(max_examples=200)
@given(formulas(max_leaves=8))
def test_simplify_is_idempotent(f: Formula) -> None:
    once = simplify(f)
    assert simplify(once) is once


@settings(max_examples=300)
@given(formulas(max_leaves=8), st.data())
def test_nnf_preserves_semantics(f: Formula, data: st.DataObject) -> None:
    _equivalent_on(f, nnf(f), data)


@settings(max_examples=300)
@given(formulas(max_leaves=8))
def test_nnf_has_negations_on_atoms_only(f: Formula) -> None:
    for node in nnf(f).walk():
        assert node.op not in (Op.IMPLIES, Op.EQUIV, Op.XOR)
        if node.op is Op.NOT:
            assert node.args[0].op is Op.AP


@settings(max_examples=300)
@given(formulas(max_leaves=8), st.data())
def test_the_kept_normal_forms_are_right(f: Formula, data: st.DataObject) -> None:
    # nnf() keeps its results with the formulas (and marks each result its own
    # normal form): a second call must give the same, and the form of the negation
    # must be the negation.
    g = nnf(f)
    assert nnf(g) is g and nnf(f) is g
    h = nnf(Not(f))
    assert nnf(Not(f)) is h and nnf(h) is h and negation_nnf(f) is h
    _equivalent_on(Not(f), h, data)


@settings(max_examples=300)
@given(formulas(max_leaves=8), st.data())
def test_a_pure_eventuality_is_equivalent_to_eventually_itself(
    f: Formula, data: st.DataObject
) -> None:
    g = nnf(f)
    if is_eventual(g):
        _equivalent_on(g, F(g), data)
    if is_universal(g):
        _equivalent_on(g, G(g), data)


@settings(max_examples=300)
@given(formulas(max_leaves=4), formulas(max_leaves=4),
       st.sampled_from([Op.U, Op.R, Op.W, Op.M]), st.data())
def test_binary_operators_of_two_eventualities_or_universalities(
    a: Formula, b: Formula, op: Op, data: st.DataObject
) -> None:
    # The operands made pure eventualities (F a) or universalities (G a): each
    # operator of two of them classified as one is equivalent to F / G of itself.
    for wrap, test, outer in ((F, is_eventual, F), (G, is_universal, G)):
        f = nnf(Formula(op, (wrap(a), wrap(b))))
        if test(f):
            _equivalent_on(f, outer(f), data)


@settings(max_examples=300)
@given(formulas(max_leaves=4), formulas(max_leaves=3), st.sampled_from(["G", "XG", "F", "XF"]),
       st.data())
def test_limits_of_an_operand_with_a_pure_eventuality_or_universality(
    a: Formula, b: Formula, wrap: str, data: st.DataObject
) -> None:
    # G F(a & u) = G F a & F u and F G(a | e) = F G a | G F e (u a pure
    # universality, e a pure eventuality) hold, and simplify keeps the semantics of
    # both shapes, whatever the operand.
    x = {"G": G(b), "XG": X(G(b)), "F": F(b), "XF": X(F(b))}[wrap]
    if wrap.endswith("G"):
        _equivalent_on(G(F(And(a, x))), And(G(F(a)), F(x)), data)
    else:
        _equivalent_on(F(G(Or(a, x))), Or(F(G(a)), G(F(x))), data)
    for f in (G(F(And(a, x))), F(G(Or(a, x)))):
        _equivalent_on(f, simplify(f), data)


@settings(max_examples=300)
@given(formulas(max_leaves=3), formulas(max_leaves=3), formulas(max_leaves=3),
       st.sampled_from([Op.U, Op.M, Op.R, Op.W]), st.data())
def test_an_until_or_release_under_f_or_g_keeps_the_semantics(
    a: Formula, b: Formula, c: Formula, op: Op, data: st.DataObject
) -> None:
    # F(a | (b U c)) and F(a | (b M c)), G(a & (b R c)) and G(a & (b W c)), and what
    # simplify makes of them, on random lassos.
    inner = Formula(op, (b, c))
    f = F(Or(a, inner)) if op in (Op.U, Op.M) else G(And(a, inner))
    _equivalent_on(f, simplify(f), data)
    # a U (a & c) = c M a and a R (a | c) = c W a
    g = Formula(op, (b, (And if op in (Op.U, Op.M) else Or)(b, c)))
    _equivalent_on(g, simplify(g), data)


@settings(max_examples=300)
@given(formulas(max_leaves=4), formulas(max_leaves=3), st.booleans(), st.data())
def test_m_of_an_eventuality_and_u_of_a_universality(
    a: Formula, b: Formula, shifted: bool, data: st.DataObject
) -> None:
    # a M e is a pure eventuality and a U u a pure universality, whatever a is.
    e, u = (X(F(b)), X(G(b))) if shifted else (F(b), G(b))
    for f, test, outer in ((Formula(Op.M, (a, e)), is_eventual, F),
                           (Formula(Op.U, (a, u)), is_universal, G)):
        assert test(f)
        _equivalent_on(f, outer(f), data)


@settings(max_examples=300)
@given(formulas(max_leaves=4), formulas(max_leaves=3), st.sampled_from(range(4)), st.data())
def test_rules_of_an_implied_operand_keep_the_semantics(
    a: Formula, b: Formula, shape: int, data: st.DataObject
) -> None:
    # F(a | d) = F a when d -> F a; G(a & c) = G a when G a -> c; a U u = G a & F u
    # and a W u = G a when u -> a; a M e = F a and a R e = F a when a -> e (and
    # G e -> F a for R); each operand built so that the implication holds.
    candidates = [
        [F(Or(a, G(F(a)))), F(Or(a, And(b, X(F(a))))), G(And(a, F(G(a)))), G(And(a, X(a)))],
        [Formula(op, (Or(a, G(b)), G(b))) for op in (Op.U, Op.W)]
        + [Formula(op, (X(G(b)), G(b))) for op in (Op.U, Op.W)],
        [Formula(op, (And(a, F(b)), F(b))) for op in (Op.M, Op.R)]
        + [Formula(op, (X(b), F(b))) for op in (Op.M, Op.R)],
        [Formula(Op.R, (X(F(b)), F(b))), Formula(Op.R, (And(a, X(b)), F(b))),
         F(Or(a, G(F(Or(b, G(nnf(Not(a))))))))],  # F(a | G F(b | u)) = F(a | G F b | u)
    ][shape]
    for f in candidates:
        _equivalent_on(f, simplify(f), data)


def test_eventuality_classes() -> None:
    assert is_eventual(parse("F a & X F b & (c U F d)"))
    assert not is_eventual(parse("a U b"))
    assert is_universal(parse("G a | X G b | (c R G d)"))
    assert not is_universal(parse("a R b"))
    assert all(is_eventual(parse(f"Fa {op} Fb")) for op in "RWM")
    assert all(is_universal(parse(f"Ga {op} Gb")) for op in "UWM")
    assert not is_eventual(parse("a W Fb")) and not is_universal(parse("Ga M b"))
    assert is_eventual(parse("a M Fb")) and is_universal(parse("a U Gb"))
    assert is_suspendable(parse("G F a")) and is_suspendable(parse("F G a"))
    assert not is_suspendable(parse("F a"))


def test_nnf_dualities() -> None:
    assert nnf(parse("!(a U b)")) is parse("!a R !b")
    assert nnf(parse("!(a R b)")) is parse("!a U !b")
    assert nnf(parse("!(a W b)")) is parse("!a M !b")
    assert nnf(parse("!(a M b)")) is parse("!a W !b")
    assert nnf(parse("!F a")) is parse("G !a")
    assert nnf(parse("!X a")) is parse("X !a")
    assert nnf(parse("a -> b")) is parse("!a | b")
