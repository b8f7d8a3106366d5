"""A brute-force oracle of single-robot planning: every lasso of a tiny workspace.

Enumerates every walk ``u · v^ω`` from the start with ``|u| >= 1``, ``|v| >= 1`` and
``|u| + |v| <= max_length``, keeps those whose word satisfies the formula (the
semantics on lasso words, no automaton involved) and returns the least cost
``cost(u up to v[0]) + β · cost(v)`` (docs/planning.md, "Cost").  Independent of the
planner: it shares only the workspace value.
"""

from __future__ import annotations

import math

from ltlkit.automata.alphabet import Propositional
from ltlkit.ltl.formula import Formula
from ltlkit.ltl.semantics import Lasso, satisfies
from ltlkit.planning.workspace import Workspace


def _step_cost(ws: Workspace, a: int, b: int) -> float | None:
    """The cheapest way from a to b in one step, read from the moves (not ws.out)."""
    best = 0.0 if (a == b and ws.stay) else None
    for m in ws.moves:
        if (m.src, m.dst) == (a, b) or (not m.directed and (m.dst, m.src) == (a, b)):
            best = m.cost if best is None else min(best, m.cost)
    return best


def least_lasso(
    ws: Workspace, f: Formula, start: int, beta: float, max_length: int
) -> tuple[float, tuple[tuple[int, ...], tuple[int, ...]] | None]:
    """(least cost, its lasso) over the bounded lassos; (inf, None) when none satisfies f."""
    sigma = Propositional(f.atoms())
    names = set(sigma.names)
    letter = [sigma.letter_of(r.atoms & names) for r in ws.regions]
    n = len(ws.regions)
    step = [[_step_cost(ws, a, b) for b in range(n)] for a in range(n)]
    best: tuple[float, tuple[tuple[int, ...], tuple[int, ...]] | None] = (math.inf, None)
    stack: list[tuple[list[int], float]] = [([start], 0.0)]
    while stack:
        walk, cost = stack.pop()  # cost: the walk's steps
        # Every split of the walk into u (at least one region) and v.
        for k in range(1, len(walk)):
            u, v = walk[:k], walk[k:]
            back = step[v[-1]][v[0]]
            if back is None:
                continue
            into = step[u[-1]][v[0]]
            assert into is not None
            pre = sum(step[a][b] for a, b in zip(u, u[1:], strict=False)) + into  # type: ignore[misc]
            suf = sum(step[a][b] for a, b in zip(v, v[1:], strict=False)) + back  # type: ignore[misc]
            total = pre + beta * suf
            if total < best[0] - 1e-9:
                word = Lasso(tuple(letter[i] for i in u), tuple(letter[i] for i in v))
                if satisfies(f, word, sigma):
                    best = (total, (tuple(u), tuple(v)))
        if len(walk) < max_length:
            for b in range(n):
                c = step[walk[-1]][b]
                if c is not None:
                    stack.append((walk + [b], cost + c))
    return best
