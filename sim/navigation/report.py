"""Plain-text and JSON views of a :class:`~sim.navigation.result.NavigationResult`
(``docs/navigation.md``, "Output")."""

from __future__ import annotations

import math
from typing import Any

from reputation.text_table import format_table
from sim.navigation.result import NavigationResult

__all__ = ["format_summary", "format_trace", "format_verdict", "result_dict"]


def format_summary(result: NavigationResult) -> str:
    """Completion, counts and one row per robot."""
    head = f"mission {result.mission} ({result.kind}), seed {result.seed}, " + (
        f"failures {'on' if result.failures else 'off'}, {result.turns} turns: ")
    if result.completed:
        head += f"completed in {result.end_time:.2f} s"
    else:
        head += f"DID NOT COMPLETE (stopped at {result.end_time:.2f} s): {result.reason}"
    gap = "no two robots came near" if not math.isfinite(result.min_gap) else (
        f"closest approach {result.min_gap * 1000:+.0f} mm between discs")
    counts = (f"{result.steps} physics steps, {result.contacts} robot-robot contacts, {gap}, "
              f"{len(result.events)} task events; {result.wall_time:.2f} s wall")
    rows = [
        [r.name, str(len(r.steps)), str(len(r.events)), f"{r.waited():.1f}",
         str(r.count("breakdown")), str(r.count("blocked") + r.count("stuck")),
         str(r.count("replan")), f"{r.distance:.1f}", str(r.turns), "yes" if r.done else "no"]
        for r in result.robots
    ]
    table = format_table(["robot", "steps", "events", "waited (s)", "breakdowns", "blocked",
                          "replans", "driven (m)", "turns", "done"], rows)
    parts = [head, counts, table]
    parts.append(format_verdict(result))
    return "\n\n".join(parts)


def format_verdict(result: NavigationResult) -> str:
    v = result.verdict
    if v is None:
        return "monitor: not judged (the run did not complete)"
    head = "monitor: ACCEPTED" if v.accepted else f"monitor: REJECTED: {v.reason}"
    lines = [head, *("  " + x for x in v.lines)]
    if v.left_out:
        shown = ", ".join(v.left_out[:8]) + (", ..." if len(v.left_out) > 8 else "")
        lines.append(f"  left out ({len(v.left_out)} region entries that are no task event): "
                     f"{shown}")
    return "\n".join(lines)


def format_trace(result: NavigationResult, limit: int = 400) -> str:
    """The timed trace: steps, task events and incidents, at most ``limit`` lines."""
    rows = result.trace()
    lines = [f"{t:9.2f}  {who:<8} {what}" for t, who, what in rows[:limit]]
    if len(rows) > limit:
        lines.append(f"... {len(rows) - limit} more lines (--format json has them all)")
    return "\n".join(lines)


def result_dict(result: NavigationResult) -> dict[str, Any]:
    """The JSON shape of a run."""
    v = result.verdict
    return {
        "mission": result.mission,
        "kind": result.kind,
        "seed": result.seed,
        "failures": result.failures,
        "turns": result.turns,
        "completed": result.completed,
        "reason": result.reason or None,
        "end_time": result.end_time,
        "physics_steps": result.steps,
        "contacts": result.contacts,
        "closest_approach": result.min_gap if math.isfinite(result.min_gap) else None,
        "robots": {
            r.name: {
                "steps": [{"time": s.time, "region": s.region, "kind": s.kind} for s in r.steps],
                "events": list(r.events),
                "incidents": [{"time": x.time, "kind": x.kind, "detail": x.detail,
                               "duration": x.duration} for x in r.incidents],
                "waited": r.waited(),
                "distance": r.distance,
                "suffix": list(r.suffix),
                "turns": r.turns,
                "done": r.done,
            }
            for r in result.robots
        },
        "events": [{"time": e.time, "event": e.event, "region": e.region,
                    "robots": list(e.robots), "waits": list(e.waits)} for e in result.events],
        "monitor": None if v is None else {
            "accepted": v.accepted, "lines": list(v.lines), "reason": v.reason or None,
            "left_out": list(v.left_out),
        },
    }
