"""Formula rewriting by language containment, decided with the translator itself.

Syntactic implication (:mod:`ltlkit.ltl.implication_rules`) misses implications such as
``G p1 R X p1 -> G F p1`` or the validity of ``(X a U b) | !X(a U (a & b))``.  Spot's
simplifier checks them on automata (its "containment checks", Duret-Lutz,
*Manipulating LTL formulas using Spot 1.0*, ATVA 2013, after Somenzi & Bloem, CAV
2000): ``f -> g`` holds iff the automaton of ``f & !g`` is empty.  Here, bottom-up
over the formula, on subformulas of at most :data:`MAX_SIZE` nodes:

* a subformula headed by a temporal operator that is valid is ``true``, one that
  is unsatisfiable is ``false`` (``F(p | G !p)`` is ``true``, ``G(p & F !p)`` is
  ``false``);
* an ``&`` with two temporal operands or more that is unsatisfiable is ``false``, an
  ``|`` whose negation is unsatisfiable is ``true``;
* an operand of ``|`` that implies the others' disjunction is dropped, and so is an
  operand of ``&`` that the others' conjunction implies (Spot's rule for n-ary
  operators: ``XXX((G p1 R X p1) | X G(F p1 U p1))`` is ``G F p1``);
* the rules of :func:`ltlkit.ltl.implication_rules.binary_by` for ``U``, ``W``, ``R``
  and ``M`` (``a U b = b`` when ``a -> b``, ...), with implication decided here;
* Spot's stronger checks: ``a U b = b`` when ``a U b -> b`` (also ``W``), ``a R b =
  b`` when ``b -> a R b`` (also ``M``), ``F a = a`` when ``F a -> a`` and ``G a = a``
  when ``a -> G a``.

Each check first looks at a few fixed words (:class:`Probe`: a word that satisfies
``f & !g`` shows ``f -> g`` false at once; their verdicts on each subformula are kept,
so that a check costs a few bit operations), and only then translates it
(:func:`ltlkit.translation.translator.unsatisfiable_over`; no recursion into this
module), over the alphabet of the formula being translated, so implications true of
single events count under the event alphabet.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache

from ltlkit.automata.alphabet import Alphabet
from ltlkit.ltl.formula import FALSE, TRUE, And, Formula, Op, Or, rebuild
from ltlkit.ltl.implication_rules import binary_by
from ltlkit.ltl.nnf import negation_nnf
from ltlkit.ltl.semantics import Lasso
from ltlkit.ltl.word_bundle import WordBundle

__all__ = [
    "simplify_by_containment",
    "probe_words",
    "Probe",
    "MAX_SIZE",
    "CHECK_MAX_STATES",
    "PROBE_WORDS",
]

#: Largest subformula (in nodes) that a containment check is tried on (45 before
#: 2026-12-24: the same automata on the random sets of bench/translate.py; on 3,000
#: larger random formulas of bench/spot_crosscheck.py 3 TGBAs smaller by 104 states in
#: all, none larger, 120 the same as 80, no time told apart from the noise).
MAX_SIZE = 80
#: Largest automaton built to decide one check (500 before 2026-12-24: the same automata
#: on the random sets of bench/ and of docs/translator.md, with 100 as well; 64 loses 13
#: TGBA states on one of them).
CHECK_MAX_STATES = 128

#: The temporal operators whose subformulas are checked for validity and unsatisfiability.
_TEMPORAL = frozenset((Op.X, Op.F, Op.G, Op.U, Op.W, Op.R, Op.M))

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


class Probe:
    """The probe words' verdicts on formulas: ``probe(g)`` is nonzero iff ``g`` holds at
    some position of one of the words of :func:`probe_words` (the word's suffix from
    there is a model), and ``probe(g) & ~probe(h)`` iff ``g & !h`` does (verdicts at
    every position, evaluated all at once by
    :class:`~ltlkit.ltl.word_bundle.WordBundle` and kept)."""

    def __init__(self, sigma: Alphabet) -> None:
        self._bundle = WordBundle(probe_words(sigma), sigma)

    def __call__(self, g: Formula) -> int:
        return self._bundle.values(g)


def simplify_by_containment(
    f: Formula, empty: Callable[[Formula], bool], probe: Probe | None = None
) -> Formula:
    """``f`` (in NNF) with the rewritings of this module applied bottom-up.

    ``empty(g)`` must decide whether the NNF formula ``g`` is unsatisfiable over
    the alphabet of the translation (the translator passes its own automata);
    it may answer False when it cannot tell.  ``probe``, over the same alphabet,
    answers first where one of its words is a model.
    """
    memo: dict[Formula, bool] = {}

    def unsat(g: Formula) -> bool:
        found = memo.get(g)
        if found is None:
            found = memo[g] = not (probe is not None and probe(g)) and empty(g)
        return found

    def walk(g: Formula) -> Formula:
        if g.is_boolean or not g.args:
            return g
        return at_top(rebuild(g, (walk(a) for a in g.args)))

    def at_top(g: Formula) -> Formula:
        """The rewritings at ``g``, whose operands are rewritten already (so is what
        a rewriting of ``g`` keeps of them)."""
        if g.size > MAX_SIZE:
            return g
        if g.op in _TEMPORAL:
            # F(p | G!p) is valid: Spot sees it as F p | F G !p, whose operands it checks
            if unsat(negation_nnf(g)):
                return TRUE
            if unsat(g):
                return FALSE
        if g.op in (Op.U, Op.W, Op.R, Op.M):
            new = binary_by(g, implies)
            if new is None and absorbed_by_right(g):
                new = g.args[1]
            return g if new is None else at_top(new)
        if g.op is Op.F or g.op is Op.G:
            a = g.args[0]  # (a Boolean a holds so only when it is constant over sigma)
            if not a.is_boolean and (implies(g, a) if g.op is Op.F else implies(a, g)):
                return a  # F a = a when F a -> a, G a = a when a -> G a
        if g.op not in (Op.AND, Op.OR):
            return g
        if sum(not a.is_boolean for a in g.args) < 2:
            return g  # one temporal operand: left to the rules of ltlkit.ltl.implication_rules
        if g.op is Op.AND and unsat(g):
            return FALSE
        if g.op is Op.OR and unsat(negation_nnf(g)):
            return TRUE
        return drop_implied(g)

    def implies(a: Formula, b: Formula) -> bool:
        if probe is not None and probe(a) & ~probe(b):
            return False  # a probe word satisfies a & !b
        return unsat(And(a, negation_nnf(b)))

    def absorbed_by_right(g: Formula) -> bool:
        """``a U b = b`` when ``a U b -> b`` (also ``W``); ``a R b = b`` when ``b -> a R
        b`` (also ``M``): Spot's stronger containment checks."""
        b = g.args[1]
        return implies(g, b) if g.op in (Op.U, Op.W) else implies(b, g)

    def drop_implied(g: Formula) -> Formula:
        join = Or if g.op is Op.OR else And
        # The largest operands first: of two equivalent ones, the smaller stays
        # (Spot's rule: f & g = f when f <-> g and f is the smaller).
        order = sorted(range(len(g.args)), key=lambda i: -g.args[i].size)
        for i in order:
            a = g.args[i]
            rest = join(*(b for j, b in enumerate(g.args) if j != i))
            # a | rest = rest when a -> rest; a & rest = rest when rest -> a
            if implies(a, rest) if g.op is Op.OR else implies(rest, a):
                return at_top(rest)
        return g

    return walk(f)

