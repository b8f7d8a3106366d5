"""``ltlkit allocate SPEC --method M [--db FILE] [--seed S]``: print an assignment table."""

from __future__ import annotations

import argparse

from ltlkit.cli import EXIT_STATUS_HELP
from ltlkit.cli._common import add_method_option, add_output_option

__all__ = ["register"]

def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "allocate",
        help="allocate a mission's boxes to robots or coalitions",
        description=(
            "Allocate the boxes of the mission spec SPEC to robots, or to coalitions "
            "whose thrust strictly exceeds a box's need, and print one row per task: "
            "task, robot or coalition, score, start and expected end.  The reputation "
            "state comes from the ledger (--db, default beside SPEC), created from the "
            "spec if missing.  Exit status 1 if some box cannot be moved by the fleet."
        ),
        epilog=EXIT_STATUS_HELP,
    )
    p.add_argument("spec", metavar="SPEC", help="mission spec file (TOML)")
    add_method_option(p)
    p.add_argument("--db", metavar="FILE", default=None, help="reputation ledger (SQLite)")
    p.add_argument(
        "--seed",
        metavar="S",
        type=int,
        default=None,
        help="seed of the random method (default 0, or the spec's [allocation] seed)",
    )
    add_output_option(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from reputation.report import allocate_spec, format_plan

    report = allocate_spec(args.spec, args.method, db=args.db, seed=args.seed)
    print(format_plan(report.plan))
    return 1 if report.plan.unassigned else 0
