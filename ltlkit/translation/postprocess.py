"""After the translation: the smallest TGBA or BA the reductions find, deterministic when free.

Given the TGBA of a formula (already trimmed and reduced by simulation), this
module picks what :func:`ltlkit.translation.translator.translate` returns (see
``docs/translator.md``):

* for a BA, the smallest degeneralisation over the orders of the acceptance sets
  (:func:`ltlkit.translation.degeneralize.smallest_degeneralization`), each reduced by
  :func:`ltlkit.automata.cosimulation.iterated_simulations`, or the BA of the one-set
  TGBA below when that has fewer states than the TGBA; for a TGBA, a one-set
  TGBA when smaller: its BA read as a one-set TGBA (with one set or more: the
  state-based simulations of the BA sometimes merge what the edge marks keep apart)
  or, with two sets or more, its transition-based degeneralisation
  (:func:`~ltlkit.translation.degeneralize.degeneralize_tba`, over the orders of
  :func:`_tba_orders`);
* the minimal weak deterministic automaton (:mod:`ltlkit.translation.wdba`) instead, when it
  has fewer states, or as many and is deterministic where the other is not
  (determinism where it is free).  It is exact for syntactic obligation
  formulas; for any other formula it is kept only when both inclusions hold,
  checked against the TGBA and against the automaton of the negation (after no
  word of the candidate's cycles refutes it);
* for ``G F ψ`` with ``F ψ`` a guarantee, and for a conjunction with such
  conjuncts, the automaton restarted from a terminal automaton of ``F ψ`` (its
  minimal WDBA, or the tableau's; :mod:`ltlkit.translation.recurrence`; for a
  conjunction, its product with the others), when it is :func:`better`;
* for a TGBA, its acceptance sets renumbered SCC by SCC
  (:func:`~ltlkit.automata.reduce.renumber_sets_per_scc`) unless that has more states.
"""

from __future__ import annotations

from collections.abc import Callable
from itertools import permutations
from math import prod
from typing import Literal

from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.compose import product
from ltlkit.automata.cosimulation import iterated_simulations
from ltlkit.automata.inclusion import included
from ltlkit.automata.reduce import reduce_automaton, renumber_sets_per_scc
from ltlkit.errors import LimitError
from ltlkit.ltl.formula import And, Formula, Not, Op
from ltlkit.ltl.hierarchy import is_syntactic_obligation
from ltlkit.ltl.nnf import nnf
from ltlkit.translation.degeneralize import (
    degeneralize,
    degeneralize_tba,
    permute_sets,
    smallest_degeneralization,
)
from ltlkit.translation.recurrence import is_terminal, recurrence_goal, restarted
from ltlkit.translation.wdba import minimize_wdba, refuted_by_cycles

__all__ = ["finish", "better", "WDBA_MAX_STATES", "TBA_ORDERED_SETS"]

#: Largest subset construction tried when looking for a weak deterministic automaton
#: (and at most WDBA_FACTOR times the states of the TGBA, plus WDBA_FACTOR).
WDBA_MAX_STATES = 256
#: 16 rather than 4 since 2026-12-23: on the two random sets of ``bench/translate.py
#: --section random`` 24 TGBA states fewer (a valid formula's 10-state TGBA among
#: them needs 100 subsets before its minimal WDBA, ``true``), no measurable time.
WDBA_FACTOR = 16

#: A product of recurrences is built only up to this many times the states of the
#: automaton it has to beat (plus one).  On 2026-12-24, ``GF(p0 & Xp1) & … &
#: GF(p10 & Xp11)`` (6 parts of 2 states, its BA 27 states): with 4 the product took
#: 17 s more and gave nothing.  Over 600 random conjunctions ``G F ψ & φ``, 2 leaves
#: 3 TGBA and 3 BA states more in all than 8 does.
PRODUCT_FACTOR = 2

#: Up to this many sets, every order is tried for the one-set TGBA.
TBA_ORDERED_SETS = 3


def better(new: Automaton, old: Automaton) -> bool:
    """Fewer states, or as many and deterministic where the other is not."""
    if new.num_states != old.num_states:
        return new.num_states < old.num_states
    return new.is_deterministic and not old.is_deterministic


def _reduce_ba(ba: Automaton) -> Automaton:
    return iterated_simulations(reduce_automaton(ba, keep_acceptance=True), keep_acceptance=True)


