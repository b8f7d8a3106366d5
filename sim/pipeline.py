"""The whole pipeline of the design's data flow, as one library call for ``ltlkit run``.

spec → Mission → (A_S, E_1..E_n) → decomposition check → allocation → pymunk run →
runtime monitor → report.  :func:`run_mission` stops after the check when the task
does not decompose (there are no subtasks P_i to execute).  A ledger (``db``) is
opt-in: with one the run starts from its reputation state and records its outcomes;
without one every run starts from the spec's state, so a seed always gives the same
run.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from ltlkit.decomposition import DecompositionReport, decompose
from ltlkit.spec import Mission, load_mission
from reputation.fleet import merge_state, params_from_mission, state_from_mission
from reputation.ledger import Ledger
from reputation.state import ReputationState
from sim.executor.monitor import task_of
from sim.executor.result import SimulationResult
from sim.runner import simulate

__all__ = ["PipelineReport", "run_mission", "ledger_state"]


@dataclass(frozen=True)
class PipelineReport:
    """What :func:`run_mission` found: the check (None without a ``[task]``) and the
    run (None when the task does not decompose)."""

    mission: Mission
    check: DecompositionReport | None
    result: SimulationResult | None

    @property
    def status(self) -> int:
        """0: checked, run to completion and accepted; 1: otherwise."""
        if self.check is not None and not self.check.decomposable:
            return 1
        r = self.result
        return 0 if r is not None and r.completed and r.accepted is not False else 1


def ledger_state(mission: Mission, ledger: Ledger) -> ReputationState:
    """The ledger's state brought up to the spec's fleet, or the spec's (saved), read
    (and written) in one ledger round, so a concurrent first run cannot overwrite it."""
    params = params_from_mission(mission)
    with ledger.round(params) as r:
        if r.state is None:
            r.state = state_from_mission(mission, params)
            return r.state
        return merge_state(r.state, mission, params)


def run_mission(
    spec: str | os.PathLike[str],
    *,
    method: str | None = None,
    seed: int = 0,
    failures: bool | None = None,
    db: str | os.PathLike[str] | None = None,
    frame_interval: float | None = None,
) -> PipelineReport:
    """Check, allocate, simulate and monitor the mission at ``spec``."""
    mission = load_mission(Path(spec))
    check = None
    found = task_of(mission)
    if found is not None:
        check = decompose(found[0], found[1], agents=mission.robot_names())
        if not check.decomposable:
            return PipelineReport(mission, check, None)
    if db is None:
        result = simulate(
            mission, method=method, seed=seed, failures=failures, frame_interval=frame_interval,
            check=check,
        )
    else:
        with Ledger(Path(db)) as ledger:
            result = simulate(
                mission,
                method=method,
                seed=seed,
                failures=failures,
                frame_interval=frame_interval,
                state=ledger_state(mission, ledger),
                ledger=ledger,
                check=check,
            )
    return PipelineReport(mission, check, result)
