"""HOA v1: writer, reader, round trips, Spot-shaped files, malformed input, fuzzing."""

from __future__ import annotations

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.errors import FormatError
from ltlkit.formats.hoa import from_hoa, from_hoa_many, to_hoa
from tests.automaton_strategies import TRICKY_NAMES, automata


def same_automaton(a: Automaton, b: Automaton) -> bool:
    """Equal up to the order of edges."""
    return (
        a.alphabet == b.alphabet
        and a.num_states == b.num_states
        and a.initial == b.initial
        and sorted(a.edges) == sorted(b.edges)
        and a.num_sets == b.num_sets
        and a.state_marks == b.state_marks
        and a.semantics == b.semantics
        and a.state_names == b.state_names
        and a.name == b.name
    )


def round_trip(aut: Automaton) -> Automaton:
    return from_hoa(to_hoa(aut))


# Round trips --------------------------------------------------------------------

ROUND_TRIP = settings(max_examples=60)


@ROUND_TRIP
@given(automata("propositional", num_sets=1, state_based=True, named=None))
def test_write_then_read_is_identity_for_state_based_buchi(aut: Automaton) -> None:
    assert same_automaton(round_trip(aut), aut)


@ROUND_TRIP
@given(automata("propositional", num_sets=None, state_based=False, max_initial=2))
def test_write_then_read_is_identity_for_transition_based_generalized_buchi(aut) -> None:
    assert same_automaton(round_trip(aut), aut)


@ROUND_TRIP
@given(automata(None, num_sets=None, state_based=None, max_initial=2, named=None))
def test_write_then_read_is_identity_for_mixed_marks(aut: Automaton) -> None:
    assert same_automaton(round_trip(aut), aut)


@ROUND_TRIP
@given(automata("events", num_sets=None, state_based=None, max_names=4, named=None))
def test_write_then_read_is_identity_for_events(aut: Automaton) -> None:
    text = to_hoa(aut)
    assert "ltlkit-semantics: events" in text
    assert same_automaton(from_hoa(text), aut)


@ROUND_TRIP
@given(automata(None, semantics="finite", max_initial=2, named=None))
def test_write_then_read_is_identity_for_finite_words(aut: Automaton) -> None:
    text = to_hoa(aut)
    assert "finite" in text.split("--BODY--")[0]
    assert same_automaton(from_hoa(text), aut)


@ROUND_TRIP
@given(automata(None, num_sets=None, state_based=None, names=st.sampled_from(TRICKY_NAMES),
                named=True))
def test_write_then_read_keeps_names_that_need_escaping(aut: Automaton) -> None:
    assert same_automaton(round_trip(aut), aut)


@settings(max_examples=30)
@given(automata("events", num_sets=1, max_names=3))
def test_event_minterms_read_propositionally_are_the_singleton_letters(aut: Automaton) -> None:
    """A propositional reader sees exactly the event automaton on singleton letters."""
    prop = from_hoa(to_hoa(aut), semantics="propositional")
    ev = aut.alphabet
    assert isinstance(prop.alphabet, Propositional)
    for e_ev, e_prop in zip(sorted(aut.edges), sorted(prop.edges), strict=True):
        for letter in prop.alphabet.letters():
            singleton = letter != 0 and letter & (letter - 1) == 0
            allowed = bool(e_prop.label >> letter & 1)
            if not singleton:
                assert not allowed
            else:
                assert allowed == bool(e_ev.label >> (letter.bit_length() - 1) & 1)
    assert ev.names == prop.alphabet.names


