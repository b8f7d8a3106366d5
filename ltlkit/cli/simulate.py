"""``ltlkit simulate SPEC`` (one seeded pymunk run: summary and timed trace) and
``ltlkit run SPEC`` (the whole pipeline: check, allocate, simulate, monitor, report)."""

from __future__ import annotations

import argparse
import json

from ltlkit.cli import EXIT_STATUS_HELP
from ltlkit.cli._atomic import replacing, replacing_dir
from ltlkit.cli._common import (
    add_db_option,
    add_format_option,
    add_method_option,
    add_output_option,
    option_groups,
    write_output,
)

__all__ = ["register"]


def _common(p: argparse.ArgumentParser) -> None:
    """The options of ``simulate`` and ``run``."""
    groups = option_groups(p)
    groups.input.add_argument("spec", metavar="SPEC", help="mission spec file (TOML)")
    add_db_option(groups.input, records=True)
    add_method_option(groups.processing)
    groups.processing.add_argument(
        "--seed", metavar="S", type=int, default=0, help="the run's seed (default 0)"
    )
    groups.processing.add_argument(
        "--failures",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="draw breakdowns from the robots' hidden reliabilities "
        "(default: the spec's [simulation] failures, true unless it says otherwise)",
    )
    groups.processing.add_argument(
        "--turns",
        metavar="N",
        type=int,
        default=None,
        help="planning missions (a spec with a [workspace]): turns of each robot's suffix "
        "to drive (default: the spec's [simulation] turns, else 2)",
    )
    add_format_option(groups.output)
    add_output_option(groups.output, captured=False)
    groups.output.add_argument(
        "--frames", metavar="DIR", default=None, help="write PNG frames of the run into DIR"
    )
    groups.output.add_argument(
        "--gif", metavar="FILE", default=None, help="write the run as a GIF"
    )
    groups.output.add_argument(
        "--frame-interval",
        metavar="S",
        type=float,
        default=0.5,
        help="simulated seconds between recorded frames (default 0.5)",
    )
    groups.output.add_argument(
        "--max-frames",
        metavar="N",
        type=int,
        default=300,
        help="at most N pictures, evenly spaced (default 300)",
    )


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the ``simulate`` and ``run`` verbs."""
    p = subparsers.add_parser(
        "simulate",
        help="run a mission once in the pymunk world",
        description=(
            "Allocate the boxes of the mission spec SPEC with the method M, execute the "
            "plan in the pymunk world of §4.1 (robots drive with their thrust and speed, "
            "boxes move only when pushed harder than they need) and print a summary and "
            "the timed event trace.  If the spec has a [task], the trace is monitored "
            "against A_S and each robot's subtask.  Exit status 1 if a task stays undone "
            "or the monitor rejects the trace."
        ),
        epilog=EXIT_STATUS_HELP,
    )
    _common(p)
    p.set_defaults(func=_simulate)
    q = subparsers.add_parser(
        "run",
        help="the whole pipeline: check, allocate, simulate, monitor, report",
        description=(
            "Check that the task of SPEC decomposes into the robots' subtasks, allocate "
            "its boxes, simulate the plan, monitor the trace against A_S and every P_i, "
            "and report.  Exit status 0 when the task decomposes, every box is delivered "
            "and the trace is accepted; 1 otherwise."
        ),
        epilog=EXIT_STATUS_HELP,
    )
    _common(q)
    q.set_defaults(func=_run)


def _pictures(args: argparse.Namespace, result) -> list[str]:  # type: ignore[no-untyped-def]
    lines = []
    if args.frames or args.gif:
        from sim.render import render_frames, render_gif

        if args.frames:
            with replacing_dir(args.frames) as folder:
                paths = render_frames(result, folder, limit=args.max_frames)
            lines.append(f"wrote {len(paths)} frames to {args.frames}")
        if args.gif:
            with replacing(args.gif, "the GIF", default_suffix=".gif") as temp:
                render_gif(result, temp, limit=args.max_frames)
            lines.append(f"wrote {args.gif}")
    return lines


def _interval(args: argparse.Namespace) -> float | None:
    from ltlkit.errors import LtlkitError

    if args.frame_interval <= 0 or args.max_frames < 1:
        raise LtlkitError("--frame-interval must be positive and --max-frames at least 1")
    return args.frame_interval if (args.frames or args.gif) else None


def _status(result) -> int:  # type: ignore[no-untyped-def]
    return 0 if result.completed and result.accepted is not False else 1


def _simulate(args: argparse.Namespace) -> int:
    from sim.navigation.cli import run_planning_mission

    if (status := run_planning_mission(args, "simulate")) is not None:
        return status
    from ltlkit.spec import load_mission
    from reputation.ledger import Ledger
    from sim.pipeline import ledger_state
    from sim.report import format_summary, format_trace, result_dict
    from sim.runner import simulate

    mission = load_mission(args.spec)
    options = dict(
        method=args.method, seed=args.seed, failures=args.failures, frame_interval=_interval(args)
    )
    if args.db is None:
        result = simulate(mission, **options)
    else:
        with Ledger(args.db) as ledger:
            result = simulate(
                mission, state=ledger_state(mission, ledger), ledger=ledger, **options
            )
    notes = _pictures(args, result)
    if args.format == "json":
        write_output(json.dumps(result_dict(result), indent=2), args.output)
    else:
        text = "\n\n".join([format_summary(result), "trace (s)\n" + format_trace(result), *notes])
        write_output(text, args.output)
    return _status(result)


def _run(args: argparse.Namespace) -> int:
    from sim.navigation.cli import run_planning_mission

    if (status := run_planning_mission(args, "run")) is not None:
        return status
    from reputation.verbs import format_plan
    from sim.pipeline import run_mission
    from sim.report import format_summary, format_trace, result_dict

    report = run_mission(
        args.spec,
        method=args.method,
        seed=args.seed,
        failures=args.failures,
        db=args.db,
        frame_interval=_interval(args),
    )
    result = report.result
    if args.format == "json":
        doc = {
            "mission": report.mission.name,
            "decomposition": None if report.check is None else report.check.to_json(),
            "run": None if result is None else result_dict(result),
            "status": report.status,
        }
        write_output(json.dumps(doc, indent=2), args.output)
        if result is not None:
            _pictures(args, result)
        return report.status
    parts = []
    if report.check is None:
        parts.append(f"{report.mission.name}: no [task]: the trace is not monitored")
    else:
        parts.append("check\n" + report.check.text())
    if result is None:
        parts.append("not simulated: the task does not decompose into the robots' subtasks")
    else:
        parts += [
            "plan\n" + format_plan(result.plan),
            format_summary(result),
            "trace (s)\n" + format_trace(result),
            *_pictures(args, result),
        ]
    write_output("\n\n".join(parts), args.output)
    return report.status
