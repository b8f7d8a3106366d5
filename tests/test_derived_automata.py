"""Automata built with ``Automaton.replace_unchecked`` (not validated at run time) are valid.

The reductions build their results with :meth:`Automaton.replace_unchecked`, which skips the
edge checks of the constructor.  Here ``replace_unchecked`` is replaced by the validating
:meth:`Automaton.replace`, and the translator and the reductions run on random
formulas and automata: any state, label or mark out of range raises.
"""

from __future__ import annotations

import dataclasses

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.cosimulation import iterated_simulations
from ltlkit.automata.reduce import (
    drop_redundant_sets,
    merge_parallel_edges,
    normalize_transient_marks,
    reduce_automaton,
    renumber_sets_per_scc,
)
from ltlkit.automata.trim import TRIMMED, _scc_info, scc_info, trim
from ltlkit.errors import AutomatonError
from ltlkit.ltl.formula import Formula
from ltlkit.translation.translator import translate
from tests.automaton_strategies import automata
from tests.formula_strategies import formulas

# The patch of ``validating`` holds for the whole test, the same for every example.
PATCHED = settings(
    max_examples=150, suppress_health_check=[HealthCheck.function_scoped_fixture]
)


def _fields(a: Automaton) -> dict[str, object]:
    return {f.name: getattr(a, f.name) for f in dataclasses.fields(a)}


@pytest.fixture
def validating(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(Automaton, "replace_unchecked", Automaton.replace)


@PATCHED
@given(
    formulas(max_leaves=8),
    st.sampled_from(["propositional", "events"]),
    st.sampled_from(["tgba", "ba"]),
)
def test_the_translator_derives_valid_automata(
    validating: None, f: Formula, alphabet: str, kind: str
) -> None:
    translate(f, alphabet=alphabet, kind=kind)  # type: ignore[arg-type]


@PATCHED
@given(automata(max_states=6, max_edges=14, num_sets=None, state_based=None))
def test_the_reductions_derive_valid_automata(validating: None, a: Automaton) -> None:
    iterated_simulations(reduce_automaton(a))
    iterated_simulations(reduce_automaton(a, keep_acceptance=True), keep_acceptance=True)


@given(automata(max_states=4, num_sets=None, state_based=None))
def test_derive_gives_the_fields_replace_gives(a: Automaton) -> None:
    changes = {"edges": a.edges[:1], "name": "x"}
    assert _fields(a.replace_unchecked(**changes)) == _fields(a.replace(**changes))


def test_derive_still_checks_the_counts() -> None:
    a = reduce_automaton(translate("F a"))
    with pytest.raises(AutomatonError):
        a.replace_unchecked(num_states=a.num_states + 1)
    # ...but not the edges (that is replace's job).
    bad = a.replace_unchecked(edges=(Edge(0, a.alphabet.true, 7),))
    with pytest.raises(AutomatonError):
        bad.replace()


@settings(max_examples=200)
@given(
    automata(max_states=6, max_edges=14, num_sets=None, state_based=False),
    st.sampled_from(["all", "none"]),
)
def test_the_kept_scc_information_is_right(a: Automaton, transient: str) -> None:
    # normalize_transient_marks and drop_redundant_sets hand on the SCC information
    # of their input: it must be what the result's own edges give.
    a = trim(a)  # and being trimmed: trim() of a copy without the fact changes nothing
    scc_info(a)
    for b in (
        normalize_transient_marks(a, transient=transient),
        drop_redundant_sets(a),
        renumber_sets_per_scc(a),
        merge_parallel_edges(a),
    ):
        if "scc_info" in b.memo:
            assert b.memo["scc_info"] == _scc_info(b)
        if b.memo.get(TRIMMED):
            fresh = trim(b.replace())
            assert (fresh.num_states, fresh.initial, fresh.edges) == (
                b.num_states, b.initial, b.edges
            )
