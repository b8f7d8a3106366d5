"""Typed witnesses of failed decomposition conditions (see ``docs/decomposition.md``).

One frozen dataclass per condition, holding what a person needs to follow the
failure on the diagrams: the state (its index in the trimmed A_S and its name),
the events, the string, the successors, the agent.  The text, the JSON and the
highlighting are derived from these fields; nothing dispatches on key names.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

__all__ = [
    "Witness",
    "ChoiceWitness",
    "OrderWitness",
    "InterleavingWitness",
    "LocalDeterminismWitness",
    "MarkingWitness",
]


def _string_text(string: tuple[str, ...]) -> str:
    return " ".join(map(repr, string)) or "ε"


@dataclass(frozen=True, kw_only=True)
class Witness:
    """What every witness has: the string that shows the failure and why it matters."""

    string: tuple[str, ...]
    why: str

    def events_involved(self) -> tuple[str, ...]:
        """The events the witness names, in order, each once (repair tries these first)."""
        return tuple(dict.fromkeys(self.string))

    def parts(self) -> list[str]:
        """The witness's facts for people, in reading order."""
        return [f"string {_string_text(self.string)}", self.why]

    def text(self) -> str:
        return "; ".join(self.parts())

    def to_json(self) -> dict[str, Any]:
        return {"string": list(self.string), "why": self.why}


@dataclass(frozen=True, kw_only=True)
class _AtState(Witness):
    """A witness located at one state of A_S, about a pair of events."""

    state: int
    state_name: str
    events: tuple[str, ...]

    def events_involved(self) -> tuple[str, ...]:
        return tuple(dict.fromkeys((*self.events, *self.string)))

    def parts(self) -> list[str]:
        head = [f"at state {self.state_name}", "events " + " and ".join(map(repr, self.events))]
        return head + super().parts()

    def to_json(self) -> dict[str, Any]:
        return {"state": self.state_name, "events": list(self.events)} | super().to_json()


@dataclass(frozen=True, kw_only=True)
class ChoiceWitness(_AtState):
    """DC1: at ``state`` both ``events`` can happen, no robot sees both, and the
    order ``string`` (the two events) is forbidden."""


@dataclass(frozen=True, kw_only=True)
class OrderWitness(_AtState):
    """DC2: after ``events`` in one order, ``string`` may follow, but not after the
    other order (or the other order is forbidden: then ``string`` is that order)."""


@dataclass(frozen=True, kw_only=True)
class InterleavingWitness(Witness):
    """DC3: the robots' local strings recombine into ``string``, which A_S forbids."""


@dataclass(frozen=True, kw_only=True)
class MarkingWitness(Witness):
    """Marking: every robot considers its part done after ``string``; A_S does not."""


@dataclass(frozen=True, kw_only=True)
class LocalDeterminismWitness(_AtState):
    """DC4: on ``agent``'s ε-closure projection, ``state`` has two successors by the
    one event in ``events`` whose futures differ by ``string``."""

    agent: str
    successors: tuple[int, int]
    successor_names: tuple[str, str]

    def parts(self) -> list[str]:
        head = [f"agent {self.agent}", f"at state {self.state_name}",
                "events " + " and ".join(map(repr, self.events)),
                "successors " + ", ".join(self.successor_names)]
        return head + [f"string {_string_text(self.string)}", self.why]

    def to_json(self) -> dict[str, Any]:
        return super().to_json() | {"agent": self.agent, "successors": list(self.successor_names)}
