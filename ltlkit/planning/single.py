"""One robot, one task over atoms: the least-cost lasso of the workspace.

A plan is a lasso ``u · v^ω`` of regions from the robot's start (``u`` holds at least
the start); its cost is ``cost(u up to v's first region) + β · cost(v)``
(``docs/planning.md``, "Cost").  Two searches, the second only when the first found
a plan:

1. **The product search.**  On the product with a Büchi automaton of the task
   (:mod:`ltlkit.planning.product`) the cycle must take an accepting step but may be
   entered anywhere: minimise ``d(init ⇒ p) + β · (d(a ⇒ p) + d(p, a))`` over product
   states ``p`` and sources ``a`` of accepting steps (``⇒``: at least one step).  A
   resumable Dijkstra gives ``d(init ⇒ ·)`` as far as needed; the sources are taken in
   increasing ``d(init ⇒ a)``.  For each, one bounded Dijkstra from ``a`` gives
   ``d(a ⇒ ·)``, and one Dijkstra to ``a`` from every ``p`` at once, seeded with
   ``d(init ⇒ p) + β · d(a ⇒ p)`` and charging β per unit of cost, gives the least
   lasso through ``a``.  ``min(1, β) · d(init ⇒ a)`` bounds every lasso through ``a``
   from below, so the loop stops once it passes the best cost.  Each source's best
   walk is re-cut to its canonical lasso (:func:`~ltlkit.planning.lasso.recut`) and
   compared by the workspace's cost.
   (Dijkstra to an accepting state and then the cheapest cycle back, P_MAS_TG's
   method, would make the prefix walk on to the accepting state and pay that stretch
   twice.)
2. **The exact search** (:mod:`ltlkit.planning.profiles`), bounded by the first's
   cost: workspace cycles with their automaton profiles, each cycle charged once
   however many turns the automaton needs.  Within its budget it proves the plan
   optimal over every lasso of the workspace (``Walk.exact``); past it, the product
   search's plan is returned with ``exact`` false.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from ltlkit.automata.automaton import Automaton
from ltlkit.planning.gc_pause import paused_gc
from ltlkit.planning.lasso import lasso_costs, recut
from ltlkit.planning.product import Product, buchi_of
from ltlkit.planning.profiles import EXACT_BUDGET, BudgetExceeded, exact_cycle
from ltlkit.planning.search import Frontier, forward, forward_path
from ltlkit.planning.workspace import Workspace

__all__ = ["Walk", "NoWalk", "optimal_walk", "MAX_STATES", "TOLERANCE"]

#: Default bound on the product's states (``--max-states``).
MAX_STATES = 2_000_000

#: Costs closer than this (relative) are equal: sums of the same steps in another order.
TOLERANCE = 1e-9


@dataclass(frozen=True)
class Walk:
    """A lasso of region indices with its costs (``cost = prefix_cost + β · cycle_cost``);
    ``exact``: proved least over every lasso of the workspace."""

    prefix: tuple[int, ...]
    cycle: tuple[int, ...]
    prefix_cost: float
    cycle_cost: float
    cost: float
    product_states: int
    exact: bool = True


@dataclass(frozen=True)
class NoWalk:
    """No lasso of the workspace satisfies the task: why, in sentences."""

    reasons: tuple[str, ...]
    product_states: int


def _loose(bound: float) -> float:
    """``bound`` widened by the tolerance, so that ties are kept."""
    return bound * (1 + TOLERANCE) + TOLERANCE


def _close(a: float, b: float) -> bool:
    return abs(a - b) <= TOLERANCE * max(1.0, abs(a), abs(b))


def optimal_walk(
    workspace: Workspace,
    automaton: Automaton,
    start: int,
    *,
    beta: float = 1.0,
    max_states: int = MAX_STATES,
    exact_budget: int = EXACT_BUDGET,
) -> Walk | NoWalk:
    """The least-cost lasso from region ``start`` whose word ``automaton`` accepts.

    ``automaton`` is an ω-automaton over the atoms (generalized Büchi automata are
    degeneralised first); ``beta`` ≥ 0 weighs the cycle.  Raises
    :class:`~ltlkit.errors.LimitError` when the product passes ``max_states``.
    """
    if beta < 0 or not math.isfinite(beta):
        raise ValueError(f"the suffix weight must be a finite number >= 0, not {beta}")
    with paused_gc():
        return _optimal_walk(workspace, automaton, start, beta, max_states, exact_budget)


def _optimal_walk(
    workspace: Workspace,
    automaton: Automaton,
    start: int,
    beta: float,
    max_states: int,
    exact_budget: int,
) -> Walk | NoWalk:
    product = Product(workspace, buchi_of(automaton), start)
    seeds = [(y, c) for x in product.initial for y, c, _ in product.successors(x)]
    d0 = Frontier(product, seeds, limit=max_states)
    best = _product_search(product, d0, beta)
    if isinstance(best, NoWalk):
        return best
    # Every anchor of the exact search is a region reached for less than the best cost;
    # each settles at least one state per automaton state: too many, and it cannot finish.
    w = product.width
    anchors = {x // w for x, d in d0.dist.items() if d < best.cost}
    if 8 * len(anchors) * w > exact_budget:
        return replace(best, exact=False)
    dist = d0.dist
    try:
        found = exact_cycle(
            product, lambda x: dist.get(x, math.inf), beta=beta, bound=best.cost,
            budget=exact_budget, anchors=sorted(anchors),
        )
    except BudgetExceeded:
        return replace(best, exact=False)
    if found is None or _close(found.cost, best.cost):
        return best
    prefix = _prefix(product, d0.parents(), found.anchor)
    return _canonical(workspace, prefix, list(found.cycle), beta, best.product_states)


def _prefix(product: Product, p0: dict[int, int], x: int) -> list[int]:
    """The regions before ``x`` on its shortest path: the start, then the path."""
    return [product.start] + [product.region(y) for y in forward_path(p0, x)[:-1]]


def _canonical(
    workspace: Workspace, prefix: list[int], cycle: list[int], beta: float, size: int
) -> Walk:
    u, v = recut(prefix, cycle)
    pre, suf = lasso_costs(workspace, u, v)
    return Walk(u, v, pre, suf, pre + beta * suf, size)


def _product_search(product: Product, d0: Frontier, beta: float) -> Walk | NoWalk:
    """Step 1 of the module doc.  ``d0`` is run only as far as needed: sources ``a`` with
    ``min(1, β)·d(init ⇒ a)`` below the best cost, entries ``p`` with ``d(init ⇒ p)`` below it."""
    low = min(1.0, beta)
    best: Walk | None = None
    taken = 0
    while True:
        best_cost = math.inf if best is None else best.cost
        reach = math.inf if low == 0 else best_cost / low
        if taken == len(d0.sources):
            d0.run(_loose(reach), sources=taken + 1)
        if taken == len(d0.sources):
            break
        a = d0.sources[taken]
        taken += 1
        d_a = d0.dist[a]
        if best is not None and low * d_a >= best.cost and not _close(low * d_a, best.cost):
            break
        # cost(p) = d(init ⇒ p) + β·(d(a ⇒ p) + d(p, a)) >= min(1, β)·d(init ⇒ a) + β·d(a ⇒ p):
        # p farther from a than that cannot beat the best; once the cycle a ⇒ a of
        # cost c is found, the best is at most d(init ⇒ a) + β·c.
        ahead_bound = slack = math.inf
        if beta > 0:
            ahead_bound = (best_cost - low * d_a) / beta
            slack = (d_a - low * d_a) / beta
        seeds = [(y, c, -1) for y, c in product.accepting_steps(a)]
        ahead, from_a = forward(
            product, seeds, bound=_loose(ahead_bound), target=a, slack=slack
        )
        if a in ahead:
            best_cost = min(best_cost, d_a + beta * ahead[a])
        d0.run(_loose(best_cost))  # every entry p that can win is settled now
        # min over p of d(init ⇒ p) + β·d(a ⇒ p) + β·d(p, a): one search from every p,
        # seeded with the first two terms, to a, each step costing β times its cost.
        dist = d0.dist
        entries = [(p, dist[p] + beta * ahead[p], -1) for p in ahead if p in dist]
        back, from_p = forward(
            product, entries, bound=_loose(best_cost), target=a, slack=0.0, scale=beta
        )
        if a not in back:
            continue
        to_a = forward_path(from_p, a)
        p = to_a[0]
        region = product.region
        cycle = [region(x) for x in to_a] + [region(x) for x in forward_path(from_a, p)[:-1]]
        walk = _canonical(
            product.workspace, _prefix(product, d0.parents(), p), cycle, beta, len(dist)
        )
        if best is None or walk.cost < best.cost and not _close(walk.cost, best.cost):
            best = walk
    size = len(d0.dist)
    if best is None:
        if not d0.sources:
            return NoWalk(("no accepting product state is reachable",), size)
        return NoWalk(("accepting product states are reachable, but none lies on a cycle",), size)
    return replace(best, product_states=size)
