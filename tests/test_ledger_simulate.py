"""``ltlkit simulate --db``: two processes on one ledger lose no round."""

from __future__ import annotations

import os
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

from reputation.ledger import Ledger

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "specs" / "box_pushing.toml"


def test_two_simulations_on_one_ledger_keep_every_round(tmp_path):
    db = tmp_path / "shared.sqlite"
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
    }
    procs = [
        subprocess.Popen(
            [
                sys.executable,
                "-m",
                "ltlkit",
                "simulate",
                str(SPEC),
                "--seed",
                str(seed),
                "--db",
                str(db),
            ],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            text=True,
            env=env,
        )
        for seed in (0, 1)
    ]
    for p in procs:
        _, err = p.communicate(timeout=600)
        assert p.returncode in (0, 1), err  # 2 would be a ledger error
    with Ledger(db, create=False) as ledger:
        state = ledger.load_state()
        records = ledger.outcomes()
    assert state is not None and records
    rounds: dict[int, set[tuple[float, str | None]]] = defaultdict(set)
    for r in records:
        rounds[r.round].add((r.t, r.task))
    # every round of both runs is stored under its own number: none was overwritten
    assert sorted(rounds) == list(range(1, state.rounds + 1))
    assert all(len(v) == 1 for v in rounds.values())
    assert state.clock == max(r.t for r in records)
