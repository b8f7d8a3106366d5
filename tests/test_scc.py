"""ltlkit.automata.scc against networkx's SCCs, on random graphs (order included)."""

from __future__ import annotations

import networkx as nx
from hypothesis import given
from hypothesis import strategies as st

from ltlkit.automata.scc import strongly_connected_components


@st.composite
def graphs(draw: st.DrawFn) -> list[list[int]]:
    n = draw(st.integers(0, 12))
    return [draw(st.lists(st.integers(0, n - 1), max_size=5)) if n else [] for _ in range(n)]


@given(graphs())
def test_the_components_are_networkx_s(succ: list[list[int]]) -> None:
    g = nx.DiGraph()
    g.add_nodes_from(range(len(succ)))
    g.add_edges_from((q, r) for q, rs in enumerate(succ) for r in rs)
    ours = strongly_connected_components(succ)
    assert sorted(map(sorted, ours)) == sorted(map(sorted, nx.strongly_connected_components(g)))
    # reverse topological order: no edge leads from a component to a later one
    where = {q: k for k, comp in enumerate(ours) for q in comp}
    assert all(where[r] <= where[q] for q, rs in enumerate(succ) for r in rs)


def test_a_long_chain_needs_no_recursion() -> None:
    n = 100_000
    succ = [[q + 1] for q in range(n - 1)] + [[0]]
    assert len(strongly_connected_components(succ)) == 1
