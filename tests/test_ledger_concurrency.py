"""The ledger's atomic rounds: two processes on one file lose no update; a lock held
past the busy timeout is "locked by another process", never "damaged"; the write lock
is taken before the state is read (a deferred BEGIN fails these tests)."""

from __future__ import annotations

import os
import sqlite3
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from ltlkit.cli import main
from reputation.ledger import SCHEMA_VERSION, Ledger, LedgerError
from reputation.params import ReputationParams
from reputation.state import ReputationState
from reputation.update import Outcome, observe_round

ROOT = Path(__file__).resolve().parents[1]
ENV = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
STEP = 0.004  # small DRM steps, so 100 outcomes never reach a clamp

WORKER = textwrap.dedent(
    """
    import sys
    from reputation.ledger import Ledger
    from reputation.params import ReputationParams
    from reputation.state import ReputationState
    from reputation.update import Outcome

    path, rater, ratee, ok = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4] == "1"
    params = ReputationParams(drm_success=0.004, drm_failure=0.004)
    state = ReputationState.initial(["A", "B", "C", "D"], groups=["G"] * 4, params=params)
    with Ledger(path, timeout=60) as ledger:
        for k in range(100):
            state = ledger.observe(state, [Outcome(rater, ratee, ok)], float(k))
    print(state.rounds)
    """
)


def test_two_processes_times_100_rounds_lose_no_update(tmp_path):
    path = tmp_path / "shared.sqlite"
    script = tmp_path / "worker.py"
    script.write_text(WORKER)
    procs = [
        subprocess.Popen(
            [sys.executable, str(script), str(path), *args],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=ENV,
        )
        for args in (("A", "B", "1"), ("C", "D", "0"))
    ]
    for p in procs:
        out, err = p.communicate(timeout=120)
        assert p.returncode == 0, err
    params = ReputationParams(drm_success=STEP, drm_failure=STEP)
    with Ledger(path, create=False) as ledger:
        state = ledger.load_state(params)
        records = ledger.outcomes()
    assert state is not None and state.rounds == 200
    assert sorted(r.round for r in records) == list(range(1, 201))
    assert state.drm[0, 1] == pytest.approx(0.5 + 100 * STEP)  # every success of A → B
    assert state.drm[2, 3] == pytest.approx(0.5 - 100 * STEP)  # every failure of C → D


def _hold(path: Path, statement: str, seconds: float) -> subprocess.Popen:
    """Another process that holds a lock on ``path`` for ``seconds``."""
    code = textwrap.dedent(
        f"""
        import sqlite3, sys, time
        db = sqlite3.connect({str(path)!r}, isolation_level=None)
        db.execute({statement!r})
        db.execute("UPDATE meta SET value = value WHERE key = 'format'")
        print("held", flush=True)
        time.sleep({seconds})
        db.execute("ROLLBACK")
        """
    )
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert proc.stdout is not None and proc.stdout.readline().strip() == "held"
    return proc


def _ledger(path: Path) -> ReputationState:
    state = ReputationState.initial(["A", "B"], groups=["G", "G"])
    with Ledger(path) as ledger:
        ledger.save_state(state)
    return state


@pytest.mark.parametrize("statement", ["BEGIN IMMEDIATE", "BEGIN EXCLUSIVE"])
def test_a_lock_held_past_the_timeout_is_locked_never_damaged(tmp_path, statement):
    path = tmp_path / "l.sqlite"
    state = _ledger(path)
    holder = _hold(path, statement, 5.0)
    try:
        start = time.monotonic()
        with pytest.raises(LedgerError) as info:
            with Ledger(path, timeout=0.3) as ledger:
                ledger.observe(state, [Outcome("A", "B", True)], 1.0)
        assert "locked by another process" in info.value.message
        assert "damaged" not in str(info.value) and info.value.file == str(path)
        assert time.monotonic() - start < 4.0  # it gave up after the busy timeout
    finally:
        holder.kill()
        holder.wait()
    with Ledger(path) as ledger:  # nothing was written, nothing was damaged
        assert ledger.load_state() == state


def test_the_command_line_says_locked_with_exit_2(tmp_path, monkeypatch, capsys):
    spec = tmp_path / "m.toml"
    spec.write_text(
        '[[robots]]\nname = "A"\nthrust = 3.0\n[[robots]]\nname = "B"\nthrust = 3.0\n'
        '[[boxes]]\nname = "D1"\nneed = 1.0\n'
    )
    db = tmp_path / "m.sqlite"
    assert main(["allocate", str(spec), "--db", str(db), "--create-db"]) == 0
    capsys.readouterr()
    monkeypatch.setattr("reputation.ledger.DEFAULT_TIMEOUT", 0.3)
    holder = _hold(db, "BEGIN EXCLUSIVE", 5.0)
    try:
        assert main(["reputation", str(spec), "--db", str(db)]) == 2
    finally:
        holder.kill()
        holder.wait()
    err = capsys.readouterr().err
    assert "the ledger is locked by another process" in err and str(db) in err
    assert "damaged" not in err and "Traceback" not in err


def test_a_round_takes_the_write_lock_before_it_reads(tmp_path):
    """While one round is open, another cannot even begin (so it cannot read a state
    that is about to change).  With a deferred BEGIN the second round would enter."""
    path = tmp_path / "r.sqlite"
    _ledger(path)
    with Ledger(path) as first, Ledger(path, timeout=0.2) as second:
        with first.round() as r:
            assert r.state is not None
            entered = False
            with pytest.raises(LedgerError, match="locked by another process"):
                with second.round():
                    entered = True
            assert not entered


