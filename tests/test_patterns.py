"""Tests of the task patterns and the pattern library (ltlkit.patterns).

The semantic tests evaluate patterns on event lassos (exactly one event per step)
with :func:`ltlkit.ltl.semantics.satisfies` and compare with a direct reading of each
pattern's definition on the word.
"""

from __future__ import annotations

from collections import Counter

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Events
from ltlkit.errors import LtlkitError, SpecError
from ltlkit.ltl.formula import And, F, Formula, G, Not, Op, Or, U, ap
from ltlkit.ltl.parser import parse
from ltlkit.ltl.printer import to_spot
from ltlkit.ltl.semantics import Lasso, satisfies
from ltlkit.patterns.library import FAMILIES, instantiate, load_library
from ltlkit.patterns.paper import coverage, reach_avoid, recurrence, sequence
from ltlkit.patterns.template import TemplateError, compile_template

EVENTS = ("a", "b", "c", "d")
ALPHABET = Events(EVENTS)

MENGHI = {
    "coverage": {"visit", "sequenced_visit", "ordered_visit", "strict_ordered_visit", "fair_visit"},
    "surveillance": {
        "patrolling",
        "sequenced_patrolling",
        "ordered_patrolling",
        "strict_ordered_patrolling",
        "fair_patrolling",
    },
    "avoidance": {"past_avoidance", "global_avoidance", "future_avoidance"},
    "bounded_avoidance": {
        "lower_restricted_avoidance",
        "exact_restricted_avoidance",
        "upper_restricted_avoidance",
    },
    "trigger": {
        "instantaneous_reaction",
        "delayed_reaction",
        "prompt_reaction",
        "bound_reaction",
        "bound_delay",
        "wait",
    },
}
PAPER = {"reach_avoid", "sequence", "coverage", "recurrence"}

names = st.from_regex(r"[a-z][a-z0-9_]{0,5}", fullmatch=True).filter(
    lambda s: s not in ("true", "false", "xor") and not s.startswith(("f", "g", "x"))
)
event_lists = st.lists(names, min_size=1, max_size=6, unique=True)
distinct_events = st.lists(st.sampled_from(EVENTS), min_size=1, max_size=4, unique=True)
lassos = st.builds(
    Lasso,
    st.lists(st.integers(0, len(EVENTS) - 1), max_size=6).map(tuple),
    st.lists(st.integers(0, len(EVENTS) - 1), min_size=1, max_size=4).map(tuple),
)


def unrolled(word: Lasso, times: int) -> list[str]:
    """The word's first ``len(prefix) + times * len(cycle)`` letters, as event names."""
    letters = list(word.prefix) + list(word.cycle) * times
    return [EVENTS[x] for x in letters]


def holds(f: Formula, word: Lasso) -> bool:
    return satisfies(f, word, ALPHABET)


# The paper's four: structure -------------------------------------------------------


@given(event_lists)
def test_sequence_atoms_are_the_events_in_order(events: list[str]) -> None:
    assert sequence(events).atoms() == tuple(events)


@given(event_lists)
def test_sequence_is_a_right_nested_chain_of_eventualities(events: list[str]) -> None:
    f = sequence(events)
    for i, e in enumerate(events):
        assert f.op is Op.F
        f = f.args[0]
        if i == len(events) - 1:
            assert f is ap(e)
        else:
            assert f.op is Op.AND and f.args[0] is ap(e)
            f = f.args[1]


@given(event_lists)
def test_coverage_is_the_conjunction_of_eventualities(events: list[str]) -> None:
    assert coverage(events) is And(*(F(ap(e)) for e in events))
    conjuncts = coverage(events).args if len(events) > 1 else (coverage(events),)
    assert set(conjuncts) == {F(ap(e)) for e in events}


@given(event_lists)
def test_recurrence_is_always_coverage(events: list[str]) -> None:
    assert recurrence(events) is G(coverage(events))


@given(event_lists)
def test_reach_avoid_is_not_any_avoided_until_the_target(events: list[str]) -> None:
    *avoid, target = events
    f = reach_avoid(avoid, target)
    assert f is U(Not(Or(*(ap(e) for e in avoid))), ap(target))
    assert set(f.atoms()) == set(events)


