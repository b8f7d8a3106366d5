"""What the decomposition checker found, as a value with its text and JSON forms.

Two readings of the projections (``docs/decomposition.md``): the *observer*
(determinised) P_i, on which DC4 holds trivially and ``decomposable`` is
DC1 ∧ DC2 ∧ DC3 ∧ marking, and the *nondeterministic* ε-closure projection of
Karimadini & Lin, which adds DC4.  Each reading has its direct check (A_S against
the composition of that reading's projections, by bisimulation).  The report
holds both; ``projection`` says which one is the headline verdict.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

from ltlkit.automata.automaton import Automaton
from ltlkit.automata.bisimulation_game import BisimulationResult
from ltlkit.decomposition.conditions import Condition

__all__ = ["Projection", "Subtask", "DecompositionReport", "PROJECTIONS"]

Projection = Literal["observer", "nondeterministic"]
PROJECTIONS: tuple[Projection, ...] = ("observer", "nondeterministic")


def _transitions(aut: Automaton) -> int:
    return sum(e.label.bit_count() for e in aut.edges)  # type: ignore[union-attr, misc]


@dataclass(frozen=True)
class Subtask:
    """A robot's subtask: the minimised observer projection P_i of A_S onto E_i."""

    agent: str
    events: tuple[str, ...]
    automaton: Automaton

    @property
    def states(self) -> int:
        return self.automaton.num_states

    @property
    def transitions(self) -> int:
        return _transitions(self.automaton)