def test_writer_output_for_a_small_buchi_automaton() -> None:
    ab = Propositional(("a", "b"))
    a, b = ab.atom("a"), ab.atom("b")
    aut = Automaton(alphabet=ab, num_states=2, initial=(0,), num_sets=1, name="F(a & b)",
                    edges=(Edge(0, ab.negate(a & b), 0), Edge(0, a & b, 1), Edge(1, ab.full, 1)),
                    state_marks=(0, 1))
    assert to_hoa(aut) == "\n".join([
        "HOA: v1",
        'name: "F(a & b)"',
        "States: 2",
        "Start: 0",
        'AP: 2 "a" "b"',
        "acc-name: Buchi",
        "Acceptance: 1 Inf(0)",
        "properties: trans-labels explicit-labels state-acc deterministic complete",
        "--BODY--",
        "State: 0",
        "[!0 | !1] 0",
        "[0&1] 1",
        "State: 1 {0}",
        "[t] 1",
        "--END--",
        "",
    ])


def test_writer_headers_for_zero_and_many_sets_and_quoting() -> None:
    ab = Propositional(('a"b', "c\\d"))
    aut = Automaton(alphabet=ab, num_states=1, initial=(0, ), edges=(Edge(0, ab.full, 0),))
    text = to_hoa(aut)
    assert 'AP: 2 "a\\"b" "c\\\\d"' in text
    assert "acc-name: all\nAcceptance: 0 t\n" in text
    tgba = aut.replace(num_sets=3, edges=(Edge(0, ab.full, 0, 0b101),))
    text = to_hoa(tgba)
    assert "acc-name: generalized-Buchi 3\nAcceptance: 3 Inf(0)&Inf(1)&Inf(2)\n" in text
    assert "trans-acc" in text and "[t] 0 {0 2}" in text
    nondet = aut.replace(initial=(0,), edges=(Edge(0, ab.full, 0), Edge(0, ab.atom('a"b'), 0)))
    assert "deterministic" not in to_hoa(nondet)


def test_own_properties_are_written_and_read_back_but_not_structural_ones() -> None:
    ab = Propositional(("a",))
    aut = Automaton(alphabet=ab, num_states=1, initial=(0,), edges=(Edge(0, ab.atom("a"), 0),),
                    properties=frozenset({"stutter-invariant", "deterministic", "not valid!"}))
    text = to_hoa(aut)
    props = "trans-labels explicit-labels state-acc deterministic stutter-invariant"
    assert f"properties: {props}\n" in text
    assert from_hoa(text).properties == frozenset({"stutter-invariant"})


def test_writer_writes_an_event_as_its_full_minterm() -> None:
    ev = Events(("x", "y", "z"))
    aut = Automaton(alphabet=ev, num_states=1, initial=(0,), edges=(Edge(0, 0b010, 0),))
    assert "[!0&1&!2] 0" in to_hoa(aut)
    full = aut.replace(edges=(Edge(0, ev.full, 0),))
    assert "[0&!1&!2 | !0&1&!2 | !0&!1&2] 0" in to_hoa(full)
    assert "complete" not in to_hoa(full)  # multi-event valuations have no successor


def test_finite_encoding_adds_alive_and_an_accepting_sink() -> None:
    ab = Propositional(("alive",))
    aut = Automaton(alphabet=ab, num_states=1, initial=(0,), semantics="finite",
                    edges=(Edge(0, ab.atom("alive"), 0),), state_marks=(1,))
    text = to_hoa(aut)
    assert 'AP: 2 "alive" "alive_2"' in text
    assert "[0&1] 0\n[!1] 1\nState: 1 {0}\n[!1] 1\n" in text
    assert same_automaton(from_hoa(text), aut)


# Spot-shaped files --------------------------------------------------------------

SPOT_GFA_GFB = """HOA: v1
name: "G(Fa & Fb)"
States: 1
Start: 0
AP: 2 "a" "b"
acc-name: generalized-Buchi 2
Acceptance: 2 Inf(0)&Inf(1)
properties: trans-labels explicit-labels trans-acc complete
properties: deterministic stutter-invariant
--BODY--
State: 0
[!0&!1] 0
[0&!1] 0 {0}
[!0&1] 0 {1}
[0&1] 0 {0 1}
--END--
"""

