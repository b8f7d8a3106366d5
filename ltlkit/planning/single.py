"""One robot, one task over atoms: the least-cost lasso of the workspace.

A plan is a lasso ``u · v^ω`` of regions from the robot's start (``u`` holds at least
the start); its cost is ``cost(u up to v's first region) + β · cost(v)``
(``docs/planning.md``, "Cost").  Two searches, the second only when the first found
a plan:

1. **The product search.**  On the product with a Büchi automaton of the task
   (:mod:`ltlkit.planning.product`) the cycle must take an accepting step but may be
   entered anywhere: minimise ``d(init ⇒ p) + β · (d(p, a) + d(a ⇒ p))`` over product
   states ``p`` and sources ``a`` of accepting steps.  One forward Dijkstra gives
   ``d(init ⇒ ·)``; the sources are taken in increasing ``d(init ⇒ a)``, each with one
   bounded backward and one bounded forward Dijkstra; ``min(1, β) · d(init ⇒ a)``
   bounds every lasso through ``a`` from below, so the loop stops once it passes the
   best cost.  Each source's best walks are re-cut to their canonical lasso
   (:func:`~ltlkit.planning.lasso.recut`) and compared by the workspace's cost.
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
from dataclasses import dataclass

from ltlkit.automata.automaton import Automaton
from ltlkit.planning.lasso import lasso_costs, recut
from ltlkit.planning.product import Product, buchi_of
from ltlkit.planning.profiles import EXACT_BUDGET, BudgetExceeded, exact_cycle
from ltlkit.planning.search import backward, backward_path, forward, forward_path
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
    product = Product(workspace, buchi_of(automaton), start)
    seeds = [(y, c, -1) for x in product.initial for y, c, _ in product.successors(x)]
    d0, p0 = forward(product, seeds, limit=max_states)
    size = len(d0)
    best = _product_search(product, d0, p0, beta, size)
    if isinstance(best, NoWalk):
        return best
    try:
        found = exact_cycle(
            product, lambda x: d0.get(x, math.inf), beta=beta, bound=best.cost,
            budget=exact_budget,
        )
    except BudgetExceeded:
        return Walk(*_fields(best), size, exact=False)
    if found is None or _close(found.cost, best.cost):
        return best
    prefix = _prefix(product, p0, found.anchor)
    return _canonical(workspace, prefix, list(found.cycle), beta, size)


def _fields(w: Walk) -> tuple[tuple[int, ...], tuple[int, ...], float, float, float]:
    return w.prefix, w.cycle, w.prefix_cost, w.cycle_cost, w.cost


def _prefix(product: Product, p0: dict[int, int], x: int) -> list[int]:
    """The regions before ``x`` on its shortest path: the start, then the path."""
    return [product.start] + [product.region(y) for y in forward_path(p0, x)[:-1]]


def _canonical(
    workspace: Workspace, prefix: list[int], cycle: list[int], beta: float, size: int
) -> Walk:
    u, v = recut(prefix, cycle)
    pre, suf = lasso_costs(workspace, u, v)
    return Walk(u, v, pre, suf, pre + beta * suf, size)


def _product_search(
    product: Product, d0: dict[int, float], p0: dict[int, int], beta: float, size: int
) -> Walk | NoWalk:
    """Step 1 of the module doc."""
    sources = sorted((d, x) for x, d in d0.items() if product.has_accepting_step(x))
    if not sources:
        return NoWalk(("no accepting product state is reachable",), size)
    low = min(1.0, beta)
    best: Walk | None = None
    for d_a, a in sources:
        if best is not None and low * d_a >= best.cost and not _close(low * d_a, best.cost):
            break
        # cost(p) = d(init ⇒ p) + β·(d(p, a) + d(a ⇒ p)) >= min(1, β)·d(init ⇒ a) + β·d(a ⇒ p)
        # and >= β·d(p, a): p farther than that cannot beat the best; once the cycle
        # a ⇒ a of cost c is found, the best is at most d(init ⇒ a) + β·c.
        best_cost = math.inf if best is None else best.cost
        ahead_bound = back_bound = math.inf
        slack = math.inf
        if beta > 0:
            ahead_bound = (best_cost - low * d_a) / beta
            slack = (d_a - low * d_a) / beta
        seeds = [(y, c, -1) for y, c in product.accepting_steps(a)]
        ahead, from_a = forward(
            product, seeds, bound=_loose(ahead_bound), target=a, slack=slack
        )
        if a in ahead:
            best_cost = min(best_cost, d_a + beta * ahead[a])
        if beta > 0:
            back_bound = best_cost / beta
            if beta > 1:
                back_bound = min(back_bound, (best_cost - d_a) / (beta - 1))
        back, to_a = backward(product, a, bound=_loose(back_bound))
        scored = [(d0[p] + beta * (back[p] + ahead[p]), p) for p in ahead if p in back]
        if not scored:
            continue
        least = min(scored)[0]
        region = product.region
        for cost, p in scored:
            if not _close(cost, least):
                continue
            cycle = [region(x) for x in backward_path(to_a, p)]
            cycle += [region(x) for x in forward_path(from_a, p)[:-1]]
            walk = _canonical(product.workspace, _prefix(product, p0, p), cycle, beta, size)
            if best is None or walk.cost < best.cost and not _close(walk.cost, best.cost):
                best = walk
    if best is None:
        return NoWalk(("accepting product states are reachable, but none lies on a cycle",), size)
    return best
