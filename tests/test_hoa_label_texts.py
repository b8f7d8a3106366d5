"""Label texts kept across automata print every automaton as a fresh printer does."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.automaton import Automaton
from ltlkit.formats import hoa
from tests.automaton_strategies import automata


@settings(max_examples=100, deadline=None)
@given(st.lists(automata(max_states=3, max_edges=6, num_sets=None, state_based=None),
                min_size=1, max_size=4),
       st.sampled_from(["omega", "finite"]))
def test_kept_label_texts_print_as_fresh(auts: list[Automaton], semantics: str) -> None:
    if semantics == "finite":
        auts = [a.replace(semantics="finite", num_sets=0, state_marks=tuple(m & 1 for m in
                          a.state_marks), edges=tuple(e._replace(marks=0) for e in a.edges))
                for a in auts]
    warm = [hoa.to_hoa(a) for a in auts]  # each after the texts of those before
    for a, text in zip(auts, warm, strict=True):
        hoa._LABEL_TEXTS.clear()
        assert hoa.to_hoa(a) == text
