"""Formula rewriting by language containment, decided with the translator itself.

Syntactic implication (:mod:`ltlkit.ltl.implication_rules`) misses implications such as the
validity of ``(X a U b) | !X(a U (a & b))``.  Spot's simplifier checks them on
automata (its "containment checks", Duret-Lutz, *Manipulating LTL formulas
using Spot 1.0*, ATVA 2013, after Somenzi & Bloem, CAV 2000): ``f -> g`` holds
iff the automaton of ``f & !g`` is empty.  Here, bottom-up over the formula, on
the ``&`` and ``|`` with at least two temporal operands,

an ``|`` whose negation is unsatisfiable is ``true`` and an ``&`` that is
unsatisfiable is ``false`` (pairwise implications between operands were tried
as well and gained nothing on the benchmark families, at twice the cost).

Each check first evaluates the formula on a few fixed words (a model found is
the answer), and only then translates it
(:func:`ltlkit.translation.translator.unsatisfiable_over`; no recursion into this module), over
the alphabet of the formula being translated, so implications true of single events
count under the event alphabet.  Subformulas larger than :data:`MAX_SIZE` nodes
are not checked.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache

from ltlkit.automata.alphabet import Alphabet
from ltlkit.ltl.formula import FALSE, TRUE, Formula, Op, rebuild
from ltlkit.ltl.nnf import negation_nnf
from ltlkit.ltl.semantics import Lasso

__all__ = [
    "simplify_by_containment",
    "probe_words",
    "MAX_SIZE",
    "CHECK_MAX_STATES",
    "PROBE_WORDS",
]

#: Largest subformula (in nodes) that a containment check is tried on.
MAX_SIZE = 20
#: Largest automaton built to decide one check.
CHECK_MAX_STATES = 500

#: Words tried on a formula before its automaton is built: one that satisfies it shows
#: it satisfiable (717 of the 720 satisfiable checks on the random formulas of bench/).
PROBE_WORDS = 32


def probe_words(sigma: Alphabet, count: int = PROBE_WORDS) -> list[Lasso]:
    """Up to ``count`` distinct fixed lasso words over ``sigma``: first each of the
    first letters repeated forever, then prefixes of up to 2 letters and cycles of up
    to 3 drawn by a linear congruential sequence (the same words on every run)."""
    return list(_probe_words(sigma.num_letters, count))


@lru_cache(maxsize=16)
def _probe_words(letters: int, count: int) -> tuple[Lasso, ...]:
    words = dict.fromkeys(Lasso((), (a,)) for a in range(min(letters, count // 2)))
    state = 1

    def draw(bound: int) -> int:
        nonlocal state
        state = (state * 1103515245 + 12345) % (1 << 31)
        return (state >> 16) % bound

    for _ in range(8 * count):
        if len(words) >= count:
            break
        prefix = tuple(draw(letters) for _ in range(draw(3)))
        cycle = tuple(draw(letters) for _ in range(1 + draw(3)))
        words[Lasso(prefix, cycle)] = None
    return tuple(words)


def simplify_by_containment(f: Formula, empty: Callable[[Formula], bool]) -> Formula:
    """``f`` (in NNF) with the rewritings of this module applied bottom-up.

    ``empty(g)`` must decide whether the NNF formula ``g`` is unsatisfiable over
    the alphabet of the translation (the translator passes its own automata);
    it may answer False when it cannot tell.
    """
    memo: dict[Formula, bool] = {}

    def unsat(g: Formula) -> bool:
        found = memo.get(g)
        if found is None:
            found = memo[g] = empty(g)
        return found

    def walk(g: Formula) -> Formula:
        if g.is_boolean or not g.args:
            return g
        g = rebuild(g, (walk(a) for a in g.args))
        if g.op not in (Op.AND, Op.OR) or g.size > MAX_SIZE:
            return g
        if sum(not a.is_boolean for a in g.args) < 2:
            return g  # one temporal operand: left to the rules of ltlkit.ltl.implication_rules
        if g.op is Op.AND and unsat(g):
            return FALSE
        if g.op is Op.OR and unsat(negation_nnf(g)):
            return TRUE
        return g

    return walk(f)

