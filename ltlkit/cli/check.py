"""``ltlkit check``: does a task decompose into per-robot subtasks?"""

from __future__ import annotations

import argparse
import json
from typing import TYPE_CHECKING

from ltlkit.cli._common import (
    DeprecatedAlias,
    OptionGroups,
    add_format_option,
    add_output_option,
    iter_nonempty,
    option_groups,
    report,
)
from ltlkit.errors import LtlkitError

if TYPE_CHECKING:
    from ltlkit.decomposition.task_input import TaskInput

__all__ = ["register", "add_task_options", "load_input"]


def add_task_options(groups: OptionGroups) -> None:
    """Options shared by ``check`` and ``draw`` for task files: ``--robot-events``
    (``--local`` is its old spelling, hidden) and the checker's processing options."""
    groups.input.add_argument(
        "--robot-events",
        action="append",
        default=[],
        metavar="E1,E2,...",
        help="a robot's event set (repeat once per robot, in order); required for HOA "
        "files, overrides the spec's otherwise",
    )
    groups.input.add_argument(
        "--local",
        dest="robot_events",
        action=DeprecatedAlias,
        new="--robot-events",
        append=True,
        metavar="E1,E2,...",
    )
    groups.processing.add_argument(
        "--projection",
        choices=("observer", "nondeterministic"),
        default="observer",
        help="which reading of the projections sets the verdict and exit status: the "
        "determinised observer P_i (default) or the ε-closure projection with DC4 "
        "(docs/decomposition.md); the report shows both",
    )
    groups.processing.add_argument(
        "--max-states",
        type=int,
        default=None,
        metavar="N",
        help="bound on every automaton the checker builds (projections, compositions; "
        "5 N transitions for an ε-closure view); default 1,000,000",
    )


def load_input(path: str, args: argparse.Namespace):  # type: ignore[no-untyped-def]
    """The task and local event sets of one file."""
    from ltlkit.decomposition.task_input import load_task

    local = [list(iter_nonempty([item])) for item in args.robot_events] or None
    return load_task(path, local=local)


def limits(args: argparse.Namespace, item: TaskInput | None = None) -> dict[str, int]:
    """The ``max_states`` keyword for :func:`~ltlkit.decomposition.decompose`, if given:
    ``--max-states``, else the spec's ``[task] max_states``."""
    if args.max_states is None:
        if item is not None and item.max_states is not None:
            return {"max_states": item.max_states}
        return {}
    if args.max_states < 1:
        raise LtlkitError(
            f"--max-states must be a positive number of states, not {args.max_states}",
            file="command line",
        )
    return {"max_states": args.max_states}


def _inputs(path: str, args: argparse.Namespace) -> list[tuple[str | None, TaskInput]]:
    """The tasks of one file: one, or for a planning mission whose global task binds its
    events to places (docs/planning-team.md), one per group of the split task."""
    if path.endswith(".toml") and not args.robot_events:
        from ltlkit.spec import load_mission

        mission = load_mission(path)
        if mission.workspace is not None and mission.task is not None and any(
            r.events is None for r in mission.robots
        ):
            from ltlkit.decomposition.task_input import TaskInput
            from ltlkit.planning.team import global_task
            from ltlkit.planning.workspace_read import workspace_from_mission

            workspace = workspace_from_mission(mission)
            assert workspace is not None
            bindings, groups, notes = global_task(mission, workspace)
            return [
                (
                    g.label if len(groups) > 1 else None,
                    TaskInput(
                        g.automaton,
                        tuple(bindings.local[r] for r in g.robots),
                        g.robots,
                        path,
                        notes if k == 0 else (),
                    ),
                )
                for k, g in enumerate(groups)
            ]
    return [(None, load_input(path, args))]


def _check_one(path: str, args: argparse.Namespace):  # type: ignore[no-untyped-def]
    """Each task of the file (see :func:`_inputs`) with its report and repair."""
    from ltlkit.decomposition import decompose

    out = []
    for label, item in _inputs(path, args):
        result = decompose(
            item.task, item.local_event_sets, agents=item.agents, projection=args.projection,
            **limits(args, item),
        )
        repair = None
        if args.repair and not result.decomposable:
            from ltlkit.decomposition import propose_repair

            repair = propose_repair(
                item.task,
                item.local_event_sets,
                agents=item.agents,
                max_additions=args.max_additions,
                projection=args.projection,
            )
        out.append((label, item, result, repair))
    return out


def _run(args: argparse.Namespace) -> int:
    bad = failed = 0
    many = len(args.inputs) > 1
    documents = []
    for path in args.inputs:
        try:
            checked = _check_one(path, args)
        except LtlkitError as exc:
            if exc.file is None:
                exc.file = path
            report(exc, "check")
            bad += 1
            continue
        failed += any(not result.decomposable for _, _, result, _ in checked)
        for label, item, result, repair in checked:
            name = path if label is None else f"{path} {label}"
            if args.format == "json":
                doc = {"file": path, **({"group": label} if label else {}), **result.to_json()}
                if repair is not None or args.repair:
                    doc["repair"] = repair.to_json() if repair is not None else None
                documents.append(doc)
                continue
            if (many or len(checked) > 1) and not args.verbose:
                verdict = (
                    f"decomposable into {len(result.subtasks)} "
                    f"subtask{'' if len(result.subtasks) == 1 else 's'}"
                    if result.decomposable
                    else "NOT decomposable: "
                    + "; ".join(
                        c.text() for c in (*result.conditions, result.marking) if not c.holds
                    )
                )
                print(f"{name}: {verdict}")
            else:
                print(result.text())
            for note in item.notes:
                print(f"  note: {note}")
            if args.repair and not result.decomposable:
                print(repair.text() if repair is not None else "  repair: none found")
    if args.format == "json":
        print(
            json.dumps(
                documents if many or len(documents) > 1 else (documents[0] if documents else None),
                indent=2,
                ensure_ascii=False,
            )
        )
    elif many:
        total = len(args.inputs)
        print(
            f"{total - bad - failed} of {total} missions decomposable"
            + (f", {failed} not" if failed else "")
            + (f", {bad} bad input" if bad else "")
        )
    if bad:
        return 2
    return 1 if failed else 0


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the ``check`` verb."""
    p = sub.add_parser(
        "check",
        help="check that a task decomposes into per-robot subtasks",
        description="Check the four decomposition conditions DC1-DC4 and the marking of a task "
        "automaton A_S over the robots' local event sets, and independently whether A_S is "
        "bisimilar to the parallel composition of its projections.  Inputs: TOML mission specs, "
        "JSON automata, HOA files (with --robot-events).  Several files: one line each and "
        "a summary.",
        epilog="here 0 means every task decomposable, 1 some task not decomposable.",
    )
    groups = option_groups(p)
    groups.input.add_argument(
        "inputs", nargs="+", metavar="SPEC", help="mission spec, JSON or HOA file(s)"
    )
    add_task_options(groups)
    groups.processing.add_argument(
        "--repair",
        action="store_true",
        help="propose the fewest (event, robot) additions that make the task decomposable",
    )
    add_format_option(groups.output)
    groups.output.add_argument(
        "--verbose", action="store_true", help="full report for every file"
    )
    add_output_option(groups.output)
    groups.processing.add_argument(
        "--max-additions", type=int, default=3, metavar="K", help="repair search depth (default 3)"
    )
    p.set_defaults(func=_run)
