"""The mission spec loader: the §4.1 specs, and errors that name file, key and line."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.errors import SpecError
from ltlkit.spec import SourceMap, load_mission, parse_mission

SPECS = Path(__file__).resolve().parents[1] / "specs"

BASE = """\
name = "m"
drm = [
  [1.0, 0.7],
  [0.7, 1.0],
]
bids = [[1, 2], [3, 4]]

[reputation]
alpha = 0.5
beta = 0.25
theta = 0.25

[allocation]
allocator = "R2"

[[robots]]
name = "R1"
thrust = 2.0
events = ["h1", "R1 to D1"]

[[robots]]
name = "R2"
thrust = 3
group = "G"

[[boxes]]
name = "D1"
need = 2
window = [0, 30]

[[boxes]]
name = "D2"
need = 6
"""


def test_base_is_valid():
    m = parse_mission(BASE, file="m.toml")
    assert m.robot_names() == ("R1", "R2")
    assert m.robots[0].events == ("h1", "R1 to D1") and m.robots[1].events is None
    assert m.robots[1].thrust == 3.0 and isinstance(m.robots[1].thrust, float)
    assert m.boxes[0].window == (0.0, 30.0) and m.boxes[1].window is None
    assert m.drm == ((1.0, 0.7), (0.7, 1.0)) and m.bids == ((1, 2), (3, 4))
    assert m.allocation.allocator == "R2" and m.allocation.interval == 30.0
    with pytest.raises(TypeError):
        m.reputation["alpha"] = 1.0  # type: ignore[index]
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.name = "x"  # type: ignore[misc]


def test_seven_robot_spec_is_section_4_1():
    m = load_mission(SPECS / "seven_robots.toml")
    assert m.robot_names() == tuple(f"R{i}" for i in range(1, 8))
    assert [r.reputation for r in m.robots] == [0.81, 0.61, 0.55, 0.48, 0.83, 0.46, 0.72]  # (17)
    assert m.drm is not None and len(m.drm) == 7
    assert all(m.drm[i][j] == m.drm[j][i] for i in range(7) for j in range(7))  # (18)
    assert m.drm[0][1:] == (0.65, 0.58, 0.86, 0.75, 0.85, 0.87)
    assert m.bids is not None and len(m.bids) == 7 and len(m.bids[0]) == 14  # (16)
    assert all(row[:7] == row[7:] for row in m.bids)  # defect 6: 08-14 repeat 01-07
    assert len(m.boxes) == 14


def test_three_robot_spec_is_section_4_1():
    m = load_mission(SPECS / "three_robots.toml")
    assert [(r.name, r.thrust, r.reputation) for r in m.robots] == [
        ("R1", 2.0, 0.5),
        ("R2", 3.0, 0.9),
        ("R3", 5.0, 0.7),
    ]
    assert m.drm == ((1.0, 0.7, 0.4), (0.7, 1.0, 0.8), (0.4, 0.8, 1.0))  # (15)
    assert [(b.name, b.need) for b in m.boxes] == [("D1", 2.0), ("D2", 6.0), ("D3", 4.0)]
    assert m.allocation.allocator == "R2" and m.allocation.window == 30.0


def _line(text: str, needle: str) -> int:
    return next(i for i, line in enumerate(text.splitlines(), 1) if needle in line)


CASES = [
    # (replace this, with this, expected key, line containing)
    ("thrust = 3\n", 'thrust = "big"\n', "robots[1].thrust", 'thrust = "big"'),
    ("thrust = 3\n", "thrust = true\n", "robots[1].thrust", "thrust = true"),
    ("thrust = 3\n", "thrust = -1\n", "robots[1].thrust", "thrust = -1"),
    ("group = \"G\"\n", "grup = \"G\"\n", "robots[1].grup", "grup"),
    ("  [0.7, 1.0],\n", "  [0.7, 1.0, 0.2],\n", "drm[1]", "[0.7, 1.0, 0.2]"),
    ("  [0.7, 1.0],\n", "", "drm", "drm = ["),
    ("  [0.7, 1.0],\n", "  [0.7, 0.9],\n", "drm[1][1]", "[0.7, 0.9]"),
    ("  [0.7, 1.0],\n", "  [1.7, 1.0],\n", "drm[1][0]", "[1.7, 1.0]"),
    ("bids = [[1, 2], [3, 4]]", "bids = [[1, 2, 3], [3, 4, 5]]", "bids[0]", "bids ="),
    ("bids = [[1, 2], [3, 4]]", "bids = [[1, 2]]", "bids", "bids ="),
    ('allocator = "R2"', 'allocator = "R9"', "allocation.allocator", "R9"),
    ('events = ["h1", "R1 to D1"]', 'events = ["h1", 3]', "robots[0].events[1]", "events"),
    ("window = [0, 30]", "window = [30, 0]", "boxes[0].window", "window"),
    ("window = [0, 30]", "window = [0]", "boxes[0].window", "window"),
    ("need = 6\n", "need = 6\nweight = 1\n", "boxes[1].weight", "weight"),
    ('name = "m"\n', 'name = "m"\ncolour = 1\n', "colour", "colour"),
    ("[allocation]\n", "[allocation]\ninterval = -30\n", "allocation.interval", "interval"),
]


@pytest.mark.parametrize(("old", "new", "key", "needle"), CASES)
def test_mistakes_name_file_key_and_line(old, new, key, needle):
    assert old in BASE
    text = BASE.replace(old, new, 1)
    with pytest.raises(SpecError) as info:
        parse_mission(text, file="m.toml")
    err = info.value
    assert err.file == "m.toml" and err.key == key
    assert err.line == _line(text, needle)
    assert str(err).startswith(f"m.toml:{err.line}:")


def test_duplicate_robot_points_at_the_second_name():
    text = BASE.replace('name = "R2"', 'name = "R1"')
    with pytest.raises(SpecError) as info:
        parse_mission(text, file="m.toml")
    lines = [i for i, s in enumerate(text.splitlines(), 1) if s == 'name = "R1"']
    assert info.value.line == lines[1] and "duplicate robot" in info.value.message


def test_unknown_key_suggests_the_close_one():
    with pytest.raises(SpecError, match="did you mean 'group'"):
        parse_mission(BASE.replace('group = "G"', 'grop = "G"'))


def test_toml_syntax_error_has_line_and_column():
    text = BASE.replace("need = 6", "need = = 6")
    with pytest.raises(SpecError) as info:
        parse_mission(text, file="m.toml")
    assert info.value.line == _line(text, "need = = 6") and info.value.column is not None
    assert "TOML syntax error" in info.value.message


def test_missing_robots_and_unreadable_files(tmp_path):
    with pytest.raises(SpecError, match="no robots"):
        parse_mission('name = "x"\n')
    with pytest.raises(SpecError) as info:
        load_mission(tmp_path / "absent.toml")
    assert info.value.file.endswith("absent.toml")
    bad = tmp_path / "latin1.toml"
    bad.write_bytes(b'name = "x"\ndescription = "caf\xe9"\n')
    with pytest.raises(SpecError) as info:
        load_mission(bad)
    assert info.value.line == 2


def test_raw_task_and_simulation_tables_are_kept_frozen():
    text = BASE + '\n[task]\nformula = "F a"\nstates = [1, 2]\n[simulation]\ndt = 0.01\n'
    m = parse_mission(text)
    assert m.task is not None and m.task["formula"] == "F a" and m.task["states"] == (1, 2)
    assert m.simulation["dt"] == 0.01
    err = m.spec_error("bad formula", "task.formula")
    assert err.line == _line(text, "formula =") and err.key == "task.formula"


# ------------------------------------------------------------------- the locator

key_names = st.from_regex(r"[a-z][a-z0-9_]{0,6}", fullmatch=True)
scalars = st.one_of(
    st.integers(-5, 5).map(str),
    st.sampled_from(['"a # b"', "'x = 1'", '"[not an array]"', "1.5", "true"]),
)


@st.composite
def documents(draw):
    """TOML text built line by line, with the path → line each key must get."""
    lines: list[str] = []
    expected: dict[str, int] = {}

    def body(prefix):
        for key in draw(st.lists(key_names, unique=True, max_size=4)):
            path = f"{prefix}.{key}" if prefix else key
            expected[path] = len(lines) + 1
            if draw(st.booleans()):
                lines.append(f"{key} = {draw(scalars)}  # comment = 1")
            else:
                items = draw(st.lists(scalars, min_size=1, max_size=3))
                lines.append(f"{key} = [")
                for k, item in enumerate(items):
                    expected[f"{path}[{k}]"] = len(lines) + 1
                    lines.append(f"  {item},")
                lines.append("]")

    body("")
    names = draw(st.lists(key_names, unique=True, max_size=3))
    for name in (f"t_{n}" for n in names):  # table names never clash with top-level keys
        if draw(st.booleans()):
            for i in range(draw(st.integers(1, 3))):
                expected[f"{name}[{i}]"] = len(lines) + 1
                lines.append(f"[[{name}]]")
                body(f"{name}[{i}]")
        else:
            expected[name] = len(lines) + 1
            lines.append(f"[{name}]")
            body(name)
    return "\n".join(lines) + "\n", expected


@settings(max_examples=60)
@given(documents())
def test_locator_finds_the_line_of_every_key(doc):
    text, expected = doc
    import tomllib

    tomllib.loads(text)  # the generated text is valid TOML
    source = SourceMap.from_text(text)
    for path, line in expected.items():
        assert source.line_of(path) == line, path
        assert source.line_of(path + ".missing") == line  # falls back to the ancestor


@pytest.mark.parametrize(
    ("extra", "key"),
    [
        ("\n[simulation]\ndt = 0.00001\n", "simulation.dt"),
        ("\n[simulation]\ndt = 2.0\n", "simulation.dt"),
        ("\n[simulation]\napproach = 1e9\n", "simulation.approach"),
        ("\n[simulation]\ndt = 0.001\nmax_time = 900000.0\n", "simulation.max_time"),
    ],
)
def test_simulation_values_outside_their_sensible_range(extra: str, key: str) -> None:
    from sim.settings import settings_from_mission

    mission = parse_mission(BASE + extra, file="m.toml")
    with pytest.raises(SpecError) as info:
        settings_from_mission(mission)
    err = info.value
    assert err.key == key and err.file == "m.toml"
    assert err.line == (BASE + extra).splitlines().index(
        next(x for x in extra.splitlines() if x.startswith(key.split(".")[1]))
    ) + 1


@pytest.mark.parametrize(
    ("old", "new", "key"),
    [
        ("thrust = 2.0\n", "thrust = 2.0\nspeed = 0.000001\n", "robots[0].speed"),
        ("thrust = 2.0\n", "thrust = 2.0\nspeed = 1e6\n", "robots[0].speed"),
        ("need = 6\n", "need = 6\ndistance = 1e7\n", "boxes[1].distance"),
    ],
)
def test_speeds_and_distances_outside_their_sensible_range(old: str, new: str, key: str) -> None:
    with pytest.raises(SpecError) as info:
        parse_mission(BASE.replace(old, new, 1), file="m.toml")
    assert info.value.key == key and info.value.line is not None
