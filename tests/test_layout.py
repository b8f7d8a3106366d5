"""The package layout's dependency direction (``docs/architecture.md``), checked on the source.

Every ``import`` statement of ``ltlkit/`` is read with :mod:`ast` (imports inside
functions included), so a lazy import cannot hide an upward dependency.
"""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "ltlkit"

#: Each stage of ltlkit and its rank: a module may import from its own stage or lower ones.
RANK = {
    "errors": 0,
    "progress": 0,
    "parallel": 0,
    "grammars": 0,
    "ltl": 1,
    "spec": 1,
    "automata": 2,
    "translation": 3,
    "patterns": 3,
    "formats": 4,
    "decomposition": 5,
    "planning": 6,
    "cli": 7,
    "__init__": 8,
    "__main__": 8,
}

#: The one upward edge: syntactic implication decides Boolean implication with the label algebra.
ALLOWED_UPWARD = {
    ("ltl.implication", "automata.alphabet"),
    ("ltl.implied", "automata.alphabet"),
    ("ltl.semantics", "automata.alphabet"),  # type hints only
}


def _imports() -> list[tuple[str, str]]:
    """(importing module, imported module) for every import of an ltlkit module."""
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        here = ".".join(path.relative_to(PACKAGE).with_suffix("").parts)
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                found.append((here, node.module))
            elif isinstance(node, ast.Import):
                found.extend((here, alias.name) for alias in node.names)
    return found


def _stage(module: str) -> str:
    return module.split(".")[0]


def test_every_stage_has_a_rank() -> None:
    stages = {
        _stage(".".join(p.relative_to(PACKAGE).with_suffix("").parts))
        for p in PACKAGE.rglob("*.py")
    }
    assert stages <= set(RANK), stages - set(RANK)


def test_only_the_command_line_imports_sim_and_reputation() -> None:
    offenders = [
        (src, dst)
        for src, dst in _imports()
        if _stage(dst) in ("sim", "reputation") and _stage(src) != "cli"
    ]
    assert offenders == []


def test_imports_go_down_the_stages() -> None:
    upward = []
    for src, dst in _imports():
        if not dst.startswith("ltlkit."):
            continue
        target = dst.removeprefix("ltlkit.")
        if (src, target) not in ALLOWED_UPWARD and RANK[_stage(target)] > RANK[_stage(src)]:
            upward.append(f"{src} imports {dst}")
    assert upward == []
