"""``ltlkit patterns``: list, show and instantiate the specification patterns.

The patterns are those of :mod:`ltlkit.patterns.library` (the seed paper's four and the
22 of Menghi et al. 2019); this module only parses arguments and prints.
"""

from __future__ import annotations

import argparse
import json
from typing import TYPE_CHECKING, Any

from ltlkit.cli import EXIT_STATUS_HELP
from ltlkit.cli._common import add_format_option, add_output_option, option_groups
from ltlkit.errors import LtlkitError

if TYPE_CHECKING:  # the library is imported by the sub-verbs, not by --help
    from ltlkit.patterns.library import Pattern

__all__ = ["register"]


def register(subparsers: Any) -> None:
    """Add ``patterns`` and its sub-verbs ``list``, ``show`` and ``instantiate``."""
    parser = subparsers.add_parser(
        "patterns",
        help="list and instantiate specification patterns",
        description="The seed paper's four task patterns and the 22 robotic mission "
        "specification patterns of Menghi et al. (IEEE TSE 2019).",
        epilog=EXIT_STATUS_HELP,
    )
    parser.set_defaults(func=lambda args: _no_subverb(parser))
    sub = parser.add_subparsers(dest="patterns_verb", metavar="SUBVERB")

    p_list = sub.add_parser(
        "list",
        help="one line per pattern: name, family, parameters, template",
        description="List every pattern: name, family, parameters and template.",
        epilog=EXIT_STATUS_HELP,
    )
    groups = option_groups(p_list)
    groups.processing.add_argument(
        "--family", metavar="FAMILY", help="only the patterns of this family"
    )
    add_format_option(groups.output)
    add_output_option(groups.output)
    p_list.set_defaults(func=_list)

    p_show = sub.add_parser(
        "show",
        help="one pattern in full, with an example instance",
        description="Show one pattern: description, parameters, template, an example.",
        epilog=EXIT_STATUS_HELP,
    )
    groups = option_groups(p_show)
    groups.input.add_argument("name", metavar="NAME", help="the pattern's name")
    add_format_option(groups.output)
    add_output_option(groups.output)
    p_show.set_defaults(func=_show)

    p_inst = sub.add_parser(
        "instantiate",
        help="print a pattern's formula for given parameters",
        description="Print the formula of pattern NAME.  Parameters are KEY=VALUE "
        "(a list parameter l as l1=..., l2=...) or bare values, assigned in the "
        "pattern's parameter order, a list taking all that remain; e.g. "
        "'ltlkit patterns instantiate sequenced_visit kitchen office'.",
        epilog=EXIT_STATUS_HELP,
    )
    groups = option_groups(p_inst)
    groups.input.add_argument("name", metavar="NAME", help="the pattern's name")
    groups.input.add_argument(
        "values", nargs="*", metavar="VALUE|KEY=VALUE", help="the parameters' values"
    )
    groups.input.add_argument(
        "-p", "--param", action="append", default=[], metavar="KEY=VALUE",
        help="a parameter by name (repeatable)",
    )
    add_format_option(groups.output)
    groups.output.add_argument(
        "--unicode", action="store_true", help="print with Unicode operators"
    )
    add_output_option(groups.output)
    p_inst.set_defaults(func=_instantiate)


def _no_subverb(parser: argparse.ArgumentParser) -> int:
    parser.print_help()
    return 2


def _record(p: Pattern) -> dict[str, Any]:
    from ltlkit.ltl.printer import to_spot

    return {
        "name": p.name,
        "family": p.family,
        "description": p.description,
        "parameters": [
            {"name": q.name, "kind": q.kind, "min": q.min, "description": q.description}
            for q in p.params
        ],
        "signature": p.signature,
        "template": p.template,
        "example": to_spot(p.example()),
        "source": p.source,
    }


def _list(args: argparse.Namespace) -> int:
    from ltlkit.patterns.library import load_library

    patterns = list(load_library().values())
    if args.family is not None:
        families = sorted({p.family for p in patterns})
        if args.family not in families:
            raise LtlkitError(
                f"no family {args.family!r}; the families are {', '.join(families)}"
            )
        patterns = [p for p in patterns if p.family == args.family]
    if args.format == "json":
        print(json.dumps([_record(p) for p in patterns], indent=2, ensure_ascii=False))
        return 0
    rows = [(p.name, p.family, p.signature, p.template) for p in patterns]
    widths = [max(len(r[i]) for r in rows) for i in range(3)]
    for row in rows:
        print("  ".join(cell.ljust(w) for cell, w in zip(row[:3], widths, strict=True)), row[3])
    return 0


def _show(args: argparse.Namespace) -> int:
    from ltlkit.patterns.library import find, load_library

    p = find(load_library(), args.name)
    record = _record(p)
    if args.format == "json":
        print(json.dumps(record, indent=2, ensure_ascii=False))
        return 0
    print(f"{p.name} ({p.family})")
    print(f"  {p.description}")
    print("parameters:")
    for q in p.params:
        print(f"  {q.signature():<20} {q.kind:<6} {q.description}")
    print(f"template: {p.template}")
    print(f"example:  {record['example']}")
    print(f"source:   {p.source}")
    return 0


def _split(text: str) -> tuple[str, str]:
    key, sep, value = text.partition("=")
    if not sep or not key.strip():
        raise LtlkitError(f"expected KEY=VALUE, got {text!r}")
    return key.strip(), value


def _instantiate(args: argparse.Namespace) -> int:
    from ltlkit.ltl.printer import to_spot, to_unicode
    from ltlkit.patterns.library import find, load_library

    p = find(load_library(), args.name)
    bare: list[str] = []
    named: dict[str, str] = {}
    pairs: list[tuple[str, str]] = []
    for text in args.values:
        if "=" in text:
            pairs.append(_split(text))
        elif pairs:
            raise LtlkitError(f"the bare value {text!r} comes after KEY=VALUE parameters")
        else:
            bare.append(text)
    pairs += [_split(text) for text in args.param]
    for key, value in pairs:
        if key in named:
            raise LtlkitError(f"parameter {key!r} is given twice")
        named[key] = value
    formula = p.instantiate(*bare, **named)
    text = to_unicode(formula) if args.unicode else to_spot(formula)
    if args.format == "json":
        print(json.dumps({"pattern": p.name, "formula": text}, indent=2, ensure_ascii=False))
    else:
        print(text)
    return 0
