"""The reputation ledger: the state and every collaboration outcome in one SQLite file.

Reputation history must survive across missions, so the state of
:mod:`reputation.state` and each observed :class:`Outcome` persist in a local SQLite
file (stdlib :mod:`sqlite3`; by default beside the spec, see
:func:`default_ledger_path`; the format is :mod:`reputation.ledger_format`).

- A round is an atomic read-modify-write: ``with ledger.round() as r:`` begins one
  ``BEGIN IMMEDIATE`` transaction (the write lock is taken *before* the state is
  read), ``r.state`` is the stored state, ``r.observe(...)`` or ``r.state = ...``
  changes it, and leaving the block writes the state and the round's outcomes and
  commits; an exception rolls everything back.  So two processes sharing a file
  never lose each other's updates.  :meth:`Ledger.observe` is one such round.
- Rollback-journal mode with ``synchronous = FULL``: a process killed mid-write
  leaves the last committed state, which the next open recovers.
- A lock held by another process for longer than the busy timeout (``timeout``,
  :data:`DEFAULT_TIMEOUT` s) is :class:`LedgerError` "the ledger is locked by another
  process", never "damaged".
- A file that is not SQLite, an SQLite file of another application, a newer schema
  or damaged contents raise :class:`LedgerError` naming the file; nothing is ever
  reset or overwritten silently.  An empty or missing file becomes a new ledger.
- ``Ledger(path, read_only=True)`` (the reading verbs, ``ltlkit allocate`` and
  ``ltlkit reputation``) never writes the file: it reads one snapshot of it into
  memory (a version-1 ledger is upgraded there, not on disk); a missing file is
  :class:`LedgerError`, an empty one a ledger with no state; :meth:`Ledger.round`
  and the other writes are refused (docs/cli.md, "Reading verbs write nothing").
"""

from __future__ import annotations

import sqlite3
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from ltlkit.errors import LtlkitError
from reputation.fleet import join_state
from reputation.ledger_format import (
    APPLICATION_ID,
    SCHEMA,
    SCHEMA_VERSION,
    SQLITE_MAGIC,
    TABLES,
    read_state,
    upgrade,
    write_state,
)
from reputation.params import ReputationParams
from reputation.state import ReputationState
from reputation.update import Outcome, observe_round

__all__ = [
    "Ledger",
    "LedgerError",
    "LedgerRound",
    "OutcomeRecord",
    "APPLICATION_ID",
    "SCHEMA_VERSION",
    "DEFAULT_TIMEOUT",
    "default_ledger_path",
    "ledger_exists",
]

#: Seconds to wait for another process's lock before giving up (SQLite's busy timeout).
DEFAULT_TIMEOUT = 10.0


class LedgerError(LtlkitError):
    """A ledger file that is not one, is damaged, is of a newer schema, or is locked."""


@dataclass(frozen=True)
class OutcomeRecord:
    """One stored outcome: the round it belonged to, its time, the pair, S, the task
    and the mission it came from."""

    round: int
    t: float
    rater: str
    ratee: str
    success: bool
    task: str | None = None
    mission: str | None = None


def default_ledger_path(spec: str | Path) -> Path:
    """The ledger beside a spec: ``missions/a.toml`` → ``missions/a.ledger.sqlite``."""
    return Path(spec).with_suffix(".ledger.sqlite")


def ledger_exists(path: str | Path) -> bool:
    """Whether a file (even an empty one) stands at ``path``."""
    return Path(path).is_file()


def _locked(exc: sqlite3.Error) -> bool:
    return isinstance(exc, sqlite3.OperationalError) and (
        "locked" in str(exc) or "busy" in str(exc)
    )


class LedgerRound:
    """The state inside one :meth:`Ledger.round` transaction (see the module docs)."""

    def __init__(self, state: ReputationState | None) -> None:
        self.state = state
        self.loaded = state
        self.rows: list[tuple[int, float, str, str, int, str | None, str | None]] = []

    def observe(
        self, outcomes: Iterable[Outcome], t: float, *, mission: str | None = None
    ) -> ReputationState:
        """Apply a collaboration round to :attr:`state` (which must exist) and queue
        its outcomes.  A round at a time before the ledger's clock (another process
        moved it on) is applied at the clock."""
        if self.state is None:
            raise LtlkitError("the ledger has no state yet: set round.state first")
        items = tuple(outcomes)
        when = max(float(t), self.state.clock)
        new = observe_round(self.state, items, when)
        if new is not self.state:
            self.rows += [
                (new.rounds, when, o.rater, o.ratee, int(bool(o.success)), o.task, mission)
                for o in items
            ]
            self.state = new
        return new


