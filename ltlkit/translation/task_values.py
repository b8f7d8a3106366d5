"""The result and the error of the task-automaton construction (``docs/task-automata.md``)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton
from ltlkit.errors import AutomatonError, LtlkitError
from ltlkit.ltl.formula import Formula
from ltlkit.ltl.semantics import Lasso

__all__ = ["TaskKind", "MAX_CANDIDATE_STATES", "TaskAutomaton", "NoDeterministicAutomatonError"]

TaskKind = Literal["co-safe", "deterministic-büchi"]

#: Default bound on the states of a deterministic Büchi candidate before it is given up.
MAX_CANDIDATE_STATES = 4096


@dataclass(frozen=True, kw_only=True)
class TaskAutomaton:
    """A deterministic task automaton A_S over events and how it was obtained.

    Attributes
    ----------
    formula:
        The formula it stands for.
    automaton:
        ``kind == "co-safe"``: a finite-word automaton (marked state = task done),
        the trimmed minimal DFA of the formula's good prefixes; an undefined
        transition means the task can no longer be done.
        ``kind == "deterministic-büchi"``: an ω-automaton with one acceptance set on
        states, proven to accept exactly the models of the formula.
    kind:
        ``"co-safe"`` or ``"deterministic-büchi"``.
    construction:
        How the automaton was built: ``"good prefixes"``, ``"translation"``,
        ``"product of parts"``, ``"breakpoint"`` or ``"subset"``.
    explanation:
        A paragraph for people: the kind, why, the size, and what was proven.
    """

    formula: Formula
    automaton: Automaton
    kind: TaskKind
    construction: str
    explanation: str

    def __post_init__(self) -> None:
        aut = self.automaton
        if not isinstance(aut.alphabet, Events):
            raise AutomatonError("a task automaton is over events")
        if not aut.is_deterministic:
            raise AutomatonError("a task automaton must be deterministic")
        if self.kind == "co-safe" and aut.semantics != "finite":
            raise AutomatonError("a co-safe task automaton has finite-word semantics")
        if self.kind == "deterministic-büchi" and not (
            aut.semantics == "omega" and aut.num_sets == 1 and aut.is_state_based
        ):
            raise AutomatonError("a deterministic Büchi task automaton has one set, on states")
        if self.kind not in ("co-safe", "deterministic-büchi"):
            raise AutomatonError(f"unknown task automaton kind {self.kind!r}")

    @property
    def events(self) -> tuple[str, ...]:
        """The events of the automaton's alphabet."""
        return self.automaton.alphabet.names

    def as_event_automaton(self) -> Automaton:
        """The automaton with finite-word semantics, for the algebra and the checker.

        A co-safe task's automaton already is one.  A deterministic Büchi task's
        accepting states are read as marked states: the transition structure is
        the task's, but Büchi acceptance ("visited infinitely often") becomes
        marking ("ends there"), which is sound only in the marked-state reading
        (``docs/decomposition.md``, "What is true", item 4).
        """
        aut = self.automaton
        if aut.semantics == "finite":
            return aut
        return aut.replace(semantics="finite", num_sets=0)


class NoDeterministicAutomatonError(LtlkitError):
    """No deterministic automaton could be built and proven equal to the formula.

    ``counterexample`` is a model of the formula without a good prefix (why the
    formula is not co-safe); ``failures`` lists, per candidate construction tried,
    a word on which it was refuted (or ``None`` when it grew too large).
    """

    def __init__(
        self,
        message: str,
        *,
        counterexample: Lasso | None,
        failures: Sequence[tuple[str, Lasso | None]],
    ) -> None:
        super().__init__(message)
        self.counterexample = counterexample
        self.failures = tuple(failures)