@pytest.mark.parametrize("n", range(1, 9))
@pytest.mark.parametrize("name", sorted(PAPER))
def test_paper_constructors_agree_with_the_library(name: str, n: int) -> None:
    events = [f"e{i}" for i in range(1, n + 1)]
    built = {
        "reach_avoid": lambda: reach_avoid(events[:-1], events[-1]),
        "sequence": lambda: sequence(events),
        "coverage": lambda: coverage(events),
        "recurrence": lambda: recurrence(events),
    }[name]()
    assert instantiate(name, e=events) is built


def test_paper_patterns_print_as_in_the_paper() -> None:
    e = ["E1", "E2", "E3"]
    assert to_spot(reach_avoid(e[:2], e[2])) == "!(E1 | E2) U E3"
    assert to_spot(sequence(e)) == "F(E1 & F(E2 & F E3))"
    assert to_spot(coverage(e)) == "F E1 & F E2 & F E3"
    assert to_spot(recurrence(e)) == "G(F E1 & F E2 & F E3)"


@pytest.mark.parametrize("build", [sequence, coverage, recurrence])
def test_constructors_reject_no_events_and_bare_strings(build) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(LtlkitError, match="at least one event"):
        build([])
    with pytest.raises(LtlkitError, match="not one string"):
        build("abc")
    with pytest.raises(LtlkitError, match="non-empty string"):
        build(["a", ""])


# The paper's four: semantics on event words ------------------------------------------


@settings(max_examples=150)
@given(distinct_events, lassos)
def test_sequence_holds_iff_the_events_occur_in_order(events: list[str], word: Lasso) -> None:
    letters = iter(unrolled(word, len(events) + 1))
    in_order = all(any(x == e for x in letters) for e in events)  # subsequence test
    assert holds(sequence(events), word) == in_order


@given(distinct_events, lassos)
def test_coverage_holds_iff_every_event_occurs(events: list[str], word: Lasso) -> None:
    assert holds(coverage(events), word) == (set(events) <= set(unrolled(word, 1)))


@given(distinct_events, lassos)
def test_recurrence_holds_iff_every_event_is_on_the_cycle(events: list[str], word: Lasso) -> None:
    on_cycle = {EVENTS[x] for x in word.cycle}
    assert holds(recurrence(events), word) == (set(events) <= on_cycle)


@given(distinct_events, lassos)
def test_reach_avoid_holds_iff_the_target_comes_first(events: list[str], word: Lasso) -> None:
    *avoid, target = events
    first = next((x for x in unrolled(word, 1) if x in events), None)
    assert holds(reach_avoid(avoid, target), word) == (first == target)


# Library patterns: semantics on event words ------------------------------------------


def _visits(word: Lasso, event: str) -> float:
    if event in {EVENTS[x] for x in word.cycle}:
        return float("inf")
    return Counter(EVENTS[x] for x in word.prefix)[event]


@settings(max_examples=150)
@given(st.sampled_from(EVENTS), st.integers(1, 3), lassos)
def test_restricted_avoidance_counts_visits(event: str, n: int, word: Lasso) -> None:
    count = _visits(word, event)
    assert holds(instantiate("lower_restricted_avoidance", event, n), word) == (count >= n)
    assert holds(instantiate("upper_restricted_avoidance", event, n), word) == (count <= n)
    assert holds(instantiate("exact_restricted_avoidance", event, n), word) == (count == n)


def _first(letters: list[str], event: str) -> int | None:
    return letters.index(event) if event in letters else None


@settings(max_examples=150)
@given(distinct_events, lassos)
def test_ordered_visit_holds_iff_first_visits_are_in_order(events: list[str], word: Lasso) -> None:
    letters = unrolled(word, 1)
    firsts = [_first(letters, e) for e in events]
    ordered = None not in firsts and firsts == sorted(firsts)  # type: ignore[type-var]
    assert holds(instantiate("ordered_visit", events), word) == ordered


@settings(max_examples=150)
@given(distinct_events, lassos)
def test_strict_ordered_visit_forbids_revisits_before_the_successor(
    events: list[str], word: Lasso
) -> None:
    letters = unrolled(word, 2)
    firsts = [_first(letters, e) for e in events]
    strict = None not in firsts and firsts == sorted(firsts)  # type: ignore[type-var]
    for i in range(len(events) - 1):
        if not strict:
            break
        start = firsts[i]
        assert start is not None
        after = [x for x in letters[start + 1 :] if x in (events[i], events[i + 1])]
        strict = bool(after) and after[0] == events[i + 1]
    assert holds(instantiate("strict_ordered_visit", events), word) == strict


