"""Co-safe formulas: the DFA of good prefixes and the co-safety test (``docs/task-automata.md``).

Kupferman & Vardi, "Model checking of safety properties", FMSD 19(3), 2001.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton, Edge, renumber
from ltlkit.automata.compose import product
from ltlkit.automata.determinize import determinize
from ltlkit.automata.emptiness import accepting_lasso, is_empty
from ltlkit.automata.minimize import minimize
from ltlkit.automata.trim import reachable_part, useful_part
from ltlkit.errors import LtlkitError
from ltlkit.ltl.formula import Formula, Not
from ltlkit.ltl.parser import parse
from ltlkit.ltl.printer import to_spot
from ltlkit.ltl.semantics import Lasso
from ltlkit.translation.translator import translate

__all__ = [
    "good_prefixes",
    "co_safety_counterexample",
    "translated",
    "complete_dfa",
    "good_prefix_dfa",
    "never_marked",
    "checked_formula",
    "name_dfa_states",
]


# Alphabet ---------------------------------------------------------------------------


def _alphabet(f: Formula, events: Sequence[str]) -> Events:
    if isinstance(events, str):
        raise LtlkitError("the events must be a sequence of event names, not one string")
    names = tuple(events)
    if not names:
        raise LtlkitError("a task automaton needs at least one event")
    twice = sorted({e for e in names if names.count(e) > 1})
    if twice:
        raise LtlkitError(f"events listed more than once: {', '.join(map(repr, twice))}")
    missing = [a for a in f.atoms() if a not in names]
    if missing:
        raise LtlkitError(
            f"the formula {to_spot(f)} names {', '.join(map(repr, missing))}, which "
            f"{'is' if len(missing) == 1 else 'are'} not among the events {list(names)}"
        )
    return Events(names)


def translated(f: Formula, sigma: Events, kind: Literal["tgba", "ba"]) -> Automaton:
    return translate(f, alphabet="events", kind=kind, events=sigma.names)


# Finite words: good prefixes --------------------------------------------------------


def complete_dfa(dfa: Automaton) -> Automaton:
    """``dfa`` with a new unmarked sink for the missing transitions (unchanged if complete)."""
    if dfa.is_complete:
        return dfa
    sink = dfa.num_states
    sigma = dfa.alphabet
    missing: list[Edge] = []
    for q in range(dfa.num_states):
        rest = sigma.negate(sigma.disj_all(e.label for e in dfa.out[q]))
        if not sigma.is_false(rest):
            missing.append(Edge(q, rest, sink))
    missing.append(Edge(sink, sigma.true, sink))
    names = dfa.state_names + ("sink",) if dfa.state_names is not None else None
    return dfa.replace(
        num_states=sink + 1,
        initial=dfa.initial or (sink,),
        edges=dfa.edges + tuple(missing),
        state_marks=dfa.state_marks + (0,),
        state_names=names,
    )


def good_prefix_dfa(negation: Automaton) -> Automaton:
    """The minimal complete DFA of the good prefixes of φ, from a Büchi automaton of ¬φ.

    Complete, so that a word no extension of which is good still has a run (in the
    rejecting sink, which :func:`trim` removes from A_S).
    """
    useful = useful_part(negation)
    mark = 0 if is_empty(useful) else 1
    prefixes = Automaton(
        alphabet=useful.alphabet,
        num_states=useful.num_states,
        initial=useful.initial,
        edges=tuple(Edge(e.src, e.label, e.dst) for e in useful.edges),
        state_marks=(mark,) * useful.num_states,
        semantics="finite",
    )
    complete = complete_dfa(determinize(prefixes))
    flipped = complete.replace(state_marks=tuple(1 - (m & 1) for m in complete.state_marks))
    return complete_dfa(minimize(flipped))


def never_marked(dfa: Automaton) -> Automaton:
    """The ω-automaton of the infinite runs of ``dfa`` that never visit a marked state."""
    keep = [q for q in range(dfa.num_states) if not dfa.state_marks[q] & 1]
    part = renumber(dfa, keep)
    return part.replace(semantics="omega", num_sets=0, state_marks=(0,) * part.num_states)


def checked_formula(formula: Formula | str, events: Sequence[str]) -> tuple[Formula, Events]:
    f = parse(formula) if isinstance(formula, str) else formula
    return f, _alphabet(f, events)


def good_prefixes(formula: Formula | str, events: Sequence[str]) -> Automaton:
    """The minimal complete DFA (finite semantics) of the good prefixes of ``formula``.

    A finite word over ``events`` is a good prefix when every infinite extension of
    it satisfies the formula (Kupferman & Vardi 2001).  Good prefixes are closed
    under extension, so the DFA has at most one marked state, an accepting sink.
    """
    f, sigma = checked_formula(formula, events)
    return good_prefix_dfa(translated(Not(f), sigma, "ba"))


def co_safety_counterexample(formula: Formula | str, events: Sequence[str]) -> Lasso | None:
    """A model of ``formula`` none of whose prefixes is good, or ``None`` iff it is co-safe.

    Decided as the emptiness of ``B(φ) × G|unmarked`` (see the module doc).

    >>> co_safety_counterexample("F(a & Fb)", ["a", "b"]) is None
    True
    >>> co_safety_counterexample("GFa", ["a", "b"]).text(Events(("a", "b")))
    '(a)^ω'
    """
    f, sigma = checked_formula(formula, events)
    good = good_prefix_dfa(translated(Not(f), sigma, "ba"))
    return accepting_lasso(product(translated(f, sigma, "tgba"), never_marked(good)))


def name_dfa_states(dfa: Automaton) -> Automaton:
    """States in BFS order named ``q0, q1, …``; the marked sink of a good-prefix DFA ``done``."""
    dfa = reachable_part(dfa)
    names = tuple("done" if m & 1 else f"q{q}" for q, m in enumerate(dfa.state_marks))
    return dfa.replace(state_names=names)
