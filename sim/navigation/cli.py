"""``ltlkit simulate SPEC`` and ``ltlkit run SPEC`` for a planning mission (a spec with
a ``[workspace]``; ``docs/navigation.md``, "Options"): plan, simulate, monitor, report.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import replace

from sim.navigation.result import NavigationResult

__all__ = ["run_planning_mission", "run_mission", "status_of"]


def status_of(result: NavigationResult) -> int:
    """0 when the run completed and the monitor accepted it, else 1."""
    return 0 if result.completed and result.accepted else 1


def run_mission(mission, *, seed: int = 0, failures: bool | None = None,  # type: ignore[no-untyped-def]
                turns: int | None = None, frame_interval: float | None = None):
    """Plan ``mission`` (:func:`ltlkit.planning.mission.plan`), simulate the plan and
    monitor the trace: ``(plan, result)``, the verdict in the result."""
    from ltlkit.planning.mission import plan as make_plan
    from sim.navigation.executor import simulate_plan
    from sim.navigation.monitor import monitor
    from sim.navigation.settings import nav_settings

    settings = nav_settings(mission.simulation or {}, mission.spec_error, failures=failures,
                            turns=turns, frame_interval=frame_interval)
    plan = make_plan(mission)
    result = simulate_plan(mission, plan, settings, seed=seed)
    return plan, replace(result, verdict=monitor(mission, result))


def run_planning_mission(args: argparse.Namespace, verb: str) -> int | None:
    """Run the verb on a planning mission and return its exit status; None when the
    spec has no ``[workspace]`` (a box-pushing mission)."""
    from ltlkit.cli._common import write_output
    from ltlkit.errors import LtlkitError
    from ltlkit.spec import load_mission

    mission = load_mission(args.spec)
    if mission.workspace is None:
        return None
    if args.frame_interval <= 0 or args.max_frames < 1:
        raise LtlkitError("--frame-interval must be positive and --max-frames at least 1")
    pictures = bool(args.frames or args.gif)
    plan, result = run_mission(
        mission, seed=args.seed, failures=args.failures, turns=args.turns,
        frame_interval=args.frame_interval if pictures else None,
    )
    notes = _pictures(args, mission, plan, result) if pictures else []
    from sim.navigation.report import format_summary, format_trace, result_dict

    if args.format == "json":
        doc = result_dict(result)
        if verb == "run":
            doc = {"mission": mission.name, "plan": plan.to_dict(), "run": doc,
                   "status": status_of(result)}
        write_output(json.dumps(doc, indent=2), args.output)
        return status_of(result)
    from ltlkit.planning.printing import plan_text

    parts = ["plan\n" + plan_text(plan)] if verb == "run" else []
    parts += [format_summary(result), "trace (s)\n" + format_trace(result), *notes]
    write_output("\n\n".join(parts), args.output)
    return status_of(result)


def _pictures(args: argparse.Namespace, mission, plan, result) -> list[str]:  # type: ignore[no-untyped-def]
    from ltlkit.cli._atomic import replacing, replacing_dir
    from ltlkit.planning.workspace_read import workspace_from_mission
    from sim.navigation.render import render_frames, render_gif

    ws = workspace_from_mission(mission)
    assert ws is not None
    lines = []
    if args.frames:
        with replacing_dir(args.frames) as folder:
            paths = render_frames(result, ws, plan, folder, limit=args.max_frames)
        lines.append(f"wrote {len(paths)} frames to {args.frames}")
    if args.gif:
        with replacing(args.gif, "the GIF", default_suffix=".gif") as temp:
            render_gif(result, ws, plan, temp, limit=args.max_frames)
        lines.append(f"wrote {args.gif}")
    return lines
