"""``ltlkit plan SPEC [--format text|json] [-o FILE]``: every robot's least-cost plan.

Parses its options, calls :func:`ltlkit.planning.mission.plan` and prints the plan
(:mod:`ltlkit.planning.printing`); warnings go to standard error.
"""

from __future__ import annotations

import argparse
import math
import sys

from ltlkit.cli import EXIT_STATUS_HELP
from ltlkit.cli._common import (
    add_format_option,
    add_output_option,
    add_parallel_options,
    option_groups,
)

__all__ = ["register"]


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = subparsers.add_parser(
        "plan",
        help="synthesise each robot's plan over the mission's workspace",
        description=(
            "Plan the mission spec SPEC over its [workspace]: for each robot with a task "
            "(LTL over the regions' atoms), the least-cost lasso prefix · suffix^ω of "
            "regions whose word satisfies the task, cost = prefix cost + β × suffix cost "
            "(β = [plan] suffix_weight); for one global [task] over events, each robot's "
            "part of the decomposed task with shared events scheduled jointly.  Every "
            "plan is certified before it is printed.  Exit status 1 if some robot has no "
            "plan (its reasons are printed; the JSON holds null and a 'reasons' entry)."
        ),
        epilog=EXIT_STATUS_HELP,
    )
    groups = option_groups(p)
    groups.input.add_argument("spec", metavar="SPEC", help="mission spec file (TOML)")
    groups.processing.add_argument(
        "--max-states",
        metavar="N",
        type=int,
        default=None,
        help="bound on each product's states (default: the spec's [plan] max_states, "
        "else 2,000,000)",
    )
    groups.processing.add_argument(
        "--suffix-weight",
        metavar="B",
        type=float,
        default=None,
        help="β, the weight of the suffix's cost (default: the spec's [plan] suffix_weight, "
        "else 1)",
    )
    add_parallel_options(groups.processing, workers_default="the CPUs from 8 robots on")
    add_format_option(groups.output)
    add_output_option(groups.output)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ltlkit.errors import LtlkitError
    from ltlkit.planning.mission import plan
    from ltlkit.planning.printing import plan_json, plan_text
    from ltlkit.spec import load_mission

    if args.max_states is not None and args.max_states < 1:
        raise LtlkitError("--max-states must be at least 1", file="command line")
    if args.suffix_weight is not None and not (
        math.isfinite(args.suffix_weight) and args.suffix_weight >= 0
    ):
        raise LtlkitError(
            f"--suffix-weight must be a finite number >= 0, not {args.suffix_weight:g}",
            file="command line",
        )
    mission = load_mission(args.spec)
    result = plan(
        mission,
        workers=args.workers,
        scheduler=args.scheduler,
        max_states=args.max_states,
        suffix_weight=args.suffix_weight,
        progress=True,
    )
    for warning in result.warnings:
        print(f"ltlkit plan: warning: {args.spec}: {warning}", file=sys.stderr)
    print(plan_json(result) if args.format == "json" else plan_text(result))
    return 0 if result.ok else 1
