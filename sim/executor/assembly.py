"""Result assembly: the executor's state at the end of a run as a
:class:`~sim.executor.result.SimulationResult` (docs/simulation.md, "Results")."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from sim.executor.jobs import BoxState
from sim.executor.result import RobotOutcome, SimulationResult, TaskOutcome

if TYPE_CHECKING:
    from sim.executor.executor import Executor

__all__ = ["assemble"]


def assemble(ex: Executor, finished: bool) -> SimulationResult:
    """The run's result; ``finished``: the run settled before the time limit."""
    undone = tuple(
        ex.box_names[k] for k, s in enumerate(ex.box_state) if s is not BoxState.DELIVERED
    )
    delivered = [t for t in ex.delivered_at if t is not None]
    reason = _reason(ex, finished, undone)
    completion = ex.t if reason is None else math.inf
    return SimulationResult(
        mission=ex.mission.name,
        method=ex.method,
        seed=ex.seed,
        trace=tuple(ex.trace),
        completion_time=completion,
        last_delivery=max(delivered) if delivered else None,
        end_time=ex.t,
        steps=ex.step_count,
        successes=ex.successes,
        failures=ex.failures,
        reallocations=ex.reallocations,
        forwards=ex.forwards,
        withdrawals=ex.withdrawals,
        deadlocks=ex.deadlocks,
        tasks=tuple(
            TaskOutcome(
                name=name,
                delivered=ex.delivered_at[k],
                team=ex.delivered_by[k],
                attempts=ex.task_attempts[k],
                reallocations=ex.task_reallocations[k],
            )
            for k, name in enumerate(ex.box_names)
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
            for r in ex.robots
        ),
        attempts=tuple(ex.records),
        undone=undone,
        plan=ex.plan,
        state=ex.state,
        monitor=None if ex.monitor is None else ex.monitor.verdict(),
        layout=ex.layout,
        frames=tuple(ex.frames),
        thrusts=tuple(r.thrust for r in ex.mission.robots),
        needs=tuple(b.need for b in ex.mission.boxes),
        reason=reason,
    )


def _reason(ex: Executor, finished: bool, undone: tuple[str, ...]) -> str | None:
    """Why the run did not complete, or None when it did."""
    if ex.stopped is not None:
        return ex.stopped
    given_up = [f"{ex.box_names[k]} ({why})" for k, why in ex.given_up.items()]
    if given_up:
        return "given up: " + ", ".join(given_up)
    if not finished:
        return f"the time limit ({ex.max_time:.0f} s) was reached" + (
            f" with {', '.join(undone)} undone" if undone else ""
        )
    if undone:  # not reached: a settled run has every box delivered or given up
        return "undone: " + ", ".join(undone)
    if ex.gate is not None:
        return ex.gate.unfinished()
    return None
