"""The ``[simulation]`` table of a planning mission: :class:`NavSettings`
(``docs/navigation.md``, "Options").

Every key is optional.  Lengths are in m, times in s; ``region_radius`` and
``max_time`` are worked out from the workspace and the plan when not given.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Any

from ltlkit.spec.schema import ErrorFactory, check_bool, check_integer, check_keys, check_number

__all__ = ["NavSettings", "nav_settings", "KEYS"]

KEYS = (
    "dt", "turns", "failures", "robot_radius", "region_radius", "safety", "wait_timeout",
    "repair_time", "block_rate", "block_time", "max_time", "iterations", "thrust",
    "frame_interval",
)


@dataclass(frozen=True)
class NavSettings:
    """How a planning mission is simulated (each field: ``docs/navigation.md``)."""

    #: physics step
    dt: float = 0.05
    #: turns of the final suffix a robot drives before its run is complete
    turns: int = 2
    #: draw breakdowns and blocked lanes from the seeded generator
    failures: bool = False
    robot_radius: float = 0.15
    #: None: 0.3 × the shortest move, capped at :data:`REGION_CAP`
    region_radius: float | None = None
    #: gap kept free in front of a driving robot (between the discs)
    safety: float = 0.25
    #: s a robot may make no progress before it replans treating its lane as blocked
    wait_timeout: float = 15.0
    #: mean s a breakdown takes to repair (drawn uniformly in [0.5, 1.5] × this)
    repair_time: float = 5.0
    #: probability that a lane is found blocked when a robot is about to take it
    block_rate: float = 0.05
    #: mean s a lane stays blocked (drawn uniformly in [0.5, 1.5] × this)
    block_time: float = 10.0
    #: None: 600 s + 20 × the longest planned run
    max_time: float | None = None
    iterations: int = 10
    #: N a drive may push with (the robot's spec thrust when larger)
    thrust: float = 20.0
    #: s between recorded frames (None: no frames)
    frame_interval: float | None = None


#: The largest default region radius, m.
REGION_CAP = 1.0


def nav_settings(
    table: Mapping[str, Any], error: ErrorFactory, **overrides: Any
) -> NavSettings:
    """The settings of ``table`` (a spec's ``[simulation]``), checked, with ``overrides``
    (those that are not None) on top; mistakes name the key."""
    check_keys(table, KEYS, "simulation", error)
    values: dict[str, Any] = {}

    def number(key: str, low: float, high: float, low_open: bool = False) -> None:
        if key in table:
            values[key] = check_number(
                table[key], f"simulation.{key}", error, low=low, high=high, low_open=low_open
            )

    number("dt", 0.001, 0.2)
    number("robot_radius", 0.01, 5.0)
    number("region_radius", 0.01, 50.0)
    number("safety", 0.0, 10.0)
    number("wait_timeout", 0.5, 3600.0)
    number("repair_time", 0.0, 3600.0)
    number("block_rate", 0.0, 0.5)
    number("block_time", 0.0, 3600.0)
    number("max_time", 1.0, 1e6)
    number("thrust", 0.1, 1e4)
    number("frame_interval", 0.01, 3600.0, low_open=True)
    if "turns" in table:
        values["turns"] = check_integer(table["turns"], "simulation.turns", error, low=1)
    if "iterations" in table:
        values["iterations"] = check_integer(
            table["iterations"], "simulation.iterations", error, low=1
        )
    if "failures" in table:
        values["failures"] = check_bool(table["failures"], "simulation.failures", error)
    settings = NavSettings(**values)
    given = {k: v for k, v in overrides.items() if v is not None}
    if "turns" in given and given["turns"] < 1:
        raise error(f"--turns must be at least 1, not {given['turns']}", "turns")
    return replace(settings, **given)
