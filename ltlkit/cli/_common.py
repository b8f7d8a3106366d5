"""What several verbs share: reading formulas, writing outputs, reporting bad lines."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from ltlkit.cli._atomic import write_file
from ltlkit.errors import LtlkitError, LtlSyntaxError

if TYPE_CHECKING:  # the parser (and lark) is imported by the verbs that read formulas
    from ltlkit.ltl.formula import Formula

__all__ = [
    "FormulaInput",
    "METHODS_TEXT",
    "OptionGroups",
    "option_groups",
    "add_method_option",
    "add_parallel_options",
    "add_output_option",
    "add_output_dir_option",
    "add_format_option",
    "add_db_option",
    "DeprecatedAlias",
    "warn",
    "read_text",
    "add_formula_options",
    "read_formulas",
    "write_output",
    "report",
]

#: The allocation methods, for help texts (``reputation.METHODS`` is the source;
#: spelt out here so that ``--help`` does not import the reputation stage).
METHODS_TEXT = (
    "reputation, reputation-paper, beta, oracle, thompson, tail, clairvoyant, greedy, sequence, "
    "simultaneous, random, auction, optimal"
)


#: Where a verb's options are added: ``argparse``'s container, or one of its groups.
Options = argparse._ActionsContainer

#: The date the old option spellings became hidden aliases (their warnings give it).
DEPRECATED_SINCE = "2026-12-23"


@dataclass(frozen=True)
class OptionGroups:
    """A verb's option groups, in the order of Spot's command-line tools: what it
    reads, how it processes, what it writes.  :func:`ltlkit.cli.build_parser` puts
    the miscellaneous options (``--help``, ``--debug``) after them."""

    input: argparse._ArgumentGroup
    processing: argparse._ArgumentGroup
    output: argparse._ArgumentGroup


def option_groups(parser: argparse.ArgumentParser) -> OptionGroups:
    """The three groups of ``parser`` (empty groups are not shown in ``--help``)."""
    return OptionGroups(
        parser.add_argument_group("input options"),
        parser.add_argument_group("processing options"),
        parser.add_argument_group("output options"),
    )


def warn(prog: str, text: str) -> None:
    """One warning line on standard error (a closed stderr is ignored)."""
    try:
        print(f"{prog}: warning: {text}", file=sys.stderr, flush=True)
    except (OSError, ValueError, AttributeError):
        pass


class DeprecatedAlias(argparse.Action):
    """An old spelling of an option, hidden from ``--help``: it stores (or, with
    ``append=True``, appends) its value under the new option's ``dest`` and warns
    on standard error that ``new`` replaces it."""

    def __init__(
        self,
        option_strings: list[str],
        dest: str,
        *,
        new: str,
        append: bool = False,
        **kwargs: object,
    ) -> None:
        kwargs.setdefault("default", argparse.SUPPRESS)
        kwargs["help"] = argparse.SUPPRESS
        super().__init__(option_strings, dest, **kwargs)  # type: ignore[arg-type]
        self.new = new
        self.append = append

    def __call__(
        self,
        parser: argparse.ArgumentParser,
        namespace: argparse.Namespace,
        values: object,
        option_string: str | None = None,
    ) -> None:
        warn(parser.prog, f"{option_string} is deprecated since {DEPRECATED_SINCE}: "
             f"use {self.new}")
        if self.append:
            values = [*(getattr(namespace, self.dest, None) or []), values]
        setattr(namespace, self.dest, values)


def add_output_option(group: Options, *, captured: bool = True) -> None:
    """``-o/--output FILE``, the one definition of ``-o``: the verb's report (or, for
    ``translate``, the automaton) goes to FILE instead of standard output, written
    whole or not at all (:mod:`ltlkit.cli._atomic`).

    ``captured``: :func:`ltlkit.cli.main` collects what the verb prints and writes
    FILE only if the verb ends without an error; otherwise the verb writes FILE
    itself (with :func:`write_output`)."""
    group.add_argument(
        "-o",
        "--output",
        metavar="FILE",
        default=None,
        help="write the output to FILE instead of standard output ('-': standard output)",
    )
    group.set_defaults(capture_output=captured)


def add_output_dir_option(group: Options, what: str) -> None:
    """``--output-dir DIR``: the folder of a verb that writes several files."""
    group.add_argument(
        "--output-dir", metavar="DIR", default=None, help=f"write {what} into the folder DIR"
    )


def add_format_option(
    group: Options, choices: tuple[str, ...] = ("text", "json"), default: str = "text"
) -> None:
    """``--format FMT``: the report as text (the default) or JSON."""
    group.add_argument(
        "--format",
        choices=choices,
        default=default,
        help=f"output format: {', '.join(choices)} (default {default})",
    )


def add_db_option(group: Options, *, records: bool) -> None:
    """``--db FILE``: the reputation ledger.  A verb that ``records`` outcomes creates
    FILE if it is missing; a reading verb only reads (``--create-db`` creates)."""
    if records:
        help_text = (
            "a reputation ledger (SQLite) to start from and record the outcomes in, "
            "created if missing (default: none; every run starts from the spec's state)"
        )
    else:
        help_text = (
            "the reputation ledger (SQLite) to read (default: SPEC.ledger.sqlite beside "
            "SPEC if there is one, else the spec's initial state); nothing is written"
        )
    group.add_argument("--db", metavar="FILE", default=None, help=help_text)
    if not records:
        group.add_argument(
            "--create-db",
            action="store_true",
            help="when there is no ledger (at --db FILE, or beside SPEC), create it from "
            "the spec's initial state",
        )


def add_parallel_options(group: Options, *, workers_default: str) -> None:
    """``--workers/-j K`` and ``--scheduler ADDRESS``: where many independent jobs run
    (:func:`ltlkit.parallel.run_many`); ``workers_default`` says what no ``-j`` means."""
    group.add_argument(
        "--workers",
        "-j",
        metavar="K",
        type=int,
        default=None,
        help=f"local worker processes (default: {workers_default}; 1 runs in this process)",
    )
    group.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        default=None,
        help="run on the Dask distributed scheduler at ADDRESS (tcp://host:port)",
    )


def method_name(text: str) -> str:
    """A ``--method`` value; an unknown one is a mistake on the command line, not in the spec."""
    if text not in METHODS_TEXT.split(", "):
        raise LtlkitError(
            f"--method: unknown allocation method {text!r}; choose one of {METHODS_TEXT}",
            file="command line",
        )
    return text


def method_names(values: list[str]) -> list[str] | None:
    """The methods of a repeatable, comma-separated ``--method`` (None: none given)."""
    names = [method_name(name) for name in iter_nonempty(values)]
    return names or None


def check_command_line(args: argparse.Namespace) -> None:
    """Checks of option values shared by several verbs, before the verb runs; then
    the verb's own ``prepare(args)``, if it sets one (it may settle ``args.output``
    before :func:`ltlkit.cli.main` decides where the output goes)."""
    method = getattr(args, "method", None)
    if isinstance(method, str):
        method_name(method)
    prepare = getattr(args, "prepare", None)
    if prepare is not None:
        prepare(args)


def add_method_option(group: Options) -> None:
    """``--method``/``-m M``: one allocation method, by default the spec's."""
    group.add_argument(
        "--method",
        "-m",
        metavar="M",
        default=None,
        help=f"one of {METHODS_TEXT} (default: the spec's [allocation] method)",
    )


