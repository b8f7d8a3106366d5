"""Reading workspaces: the ``[workspace]`` table (regions, a node-link JSON file, a grid),
node-link JSON text, grids built in Python, start regions, and the planning keys of the
mission schema; every mistake names the key and its line."""

from __future__ import annotations

import json
from pathlib import Path

import networkx as nx
import pytest

from ltlkit.errors import SpecError
from ltlkit.planning.workspace_read import (
    MAX_CELLS,
    grid_workspace,
    start_of,
    workspace_from_mission,
    workspace_from_node_link,
)
from ltlkit.spec import parse_mission

ROBOT = """\
[[robots]]
name = "R1"
start = "dock"
task = "G F a"
"""

REGIONS = (
    ROBOT
    + """
[workspace]
unit_cost = 2.0

[[workspace.regions]]
name = "dock"
position = [0.0, 0.0]
atoms = ["a", "charger"]

[[workspace.regions]]
name = "hall"
position = [3.0, 4.0]

[[workspace.regions]]
name = "lab"
position = [3, 0]
atoms = ["b"]

[[workspace.edges]]
between = ["dock", "hall"]

[[workspace.edges]]
between = ["hall", "lab"]
cost = 2.5

[[workspace.edges]]
between = ["lab", "dock"]
directed = true
"""
)

GRID = (
    ROBOT.replace('"dock"', '"r0c0"')
    + """
[workspace]
unit_cost = 3.0

[workspace.grid]
rows = 3
columns = 4
cell = 0.5
blocked = [[0, 1], [2, 3]]

[workspace.grid.atoms]
a = [[0, 0], [2, 2]]
b = [[2, 2]]
"""
)


def _line(text: str, needle: str, nth: int = 0) -> int:
    """The line of the ``nth`` occurrence of ``needle`` (``-1``: the last)."""
    return [i for i, line in enumerate(text.splitlines(), 1) if needle in line][nth]


def _error(text: str, file: str = "m.toml") -> SpecError:
    with pytest.raises(SpecError) as info:
        workspace_from_mission(parse_mission(text, file=file))
    return info.value


def _moves(w):  # {(src name, dst name): (cost, directed)}
    return {(w.names[m.src], w.names[m.dst]): (m.cost, m.directed) for m in w.moves}


# --------------------------------------------------------------------------- the schema


def test_planning_robots_need_no_thrust():
    m = parse_mission(ROBOT, file="m.toml")
    r = m.robots[0]
    assert (r.thrust, r.start, r.task) == (0.0, "dock", "G F a")
    assert m.workspace is None and dict(m.plan) == {}
    assert workspace_from_mission(m) is None


def test_a_mission_with_boxes_still_requires_thrust():
    text = ROBOT + '\n[[boxes]]\nname = "D1"\nneed = 2\n'
    with pytest.raises(SpecError) as info:
        parse_mission(text, file="m.toml")
    err = info.value
    assert err.message == "'robots[0]' has no 'thrust' (N)"
    assert err.key == "robots[0]" and err.line == 1
    m = parse_mission(text.replace('name = "R1"\n', 'name = "R1"\nthrust = 3\n'), file="m.toml")
    assert m.robots[0].thrust == 3.0


def test_workspace_and_plan_are_kept_raw_and_frozen():
    m = parse_mission(REGIONS + "\n[plan]\nsuffix_weight = 0.5\nmax_states = 10\n")
    assert m.plan["suffix_weight"] == 0.5 and m.plan["max_states"] == 10
    assert m.workspace is not None and m.workspace["unit_cost"] == 2.0
    assert isinstance(m.workspace["regions"], tuple)
    with pytest.raises(TypeError):
        m.workspace["stay"] = False  # type: ignore[index]


