"""What the planner returns: a :class:`Plan` with one :class:`RobotPlan` or
:class:`NoPlan` per robot (``docs/planning.md``, "Plans").

A robot's run is ``prefix · suffix^ω`` (region names, ``prefix[0]`` its start).
``prefix_cost`` counts the prefix's steps and the step from its last region to the
suffix's first; ``suffix_cost`` the suffix's steps and the step from its last region
back to its first; ``cost = prefix_cost + β · suffix_cost``.  ``times[k]`` is when
the robot reaches the ``k``-th region of ``prefix + suffix`` (0 at the start, at the
robot's speed along the regions' centres, waits included), ``prefix_time`` when it
first reaches ``suffix[0]`` and ``suffix_time`` how long one turn of the suffix takes.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

__all__ = ["RobotPlan", "NoPlan", "Plan", "TimedEvent"]


@dataclass(frozen=True)
class TimedEvent:
    """An event of a global task at a time (s from the start), with the region where it
    happens and how long the robot waited there for its partners."""

    time: float
    event: str
    region: str
    wait: float = 0.0


@dataclass(frozen=True, kw_only=True)
class RobotPlan:
    """One robot's plan (see the module doc)."""

    robot: str
    prefix: tuple[str, ...]
    suffix: tuple[str, ...]
    prefix_cost: float
    suffix_cost: float
    cost: float
    times: tuple[float, ...] = ()
    prefix_time: float = 0.0
    suffix_time: float = 0.0
    speed: float = 1.0
    events: tuple[TimedEvent, ...] = ()
    #: True when the cost is proved least over every lasso of the workspace; False when
    #: it is least over the product's lassos only (docs/planning.md, "Optimality").
    exact: bool = True
    product_states: int = 0

    @property
    def ok(self) -> bool:
        return True

    def to_dict(self) -> dict[str, Any]:
        """The JSON shape of one robot's plan (``ltlkit plan --format json``)."""
        out: dict[str, Any] = {
            "prefix": list(self.prefix),
            "suffix": list(self.suffix),
            "prefix_cost": self.prefix_cost,
            "suffix_cost": self.suffix_cost,
            "cost": self.cost,
            "prefix_time": self.prefix_time,
            "suffix_time": self.suffix_time,
            "times": list(self.times),
            "speed": self.speed,
            "exact": self.exact,
            "product_states": self.product_states,
        }
        if self.events:
            out["events"] = [
                {"time": e.time, "event": e.event, "region": e.region, "wait": e.wait}
                for e in self.events
            ]
        return out


@dataclass(frozen=True, kw_only=True)
class NoPlan:
    """A robot with no plan, and why."""

    robot: str
    reasons: tuple[str, ...]
    product_states: int = 0

    @property
    def ok(self) -> bool:
        return False


@dataclass(frozen=True, kw_only=True)
class Plan:
    """Every robot's plan for a mission.

    ``kind`` is ``"independent"`` (each robot its own task) or ``"global"`` (one task
    over events, decomposed); ``notes`` says what was checked (the joint plan against
    A_S, the team product's bound, ...).
    """

    mission: str
    robots: Mapping[str, RobotPlan | NoPlan]
    suffix_weight: float = 1.0
    kind: str = "independent"
    notes: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()
    extra: Mapping[str, Any] = field(default_factory=lambda: MappingProxyType({}))

    @property
    def ok(self) -> bool:
        """Every robot has a plan."""
        return all(p.ok for p in self.robots.values())

    def to_dict(self) -> dict[str, Any]:
        """``{"robots": {name: plan or null}, "reasons": {name: [...]}, ...}``."""
        robots: dict[str, Any] = {}
        reasons: dict[str, list[str]] = {}
        for name, p in self.robots.items():
            if isinstance(p, RobotPlan):
                robots[name] = p.to_dict()
            else:
                robots[name] = None
                reasons[name] = list(p.reasons)
        out: dict[str, Any] = {"robots": robots}
        if reasons:
            out["reasons"] = reasons
        out["mission"] = self.mission
        out["suffix_weight"] = self.suffix_weight
        out["kind"] = self.kind
        if self.notes:
            out["notes"] = list(self.notes)
        if self.warnings:
            out["warnings"] = list(self.warnings)
        return out
