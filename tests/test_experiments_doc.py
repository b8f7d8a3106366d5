"""bench/experiments_doc.py keeps docs/experiments.md's tables between their markers."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCRIPT = ROOT / "bench" / "experiments_doc.py"
DOC = ROOT / "docs" / "experiments.md"


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, str(SCRIPT), *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=300,
    )


def test_check_passes_on_the_document() -> None:
    done = _run("--check")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "3 tables, each with its markers, command, date" in done.stdout


def test_list_names_every_table_and_its_stamp() -> None:
    done = _run("--list")
    assert done.returncode == 0, done.stderr
    for key in ("paper-b:", "learning:", "learning-coalitions:"):
        assert key in done.stdout
    assert "ltlkit compare --experiment learning --rounds 20 --runs 10 --seed 1000" in done.stdout


def test_check_fails_on_a_missing_marker(tmp_path: Path) -> None:
    copy = tmp_path / "experiments.md"
    copy.write_text(
        DOC.read_text(encoding="utf-8").replace("<!-- end: learning -->", ""), encoding="utf-8"
    )
    done = _run("--check", "--doc", str(copy))
    assert done.returncode == 1
    assert "learning: '<!-- begin: learning -->' and '<!-- end: learning -->'" in done.stdout


def test_a_tiny_run_rewrites_only_its_block(tmp_path: Path) -> None:
    copy = tmp_path / "experiments.md"
    before = DOC.read_text(encoding="utf-8")
    copy.write_text(before, encoding="utf-8")
    done = _run(
        "--only", "learning", "--rounds", "1", "--runs", "2", "--methods", "thompson,random",
        "--date", "2026-12-23", "--doc", str(copy), "--workers", "1", "--no-progress",
    )
    assert done.returncode == 0, done.stderr
    after = copy.read_text(encoding="utf-8")
    begin, end = "<!-- begin: learning -->", "<!-- end: learning -->"
    assert after.split(begin)[0] == before.split(begin)[0]
    assert after.split(end)[1] == before.split(end)[1]
    block = after.split(begin)[1].split(end)[0]
    assert (
        "Command: `ltlkit compare --experiment learning --rounds 1 --runs 2 --seed 1000 "
        "--method thompson,random`." in block
    )
    assert "Run: 2026-12-23 on " in block
    assert "| **thompson** (default) |" in block and "| random |" in block
    assert '`compare` says: "On learning the fastest method is' in block
    # the other tables are untouched, and the copy still passes the check
    assert _run("--check", "--doc", str(copy)).returncode == 0


def test_an_edit_made_while_a_table_runs_is_kept(tmp_path: Path, monkeypatch) -> None:
    """The document is read again before the table's block is replaced, so prose
    edited during an hour-long run is not written over."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("experiments_doc", SCRIPT)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    monkeypatch.setitem(sys.modules, "experiments_doc", module)  # for its dataclasses
    spec.loader.exec_module(module)
    copy = tmp_path / "experiments.md"
    copy.write_text(DOC.read_text(encoding="utf-8"), encoding="utf-8")

    def run(table: object, args: object) -> str:
        copy.write_text(copy.read_text(encoding="utf-8") + "\nAn edit.\n", encoding="utf-8")
        return "Command: `x`.\nRun: 2026-12-23 on a test.\n"

    assert module.main(["--only", "paper-b", "--doc", str(copy)], run=run) == 0
    after = copy.read_text(encoding="utf-8")
    assert after.endswith("\nAn edit.\n")
    assert "Run: 2026-12-23 on a test." in after.split("<!-- end: paper-b -->")[0]
