"""The worked instances in specs/patterns/*.ltl match the library (each under its command)."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

from ltlkit.ltl.parser import parse
from ltlkit.patterns.library import FAMILIES, load_library

EXAMPLES = Path(__file__).resolve().parent.parent / "specs" / "patterns"
PREFIX = "# ltlkit patterns instantiate "


def _instances(path: Path) -> list[tuple[str, list[str], str]]:
    lines = path.read_text(encoding="utf-8").splitlines()
    out = []
    for i, line in enumerate(lines):
        if line.startswith(PREFIX):
            name, *args = shlex.split(line[len(PREFIX) :])
            out.append((name, args, lines[i + 1]))
    return out


@pytest.mark.parametrize("family", FAMILIES)
def test_each_example_is_the_instance_its_command_prints(family: str) -> None:
    library = load_library()
    instances = _instances(EXAMPLES / f"{family}.ltl")
    assert {name for name, _, _ in instances} == {
        p.name for p in library.values() if p.family == family
    }
    for name, args, formula in instances:
        bare = [a for a in args if "=" not in a]
        named = dict(a.split("=", 1) for a in args if "=" in a)
        assert library[name].instantiate(*bare, **named) is parse(formula)


@pytest.mark.parametrize("family", FAMILIES)
def test_the_files_an_example_cites_exist(family: str) -> None:
    text = (EXAMPLES / f"{family}.ltl").read_text(encoding="utf-8")
    cited = re.findall(r"\b(?:ltlkit|tests|docs|specs)/[\w/.-]+\.\w+", text)
    assert cited
    assert [p for p in cited if not (EXAMPLES.parent.parent / p).is_file()] == []
