"""``ltlkit simulate`` and ``ltlkit run``: reports, exit statuses, pictures, the ledger."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from ltlkit.cli import EXIT_STATUS_HELP, main
from reputation.ledger import Ledger

SPECS = Path(__file__).resolve().parents[1] / "specs"


@pytest.fixture
def box_pushing(tmp_path: Path) -> Path:
    spec = tmp_path / "box_pushing.toml"
    shutil.copy(SPECS / "box_pushing.toml", spec)
    return spec


def test_run_checks_allocates_simulates_and_accepts(box_pushing: Path, capsys) -> None:
    assert main(["run", str(box_pushing)]) == 0
    out = capsys.readouterr().out
    assert "box-pushing: decomposable" in out
    assert "monitor: trace ACCEPTED" in out
    lines = out.splitlines()
    trace = lines[lines.index("trace (s)") + 1 :]
    assert trace[0].split() == ["0.00", "h1"] and trace[-1].split()[1] == "r"
    assert any(line.endswith("R1R3 on D2") for line in trace)
    assert not list(box_pushing.parent.glob("*.sqlite"))  # no ledger unless asked


def test_a_breakdown_the_task_has_no_room_for_does_not_complete(box_pushing: Path, capsys) -> None:
    """The paper's A_S has one FWD; after a breakdown the robots' automata allow no
    second one, so the run waits, stops and says why: never a rejected trace."""
    assert main(["simulate", str(box_pushing), "--failures", "--seed", "1"]) == 1
    out = capsys.readouterr().out
    assert "DID NOT COMPLETE" in out and "does not allow 'FWD'" in out
    assert "monitor: trace incomplete (the run did not complete)" in out
    assert "REJECTED" not in out and "NOT accepted" not in out


def test_simulate_json_for_a_mission_without_a_task(capsys) -> None:
    spec = str(SPECS / "seven_robots.toml")
    assert main(["simulate", spec, "--method", "auction", "--seed", "2", "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["completed"] and doc["successes"] == 14 and doc["accepted"] is None
    assert doc["trace"][-1][1] == "r" and doc["method"] == "auction"


def test_run_stops_at_a_task_that_does_not_decompose(capsys) -> None:
    assert main(["run", str(SPECS / "exclusive_push.toml")]) == 1
    out = capsys.readouterr().out
    assert "NOT decomposable" in out and "not simulated" in out


def test_bad_input_is_status_2(box_pushing: Path, capsys) -> None:
    assert main(["simulate", str(box_pushing), "--method", "fastest"]) == 2
    assert "unknown allocation method 'fastest'" in capsys.readouterr().err
    assert main(["simulate", str(box_pushing.parent / "missing.toml")]) == 2
    assert main(["run", str(box_pushing), "--frames", "x", "--frame-interval", "0"]) == 2


def test_frames_and_gif(box_pushing: Path, tmp_path: Path, capsys) -> None:
    frames, gif = tmp_path / "frames", tmp_path / "run.gif"
    args = ["simulate", str(box_pushing), "--frames", str(frames), "--gif", str(gif)]
    assert main([*args, "--max-frames", "3", "--frame-interval", "5"]) == 0
    pngs = sorted(frames.glob("frame_*.png"))
    assert len(pngs) == 3 and pngs[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert gif.read_bytes()[:6] == b"GIF89a"
    assert "wrote 3 frames" in capsys.readouterr().out


def test_the_ledger_is_opt_in_and_grows(box_pushing: Path, tmp_path: Path, capsys) -> None:
    db = tmp_path / "rep.sqlite"
    assert main(["simulate", str(box_pushing), "--db", str(db)]) == 0
    with Ledger(db) as ledger:
        first = len(ledger.outcomes())
        clock = ledger.load_state().clock  # type: ignore[union-attr]
    assert first > 0 and clock > 0
    assert main(["run", str(box_pushing), "--db", str(db)]) == 0
    with Ledger(db) as ledger:
        assert len(ledger.outcomes()) == 2 * first
        assert ledger.load_state().clock > clock  # type: ignore[union-attr]


@pytest.mark.parametrize("verb", ["simulate", "run"])
def test_help_ends_with_the_exit_statuses(verb: str, capsys) -> None:
    with pytest.raises(SystemExit):
        main([verb, "--help"])
    assert EXIT_STATUS_HELP in capsys.readouterr().out.replace("\n", " ")


def test_compare_shows_a_method_that_never_completes_and_exits_1(tmp_path: Path, capsys) -> None:
    """Box X needs 100 N, more than the one robot has, so X stays
    undone in every run: DID NOT COMPLETE, exit status 1."""
    spec = tmp_path / "never.toml"
    spec.write_text(
        'name = "never"\n[[robots]]\nname = "A"\nthrust = 3.0\nspeed = 0.2\n'
        '[[boxes]]\nname = "Y"\nneed = 1.0\ndistance = 0.3\n'
        '[[boxes]]\nname = "X"\nneed = 100.0\ndistance = 0.3\n',
        encoding="utf-8",
    )
    status = main(
        ["compare", str(spec), "--runs", "2", "-m", "sequence", "-j", "1", "--no-progress"]
    )
    out = capsys.readouterr().out
    assert status == 1
    assert "DID NOT COMPLETE" in out and "2 of 2 runs DID NOT COMPLETE" in out