@dataclass(frozen=True)
class FormulaInput:
    """A formula with where it came from (``file:line`` or ``-f``/argument)."""

    formula: Formula
    origin: str


def add_formula_options(group: Options) -> None:
    """Spot's input options: positional formulas, ``-f FORMULA``, ``-F FILE``."""
    group.add_argument("formulas", nargs="*", metavar="FORMULA", help="LTL formula(s)")
    group.add_argument(
        "-f", "--formula", action="append", default=[], metavar="FORMULA", help="an LTL formula"
    )
    group.add_argument(
        "-F",
        "--file",
        action="append",
        default=[],
        metavar="FILE",
        help="a file with one formula a line ('#' comments, blank lines skipped; '-' for stdin)",
    )


def report(error: LtlkitError, verb: str) -> None:
    """Print one error paragraph on standard error (a closed stderr is ignored: the
    caller's exit status says what happened)."""
    try:
        print(f"ltlkit {verb}: error: {error}", file=sys.stderr, flush=True)
    except (OSError, ValueError, AttributeError):
        pass


#: How messages name the standard input (``-F -``).
STDIN = "standard input"


def read_text(name: str, what: str) -> str:
    """The UTF-8 text of file ``name`` (``-`` for stdin); an unreadable file or a byte
    that is not UTF-8 is an :class:`LtlkitError` naming the file (and line, column)."""
    try:
        if name != "-":
            data = Path(name).read_bytes()
        elif hasattr(sys.stdin, "buffer"):
            data = sys.stdin.buffer.read()
        else:  # a text stream put in place of stdin (tests, embedding)
            return sys.stdin.read()
    except OSError as exc:
        raise LtlkitError(f"cannot read the {what}: {exc.strerror or exc}", file=name) from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        column = (
            len(data[data.rfind(b"\n", 0, exc.start) + 1 : exc.start].decode("utf-8", "replace"))
            + 1
        )
        raise LtlkitError(
            f"the {what} is not UTF-8 text (byte 0x{data[exc.start]:02x})",
            file=name,
            line=line,
            column=column,
        ) from None


