"""``ltlkit draw``: Graphviz diagrams (DOT, and SVG when Graphviz is installed)."""

from __future__ import annotations

import argparse
import json
import re
import shutil
from pathlib import Path
from typing import Any

from ltlkit.cli._common import (
    DEPRECATED_SINCE,
    add_format_option,
    add_output_dir_option,
    add_output_option,
    option_groups,
    read_formulas,
    report,
    warn,
    write_output,
)
from ltlkit.cli.check import add_task_options
from ltlkit.cli.translate import add_translation_options, translate_input
from ltlkit.errors import LtlkitError

__all__ = ["register"]

#: What one drawn input gives: its report line and its JSON record.
Drawn = tuple[str, dict[str, Any]]


def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", text).strip("-") or "formula"


def _draw_formulas(args: argparse.Namespace, drawn: list[Drawn]) -> int:
    from ltlkit import formats

    ns = argparse.Namespace(formulas=[], formula=[], file=list(args.inputs))
    inputs, bad = read_formulas(ns, "draw")
    out_dir = Path(args.output_dir)
    can_render = shutil.which("dot") is not None and not args.dot_only
    for item in inputs:
        try:
            aut, _seconds = translate_input(item, args)
        except LtlkitError as exc:
            report(exc, "draw")
            bad += 1
            continue
        stem = _slug(Path(item.origin.split(":")[0]).stem + "-" + item.origin.split(":")[-1])
        dot = formats.to_dot(aut, title=str(item.formula))
        write_output(dot, str(out_dir / f"{stem}.dot"))
        written = [f"{stem}.dot"]
        if can_render:
            write_output(formats.render(dot, "svg"), str(out_dir / f"{stem}.svg"))
            written.append(f"{stem}.svg")
        stats = formats.format_stats(aut, "%s states, %e edges, %a sets")
        line = f"{item.origin}: {item.formula}  [{stats}]  -> {', '.join(written)}"
        record = {"input": item.origin, "formula": str(item.formula), "files": written}
        drawn.append((line, record))
    if not can_render and not args.dot_only and inputs:
        warn("ltlkit draw", "Graphviz 'dot' is not installed, so only DOT files were written "
             "(Debian: apt-get install graphviz)")
    return 2 if bad else 0


_FORMULA_FILES = (".ltl", ".txt")


def _draw_task(path: str, args: argparse.Namespace) -> Drawn:
    """A_S, each P_i and their composition, with a failing witness in colour."""
    from ltlkit import formats
    from ltlkit.cli.check import limits, load_input
    from ltlkit.decomposition import Highlight, decompose, witness_highlights

    item = load_input(path, args)
    report = decompose(
        item.task, item.local_event_sets, agents=item.agents, projection=args.projection,
        **limits(args, item),
    )
    marks = witness_highlights(report)
    out_dir = Path(args.output_dir)
    can_render = shutil.which("dot") is not None and not args.dot_only
    stem = _slug(Path(path).stem)
    diagrams = [("task", "A_S", report.task)]
    diagrams += [
        (f"P{i}", f"P{i} ({s.agent})", s.automaton) for i, s in enumerate(report.subtasks, start=1)
    ]
    diagrams.append(("composition", "P1 ‖ … ‖ Pn", report.composition))
    written = []
    for key, title, aut in diagrams:
        hl = marks.get(key, Highlight())
        dot = formats.to_dot(
            aut, title=f"{stem}: {title}", highlight_states=hl.states, highlight_edges=hl.edges
        )
        name = f"{stem}-{_slug(key)}"
        write_output(dot, str(out_dir / f"{name}.dot"))
        written.append(f"{name}.dot")
        if can_render:
            write_output(formats.render(dot, "svg"), str(out_dir / f"{name}.svg"))
            written.append(f"{name}.svg")
    verdict = "decomposable" if report.decomposable else "NOT decomposable"
    record = {"input": path, "decomposable": report.decomposable, "files": written}
    return f"{path}: {verdict}  -> {', '.join(written)}", record