@pytest.mark.parametrize(
    ("old", "new", "key"),
    [
        ('start = "dock"', 'start = ""', "robots[0].start"),
        ('start = "dock"', "start = 3", "robots[0].start"),
        ('task = "G F a"', "task = [1]", "robots[0].task"),
        ('task = "G F a"', 'tsak = "G F a"', "robots[0].tsak"),
        ("[workspace]", "[workspace]\n[plan]\n[wrokspace]", "wrokspace"),
    ],
)
def test_robot_planning_keys_are_checked(old, new, key):
    text = REGIONS.replace(old, new, 1)
    with pytest.raises(SpecError) as info:
        parse_mission(text, file="m.toml")
    assert info.value.key == key
    assert info.value.line == _line(text, new.splitlines()[-1])


# --------------------------------------------------------------------------- regions and edges


def test_regions_and_edges():
    w = workspace_from_mission(parse_mission(REGIONS, file="m.toml"))
    assert w is not None and w.source == "m.toml"
    assert w.names == ("dock", "hall", "lab") and w.unit_cost == 2.0 and w.stay
    assert w.regions[0].atoms == {"a", "charger"} and w.regions[1].atoms == frozenset()
    assert w.regions[2].position == (3.0, 0.0)
    assert _moves(w) == {
        ("dock", "hall"): (10.0, False),  # 2 × the distance 5
        ("hall", "lab"): (2.5, False),
        ("lab", "dock"): (6.0, True),
    }
    assert dict(w.out[0]) == {0: 0.0, 1: 10.0}  # lab -> dock is one way
    assert dict(w.out[2]) == {2: 0.0, 0: 6.0, 1: 2.5}


def test_stay_false_and_a_region_without_edges():
    text = ROBOT + '[workspace]\nstay = false\n[[workspace.regions]]\nname = "dock"\n'
    w = workspace_from_mission(parse_mission(text + "position = [1, 2]\n"))
    assert w is not None and not w.stay and w.out == ((),) and w.moves == ()


@pytest.mark.parametrize(
    ("old", "new", "key", "needle", "words"),
    [
        (
            'between = ["hall", "lab"]',
            'between = ["hall", "lob"]',
            "workspace.edges[1].between[1]",
            "lob",
            "names no region: 'lob'; did you mean 'lab'?",
        ),
        (
            'between = ["lab", "dock"]',
            'between = ["lab", "dock", "hall"]',
            "workspace.edges[2].between",
            '"lab", "dock", "hall"',
            "must name two regions, not 3",
        ),
        (
            'between = ["lab", "dock"]',
            'between = ["lab", 7]',
            "workspace.edges[2].between[1]",
            '["lab", 7]',
            "must be a string",
        ),
        (
            'between = ["lab", "dock"]',
            'among = ["lab", "dock"]',
            "workspace.edges[2].among",
            "among",
            "unknown key 'among'",
        ),
        ("cost = 2.5", 'cost = "cheap"', "workspace.edges[1].cost", "cheap", "must be a number"),
        ("cost = 2.5", "cost = -1", "workspace.edges[1].cost", "cost = -1", "at least 0"),
        (
            "directed = true",
            "directed = 1",
            "workspace.edges[2].directed",
            "directed = 1",
            "true or false",
        ),
        (
            'name = "lab"',
            'name = "dock"',
            "workspace.regions[2].name",
            ('name = "dock"', -1),
            "duplicate region name 'dock' (also workspace.regions[0])",
        ),
        (
            'name = "hall"',
            'name = ""',
            "workspace.regions[1].name",
            'name = ""',
            "must not be empty",
        ),
        (
            "position = [3, 0]",
            "position = [3, 0, 1]",
            "workspace.regions[2].position",
            "[3, 0, 1]",
            "must be [x, y], two numbers, not an array of 3",
        ),
        (
            "position = [3, 0]",
            'position = [3, "x"]',
            "workspace.regions[2].position[1]",
            '[3, "x"]',
            "must be a number",
        ),
        (
            "position = [3, 0]",
            "position = 3",
            "workspace.regions[2].position",
            "position = 3",
            "must be [x, y]",
        ),
        (
            "position = [3, 0]\n",
            "",
            "workspace.regions[2]",
            ("[[workspace.regions]]", 2),
            "has no 'position'",
        ),
        (
            'atoms = ["b"]',
            'atoms = ["b", ""]',
            "workspace.regions[2].atoms[1]",
            '["b", ""]',
            "must not be empty",
        ),
        (
            'atoms = ["b"]',
            'atoms = "b"',
            "workspace.regions[2].atoms",
            'atoms = "b"',
            "must be an array",
        ),
        (
            'atoms = ["b"]',
            'atom = ["b"]',
            "workspace.regions[2].atom",
            "atom =",
            "did you mean 'atoms'?",
        ),
        ("unit_cost = 2.0", "unit_cost = 0", "workspace.unit_cost", "unit_cost", "greater than 0"),
        (
            "unit_cost = 2.0",
            "unit_cots = 2.0",
            "workspace.unit_cots",
            "unit_cots",
            "did you mean 'unit_cost'?",
        ),
        ("unit_cost = 2.0", 'stay = "yes"', "workspace.stay", "stay", "true or false"),
        (
            "unit_cost = 2.0",
            'file = "x.json"',
            "workspace.file",
            "file",
            "gives both 'regions' and 'file'",
        ),
    ],
)
def test_region_and_edge_mistakes(old, new, key, needle, words):
    assert old in REGIONS
    text = REGIONS.replace(old, new, 1)
    err = _error(text)
    assert err.file == "m.toml" and err.key == key, err
    assert words in err.message
    assert err.line == (_line(text, *needle) if isinstance(needle, tuple) else _line(text, needle))
    assert str(err).startswith(f"m.toml:{err.line}:")