SPOT_F_A_FB = """HOA: v1
name: "F(a & Fb)"
States: 3
Start: 1
AP: 2 "a" "b"
acc-name: Buchi
Acceptance: 1 Inf(0)
properties: trans-labels explicit-labels state-acc complete
properties: deterministic stutter-invariant terminal
--BODY--
State: 0 {0}
[t] 0
State: 1
[!0] 1
[0&!1] 2
[0&1] 0
State: 2
[!1] 2
[1] 0
--END--
"""


def test_reads_spot_tgba_for_gfa_and_gfb() -> None:
    aut = from_hoa(SPOT_GFA_GFB)
    ab = aut.alphabet
    assert ab.names == ("a", "b") and ab.kind == "propositional"
    assert aut.name == "G(Fa & Fb)" and aut.num_states == 1 and aut.num_sets == 2
    assert aut.is_deterministic and aut.is_complete and aut.is_state_based is False
    marks = {ab.letter_text(e.label.bit_length() - 1): e.marks for e in aut.edges}
    assert marks == {"{}": 0, "{a}": 1, "{b}": 2, "{a, b}": 3}
    assert aut.properties == frozenset({"stutter-invariant"})


def test_reads_spot_buchi_for_f_a_and_f_b() -> None:
    aut = from_hoa(SPOT_F_A_FB)
    ab = aut.alphabet
    a, b = ab.atom("a"), ab.atom("b")
    assert aut.initial == (1,) and aut.accepting_states == frozenset({0})
    assert set(aut.edges) == {Edge(0, ab.full, 0), Edge(1, ab.negate(a), 1),
                              Edge(1, a & ab.negate(b), 2), Edge(1, a & b, 0),
                              Edge(2, ab.negate(b), 2), Edge(2, b, 0)}
    assert aut.properties == frozenset({"stutter-invariant", "terminal"})


def test_reads_comments_aliases_tool_and_unknown_headers() -> None:
    text = """/* a leading /* nested */ comment */ HOA: v1
tool: "ltl2tgba" "2.11.6"
States: 2  /* two */
Start: 0
AP: 3 "a" "b" "c"
Alias: @ab 0 & 1
Alias: @x @ab | !(2)
acc-name: Buchi
Acceptance: 1 Inf(0)
spot-extra: 1 t "x" ident
spot.highlight.edges: 1 2
properties: trans-labels
--BODY--
State: 0 "start"
[@x] 1
[f] 0
[(t)] 0 /* self */
State: 1 "goal" {0}
[!@ab & 2] 1
--END--"""
    aut = from_hoa(text)
    ab = aut.alphabet
    a, b, c = ab.atom("a"), ab.atom("b"), ab.atom("c")
    assert aut.state_names == ("start", "goal")
    assert set(aut.edges) == {Edge(0, (a & b) | ab.negate(c), 1), Edge(0, ab.full, 0),
                              Edge(1, ab.negate(a & b) & c, 1)}  # [f] dropped


def test_reads_mixed_state_and_edge_marks() -> None:
    text = """HOA: v1
States: 2
Start: 0
AP: 1 "p"
Acceptance: 2 Inf(0) & Inf(1)
--BODY--
State: 0 {0}
[0] 1 {1}
State: 1
[t] 0 {0 1}
[!0] 1
--END--"""
    aut = from_hoa(text)
    assert aut.state_marks == (1, 0)
    assert sorted(e.marks for e in aut.edges) == [0, 2, 3]
    again = round_trip(aut)
    assert same_automaton(again, aut)
    header = to_hoa(aut).split("--BODY--")[0]
    assert "state-acc" not in header and "trans-acc" not in header


