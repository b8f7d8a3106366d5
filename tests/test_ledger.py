"""The SQLite ledger: round trips, transactions, a writer killed mid-write, damaged
and foreign files, and a stateful test against a plain model."""

from __future__ import annotations

import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.stateful import RuleBasedStateMachine, invariant, precondition, rule

from reputation.ledger import (
    APPLICATION_ID,
    SCHEMA_VERSION,
    Ledger,
    LedgerError,
    OutcomeRecord,
    default_ledger_path,
)
from reputation.params import ReputationParams
from reputation.state import ReputationState
from reputation.update import Outcome

ROOT = Path(__file__).resolve().parents[1]
NAMES = ("A", "B", "C", "D")


def _state(params=None):
    return ReputationState.initial(
        NAMES,
        groups=("G", "G", None, "H"),
        omega=(0.81, 0.61, 0.55, 0.48),
        params=params or ReputationParams(),
    )


def _ledger_with_history(path):
    with Ledger(path) as ledger:
        s = _state()
        ledger.save_state(s)
        s = ledger.observe(s, [Outcome("A", "B", True, "D1")], 3.0, mission="m1")
        s = ledger.observe(s, [Outcome("B", "C", False), Outcome("D", "A", True)], 7.5)
    return s


def test_round_trip_and_schema(tmp_path):
    path = tmp_path / "r.sqlite"
    saved = _ledger_with_history(path)
    with Ledger(path, create=False) as ledger:
        assert ledger.schema_version == SCHEMA_VERSION
        assert ledger.load_state(saved.params) == saved
        assert ledger.outcomes() == (
            OutcomeRecord(1, 3.0, "A", "B", True, "D1", "m1"),
            OutcomeRecord(2, 7.5, "B", "C", False, None, None),
            OutcomeRecord(2, 7.5, "D", "A", True, None, None),
        )
    db = sqlite3.connect(path)
    assert db.execute("PRAGMA application_id").fetchone()[0] == APPLICATION_ID
    assert db.execute("PRAGMA user_version").fetchone()[0] == SCHEMA_VERSION
    db.close()


def test_new_ledger_is_empty_and_default_path_is_beside_the_spec(tmp_path):
    with Ledger(tmp_path / "new.sqlite") as ledger:
        assert ledger.load_state() is None and ledger.outcomes() == ()
    assert default_ledger_path(tmp_path / "a" / "m.toml") == tmp_path / "a" / "m.ledger.sqlite"
    with pytest.raises(LedgerError, match="no ledger"):
        Ledger(tmp_path / "absent.sqlite", create=False)
    empty = tmp_path / "empty.sqlite"
    empty.write_bytes(b"")
    with Ledger(empty) as ledger:  # an empty file is a new ledger (SQLite's own reading)
        assert ledger.load_state() is None


@settings(max_examples=20)
@given(
    st.lists(
        st.tuples(
            st.sampled_from(NAMES), st.sampled_from(NAMES), st.booleans(), st.floats(0.0, 20.0)
        ),
        max_size=8,
    )
)
def test_any_history_round_trips(events):
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "h.sqlite"
        s = _state()
        with Ledger(path) as ledger:
            ledger.save_state(s)
            t = 0.0
            for rater, ratee, ok, dt in events:
                if rater == ratee:
                    continue
                t += dt
                s = ledger.observe(s, [Outcome(rater, ratee, ok)], t)
        with Ledger(path) as ledger:
            assert ledger.load_state(s.params) == s
            assert [r.round for r in ledger.outcomes()] == list(range(1, s.rounds + 1))


def _unchanged(path, action):
    before = path.read_bytes()
    with pytest.raises(LedgerError) as info:
        action()
    assert path.read_bytes() == before  # never a silent reset
    assert info.value.file == str(path)
    return info.value


def test_non_sqlite_file_is_a_clear_error(tmp_path):
    path = tmp_path / "notes.sqlite"
    path.write_text("robots pushed boxes\n" * 50)
    err = _unchanged(path, lambda: Ledger(path))
    assert "not an SQLite database" in err.message


def test_foreign_sqlite_file_is_a_clear_error(tmp_path):
    path = tmp_path / "other.db"
    db = sqlite3.connect(path)
    db.execute("CREATE TABLE customers (name TEXT)")
    db.commit()
    db.close()
    err = _unchanged(path, lambda: Ledger(path))
    assert "another application" in err.message and "customers" in err.message


def test_newer_schema_is_a_clear_error(tmp_path):
    path = tmp_path / "r.sqlite"
    _ledger_with_history(path)
    db = sqlite3.connect(path)
    db.execute(f"PRAGMA user_version = {SCHEMA_VERSION + 1}")
    db.commit()
    db.close()
    err = _unchanged(path, lambda: Ledger(path))
    assert "newer" in err.message


def test_damaged_pages_are_a_clear_error(tmp_path):
    path = tmp_path / "r.sqlite"
    _ledger_with_history(path)
    data = bytearray(path.read_bytes())
    page = 4096 if len(data) > 8192 else 1024
    data[page + 8 : 2 * page] = os.urandom(len(data[page + 8 : 2 * page]))
    path.write_bytes(bytes(data))

    def open_and_read():
        with Ledger(path) as ledger:
            ledger.load_state()
            ledger.outcomes()

    _unchanged(path, open_and_read)


def test_truncated_file_is_a_clear_error(tmp_path):
    path = tmp_path / "r.sqlite"
    _ledger_with_history(path)
    path.write_bytes(path.read_bytes()[:1500])

    def open_and_read():
        with Ledger(path) as ledger:
            ledger.load_state()

    _unchanged(path, open_and_read)


