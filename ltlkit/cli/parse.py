"""``ltlkit parse``: print formulas normalised, in NNF, simplified, or as a tree."""

from __future__ import annotations

import argparse
import json
from typing import TYPE_CHECKING

from ltlkit.cli._common import (
    add_format_option,
    add_formula_options,
    add_output_option,
    option_groups,
    read_formulas,
)

if TYPE_CHECKING:
    from ltlkit.ltl.formula import Formula

__all__ = ["register", "tree_text"]


def tree_text(f: Formula, indent: str = "") -> str:
    """The formula as an indented tree, one operator or atom a line."""
    from ltlkit.ltl.printer import atom_text

    head = atom_text(f.name) if f.name is not None else f.op.value
    lines = [indent + head]
    lines += [tree_text(a, indent + "  ") for a in f.args]
    return "\n".join(lines)


def _run(args: argparse.Namespace) -> int:
    from ltlkit.ltl.nnf import nnf
    from ltlkit.ltl.printer import to_spot, to_unicode
    from ltlkit.ltl.simplify import simplify

    inputs, bad = read_formulas(args, "parse")
    show = to_unicode if args.unicode else to_spot
    records = []
    for item in inputs:
        f = item.formula
        if args.nnf:
            f = nnf(f)
        if args.simplify:
            f = simplify(nnf(f) if args.nnf else f)
        if args.format == "json":
            records.append({"origin": item.origin, "formula": show(f)})
        else:
            print(tree_text(f) if args.tree else show(f))
    if args.format == "json":
        print(json.dumps(records, indent=2, ensure_ascii=False))
    return 2 if bad else 0


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the ``parse`` verb."""
    from ltlkit.cli import EXIT_STATUS_HELP

    p = sub.add_parser(
        "parse",
        help="parse formulas and print them normalised",
        description="Parse LTL formulas (Spot syntax or the paper's symbols) and print them "
        "back in Spot syntax, after optional rewriting.",
        epilog=EXIT_STATUS_HELP,
    )
    groups = option_groups(p)
    add_formula_options(groups.input)
    groups.processing.add_argument("--nnf", action="store_true", help="negation normal form")
    groups.processing.add_argument(
        "--simplify", action="store_true", help="apply the simplification rules"
    )
    add_format_option(groups.output)
    groups.output.add_argument(
        "--unicode", action="store_true", help="print with Unicode operators"
    )
    groups.output.add_argument(
        "--tree", action="store_true", help="print the syntax tree (text format)"
    )
    add_output_option(groups.output)
    p.set_defaults(func=_run)