def test_duplicate_region_points_at_the_later_name():
    text = REGIONS + "".join(
        f'\n[[workspace.regions]]\nname = "{name}"\nposition = [0, 0]\n' for name in ("x", "hall")
    )
    err = _error(text)
    assert err.key == "workspace.regions[4].name"
    assert err.message == "duplicate region name 'hall' (also workspace.regions[1])"
    assert err.line == [i for i, line in enumerate(text.splitlines(), 1) if "hall" in line][-1]


def test_exactly_one_source():
    err = _error(ROBOT + "[workspace]\nunit_cost = 1\n")
    assert err.key == "workspace" and "one of 'regions', 'file' or 'grid'" in err.message
    assert err.line == _line(ROBOT + "[workspace]\n", "[workspace]")
    text = GRID + '[[workspace.regions]]\nname = "x"\nposition = [0, 0]\n'
    err = _error(text)
    assert err.key == "workspace.grid" and "both 'regions' and 'grid'" in err.message
    text = GRID.replace("unit_cost = 3.0", 'unit_cost = 3.0\nedges = [{between = ["a", "b"]}]')
    err = _error(text)
    assert err.key == "workspace.edges" and "a grid brings its own moves" in err.message
    assert err.line == _line(text, "edges =")
    text = ROBOT + "[workspace]\nregions = []\n"
    err = _error(text)
    assert err.key == "workspace.regions" and "at least one region" in err.message


# --------------------------------------------------------------------------- grids


def test_grid_from_the_spec():
    m = parse_mission(GRID, file="m.toml")
    w = workspace_from_mission(m)
    assert w is not None and len(w) == 10 and w.unit_cost == 3.0
    assert "r0c1" not in w.index and "r2c3" not in w.index
    assert w.names[:4] == ("r0c0", "r0c2", "r0c3", "r1c0")
    assert w.regions[w.index["r2c1"]].position == (0.5, 1.0)
    assert w.regions[w.index["r2c2"]].atoms == {"a", "b"}
    assert w.regions[w.index["r0c0"]].atoms == {"a"}
    assert w.atoms == {"a", "b"}
    # 4-neighbour moves between free cells: 6 across, 6 down
    assert len(w.moves) == 12
    assert all(m.cost == 1.5 and not m.directed for m in w.moves)
    assert ("r0c0", "r1c0") in _moves(w) and ("r0c2", "r0c3") in _moves(w)
    assert not any("r0c1" in pair or "r2c3" in pair for pair in _moves(w))
    assert start_of(m, w, 0) == 0