@dataclass(frozen=True)
class DecompositionReport:
    """Everything :func:`~ltlkit.decomposition.decompose` found.

    ``conditions`` are DC1..DC4, DC4 as checked on the ε-closure projections;
    ``observer_check`` / ``nondeterministic_check`` are the direct checks of the
    two readings; ``composition`` is P_1 ‖ … ‖ P_n of the observer subtasks.
    """

    task: Automaton
    conditions: tuple[Condition, ...]
    marking: Condition
    observer_check: BisimulationResult
    nondeterministic_check: BisimulationResult | None  # None: not decided (a limit)
    subtasks: tuple[Subtask, ...]
    composition: Automaton
    projection: Projection = "observer"
    notes: tuple[str, ...] = field(default=())

    def condition(self, name: str) -> Condition:
        return next(c for c in self.conditions if c.name == name)

    @property
    def decomposable_observer(self) -> bool:
        """DC1 ∧ DC2 ∧ DC3 ∧ marking: DC4 holds trivially on determinised projections."""
        return bool(self.marking.holds) and all(
            c.holds is True for c in self.conditions if c.name != "DC4"
        )

    @property
    def decomposable_nondeterministic(self) -> bool | None:
        """DC1 ∧ … ∧ DC4 ∧ marking, DC4 on the ε-closure projections (None: not decided)."""
        dc4 = self.condition("DC4").holds
        if not self.decomposable_observer:
            return False
        return dc4

    @property
    def decomposable(self) -> bool:
        """The verdict of the chosen reading (``projection``).  The checker always
        decides the reading it was asked for (or raises a LimitError)."""
        if self.projection == "observer":
            return self.decomposable_observer
        return bool(self.decomposable_nondeterministic)

    @property
    def direct(self) -> BisimulationResult:
        """The direct check of the chosen reading."""
        if self.projection == "observer" or self.nondeterministic_check is None:
            return self.observer_check
        return self.nondeterministic_check

    # The two direct verdicts under their historical names.
    @property
    def bisimilar(self) -> bool | None:
        """A_S ≅ ‖ of the ε-closure projections' quotients (nondeterministic reading;
        None when not decided)."""
        return None if self.nondeterministic_check is None else self.nondeterministic_check.holds

    @property
    def bisimilar_determinized(self) -> bool:
        """A_S ≅ ‖ of the determinised, minimised projections (observer reading)."""
        return self.observer_check.holds

    def to_json(self) -> dict[str, Any]:
        """The report as plain data (the ``--format json`` schema)."""

        def check(result: BisimulationResult | None) -> dict[str, Any] | None:
            if result is None:
                return None
            return {
                "bisimilar": result.holds,
                "distinguishing_string": None if result.distinguishing is None
                else list(result.distinguishing),
                "distinguishing_states": None if result.states is None else list(result.states),
            }

        direct = check(self.direct)
        assert direct is not None
        return {
            "decomposable": self.decomposable,
            "projection": self.projection,
            "decomposable_observer": self.decomposable_observer,
            "decomposable_nondeterministic": self.decomposable_nondeterministic,
            "bisimilar": self.bisimilar,
            "bisimilar_determinized": self.bisimilar_determinized,
            "direct_check": direct,
            "observer_check": check(self.observer_check),
            "nondeterministic_check": check(self.nondeterministic_check),
            "conditions": {
                c.name: {
                    "holds": c.holds,
                    "witness": c.witness.to_json() if c.witness else None,
                    "note": c.note,
                }
                for c in self.conditions
            },
            "marking": {
                "holds": self.marking.holds,
                "witness": self.marking.witness.to_json() if self.marking.witness else None,
            },
            "distinguishing_string": direct["distinguishing_string"],
            "distinguishing_states": direct["distinguishing_states"],
            "task": {
                "states": self.task.num_states,
                "transitions": _transitions(self.task),
                "events": list(self.task.alphabet.names),
            },
            "subtasks": [
                {"agent": s.agent, "events": list(s.events), "states": s.states,
                 "transitions": s.transitions}
                for s in self.subtasks
            ],
            "composition": {
                "states": self.composition.num_states,
                "transitions": _transitions(self.composition),
            },
            "notes": list(self.notes),
        }

    def _dc4_line(self) -> str:
        dc4 = self.condition("DC4")
        if self.projection == "nondeterministic":
            return dc4.text()
        if dc4.holds is None:
            on_eps = f"not decided ({dc4.note})"
        elif dc4.holds:
            on_eps = "holds"
        else:
            on_eps = "FAILS: " + (dc4.witness.text() if dc4.witness else "")
        return f"DC4: holds (trivially, on the determinised P_i); on the ε-closure projection: " \
               f"{on_eps}"

    def text(self) -> str:
        """The report for people, one fact a line."""
        verdict = "decomposable" if self.decomposable else "NOT decomposable"
        n = len(self.subtasks)
        lines = [
            f"{self.task.name or 'task'}: {verdict} "
            f"({self.task.num_states} states, {len(self.task.alphabet.names)} events, "
            f"{n} agents; {self.projection} projections)"
        ]
        for c in self.conditions:
            lines.append("  " + (self._dc4_line() if c.name == "DC4" else c.text()))
        lines.append("  " + self.marking.text())
        result = self.direct
        if result.holds:
            lines.append(f"  direct check: A_S ≅ P_1 ‖ … ‖ P_{n} (bisimilar)")
        else:
            string = " ".join(result.distinguishing or ()) or "ε"
            where = ""
            if result.states:
                where = f" (separates A_S state {result.states[0]} from "
                where += f"composition state {result.states[1]})"
            lines.append(f"  direct check: NOT bisimilar; distinguishing string: {string}{where}")
        other: Projection = "nondeterministic" if self.projection == "observer" else "observer"
        other_verdict = (self.decomposable_nondeterministic if other == "nondeterministic"
                         else self.decomposable_observer)
        other_text = {True: "decomposable", False: "NOT decomposable",
                      None: "not decided (see DC4)"}[other_verdict]
        lines.append(f"  {other} reading: {other_text}")
        for s in self.subtasks:
            lines.append(
                f"  subtask {s.agent}: {s.states} states, {s.transitions} transitions over "
                f"{len(s.events)} events"
            )
        lines += [f"  note: {x}" for x in self.notes]
        return "\n".join(lines)
