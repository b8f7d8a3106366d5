"""Keep docs/experiments.md current: run an experiment, rewrite its table.

docs/experiments.md holds each table between two markers, ``<!-- begin: KEY -->`` and
``<!-- end: KEY -->``.  For a key this script runs the experiment through the library
calls that ``ltlkit compare`` makes (:func:`sim.experiments.paper.run_experiment`,
:func:`sim.experiments.learning.run_learning`) and replaces the text between the
markers with the command line that gives the same runs, the date, the machine, the
table and the sentence ``compare`` ends with.  Text outside the markers is never
touched.

Run:

- ``python bench/experiments_doc.py --list``: the keys, their commands, the stamp of
  each block (cheap: reads the file only);
- ``python bench/experiments_doc.py --check``: exit 1 unless every key has exactly one
  marker pair, in order, and each block has its ``Command:`` line, a date and a table;
- ``python bench/experiments_doc.py --only KEY [--only KEY ...]``: run and rewrite those
  tables (the defaults take about 20 minutes per table on one shared core);
  ``--rounds``, ``--runs``, ``--seed``, ``--methods`` make a smaller run, ``--doc FILE``
  writes into another copy of the document.

Keys: ``paper-b`` (scenario (b), beside ``--priors unrelated``), ``learning``
(``specs/learning.toml``) and ``learning-coalitions`` (``specs/learning_coalitions.toml``).
"""

from __future__ import annotations

import argparse
import datetime
import math
import os
import platform
import re
import shlex
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

# This script lives in bench/, beside bench/sim.py: run as a file, its folder comes first
# on sys.path and would shadow the sim package.  Drop it (spawned workers inherit the
# fixed path).
_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]

ROOT = _HERE.parent
DOC = ROOT / "docs" / "experiments.md"

#: Scenario (b)'s methods in the table, and those of its unrelated-priors variant.
PAPER_B_METHODS = (
    "sequence",
    "auction",
    "reputation",
    "reputation-paper",
    "beta",
    "oracle",
    "greedy",
    "random",
    "optimal",
)
PAPER_B_UNRELATED = tuple(m for m in PAPER_B_METHODS if m != "optimal")


@dataclass(frozen=True)
class Table:
    """One table of the document: its key, what it is, and its default run."""

    key: str
    title: str
    spec: str | None  # the spec argument of the command (None: the experiment's own)
    rounds: int | None  # None: not a learning experiment
    runs: int
    seed: int


TABLES = {
    t.key: t
    for t in (
        Table("paper-b", "scenario (b), the paper's §4.1, and its unrelated priors", None,
              None, 30, 0),
        Table("learning", "the fair test of learning on specs/learning.toml", None, 20, 10, 1000),
        Table("learning-coalitions", "the learning experiment on "
              "specs/learning_coalitions.toml", "specs/learning_coalitions.toml", 20, 10, 1000),
    )
}

_BEGIN = "<!-- begin: {} -->"
_END = "<!-- end: {} -->"
_DATE = re.compile(r"\b20\d\d-\d\d-\d\d\b")


# ----------------------------------------------------------------------- the document


def find_block(text: str, key: str) -> tuple[int, int]:
    """The span of the text strictly between ``key``'s markers (ValueError unless the
    pair is there exactly once, begin before end)."""
    begin, end = _BEGIN.format(key), _END.format(key)
    if text.count(begin) != 1 or text.count(end) != 1:
        raise ValueError(
            f"'{begin}' and '{end}' must each appear once "
            f"(found {text.count(begin)} and {text.count(end)})"
        )
    start = text.index(begin) + len(begin)
    stop = text.index(end)
    if stop < start:
        raise ValueError(f"'{end}' comes before '{begin}'")
    return start, stop


def replace_block(text: str, key: str, body: str) -> str:
    """``text`` with the block of ``key`` replaced by ``body`` (one newline each side)."""
    start, stop = find_block(text, key)
    return text[:start] + "\n" + body.strip("\n") + "\n" + text[stop:]


def block_problems(text: str) -> list[str]:
    """What ``--check`` reports: missing or doubled markers, blocks out of order, a block
    without its Command line, date or table."""
    problems, last = [], -1
    for key in TABLES:
        try:
            start, stop = find_block(text, key)
        except ValueError as e:
            problems.append(f"{key}: {e}")
            continue
        if start < last:
            problems.append(f"{key}: its block comes before the previous key's")
        last = stop
        body = text[start:stop]
        if not re.search(r"^Command: `ltlkit compare [^`]+`", body, re.M):
            problems.append(f"{key}: no line 'Command: `ltlkit compare ...`'")
        if not _DATE.search(body):
            problems.append(f"{key}: no date (YYYY-MM-DD)")
        if not re.search(r"^\|.*\|$", body, re.M):
            problems.append(f"{key}: no table")
    return problems


def stamp(text: str, key: str) -> str:
    """The ``Run:`` line of a block (or what is wrong with it)."""
    try:
        start, stop = find_block(text, key)
    except ValueError as e:
        return f"(no block: {e})"
    found = re.search(r"^Run: (.*)$", text[start:stop], re.M)
    return found.group(1) if found else "(no Run: line)"