def read_formulas(args: argparse.Namespace, verb: str) -> tuple[list[FormulaInput], int]:
    """All the formulas of the command line; bad lines of files are reported and skipped.

    Returns the formulas and the number of bad inputs.  A bad ``-f`` formula (named
    ``command line``), an unreadable file or a file without formulas is reported
    the same way; the caller decides the exit status.
    """
    from ltlkit.ltl.parser import parse, parse_many

    out: list[FormulaInput] = []
    bad = 0
    given = [*args.formulas, *args.formula]
    for i, text in enumerate(given, start=1):
        origin = "command line" if len(given) == 1 else f"command line (formula {i})"
        try:
            out.append(FormulaInput(parse(text, source=origin), origin))
        except LtlSyntaxError as exc:
            report(exc, verb)
            bad += 1
    for given_name in args.file:
        name = STDIN if given_name == "-" else given_name
        try:
            text = read_text(given_name, "formula file")
        except LtlkitError as exc:
            exc.file = name
            report(exc, verb)
            bad += 1
            continue
        found = parse_many(text, source=name)
        if not found:
            report(
                LtlkitError("the file holds no formula (only blank lines and comments)", file=name),
                verb,
            )
            bad += 1
        for line, result in found:
            if isinstance(result, LtlSyntaxError):
                report(result, verb)
                bad += 1
            else:
                out.append(FormulaInput(result, f"{name}:{line}"))
    if not out and not bad:
        raise LtlkitError(
            "no formula given (use FORMULA, -f FORMULA or -F FILE)", file="command line"
        )
    return out, bad


def write_output(text_or_bytes: str | bytes, output: str | None) -> None:
    """Write to ``output`` whole or not at all (see :mod:`ltlkit.cli._atomic`), or to stdout."""
    if isinstance(text_or_bytes, str) and not text_or_bytes.endswith("\n"):
        text_or_bytes += "\n"
    if output is None or output == "-":
        if isinstance(text_or_bytes, bytes):
            sys.stdout.flush()
            sys.stdout.buffer.write(text_or_bytes)
            sys.stdout.buffer.flush()
        else:
            sys.stdout.write(text_or_bytes)
        return
    write_file(output, text_or_bytes)


def iter_nonempty(items: list[str]) -> Iterator[str]:
    """The non-empty, stripped entries of a comma-separated option."""
    for item in items:
        for part in item.split(","):
            if part.strip():
                yield part.strip()
