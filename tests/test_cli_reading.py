"""Reading verbs write nothing: ``allocate`` and ``reputation`` leave a spec's folder
as it was, read the ledger beside the spec or at ``--db``, and create one only with
``--create-db`` (docs/cli.md, "Reading verbs write nothing")."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from ltlkit.cli import main
from ltlkit.spec import load_mission
from reputation.fleet import params_from_mission, state_from_mission
from reputation.ledger import Ledger
from reputation.update import Outcome

SPECS = Path(__file__).resolve().parents[1] / "specs"


def _listing(folder: Path) -> dict[str, tuple[int, int]]:
    """Every file below ``folder`` with its size and modification time."""
    return {
        str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
        for p in sorted(folder.rglob("*"))
    }


@pytest.fixture
def spec(tmp_path: Path) -> Path:
    path = tmp_path / "three_robots.toml"
    shutil.copy(SPECS / "three_robots.toml", path)
    return path


@pytest.mark.parametrize("verb", ["allocate", "reputation"])
@pytest.mark.parametrize("fmt", ["text", "json"])
def test_a_reading_verb_leaves_the_folder_unchanged(
    verb: str, fmt: str, spec: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    before = _listing(spec.parent)
    assert main([verb, str(spec), "--format", fmt]) == 0
    assert _listing(spec.parent) == before == {spec.name: before[spec.name]}


@pytest.mark.parametrize("verb", ["allocate", "reputation"])
def test_the_ledger_beside_the_spec_is_read_not_written(
    verb: str, spec: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    mission = load_mission(spec)
    state = state_from_mission(mission, params_from_mission(mission))
    with Ledger(spec.with_suffix(".ledger.sqlite")) as ledger:
        ledger.save_state(state)
        ledger.observe(state, [Outcome("R1", "R2", False)], 10.0)
    before = _listing(spec.parent)
    assert main([verb, str(spec), "--format", "json"]) == 0
    assert '"time": 10.0' in capsys.readouterr().out  # the ledger's clock, not the spec's 0
    assert _listing(spec.parent) == before


def test_create_db_is_the_one_way_to_write(spec: Path, capsys: pytest.CaptureFixture[str]) -> None:
    db = spec.parent / "named.sqlite"
    assert main(["reputation", str(spec), "--db", str(db)]) == 2
    assert "there is no ledger" in capsys.readouterr().err and not db.exists()
    assert main(["reputation", str(spec), "--db", str(db), "--create-db"]) == 0
    assert db.exists()
    before = _listing(spec.parent)
    assert main(["allocate", str(spec), "--db", str(db), "--create-db"]) == 0  # there: read
    assert _listing(spec.parent) == before


@pytest.mark.parametrize("verb", ["simulate", "run"])
def test_a_run_records_only_with_db(
    verb: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = tmp_path / "box_pushing.toml"
    shutil.copy(SPECS / "box_pushing.toml", spec)
    before = _listing(tmp_path)
    assert main([verb, str(spec), "--format", "json"]) == 0
    assert _listing(tmp_path) == before
    db = tmp_path / "runs.sqlite"
    assert main([verb, str(spec), "--db", str(db), "--format", "json"]) == 0
    with Ledger(db) as ledger:
        assert ledger.outcomes()  # the run's outcomes were recorded