class Ledger:
    """An open ledger file; use as a context manager (``with Ledger(path) as led:``)."""

    #: How a write transaction begins; IMMEDIATE takes the write lock before reading.
    begin = "BEGIN IMMEDIATE"

    def __init__(
        self,
        path: str | Path,
        *,
        create: bool = True,
        timeout: float | None = None,
        read_only: bool = False,
    ) -> None:
        self.path = Path(path)
        self.file = str(path)
        self.timeout = DEFAULT_TIMEOUT if timeout is None else float(timeout)
        self.read_only = read_only
        if self.path.is_dir():
            raise LedgerError("the ledger path is a directory", file=self.file)
        if read_only and not self.path.exists():
            raise LedgerError(
                "there is no ledger at this path, and reading creates none "
                "(--create-db starts one from the spec's state)",
                file=self.file,
            )
        exists = self.path.exists() and self.path.stat().st_size > 0
        if not exists and not create and not read_only:
            raise LedgerError("there is no ledger at this path", file=self.file)
        if exists:
            with open(self.path, "rb") as fh:
                if fh.read(16) != SQLITE_MAGIC:
                    raise LedgerError(
                        "not a reputation ledger: the file is not an SQLite database",
                        file=self.file,
                    )
        try:
            if read_only:
                self._db = self._snapshot(exists)
            else:
                self._db = sqlite3.connect(self.path, timeout=self.timeout, isolation_level=None)
        except sqlite3.Error as exc:
            raise self._error(exc, "cannot open the ledger") from exc
        try:
            self._db.execute("PRAGMA synchronous = FULL")
            self._check_or_create()
        except sqlite3.DatabaseError as exc:
            self._db.close()
            raise self._error(exc, "the ledger is damaged") from exc
        except LedgerError:
            self._db.close()
            raise

    def _snapshot(self, exists: bool) -> sqlite3.Connection:
        """An in-memory copy of the file, read in one read transaction (the file is
        opened read-only; an empty file gives an empty copy)."""
        memory = sqlite3.connect(":memory:", isolation_level=None)
        if not exists:
            return memory
        uri = f"{self.path.resolve().as_uri()}?mode=ro"
        source = sqlite3.connect(uri, uri=True, timeout=self.timeout, isolation_level=None)
        try:
            source.execute("BEGIN")
            source.execute("SELECT count(*) FROM sqlite_master").fetchone()
            source.backup(memory)
            source.execute("COMMIT")
        except sqlite3.Error:
            memory.close()
            raise
        finally:
            source.close()
        return memory

    def _refuse_writes(self) -> None:
        if self.read_only:
            raise LedgerError("the ledger was opened read-only", file=self.file)

    def _error(self, exc: sqlite3.Error, what: str) -> LedgerError:
        if _locked(exc):
            return LedgerError(
                f"the ledger is locked by another process (waited {self.timeout:g} s); "
                "try again when it has finished",
                file=self.file,
            )
        return LedgerError(f"{what}: {exc}", file=self.file)

    # -- opening

    def _tables(self) -> set[str]:
        return {r[0] for r in self._db.execute("SELECT name FROM sqlite_master WHERE type='table'")}

    def _check_or_create(self) -> None:
        app = self._db.execute("PRAGMA application_id").fetchone()[0]
        version = self._db.execute("PRAGMA user_version").fetchone()[0]
        tables = self._tables()
        if app == 0 and version == 0 and not tables:
            with self._transaction():
                if not self._tables():  # another process may have created it meanwhile
                    for statement in SCHEMA.split(";"):
                        if statement.strip():
                            self._db.execute(statement)
                    self._db.execute(
                        "INSERT INTO meta VALUES ('format', 'ltlkit reputation ledger'), "
                        "('schema_version', ?)",
                        (str(SCHEMA_VERSION),),
                    )
                    self._db.execute(f"PRAGMA application_id = {APPLICATION_ID}")
                    self._db.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")
            return
        if app != APPLICATION_ID:
            raise LedgerError(
                f"not a reputation ledger: an SQLite database of another application "
                f"(application id {app:#x}, tables {', '.join(sorted(tables)) or 'none'})",
                file=self.file,
            )
        if version > SCHEMA_VERSION:
            raise LedgerError(
                f"the ledger has schema version {version}, newer than this ltlkit reads "
                f"({SCHEMA_VERSION}); upgrade ltlkit",
                file=self.file,
            )
        if version not in (1, SCHEMA_VERSION) or not TABLES <= tables:
            raise LedgerError(
                f"the ledger is damaged: schema version {version}, tables "
                f"{', '.join(sorted(tables)) or 'none'}",
                file=self.file,
            )
        check = self._db.execute("PRAGMA quick_check").fetchone()[0]
        if check != "ok":
            raise LedgerError(f"the ledger is damaged: {check}", file=self.file)
        if version < SCHEMA_VERSION:
            with self._transaction():
                current = self._db.execute("PRAGMA user_version").fetchone()[0]
                if current < SCHEMA_VERSION:
                    upgrade(self._db, current)

    @contextmanager
    def _transaction(self) -> Iterator[None]:
        """One write transaction: committed whole or, on any error, rolled back whole
        (of the in-memory copy, for a read-only ledger: the file is not touched)."""
        try:
            self._db.execute(self.begin)
        except sqlite3.Error as exc:
            raise self._error(exc, "cannot write the ledger") from exc
        try:
            yield
            self._db.execute("COMMIT")
        except BaseException as exc:
            if self._db.in_transaction:
                self._db.execute("ROLLBACK")
            if isinstance(exc, sqlite3.Error):
                raise self._error(exc, "cannot write the ledger") from exc
            raise

    def close(self) -> None:
        self._db.close()

    def __enter__(self) -> Ledger:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- reading

    @property
    def schema_version(self) -> int:
        return int(self._db.execute("PRAGMA user_version").fetchone()[0])

    def load_state(self, params: ReputationParams | None = None) -> ReputationState | None:
        """The stored state with ``params`` (default parameters if none), or ``None``
        if nothing has been saved yet.  (Inside no transaction: to change it, use
        :meth:`round`.)"""
        try:
            return read_state(self._db, params or ReputationParams())
        except sqlite3.DatabaseError as exc:
            raise self._error(exc, "the ledger is damaged") from exc
        except (LtlkitError, ValueError, TypeError) as exc:
            raise LedgerError(f"the ledger's state is damaged: {exc}", file=self.file) from exc

    def outcomes(self) -> tuple[OutcomeRecord, ...]:
        """Every stored outcome, oldest first."""
        try:
            rows = self._db.execute(
                "SELECT round, t, rater, ratee, success, task, mission FROM outcome ORDER BY id"
            ).fetchall()
        except sqlite3.DatabaseError as exc:
            raise self._error(exc, "the ledger is damaged") from exc
        return tuple(OutcomeRecord(r[0], r[1], r[2], r[3], bool(r[4]), r[5], r[6]) for r in rows)

    # -- writing

    @contextmanager
    def round(self, params: ReputationParams | None = None) -> Iterator[LedgerRound]:
        """One atomic read-modify-write of the state (see the module docs)."""
        self._refuse_writes()
        with self._transaction():
            current = self.load_state(params)
            r = LedgerRound(current)
            yield r
            if r.state is not None and (r.state is not current or r.rows):
                self._insert(r.rows)
                write_state(self._db, r.state)

    def _insert(self, rows: list[tuple[int, float, str, str, int, str | None, str | None]]) -> None:
        self._db.executemany(
            "INSERT INTO outcome (round, t, rater, ratee, success, task, mission) "
            "VALUES (?, ?, ?, ?, ?, ?, ?)",
            rows,
        )

    def save_state(self, state: ReputationState) -> None:
        """Replace the stored state with ``state``, in one transaction."""
        self._refuse_writes()
        with self._transaction():
            write_state(self._db, state)

    def record(
        self,
        state: ReputationState,
        outcomes: Iterable[Outcome],
        t: float,
        *,
        mission: str | None = None,
    ) -> None:
        """Store a round's ``outcomes`` at time ``t`` and ``state``, the state after
        them, in one transaction (blind: use :meth:`observe` or :meth:`round` to
        build on what is stored)."""
        rows = [
            (state.rounds, float(t), o.rater, o.ratee, int(bool(o.success)), o.task, mission)
            for o in outcomes
        ]
        self._refuse_writes()
        with self._transaction():
            self._insert(rows)  # type: ignore[arg-type]
            write_state(self._db, state)

    def observe(
        self,
        state: ReputationState,
        outcomes: Iterable[Outcome],
        t: float,
        *,
        mission: str | None = None,
    ) -> ReputationState:
        """One atomic round: the *stored* state (``state`` if none is; joined with
        ``state``'s robots and parameters) after ``outcomes`` at ``t`` (or at the
        stored clock, if another process moved it past t); returns it."""
        items = tuple(outcomes)
        if not items:
            return state
        with self.round(state.params) as r:
            r.state = state if r.state is None else join_state(r.state, state)
            return r.observe(items, t, mission=mission)
