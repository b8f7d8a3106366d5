"""Events bound to robots and places (``docs/planning-team.md``, "Bindings").

An event of a global task happens at a place: ``"R1 at dock"`` happens when robot
R1 takes it at region ``dock``.  Such a name binds itself (implicitly): an event
named exactly ``"<robot> at <region>"`` after a robot and a region of the mission
is bound to them.  Any other event is bound explicitly in the spec::

    [[task.events]]
    name = "meet"
    robots = ["R1", "R2"]   # several robots: a rendezvous
    region = "dock"

A robot's local event set E_i is the set of events bound to it; a robot's spec
``events`` list, when given, must name the same events.  Mistakes are
:class:`~ltlkit.errors.SpecError` with the file and line (``Mission.spec_error``).
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Any

from ltlkit.planning.workspace import Workspace

if TYPE_CHECKING:
    from ltlkit.spec import Mission

__all__ = ["Binding", "Bindings", "implicit_binding", "bind_events"]

_EVENT_KEYS = ("name", "robots", "region", "description")


@dataclass(frozen=True)
class Binding:
    """An event, the robots that take it together and the region (index) where."""

    event: str
    robots: tuple[str, ...]
    region: int
    explicit: bool = False

    @property
    def shared(self) -> bool:
        """A rendezvous: several robots take the event together."""
        return len(self.robots) > 1


@dataclass(frozen=True)
class Bindings:
    """The binding of each task event (in task order) for the mission's ``robots``.

    ``unused`` lists explicitly bound events that the task does not name.  Plain
    tuples, so a value pickles (groups may be planned in other processes).
    """

    bindings: tuple[Binding, ...]
    robots: tuple[str, ...]
    unused: tuple[str, ...] = ()

    @cached_property
    def events(self) -> Mapping[str, Binding]:
        """The binding of each event by name."""
        return {b.event: b for b in self.bindings}

    @cached_property
    def local(self) -> Mapping[str, tuple[str, ...]]:
        """Each robot's local event set E_i: the events bound to it, in task order."""
        return {r: tuple(b.event for b in self.bindings if r in b.robots) for r in self.robots}

    @cached_property
    def offers(self) -> Mapping[str, Mapping[int, tuple[str, ...]]]:
        """``offers[robot][region]``: the events bound to the robot at the region."""
        out: dict[str, dict[int, tuple[str, ...]]] = {r: {} for r in self.robots}
        for b in self.bindings:
            for r in b.robots:
                out[r][b.region] = (*out[r].get(b.region, ()), b.event)
        return out

    def partners(self, event: str) -> tuple[str, ...]:
        """The robots that take ``event`` together."""
        return self.events[event].robots


def _hint(word: str, choices: Sequence[str], what: str = "") -> str:
    close = difflib.get_close_matches(word, choices, n=1)
    return f"; did you mean {what}'{close[0]}'?" if close else ""


def implicit_binding(
    event: str, robots: Sequence[str], workspace: Workspace
) -> Binding | None:
    """The binding of an event named ``"<robot> at <region>"``, or None."""
    found = [
        Binding(event, (r,), workspace.index[event[len(r) + 4 :]])
        for r in robots
        if event.startswith(f"{r} at ") and event[len(r) + 4 :] in workspace.index
    ]
    return found[0] if len(found) == 1 else None


def _unbound_message(event: str, robots: Sequence[str], workspace: Workspace) -> str:
    text = (
        f"the task's event '{event}' is bound to no robot: name it '<robot> at <region>' "
        "after a robot and a region of the mission, or bind it in a [[task.events]] table"
    )
    if " at " in event:
        robot, _, region = event.partition(" at ")
        if robot not in robots:
            return text + _hint(robot, robots, "robot ")
        if region not in workspace.index:
            return text + _hint(region, workspace.names, "region ")
    return text


def _explicit(
    mission: Mission, workspace: Workspace, items: Sequence[Any]
) -> dict[str, tuple[Binding, str]]:
    """The ``[[task.events]]`` tables (strings in the list only name events)."""
    robots = mission.robot_names()
    out: dict[str, tuple[Binding, str]] = {}
    for k, item in enumerate(items):
        key = f"task.events[{k}]"
        if isinstance(item, str):
            continue
        if not isinstance(item, Mapping):
            raise mission.spec_error(
                f"'{key}' must be an event name or a table with name, robots and region", key
            )
        for name in item:
            if name not in _EVENT_KEYS:
                raise mission.spec_error(
                    f"unknown key '{name}' in [[task.events]]{_hint(name, _EVENT_KEYS)}",
                    f"{key}.{name}",
                )
        for name in ("name", "robots", "region"):
            if name not in item:
                raise mission.spec_error(f"'{key}' has no '{name}'", key)
        event = item["name"]
        if not isinstance(event, str) or not event.strip():
            raise mission.spec_error(f"'{key}.name' must be a non-empty string", f"{key}.name")
        if event in out:
            raise mission.spec_error(
                f"event '{event}' is bound twice (also {out[event][1]})", f"{key}.name"
            )
        who = item["robots"]
        if isinstance(who, str) or not isinstance(who, Sequence) or not who:
            raise mission.spec_error(
                f"'{key}.robots' must be a non-empty list of robot names", f"{key}.robots"
            )
        for j, r in enumerate(who):
            rk = f"{key}.robots[{j}]"
            if not isinstance(r, str) or r not in robots:
                raise mission.spec_error(
                    f"'{rk}' names no robot of the mission: {r!r}{_hint(str(r), robots)}", rk
                )
            if r in who[:j]:
                raise mission.spec_error(f"'{rk}': robot '{r}' is listed twice", rk)
        region = item["region"]
        if not isinstance(region, str) or region not in workspace.index:
            raise mission.spec_error(
                f"'{key}.region' names no region of the workspace: {region!r}"
                f"{_hint(str(region), workspace.names)}",
                f"{key}.region",
            )
        out[event] = (Binding(event, tuple(who), workspace.index[region], True), key)
    return out


def bind_events(mission: Mission, workspace: Workspace, events: Sequence[str]) -> Bindings:
    """Bind every event of the task (``events``) to its robots and region.

    ``[[task.events]]`` tables come first; other events bind themselves by name.
    Raises SpecError for unknown robots or regions, an event bound twice, an event
    of the task bound to nothing, or a robot's ``events`` list that disagrees.
    """
    task = mission.task or {}
    items = task.get("events", ())
    if isinstance(items, str) or not isinstance(items, Sequence):
        raise mission.spec_error(
            "task.events must be a list of event names or [[task.events]] tables", "task.events"
        )
    explicit = _explicit(mission, workspace, items)
    robots = mission.robot_names()
    where = "task.formula" if "formula" in task else "task"
    bound: dict[str, Binding] = {}
    for event in events:
        if event in explicit:
            bound[event] = explicit[event][0]
            continue
        found = implicit_binding(event, robots, workspace)
        if found is None:
            raise mission.spec_error(_unbound_message(event, robots, workspace), where)
        bound[event] = found
    result = Bindings(tuple(bound.values()), robots, tuple(e for e in explicit if e not in bound))
    local = result.local
    for k, spec in enumerate(mission.robots):
        if spec.events is not None and set(spec.events) != set(local[spec.name]):
            raise mission.spec_error(
                f"robot {spec.name} lists the events {sorted(set(spec.events))}, but the "
                f"events bound to it are {sorted(local[spec.name])}",
                f"robots[{k}].events",
            )
    return result
