"""Read and validate a mission spec: every key and value checked, every mistake a
:class:`~ltlkit.errors.SpecError` naming the file, the key path and its line.
"""

from __future__ import annotations

import re
import tomllib
from collections.abc import Mapping, Sequence
from pathlib import Path
from types import MappingProxyType
from typing import Any

from ltlkit.errors import SpecError
from ltlkit.spec.locator import SourceMap
from ltlkit.spec.schema import check_integer, check_keys, check_number, kind_of
from ltlkit.spec.values import (
    MAX_DISTANCE,
    SPEED_RANGE,
    AllocationSpec,
    BoxSpec,
    Matrix,
    Mission,
    RobotSpec,
)

__all__ = ["load_mission", "parse_mission"]

# --------------------------------------------------------------------------- loading


def load_mission(path: str | Path) -> Mission:
    """Read and validate the mission spec at ``path``.

    Raises :class:`SpecError` (with file, line and key) for unreadable files, TOML
    syntax errors, unknown keys, values of the wrong type or range and inconsistencies
    (duplicate names, a DRM that is not n×n, a bid matrix that is not robots × boxes).
    """
    file = str(path)
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise SpecError(f"cannot read the mission spec: {exc.strerror or exc}", file=file) from exc
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise SpecError("the mission spec is not UTF-8 text", file=file, line=line) from exc
    return parse_mission(text, file=file)


def parse_mission(text: str, *, file: str | None = None) -> Mission:
    """Validate the TOML ``text`` of a mission spec (``file`` is only used in errors)."""
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        message = str(exc)
        m = re.search(r"\(at line (\d+), column (\d+)\)", message)
        line = int(m.group(1)) if m else None
        column = int(m.group(2)) if m else None
        message = re.sub(r"\s*\(at line \d+, column \d+\)", "", message)
        if m is None and "end of document" in message:  # tomllib gives no position there
            lines = text.split("\n")
            line, column = len(lines), len(lines[-1]) + 1
            message = re.sub(r"\s*\(at end of document\)", " at the end of the file", message)
        raise SpecError(
            f"TOML syntax error: {message}", file=file, line=line, column=column
        ) from exc
    return _Reader(SourceMap.from_text(text, file)).mission(doc)


_TOP_KEYS = (
    "name",
    "description",
    "drm",
    "bids",
    "robots",
    "boxes",
    "reputation",
    "allocation",
    "simulation",
    "task",
    "workspace",
    "plan",
)
_ROBOT_KEYS = (
    "name",
    "thrust",
    "speed",
    "reliability",
    "reputation",
    "group",
    "events",
    "position",
    "start",
    "task",
)
_BOX_KEYS = ("name", "need", "window", "position", "distance")
_ALLOCATION_KEYS = ("method", "allocator", "interval", "window", "distance", "seed")


