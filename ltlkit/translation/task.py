"""The task automaton A_S of a formula: deterministic, over events (``docs/task-automata.md``).

This package only re-exports: the values (:mod:`~ltlkit.translation.task_values`), co-safe
formulas and their good prefixes (:mod:`~ltlkit.translation.cosafe`), deterministic
Büchi candidates (:mod:`~ltlkit.translation.candidates`) and the construction that
proves one (:mod:`~ltlkit.translation.task_build`).
"""

from ltlkit.translation.cosafe import co_safety_counterexample, good_prefixes
from ltlkit.translation.task_build import task_automaton
from ltlkit.translation.task_values import (
    MAX_CANDIDATE_STATES,
    NoDeterministicAutomatonError,
    TaskAutomaton,
    TaskKind,
)

__all__ = [
    "TaskKind",
    "TaskAutomaton",
    "NoDeterministicAutomatonError",
    "task_automaton",
    "good_prefixes",
    "co_safety_counterexample",
    "MAX_CANDIDATE_STATES",
]
