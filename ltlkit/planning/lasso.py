"""Lasso walks ``u · v^ω`` of a workspace: their canonical cut and their cost.

A walk that a product search returns may cut its lasso late (the automaton was still
settling while the robot already repeated its cycle) or turn the workspace cycle
several times per product cycle.  :func:`recut` gives the walk's canonical lasso:
the shortest prefix (at least the start) after which it is periodic, and the
smallest period.  Among all the ways of writing one walk as ``u · v^ω`` this one
has the least cost (every step costs at least 0), so plans are compared and
reported by it (``docs/planning.md``, "Cost").
"""

from __future__ import annotations

from collections.abc import Sequence

from ltlkit.planning.workspace import Workspace

__all__ = ["recut", "primitive_period", "lasso_costs"]


def primitive_period(cycle: Sequence[int]) -> int:
    """The length of the shortest ``w`` with ``cycle == w * k`` (KMP failure function)."""
    m = len(cycle)
    fail = [0] * m
    k = 0
    for i in range(1, m):
        while k and cycle[i] != cycle[k]:
            k = fail[k - 1]
        if cycle[i] == cycle[k]:
            k += 1
        fail[i] = k
    p = m - fail[-1] if m else 0
    return p if p and m % p == 0 else m


def recut(prefix: Sequence[int], cycle: Sequence[int]) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """The canonical lasso of the walk ``prefix · cycle^ω``: the shortest prefix of at
    least one region, then the smallest period.

    >>> recut([0, 1, 2, 1, 2], [1, 2])
    ((0,), (1, 2))
    >>> recut([], [3, 4, 3, 4])
    ((3,), (4, 3))
    """
    if not cycle:
        raise ValueError("a lasso needs a non-empty cycle")
    v = list(cycle[: primitive_period(cycle)])
    u = list(prefix)
    if not u:  # the walk starts on its cycle: its first region is the prefix
        u = [v[0]]
        v = v[1:] + v[:1]
    while len(u) > 1 and u[-1] == v[-1]:
        u.pop()
        v = v[-1:] + v[:-1]
    return tuple(u), tuple(v)


def lasso_costs(
    workspace: Workspace, prefix: Sequence[int], cycle: Sequence[int]
) -> tuple[float, float]:
    """``(prefix cost, cycle cost)``: the prefix's steps and the step from its last
    region to the cycle's first; the cycle's steps and the step from its last region
    back to its first."""
    step = workspace.cost
    walk = [*prefix, cycle[0]]
    pre = sum(step(a, b) for a, b in zip(walk, walk[1:], strict=False))
    ring = [*cycle, cycle[0]]
    suf = sum(step(a, b) for a, b in zip(ring, ring[1:], strict=False))
    return pre, suf
