"""The task automaton A_S against LTL semantics on lasso words (the oracle)."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts, accepts_finite
from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.minimize import minimize
from ltlkit.automata.trim import trim
from ltlkit.errors import AutomatonError, LtlkitError
from ltlkit.ltl.formula import F, Formula, G, Not, Or
from ltlkit.ltl.parser import parse
from ltlkit.ltl.semantics import Lasso, satisfies
from ltlkit.patterns.paper import coverage, reach_avoid, recurrence, sequence
from ltlkit.translation.candidates import candidates as _candidates
from ltlkit.translation.cosafe import translated as _translate
from ltlkit.translation.task import (
    NoDeterministicAutomatonError,
    TaskAutomaton,
    co_safety_counterexample,
    good_prefixes,
    task_automaton,
)
from ltlkit.translation.task_build import _refute
from tests.formula_strategies import formulas, lassos

SETTINGS = settings()

EVENTS = st.sampled_from([("a", "b"), ("a", "b", "c")])

#: Random formulas, some under G or G F, where deterministic Büchi tasks are common.
OMEGA_FORMULAS = st.one_of(
    formulas(("a", "b"), max_leaves=7),
    formulas(("a", "b"), max_leaves=5).map(G),
    formulas(("a", "b"), max_leaves=5).map(lambda f: G(F(f))),
    st.tuples(formulas(("a", "b"), max_leaves=4), formulas(("a", "b"), max_leaves=4)).map(
        lambda fs: Or(G(F(fs[0])), fs[1])
    ),
)


def _result(f: Formula, events: tuple[str, ...]) -> TaskAutomaton | None:
    try:
        return task_automaton(f, events)
    except NoDeterministicAutomatonError:
        return None


def _unrolled(word: Lasso, length: int) -> list[int]:
    """The first ``length`` letters of ``word``."""
    out = list(word.prefix)
    while len(out) < length:
        out += word.cycle
    return out[:length]


def _marked_prefix(dfa: Automaton, word: Lasso) -> int | None:
    """The length of the shortest prefix of ``word`` that ``dfa`` marks, if any.

    The run of the DFA on ``u·v^ω`` is ultimately periodic: after ``|u|`` letters,
    (state, position in ``v``) repeats within ``n·|v|`` more, so this bound is exact.
    """
    bound = len(word.prefix) + dfa.num_states * len(word.cycle)
    letters = _unrolled(word, bound)
    for k in range(bound + 1):
        if accepts_finite(dfa, letters[:k]):
            return k
    return None


# The paper's four patterns --------------------------------------------------------


@pytest.mark.parametrize("extra", [(), ("idle",)])
@pytest.mark.parametrize("n", [1, 2, 3, 4, 5])
def test_paper_patterns_give_expected_kinds_and_sizes(n: int, extra: tuple[str, ...]) -> None:
    ev = [f"e{i}" for i in range(1, n + 1)]
    events = ev + list(extra)
    seq = task_automaton(sequence(ev), events)
    cov = task_automaton(coverage(ev), events)
    ra = task_automaton(reach_avoid(ev[:-1], ev[-1]), events)
    rec = task_automaton(recurrence(ev), events)
    if n == 1 and not extra:
        # e1 is the only event, so it happens at every step: F e1 and G F e1 hold on
        # the only word there is, and the task is done from the start.
        for t in (seq, cov, ra, rec):
            assert (t.kind, t.automaton.num_states) == ("co-safe", 1)
            assert "every word satisfies it" in t.explanation
        return
    assert (seq.kind, seq.automaton.num_states) == ("co-safe", n + 1)
    assert (cov.kind, cov.automaton.num_states) == ("co-safe", 2**n)
    assert (ra.kind, ra.automaton.num_states) == ("co-safe", 2)
    # Trimmed: the avoided events lead nowhere, the target (or idling) elsewhere.
    assert len(ra.automaton.out[ra.automaton.initial[0]]) == 1 + len(extra)
    for t in (seq, cov, ra):
        assert len(t.automaton.accepting_states) == 1
        assert t.automaton.is_deterministic and t.construction == "good prefixes"
    assert rec.kind == "deterministic-büchi" and rec.construction == "translation"
    assert rec.automaton.num_states == n + 1
    assert rec.automaton.is_deterministic and rec.automaton.is_complete


def test_sequence_dfa_reads_the_events_in_order() -> None:
    ev = ["a", "b", "c"]
    dfa = task_automaton(sequence(ev), ev).automaton
    x = Events(tuple(ev)).event
    assert accepts_finite(dfa, [x("b"), x("a"), x("c"), x("b"), x("c")])
    assert not accepts_finite(dfa, [x("b"), x("c"), x("a")])
    assert dfa.state_names == ("q0", "q1", "q2", "done")


# Co-safety ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "events", "co_safe"),
    [
        ("F(a & Fb)", ("a", "b"), True),
        ("!(a | b) U c", ("a", "b", "c"), True),
        ("a U b", ("a", "b"), True),
        ("G!a", ("a", "b"), False),
        ("GFa", ("a", "b"), False),
        ("GFa", ("a",), True),  # true: a happens at every step
        ("FGa | Fb", ("a", "b"), True),  # valid over {a, b}, not syntactically co-safe
        ("FGa | Fb", ("a", "b", "c"), False),  # c forever violates it
        ("a W b", ("a", "b", "c"), False),
        ("a W b", ("a", "b"), True),  # each step is a or b: valid
        ("false", ("a",), True),
    ],
)
def test_co_safety_is_decided_semantically(
    text: str, events: tuple[str, ...], co_safe: bool
) -> None:
    f = parse(text)
    sigma = Events(events)
    witness = co_safety_counterexample(f, events)
    assert (witness is None) == co_safe
    if witness is not None:
        # A model of φ none of whose prefixes is good.
        assert satisfies(f, witness, sigma)
        assert _marked_prefix(good_prefixes(f, events), witness) is None


def test_valid_and_unsatisfiable_formulas() -> None:
    done = task_automaton("FGa | Fb", ["a", "b"])
    assert done.kind == "co-safe" and done.automaton.num_states == 1
    assert done.automaton.accepting_states == {0}
    never = task_automaton("F(a & !a)", ["a", "b"])
    assert never.kind == "co-safe" and never.automaton.num_states == 1
    assert not never.automaton.accepting_states and not never.automaton.edges
    assert "never be done" in never.explanation


@SETTINGS
@given(formulas(("a", "b"), max_leaves=7), EVENTS, st.data())
def test_cosafe_dfa_marks_exactly_the_good_prefixes(
    f: Formula, events: tuple[str, ...], data: st.DataObject
) -> None:
    t = _result(f, events)
    if t is None or t.kind != "co-safe":
        return
    dfa, sigma = t.automaton, Events(events)
    for _ in range(4):
        word = data.draw(lassos(sigma))
        k = _marked_prefix(dfa, word)
        truth = satisfies(f, word, sigma)
        # Marked prefix => every extension satisfies φ; φ co-safe => a model has one.
        assert (k is not None) == truth, (str(f), word.text(sigma))
        if k is not None:
            # Any other continuation of the marked prefix satisfies φ as well.
            head = tuple(_unrolled(word, k))
            other = data.draw(lassos(sigma, max_prefix=2))
            assert satisfies(f, Lasso(head + other.prefix, other.cycle), sigma)


@SETTINGS
@given(OMEGA_FORMULAS, EVENTS, st.data())
def test_good_prefixes_are_good(f: Formula, events: tuple[str, ...], data: st.DataObject) -> None:
    dfa, sigma = good_prefixes(f, events), Events(events)
    assert dfa.is_deterministic and dfa.is_complete and len(dfa.accepting_states) <= 1
    for _ in range(4):
        word = data.draw(lassos(sigma))
        if _marked_prefix(dfa, word) is not None:
            assert satisfies(f, word, sigma), (str(f), word.text(sigma))


@SETTINGS
@given(formulas(("a", "b"), max_leaves=7), EVENTS)
def test_cosafe_dfa_is_deterministic_minimal_and_trimmed(
    f: Formula, events: tuple[str, ...]
) -> None:
    t = _result(f, events)
    if t is None or t.kind != "co-safe":
        return
    dfa = t.automaton
    assert dfa.semantics == "finite" and dfa.is_deterministic
    assert len(dfa.initial) == 1 and len(dfa.accepting_states) <= 1
    assert trim(dfa).num_states == dfa.num_states
    assert trim(minimize(dfa)).num_states == dfa.num_states
    # Good prefixes are closed under extension: the done state keeps every event.
    for q in dfa.accepting_states:
        assert {e.dst for e in dfa.out[q]} == {q}
        assert sum(e.label for e in dfa.out[q]) == dfa.alphabet.full


# Deterministic Büchi ----------------------------------------------------------------------


@SETTINGS
@given(OMEGA_FORMULAS, EVENTS, st.data())
def test_dba_accepts_exactly_the_models(
    f: Formula, events: tuple[str, ...], data: st.DataObject
) -> None:
    sigma = Events(events)
    try:
        t = task_automaton(f, events)
    except NoDeterministicAutomatonError as err:
        # Never given up on a co-safe formula: here is a model without a good prefix.
        assert err.counterexample is not None and satisfies(f, err.counterexample, sigma)
        return
    if t.kind != "deterministic-büchi":
        return
    dba = t.automaton
    assert dba.is_deterministic and dba.num_sets == 1 and dba.is_state_based
    for _ in range(6):
        word = data.draw(lassos(sigma))
        assert accepts(dba, word) == satisfies(f, word, sigma), (str(f), word.text(sigma))


@SETTINGS
@given(OMEGA_FORMULAS, EVENTS)
@example(parse("Fc | GF(a & Xb)"), ("a", "b", "c"))  # once wrong in the GF restart
def test_exact_constructions_are_never_refuted(f: Formula, events: tuple[str, ...]) -> None:
    sigma = Events(events)
    pos, neg = _translate(f, sigma, "tgba"), _translate(Not(f), sigma, "ba")
    from ltlkit.translation.candidates import as_dba as _as_dba

    for how, build in _candidates(f, sigma, _translate(f, sigma, "tgba"), 512):
        if how not in ("translation", "product of parts"):
            continue
        candidate = build()
        if candidate is not None:
            assert _refute(_as_dba(candidate), pos, neg) is None, (how, str(f))


@pytest.mark.parametrize(
    ("text", "construction"),
    [
        ("G(Fa & Fb)", "translation"),
        ("G!a", "translation"),
        ("Fa | Gb", "translation"),  # an obligation: the translator gives its minimal WDBA
        # (G F(a & X b) itself is now deterministic from the translator, the recurrence
        # of docs/translator.md; with X X its smallest automaton is not.)
        ("GF(a & XXb)", "product of parts"),
        ("G(a -> F(b & Xc))", "breakpoint"),
    ],
)
def test_constructions_of_known_formulas(text: str, construction: str) -> None:
    f, sigma = parse(text), Events(("a", "b", "c"))
    t = task_automaton(f, sigma.names)
    assert (t.kind, t.construction) == ("deterministic-büchi", construction)
    assert "proven equal" in t.explanation and "not co-safe" in t.explanation
    letters = list(sigma.letters())
    for p in range(3):
        for c in range(1, 4):
            for prefix in itertools.product(letters, repeat=p):
                for cycle in itertools.product(letters, repeat=c):
                    w = Lasso(prefix, cycle)
                    assert accepts(t.automaton, w) == satisfies(f, w, sigma), w.text(sigma)


def test_no_deterministic_automaton_is_a_clear_error() -> None:
    with pytest.raises(NoDeterministicAutomatonError) as info:
        task_automaton("F G a", ["a", "b"])
    err = info.value
    assert str(err).startswith(
        "no deterministic automaton was found for FGa; give A_S explicitly in the spec file "
        "([task.automaton])"
    )
    sigma = Events(("a", "b"))
    assert err.counterexample is not None and satisfies(parse("FGa"), err.counterexample, sigma)
    assert err.failures and all(w is not None for _, w in err.failures)
    for _, w in err.failures:
        assert w is not None
    assert isinstance(err, LtlkitError)


# Inputs and values --------------------------------------------------------------------------


def test_missing_events_are_named() -> None:
    with pytest.raises(LtlkitError, match="'z', which is not among the events"):
        task_automaton("F(a & Fz)", ["a", "b"])
    with pytest.raises(LtlkitError, match="'y', 'z', which are not"):
        task_automaton("Fy & Fz", ["a"])
    with pytest.raises(LtlkitError, match="more than once: 'a'"):
        task_automaton("Fa", ["a", "a"])
    with pytest.raises(LtlkitError, match="at least one event"):
        task_automaton("true", [])
    with pytest.raises(LtlkitError, match="not one string"):
        task_automaton("Fa", "a")


def test_event_automaton_view() -> None:
    cosafe = task_automaton("Fa", ["a", "b"])
    assert cosafe.as_event_automaton() is cosafe.automaton
    dba = task_automaton("G(Fa & Fb)", ["a", "b"])
    view = dba.as_event_automaton()
    assert view.semantics == "finite" and view.edges == dba.automaton.edges
    assert view.accepting_states == dba.automaton.accepting_states
    assert minimize(view).num_states <= view.num_states  # the algebra takes it


def test_extra_events_are_in_the_alphabet() -> None:
    t = task_automaton("Fa", ["a", "b", "c"])
    assert t.events == ("a", "b", "c") and t.automaton.num_states == 2


def test_task_automaton_validates_itself() -> None:
    nfa = Automaton(alphabet=Events(("a",)), num_states=2, initial=(0,),
                    edges=(Edge(0, 1, 0), Edge(0, 1, 1)), semantics="finite")
    with pytest.raises(AutomatonError, match="deterministic"):
        TaskAutomaton(formula=parse("Fa"), automaton=nfa, kind="co-safe",
                      construction="good prefixes", explanation="")
    dba = task_automaton("GFa", ["a", "b"]).automaton
    with pytest.raises(AutomatonError, match="finite-word"):
        TaskAutomaton(formula=parse("GFa"), automaton=dba, kind="co-safe",
                      construction="translation", explanation="")
