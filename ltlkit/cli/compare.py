"""``ltlkit compare SPEC --runs N [--methods M,...] [--plot FILE]``: seeded comparisons.

Runs every method on the same seeds, on local worker processes (``--workers``) or a
Dask cluster (``--scheduler``), and prints our mean completion times with 95 %
intervals; ``--experiment b|c`` runs the seed paper's §4.1 or §4.2 protocol and
prints our figures beside the paper's; ``--experiment learning --rounds R`` runs the
fair test of the paper's claim (docs/simulation.md, "The learning experiment").  The
work is done by :mod:`sim.experiments.paper`, :mod:`sim.experiments.tables`,
:mod:`sim.experiments.plots`, :mod:`sim.experiments.learning` and
:mod:`sim.experiments.learning_report`.
"""

from __future__ import annotations

import argparse
import json

from ltlkit.cli import EXIT_STATUS_HELP
from ltlkit.cli._atomic import replacing
from ltlkit.cli._common import (
    METHODS_TEXT,
    add_format_option,
    add_output_option,
    add_parallel_options,
    iter_nonempty,
    method_names,
    option_groups,
    write_output,
)
from ltlkit.errors import LtlkitError

__all__ = ["register", "run"]


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the ``compare`` verb."""
    p = subparsers.add_parser(
        "compare",
        help="compare allocation methods over many seeded simulations",
        description=(
            "Simulate the mission spec SPEC with each method on the seeds S, S+1, ... "
            "(the same for every method) and print, per method, the mean completion "
            "time with its 95 % Student-t interval, failures and reallocations.  "
            "--experiment b runs the seed's §4.1 (seven robots, 14 boxes: sequence, "
            "auction, reputation, beside 635.71 / 591.63 / 525.15 s); --experiment c "
            "its §4.2 (three robots, N = 9, 33, 180 tasks: random, order, "
            "simultaneous, reputation; drop the max and the min, beside +4.35 % and "
            "+3.57 %); --experiment learning runs R rounds (--rounds) of specs/learning.toml "
            "per run with the reputation state carried over, every method (labels "
            "METHOD or METHOD@paper for the paper's dynamics) on the same seeds, and "
            "reports per round the success rate, completion time, reallocations and "
            "Spearman's rho with 95 % intervals, and a table over the last 5 rounds "
            "with ratios to oracle and greedy.  SPEC defaults to the scenario's spec in "
            "specs/.  The runs go to "
            "local worker processes, or with --scheduler to a Dask cluster (extra "
            "ltlkit[distributed]); the results are the same.  A progress bar is drawn "
            "on standard error when it is a terminal.  A run that does not complete is "
            "counted and shown as DID NOT COMPLETE.  Exit status 1 if the runtime "
            "monitor rejected the trace of some run, or if some method never completed."
        ),
        epilog=EXIT_STATUS_HELP,
    )
    groups = option_groups(p)
    groups.input.add_argument(
        "spec", metavar="SPEC", nargs="?", help="mission spec file (TOML)"
    )
    g = groups.processing
    g.add_argument(
        "--experiment",
        "-x",
        choices=("b", "c", "learning"),
        default=None,
        help="run the seed paper's scenario b (§4.1) or c (§4.2) by its protocol, or "
        "the learning experiment",
    )
    g.add_argument(
        "--rounds",
        metavar="R",
        type=int,
        default=20,
        help="rounds per run of --experiment learning (default 20)",
    )
    g.add_argument(
        "--priors",
        choices=("spec", "unrelated"),
        default="spec",
        help="with --experiment b: 'unrelated' permutes the hidden reliabilities against "
        "the robots' initial reputations (a variant reported beside the paper's protocol)",
    )
    g.add_argument(
        "--runs",
        "-n",
        metavar="N",
        type=int,
        default=None,
        help="seeded runs per method (default 30; 10 for --experiment learning)",
    )
    g.add_argument(
        "--method",
        "--methods",
        "-m",
        dest="methods",
        metavar="M,...",
        action="append",
        default=[],
        help=f"methods to compare, among {METHODS_TEXT} (default: the scenario's, or all "
        "that apply: auction only with a bid matrix)",
    )
    g.add_argument(
        "--tasks",
        metavar="N,...",
        default=None,
        help="generate N tasks from the spec's one template box (with --experiment c: "
        "the task counts, default 9,33,180)",
    )
    g.add_argument(
        "--protocol",
        choices=("mean", "trimmed"),
        default="mean",
        help="statistic of the improvement without --experiment: the mean, or the "
        "paper's §4.2 trimmed mean (drop the max and the min)",
    )
    g.add_argument("--seed", metavar="S", type=int, default=0, help="first seed (default 0)")
    add_parallel_options(g, workers_default="the CPUs")
    add_format_option(groups.output)
    add_output_option(groups.output, captured=False)
    groups.output.add_argument(
        "--plot", metavar="FILE", default=None, help="write the bar chart (.png, .svg)"
    )
    groups.output.add_argument(
        "--no-progress", dest="progress", action="store_false", help="draw no progress bar"
    )
    p.set_defaults(func=run)


def _task_counts(text: str | None) -> tuple[int, ...] | None:
    if text is None:
        return None
    try:
        counts = tuple(int(t) for t in iter_nonempty([text]))
    except ValueError:
        raise LtlkitError(
            f"--tasks takes whole numbers separated by commas, not '{text}'"
        ) from None
    if not counts:
        raise LtlkitError("--tasks needs at least one number")
    return counts


def run(args: argparse.Namespace) -> int:
    from sim.experiments.paper import compare, run_experiment
    from sim.experiments.plots import plot_comparisons
    from sim.experiments.tables import comparison_dict, format_comparisons

    if args.experiment == "learning":
        return _learning(args)
    methods = method_names(args.methods)
    counts = _task_counts(args.tasks)
    if args.experiment is not None:
        comparisons = run_experiment(
            args.experiment,
            spec=args.spec,
            runs=args.runs,
            methods=methods,
            task_counts=counts,
            seed=args.seed,
            workers=args.workers,
            scheduler=args.scheduler,
            progress=args.progress,
            priors=args.priors,
        )
    else:
        if args.spec is None:
            raise LtlkitError("give a mission spec SPEC, or --experiment b|c")
        if counts is not None and len(counts) > 1:
            raise LtlkitError("several --tasks counts need --experiment c")
        comparisons = (
            compare(
                args.spec,
                methods=methods,
                runs=30 if args.runs is None else args.runs,
                n_tasks=counts[0] if counts else None,
                protocol=args.protocol,
                seed=args.seed,
                workers=args.workers,
                scheduler=args.scheduler,
                progress=args.progress,
            ),
        )
    if args.format == "json":
        text = json.dumps([comparison_dict(c) for c in comparisons], indent=2)
    else:
        text = format_comparisons(comparisons)
    write_output(text, args.output)
    if args.plot:
        with replacing(args.plot, "the plot", default_suffix=".png") as temp:
            plot_comparisons(comparisons, temp)
        if args.format == "text" and args.output is None:
            print(f"\nbar chart written to {args.plot}")
    rejected = sum(m.rejected for c in comparisons for m in c.methods)
    never = [m.method for c in comparisons for m in c.methods if m.never_completed]
    return 1 if rejected or never else 0


def _learning(args: argparse.Namespace) -> int:
    from sim.experiments.learning import run_learning
    from sim.experiments.learning_report import format_learning, learning_dict, plot_learning

    labels = list(iter_nonempty(args.methods)) or None
    result = run_learning(
        args.spec,
        rounds=args.rounds,
        runs=10 if args.runs is None else args.runs,
        seed=args.seed,
        methods=labels,
        workers=args.workers,
        scheduler=args.scheduler,
        progress=args.progress,
    )
    if args.format == "json":
        text = json.dumps(learning_dict(result), indent=2)
    else:
        text = format_learning(result)
    write_output(text, args.output)
    if args.plot:
        with replacing(args.plot, "the plot", default_suffix=".png") as temp:
            plot_learning(result, temp)
        if args.format == "text" and args.output is None:
            print(f"\nlearning curves written to {args.plot}")
    never = [m.label for m in result.methods if m.incomplete == result.rounds * len(result.seeds)]
    return 1 if never else 0
