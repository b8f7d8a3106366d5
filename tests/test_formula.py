"""The formula AST: immutability, hash-consing, normalisation of & and |."""

from __future__ import annotations

import pickle

import pytest
from hypothesis import given, settings

from ltlkit.ltl.formula import FALSE, TRUE, And, F, Formula, G, Not, Op, Or, U, ap, make, rebuild
from ltlkit.ltl.parser import parse
from tests.formula_strategies import formulas

a, b, c = ap("a"), ap("b"), ap("c")


def test_equal_formulas_are_one_object() -> None:
    assert U(a, F(b)) is U(ap("a"), F(ap("b")))
    assert parse("G(a -> F b)") is parse("G (a->Fb)")


def test_and_or_are_flattened_sorted_and_deduplicated() -> None:
    assert And(b, And(a, c), a) is And(a, b, c)
    assert Or(c, b, Or(a)).args == (a, b, c)
    assert And(a) is a and And() is TRUE and Or() is FALSE


def test_constants_and_complements_fold() -> None:
    assert And(a, TRUE) is a and And(a, FALSE) is FALSE
    assert Or(a, TRUE) is TRUE and Or(a, FALSE) is a
    assert And(a, Not(a)) is FALSE and Or(a, Not(a)) is TRUE
    assert Not(Not(a)) is a and Not(TRUE) is FALSE


def test_formulas_are_immutable() -> None:
    with pytest.raises(AttributeError):
        a.op = Op.NOT  # type: ignore[misc]


@settings(max_examples=200)
@given(formulas(max_leaves=8))
def test_pickle_roundtrip_keeps_identity(f: Formula) -> None:
    assert pickle.loads(pickle.dumps(f)) is f


@settings(max_examples=200)
@given(formulas(max_leaves=8))
def test_size_and_atoms_are_structural(f: Formula) -> None:
    assert f.size == 1 + sum(x.size for x in f.args)
    names = {n.name for n in f.walk() if n.op is Op.AP}
    assert set(f.atoms()) == names


def test_boolean_and_literal_queries() -> None:
    assert And(a, Not(b)).is_boolean and not G(a).is_boolean
    assert Not(a).is_literal and not Not(G(a)).is_literal
    assert G(F(a)).atoms() == ("a",)


def test_the_hash_consing_table_forgets_formulas_that_are_gone() -> None:
    import gc

    from ltlkit.ltl.formula import _TABLE

    def ours() -> int:  # the table's entries of this test's atoms and conjunctions
        return sum(
            1 for op, name, args in list(_TABLE)
            if (name or "").startswith("zz") or any((a.name or "").startswith("zz") for a in args)
        )

    kept = [And(ap(f"zz{i}"), ap("yy")) for i in range(50)]
    assert ours() == 100  # 50 atoms, 50 conjunctions
    again = And(ap("zz0"), ap("yy"))
    assert again is kept[0]  # one object per formula
    del kept, again
    gc.collect()
    assert ours() == 0


@settings(max_examples=300)
@given(formulas(max_leaves=8), formulas(max_leaves=4))
def test_rebuild_gives_the_formula_back_over_its_own_operands(f: Formula, g: Formula) -> None:
    assert rebuild(f, f.args) is f is make(f.op, f.args) if f.args else True
    if f.args:  # over other operands it is make
        other = (g, *f.args[1:])
        assert rebuild(f, other) is make(f.op, other)


@settings(max_examples=200)
@given(formulas(max_leaves=10))
def test_atoms_are_those_of_a_walk_in_order_of_first_appearance(f: Formula) -> None:
    walked = tuple(dict.fromkeys(n.name for n in f.walk() if n.op is Op.AP))
    assert f.atoms() == walked
    assert all(g.atoms() == tuple(dict.fromkeys(
        n.name for n in g.walk() if n.op is Op.AP)) for g in f.walk())
