"""One command-line vocabulary (docs/cli.md, "One vocabulary"): shared options defined
once, groups in one order, ``--format`` on every reporting verb, old spellings that
still work and warn."""

from __future__ import annotations

import argparse
import json
import re
import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest

from ltlkit.cli import build_parser, main

ROOT = Path(__file__).resolve().parents[1]
SPECS = ROOT / "specs"
GROUPS = ["input options", "processing options", "output options", "miscellaneous options"]


def _leaves(p: argparse.ArgumentParser) -> Iterator[argparse.ArgumentParser]:
    subs = [a for a in p._actions if isinstance(a, argparse._SubParsersAction)]
    if not subs and p.prog != "ltlkit":
        yield p
    for action in subs:
        for child in dict.fromkeys(action.choices.values()):
            yield from _leaves(child)


def _options(p: argparse.ArgumentParser) -> dict[str, argparse.Action]:
    return {s: a for a in p._actions for s in a.option_strings}


def test_every_verb_lists_its_groups_in_one_order() -> None:
    leaves = list(_leaves(build_parser()))
    assert len(leaves) >= 13
    for p in leaves:
        titles = [g.title for g in p._action_groups if g._group_actions]
        assert titles == [t for t in GROUPS if t in titles], p.prog
        assert titles[-1] == "miscellaneous options" and "output options" in titles, p.prog
        help_text = p.format_help()
        places = [help_text.index(f"\n{t}:") for t in titles]
        assert places == sorted(places), p.prog


def test_o_is_one_file_everywhere_defined_once() -> None:
    helps = set()
    for p in _leaves(build_parser()):
        options = _options(p)
        assert options["-o"] is options["--output"], p.prog
        assert options["-o"].metavar == "FILE", p.prog
        helps.add(options["-o"].help)
    assert len(helps) == 1
    defining = [
        path.name
        for path in sorted((ROOT / "ltlkit" / "cli").glob("*.py"))
        if re.search(r'"-o",\s*"--output"', path.read_text(encoding="utf-8"))
    ]
    assert defining == ["_common.py"]


def test_every_reporting_verb_takes_format_json_text_by_default() -> None:
    for p in _leaves(build_parser()):
        fmt = _options(p)["--format"]
        if p.prog == "ltlkit translate":  # the automaton's format
            assert fmt.default == "hoa" and "stats" not in (fmt.help or "")
            continue
        assert fmt.default == "text" and "json" in (fmt.choices or ()), p.prog


def test_the_old_spellings_are_hidden() -> None:
    for p in _leaves(build_parser()):
        text = p.format_help()
        assert "--local" not in text and "stats," not in text, p.prog


def test_local_still_works_and_warns(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    hoa = tmp_path / "task.hoa"
    assert main(["translate", "F a", "--alphabet", "events", "--events", "a,b", "--type", "ba",
                 "-o", str(hoa)]) == 0  # fmt: skip
    capsys.readouterr()
    assert main(["check", str(hoa), "--local", "a", "--robot-events", "b"]) == 0
    captured = capsys.readouterr()
    assert "decomposable" in captured.out
    assert "ltlkit check: warning: --local is deprecated" in captured.err
    assert "use --robot-events" in captured.err


def test_format_stats_still_works_and_warns(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["translate", "F a", "--format", "stats"]) == 0
    old = capsys.readouterr()
    assert main(["translate", "F a", "--stats"]) == 0
    new = capsys.readouterr()
    assert old.out == new.out and new.err == ""
    assert "--format stats is deprecated" in old.err and "--stats" in old.err


def test_draw_takes_output_dir_and_the_old_o_dir_warns(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = SPECS / "paper_patterns.ltl"
    new, old = tmp_path / "new", tmp_path / "old"
    report = tmp_path / "report.json"
    argv = ["draw", str(spec), "--alphabet", "events", "--dot-only"]
    assert main([*argv, "--output-dir", str(new), "--format", "json", "-o", str(report)]) == 0
    assert capsys.readouterr().out == ""
    records = json.loads(report.read_text(encoding="utf-8"))
    assert sorted(f for r in records for f in r["files"]) == sorted(
        p.name for p in new.iterdir()
    )
    assert main([*argv, "-o", str(old)]) == 0
    captured = capsys.readouterr()
    assert "-o DIR for the diagrams' folder is deprecated" in captured.err
    assert sorted(p.name for p in old.iterdir()) == sorted(p.name for p in new.iterdir())
    assert main(argv) == 2
    assert "give --output-dir DIR" in capsys.readouterr().err


def test_translate_writes_one_file_per_formula_into_output_dir(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "automata"
    assert main(["translate", "F a", "G b", "--output-dir", str(out)]) == 0
    files = sorted(p.name for p in out.iterdir())
    assert len(files) == 2 and all(f.endswith(".hoa") for f in files)
    assert all(p.read_text(encoding="utf-8").startswith("HOA: v1") for p in out.iterdir())
    assert main(["translate", "F a", "G b", "--format", "png", "-o", str(tmp_path / "x.png")]) == 2
    assert "give --output-dir DIR" in capsys.readouterr().err


@pytest.mark.skipif(shutil.which("dot") is None, reason="needs Graphviz")
def test_translate_old_o_dir_of_images_warns(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["translate", "F a", "G b", "--format", "svg", "-o", str(tmp_path)]) == 0
    assert "-o DIR for a folder of images is deprecated" in capsys.readouterr().err
    assert len(list(tmp_path.glob("*.svg"))) == 2


def test_parse_and_instantiate_print_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["parse", "F a", "□ b", "--format", "json"]) == 0
    assert json.loads(capsys.readouterr().out) == [
        {"origin": "command line (formula 1)", "formula": "Fa"},
        {"origin": "command line (formula 2)", "formula": "Gb"},
    ]
    argv = ["patterns", "instantiate", "sequenced_visit", "kitchen", "office"]
    assert main(argv) == 0
    text = capsys.readouterr().out.strip()
    assert main([*argv, "--format", "json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"pattern": "sequenced_visit", "formula": text}
