"""Fast paths of the automaton's cached views against their plain definitions."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.automaton import Automaton
from tests.automaton_strategies import automata


def _deterministic_by_definition(aut: Automaton) -> bool:
    """At most one initial state, and no two edges of a state share a letter."""
    if len(aut.initial) > 1:
        return False
    sigma = aut.alphabet
    for edges in aut.out:
        for i, e in enumerate(edges):
            if any(sigma.overlaps(e.label, f.label) for f in edges[:i]):
                return False
    return True


@settings(max_examples=300, deadline=None)
@given(automata(max_states=4, max_edges=8, max_initial=2, num_sets=None, state_based=None),
       st.booleans())
def test_determinism_on_bitsets_is_the_definition(aut: Automaton, split: bool) -> None:
    if split:  # edges cut to disjoint letters: deterministic whenever one initial state
        from tests.automaton_strategies import made_deterministic

        aut = made_deterministic(aut)
    assert aut.is_deterministic == _deterministic_by_definition(aut)


@settings(max_examples=200, deadline=None)
@given(
    automata(max_states=5, max_edges=12, num_sets=None, state_based=False, max_initial=2),
    st.sampled_from(["all", "none"]),
)
def test_views_handed_on_by_mark_changes_are_right(aut: Automaton, transient: str) -> None:
    from ltlkit.automata.reduce import (
        drop_redundant_sets,
        normalize_transient_marks,
        renumber_sets_per_scc,
    )

    _ = aut.is_deterministic, aut.targets  # computed, so that they are handed on
    for b in (normalize_transient_marks(aut, transient=transient), drop_redundant_sets(aut),
              renumber_sets_per_scc(aut)):
        fresh = b.replace()  # a copy without the cached views
        assert b.is_deterministic == fresh.is_deterministic
        assert b.targets == fresh.targets
