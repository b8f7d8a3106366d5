"""What a navigation run returns: :class:`NavigationResult`, frozen and picklable
(``docs/navigation.md``, "Output").

Each robot's :class:`RobotRun` lists its *steps* (``start``, ``enter`` a region,
``stay`` at one), the task events it took, its waits, failures and replans, and the
distance it drove.  :attr:`NavigationResult.trace` merges everything in time order.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

__all__ = ["Step", "TakenEvent", "Incident", "RobotRun", "Frame", "NavigationResult", "Verdict"]


@dataclass(frozen=True)
class Step:
    """At ``time`` the robot started at, entered or stayed at ``region``."""

    time: float
    region: str
    kind: str  # "start", "enter" or "stay"


@dataclass(frozen=True)
class TakenEvent:
    """A task event, emitted once at ``time`` by its robots (several: a rendezvous);
    ``waits`` is how long each of them stood at the region for the others."""

    time: float
    event: str
    region: str
    robots: tuple[str, ...]
    waits: tuple[float, ...]


@dataclass(frozen=True)
class Incident:
    """A wait, a failure or a replan of a robot: ``kind`` is ``yield`` (waited for a
    robot with the right of way), ``partner`` (waited for a rendezvous), ``breakdown``,
    ``blocked`` (found its lane blocked), ``stuck`` (made no progress for the timeout)
    or ``replan``; ``duration`` for waits and repairs."""

    time: float
    robot: str
    kind: str
    detail: str
    duration: float = 0.0


@dataclass(frozen=True)
class RobotRun:
    """One robot's run."""

    name: str
    steps: tuple[Step, ...]
    events: tuple[str, ...]
    incidents: tuple[Incident, ...]
    distance: float
    #: the suffix of the plan it drove last, and the turns of it it finished
    suffix: tuple[str, ...]
    turns: int
    done: bool

    def count(self, kind: str) -> int:
        return sum(1 for x in self.incidents if x.kind == kind)

    def waited(self) -> float:
        return sum(x.duration for x in self.incidents if x.kind in ("yield", "partner"))


@dataclass(frozen=True)
class Frame:
    """The robots' positions at ``time`` and what each is doing."""

    time: float
    positions: tuple[tuple[float, float], ...]
    modes: tuple[str, ...]


@dataclass(frozen=True)
class Verdict:
    """The monitor's verdict: ``accepted``, and one line per monitor; on a rejection,
    ``reason`` names the event (or region), its time and the state."""

    accepted: bool
    lines: tuple[str, ...]
    reason: str = ""
    left_out: tuple[str, ...] = ()


@dataclass(frozen=True)
class NavigationResult:
    """A run of a planning mission (``kind``: ``independent`` or ``global``)."""

    mission: str
    kind: str
    seed: int
    failures: bool
    turns: int
    completed: bool
    reason: str
    end_time: float
    steps: int
    robots: tuple[RobotRun, ...]
    events: tuple[TakenEvent, ...]
    contacts: int
    min_gap: float
    radius: float
    region_radius: float
    frames: tuple[Frame, ...] = ()
    verdict: Verdict | None = None
    wall_time: float = 0.0

    @property
    def accepted(self) -> bool | None:
        return None if self.verdict is None else self.verdict.accepted

    def robot(self, name: str) -> RobotRun:
        return next(r for r in self.robots if r.name == name)

    def trace(self) -> list[tuple[float, str, str]]:
        """``(time, who, what)`` in time order: steps, events and incidents."""
        out: list[tuple[float, str, str]] = []
        for r in self.robots:
            out += [(s.time, r.name, f"{s.kind} {s.region}") for s in r.steps]
            out += [(x.time, r.name, f"{x.kind}: {x.detail}") for x in r.incidents]
        out += [(e.time, "+".join(e.robots), f"event {e.event} at {e.region}")
                for e in self.events]
        return sorted(out, key=lambda item: item[0])

    def summary(self) -> dict[str, Any]:
        return {"completed": self.completed, "reason": self.reason, "accepted": self.accepted}
