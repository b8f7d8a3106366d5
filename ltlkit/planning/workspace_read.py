"""Read a :class:`~ltlkit.planning.workspace.Workspace`: from a mission's ``[workspace]``
table (regions and edges, a node-link JSON file or a grid), from networkx node-link JSON
text, or as a grid built in Python; and find a robot's start region.

Every mistake is a :class:`~ltlkit.errors.SpecError` naming the file, the key path
(``workspace.edges[2].between[1]``, ``nodes[3].pos``) and, where it can be found, the
line.  The format is documented in ``specs/README.md``.  JSON is read with :mod:`json`
alone (networkx is not imported), and its lines are looked up only for a mistake.

>>> w = grid_workspace(2, 3, blocked=[(0, 1)], atoms={"a": [(1, 2)]})
>>> w.names, len(w.moves), w.regions[4].position, w.regions[4].atoms
(('r0c0', 'r0c2', 'r1c0', 'r1c1', 'r1c2'), 4, (2.0, 1.0), frozenset({'a'}))
"""

from __future__ import annotations

import difflib
import json
import math
import re
from collections.abc import Iterable, Iterator, Mapping, Sequence
from pathlib import Path
from types import MappingProxyType
from typing import Any

from ltlkit.errors import SpecError
from ltlkit.planning.workspace import Move, Region, Workspace
from ltlkit.spec.locator import SourceMap, join_key
from ltlkit.spec.schema import (
    ErrorFactory,
    check_bool,
    check_integer,
    check_keys,
    check_number,
    kind_of,
    plain_error,
)
from ltlkit.spec.values import Mission

__all__ = ["workspace_from_mission", "workspace_from_node_link", "grid_workspace", "start_of"]

#: The most cells a grid may have (rows × columns, blocked cells included).
MAX_CELLS = 1_000_000

_KEYS = ("unit_cost", "stay", "file", "regions", "edges", "grid")
_REGION_KEYS = ("name", "position", "atoms")
_EDGE_KEYS = ("between", "cost", "directed")
_GRID_KEYS = ("rows", "columns", "cell", "blocked", "atoms")
_GRAPH_KEYS = ("directed", "multigraph", "graph", "nodes", "links", "edges")
_NODE_KEYS = ("id", "pos", "position", "atoms")
_LINK_KEYS = ("source", "target", "cost", "key")
_NO_ATOMS: frozenset[str] = frozenset()

# --------------------------------------------------------------------------- the mission


def workspace_from_mission(mission: Mission) -> Workspace | None:
    """The workspace of ``mission``'s ``[workspace]`` table (``None`` if it has none)."""
    table = mission.workspace
    if table is None:
        return None
    error = mission.spec_error
    check_keys(table, _KEYS, "workspace", error)
    given = [key for key in ("regions", "file", "grid") if key in table]
    if not given:
        raise error("'workspace' needs one of 'regions', 'file' or 'grid'", "workspace")
    if len(given) > 1:
        raise error(
            f"'workspace' gives both '{given[0]}' and '{given[1]}'; "
            "give exactly one of 'regions', 'file' and 'grid'",
            f"workspace.{given[1]}",
        )
    if "edges" in table and given[0] != "regions":
        raise error(
            f"'workspace.edges' go with 'workspace.regions'; a {given[0]} brings its own moves",
            "workspace.edges",
        )
    unit_cost = check_number(
        table.get("unit_cost", 1.0), "workspace.unit_cost", error, low=0.0, low_open=True
    )
    stay = check_bool(table.get("stay", True), "workspace.stay", error)
    if given[0] == "file":
        return _from_file(mission, table["file"], unit_cost, stay)
    if given[0] == "grid":
        return _grid(table["grid"], unit_cost, stay, error, "workspace.grid", mission.file)
    names = ("workspace.regions", "workspace.edges")
    edges = table.get("edges", ())
    return _graph(table["regions"], edges, names, None, unit_cost, stay, error, mission.file)


