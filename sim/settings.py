"""The ``[simulation]`` table of a mission spec, validated: :class:`SimSettings`.

Every key is optional; a spec without the table simulates with the defaults below,
chosen once for the seed's §4 worlds and not tuned to any result:

========================  =========  ======================================================
key                       default    meaning
========================  =========  ======================================================
``dt``                    0.05       fixed physics step, s
``iterations``            20         constraint-solver iterations per step (with
                                     pymunk's 10, the gear joint's friction does not
                                     converge: a box pushed off-centre by two unequal
                                     robots turns, one of them loses contact and the
                                     push falters)
``max_time``              auto       simulated-time limit, s (auto: a generous bound from
                                     the boxes' distances and the slowest robot)
``robot_radius``          0.05       m (the biped of §4.2 is 9.9 cm wide)
``robot_mass``            1.0        kg (§4.2: "weight 1 kg")
``box_size``              0.25       m, the side of a square box: two robots fit behind it
``box_mass``              1.0        kg
``approach``              1.0        m from area 1 (the robots' start line) to area 2
``lane``                  0.75       m between the lanes of area 2 (one box in each)
``lanes``                 auto       number of lanes (auto: boxes, at most 2 × robots);
                                     boxes beyond wait and are put down in a lane as soon
                                     as it is clear (§4.2: putting down is done by hand)
``accel_time``            1.0        s a robot needs to reach its speed (acceleration cap),
                                     and to build its push force up when it starts pushing
``no_load``               10.0       the drive's no-load speed as a multiple of the
                                     robot's speed: the drive force falls linearly from the
                                     thrust at rest to 0 there (a DC motor's line)
``stall_time``            2.0        s a push at full force may show no progress before it
                                     has failed (its clock starts once the push has leaned
                                     in, ``accel_time`` after the robots start pushing)
``progress``              0.001      m a box must move within ``stall_time`` to count as
                                     moving: the stall test's resolution (docs/simulation.md:
                                     a push of 1.005 × the need at 0.05 m/s moves the box
                                     2.5 mm/s, one of exactly the need creeps < 0.01 mm/s)
``wait_limit``            300.0      s without any event before the executor declares the
                                     longest waiting team stuck and reallocates its task
``placement``             "plan"     the box a clear lane gets next: "plan", the one whose
                                     job comes first in the robots' queues; "spec", the
                                     next in spec order (can hold a robot's box back behind
                                     its own later job: the executor then breaks the
                                     circular wait by reallocation)
``opening``               "plan"     "plan": the method's plan from the start;
                                     "homologous": §4.1, box k first to robot k (k mod n),
                                     all at once, and the method allocates what is forwarded
``failures``              true       draw breakdowns from the robots' hidden reliabilities
``max_attempts``          50         attempts of one task before it is given up
========================  =========  ======================================================

Every number must lie in a sensible range (``dt`` from 0.001 to 0.5 s, sizes up to
10 m, ``max_time`` up to 10⁶ s and at most :data:`MAX_STEPS` steps of ``dt``): a
value outside is a :class:`SpecError` naming the key, never a run that does not
end.  A run that reaches ``max_time`` stops there and is reported as incomplete.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from ltlkit.spec import Mission
from ltlkit.spec.schema import (
    ErrorFactory,
    check_bool,
    check_choice,
    check_integer,
    check_keys,
    check_number,
    plain_error,
)

__all__ = ["SimSettings", "OPENINGS", "PLACEMENTS", "MAX_STEPS", "settings_from_mission"]

#: The ways a run can start (see the module docs).
OPENINGS = ("plan", "homologous")
#: The orders in which a lane's boxes are put down (see the module docs).
PLACEMENTS = ("plan", "spec")

_FLOATS: dict[str, tuple[float, bool]] = {
    # key: (lower bound, bound excluded)
    "dt": (0.001, False),
    "max_time": (0.0, True),
    "robot_radius": (0.0, True),
    "robot_mass": (0.0, True),
    "box_size": (0.0, True),
    "box_mass": (0.0, True),
    "approach": (0.0, True),
    "lane": (0.0, True),
    "accel_time": (0.0, True),
    "no_load": (1.0, True),
    "stall_time": (0.0, True),
    "progress": (0.0, True),
    "wait_limit": (0.0, True),
}
#: Upper bounds of the sensible ranges (a step of 10 µs or a world of
#: kilometres runs for hours; such a spec is a mistake, said so at once).
_HIGH: dict[str, float] = {
    "dt": 0.5,  # s: coarser steps let a robot pass through a box
    "max_time": 1e6,  # s of simulated time (11.6 days)
    "robot_radius": 10.0,  # m
    "robot_mass": 1e4,  # kg
    "box_size": 10.0,  # m
    "box_mass": 1e5,  # kg
    "approach": 1000.0,  # m
    "lane": 100.0,  # m
    "accel_time": 100.0,  # s
    "no_load": 1000.0,
    "stall_time": 1000.0,  # s
    "progress": 1.0,  # m
    "wait_limit": 1e5,  # s
}
#: At most this many physics steps in one run (``max_time / dt``).
MAX_STEPS = 20_000_000
_INTS = {"iterations": 1, "lanes": 1, "max_attempts": 1}


@dataclass(frozen=True, kw_only=True)
class SimSettings:
    """The simulator's settings (see the module docs for each field)."""

    dt: float = 0.05
    iterations: int = 20
    max_time: float | None = None
    robot_radius: float = 0.05
    robot_mass: float = 1.0
    box_size: float = 0.25
    box_mass: float = 1.0
    approach: float = 1.0
    lane: float = 0.75
    lanes: int | None = None
    accel_time: float = 1.0
    no_load: float = 10.0
    stall_time: float = 2.0
    progress: float = 0.001
    wait_limit: float = 300.0
    placement: str = "plan"
    opening: str = "plan"
    failures: bool = True
    max_attempts: int = 50

    def __post_init__(self) -> None:
        _validate(self.__dict__, plain_error)

    @classmethod
    def from_mapping(
        cls,
        table: Mapping[str, Any],
        *,
        error: Callable[[str, str], Exception] | None = None,
    ) -> SimSettings:
        """Settings from a raw ``[simulation]`` table; ``error(message, key)`` builds the
        exception for a mistake (by default a :class:`SpecError` naming the key)."""
        values = _validate(table, error or plain_error)
        return cls(**values)


