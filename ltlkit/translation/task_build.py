"""The task automaton A_S of a formula: deterministic, over events.

:func:`task_automaton` turns an LTL formula into the deterministic automaton that
the decomposition checker works on (``docs/task-automata.md``):

* a **co-safe** formula, one whose every model has a finite *good prefix* (a prefix
  all of whose extensions satisfy it), gives the minimal DFA of its good prefixes,
  trimmed; a marked state means "task done" (Kupferman & Vardi 2001);
* any other formula gives a **deterministic Büchi automaton** (state-based, one
  set) when one of a few cheap constructions yields a candidate that is *proven*
  equal to the formula by two emptiness checks (:func:`ltlkit.automata.emptiness.is_empty`):
  ``L(D) ∩ L(¬φ) = ∅`` and ``L(φ) ∩ L(co-D) = ∅``;
* otherwise a :class:`NoDeterministicAutomatonError` says so, and the spec file
  may give A_S explicitly.

Co-safety is decided semantically, not syntactically.  Let ``B`` be a Büchi
automaton of ``¬φ`` reduced to its useful states (each reaches an accepting
cycle).  Read as an NFA with every state accepting, ``B`` accepts exactly the
finite prefixes of words of ``L(¬φ)``; determinised and complemented it is the
DFA ``G`` of the good prefixes of ``φ``.  Then ``φ`` is co-safe iff
``L(φ) = L(G)·Σ^ω``, that is iff no word of ``L(φ)`` keeps ``G`` out of its marked
states forever: the emptiness of ``B(φ) × G|unmarked``.  When it is not empty,
its lasso is a model of ``φ`` that no finite prefix guarantees.

References
----------
O. Kupferman and M. Y. Vardi, "Model checking of safety properties", Formal
Methods in System Design 19(3), 2001 (good and bad prefixes, co-safety).
Z. Manna and A. Pnueli, "A hierarchy of temporal properties", PODC 1990 (the
recurrence class: properties with a deterministic Büchi automaton).
S. Miyano and T. Hayashi, "Alternating finite automata on ω-words", TCS 32, 1984
(the breakpoint construction).
"""

from __future__ import annotations

from collections.abc import Sequence

from ltlkit.automata.automaton import Automaton
from ltlkit.automata.compose import product
from ltlkit.automata.emptiness import accepting_lasso, complement_deterministic
from ltlkit.automata.trim import trim
from ltlkit.ltl.formula import Formula, Not
from ltlkit.ltl.printer import to_spot
from ltlkit.ltl.semantics import Lasso
from ltlkit.translation.candidates import TooLarge, as_dba, candidates
from ltlkit.translation.cosafe import (
    checked_formula,
    good_prefix_dfa,
    name_dfa_states,
    never_marked,
    translated,
)
from ltlkit.translation.task_values import (
    MAX_CANDIDATE_STATES,
    NoDeterministicAutomatonError,
    TaskAutomaton,
)

__all__ = ["task_automaton"]


def _refute(d: Automaton, pos: Automaton, neg: Automaton) -> tuple[str, Lasso] | None:
    """A word on which the deterministic ``d`` and the formula disagree, or ``None``."""
    word = accepting_lasso(product(d, neg))
    if word is not None:
        return "accepts", word
    word = accepting_lasso(product(pos, complement_deterministic(d)))
    if word is not None:
        return "rejects", word
    return None


# The task automaton -----------------------------------------------------------------


def _plural(n: int, word: str) -> str:
    return f"{n} {word}{'' if n == 1 else 's'}"


def task_automaton(
    formula: Formula | str,
    events: Sequence[str],
    *,
    max_states: int = MAX_CANDIDATE_STATES,
) -> TaskAutomaton:
    """The deterministic task automaton A_S of ``formula`` over ``events``.

    Parameters
    ----------
    formula:
        An LTL formula (or its text) over some of the ``events``.
    events:
        The task's events, in order (the automaton's alphabet); a superset of the
        formula's atoms.  Exactly one event happens at each step.
    max_states:
        Give up a deterministic Büchi candidate construction beyond this many states.

    Returns
    -------
    TaskAutomaton
        Co-safe formulas: the trimmed minimal DFA of good prefixes (marked = done).
        Otherwise a deterministic Büchi automaton proven equal to the formula.

    Raises
    ------
    LtlkitError
        The formula names events outside ``events`` (the message names them), or
        ``events`` is empty or repeats a name.
    NoDeterministicAutomatonError
        No deterministic automaton was found (for instance for ``F G a``).

    Examples
    --------
    >>> t = task_automaton("F(a & Fb)", ["a", "b", "c"])
    >>> t.kind, t.automaton.num_states
    ('co-safe', 3)
    >>> task_automaton("G(Fa & Fb)", ["a", "b"]).kind
    'deterministic-büchi'
    """
    f, sigma = checked_formula(formula, events)
    text = to_spot(f)
    pos = translated(f, sigma, "tgba")
    neg = translated(Not(f), sigma, "ba")
    good = good_prefix_dfa(neg)
    witness = accepting_lasso(product(pos, never_marked(good)))
    if witness is None:
        dfa = name_dfa_states(trim(good))
        n = dfa.num_states
        if not dfa.accepting_states:
            why = "it is unsatisfiable, so the task can never be done"
        elif dfa.initial[0] in dfa.accepting_states:
            why = "every word satisfies it, so the task is done from the start"
        else:
            why = "every word that satisfies it has a finite good prefix"
        explanation = (
            f"{text} is co-safe: {why}. A_S is the minimal DFA of its good prefixes "
            f"(Kupferman & Vardi 2001), trimmed: {_plural(n, 'state')}, a marked state "
            "means the task is done, a missing transition that it can no longer be done."
        )
        return TaskAutomaton(formula=f, automaton=dfa.replace(name=text), kind="co-safe",
                             construction="good prefixes", explanation=explanation)
    not_cosafe = (
        f"{text} is not co-safe: {witness.text(sigma)} satisfies it, "
        "but none of its finite prefixes guarantees it"
    )
    failures: list[tuple[str, Lasso | None]] = []
    for how, build in candidates(f, sigma, pos, max_states):
        try:
            candidate = build()
        except TooLarge:
            failures.append((how, None))
            continue
        if candidate is None:
            continue
        dba = as_dba(candidate)
        refuted = _refute(dba, pos, neg)
        if refuted is not None:
            failures.append((how, refuted[1]))
            continue
        dba = dba.replace(name=text)
        explanation = (
            f"{not_cosafe}. A_S is a deterministic Büchi automaton ({how}), "
            f"{_plural(dba.num_states, 'state')}, proven equal to the formula: no word is "
            "accepted by it and violates the formula, and none satisfies the formula and "
            "is rejected by it (two emptiness checks)."
        )
        return TaskAutomaton(formula=f, automaton=dba, kind="deterministic-büchi",
                             construction=how, explanation=explanation)
    tried = "; ".join(
        f"the {how} candidate "
        + (f"disagrees with it on {w.text(sigma)}" if w is not None else "grew too large")
        for how, w in failures
    )
    raise NoDeterministicAutomatonError(
        f"no deterministic automaton was found for {text}; give A_S explicitly in the spec "
        f"file ([task.automaton]). ({not_cosafe}; {tried or 'no candidate could be built'}.)",
        counterexample=witness,
        failures=failures,
    )