def start_of(mission: Mission, workspace: Workspace, robot_index: int) -> int:
    """The index of robot ``robot_index``'s start region; an error (key ``robots[i].start``)
    if it gives none, names no region, or names one with no move to another region."""
    robot = mission.robots[robot_index]
    key = f"robots[{robot_index}].start"
    if robot.start is None:
        raise mission.spec_error(
            f"'robots[{robot_index}]' ({robot.name}) has no 'start': a robot of a planning "
            "mission starts at a region of [workspace]",
            key,
        )
    index = workspace.index.get(robot.start)
    if index is None:
        raise mission.spec_error(
            f"'{key}' names no region of the workspace: '{robot.start}'"
            + _guess(robot.start, workspace.names),
            key,
        )
    if len(workspace) > 1 and all(j == index for j, _ in workspace.out[index]):
        raise mission.spec_error(
            f"'{key}' is the region '{robot.start}', which has no move to any other region "
            f"(the workspace has {len(workspace)} regions)",
            key,
        )
    return index


def _from_file(mission: Mission, value: Any, unit_cost: float, stay: bool) -> Workspace:
    name = _name(value, "workspace.file", mission.spec_error)
    path = (Path(mission.file).parent if mission.file else Path()) / name
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise mission.spec_error(
            f"cannot read the workspace file '{path}': {exc.strerror or exc}", "workspace.file"
        ) from exc
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise SpecError("the workspace file is not UTF-8 text", file=str(path), line=line) from exc
    return workspace_from_node_link(text, file=str(path), unit_cost=unit_cost, stay=stay)


# --------------------------------------------------------------------------- node-link JSON


def workspace_from_node_link(
    text: str, *, file: str | None = None, unit_cost: float = 1.0, stay: bool = True
) -> Workspace:
    """The workspace of networkx node-link JSON ``text`` (``file`` names it in errors).

    ``nodes`` have an ``id`` (a string, or an integer taken as its decimal text), a
    position under ``pos`` or ``position`` and optional ``atoms``; the moves, under
    ``links`` or ``edges``, a ``source``, a ``target`` and an optional ``cost``
    (default ``unit_cost`` × distance).  ``"directed": true`` makes every move directed.
    Other attributes are ignored, except near misses of these keys (``atom``, ``post``).
    """
    unit_cost = check_number(unit_cost, "unit_cost", plain_error, low=0.0, low_open=True)
    stay = check_bool(stay, "stay", plain_error)
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as exc:
        raise SpecError(
            f"JSON syntax error: {exc.msg}", file=file, line=exc.lineno, column=exc.colno
        ) from exc
    if not isinstance(doc, dict):
        raise SpecError("a node-link JSON workspace holds one object", file=file, line=1)
    error = _json_errors(text, file)
    check_keys(doc, _GRAPH_KEYS, "", error)
    directed = check_bool(doc.get("directed", False), "directed", error)
    if "links" in doc and "edges" in doc:
        raise error("give the moves under 'links' or 'edges', not both", "edges")
    if "nodes" not in doc:
        raise error("the node-link JSON has no 'nodes'", "nodes")
    edge_key = "edges" if "edges" in doc else "links"
    edges = doc.get(edge_key, ())
    return _graph(doc["nodes"], edges, ("nodes", edge_key), directed, unit_cost, stay, error, file)