# ------------------------------------------------------------------------ the commands


def command(table: Table, *, rounds: int | None, runs: int, seed: int,
            methods: Sequence[str] | None, unrelated: bool = False) -> str:
    """The ``ltlkit compare`` command line that makes the same runs as this script."""
    words = ["ltlkit", "compare"]
    if table.spec is not None:
        words.append(table.spec)
    if table.rounds is None:
        words += ["--experiment", "b"]
        if unrelated:
            words += ["--priors", "unrelated"]
    else:
        words += ["--experiment", "learning", "--rounds", str(rounds)]
    words += ["--runs", str(runs), "--seed", str(seed)]
    if methods:
        words += ["--method", ",".join(methods)]
    return " ".join(shlex.quote(w) for w in words)


def machine() -> str:
    """The machine, as far as the script can tell."""
    load = ""
    if hasattr(os, "getloadavg"):
        load = f", load average {os.getloadavg()[0]:.1f} at the start"
    return (f"{platform.machine()}, {os.cpu_count()} CPUs{load}, "
            f"Python {platform.python_version()}")


# -------------------------------------------------------------------------- the tables


def _ci(i: object, digits: int) -> str:
    from sim.experiments.stats import Interval

    if not isinstance(i, Interval) or math.isnan(i.value):
        return "-"
    if not math.isfinite(i.low):
        return f"{i.value:.{digits}f}"
    return i.format(digits)


def _seconds(i: object) -> str:
    from sim.experiments.stats import Interval

    if not isinstance(i, Interval) or not math.isfinite(i.value):
        return "did not complete"
    if not math.isfinite(i.low):
        return f"{i.value:.0f} s"
    return f"{i.value:.0f} s [{i.low:.0f}, {i.high:.0f}]"


def paper_b_table(spec_runs: object, unrelated_runs: object | None) -> str:
    """Scenario (b): ours with the paper's priors, the paper's figure, and ours with
    unrelated priors, one row per method (markdown)."""
    from sim.experiments.comparison import Comparison

    assert isinstance(spec_runs, Comparison)
    other = {m.method: m for m in unrelated_runs.methods} if isinstance(
        unrelated_runs, Comparison) else {}
    lines = [
        "| method | ours: mean completion time, 95 % CI | failures per run | paper "
        "| priors unrelated: time, 95 % CI | failures per run |",
        "|---|---|---|---|---|---|",
    ]
    for m in spec_runs.methods:
        paper = spec_runs.paper_times.get(m.method)
        u = other.get(m.method)
        cells = [
            m.method,
            _seconds(m.interval if len(m.times) >= 2 else None),
            f"{m.mean_of('failures'):.1f}",
            f"{paper:.2f} s" if paper is not None else "",
            _seconds(u.interval if u is not None and len(u.times) >= 2 else None) if u else "",
            f"{u.mean_of('failures'):.1f}" if u else "",
        ]
        lines.append("| " + " | ".join(cells) + " |")
    notes = [f"{m.method}: {m.incomplete} of {len(m.records)} runs did not complete"
             for c in (spec_runs, unrelated_runs) if isinstance(c, Comparison)
             for m in c.methods if m.incomplete]
    if notes:
        lines += ["", "(" + "; ".join(notes) + "; left out of the times.)"]
    return "\n".join(lines)


def learning_table(result: object) -> str:
    """The learning experiment's last-rounds table (markdown), the rounds that did not
    complete, and ``compare``'s closing sentence."""
    from sim.experiments.learning import LearningResult
    from sim.experiments.learning_report import _last_ci, recommendation

    assert isinstance(result, LearningResult)
    present = {m.label for m in result.methods}
    ratios = [b for b in ("greedy", "random", "clairvoyant") if b in present]
    lines = [
        "| method | completion time, s | failures | success rate | ρ | ρ (mean Γ) | "
        + " | ".join(f"time / {b}" for b in ratios) + (" |" if ratios else "|"),
        "|---" * (6 + len(ratios)) + "|",
    ]
    for m in result.methods:
        name = f"**{m.label}** (default)" if m.label == "thompson" else m.label
        cells = [
            name,
            _ci(_last_ci(m, "completion_time"), 0),
            _ci(_last_ci(m, "failures"), 1),
            _ci(_last_ci(m, "success_rate"), 3),
            _ci(_last_ci(m, "rho"), 2),
            _ci(_last_ci(m, "rho_raters"), 2),
            *("1" if b == m.label else _ci(result.ratio(m.label, b), 2) for b in ratios),
        ]
        lines.append("| " + " | ".join(cells) + " |")
    undone = [f"{m.label} {m.incomplete}" for m in result.methods if m.incomplete]
    lines.append("")
    if undone:
        lines.append("(Rounds that did not complete, left out of the completion times: "
                     + ", ".join(undone) + ".)")
    lines.append(f"`compare` says: \"{recommendation(result)}\"")
    return "\n".join(lines)


