"""The package layout (``docs/architecture.md``), checked on the source: imports go down
the stages, and no modules import each other in a circle.

Every ``import`` statement of ``ltlkit/`` is read with :mod:`ast` (imports inside
functions and under ``TYPE_CHECKING`` included), so a lazy import can hide neither an
upward dependency nor a circle.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "ltlkit"

#: Each stage of ltlkit and its rank: a module may import from its own stage or lower ones.
RANK = {
    "errors": 0,
    "progress": 0,
    "parallel": 0,
    "grammars": 0,
    "labels": 1,
    "ltl": 2,
    "spec": 2,
    "automata": 3,
    "translation": 4,
    "patterns": 4,
    "formats": 5,
    "decomposition": 6,
    "planning": 7,
    "cli": 8,
    "__init__": 9,
    "__main__": 9,
}

#: The one circle left: ``Formula.__str__`` renders with the printer, which reads formulas
#: (the printer is imported when a formula is first printed).
DEFERRED = {("ltl.formula", "ltl.printer")}


#: The packages whose ``__init__.py`` re-exports (docs/architecture.md), and those with
#: code of their own there; every other package's ``__init__.py`` is a docstring.
RE_EXPORTING = {"__init__", "spec", "decomposition", "formats"}
OWN_CODE = {"cli", "grammars"}


def _module_names() -> dict[str, Path]:
    """Every module of ltlkit, by its name relative to ``ltlkit`` (a package by its folder)."""
    names = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE).with_suffix("").parts
        if parts[-1] == "__init__" and len(parts) > 1:
            parts = parts[:-1]
        names[".".join(parts)] = path
    return names


def _imports_in(source: str, members: bool = True) -> list[str]:
    """The absolute names every import statement of ``source`` names (for ``from m import
    x``: ``m``, and ``m.x`` too when ``members``, for ``x`` may be a module)."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.append(node.module)
            if members:
                found.extend(f"{node.module}.{alias.name}" for alias in node.names)
        elif isinstance(node, ast.Import):
            found.extend(alias.name for alias in node.names)
    return found


def _imports() -> list[tuple[str, str]]:
    """(importing module, imported module) for every import of an ltlkit module."""
    return [
        (here, name)
        for here, path in _module_names().items()
        for name in _imports_in(path.read_text(encoding="utf-8"), members=False)
    ]


def _module_graph() -> dict[str, set[str]]:
    """Which ltlkit modules each ltlkit module imports (``from m import x``: the module
    ``m.x`` when there is one, else ``m``)."""
    modules = _module_names()
    graph: dict[str, set[str]] = {m: set() for m in modules}
    for here, path in modules.items():
        for name in _imports_in(path.read_text(encoding="utf-8")):
            target = name.removeprefix("ltlkit.")
            if name.startswith("ltlkit.") and target in modules and target != here:
                graph[here].add(target)
    # ``from m import x`` named both m and m.x: keep only m.x when it is a module.
    for here in graph:
        graph[here] -= {t.rpartition(".")[0] for t in graph[here] if t.rpartition(".")[0]}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of ``graph`` with more than one node (Tarjan,
    without recursion), each sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found = []
    for root in graph:
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, successors = work[-1]
            for succ in successors:
                if succ not in index:
                    index[succ] = low[succ] = len(index)
                    stack.append(succ)
                    on_stack.add(succ)
                    work.append((succ, iter(sorted(graph[succ]))))
                    break
                if succ in on_stack:
                    low[node] = min(low[node], index[succ])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    component = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        component.append(member)
                        if member == node:
                            break
                    if len(component) > 1:
                        found.append(sorted(component))
    return found


def _stage(module: str) -> str:
    return module.split(".")[0]


def test_every_stage_has_a_rank() -> None:
    assert set(map(_stage, _module_names())) <= set(RANK)


def test_only_the_command_line_imports_sim_and_reputation() -> None:
    offenders = [
        (src, dst)
        for src, dst in _imports()
        if _stage(dst) in ("sim", "reputation") and _stage(src) != "cli"
    ]
    assert offenders == []


def test_imports_go_down_the_stages() -> None:
    upward = [
        f"{src} imports {dst}"
        for src, dst in _imports()
        if dst.startswith("ltlkit.")
        and RANK[_stage(dst.removeprefix("ltlkit."))] > RANK[_stage(src)]
    ]
    assert upward == []


def test_no_modules_import_each_other_in_a_circle() -> None:
    graph = _module_graph()
    for src, dst in DEFERRED:
        graph[src].discard(dst)
    assert cycles(graph) == []


@pytest.mark.parametrize(
    ("graph", "expected"),
    [
        ({"a": {"b"}, "b": {"c"}, "c": set()}, []),
        ({"a": {"b"}, "b": {"a"}}, [["a", "b"]]),
        ({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}, [["a", "b", "c"]]),
        ({"a": {"b", "c"}, "b": {"a"}, "c": {"d"}, "d": {"c"}}, [["c", "d"], ["a", "b"]]),
    ],
)
def test_the_circle_finder_finds_circles(
    graph: dict[str, set[str]], expected: list[list[str]]
) -> None:
    assert sorted(cycles(graph)) == sorted(expected)


def test_a_circle_through_a_function_level_import_is_seen() -> None:
    source = "def f():\n    from ltlkit.ltl.printer import to_spot\n"
    assert "ltlkit.ltl.printer" in _imports_in(source)


def test_only_the_front_doors_re_export() -> None:
    others = [
        path
        for path in sorted(PACKAGE.glob("*/__init__.py"))
        if path.parent.name not in RE_EXPORTING | OWN_CODE
    ]
    assert others
    not_bare = [
        str(path.relative_to(PACKAGE))
        for path in others
        if [type(n).__name__ for n in ast.parse(path.read_text(encoding="utf-8")).body]
        != ["Expr"]
    ]
    assert not_bare == []