@given(distinct_events, lassos)
def test_visit_and_patrolling_are_coverage_and_recurrence(events: list[str], word: Lasso) -> None:
    assert holds(instantiate("visit", events), word) == holds(coverage(events), word)
    assert holds(instantiate("patrolling", events), word) == holds(recurrence(events), word)


@given(lassos)
def test_global_avoidance_and_wait(word: Lasso) -> None:
    letters = unrolled(word, 1)
    assert holds(instantiate("global_avoidance", "a"), word) == ("a" not in letters)
    stays = next((x for x in letters if x != "a"), None) == "b"
    assert holds(instantiate("wait", l1="a", p="b"), word) == stays


# The library -------------------------------------------------------------------------


def test_library_holds_the_22_mission_patterns_and_the_papers_four() -> None:
    library = load_library()
    by_family: dict[str, set[str]] = {}
    for p in library.values():
        by_family.setdefault(p.family, set()).add(p.name)
    assert by_family == {"paper": PAPER, **MENGHI}
    assert sum(len(v) for v in MENGHI.values()) == 22
    assert list(by_family) == list(FAMILIES)  # families listed in order


@pytest.mark.parametrize("name", sorted(load_library()))
def test_every_pattern_instantiates_to_a_formula_over_its_arguments(name: str) -> None:
    pattern = load_library()[name]
    for size in range(1, 6):
        f = pattern.example(size)
        assert parse(to_spot(f)) is f
        expected = set()
        for p in pattern.params:
            if p.kind == "atom":
                expected.add(p.name)
            elif p.kind == "atoms":
                expected |= {f"{p.name}{i}" for i in range(1, size + 1)}
        assert set(f.atoms()) == expected


def test_instantiate_quotes_atoms_that_need_it() -> None:
    f = instantiate("sequenced_visit", l1="R1 to D1", l2="G")
    assert f is F(And(ap("R1 to D1"), F(ap("G"))))
    assert to_spot(f) == 'F("R1 to D1" & F"G")'


def test_a_list_can_be_given_whole_numbered_or_positionally() -> None:
    whole = instantiate("ordered_visit", l=["x", "y", "z"])
    assert instantiate("ordered_visit", l1="x", l2="y", l3="z") is whole
    assert instantiate("ordered_visit", "x", "y", "z") is whole
    assert instantiate("ordered_visit", ["x", "y", "z"]) is whole


def test_counts_may_be_decimal_strings() -> None:
    f = instantiate("lower_restricted_avoidance", l1="door", n="2")
    assert f is parse("F(door & X F door)")


def test_upper_restricted_avoidance_is_not_lower_with_one_more() -> None:
    for n in (1, 2, 5):
        upper = instantiate("upper_restricted_avoidance", "q", n)
        assert upper is Not(instantiate("lower_restricted_avoidance", "q", n + 1))


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: instantiate("visits", "a"), r"no pattern named 'visits'; did you mean 'visit'"),
        (lambda: instantiate("nothing_like_it"), r"no pattern named 'nothing_like_it'$"),
        (lambda: instantiate("wait", l1="a"), r"needs parameter p"),
        (lambda: instantiate("wait", l1="a", p="b", q="c"), r"no parameter 'q'"),
        (lambda: instantiate("wait", "a", "b", "c"), r"takes 2 value\(s\)"),
        (lambda: instantiate("wait", "a", l1="b", p="c"), r"'l1' is given twice"),
        (lambda: instantiate("visit"), r"at least 1 atom\(s\) l1..ln, got 0"),
        (lambda: instantiate("visit", l1="a", l3="c"), r"l3 is given but l2 not"),
        (lambda: instantiate("visit", l=["a"], l2="b"), r"'l' is given twice"),
        (lambda: instantiate("visit", l0="a"), r"numbered from 1"),
        (lambda: instantiate("visit", l="ab"), r"takes a list"),
        (lambda: instantiate("visit", l1=""), r"non-empty atom name"),
        (lambda: instantiate("exact_restricted_avoidance", "a", 0), r"integer >= 1, got 0"),
        (lambda: instantiate("exact_restricted_avoidance", "a", "two"), r"integer >= 1"),
        (lambda: instantiate("exact_restricted_avoidance", "a", True), r"integer >= 1"),
    ],
)
def test_bad_parameters_are_one_clear_error(call, message: str) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(LtlkitError, match=message):
        call()


