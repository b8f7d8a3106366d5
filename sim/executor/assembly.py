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
        ex.box_names[k] for k, s in enumerate(ex.boxes.state) if s is not BoxState.DELIVERED
    )
    delivered = [t for t in ex.boxes.delivered_at if t is not None]
    reason = _reason(ex, finished, undone)
    completion = ex.clock.t if reason is None else math.inf
    return SimulationResult(
        mission=ex.mission.name,
        method=ex.method,
        seed=ex.seed,
        trace=tuple(ex.log.trace),
        completion_time=completion,
        last_delivery=max(delivered) if delivered else None,
        end_time=ex.clock.t,
        steps=ex.clock.step_count,
        successes=ex.tally.successes,
        failures=ex.tally.failures,
        reallocations=ex.tally.reallocations,
        forwards=ex.tally.forwards,
        withdrawals=ex.tally.withdrawals,
        deadlocks=ex.tally.deadlocks,
        tasks=tuple(
            TaskOutcome(
                name=name,
                delivered=ex.boxes.delivered_at[k],
                team=ex.boxes.delivered_by[k],
                attempts=ex.boxes.attempts[k],
                reallocations=ex.boxes.reallocations[k],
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
        attempts=tuple(ex.log.records),
        undone=undone,
        plan=ex.plan,
        state=ex.state,
        monitor=None if ex.monitor is None else ex.monitor.verdict(),
        layout=ex.layout,
        frames=tuple(ex.log.frames),
        thrusts=tuple(r.thrust for r in ex.mission.robots),
        needs=tuple(b.need for b in ex.mission.boxes),
        reason=reason,
    )


def _reason(ex: Executor, finished: bool, undone: tuple[str, ...]) -> str | None:
    """Why the run did not complete, or None when it did."""
    if ex.stopped is not None:
        return ex.stopped
    given_up = [f"{ex.box_names[k]} ({why})" for k, why in ex.boxes.given_up.items()]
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
