"""The facts that the reductions record in an automaton's memo are true.

``quotient`` records that its result is trimmed when its input was (trim() would
return it as it is) and that no two of its edges share source, target and marks;
``merge_parallel_edges`` records the latter too.  Each test checks the fact against
its definition on random automata (docs/translator.md, step 3).
"""

from __future__ import annotations

from hypothesis import given, settings

from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.bisimulation import JOINED, quotient
from ltlkit.automata.reduce import merge_parallel_edges, normalize_transient_marks
from ltlkit.automata.trim import TRIMMED, reachable_part, trim, useful_part
from tests.automaton_strategies import automata

SETTINGS = settings(max_examples=60, deadline=None)


def _with_copies(aut: Automaton) -> Automaton:
    """``aut`` and a copy of each state (the same edges), the initial states' edges
    doubled towards the copies: every copy is bisimilar to its original."""
    n = aut.num_states
    init = set(aut.initial)
    edges = [*aut.edges, *(Edge(e.src + n, e.label, e.dst, e.marks) for e in aut.edges)]
    edges += [Edge(e.src, e.label, e.dst + n, e.marks) for e in aut.edges if e.src in init]
    return aut.replace(
        num_states=2 * n,
        edges=tuple(edges),
        state_marks=aut.state_marks * 2,
        state_names=None,
    )


def _no_parallel_edges(aut: Automaton) -> bool:
    keys = [(e.src, e.dst, e.marks) for e in aut.edges]
    return len(set(keys)) == len(keys)


@SETTINGS
@given(automata("propositional", max_states=6, max_edges=14, num_sets=None, state_based=None))
def test_quotient_of_trimmed_automaton_is_trimmed(aut: Automaton) -> None:
    for start in (aut, _with_copies(aut)):
        # Normalised marks make more states bisimilar, so more quotients merge something.
        trimmed = trim(normalize_transient_marks(trim(start)))
        result = quotient(trimmed)
        if result.memo.get(TRIMMED):
            assert reachable_part(result) is result
            assert useful_part(result) is result


@SETTINGS
@given(automata("propositional", max_states=6, max_edges=14, num_sets=None, state_based=None))
def test_joined_fact_holds(aut: Automaton) -> None:
    for result in (quotient(trim(aut)), merge_parallel_edges(aut)):
        if result.memo.get(JOINED):
            assert _no_parallel_edges(result)
    if aut.edges:
        assert merge_parallel_edges(aut).memo.get(JOINED)