def _validate(table: Mapping[str, Any], error: ErrorFactory) -> dict[str, Any]:
    """The checked values of a ``[simulation]`` table (``ltlkit.spec.schema``'s rules)."""
    allowed = sorted(SimSettings.__dataclass_fields__)
    check_keys(table, allowed, "simulation", error)
    out: dict[str, Any] = {}
    for key, value in table.items():
        path = f"simulation.{key}"
        if value is None and key in ("max_time", "lanes"):
            out[key] = None
        elif key in _FLOATS:
            low, open_ = _FLOATS[key]
            out[key] = check_number(value, path, error, low=low, low_open=open_, high=_HIGH[key])
        elif key in _INTS:
            out[key] = check_integer(value, path, error, low=_INTS[key])
        elif key == "opening":
            out[key] = check_choice(value, path, OPENINGS, error)
        elif key == "placement":
            out[key] = check_choice(value, path, PLACEMENTS, error)
        elif key == "failures":
            out[key] = check_bool(value, path, error)
    steps = out.get("max_time", None)
    if steps is not None and steps / out.get("dt", 0.05) > MAX_STEPS:
        raise error(
            f"'simulation.max_time' / 'simulation.dt' is {steps / out.get('dt', 0.05):.3g} "
            f"physics steps, more than {MAX_STEPS:,}: raise dt or lower max_time",
            "simulation.max_time",
        )
    return out


def settings_from_mission(mission: Mission) -> SimSettings:
    """The mission's ``[simulation]`` table as :class:`SimSettings` (errors carry the line)."""
    return SimSettings.from_mapping(mission.simulation, error=mission.spec_error)