def _graph(
    nodes: Any,
    edges: Any,
    names: tuple[str, str],
    directed: bool | None,
    unit_cost: float,
    stay: bool,
    error: ErrorFactory,
    source: str | None,
) -> Workspace:
    """Regions and moves from ``[[workspace.regions]]`` and ``[[workspace.edges]]`` (when
    ``names[0]`` is ``workspace.regions``) or from node-link ``nodes`` and links;
    ``directed`` is every move's, or ``None``: each edge's own ``directed``."""
    toml = names[0] == "workspace.regions"
    name_key = "name" if toml else "id"
    if not _array(nodes, names[0], error):
        raise error(f"'{names[0]}' must list at least one region", names[0])
    regions: list[Region] = []
    seen: dict[str, int] = {}
    for i, item in enumerate(nodes):
        path = f"{names[0]}[{i}]"
        t = _table(item, path, error)
        _check_keys(t, _REGION_KEYS if toml else _NODE_KEYS, path, error, strict=toml)
        if name_key not in t:
            raise error(f"'{path}' has no '{name_key}'", path)
        name = _name(t[name_key] if toml else _id_text(t[name_key]), f"{path}.{name_key}", error)
        if name in seen:
            raise error(
                f"duplicate region name '{name}' (also {names[0]}[{seen[name]}])",
                f"{path}.{name_key}",
            )
        seen[name] = i
        if "pos" in t and "position" in t:
            raise error(f"'{path}' gives both 'pos' and 'position'", f"{path}.position")
        pos = "pos" if "pos" in t else "position"
        if pos not in t:
            raise error(f"'{path}' has no 'position' ([x, y], m)", path)
        position = _position(t[pos], f"{path}.{pos}", error)
        regions.append(Region(name, position, _atoms(t.get("atoms", ()), f"{path}.atoms", error)))
    index = {r.name: i for i, r in enumerate(regions)}
    moves = []
    for k, item in enumerate(_array(edges, names[1], error)):
        path = f"{names[1]}[{k}]"
        t = _table(item, path, error)
        _check_keys(t, _EDGE_KEYS if toml else _LINK_KEYS, path, error, strict=toml)
        src, dst = (_region(v, at, index, error) for v, at in _ends(t, path, toml, error))
        one_way = directed
        if one_way is None:
            one_way = check_bool(t.get("directed", False), f"{path}.directed", error)
        if "cost" in t:
            cost = check_number(t["cost"], f"{path}.cost", error, low=0.0)
        else:
            (x0, y0), (x1, y1) = regions[src].position, regions[dst].position
            cost = unit_cost * math.hypot(x1 - x0, y1 - y0)
        moves.append(Move(src, dst, cost, one_way))
    return Workspace(tuple(regions), tuple(moves), stay=stay, unit_cost=unit_cost, source=source)


def _ends(t: Mapping[str, Any], path: str, toml: bool, error: ErrorFactory) -> Iterator[Any]:
    """The two region names of an edge, each with its key path."""
    if toml:
        if "between" not in t:
            raise error(f"'{path}' has no 'between' (two region names)", path)
        pair = _array(t["between"], f"{path}.between", error)
        if len(pair) != 2:
            raise error(
                f"'{path}.between' must name two regions, not {len(pair)}", f"{path}.between"
            )
        for j, value in enumerate(pair):
            yield _name(value, f"{path}.between[{j}]", error), f"{path}.between[{j}]"
        return
    for end in ("source", "target"):
        if end not in t:
            raise error(f"'{path}' has no '{end}'", path)
        yield _name(_id_text(t[end]), f"{path}.{end}", error), f"{path}.{end}"


def _id_text(value: Any) -> Any:
    """A node id as a region name: integers by their decimal text, anything else as is."""
    return str(value) if isinstance(value, int) and not isinstance(value, bool) else value


def _check_keys(
    t: Mapping[str, Any], known: Sequence[str], path: str, error: ErrorFactory, *, strict: bool
) -> None:
    """Unknown keys are errors (``strict``) or ignored unless they look like a typo."""
    for key in t:
        if key not in known and (strict or difflib.get_close_matches(key, known, 1, 0.75)):
            check_keys({key: t[key]}, known, path, error)


