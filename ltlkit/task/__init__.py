"""The task automaton A_S of a formula: deterministic, over events (``docs/task-automata.md``).

This package only re-exports: the values (:mod:`~ltlkit.task.values`), co-safe
formulas and their good prefixes (:mod:`~ltlkit.task.cosafe`), deterministic
Büchi candidates (:mod:`~ltlkit.task.candidates`) and the construction that
proves one (:mod:`~ltlkit.task.build`).
"""

from ltlkit.task.build import task_automaton
from ltlkit.task.cosafe import co_safety_counterexample, good_prefixes
from ltlkit.task.values import (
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