def test_grid_workspace_in_python():
    w = grid_workspace(3, 4)
    assert len(w) == 12 and len(w.moves) == 3 * 3 + 2 * 4
    assert w.names == tuple(f"r{r}c{c}" for r in range(3) for c in range(4))
    assert w.regions[5].position == (1.0, 1.0) and w.atoms == frozenset()
    assert sorted(j for j, _ in w.out[5]) == [1, 4, 5, 6, 9]
    w = grid_workspace(
        2, 2, cell=2.0, unit_cost=0.5, stay=False, blocked=[(1, 1)], atoms={"goal": [(0, 1)]}
    )
    assert w.names == ("r0c0", "r0c1", "r1c0") and not w.stay
    assert {(m.src, m.dst, m.cost) for m in w.moves} == {(0, 1, 1.0), (0, 2, 1.0)}
    assert w.regions[1].atoms == {"goal"} and w.regions[1].position == (2.0, 0.0)
    assert w.out[1] == ((0, 1.0),)


def test_a_large_grid_with_a_wall_has_every_move_but_those_through_it():
    """The build time of such grids is measured by ``bench/plan.py``, not here."""
    blocked = [(r, 125) for r in range(249)]
    w = grid_workspace(250, 250, blocked=blocked, atoms={"a": [(0, 0)], "b": [(249, 249)]})
    assert len(w) == 250 * 250 - 249
    # every move but the 2 × 249 across the wall and the 249 down it
    assert len(w.moves) == 2 * 250 * 249 - 2 * 249 - 249


@pytest.mark.parametrize(
    ("old", "new", "key", "needle", "words"),
    [
        (
            "blocked = [[0, 1], [2, 3]]",
            "blocked = [[0, 1], [3, 3]]",
            "workspace.grid.blocked[1]",
            "blocked =",
            "is the cell [3, 3], outside the 3 × 4 grid",
        ),
        (
            "blocked = [[0, 1], [2, 3]]",
            "blocked = [[0, 1], [2, -1]]",
            "workspace.grid.blocked[1]",
            "blocked =",
            "outside the 3 × 4 grid",
        ),
        (
            "blocked = [[0, 1], [2, 3]]",
            "blocked = [[0, 1], [2]]",
            "workspace.grid.blocked[1]",
            "blocked =",
            "must be a cell [row, column], not an array of 1",
        ),
        (
            "blocked = [[0, 1], [2, 3]]",
            "blocked = [[0, 1.5]]",
            "workspace.grid.blocked[0][1]",
            "blocked =",
            "must be an integer",
        ),
        (
            "a = [[0, 0], [2, 2]]",
            "a = [[0, 0], [3, 0]]",
            "workspace.grid.atoms.a[1]",
            "a = [",
            "outside the 3 × 4 grid",
        ),
        (
            "a = [[0, 0], [2, 2]]",
            "a = [[0, 0], [0, 1]]",
            "workspace.grid.atoms.a[1]",
            "a = [",
            "is the cell [0, 1], which is blocked",
        ),
        ("b = [[2, 2]]", "b = 3", "workspace.grid.atoms.b", "b = 3", "must be an array"),
        ("b = [[2, 2]]", '"" = [[2, 2]]', "workspace.grid.atoms.", '"" =', "must not be empty"),
        ("rows = 3", "rows = 0", "workspace.grid.rows", "rows = 0", "at least 1"),
        ("rows = 3", "rows = 3.0", "workspace.grid.rows", "rows = 3.0", "must be an integer"),
        (
            "rows = 3",
            "rows = 1001\ncolumns = 1000",
            "workspace.grid.rows",
            "rows = 1001",
            f"at most {MAX_CELLS:,}",
        ),
        ("rows = 3\n", "", "workspace.grid", "[workspace.grid]", "has no 'rows'"),
        ("cell = 0.5", "cell = 0", "workspace.grid.cell", "cell = 0", "greater than 0"),
        ("cell = 0.5", "size = 0.5", "workspace.grid.size", "size = 0.5", "unknown key 'size'"),
    ],
)
def test_grid_mistakes(old, new, key, needle, words):
    assert old in GRID
    text = GRID.replace(old, new, 1)
    if key == "workspace.grid.rows" and "columns" in new:
        text = text.replace("columns = 4\n", "", 1)
    err = _error(text)
    assert err.key == key and words in err.message, err
    assert err.line == _line(text, needle)