def _draw_plan(path: str, args: argparse.Namespace) -> Drawn | None:
    """A planning mission's workspace with each robot's plan; None if SPEC has no
    workspace (then it is a task file)."""
    if not path.endswith(".toml"):
        return None
    from ltlkit.spec import load_mission

    mission = load_mission(path)
    if mission.workspace is None:
        return None
    from ltlkit.planning.drawing import draw_plan
    from ltlkit.planning.mission import plan
    from ltlkit.planning.workspace_read import workspace_from_mission

    result = plan(mission)
    workspace = workspace_from_mission(mission)
    assert workspace is not None
    out_dir = Path(args.output_dir)
    name = f"{_slug(Path(path).stem)}-plan.png"
    from ltlkit.cli._atomic import replacing

    with replacing(str(out_dir / name), "the picture", default_suffix=".png") as temp:
        draw_plan(workspace, result, temp, title=f"{mission.name}: plans")
    planned = sum(p.ok for p in result.robots.values())
    record = {"input": path, "planned": planned, "robots": len(result.robots), "files": [name]}
    return f"{path}: {planned} of {len(result.robots)} robots planned  -> {name}", record


def _prepare(args: argparse.Namespace) -> None:
    """Before the output is set up: the old ``-o DIR`` (a folder) still works, with a
    warning; without any folder, a clear error."""
    if args.output_dir is not None:
        return
    if args.output is None:
        raise LtlkitError(
            "draw writes its diagrams into a folder: give --output-dir DIR", file="command line"
        )
    warn("ltlkit draw", f"-o DIR for the diagrams' folder is deprecated since "
         f"{DEPRECATED_SINCE}: use --output-dir DIR (-o FILE names the report's file)")
    args.output_dir, args.output = args.output, None


def _run(args: argparse.Namespace) -> int:
    formula_files = [p for p in args.inputs if Path(p).suffix in _FORMULA_FILES]
    bad = 0
    drawn: list[Drawn] = []
    for path in args.inputs:
        if path in formula_files:
            continue
        try:
            drawn.append(_draw_plan(path, args) or _draw_task(path, args))
        except LtlkitError as exc:
            if exc.file is None:
                exc.file = path
            report(exc, "draw")
            bad += 1
    if formula_files:
        args.inputs = formula_files
        bad += _draw_formulas(args, drawn) == 2
    if args.format == "json":
        print(json.dumps([record for _, record in drawn], indent=2, ensure_ascii=False))
    else:
        for line, _ in drawn:
            print(line)
    return 2 if bad else 0


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the ``draw`` verb."""
    from ltlkit.cli import EXIT_STATUS_HELP

    p = sub.add_parser(
        "draw",
        help="draw automata as Graphviz diagrams",
        description="For formula files, translate each formula and write one DOT diagram per "
        "formula; for planning missions (a spec with a [workspace]), plan them and draw the "
        "workspace with each robot's plan (prefix solid, suffix dashed), SPEC-plan.png; for "
        "task files (mission specs, JSON, HOA), write A_S, each robot's subtask "
        "P_i and their composition, with a failing decomposition witness in red.  SVG too "
        "when Graphviz's 'dot' is installed.",
        epilog=EXIT_STATUS_HELP,
    )
    groups = option_groups(p)
    groups.input.add_argument(
        "inputs",
        nargs="+",
        metavar="FILE",
        help="formula files (.ltl: one formula a line) or task files (.toml spec, .json, .hoa)",
    )
    add_task_options(groups)
    add_translation_options(groups.processing)
    add_output_dir_option(groups.output, "the diagrams (required)")
    groups.output.add_argument(
        "--dot-only", action="store_true", help="write DOT only, never SVG"
    )
    add_format_option(groups.output)
    add_output_option(groups.output)
    p.set_defaults(func=_run, prepare=_prepare)
