"""``finish`` returns a one-state deterministic automaton as it is: no candidate has
fewer states, and it is deterministic already (docs/translator.md, steps 5 and 6)."""

from __future__ import annotations

from typing import Literal

import pytest

from ltlkit.automata.automaton import Automaton
from ltlkit.ltl.nnf import nnf
from ltlkit.ltl.parser import parse
from ltlkit.translation import postprocess
from ltlkit.translation.postprocess import finish
from ltlkit.translation.translator import translate


def _no_negation() -> Automaton:
    raise AssertionError("the automaton of the negation was asked for")


@pytest.mark.parametrize(
    ("text", "kind"),
    [("G F a & G F b", "tgba"), ("G F(a & b) & G F !a", "tgba"), ("G a", "tgba"),
     ("G a", "ba"), ("true", "ba")],
)
def test_one_deterministic_state_is_returned_as_it_is(
    text: str, kind: Literal["tgba", "ba"], monkeypatch: pytest.MonkeyPatch
) -> None:
    tgba = translate(text)

    def no_candidate(*args: object, **kwargs: object) -> Automaton:
        raise AssertionError("a candidate was built")

    # Neither the one-set TGBAs nor the weak deterministic automaton are built.
    monkeypatch.setattr(postprocess, "minimize_wdba", no_candidate)
    monkeypatch.setattr(postprocess, "degeneralize_tba", no_candidate)
    result = finish(nnf(parse(text)), tgba, kind, _no_negation, 1000)
    assert result.num_states == 1 and result.is_deterministic
    if kind == "tgba":
        assert result is tgba
    assert result.num_states == translate(text, kind=kind).num_states