class _Reader:
    """Typed access to the parsed document; every failure is a SpecError with a line."""

    def __init__(self, source: SourceMap) -> None:
        self.source = source

    def error(self, message: str, key: str) -> SpecError:
        return SpecError(message, file=self.source.file, line=self.source.line_of(key), key=key)

    # -- generic checks

    def keys(self, table: Mapping[str, Any], allowed: Sequence[str], path: str) -> None:
        check_keys(table, allowed, path, self.error)

    def table(self, value: Any, path: str) -> Mapping[str, Any]:
        if not isinstance(value, dict):
            raise self.error(f"'{path}' must be a table, not {kind_of(value)}", path)
        return value

    def string(self, value: Any, path: str) -> str:
        if not isinstance(value, str):
            raise self.error(f"'{path}' must be a string, not {kind_of(value)}", path)
        return value

    def name(self, value: Any, path: str) -> str:
        text = self.string(value, path)
        if not text.strip():
            raise self.error(f"'{path}' must not be empty", path)
        return text

    def number(
        self,
        value: Any,
        path: str,
        *,
        low: float | None = None,
        high: float | None = None,
        low_open: bool = False,
    ) -> float:
        return check_number(value, path, self.error, low=low, high=high, low_open=low_open)

    def integer(self, value: Any, path: str) -> int:
        return check_integer(value, path, self.error)

    def array(self, value: Any, path: str) -> list[Any]:
        if not isinstance(value, list):
            raise self.error(f"'{path}' must be an array, not {kind_of(value)}", path)
        return value

    def pair(self, value: Any, path: str) -> tuple[float, float]:
        items = self.array(value, path)
        if len(items) != 2:
            raise self.error(f"'{path}' must have two numbers, not {len(items)}", path)
        return (self.number(items[0], f"{path}[0]"), self.number(items[1], f"{path}[1]"))

    def matrix(self, value: Any, path: str, rows: int, cols: int, what: str) -> Matrix:
        items = self.array(value, path)
        if len(items) != rows:
            raise self.error(f"'{path}' must have {rows} rows ({what}), not {len(items)}", path)
        out = []
        for i, row in enumerate(items):
            cells = self.array(row, f"{path}[{i}]")
            if len(cells) != cols:
                raise self.error(
                    f"'{path}[{i}]' must have {cols} entries ({what}), not {len(cells)}",
                    f"{path}[{i}]",
                )
            out.append(tuple(self.number(c, f"{path}[{i}][{j}]") for j, c in enumerate(cells)))
        return tuple(out)

    # -- the schema

    def mission(self, doc: Mapping[str, Any]) -> Mission:
        self.keys(doc, _TOP_KEYS, "")
        name = self.name(doc.get("name", "mission"), "name")
        description = self.string(doc.get("description", ""), "description")
        if "robots" not in doc:
            raise self.error("the mission has no robots: add a [[robots]] table", "robots")
        # thrust is what boxes need; a planning mission's robots may leave it out
        needs_thrust = "boxes" in doc
        robots = tuple(
            self.robot(item, f"robots[{i}]", needs_thrust=needs_thrust)
            for i, item in enumerate(self.array(doc["robots"], "robots"))
        )
        if not robots:
            raise self.error("'robots' must list at least one robot", "robots")
        self.unique([r.name for r in robots], "robots", "robot")
        boxes = tuple(
            self.box(item, f"boxes[{i}]")
            for i, item in enumerate(self.array(doc.get("boxes", []), "boxes"))
        )
        self.unique([b.name for b in boxes], "boxes", "box")
        n, m = len(robots), len(boxes)
        drm = None
        if "drm" in doc:
            drm = self.matrix(doc["drm"], "drm", n, n, "one per robot")
            for i, row in enumerate(drm):
                for j, x in enumerate(row):
                    if not 0.0 <= x <= 1.0:
                        raise self.error(
                            f"'drm[{i}][{j}]' must lie in [0, 1], not {x}", f"drm[{i}][{j}]"
                        )
                if row[i] != 1.0:
                    raise self.error(
                        f"'drm[{i}][{i}]' must be 1: a robot's direct reputation of itself "
                        "is 1 (eq. 10)",
                        f"drm[{i}][{i}]",
                    )
        bids = None
        if "bids" in doc:
            bids = self.matrix(doc["bids"], "bids", n, m, "rows: robots, columns: boxes")
        allocation = self.allocation(doc.get("allocation", {}), robots)
        reputation = self.table(doc.get("reputation", {}), "reputation")
        simulation = self.table(doc.get("simulation", {}), "simulation")
        task = self.table(doc["task"], "task") if "task" in doc else None
        workspace = self.table(doc["workspace"], "workspace") if "workspace" in doc else None
        plan = self.table(doc.get("plan", {}), "plan")
        return Mission(
            name=name,
            description=description,
            robots=robots,
            boxes=boxes,
            reputation=_freeze(reputation),
            drm=drm,
            bids=bids,
            allocation=allocation,
            simulation=_freeze(simulation),
            task=_freeze(task) if task is not None else None,
            workspace=_freeze(workspace) if workspace is not None else None,
            plan=_freeze(plan),
            source=self.source,
        )

    def unique(self, names: list[str], path: str, what: str) -> None:
        seen: dict[str, int] = {}
        for i, name in enumerate(names):
            if name in seen:
                raise self.error(
                    f"duplicate {what} name '{name}' (also {path}[{seen[name]}])",
                    f"{path}[{i}].name",
                )
            seen[name] = i

    def robot(self, value: Any, path: str, *, needs_thrust: bool) -> RobotSpec:
        t = self.table(value, path)
        self.keys(t, _ROBOT_KEYS, path)
        if "name" not in t:
            raise self.error(f"'{path}' has no 'name'", path)
        if needs_thrust and "thrust" not in t:
            raise self.error(f"'{path}' has no 'thrust' (N)", path)
        events = None
        if "events" in t:
            items = self.array(t["events"], f"{path}.events")
            events = tuple(self.name(e, f"{path}.events[{k}]") for k, e in enumerate(items))
        group = self.name(t["group"], f"{path}.group") if "group" in t else None
        start = self.name(t["start"], f"{path}.start") if "start" in t else None
        task = self.name(t["task"], f"{path}.task") if "task" in t else None
        return RobotSpec(
            name=self.name(t["name"], f"{path}.name"),
            thrust=self.number(t.get("thrust", 0.0), f"{path}.thrust", low=0.0),
            speed=self.number(
                t.get("speed", 1.0), f"{path}.speed", low=SPEED_RANGE[0], high=SPEED_RANGE[1]
            ),
            reliability=self.number(
                t.get("reliability", 1.0), f"{path}.reliability", low=0.0, high=1.0
            ),
            reputation=self.number(
                t.get("reputation", 0.5), f"{path}.reputation", low=0.0, high=1.0
            ),
            group=group,
            events=events,
            position=self.pair(t["position"], f"{path}.position") if "position" in t else None,
            start=start,
            task=task,
        )

    def box(self, value: Any, path: str) -> BoxSpec:
        t = self.table(value, path)
        self.keys(t, _BOX_KEYS, path)
        if "name" not in t:
            raise self.error(f"'{path}' has no 'name'", path)
        if "need" not in t:
            raise self.error(f"'{path}' has no 'need' (N)", path)
        window = None
        if "window" in t:
            window = self.pair(t["window"], f"{path}.window")
            if window[0] > window[1]:
                raise self.error(
                    f"'{path}.window' must have t_b <= t_e, not {list(window)}", f"{path}.window"
                )
        distance = None
        if "distance" in t:
            distance = self.number(t["distance"], f"{path}.distance", low=0.0, high=MAX_DISTANCE)
        return BoxSpec(
            name=self.name(t["name"], f"{path}.name"),
            need=self.number(t["need"], f"{path}.need", low=0.0),
            window=window,
            position=self.pair(t["position"], f"{path}.position") if "position" in t else None,
            distance=distance,
        )

    def allocation(self, value: Any, robots: tuple[RobotSpec, ...]) -> AllocationSpec:
        t = self.table(value, "allocation")
        self.keys(t, _ALLOCATION_KEYS, "allocation")
        allocator = None
        if "allocator" in t:
            allocator = self.name(t["allocator"], "allocation.allocator")
            if allocator not in {r.name for r in robots}:
                raise self.error(
                    f"'allocation.allocator' names no robot: '{allocator}'", "allocation.allocator"
                )
        window = None
        if "window" in t:
            window = self.number(t["window"], "allocation.window", low=0.0, low_open=True)
        return AllocationSpec(
            method=self.name(t.get("method", "thompson"), "allocation.method"),
            allocator=allocator,
            interval=self.number(t.get("interval", 30.0), "allocation.interval", low=0.0),
            window=window,
            distance=self.number(
                t.get("distance", 1.0), "allocation.distance", low=0.0, high=MAX_DISTANCE
            ),
            seed=self.integer(t["seed"], "allocation.seed") if "seed" in t else None,
        )


def _freeze(value: Any) -> Any:
    """Deep-freeze TOML data: tables become read-only mappings, arrays tuples."""
    if isinstance(value, dict):
        return MappingProxyType({k: _freeze(v) for k, v in value.items()})
    if isinstance(value, list):
        return tuple(_freeze(v) for v in value)
    return value


# --------------------------------------------------------------------------- locator
