"""The LTL parser: syntax, precedence, symbols, and errors (one documented type only)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.errors import LtlSyntaxError
from ltlkit.ltl.formula import FALSE, TRUE, And, Equiv, F, G, Implies, Not, Or, U, W, X, Xor, ap
from ltlkit.ltl.parser import parse, parse_many
from ltlkit.ltl.printer import conjunction_text, to_spot, to_unicode
from tests.formula_strategies import formulas

a, b, c = ap("a"), ap("b"), ap("c")


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("a U b U c", U(a, U(b, c))),  # right associative
        ("a -> b -> c", Implies(a, Implies(b, c))),
        ("a | b & c", Or(a, And(b, c))),  # & binds tighter than |
        ("a xor b & c", Xor(a, And(b, c))),
        ("a | b xor c", Or(a, Xor(b, c))),
        ("F a U b", U(F(a), b)),  # unary binds tighter than U
        ("!a U b", U(Not(a), b)),
        ("a U b & c", And(U(a, b), c)),
        ("a <-> b -> c", Equiv(a, Implies(b, c))),
        ("GFa", G(F(a))),  # Spot's glued operators
        ("XXb", X(X(b))),
        ("GF(a | b)", G(F(Or(a, b)))),
        ("FWD", ap("FWD")),  # an upper-case word is an atom
        ("R1 U D1", U(ap("R1"), ap("D1"))),
        ('"R1 to D1" W b', W(ap("R1 to D1"), b)),
        ('"say \\"hi\\""', ap('say "hi"')),
        ("true U false", U(TRUE, FALSE)),
        ("1 & 0", FALSE),
        ("Ftrue", F(TRUE)),
    ],
)
def test_precedence_and_associativity(text: str, expected: object) -> None:
    assert parse(text) is expected


@pytest.mark.parametrize(
    ("text", "ascii_text"),
    [
        ("□(◇a ∧ ◇b)", "G(Fa & Fb)"),
        ("○a → ¬b", "Xa -> !b"),
        ("a ↔ b", "a <-> b"),
        ("a ∨ b", "a | b"),
        ("<>[] a", "FGa"),
        ("a && b || c", "(a & b) | c"),
        ("a /\\ b \\/ c", "(a & b) | c"),
        ("a => b", "a -> b"),
        ("~a ^ b", "!a xor b"),
        ("⊤ ∧ ⊥", "false"),
    ],
)
def test_alternative_symbols(text: str, ascii_text: str) -> None:
    assert parse(text) is parse(ascii_text)


@settings(max_examples=300)
@given(formulas(max_leaves=10))
def test_print_then_parse_is_identity(f: object) -> None:
    assert parse(to_spot(f)) is f  # type: ignore[arg-type]
    assert parse(to_unicode(f)) is f  # type: ignore[arg-type]


@settings(max_examples=100)
@given(st.text(st.sampled_from("abFGXURWM!&|()-><\"x 01∧◇□¬→"), max_size=15))
def test_quoted_atoms_roundtrip(name: str) -> None:
    if not name:
        return
    f = ap(name)
    assert parse(to_spot(f)) is f


def _mutate(text: str, edits: list[tuple[int, int, str]]) -> str:
    for kind, pos, char in edits:
        pos = pos % (len(text) + 1)
        if kind == 0:
            text = text[:pos] + text[pos + 1 :]
        elif kind == 1:
            text = text[:pos] + char + text[pos:]
        else:
            text = text[:pos] + char + text[pos + 1 :]
    return text


_NOISE = st.sampled_from(list("ab()!&|-><UXFGRWM \"\\x1~^[]$◇□¬∧\n"))


@settings(max_examples=400)
@given(
    formulas(max_leaves=8),
    st.lists(st.tuples(st.integers(0, 2), st.integers(0, 200), _NOISE), min_size=1, max_size=4),
)
def test_mutated_formulas_parse_or_raise_the_one_error(f: object, edits: list) -> None:
    text = _mutate(to_spot(f), edits)  # type: ignore[arg-type]
    try:
        result = parse(text)
    except LtlSyntaxError as exc:
        assert exc.line is not None and exc.column is not None
        assert "^" in exc.message or exc.message.startswith("syntax error")
    else:
        assert parse(to_spot(result)) is result


@settings(max_examples=300)
@given(st.text(max_size=30))
def test_random_text_parses_or_raises_the_one_error(text: str) -> None:
    try:
        parse(text)
    except LtlSyntaxError:
        pass


@pytest.mark.parametrize(
    ("text", "line", "column", "phrase"),
    [
        ("a &", 1, 4, "ends too early"),
        ("(a | b", 1, 7, "unbalanced '('"),
        ("a ) b", 1, 3, "unbalanced ')'"),
        ("a b", 1, 3, "unexpected b"),
        ("a $ b", 1, 3, "unexpected character '$'"),
        ("a U\n  U b", 2, 3, "unexpected U"),
        ("", 1, 1, "empty"),
    ],
)
def test_syntax_errors_point_at_the_input(text: str, line: int, column: int, phrase: str) -> None:
    with pytest.raises(LtlSyntaxError) as info:
        parse(text, source="f.ltl")
    err = info.value
    assert (err.line, err.column, err.file) == (line, column, "f.ltl")
    assert phrase in err.message
    if text:
        assert err.message.splitlines()[-1].strip() == "^"
        assert str(err).startswith(f"f.ltl:{line}:{column}: ")


def test_parse_many_reports_bad_lines_and_keeps_the_others() -> None:
    results = parse_many("GFa\n# comment\n\na U\nFb\n", source="x.ltl")
    assert [line for line, _ in results] == [1, 4, 5]
    assert results[0][1] is G(F(a))
    bad = results[1][1]
    assert isinstance(bad, LtlSyntaxError) and bad.line == 4 and bad.file == "x.ltl"
    assert results[2][1] is F(b)


@settings(max_examples=300)
@given(st.lists(formulas(max_leaves=4) | st.sampled_from([TRUE, FALSE, ap("a"), Not(ap("a"))]),
                max_size=5))
def test_conjunction_text_is_the_text_of_the_conjunction(parts: list) -> None:
    # The translator's state names: the text of And(*parts) without making it.
    assert conjunction_text(parts) == to_spot(And(*parts))