def test_acceptance_sets_are_renumbered_and_unused_marks_dropped() -> None:
    text = """HOA: v1
States: 1
Start: 0
AP: 1 "p"
Acceptance: 4 Inf(3) & t & Inf(1) & Inf(3)
--BODY--
State: 0 {0 2}
[0] 0 {3}
[!0] 0 {1 3}
--END--"""
    aut = from_hoa(text)
    assert aut.num_sets == 2
    assert aut.state_marks == (0,)
    assert sorted(e.marks for e in aut.edges) == [0b10, 0b11]


def test_acceptance_t_and_f() -> None:
    base = 'HOA: v1\nStart: 0\nAP: 0\nAcceptance: {}\n--BODY--\nState: 0 {{0}}\n[t] 0\n--END--'
    everything = from_hoa(base.format("1 t"))
    assert everything.num_sets == 0 and everything.state_marks == (0,)
    nothing = from_hoa(base.format("1 f"))
    assert nothing.num_sets == 1 and nothing.state_marks == (0,)
    assert all(e.marks == 0 for e in nothing.edges)


def test_events_semantics_from_the_argument_and_from_the_header() -> None:
    text = SPOT_F_A_FB
    ev = from_hoa(text, semantics="events")
    assert isinstance(ev.alphabet, Events)
    # singleton {a}: !0 false, 0&!1 true, 0&1 false; singleton {b}: !0 true, !1 false, 1 true
    assert set(ev.edges) == {Edge(0, 0b11, 0), Edge(1, 0b10, 1), Edge(1, 0b01, 2),
                             Edge(2, 0b01, 2), Edge(2, 0b10, 0)}
    with_header = text.replace("--BODY--", "ltlkit-semantics: events\n--BODY--")
    assert same_automaton(from_hoa(with_header), ev)
    assert isinstance(from_hoa(with_header, semantics="propositional").alphabet, Propositional)


def test_start_lines_and_states_without_states_header() -> None:
    text = "HOA: v1\nStart: 2\nStart: 0\nAP: 0\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 3\n--END--"
    aut = from_hoa(text)
    assert aut.num_states == 4 and aut.initial == (2, 0)
    assert aut.out[1] == () and aut.out[3] == ()


def test_finite_decoding_of_a_general_alive_automaton() -> None:
    """The states with an accepting !alive continuation become the marked ones."""
    text = """HOA: v1
States: 4
Start: 0
AP: 2 "a" "alive"
Acceptance: 1 Inf(0)
ltlkit-semantics: finite
--BODY--
State: 0
[0 & 1] 1
[!1] 2
State: 1
[1] 1
[!0 & !1] 3
State: 2
[!1] 2
State: 3 {0}
[!1] 3
--END--"""
    aut = from_hoa(text)
    ab = aut.alphabet
    assert ab.names == ("a",) and aut.semantics == "finite"
    assert aut.num_states == 2  # 2 and 3 are entered only on !alive
    assert aut.state_marks == (0, 1)  # 0 only reaches the non-accepting 2
    assert set(aut.edges) == {Edge(0, ab.atom("a"), 1), Edge(1, ab.full, 1)}


def test_many_automata_and_abort() -> None:
    one = to_hoa(from_hoa(SPOT_F_A_FB))
    aborted = "HOA: v1\nStates: 3\nStart: 0\n--ABORT--\n"
    automata = from_hoa_many(SPOT_GFA_GFB + aborted + one)
    assert [a.name for a in automata] == ["G(Fa & Fb)", "F(a & Fb)"]
    assert from_hoa_many("") == [] and from_hoa_many("/* nothing */\n") == []
    with pytest.raises(FormatError, match="holds 2; the second starts here") as info:
        from_hoa(SPOT_GFA_GFB + one, source="two.hoa")
    assert (info.value.line, info.value.column) == (SPOT_GFA_GFB.count("\n") + 1, 1)
    with pytest.raises(FormatError, match="holds none"):
        from_hoa("  ")


# Malformed and unsupported input ------------------------------------------------

GOOD = SPOT_F_A_FB.splitlines()