def test_grid_mistakes_in_python():
    with pytest.raises(SpecError) as info:
        grid_workspace(2, 2, blocked=[(0, 0), (5, 0)])
    assert info.value.key == "blocked[1]" and "outside the 2 × 2 grid" in info.value.message
    with pytest.raises(SpecError) as info:
        grid_workspace(2, 2, blocked=[(0, 0)], atoms={"a": [(0, 0)]})
    assert info.value.key == "atoms.a[0]" and "blocked" in info.value.message
    with pytest.raises(SpecError) as info:
        grid_workspace(1, 2, blocked=[(0, 0), (0, 1)])
    assert info.value.key == "blocked" and "every cell" in info.value.message
    with pytest.raises(SpecError) as info:
        grid_workspace(2, 2, unit_cost=-1)
    assert info.value.key == "unit_cost"


# --------------------------------------------------------------------------- node-link JSON


def _graph() -> nx.Graph:
    g = nx.Graph()
    g.add_node("dock", pos=[0.0, 0.0], atoms=["a"])
    g.add_node("hall", pos=[3.0, 4.0])
    g.add_node("lab", pos=[6.0, 4.0], atoms=["b", "c"], colour="red")
    g.add_edge("dock", "hall")
    g.add_edge("hall", "lab", cost=1.5, width=3)
    return g


@pytest.mark.parametrize("edges", ["links", "edges"])
def test_node_link_round_trip(edges):
    g = _graph()
    text = json.dumps(nx.node_link_data(g, edges=edges), indent=2)
    w = workspace_from_node_link(text, file="map.json", unit_cost=2.0)
    assert set(w.names) == set(g.nodes) and w.source == "map.json"
    for name, data in g.nodes(data=True):
        region = w.regions[w.index[name]]
        assert region.position == tuple(data["pos"])
        assert region.atoms == frozenset(data.get("atoms", ()))
    moves = {frozenset((w.names[m.src], w.names[m.dst])): m.cost for m in w.moves}
    assert moves == {frozenset(("dock", "hall")): 10.0, frozenset(("hall", "lab")): 1.5}
    assert not any(m.directed for m in w.moves)


def test_node_link_directed_position_and_integer_ids():
    doc = {
        "directed": True,
        "nodes": [{"id": 1, "position": [0, 0]}, {"id": 2, "position": [0, 2], "atoms": ["a"]}],
        "edges": [{"source": 1, "target": 2}],
    }
    w = workspace_from_node_link(json.dumps(doc), stay=False)
    assert w.names == ("1", "2") and not w.stay
    assert w.moves[0].directed and w.moves[0].cost == 2.0
    assert w.out == (((1, 2.0),), ())
    g = nx.DiGraph([("u", "v")])
    nx.set_node_attributes(g, {"u": [0, 0], "v": [1, 0]}, "pos")
    w = workspace_from_node_link(json.dumps(nx.node_link_data(g, edges="links")))
    assert [m.directed for m in w.moves] == [True]


def _json_error(doc_or_text, file: str = "map.json") -> SpecError:
    text = doc_or_text if isinstance(doc_or_text, str) else json.dumps(doc_or_text, indent=2)
    with pytest.raises(SpecError) as info:
        workspace_from_node_link(text, file=file)
    assert info.value.file == file
    return info.value


NODES = [{"id": f"n{i}", "pos": [i, 0]} for i in range(4)]


