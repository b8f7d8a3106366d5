"""``ltlkit reputation``: DRM, Ω, Ψ tables from the ledger, and the plot."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from ltlkit.cli import EXIT_STATUS_HELP, main
from ltlkit.spec import load_mission
from reputation.fleet import params_from_mission, state_from_mission
from reputation.ledger import Ledger
from reputation.update import Outcome

SPECS = Path(__file__).resolve().parents[1] / "specs"


@pytest.fixture
def seven(tmp_path):
    spec = tmp_path / "seven_robots.toml"
    shutil.copy(SPECS / "seven_robots.toml", spec)
    return spec


def _section(out: str, title: str) -> list[list[str]]:
    block = out.split(title, 1)[1].strip().split("\n\n")[0].splitlines()
    return [line.split() for line in block[2:]]


def test_tables_show_the_spec_state(seven, capsys):
    assert main(["reputation", str(seven)]) == 0
    out = capsys.readouterr().out
    drm = _section(out, "DRM (row rates column, eq. 10)")
    mission = load_mission(seven)
    assert [row[0] for row in drm] == list(mission.robot_names())
    assert [float(x) for x in drm[0][1:]] == list(mission.drm[0])
    omega = _section(out, "individual reputation Ω (eq. 8)")
    assert [float(row[2]) for row in omega] == [r.reputation for r in mission.robots]
    assert "group reputation Ψ" in out


def test_tables_follow_the_ledger(seven, capsys):
    mission = load_mission(seven)
    state = state_from_mission(mission, params_from_mission(mission))
    with Ledger(seven.with_suffix(".ledger.sqlite")) as ledger:
        ledger.save_state(state)
        ledger.observe(state, [Outcome("R5", "R1", False)], 10.0)
    assert main(["reputation", str(seven)]) == 0
    out = capsys.readouterr().out
    drm = _section(out, "DRM (row rates column, eq. 10)")
    assert float(drm[4][1]) == pytest.approx(mission.drm[4][0] - 0.05)  # §4.1: −0.05
    assert "after 1 rounds" in out


def test_plot_writes_a_png(seven, tmp_path, capsys):
    png = tmp_path / "curves.png"
    assert main(["reputation", str(seven), "--plot", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "attenuation curves written" in capsys.readouterr().out


def test_plot_to_unwritable_place_exits_2(seven, tmp_path, capsys):
    assert main(["reputation", str(seven), "--plot", str(tmp_path / "no" / "dir" / "c.png")]) == 2
    assert "cannot write the plot" in capsys.readouterr().err


def test_group_change_against_the_ledger_exits_2(seven, capsys):
    assert main(["reputation", str(seven), "--create-db"]) == 0
    capsys.readouterr()
    seven.write_text(seven.read_text().replace('group = "G"', 'group = "H"', 1))
    assert main(["reputation", str(seven)]) == 2
    assert "in group 'G' in the ledger" in capsys.readouterr().err


def test_newcomer_in_the_spec_joins_the_ledger_state(tmp_path, capsys):
    spec = tmp_path / "fleet.toml"
    robot = '[[robots]]\nname = "{}"\nthrust = 3\nreputation = {}\ngroup = "G"\n'
    spec.write_text(robot.format("R1", 0.8) + robot.format("R2", 0.6))
    assert main(["reputation", str(spec), "--create-db"]) == 0
    with Ledger(spec.with_suffix(".ledger.sqlite")) as ledger:
        state = ledger.load_state()
        ledger.observe(state, [Outcome("R1", "R2", True)], 5.0)
    spec.write_text(spec.read_text() + robot.format("R3", 0.3))
    capsys.readouterr()
    assert main(["reputation", str(spec)]) == 0
    omega = _section(capsys.readouterr().out, "individual reputation Ω (eq. 8)")
    assert [row[0] for row in omega] == ["R1", "R2", "R3"]
    assert float(omega[0][2]) == 0.8 and float(omega[2][2]) == 0.3  # R3 joins as given
    assert float(omega[1][2]) != 0.6  # R2's history in the ledger is kept


def test_help_ends_with_exit_statuses(capsys):
    with pytest.raises(SystemExit):
        main(["reputation", "--help"])
    assert EXIT_STATUS_HELP in capsys.readouterr().out


def _ranking(out: str) -> list[list[str]]:
    block = out.split("learned ranking", 1)[1].splitlines()
    return [line.split() for line in block[3:] if line and line[0].isdigit()]


def test_the_learned_ranking_stands_beside_the_hidden_reliabilities(seven, capsys):
    """After outcomes drawn against the reliabilities' order, the ranking follows them."""
    mission = load_mission(seven)
    state = state_from_mission(mission, params_from_mission(mission))
    names = mission.robot_names()
    with Ledger(seven.with_suffix(".ledger.sqlite")) as ledger:
        ledger.save_state(state)
        t = 0.0
        for _ in range(40):  # R4 fails every time, R1 always succeeds, for commander R5
            t += 30.0
            ledger.observe(state, [Outcome("R5", "R4", False), Outcome("R5", "R1", True)], t)
    assert main(["reputation", str(seven)]) == 0
    out = capsys.readouterr().out
    rows = _ranking(out)
    assert sorted(r[1] for r in rows) == sorted(names)
    assert rows[0][1] == "R1" and rows[-1][1] == "R4"
    rel = {r.name: r.reliability for r in mission.robots}
    assert [float(r[5]) for r in rows] == [rel[r[1]] for r in rows]
    assert "Spearman ρ(mean Γ, hidden reliability) =" in out


def test_no_reliability_column_when_the_spec_gives_none(tmp_path, capsys):
    spec = tmp_path / "m.toml"
    spec.write_text(
        '[[robots]]\nname = "A"\nthrust = 3.0\n[[robots]]\nname = "B"\nthrust = 3.0\n'
        '[[boxes]]\nname = "D1"\nneed = 1.0\n'
    )
    assert main(["reputation", str(spec)]) == 0
    out = capsys.readouterr().out
    assert "learned ranking" in out and "reliability" not in out and "Spearman" not in out


def test_a_bad_db_is_one_clear_paragraph(seven, tmp_path, capsys):
    bad = tmp_path / "notes.sqlite"
    bad.write_text("not a ledger\n" * 40)
    assert main(["reputation", str(seven), "--db", str(bad)]) == 2
    err = capsys.readouterr().err
    assert str(bad) in err and "not an SQLite database" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_a_bad_dynamics_names_the_file_and_key(seven, capsys):
    text = seven.read_text().replace("[reputation]\n", '[reputation]\ndynamics = "literal"\n')
    seven.write_text(text)
    assert main(["reputation", str(seven)]) == 2
    err = capsys.readouterr().err
    assert str(seven) in err and "reputation.dynamics" in err and "calibrated" in err
    assert "Traceback" not in err