def _edit(line: int, new: str) -> str:
    lines = list(GOOD)
    lines[line - 1] = new
    return "\n".join(lines) + "\n"


BAD = [
    # (text, part of the message, line, column)
    (_edit(1, "HOA: v2"), "unsupported HOA version 'v2'", 1, 6),
    (_edit(3, "States: 2"), "state 2 is out of range", 15, 8),
    (_edit(4, "Start: 7"), "state 7 is out of range", 4, 8),
    (_edit(4, "Start: 0&1"), "universal branching", 4, 8),
    (_edit(5, 'AP: 3 "a" "b"'), "announces 3 propositions but names 2", 5, 5),
    (_edit(5, 'AP: 2 "a" "a"'), "listed twice", 5, 11),
    (_edit(7, "Acceptance: 1 Fin(0)"), "unsupported acceptance Fin(0)", 7, 15),
    (_edit(7, "Acceptance: 1 Inf(!0)"), "unsupported acceptance Inf(!0)", 7, 15),
    (_edit(7, "Acceptance: 4 (Fin(0)&Inf(1)) | (Fin(2)&Inf(3))"), "disjunction", 7, 15),
    (_edit(7, "Acceptance: 1 Foo(0)"), "unknown acceptance primitive 'Foo'", 7, 15),
    (_edit(7, "Acceptance: 1 Inf(1)"), "acceptance set 1 is out of range", 7, 19),
    (_edit(7, ""), "no 'Acceptance:' line", 1, 1),
    (_edit(2, "States: 3"), "second 'States:' line (the first is on line 2)", 3, 1),
    (_edit(8, "Frobnicate: 1"), "unknown header 'Frobnicate:'", 8, 1),
    (_edit(8, "Spot.highlight.edges: 1 2"), "unknown header 'Spot.highlight.edges:'", 8, 1),
    (_edit(8, "ltlkit-semantics: quantum"), "unknown ltlkit-semantics value 'quantum'", 8, 19),
    (_edit(14, "[!2] 1"), "atomic proposition 2 is out of range", 14, 3),
    (_edit(14, "[@nope] 1"), "alias @nope is not defined", 14, 2),
    (_edit(14, "1"), "implicit labels", 14, 1),
    (_edit(14, "[!0] 1&2"), "universal branching", 14, 6),
    (_edit(13, "State: [t] 1"), "state labels", 13, 8),
    (_edit(15, "[0&!1] 2 {1}"), "acceptance set 1 is out of range", 15, 11),
    (_edit(18, "State: 1"), "state 1 is declared twice", 18, 8),
    (_edit(16, "[0&1]] 0"), "HOA syntax error: unexpected ']'", 16, 6),
    (_edit(16, "[0&1 0"), "HOA syntax error: unexpected '0'; expected", 16, 6),
    (_edit(16, "[0&1] 0 ?"), "unexpected character '?'", 16, 9),
    (_edit(5, 'AP: 2 "a" "b'), "string opened here is never closed", 5, 11),
    (_edit(5, 'AP: 2 "a" "b" /* x'), "comment opened here is never closed", 5, 15),
    (_edit(16, "[t] 0"), "claims the automaton is deterministic", 9, 13),
    (_edit(19, "[0&1] 0"), "claims the automaton is complete", 8, 52),
    (_edit(12, "[t] 0 {0}"), "claims state-based acceptance", 8, 42),
    ("\n".join(GOOD[:-2]), "ends before the automaton is complete", 18, 7),
    ("HOA: v1\nStates: 99999999\nAcceptance: 0 t\n--BODY--\n--END--", "more than the", 2, 9),
    ("HOA: v1\nAcceptance: 0 t\nAP: 0\n--BODY--\n--END--",
     "event automaton needs at least one", 3, 1),
    ("HOA: v1\nAcceptance: 0 t\n--BODY--\n--END--", "event automaton needs at least one", 1, 1),
]