def _json_errors(text: str, file: str | None) -> ErrorFactory:
    """An error factory that adds the JSON line of the key (found at the first error)."""
    found: list[SourceMap] = []

    def error(message: str, key: str) -> SpecError:
        if not found:
            found.append(SourceMap(file, MappingProxyType(_json_lines(text))))
        return SpecError(message, file=file, line=found[0].line_of(key), key=key)

    return error


_TOKEN = re.compile(r'"(?:[^"\\]|\\.)*"|[{}\[\],:\n]|[^\s{}\[\],:"]+')


def _json_lines(text: str) -> dict[str, int]:
    """The line where each value of valid JSON ``text`` starts, by key path."""
    record: dict[str, int] = {}
    stack: list[list[Any]] = []  # [is object, path, index, the next value's path]
    line = 1
    for m in _TOKEN.finditer(text):
        token = m.group(0)
        top = stack[-1] if stack else None
        if token == "\n":
            line += 1
        elif token in "}]":
            stack.pop()
        elif token == "," and top is not None:  # in an object, a key comes next
            top[2] += 1
            top[3] = None if top[0] else f"{top[1]}[{top[2]}]"
        elif token == ":":
            pass
        elif top is not None and top[3] is None:  # a key
            top[3] = join_key(top[1], json.loads(token))
        else:
            path = "" if top is None else top[3]
            record.setdefault(path, line)
            if token in "{[":
                stack.append([token == "{", path, 0, None if token == "{" else f"{path}[0]"])
    return record


# --------------------------------------------------------------------------- the grid


def grid_workspace(
    rows: int,
    columns: int,
    *,
    cell: float = 1.0,
    blocked: Iterable[Sequence[int]] = (),
    atoms: Mapping[str, Iterable[Sequence[int]]] | None = None,
    unit_cost: float = 1.0,
    stay: bool = True,
) -> Workspace:
    """A ``rows`` × ``columns`` grid: cell ``(row, column)`` is the region ``r{row}c{column}``
    at x = column × ``cell``, y = row × ``cell``, with an undirected move to each unblocked
    4-neighbour at cost ``unit_cost`` × ``cell``.  Regions are numbered row by row, the
    ``blocked`` cells skipped; ``atoms`` lists each atom's cells.  Mistakes are
    :class:`SpecError` naming the argument (``blocked[2]``, ``atoms.a[0]``)."""
    unit_cost = check_number(unit_cost, "unit_cost", plain_error, low=0.0, low_open=True)
    stay = check_bool(stay, "stay", plain_error)
    cells = {a: tuple(c) for a, c in (atoms or {}).items()}
    args = dict(rows=rows, columns=columns, cell=cell, blocked=tuple(blocked), atoms=cells)
    return _grid(args, unit_cost, stay, plain_error, "", None)


