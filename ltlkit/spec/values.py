"""The mission's values: robots, boxes, allocation settings and the mission itself.

Frozen; built by :mod:`ltlkit.spec.reader` (see ``specs/README.md`` for the schema).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from ltlkit.errors import SpecError
from ltlkit.spec.locator import SourceMap

__all__ = [
    "Mission",
    "RobotSpec",
    "BoxSpec",
    "AllocationSpec",
    "Matrix",
    "SPEED_RANGE",
    "MAX_DISTANCE",
]

Matrix = tuple[tuple[float, ...], ...]

#: A robot's speed, m/s: slower robots make runs of millions of physics steps.
SPEED_RANGE = (0.001, 100.0)
#: The longest moving distance of a box, m.
MAX_DISTANCE = 1000.0


# --------------------------------------------------------------------------- values


@dataclass(frozen=True, kw_only=True)
class RobotSpec:
    """One robot: thrust in N, speed in m/s, reliability = probability that an attempt
    succeeds (hidden from the allocators), initial individual reputation Ω (eq. 17),
    group (``None``: belongs to no group), local events E_i (eq. 14) and start position;
    for planning, its start region and its own task (LTL text over the regions' atoms)."""

    name: str
    thrust: float = 0.0
    speed: float = 1.0
    reliability: float = 1.0
    reputation: float = 0.5
    group: str | None = None
    events: tuple[str, ...] | None = None
    position: tuple[float, float] | None = None
    start: str | None = None
    task: str | None = None


@dataclass(frozen=True, kw_only=True)
class BoxSpec:
    """One box (task): the thrust in N that a robot or coalition must strictly exceed to
    move it, an optional periodical constraint (t_b, t_e) in s, position and distance in m."""

    name: str
    need: float
    window: tuple[float, float] | None = None
    position: tuple[float, float] | None = None
    distance: float | None = None


@dataclass(frozen=True, kw_only=True)
class AllocationSpec:
    """The ``[allocation]`` table: default method, the allocating (commanding) robot,
    the interval of sequence allocation (30 s in §4.2), the default window length
    (Table 2: r_e = r_b + 30 s), the default moving distance and a default seed."""

    method: str = "thompson"
    allocator: str | None = None
    interval: float = 30.0
    window: float | None = None
    distance: float = 1.0
    seed: int | None = None


@dataclass(frozen=True, kw_only=True)
class Mission:
    """A loaded mission spec.  ``drm`` rows/columns and ``bids`` rows follow ``robots``;
    ``bids`` columns follow ``boxes``.  ``reputation``, ``simulation``, ``task``,
    ``workspace`` (``None``: the mission has none) and ``plan`` are raw, deeply frozen
    mappings validated by the stages that own them."""

    name: str
    description: str = ""
    robots: tuple[RobotSpec, ...]
    boxes: tuple[BoxSpec, ...] = ()
    reputation: Mapping[str, Any] = field(default_factory=lambda: MappingProxyType({}))
    drm: Matrix | None = None
    bids: Matrix | None = None
    allocation: AllocationSpec = field(default_factory=AllocationSpec)
    simulation: Mapping[str, Any] = field(default_factory=lambda: MappingProxyType({}))
    task: Mapping[str, Any] | None = None
    workspace: Mapping[str, Any] | None = None
    plan: Mapping[str, Any] = field(default_factory=lambda: MappingProxyType({}))
    source: SourceMap = field(
        default_factory=lambda: SourceMap(None, MappingProxyType({})), compare=False, repr=False
    )

    @property
    def file(self) -> str | None:
        return self.source.file

    def robot_names(self) -> tuple[str, ...]:
        return tuple(r.name for r in self.robots)

    def spec_error(self, message: str, key: str) -> SpecError:
        """A :class:`SpecError` about ``key`` (a path such as ``reputation.alpha``) that
        carries this mission's file and the key's line."""
        return SpecError(message, file=self.file, line=self.source.line_of(key), key=key)
