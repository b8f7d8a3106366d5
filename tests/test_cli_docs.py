"""docs/cli.md's reference is the parsers' (``python -m ltlkit.cli.docgen``)."""

from __future__ import annotations

from pathlib import Path

import pytest

from ltlkit.cli import build_parser
from ltlkit.cli.docgen import BEGIN, END, main, reference, render

DOC = Path(__file__).resolve().parents[1] / "docs" / "cli.md"


def test_the_committed_page_is_what_the_parsers_give() -> None:
    current = DOC.read_text(encoding="utf-8")
    assert render(current) == current, "docs/cli.md is stale: run python -m ltlkit.cli.docgen"


def test_the_reference_names_every_verb_and_hides_the_old_spellings() -> None:
    text = reference()
    verbs = build_parser()._subparsers._group_actions[0].choices  # type: ignore[union-attr]
    for verb in verbs:
        assert f"### `ltlkit {verb}`" in text, verb
    assert "`--robot-events E1,E2,...`" in text and "`--output-dir DIR`" in text
    assert "`--stats[=FMT]`" in text
    assert "--local" not in text  # a hidden alias


def test_the_hand_written_part_stays_and_a_stale_block_is_replaced() -> None:
    page = f"# Title\n\nhand-written\n\n{BEGIN}\nold options\n{END}\n"
    new = render(page)
    assert new.startswith("# Title\n\nhand-written\n\n" + BEGIN)
    assert "old options" not in new and new.endswith(END + "\n")
    assert render(new) == new
    assert render("# Title\n").startswith("# Title\n\n" + BEGIN)


def test_check_exits_1_on_a_stale_page(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    page = tmp_path / "cli.md"
    page.write_text(f"# T\n\n{BEGIN}\nstale\n{END}\n", encoding="utf-8")
    assert main(["--check", "--doc", str(page)]) == 1
    assert "differs from the parsers" in capsys.readouterr().err
    assert main(["--doc", str(page)]) == 0
    assert main(["--check", "--doc", str(page)]) == 0
