"""Tests of ``ltlkit patterns`` (list, show, instantiate) through ``ltlkit.cli.main``."""

from __future__ import annotations

import json

import pytest

from ltlkit.cli import main
from ltlkit.ltl.parser import parse
from ltlkit.patterns.library import load_library


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    status = main(["patterns", *argv])
    out, err = capsys.readouterr()
    return status, out, err


def test_list_has_one_line_per_pattern_with_name_family_parameters_template(capsys) -> None:  # type: ignore[no-untyped-def]
    status, out, _ = run(capsys, "list")
    assert status == 0
    lines = out.splitlines()
    library = load_library()
    assert len(lines) == len(library) == 26
    for line, p in zip(lines, library.values(), strict=True):
        assert line.split()[:2] == [p.name, p.family]
        assert p.signature in line
        assert line.endswith(p.template)


def test_list_json_filtered_by_family(capsys) -> None:  # type: ignore[no-untyped-def]
    status, out, _ = run(capsys, "list", "--family", "paper", "--format", "json")
    assert status == 0
    records = json.loads(out)
    assert [r["name"] for r in records] == ["reach_avoid", "sequence", "coverage", "recurrence"]
    assert records[2]["example"] == "Fe1 & Fe2 & Fe3"
    assert records[0]["parameters"][0]["kind"] == "atoms"


def test_show_prints_description_parameters_template_and_example(capsys) -> None:  # type: ignore[no-untyped-def]
    status, out, _ = run(capsys, "show", "exact_restricted_avoidance")
    assert status == 0
    assert out.startswith("exact_restricted_avoidance (bounded_avoidance)")
    assert "n>=1" in out and "template: NEST[" in out
    example = next(x for x in out.splitlines() if x.startswith("example:"))
    expected = "!l1 U (l1 & X(!l1 U (l1 & X(!l1 U (l1 & XG!l1)))))"
    assert parse(example.split(":", 1)[1]) is parse(expected)


def test_show_json(capsys) -> None:  # type: ignore[no-untyped-def]
    status, out, _ = run(capsys, "show", "wait", "--format", "json")
    assert status == 0
    assert json.loads(out)["template"] == "{l1} U {p}"


@pytest.mark.parametrize(
    "argv",
    [
        ["sequenced_visit", "l1=kitchen", "l2=office"],
        ["sequenced_visit", "kitchen", "office"],
        ["sequenced_visit", "-p", "l1=kitchen", "-p", "l2=office"],
        ["sequenced_visit", "kitchen", "-p", "l2=office"],
    ],
)
def test_instantiate_prints_the_formula_in_spot_syntax(capsys, argv) -> None:  # type: ignore[no-untyped-def]
    status, out, err = run(capsys, "instantiate", *argv)
    assert (status, out, err) == (0, "F(kitchen & Foffice)\n", "")


def test_instantiate_unicode_and_quoted_events(capsys) -> None:  # type: ignore[no-untyped-def]
    argv = ["instantiate", "reach_avoid", "R1 to D1", "wall", "goal", "--unicode"]
    status, out, _ = run(capsys, *argv)
    assert status == 0
    assert out == '¬("R1 to D1" ∨ wall) U goal\n'


def test_instantiate_a_count(capsys) -> None:  # type: ignore[no-untyped-def]
    status, out, _ = run(capsys, "instantiate", "upper_restricted_avoidance", "l1=door", "n=1")
    assert (status, out) == (0, "!F(door & XFdoor)\n")


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["instantiate", "visits", "a"], "no pattern named 'visits'; did you mean 'visit'"),
        (["show", "nope"], "no pattern named 'nope'"),
        (["instantiate", "wait", "l1=a"], "needs parameter p"),
        (["instantiate", "wait", "l1=a", "p=b", "q=c"], "no parameter 'q'"),
        (["instantiate", "wait", "a", "b", "c"], r"takes 2 value(s) (l1, p), got 3"),
        (["instantiate", "visit", "l1=a", "l3=c"], "l3 is given but l2 not"),
        (["instantiate", "visit"], "at least 1 atom(s)"),
        (["instantiate", "visit", "l1=a", "b"], "bare value 'b' comes after"),
        (["instantiate", "visit", "l1=a", "-p", "l1=b"], "'l1' is given twice"),
        (["instantiate", "visit", "a", "l1=b"], "'l1' is given twice"),
        (["instantiate", "visit", "-p", "l1"], "expected KEY=VALUE"),
        (["instantiate", "lower_restricted_avoidance", "a", "n=many"], "integer >= 1"),
        (["list", "--family", "dance"], "no family 'dance'"),
    ],
)
def test_bad_input_is_exit_2_with_one_clear_sentence(capsys, argv, message) -> None:  # type: ignore[no-untyped-def]
    status, out, err = run(capsys, *argv)
    assert status == 2
    assert out == ""
    assert err.startswith("ltlkit patterns: error: ")
    assert message in err
    assert len(err.strip().splitlines()) == 1


def test_patterns_without_a_subverb_prints_help_and_exits_2(capsys) -> None:  # type: ignore[no-untyped-def]
    status, out, _ = run(capsys)
    assert status == 2
    assert "instantiate" in out and "exit status" in out


@pytest.mark.parametrize("sub", ["list", "show", "instantiate"])
def test_every_subverb_help_ends_with_the_exit_statuses(capsys, sub) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(SystemExit) as info:
        main(["patterns", sub, "--help"])
    assert info.value.code == 0
    assert capsys.readouterr().out.rstrip().endswith("2 bad input, 3 internal error")
