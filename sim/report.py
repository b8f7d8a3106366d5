"""Plain-text and JSON views of a :class:`~sim.executor.result.SimulationResult`."""

from __future__ import annotations

import math
from typing import Any

from reputation.text_table import format_table
from sim.executor.monitor import MonitorVerdict, TraceVerdict
from sim.executor.result import SimulationResult

__all__ = ["format_summary", "format_trace", "format_verdict", "result_dict"]


def _time(t: float | None) -> str:
    return "-" if t is None or not math.isfinite(t) else f"{t:.2f}"


def format_summary(result: SimulationResult) -> str:
    """What happened: completion, counts, each task and each robot."""
    head = f"mission {result.mission}: method {result.method}, seed {result.seed}: " + (
        f"completed in {result.completion_time:.2f} s"
        if result.completed
        else f"DID NOT COMPLETE (stopped at {result.end_time:.2f} s; undone: "
        f"{', '.join(result.undone) or '-'}): {result.reason or 'unknown'}"
    )
    counts = (
        f"{result.successes} delivered, {result.failures} failed attempts, "
        f"{result.reallocations} reallocations, {result.forwards} FWD; "
        f"last delivery at {_time(result.last_delivery)} s; {result.steps} physics steps"
    )
    tasks = format_table(
        ["task", "delivered (s)", "by", "attempts", "reallocations"],
        [
            [
                t.name,
                _time(t.delivered),
                "+".join(t.team) or "-",
                str(t.attempts),
                str(t.reallocations),
            ]  # fmt: skip
            for t in result.tasks
        ],
    )
    robots = format_table(
        ["robot", "attempts", "delivered", "failed", "broke down", "called away"],
        [
            [
                r.name,
                str(r.attempts),
                str(r.successes),
                str(r.failures),
                str(r.breakdowns),
                str(r.suspended),
            ]  # fmt: skip
            for r in result.robots
        ],
    )
    parts = [head, counts, tasks, robots]
    if result.monitor is not None:
        parts.append(format_verdict(result.monitor, completed=result.completed))
    return "\n\n".join(parts)


def format_trace(result: SimulationResult) -> str:
    """The timed trace, one event a line."""
    return "\n".join(f"{t:10.2f}  {event}" for t, event in result.trace)


def format_verdict(verdict: MonitorVerdict, *, completed: bool = True) -> str:
    """The monitor's verdict; the trace of a run that did not complete, and was never
    rejected, is shown as incomplete (the run says why), not as not accepted."""
    if verdict.accepted:
        head = "monitor: trace ACCEPTED"
    elif not completed and verdict.first_rejection is None:
        head = "monitor: trace incomplete (the run did not complete)"
    else:
        head = "monitor: trace NOT accepted"
    lines = [head, *("  " + v.text() for v in (verdict.task, *verdict.robots))]
    extra = verdict.left_out_text()
    return "\n".join(lines if extra is None else [*lines, "  " + extra])


def _verdict_dict(v: TraceVerdict) -> dict[str, Any]:
    r = v.rejection
    return {
        "name": v.name,
        "accepted": v.accepted,
        "steps": v.steps,
        "state": v.state,
        "rejection": None
        if r is None
        else {
            "index": r.index,
            "time": r.time,
            "event": r.event,
            "state": r.state,
            "expected": list(r.expected),
        },
    }


def result_dict(result: SimulationResult) -> dict[str, Any]:
    """The result as plain data (the ``--format json`` schema)."""
    return {
        "mission": result.mission,
        "method": result.method,
        "seed": result.seed,
        "completed": result.completed,
        "completion_time": result.completion_time if result.completed else None,
        "last_delivery": result.last_delivery,
        "end_time": result.end_time,
        "successes": result.successes,
        "failures": result.failures,
        "reallocations": result.reallocations,
        "forwards": result.forwards,
        "undone": list(result.undone),
        **({} if result.reason is None else {"reason": result.reason}),
        "accepted": result.accepted,
        "trace": [[t, e] for t, e in result.trace],
        "attempts": [
            {
                "task": a.task,
                "team": list(a.team),
                "dispatched": a.dispatched,
                "reached": a.reached,
                "pushing": a.pushing,
                "ended": a.ended,
                "result": a.result,
                "broken": list(a.broken),
            }
            for a in result.attempts
        ],
        "monitor": None
        if result.monitor is None
        else {
            "accepted": result.monitor.accepted,
            "task": _verdict_dict(result.monitor.task),
            "robots": [_verdict_dict(v) for v in result.monitor.robots],
            **({"left_out": list(result.monitor.left_out)} if result.monitor.left_out else {}),
        },
    }