def _grid(
    value: Any, unit_cost: float, stay: bool, error: ErrorFactory, path: str, source: str | None
) -> Workspace:
    """The grid of the table ``value`` at ``path`` (``rows``, ``columns``, ...)."""
    t = _table(value, path or "grid", error)
    check_keys(t, _GRID_KEYS, path, error)
    for key in ("rows", "columns"):
        if key not in t:
            raise error(f"'{path}' has no '{key}'", path)
    rows = check_integer(t["rows"], join_key(path, "rows"), error, low=1)
    columns = check_integer(t["columns"], join_key(path, "columns"), error, low=1)
    cell = check_number(t.get("cell", 1.0), join_key(path, "cell"), error, low=0.0, low_open=True)
    blocked = _array(t.get("blocked", ()), join_key(path, "blocked"), error)
    atoms = _table(t.get("atoms", MappingProxyType({})), join_key(path, "atoms"), error)
    size = rows * columns
    if size > MAX_CELLS:
        raise error(f"the grid has {size:,} cells; at most {MAX_CELLS:,}", join_key(path, "rows"))
    free = bytearray(b"\x01") * size
    for k, item in enumerate(blocked):
        free[_cell(item, f"{join_key(path, 'blocked')}[{k}]", rows, columns, error)] = 0
    labels: dict[int, set[str]] = {}
    for atom, cells in atoms.items():
        where = join_key(path, f"atoms.{atom}")
        _name(atom, where, error)
        for k, item in enumerate(_array(cells, where, error)):
            at = _cell(item, f"{where}[{k}]", rows, columns, error)
            if not free[at]:
                raise error(
                    f"'{where}[{k}]' is the cell {list(item)}, which is blocked", f"{where}[{k}]"
                )
            labels.setdefault(at, set()).add(atom)
    index = [-1] * size
    regions: list[Region] = []
    for r in range(rows):
        y, base = r * cell, r * columns
        for c in range(columns):
            if free[base + c]:
                index[base + c] = len(regions)
                marks = labels.get(base + c)
                regions.append(
                    Region(f"r{r}c{c}", (c * cell, y), frozenset(marks) if marks else _NO_ATOMS)
                )
    if not regions:
        raise error("every cell of the grid is blocked", join_key(path, "blocked"))
    cost = unit_cost * cell
    moves: list[Move] = []
    for k in range(size):
        if free[k]:
            if (k + 1) % columns and free[k + 1]:
                moves.append(Move(index[k], index[k + 1], cost))
            if k + columns < size and free[k + columns]:
                moves.append(Move(index[k], index[k + columns], cost))
    return Workspace(tuple(regions), tuple(moves), stay=stay, unit_cost=unit_cost, source=source)


def _cell(item: Any, path: str, rows: int, columns: int, error: ErrorFactory) -> int:
    """The row-major index of the cell ``[row, column]`` at ``path``, inside the grid."""
    if not isinstance(item, list | tuple) or len(item) != 2:
        raise error(f"'{path}' must be a cell [row, column], not {_shape(item)}", path)
    r = check_integer(item[0], f"{path}[0]", error)
    c = check_integer(item[1], f"{path}[1]", error)
    if not (0 <= r < rows and 0 <= c < columns):
        raise error(f"'{path}' is the cell [{r}, {c}], outside the {rows} × {columns} grid", path)
    return r * columns + c


# --------------------------------------------------------------------------- values


def _region(name: str, path: str, index: Mapping[str, int], error: ErrorFactory) -> int:
    if name not in index:
        raise error(f"'{path}' names no region: '{name}'" + _guess(name, index), path)
    return index[name]


def _guess(name: str, names: Iterable[str]) -> str:
    close = difflib.get_close_matches(name, list(names), n=1)
    return f"; did you mean '{close[0]}'?" if close else ""


def _position(value: Any, path: str, error: ErrorFactory) -> tuple[float, float]:
    if not isinstance(value, list | tuple) or len(value) != 2:
        raise error(f"'{path}' must be [x, y], two numbers, not {_shape(value)}", path)
    return check_number(value[0], f"{path}[0]", error), check_number(value[1], f"{path}[1]", error)


def _atoms(value: Any, path: str, error: ErrorFactory) -> frozenset[str]:
    items = _array(value, path, error)
    return frozenset(_name(a, f"{path}[{k}]", error) for k, a in enumerate(items)) or _NO_ATOMS


def _name(value: Any, path: str, error: ErrorFactory) -> str:
    if not isinstance(value, str):
        raise error(f"'{path}' must be a string, not {_shape(value)}", path)
    if not value.strip():
        raise error(f"'{path}' must not be empty", path)
    return value


def _array(value: Any, path: str, error: ErrorFactory) -> Sequence[Any]:
    if not isinstance(value, list | tuple):
        raise error(f"'{path}' must be an array, not {_shape(value)}", path)
    return value


def _table(value: Any, path: str, error: ErrorFactory) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise error(f"'{path}' must be a table, not {_shape(value)}", path)
    return value


def _shape(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, list | tuple):
        return f"an array of {len(value)}"
    return kind_of(value)