def run_table(table: Table, args: argparse.Namespace) -> str:
    """Run ``table``'s experiment with the options of ``args``; the new block's text."""
    rounds = args.rounds if args.rounds is not None else table.rounds
    runs = args.runs if args.runs is not None else table.runs
    seed = args.seed if args.seed is not None else table.seed
    methods = [m for text in args.methods for m in text.split(",") if m] or None
    where = machine()
    started = time.monotonic()
    if table.rounds is None:
        from sim.experiments.paper import run_experiment

        chosen = methods or list(PAPER_B_METHODS)
        unrelated_methods = [m for m in chosen if m in PAPER_B_UNRELATED] or None
        (ours,) = run_experiment("b", runs=runs, seed=seed, methods=chosen,
                                 workers=args.workers, progress=args.progress)
        other = None
        if unrelated_methods:
            (other,) = run_experiment("b", runs=runs, seed=seed, methods=unrelated_methods,
                                      workers=args.workers, progress=args.progress,
                                      priors="unrelated")
        body = paper_b_table(ours, other)
        said = f"`{command(table, rounds=None, runs=runs, seed=seed, methods=chosen)}`"
        if unrelated_methods:
            said += (", and `" + command(table, rounds=None, runs=runs, seed=seed,
                                         methods=unrelated_methods, unrelated=True) + "`")
    else:
        from sim.experiments.learning import run_learning

        spec = None if table.spec is None else ROOT / table.spec
        assert rounds is not None  # a learning table has its rounds
        result = run_learning(spec, rounds=rounds, runs=runs, seed=seed, methods=methods,
                              workers=args.workers, progress=args.progress)
        body = learning_table(result)
        said = f"`{command(table, rounds=rounds, runs=runs, seed=seed, methods=methods)}`"
    took = time.monotonic() - started
    script = ["python", "bench/experiments_doc.py", "--only", table.key]
    for option, value in (("--rounds", args.rounds), ("--runs", args.runs),
                          ("--seed", args.seed)):
        if value is not None:
            script += [option, str(value)]
    if methods:
        script += ["--methods", ",".join(methods)]
    return (
        f"Command: {said}.\n"
        f"Run: {args.date} on {where}; {took / 60:.1f} min "
        f"(`{' '.join(shlex.quote(w) for w in script)}`).\n\n{body}"
    )


# ---------------------------------------------------------------------------- the verb


def main(argv: Sequence[str] | None = None,
         run: Callable[[Table, argparse.Namespace], str] = run_table) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--doc", type=Path, default=DOC, help="the document (default: %(default)s)")
    mode = p.add_mutually_exclusive_group(required=True)
    mode.add_argument("--list", action="store_true", help="list the tables and their stamps")
    mode.add_argument("--check", action="store_true", help="check the markers and stamps")
    mode.add_argument("--only", action="append", choices=sorted(TABLES), metavar="KEY",
                      help=f"regenerate this table ({', '.join(TABLES)}); repeatable")
    mode.add_argument("--all", action="store_true", help="regenerate every table (hours)")
    p.add_argument("--rounds", type=int, default=None, help="rounds per run (learning)")
    p.add_argument("--runs", type=int, default=None, help="runs per method")
    p.add_argument("--seed", type=int, default=None, help="first seed")
    p.add_argument("--methods", action="append", default=[], metavar="M,...",
                   help="only these methods (labels)")
    p.add_argument("--workers", "-j", type=int, default=None, help="local worker processes")
    p.add_argument("--date", default=datetime.date.today().isoformat(),
                   help="the date to stamp (default today, %(default)s)")
    p.add_argument("--no-progress", dest="progress", action="store_false")
    args = p.parse_args(argv)
    try:
        text = args.doc.read_text(encoding="utf-8")
    except OSError as e:
        print(f"experiments_doc: cannot read {args.doc}: {e.strerror}", file=sys.stderr)
        return 2
    if args.list:
        for t in TABLES.values():
            print(f"{t.key}: {t.title}")
            line = command(t, rounds=t.rounds, runs=t.runs, seed=t.seed, methods=None)
            print(f"  command: {line}")
            print(f"  in {args.doc.name}: {stamp(text, t.key)}")
        return 0
    problems = block_problems(text)
    if args.check:
        for line in problems:
            print(f"{args.doc}: {line}")
        if not problems:
            print(f"{args.doc}: {len(TABLES)} tables, each with its markers, command, date")
        return 1 if problems else 0
    keys = list(TABLES) if args.all else list(dict.fromkeys(args.only))
    for key in keys:  # fail before hours of work, not after
        try:
            find_block(text, key)
        except ValueError as e:
            print(f"experiments_doc: {args.doc}: {key}: {e}", file=sys.stderr)
            return 2
    for key in keys:
        table = run(TABLES[key], args)
        # read again: the document may have been edited while the table ran (only its
        # block is replaced), then written whole (a temporary file renamed over it)
        text = replace_block(args.doc.read_text(encoding="utf-8"), key, table)
        temp = args.doc.with_name(args.doc.name + ".tmp")
        temp.write_text(text, encoding="utf-8")
        temp.replace(args.doc)
        print(f"{args.doc}: {key} rewritten")
    return 0


if __name__ == "__main__":
    sys.exit(main())
