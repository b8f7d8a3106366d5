"""ltlkit.cli._atomic: a file is written whole or not at all."""

from __future__ import annotations

from pathlib import Path

import pytest

from ltlkit.cli._atomic import replacing, replacing_dir, write_file
from ltlkit.errors import LtlkitError


def test_write_file_replaces_whole_and_keeps_the_mode(tmp_path: Path) -> None:
    target = tmp_path / "a.txt"
    target.write_text("old", encoding="utf-8")
    target.chmod(0o640)
    write_file(target, "new\n")
    assert target.read_text(encoding="utf-8") == "new\n"
    assert target.stat().st_mode & 0o777 == 0o640
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]


def test_a_failing_writer_leaves_the_target_and_no_temporary(tmp_path: Path) -> None:
    target = tmp_path / "plot.png"
    target.write_bytes(b"old")
    with pytest.raises(RuntimeError), replacing(target) as temp:
        assert temp.parent == tmp_path and temp.suffix == ".png" and temp != target
        temp.write_bytes(b"half")
        raise RuntimeError("the writer failed")
    assert target.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["plot.png"]


def test_a_writer_error_names_the_target_not_the_temporary(tmp_path: Path) -> None:
    target = tmp_path / "x.svg"
    with pytest.raises(LtlkitError) as info, replacing(target) as temp:
        raise LtlkitError("cannot write the plot: nope", file=str(temp))
    assert info.value.file == str(target)


def test_a_bare_name_gets_the_default_suffix_for_the_writer(tmp_path: Path) -> None:
    with replacing(tmp_path / "chart", default_suffix=".png") as temp:
        assert temp.suffix == ".png"
        temp.write_bytes(b"png")
    assert (tmp_path / "chart").read_bytes() == b"png"


def test_a_folder_or_a_missing_folder_is_an_error(tmp_path: Path) -> None:
    with pytest.raises(LtlkitError, match="it is a folder"), replacing(tmp_path):
        pass
    with pytest.raises(LtlkitError) as info:
        with replacing(tmp_path / "no" / "x.png", make_folder=False) as temp:
            temp.write_bytes(b"x")
    assert info.value.file == str(tmp_path / "no" / "x.png")


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
def test_a_full_device_is_an_error() -> None:
    with pytest.raises(LtlkitError, match="No space left on device"):
        write_file("/dev/full", "x" * 100)
    assert Path("/dev/full").is_char_device()


def test_text_that_is_not_unicode_is_an_error(tmp_path: Path) -> None:
    with pytest.raises(LtlkitError, match="not Unicode"):
        write_file(tmp_path / "a.txt", "x\udc80")
    assert not (tmp_path / "a.txt").exists()


def test_frames_appear_only_when_all_are_written(tmp_path: Path) -> None:
    target = tmp_path / "frames"
    with pytest.raises(RuntimeError), replacing_dir(target) as folder:
        (folder / "frame_0000.png").write_bytes(b"1")
        raise RuntimeError("the renderer failed")
    assert list(target.iterdir()) == []
    with replacing_dir(target) as folder:
        (folder / "frame_0000.png").write_bytes(b"1")
        (folder / "frame_0001.png").write_bytes(b"2")
    assert sorted(p.name for p in target.iterdir()) == ["frame_0000.png", "frame_0001.png"]
    assert [p.name for p in tmp_path.iterdir()] == ["frames"]