def _as_tgba(ba: Automaton) -> Automaton:
    """A state-based BA as a one-set TGBA (the edges leaving accepting states marked),
    reduced as TGBAs are."""
    marked = ba.replace_unchecked(
        edges=tuple(Edge(e.src, e.label, e.dst, ba.state_marks[e.src] & 1) for e in ba.edges),
        state_marks=(0,) * ba.num_states,
    )
    return iterated_simulations(reduce_automaton(marked))


def _unbeatable(best: Automaton) -> bool:
    """No candidate can be :func:`better`: every candidate keeps a state (trimming
    keeps the initial one), so one deterministic state is never beaten."""
    return best.num_states <= 1 and best.is_deterministic


def _tba_orders(k: int) -> list[tuple[int, ...]]:
    """The orders of the sets tried for the transition-based degeneralisation: all of
    them up to :data:`TBA_ORDERED_SETS` sets, else the given one and its reverse."""
    if k <= TBA_ORDERED_SETS:
        return list(permutations(range(k)))
    return [tuple(range(k)), tuple(reversed(range(k)))]


def _smallest_tba(tgba: Automaton) -> Automaton:
    """The smallest transition-based degeneralisation over :func:`_tba_orders`, reduced."""
    # Every order is degeneralised and trimmed; only the smallest go on to the
    # simulations, which cost the most (on the 1,094 formulas of bench/, none of the
    # others would have given a smaller automaton).
    tbas = [
        reduce_automaton(degeneralize_tba(permute_sets(tgba, order)))
        for order in _tba_orders(tgba.num_sets)
    ]
    smallest = min(t.num_states for t in tbas)
    best: Automaton | None = None
    for tba in tbas:
        if tba.num_states == smallest:
            via_tba = iterated_simulations(tba)
            if best is None or better(via_tba, best):
                best = via_tba
    assert best is not None
    return best


def finish(
    formula: Formula,
    tgba: Automaton,
    kind: Literal["tgba", "ba"],
    tgba_of: Callable[[Formula], Automaton],
    max_states: int,
) -> Automaton:
    """The automaton to return for the NNF ``formula`` (whose reduced TGBA is ``tgba``);
    ``tgba_of(h)`` builds a reduced TGBA of an NNF formula ``h`` (the negation, the
    goal of a recurrence), only when a check or a candidate needs it."""
    best = _from_tableau(formula, tgba, kind, lambda: tgba_of(nnf(Not(formula))), max_states)
    if _unbeatable(best):
        return best
    for candidate in (_recurrence(formula, kind, tgba_of, max_states),
                      _with_recurrences(formula, kind, tgba_of, max_states, best)):
        if candidate is not None and better(candidate, best):
            best = candidate
    return best


def _wdba_limit(tgba: Automaton, max_states: int) -> int:
    return min(max_states, WDBA_MAX_STATES, WDBA_FACTOR * tgba.num_states + WDBA_FACTOR)


def _wdba_holds(
    candidate: Automaton, tgba: Automaton, negation: Callable[[], Automaton]
) -> bool:
    """Does the WDBA ``candidate`` accept exactly ``L(tgba)``, whose complement
    ``negation()`` accepts?  A word round a cycle first, then both inclusions."""
    if refuted_by_cycles(candidate, tgba) or not included(tgba, candidate):
        return False
    return included(candidate, negation(), disjoint=True)


def _recurrence(
    formula: Formula,
    kind: Literal["tgba", "ba"],
    tgba_of: Callable[[Formula], Automaton],
    max_states: int,
) -> Automaton | None:
    """The automaton of ``G F ψ`` restarted from the minimal WDBA of ``F ψ``, or from
    the tableau's automaton of ``F ψ`` when that is terminal and gives fewer states
    (:mod:`ltlkit.translation.recurrence`), when ``formula`` has that shape and
    ``F ψ`` is a guarantee property; else ``None``."""
    goal = recurrence_goal(formula)
    if goal is None:
        return None
    goal_tgba = tgba_of(goal)
    obligation = is_syntactic_obligation(goal)
    dfa = minimize_wdba(goal_tgba, _wdba_limit(goal_tgba, max_states), refute=not obligation)
    if dfa is None or not is_terminal(dfa):
        return None
    if not obligation and not _wdba_holds(dfa, goal_tgba, lambda: tgba_of(nnf(Not(goal)))):
        return None
    found: Automaton | None = None
    for terminal in (dfa, goal_tgba) if is_terminal(goal_tgba) else (dfa,):
        if kind == "ba":
            aut = _reduce_ba(restarted(terminal, state_based=True))
        else:
            aut = iterated_simulations(reduce_automaton(restarted(terminal, state_based=False)))
        if found is None or better(aut, found):
            found = aut
    return found


