"""``ltlkit allocate SPEC [--method M] [--db FILE] [--seed S]``: print an assignment table.

A reading verb: it reads the reputation ledger (``--db FILE``, or the one beside
SPEC if there is one) and writes none unless ``--create-db`` asks (docs/cli.md).
"""

from __future__ import annotations

import argparse
import json
from typing import TYPE_CHECKING, Any

from ltlkit.cli import EXIT_STATUS_HELP
from ltlkit.cli._common import (
    add_db_option,
    add_format_option,
    add_method_option,
    add_output_option,
    option_groups,
)

if TYPE_CHECKING:
    from reputation.allocators import Plan

__all__ = ["register", "plan_json"]


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the ``allocate`` verb."""
    p = subparsers.add_parser(
        "allocate",
        help="allocate a mission's boxes to robots or coalitions",
        description=(
            "Allocate the boxes of the mission spec SPEC to robots, or to coalitions "
            "whose thrust strictly exceeds a box's need, and print one row per task: "
            "task, robot or coalition, score, start and expected end.  The reputation "
            "state comes from the ledger (--db FILE, or SPEC.ledger.sqlite beside SPEC "
            "if there is one), else from the spec; nothing is written unless "
            "--create-db is given.  Exit status 1 if some box cannot be moved by the fleet."
        ),
        epilog=EXIT_STATUS_HELP,
    )
    groups = option_groups(p)
    groups.input.add_argument("spec", metavar="SPEC", help="mission spec file (TOML)")
    add_db_option(groups.input, records=False)
    add_method_option(groups.processing)
    groups.processing.add_argument(
        "--seed",
        metavar="S",
        type=int,
        default=None,
        help="seed of the random method (default 0, or the spec's [allocation] seed)",
    )
    add_format_option(groups.output)
    add_output_option(groups.output)
    p.set_defaults(func=run)


def plan_json(plan: Plan) -> dict[str, Any]:
    """The plan as plain data (the ``--format json`` schema of ``allocate``)."""
    return {
        "method": plan.method,
        "assignments": [
            {
                "task": a.task,
                "robots": list(a.robots),
                "score": a.score,
                "start": a.start,
                "end": a.end,
                "deadline": a.deadline,
                "delegated_from": a.delegated_from,
            }
            for a in plan.assignments
        ],
        "unassigned": list(plan.unassigned),
        "makespan": plan.makespan,
    }


def run(args: argparse.Namespace) -> int:
    from reputation.verbs import allocate_spec, format_plan

    report = allocate_spec(
        args.spec, args.method, db=args.db, seed=args.seed, create=args.create_db
    )
    if args.format == "json":
        doc = {
            "mission": report.mission.name,
            "ledger": None if report.ledger is None else str(report.ledger),
            "time": report.time,
            **plan_json(report.plan),
        }
        print(json.dumps(doc, indent=2, ensure_ascii=False))
    else:
        print(format_plan(report.plan))
    return 1 if report.plan.unassigned else 0