def test_inconsistent_state_row_is_a_clear_error(tmp_path):
    path = tmp_path / "r.sqlite"
    _ledger_with_history(path)
    db = sqlite3.connect(path)
    db.execute("UPDATE state SET drm = ?", (np.zeros(3).tobytes(),))
    db.commit()
    db.close()
    with Ledger(path) as ledger:
        with pytest.raises(LedgerError, match="damaged"):
            ledger.load_state()


def test_failed_write_rolls_back_whole(tmp_path):
    path = tmp_path / "r.sqlite"
    saved = _ledger_with_history(path)
    with Ledger(path) as ledger:
        bad = [Outcome("A", "B", True), Outcome(None, "B", True)]  # type: ignore[arg-type]
        with pytest.raises(LedgerError, match="cannot write"):
            ledger.record(_state(), bad, 99.0)
        assert ledger.load_state(saved.params) == saved and len(ledger.outcomes()) == 3


WRITER = textwrap.dedent(
    """
    import sys
    import numpy as np
    from reputation.ledger import Ledger
    from reputation.state import ReputationState
    from reputation.update import Outcome

    names = [f"R{i}" for i in range(60)]
    rng = np.random.default_rng(int(sys.argv[2]))
    with Ledger(sys.argv[1]) as ledger:
        state = ledger.load_state() or ReputationState.initial(names)
        ledger.save_state(state)
        t = state.clock
        while True:
            t += 1.0
            pairs = rng.choice(len(names), size=(40, 2))
            outcomes = [Outcome(names[a], names[(a + 1 + b % 59) % 60], bool(b % 2))
                        for a, b in pairs]
            state = ledger.observe(state, outcomes, t)
            print(state.rounds, flush=True)
    """
)


@pytest.mark.parametrize("delay", [0.0, 0.013, 0.031])
def test_writer_killed_mid_write_leaves_the_last_committed_state(tmp_path, delay):
    path = tmp_path / "killed.sqlite"
    script = tmp_path / "writer.py"
    script.write_text(WRITER)
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
    }
    for run in range(2):  # the second writer continues the first one's ledger
        proc = subprocess.Popen(
            [sys.executable, str(script), str(path), str(run)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=env,
        )
        committed = 0
        deadline = time.monotonic() + 60
        while committed < 5 and time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
            committed = int(line)
        time.sleep(delay)
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
        assert committed >= 5, proc.stderr.read()
        with Ledger(path, create=False) as ledger:
            state = ledger.load_state()
            records = ledger.outcomes()
        assert state is not None and state.rounds >= committed
        # state and outcomes were written together: every stored round is complete
        rounds = [r.round for r in records]
        assert sorted(set(rounds)) == list(range(1, state.rounds + 1))
        assert all(rounds.count(k) == 40 for k in set(rounds))
        assert state.clock == max(r.t for r in records)


class LedgerMachine(RuleBasedStateMachine):
    """The ledger against a model: the last saved state and a list of outcomes."""

    def __init__(self) -> None:
        super().__init__()
        self.dir = tempfile.mkdtemp()
        self.path = Path(self.dir) / "m.sqlite"
        self.ledger = Ledger(self.path)
        self.params = ReputationParams(k=0.1)
        self.state = _state(self.params)
        self.saved: ReputationState | None = None
        self.records: list[OutcomeRecord] = []

    @rule(
        outcomes=st.lists(
            st.tuples(st.sampled_from(NAMES), st.integers(1, 3), st.booleans()),
            min_size=1,
            max_size=3,
        ),
        dt=st.floats(0.0, 30.0),
        mission=st.sampled_from([None, "m1", "m2"]),
    )
    def observe(self, outcomes, dt, mission):
        items = [
            Outcome(r, NAMES[(NAMES.index(r) + k) % len(NAMES)], ok, f"T{k}")
            for r, k, ok in outcomes
        ]
        t = self.state.clock + dt
        self.state = self.ledger.observe(self.state, items, t, mission=mission)
        self.saved = self.state
        self.records += [
            OutcomeRecord(self.state.rounds, t, o.rater, o.ratee, o.success, o.task, mission)
            for o in items
        ]

    @precondition(lambda self: self.saved is not None)
    @rule(ok=st.booleans(), dt=st.floats(0.0, 30.0))
    def round_observe(self, ok, dt):
        """An explicit round: read the stored state, observe, write, all in one."""
        t = self.state.clock + dt
        with self.ledger.round(self.params) as r:
            assert r.state == self.saved
            self.state = r.observe([Outcome("A", "C", ok, "R")], t, mission="rd")
        self.saved = self.state
        self.records.append(OutcomeRecord(self.state.rounds, t, "A", "C", ok, "R", "rd"))

    @rule()
    def aborted_round(self):
        with pytest.raises(KeyError):
            with self.ledger.round(self.params) as r:
                if r.state is not None:
                    r.observe([Outcome("B", "A", True)], r.state.clock + 1.0)
                raise KeyError("the mission stopped")

    @rule()
    def save(self):
        self.ledger.save_state(self.state)
        self.saved = self.state

    @rule()
    def reopen(self):
        self.ledger.close()
        self.ledger = Ledger(self.path, create=False)

    @precondition(lambda self: self.saved is not None)
    @rule()
    def failed_write(self):
        bad = [Outcome("A", "B", True), Outcome(None, "C", False)]  # type: ignore[arg-type]
        with pytest.raises(LedgerError):
            self.ledger.record(_state(self.params), bad, 1e6)

    @invariant()
    def matches_model(self):
        assert self.ledger.outcomes() == tuple(self.records)
        assert self.ledger.load_state(self.params) == self.saved

    def teardown(self):
        self.ledger.close()
        shutil.rmtree(self.dir, ignore_errors=True)


LedgerMachine.TestCase.settings = settings(max_examples=25, stateful_step_count=12)
test_ledger_matches_a_model = LedgerMachine.TestCase