def _with_recurrences(
    formula: Formula,
    kind: Literal["tgba", "ba"],
    tgba_of: Callable[[Formula], Automaton],
    max_states: int,
    best: Automaton,
) -> Automaton | None:
    """A conjunction with conjuncts ``G F ψ`` (``F ψ`` a guarantee) as the product of
    their restarted automata (:func:`_recurrence`) and the TGBA of the other
    conjuncts, reduced (Spot's ``ltl-split`` does the same); else ``None``, and
    also when the product could pass :data:`PRODUCT_FACTOR` times the states of
    ``best`` (the automaton it has to beat)."""
    if formula.op is not Op.AND:
        return None
    parts: list[Automaton] = []
    rest: list[Formula] = []
    for c in formula.args:
        part = _recurrence(c, "tgba", tgba_of, max_states)
        if part is None:
            rest.append(c)
        else:
            parts.append(part)
    if not parts:
        return None
    if rest:
        parts.append(iterated_simulations(tgba_of(And(*rest))))
    limit = min(max_states, PRODUCT_FACTOR * (best.num_states + 1))
    if prod(p.num_states for p in parts) > limit:
        return None
    whole = parts[0]
    try:
        for part in parts[1:]:
            whole = iterated_simulations(reduce_automaton(product(whole, part,
                                                                  max_states=limit)))
    except LimitError:
        return None
    return smallest_degeneralization(whole, _reduce_ba) if kind == "ba" else whole


def _from_tableau(
    nnf_formula: Formula,
    tgba: Automaton,
    kind: Literal["tgba", "ba"],
    negation: Callable[[], Automaton],
    max_states: int,
) -> Automaton:
    """The automaton to return for ``nnf_formula`` (whose reduced TGBA is ``tgba``);
    ``negation()`` builds a TGBA of its negation, only when a check needs it."""
    if kind == "ba":
        best = smallest_degeneralization(tgba, _reduce_ba)
    else:
        best = tgba
        renumbered = renumber_sets_per_scc(tgba)
        if renumbered is not tgba:
            renumbered = iterated_simulations(reduce_automaton(renumbered))
            if not better(tgba, renumbered):
                best = renumbered
    if _unbeatable(best):
        return best
    if tgba.num_sets >= 2:  # a one-set degeneralisation is sometimes smaller
        tba = _smallest_tba(tgba)
        if kind == "tgba":
            if better(tba, best):
                best = tba
        elif tba.num_states < tgba.num_states:  # its BA may be smaller too
            via_tba = _reduce_ba(degeneralize(tba))
            if better(via_tba, best):
                best = via_tba
    if kind == "tgba":
        if tgba.num_sets >= 1:
            via_ba = _as_tgba(_reduce_ba(degeneralize(tgba)))
            if better(via_ba, best):
                best = via_ba
    else:  # the BA read as a TGBA is sometimes smaller, and its BA then too
        back = _as_tgba(best)
        if back.num_states < best.num_states:
            again = _reduce_ba(degeneralize(back))
            if better(again, best):
                best = again
    limit = _wdba_limit(tgba, max_states)
    # A syntactic obligation's candidate is exact; any other is refuted as early as
    # a cycle of the subset construction can (the same result: a refuted candidate
    # fails the checks below).
    obligation = is_syntactic_obligation(nnf_formula)
    candidate = minimize_wdba(tgba, max_states=limit, refute=not obligation)
    if candidate is None:
        return best
    if kind == "tgba":
        shaped = reduce_automaton(candidate)
    else:
        shaped = _reduce_ba(degeneralize(candidate))
    if not better(shaped, best):
        return best
    if obligation:
        return shaped  # the subset construction is exact (Dax et al.), no check needed
    return shaped if _wdba_holds(candidate, tgba, negation) else best