@pytest.mark.parametrize(
    ("change", "key", "needle", "words"),
    [
        (
            lambda d: d["nodes"][3].update(pos=[1]),
            "nodes[3].pos",
            '"pos"',
            "must be [x, y], two numbers, not an array of 1",
        ),
        (
            lambda d: d["nodes"][3].update(pos=[1, None]),
            "nodes[3].pos[1]",
            "null",
            "must be a number",
        ),
        (lambda d: d["nodes"][3].pop("pos"), "nodes[3]", "{", "has no 'position'"),
        (
            lambda d: d["nodes"][2].update(position=[0, 0]),
            "nodes[2].position",
            '"position"',
            "both 'pos' and 'position'",
        ),
        (
            lambda d: d["nodes"][3].update(id="n1"),
            "nodes[3].id",
            '"id": "n1"',
            "duplicate region name 'n1' (also nodes[1])",
        ),
        (lambda d: d["nodes"][2].update(id=True), "nodes[2].id", "true", "must be a string"),
        (
            lambda d: d["nodes"][2].update(atom=["a"]),
            "nodes[2].atom",
            '"atom"',
            "did you mean 'atoms'?",
        ),
        (
            lambda d: d["nodes"][2].update(atoms=["a", 3]),
            "nodes[2].atoms[1]",
            "3",
            "must be a string",
        ),
        (
            lambda d: d["links"][1].update(target="n9"),
            "links[1].target",
            '"n9"',
            "names no region: 'n9'",
        ),
        (lambda d: d["links"][1].pop("source"), "links[1]", "{", "has no 'source'"),
        (
            lambda d: d["links"][0].update(cost="high"),
            "links[0].cost",
            '"high"',
            "must be a number",
        ),
        (lambda d: d["links"][0].update(cost=-2), "links[0].cost", "-2", "at least 0"),
        (lambda d: d.update(edges=[]), "edges", "", "not both"),
        (lambda d: d.update(nodez=[]), "nodez", '"nodez"', "unknown key 'nodez'"),
        (lambda d: d.update(directed="yes"), "directed", '"yes"', "true or false"),
        (lambda d: d.update(nodes=[]), "nodes", '"nodes"', "at least one region"),
        (lambda d: d.pop("nodes"), "nodes", "", "has no 'nodes'"),
    ],
)
def test_node_link_mistakes_name_key_and_line(change, key, needle, words):
    doc = {
        "directed": False,
        "nodes": [dict(n) for n in NODES],
        "links": [{"source": "n0", "target": "n1"}, {"source": "n2", "target": "n3"}],
    }
    change(doc)
    text = json.dumps(doc, indent=2)
    err = _json_error(text)
    assert err.key == key and words in err.message, err
    if needle:
        lines = text.splitlines()
        assert needle in lines[err.line - 1], (err.line, text)
        # the line is within the element the key names
        element = key.split(".")[0]
        if "[" in element:
            name, index = element[:-1].split("[")
            starts = [i for i, line in enumerate(lines, 1) if line == "    {"]
            assert err.line >= starts[int(index) + (len(doc["nodes"]) if name == "links" else 0)]


def test_json_syntax_errors_give_line_and_column():
    err = _json_error('{\n  "nodes": [\n    {"id": "a",, "pos": [0, 0]}\n  ]\n}\n')
    assert err.line == 3 and err.column == 16 and err.message.startswith("JSON syntax error")
    err = _json_error("[1, 2]")
    assert err.line == 1 and "one object" in err.message


def test_the_file_of_a_mission(tmp_path: Path):
    (tmp_path / "maps").mkdir()
    g = _graph()
    (tmp_path / "maps" / "map.json").write_text(json.dumps(nx.node_link_data(g, edges="edges")))
    spec = tmp_path / "m.toml"
    text = ROBOT + '[workspace]\nfile = "maps/map.json"\nunit_cost = 0.5\nstay = false\n'
    m = parse_mission(text, file=str(spec))
    w = workspace_from_mission(m)
    assert w is not None and set(w.names) == {"dock", "hall", "lab"} and not w.stay
    assert w.source == str(tmp_path / "maps" / "map.json")
    assert {m.cost for m in w.moves} == {2.5, 1.5}
    assert start_of(m, w, 0) == w.index["dock"]


