"""Result assembly: the executor's state at the end of a run as a
:class:`~sim.executor.result.SimulationResult` (docs/simulation.md, "Results")."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from sim.executor.jobs import BoxState
from sim.executor.result import RobotOutcome, SimulationResult, TaskOutcome

if TYPE_CHECKING:
    from sim.executor.run import RunState

__all__ = ["assemble"]


def assemble(run: RunState, finished: bool) -> SimulationResult:
    """The run's result; ``finished``: the run settled before the time limit."""
    undone = tuple(
        run.setup.box_names[k] for k, s in enumerate(run.boxes.state) if s is not BoxState.DELIVERED
    )
    delivered = [t for t in run.boxes.delivered_at if t is not None]
    reason = _reason(run, finished, undone)
    completion = run.clock.t if reason is None else math.inf
    return SimulationResult(
        mission=run.setup.mission.name,
        method=run.setup.method,
        seed=run.setup.seed,
        trace=tuple(run.log.trace),
        completion_time=completion,
        last_delivery=max(delivered) if delivered else None,
        end_time=run.clock.t,
        steps=run.clock.step_count,
        successes=run.tally.successes,
        failures=run.tally.failures,
        reallocations=run.tally.reallocations,
        forwards=run.tally.forwards,
        withdrawals=run.tally.withdrawals,
        deadlocks=run.tally.deadlocks,
        tasks=tuple(
            TaskOutcome(
                name=name,
                delivered=run.boxes.delivered_at[k],
                team=run.boxes.delivered_by[k],
                attempts=run.boxes.attempts[k],
                reallocations=run.boxes.reallocations[k],
            )
            for k, name in enumerate(run.setup.box_names)
        ),
        robots=tuple(
            RobotOutcome(
                name=r.name,
                attempts=r.attempts,
                successes=r.successes,
                failures=r.failures,
                breakdowns=r.breakdowns,
                suspended=r.suspended,
            )
            for r in run.robots
        ),
        attempts=tuple(run.log.records),
        undone=undone,
        plan=run.setup.plan,
        state=run.reputation,
        monitor=None if run.monitor is None else run.monitor.verdict(),
        layout=run.setup.layout,
        frames=tuple(run.log.frames),
        thrusts=tuple(r.thrust for r in run.setup.mission.robots),
        needs=tuple(b.need for b in run.setup.mission.boxes),
        reason=reason,
    )


def _reason(run: RunState, finished: bool, undone: tuple[str, ...]) -> str | None:
    """Why the run did not complete, or None when it did."""
    if run.stopped is not None:
        return run.stopped
    given_up = [f"{run.setup.box_names[k]} ({why})" for k, why in run.boxes.given_up.items()]
    if given_up:
        return "given up: " + ", ".join(given_up)
    if not finished:
        return f"the time limit ({run.setup.max_time:.0f} s) was reached" + (
            f" with {', '.join(undone)} undone" if undone else ""
        )
    if undone:  # not reached: a settled run has every box delivered or given up
        return "undone: " + ", ".join(undone)
    if run.gate is not None:
        return run.gate.unfinished()
    return None
