"""The ledger's file format: schema, identification, matrices as blobs, upgrades.

``PRAGMA application_id`` is :data:`APPLICATION_ID` and ``PRAGMA user_version`` the
schema version (:data:`SCHEMA_VERSION`).  Matrices are little-endian float64 blobs;
the parameters are not stored (they are configuration, from the spec).

Version 2 adds each robot's initial reputation Ω⁰ (``robot.prior``), the opinions
Γ'(i, j) of the calibrated dynamics (``state.opinion``) and the beta baseline's
evidence (``state.evidence``).  A version-1 ledger is upgraded in place, in one
transaction, when it is opened: Ω⁰ := its stored Ω (the oldest value it has), no
opinions and no evidence yet (``docs/reputation.md``).
"""

from __future__ import annotations

import json
import sqlite3

import numpy as np

from ltlkit.errors import LtlkitError
from reputation.params import ReputationParams
from reputation.state import ReputationState

__all__ = [
    "APPLICATION_ID",
    "SCHEMA_VERSION",
    "SQLITE_MAGIC",
    "SCHEMA",
    "TABLES",
    "upgrade",
    "read_state",
    "write_state",
]

#: ``PRAGMA application_id`` of a ledger: the bytes "LtkR".
APPLICATION_ID = 0x4C746B52
#: ``PRAGMA user_version``: the schema this module reads and writes.
SCHEMA_VERSION = 2

SQLITE_MAGIC = b"SQLite format 3\x00"

SCHEMA = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE robot (
    idx INTEGER PRIMARY KEY,
    name TEXT NOT NULL UNIQUE,
    grp TEXT,
    omega REAL NOT NULL,
    prior REAL
);
CREATE TABLE state (
    id INTEGER PRIMARY KEY CHECK (id = 1),
    t0 REAL NOT NULL,
    clock REAL NOT NULL,
    rounds INTEGER NOT NULL,
    units TEXT NOT NULL,
    drm BLOB NOT NULL,
    gamma BLOB NOT NULL,
    last BLOB NOT NULL,
    psi BLOB NOT NULL,
    psi_time BLOB NOT NULL,
    opinion BLOB,
    evidence BLOB
);
CREATE TABLE outcome (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    round INTEGER NOT NULL,
    t REAL NOT NULL,
    rater TEXT NOT NULL,
    ratee TEXT NOT NULL,
    success INTEGER NOT NULL CHECK (success IN (0, 1)),
    task TEXT,
    mission TEXT
);
"""
TABLES = frozenset({"meta", "robot", "state", "outcome"})


def _blob(a: np.ndarray) -> bytes:
    return np.ascontiguousarray(a, dtype="<f8").tobytes()


def upgrade(db: sqlite3.Connection, version: int) -> None:
    """Bring a ledger of schema ``version`` (1) to :data:`SCHEMA_VERSION`, inside the
    caller's transaction."""
    if version == 1:
        db.execute("ALTER TABLE robot ADD COLUMN prior REAL")
        db.execute("UPDATE robot SET prior = omega")
        db.execute("ALTER TABLE state ADD COLUMN opinion BLOB")
        db.execute("ALTER TABLE state ADD COLUMN evidence BLOB")
        db.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")
        db.execute("UPDATE meta SET value = ? WHERE key = 'schema_version'", (str(SCHEMA_VERSION),))


def read_state(db: sqlite3.Connection, params: ReputationParams) -> ReputationState | None:
    """The stored state, ``None`` if nothing was saved; ``ValueError``/``LtlkitError``
    if the rows do not make a state (the caller names the file)."""
    row = db.execute(
        "SELECT t0, clock, rounds, units, drm, gamma, last, psi, psi_time, opinion, evidence "
        "FROM state"
    ).fetchone()
    robots = db.execute("SELECT name, grp, omega, prior FROM robot ORDER BY idx").fetchall()
    if row is None:
        return None
    t0, clock, rounds, units, *blobs = row
    n = len(robots)
    names = json.loads(units)
    u = len(names)
    shapes = [(n, n), (n, n), (n, n), (u, u), (u, u), (n, n), (n, 2)]
    if blobs[5] is None:  # upgraded from version 1: no opinions yet
        blobs[5] = np.full(n * n, np.nan).astype("<f8").tobytes()
    if blobs[6] is None:  # nor evidence
        blobs[6] = np.zeros(n * 2).astype("<f8").tobytes()
    arrays: list[np.ndarray] = []
    for blob, shape in zip(blobs, shapes, strict=True):
        a = np.frombuffer(blob, dtype="<f8")
        if a.size != shape[0] * shape[1]:
            raise ValueError(f"a matrix has {a.size} entries, expected {shape}")
        arrays.append(a.reshape(shape))
    omega = np.array([r[2] for r in robots], dtype=float)
    prior = np.array([r[2] if r[3] is None else r[3] for r in robots], dtype=float)
    state = ReputationState(
        params=params,
        robots=tuple(r[0] for r in robots),
        groups=tuple(r[1] for r in robots),
        drm=arrays[0],
        gamma=arrays[1],
        last=arrays[2],
        omega=omega,
        psi=arrays[3],
        psi_time=arrays[4],
        opinion=arrays[5],
        evidence=arrays[6],
        prior=prior,
        t0=float(t0),
        clock=float(clock),
        rounds=int(rounds),
    )
    if list(state.units) != names:
        raise LtlkitError("its groups disagree")
    return state


def write_state(db: sqlite3.Connection, state: ReputationState) -> None:
    """Replace the stored state with ``state`` (inside the caller's transaction)."""
    db.execute("DELETE FROM robot")
    db.executemany(
        "INSERT INTO robot (idx, name, grp, omega, prior) VALUES (?, ?, ?, ?, ?)",
        [
            (i, name, grp, float(om), float(pr))
            for i, (name, grp, om, pr) in enumerate(
                zip(state.robots, state.groups, state.omega, state.prior, strict=True)
            )
        ],
    )
    db.execute(
        "INSERT OR REPLACE INTO state VALUES (1, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
        (
            state.t0,
            state.clock,
            state.rounds,
            json.dumps(list(state.units)),
            _blob(state.drm),
            _blob(state.gamma),
            _blob(state.last),
            _blob(state.psi),
            _blob(state.psi_time),
            _blob(state.opinion),
            _blob(state.evidence),
        ),
    )