# Loading a library file ----------------------------------------------------------------

_ENTRY = """
[[pattern]]
name = "{name}"
family = "{family}"
description = "d"
params = [{params}]
template = "{template}"
source = "s"
"""


def _write(tmp_path, **fields: str):  # type: ignore[no-untyped-def]
    values = {"name": "p", "family": "avoidance", "params": '{ name = "x" }', "template": "G {x}"}
    values.update(fields)
    path = tmp_path / "lib.toml"
    path.write_text(_ENTRY.format(**values), encoding="utf-8")
    return path


def test_a_library_file_loads(tmp_path) -> None:  # type: ignore[no-untyped-def]
    library = load_library(_write(tmp_path))
    assert library["p"].instantiate(x="a") is G(ap("a"))


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        ({"family": "nope"}, "family 'nope'"),
        ({"name": "two words"}, "not an identifier"),
        ({"template": "G {y}"}, r"\{y\} names no atom parameter"),
        ({"template": "G a"}, r"never uses parameter\(s\) \['x'\]"),
        ({"params": '{ name = "x", kind = "many" }'}, "kind 'many'"),
        ({"params": '{ name = "l", kind = "atoms" }, { name = "x" }'}, "must come last"),
        ({"params": '{ name = "l1" }, { name = "l", kind = "atoms" }',
          "template": "{l1} U {l[1]}"}, "clashes"),
    ],
)
def test_malformed_library_entries_are_spec_errors(tmp_path, fields, message) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(SpecError, match=message) as info:
        load_library(_write(tmp_path, **fields))
    assert info.value.file is not None


def test_a_file_that_is_not_toml_is_a_spec_error(tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "bad.toml"
    path.write_text("[[pattern]\n", encoding="utf-8")
    with pytest.raises(SpecError, match="not valid TOML"):
        load_library(path)


# The template language ------------------------------------------------------------------


def _expand(text: str, **lists: list[str]) -> str:
    t = compile_template(text, atoms=set(), lists=set(lists), ints={"n"})
    return t.expand({}, lists, {"n": len(next(iter(lists.values())))})


def test_empty_and_is_true_and_empty_or_is_false() -> None:
    assert _expand("AND[i=1..n-1]({l[i]}) & {l[n]}", l=["a"]) == "true & a"
    assert _expand("OR[i=2..n]({l[i]}) | {l[1]}", l=["a"]) == "false | a"


def test_nest_is_a_right_fold() -> None:
    text = _expand("NEST[i=1..n-1]({l[i]} U @; {l[n]})", l=["a", "b", "c"])
    assert parse(text) is U(ap("a"), U(ap("b"), ap("c")))


def test_wrap_around_index_is_the_cyclic_successor() -> None:
    text = _expand("AND[i=1..n]({l[i]} -> {l[(i+1)%n]})", l=["a", "b", "c"])
    assert parse(text) is parse("(a -> b) & (b -> c) & (c -> a)")


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("F @", "outside the step of a NEST"),
        ("AND[i=1..n]({l[i]}", "unbalanced"),
        ("NEST[i=1..n]({l[i]})", "step; base"),
        ("AND[i=1..m]({l[i]})", r"unknown name\(s\) \['m'\]"),
        ("{l[i]}", r"unknown name\(s\) \['i'\]"),
        ("{l[1 +]}", "ends too early"),
        ("G {l}]", "unexpected"),
    ],
)
def test_malformed_templates_are_template_errors(text: str, message: str) -> None:
    with pytest.raises(TemplateError, match=message):
        compile_template(text, atoms=set(), lists={"l"}, ints={"n"})


def test_an_index_outside_the_list_is_an_error() -> None:
    with pytest.raises(TemplateError, match=r"index 3 of l is outside 1..2"):
        _expand("{l[n+1]}", l=["a", "b"])
