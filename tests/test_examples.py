"""Every script in examples/ runs, exits with 0 and prints what its docstring promises."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"

#: A line each example's output must hold (whole lines, stripped).
EXPECTED = {
    "translate_formula.py": ["formula: G(request -> Fgrant)", "acc-name: Buchi"],
    "check_decomposition.py": [
        "exclusive-push: decomposable: False",
        "DC1: fails, witness ('R1 on D1', 'R2 on D1')",
        "repair: let R2 observe 'R1 on D1'",
        "after the repair, decomposable: True",
    ],
    "plan_workspace.py": [
        "R1: prefix dock hall lab hall; suffix dock",
        "R1: cost 14 (prefix 14, cycle 0)",
    ],
    "allocate_tasks.py": ["thompson: 14 assigned, expected makespan 80.0 s; box 01 to R1"],
    "simulate_monitor.py": ["completed: True in 167.50 s", "monitor accepted the trace: True"],
}


def test_every_example_is_listed() -> None:
    assert sorted(p.name for p in EXAMPLES.glob("*.py")) == sorted(EXPECTED)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_example_is_short_and_says_what_it_shows(name: str) -> None:
    source = (EXAMPLES / name).read_text(encoding="utf-8")
    assert len(source.splitlines()) <= 45
    doc = ast.get_docstring(ast.parse(source))
    assert doc is not None and doc.startswith(tuple("ABCDEFGHIJKLMNOPQRSTUVWXYZ"))


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_example_runs(name: str, tmp_path: Path) -> None:
    done = subprocess.run(
        [sys.executable, str(EXAMPLES / name)],
        capture_output=True,
        text=True,
        cwd=tmp_path,  # the examples find specs/ from their own place
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    lines = [line.strip() for line in done.stdout.splitlines()]
    for expected in EXPECTED[name]:
        assert expected in lines, done.stdout