def test_a_missing_or_bad_file_is_named(tmp_path: Path):
    spec = tmp_path / "m.toml"
    text = ROBOT + '[workspace]\nfile = "nowhere.json"\n'
    err = _error(text, file=str(spec))
    assert err.key == "workspace.file" and err.file == str(spec)
    assert err.line == _line(text, "file =")
    assert str(tmp_path / "nowhere.json") in err.message and "cannot read" in err.message
    (tmp_path / "bad.json").write_text(
        '{"nodes": [\n  {"id": "a", "pos": [0, 0]},\n  {"id": 3.5}]}'
    )
    err = _error(text.replace("nowhere", "bad"), file=str(spec))
    assert err.file == str(tmp_path / "bad.json")
    assert err.key == "nodes[1].id" and err.line == 3
    (tmp_path / "latin.json").write_bytes(b'{"nodes": []}\n\xe9')
    err = _error(text.replace("nowhere", "latin"), file=str(spec))
    assert err.file == str(tmp_path / "latin.json") and "UTF-8" in err.message and err.line == 2
    err = _error(text.replace('"nowhere.json"', "3"), file=str(spec))
    assert err.key == "workspace.file" and "must be a string" in err.message


# --------------------------------------------------------------------------- start regions


def _start_error(text: str, index: int = 0) -> SpecError:
    m = parse_mission(text, file="m.toml")
    w = workspace_from_mission(m)
    assert w is not None
    with pytest.raises(SpecError) as info:
        start_of(m, w, index)
    return info.value


def test_start_of():
    m = parse_mission(REGIONS, file="m.toml")
    w = workspace_from_mission(m)
    assert w is not None and start_of(m, w, 0) == 0
    text = REGIONS.replace('start = "dock"\n', "")
    err = _start_error(text)
    assert err.key == "robots[0].start" and err.line == 1 and "has no 'start'" in err.message
    text = REGIONS.replace('start = "dock"', 'start = "dokc"')
    err = _start_error(text)
    assert err.key == "robots[0].start" and err.line == _line(text, "dokc")
    assert "names no region of the workspace: 'dokc'; did you mean 'dock'?" in err.message


def test_a_start_with_no_move_out_is_disconnected():
    text = REGIONS.replace('start = "dock"', 'start = "lone"')
    text += '\n[[workspace.regions]]\nname = "lone"\nposition = [9, 9]\n'
    err = _start_error(text)
    assert err.key == "robots[0].start" and err.line == _line(text, 'start = "lone"')
    assert err.message == (
        "'robots[0].start' is the region 'lone', which has no move to any other region "
        "(the workspace has 4 regions)"
    )
    # a region whose only move leads into it is disconnected too
    text = (
        REGIONS.replace('start = "dock"', 'start = "lab"')
        .replace(
            'between = ["hall", "lab"]\ncost = 2.5', 'between = ["hall", "lab"]\ndirected = true'
        )
        .replace('between = ["lab", "dock"]', 'between = ["dock", "lab"]')
    )
    err = _start_error(text)
    assert "'lab'" in err.message and "no move to any other region" in err.message
    # one region alone is fine
    text = ROBOT + '[workspace]\n[[workspace.regions]]\nname = "dock"\nposition = [0, 0]\n'
    m = parse_mission(text)
    w = workspace_from_mission(m)
    assert w is not None and start_of(m, w, 0) == 0


def test_start_checks_the_grid_names():
    text = GRID.replace('"r0c0"', '"r0c1"')  # a blocked cell
    err = _start_error(text)
    assert err.key == "robots[0].start" and err.line == _line(text, "r0c1")
    assert "names no region" in err.message
