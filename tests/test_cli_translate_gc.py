"""``ltlkit translate`` leaves the garbage collector as it found it, also after a bad line."""

from __future__ import annotations

import gc
from pathlib import Path

import pytest

from ltlkit.cli import main


def test_the_collector_is_left_as_found(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "formulas.ltl"
    path.write_text("G F a\nF (\nG(a -> F b)\n", encoding="utf-8")
    frozen, enabled = gc.get_freeze_count(), gc.isenabled()
    assert main(["translate", "-F", str(path), "--stats", "%s"]) == 2  # the bad line
    assert capsys.readouterr().out.split() == ["1", "2"]
    assert (gc.get_freeze_count(), gc.isenabled()) == (frozen, enabled)
