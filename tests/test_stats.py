"""--stats lines: each directive, the default format, errors."""

from __future__ import annotations

import networkx as nx
import pytest
from hypothesis import given, settings

from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.errors import LtlkitError
from ltlkit.formats.hoa import from_hoa
from ltlkit.formats.stats import DEFAULT_STATS, format_stats, nondeterministic_states
from tests.automaton_strategies import automata
from tests.test_hoa import SPOT_F_A_FB, SPOT_GFA_GFB


def test_every_directive_on_f_a_and_f_b() -> None:
    aut = from_hoa(SPOT_F_A_FB)
    line = format_stats(aut, "%s|%e|%t|%a|%d|%p|%c|%n|%f|%r|%%", formula="F(a & Fb)",
                        seconds=0.25)
    # 6 edges; letters per edge over 2 atoms: t=4, !a=2, a&!b=1, a&b=1, !b=2, b=2
    assert line == "3|6|12|1|1|1|3|0|F(a & Fb)|0.250000|%"


def test_default_format() -> None:
    assert format_stats(from_hoa(SPOT_GFA_GFB)) == (
        "states=1 edges=4 transitions=4 sets=2 deterministic=1 complete=1")
    assert DEFAULT_STATS == ("states=%s edges=%e transitions=%t sets=%a deterministic=%d "
                             "complete=%p")


def test_nondeterminism_and_incompleteness() -> None:
    ab = Propositional(("a",))
    a = ab.atom("a")
    aut = Automaton(alphabet=ab, num_states=3, initial=(0,), num_sets=1, state_marks=(0, 1, 0),
                    edges=(Edge(0, ab.full, 0), Edge(0, a, 1), Edge(1, a, 1), Edge(1, a, 2)))
    assert format_stats(aut, "%d %p %n %c") == "0 0 2 3"
    ev = Events(("x", "y", "z"))
    eaut = Automaton(alphabet=ev, num_states=1, initial=(0,), edges=(Edge(0, 0b011, 0),))
    assert format_stats(eaut, "%t %p") == "2 0"
    two_initial = eaut.replace(initial=(0, 0))
    assert format_stats(two_initial, "%d %n") == "0 0"


@settings(max_examples=40)
@given(automata(None, num_sets=None, state_based=None, max_initial=2))
def test_figures_agree_with_their_definitions(aut: Automaton) -> None:
    s, e, t, a, d, p, c, n = map(int, format_stats(aut, "%s %e %t %a %d %p %c %n").split())
    assert (s, e, a) == (aut.num_states, len(aut.edges), aut.num_sets)
    assert t == sum(1 for edge in aut.edges for x in aut.alphabet.letters()
                    if edge.label >> x & 1)
    assert d == int(aut.is_deterministic) and p == int(aut.is_complete)
    assert c == len(list(nx.strongly_connected_components(aut.graph())))
    assert n == nondeterministic_states(aut) <= s
    assert (n == 0 and len(aut.initial) <= 1) == bool(d)


@pytest.mark.parametrize(("fmt", "message"), [
    ("%x", "unknown --stats directive %x"),
    ("100%", "lone '%'"),
    ("%f", "uses %f but no formula"),
    ("%r", "uses %r but no time"),
])
def test_bad_formats_are_clear_errors(fmt: str, message: str) -> None:
    with pytest.raises(LtlkitError, match=message):
        format_stats(from_hoa(SPOT_GFA_GFB), fmt)