@pytest.mark.parametrize(("text", "message", "line", "column"), BAD)
def test_malformed_input_is_one_format_error_pointing_at_it(text, message, line, column):
    events = "event automaton" in message
    with pytest.raises(FormatError) as info:
        from_hoa(text, source="in.hoa", semantics="events" if events else None)
    err = info.value
    assert message in err.message
    assert (err.file, err.line, err.column) == ("in.hoa", line, column)
    assert "\n" not in err.message
    assert str(err).startswith(f"in.hoa:{line}:{column}: ")


def test_non_text_input_is_a_format_error() -> None:
    with pytest.raises(FormatError):
        from_hoa(b"HOA: v1")  # type: ignore[arg-type]


def test_deep_labels_parse_or_are_a_format_error() -> None:
    """Each label below means !a, as the label it replaces in state 1."""
    nested = "!0" + "".join(" | (!0" for _ in range(3000)) + ")" * 3000
    for deep in ("(" * 3000 + "!0" + ")" * 3000, "!" * 3001 + "0", nested):
        try:
            aut = from_hoa(_edit(14, f"[{deep}] 1"))
        except FormatError as err:
            assert deep is nested and "nested too deeply" in err.message and err.line == 1
        else:
            assert Edge(1, aut.alphabet.negate(aut.alphabet.atom("a")), 1) in aut.edges


# Fuzzing -----------------------------------------------------------------------

_PIECES = st.sampled_from(list("[]{}()!&|@\"/*:-\n 0123tf") + ["--END--", "--BODY--", "State:",
                                                                 "Inf(", "HOA: v1", "/*", "*/"])


@st.composite
def mutated_hoa(draw: st.DrawFn) -> str:
    aut = draw(automata(None, num_sets=None, state_based=None, max_initial=2, named=None))
    text = to_hoa(aut) if draw(st.booleans()) else draw(st.sampled_from([SPOT_GFA_GFB,
                                                                         SPOT_F_A_FB]))
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(text)))
        j = draw(st.integers(i, min(len(text), i + 8)))
        action = draw(st.sampled_from(["delete", "insert", "replace", "duplicate"]))
        if action == "delete":
            text = text[:i] + text[j:]
        elif action == "insert":
            text = text[:i] + draw(_PIECES) + text[i:]
        elif action == "replace":
            text = text[:i] + draw(_PIECES) + text[j:]
        else:
            text = text[:i] + text[i:j] + text[i:]
    return text


@settings(max_examples=250)
@given(mutated_hoa(), st.sampled_from([None, "events", "propositional"]))
@example("HOA: v1\nStates: 1\nAcceptance: 99999999999 Inf(99999999998)\n--BODY--\n"
         "State: 0 {99999999998}\n--END--", None)
@example("HOA: v1\nAP: 17" + ' "a"' * 17 + "\nAcceptance: 0 t\n--BODY--\n--END--", None)
@example("HOA: v1\nAcceptance: 0 t\nAlias: @a @a\n--BODY--\nState: 0\n[@a] 0\n--END--", None)
def test_mutated_hoa_parses_or_raises_format_error(text: str, semantics) -> None:
    try:
        many = from_hoa_many(text, semantics=semantics)
    except FormatError as err:
        assert err.message and "\n" not in err.message
    else:
        assert all(isinstance(a, Automaton) for a in many)


@pytest.mark.parametrize("formula", ["GFa & GFb", "F(a & Fb)", "G(a -> F b)", '!"R1 to D1" U b'])
@pytest.mark.parametrize("alphabet", ["propositional", "events"])
@pytest.mark.parametrize("kind", ["tgba", "ba"])
def test_translated_automata_round_trip(formula: str, alphabet: str, kind: str) -> None:
    from ltlkit.translation.translator import translate

    aut = translate(formula, alphabet=alphabet, kind=kind)
    assert same_automaton(round_trip(aut), aut)
