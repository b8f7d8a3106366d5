"""``ltlkit allocate``: the table, the ledger it reads (and writes only when asked),
JSON, exit statuses."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from ltlkit.cli import EXIT_STATUS_HELP, main
from reputation.ledger import Ledger

SPECS = Path(__file__).resolve().parents[1] / "specs"


@pytest.fixture
def three(tmp_path):
    spec = tmp_path / "three_robots.toml"
    shutil.copy(SPECS / "three_robots.toml", spec)
    return spec


def _rows(out: str) -> dict[str, list[str]]:
    lines = out.splitlines()
    rows = {}
    for line in lines[2:]:
        if line.startswith("method "):
            break
        cells = line.split()
        rows[cells[0]] = cells[1:]
    return rows


def test_reputation_table_and_no_ledger_written(three, capsys):
    assert main(["allocate", str(three)]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0].split() == [
        "task",
        "robot",
        "or",
        "coalition",
        "score",
        "start",
        "end",
    ]
    rows = _rows(out)
    assert rows["D1"][0] == "R2" and rows["D2"][0] == "R1+R3" and rows["D3"][0] == "R3"
    assert "method reputation: 3 assigned, 0 unassigned" in out
    assert sorted(p.name for p in three.parent.iterdir()) == ["three_robots.toml"]


def test_create_db_saves_the_spec_state_beside_the_spec(three, capsys):
    assert main(["allocate", str(three), "--create-db"]) == 0
    ledger = three.with_suffix(".ledger.sqlite")
    with Ledger(ledger) as led:
        assert led.load_state() is not None  # the spec's initial state was saved


def test_a_named_ledger_that_is_missing_is_an_error(three, tmp_path, capsys):
    db = tmp_path / "typo.sqlite"
    assert main(["allocate", str(three), "--db", str(db)]) == 2
    err = capsys.readouterr().err
    assert f"{db}: there is no ledger" in err and "--create-db" in err
    assert not db.exists()


def test_json_names_every_task(three, capsys):
    assert main(["allocate", str(three), "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["method"] == "reputation" and doc["ledger"] is None
    assert {a["task"]: a["robots"] for a in doc["assignments"]} == {
        "D1": ["R2"], "D2": ["R1", "R3"], "D3": ["R3"]
    }
    assert doc["unassigned"] == []


@pytest.mark.parametrize("method", ["sequence", "simultaneous", "random", "optimal"])
def test_every_method_prints_every_task(three, tmp_path, capsys, method):
    db = tmp_path / "x.sqlite"
    argv = ["allocate", str(three), "--method", method, "--db", str(db), "--seed", "3"]
    assert main([*argv, "--create-db"]) == 0
    rows = _rows(capsys.readouterr().out)
    assert set(rows) == {"D1", "D2", "D3"}
    assert db.exists() and not three.with_suffix(".ledger.sqlite").exists()


def test_auction_on_the_seven_robot_spec(tmp_path, capsys):
    spec = tmp_path / "seven.toml"
    shutil.copy(SPECS / "seven_robots.toml", spec)
    assert main(["allocate", str(spec), "-m", "auction"]) == 0
    rows = _rows(capsys.readouterr().out)
    winners = [rows[f"{k:02d}"][0] for k in range(1, 15)]
    assert winners == ["R5", "R6", "R1", "R7", "R4", "R2", "R3"] * 2


def test_random_seed_changes_the_draw(three, tmp_path, capsys):
    outs = set()
    for seed in range(6):
        main(
            [
                "allocate",
                str(three),
                "-m",
                "random",
                "--seed",
                str(seed),
                "--db",
                str(tmp_path / "r.db"),
                "--create-db",
            ]
        )
        outs.add(capsys.readouterr().out)
    assert len(outs) > 1


def test_box_nobody_can_move_exits_1(tmp_path, capsys):
    spec = tmp_path / "heavy.toml"
    spec.write_text('[[robots]]\nname = "R1"\nthrust = 2\n[[boxes]]\nname = "B"\nneed = 9\n')
    assert main(["allocate", str(spec)]) == 1
    assert "no robot or coalition can move it" in capsys.readouterr().out


def test_bad_input_exits_2_with_file_line_and_key(tmp_path, capsys):
    spec = tmp_path / "bad.toml"
    spec.write_text('[[robots]]\nname = "R1"\nthrust = "strong"\n')
    assert main(["allocate", str(spec)]) == 2
    err = capsys.readouterr().err
    assert f"{spec}:3:" in err and "robots[0].thrust" in err and "Traceback" not in err


def test_unknown_method_and_auction_without_bids_exit_2(three, capsys):
    assert main(["allocate", str(three), "-m", "telepathy"]) == 2
    assert "unknown allocation method" in capsys.readouterr().err
    assert main(["allocate", str(three), "-m", "auction"]) == 2
    assert "bid matrix" in capsys.readouterr().err


def test_foreign_db_exits_2(three, tmp_path, capsys):
    db = tmp_path / "notes.db"
    db.write_text("not a database\n" * 40)
    assert main(["allocate", str(three), "--db", str(db)]) == 2
    assert "not an SQLite database" in capsys.readouterr().err


def test_help_ends_with_exit_statuses(capsys):
    with pytest.raises(SystemExit) as info:
        main(["allocate", "--help"])
    assert info.value.code == 0
    assert EXIT_STATUS_HELP in capsys.readouterr().out


def test_help_lists_exactly_the_allocation_methods() -> None:
    from ltlkit.cli._common import METHODS_TEXT
    from reputation import METHODS

    assert METHODS_TEXT == ", ".join(METHODS)