def test_a_waiting_round_sees_the_committed_one(tmp_path):
    path = tmp_path / "r.sqlite"
    _ledger(path)
    seen: list[int] = []

    def later() -> None:
        with Ledger(path, timeout=10) as ledger, ledger.round() as r:
            assert r.state is not None
            seen.append(r.state.rounds)
            r.observe([Outcome("B", "A", False)], 2.0)

    with Ledger(path) as ledger:
        with ledger.round() as r:
            thread = threading.Thread(target=later)
            thread.start()
            time.sleep(0.3)
            r.observe([Outcome("A", "B", True)], 1.0)
        thread.join(timeout=20)
        assert seen == [1]  # the waiting round read the first one's result
        state = ledger.load_state()
        assert state is not None and state.rounds == 2 and state.clock == 2.0


def test_a_failed_round_changes_nothing(tmp_path):
    path = tmp_path / "r.sqlite"
    state = _ledger(path)
    with Ledger(path) as ledger:
        with pytest.raises(RuntimeError):
            with ledger.round() as r:
                r.observe([Outcome("A", "B", True)], 1.0)
                raise RuntimeError("the mission crashed")
        assert ledger.load_state() == state and ledger.outcomes() == ()


def test_a_round_behind_the_ledger_clock_is_applied_at_the_clock(tmp_path):
    path = tmp_path / "r.sqlite"
    state = _ledger(path)
    with Ledger(path) as ledger:
        ledger.observe(state, [Outcome("A", "B", True)], 50.0)
        new = ledger.observe(state, [Outcome("B", "A", True)], 10.0)  # a stale caller
    assert new.clock == 50.0 and new.rounds == 2
    expected = observe_round(
        observe_round(state, [Outcome("A", "B", True)], 50.0), [Outcome("B", "A", True)], 50.0
    )
    assert new == expected


V1_SCHEMA = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE robot (idx INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, grp TEXT,
    omega REAL NOT NULL);
CREATE TABLE state (id INTEGER PRIMARY KEY CHECK (id = 1), t0 REAL NOT NULL,
    clock REAL NOT NULL, rounds INTEGER NOT NULL, units TEXT NOT NULL, drm BLOB NOT NULL,
    gamma BLOB NOT NULL, last BLOB NOT NULL, psi BLOB NOT NULL, psi_time BLOB NOT NULL);
CREATE TABLE outcome (id INTEGER PRIMARY KEY AUTOINCREMENT, round INTEGER NOT NULL,
    t REAL NOT NULL, rater TEXT NOT NULL, ratee TEXT NOT NULL,
    success INTEGER NOT NULL CHECK (success IN (0, 1)), task TEXT, mission TEXT);
"""


def _v1_ledger(path):
    """A ledger of schema version 1 at ``path``: robots A and B, three rounds."""
    db = sqlite3.connect(path)
    db.executescript(V1_SCHEMA)
    db.execute("INSERT INTO meta VALUES ('format', 'ltlkit reputation ledger')")
    db.execute("INSERT INTO meta VALUES ('schema_version', '1')")
    db.executemany(
        "INSERT INTO robot VALUES (?, ?, ?, ?)", [(0, "A", "G", 0.7), (1, "B", "G", 0.4)]
    )
    two = np.array([[1.0, 0.6], [0.5, 1.0]]).tobytes()
    db.execute(
        "INSERT INTO state VALUES (1, 0.0, 12.0, 3, ?, ?, ?, ?, ?, ?)",
        (
            '["G"]',
            two,
            np.ones(4).tobytes(),
            np.full(4, np.nan).tobytes(),
            np.array([0.55]).tobytes(),
            np.array([12.0]).tobytes(),
        ),
    )
    db.execute("PRAGMA application_id = 1282698066")
    db.execute("PRAGMA user_version = 1")
    db.commit()
    db.close()


def test_a_version_1_ledger_is_upgraded_in_place(tmp_path):
    path = tmp_path / "v1.sqlite"
    _v1_ledger(path)
    with Ledger(path) as ledger:
        assert ledger.schema_version == SCHEMA_VERSION
        state = ledger.load_state()
    assert state is not None and state.rounds == 3 and state.clock == 12.0
    assert np.array_equal(state.prior, [0.7, 0.4]) and np.isnan(state.opinion).all()


def test_a_version_1_ledger_read_only_is_upgraded_in_memory_only(tmp_path):
    path = tmp_path / "v1.sqlite"
    _v1_ledger(path)
    data = path.read_bytes()
    with Ledger(path, read_only=True) as ledger:
        assert ledger.schema_version == SCHEMA_VERSION
        state = ledger.load_state()
        with pytest.raises(LedgerError, match="read-only"):
            ledger.save_state(state)
    assert state is not None and state.rounds == 3 and np.array_equal(state.prior, [0.7, 0.4])
    assert path.read_bytes() == data and sorted(tmp_path.iterdir()) == [path]


class _DeferredLedger(Ledger):
    """A mutant that survived once: a deferred BEGIN takes no lock until it writes."""

    begin = "BEGIN"


def test_the_deferred_begin_mutant_lets_a_second_round_read_a_stale_state(tmp_path):
    """What test_a_round_takes_the_write_lock_before_it_reads guards against: with a
    deferred BEGIN the second round enters and reads the state the first one is about
    to replace (and then fails, or overwrites it)."""
    path = tmp_path / "r.sqlite"
    _ledger(path)
    with _DeferredLedger(path) as first, _DeferredLedger(path, timeout=0.2) as second:
        with first.round() as r:
            assert r.state is not None and r.state.rounds == 0
            entered = []
            with pytest.raises(LedgerError):  # it cannot commit while the first holds SHARED
                with second.round() as stale:
                    entered.append(stale.state.rounds if stale.state else None)
                    stale.observe([Outcome("B", "A", True)], 1.0)
            assert entered == [0]
