"""The ``ltlkit`` command line: a thin root that dispatches to one module per verb.

Each verb module exposes ``register(subparsers)``, which adds its parser and sets
``func`` to a callable ``(args) -> int`` returning the exit status: 0 holds, 1
checked and does not hold, 2 bad input (or a failed write).  :func:`main` is the
one guard: any other exception is an internal error, exit 3.  No algorithm lives
here.  See ``docs/cli.md``.
"""

from __future__ import annotations

import argparse
import contextlib
import errno
import importlib
import io
import os
import sys
from collections.abc import Iterator, Sequence

from ltlkit import __version__
from ltlkit.errors import LtlkitError

__all__ = ["main", "build_parser", "VERB_MODULES"]

#: Verb modules in the order ``ltlkit --help`` lists them.  A module that cannot
#: be imported (its stage not installed) is skipped, not fatal.
VERB_MODULES: tuple[str, ...] = (
    "ltlkit.cli.parse",
    "ltlkit.cli.translate",
    "ltlkit.cli.draw",
    "ltlkit.cli.patterns",
    "ltlkit.cli.check",
    "ltlkit.cli.plan",
    "ltlkit.cli.allocate",
    "ltlkit.cli.reputation",
    "ltlkit.cli.simulate",
    "ltlkit.cli.compare",
)

#: The exit statuses, ending every ``--help`` on a line of its own (a failed write
#: counts as bad input; 3 is a bug, whose traceback ``--debug`` prints).
EXIT_STATUS_HELP = "exit status: 0 ok, 1 checked and does not hold, 2 bad input, 3 internal error"


class _HelpFormatter(argparse.HelpFormatter):
    """argparse's formatter, except that a newline in a description or epilog stays."""

    def _fill_text(self, text: str, width: int, indent: str) -> str:
        return "\n".join(
            super(_HelpFormatter, self)._fill_text(part, width, indent) for part in text.split("\n")
        )


def _walk(parser: argparse.ArgumentParser) -> Iterator[argparse.ArgumentParser]:
    """``parser`` and every sub-parser below it."""
    yield parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for child in dict.fromkeys(action.choices.values()):
                yield from _walk(child)


def _misc_last(parser: argparse.ArgumentParser) -> None:
    """``--help`` lists a verb's input, processing and output options first and the
    miscellaneous ones (``-h``, ``--debug``) last, as Spot's tools do."""
    misc = parser._optionals
    if len(parser._action_groups) > 2:
        misc.title = "miscellaneous options"
        parser._action_groups.remove(misc)
        parser._action_groups.append(misc)


def build_parser() -> argparse.ArgumentParser:
    """The root parser with every available verb registered.

    Every parser, the root's and each verb's, takes ``--debug`` and states the
    exit statuses in its ``--help``; a verb's option groups come in the order of
    :func:`ltlkit.cli._common.option_groups`, the miscellaneous options last.
    """
    parser = argparse.ArgumentParser(
        prog="ltlkit",
        description=(
            "LTL, Büchi automata, task decomposition and allocation for multi-robot missions."
        ),
        epilog=EXIT_STATUS_HELP,
    )
    parser.add_argument("--version", action="version", version=f"ltlkit {__version__}")
    sub = parser.add_subparsers(dest="verb", metavar="VERB")
    for name in VERB_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name == name:
                continue
            raise
        module.register(sub)
    for p in _walk(parser):
        p.add_argument(
            "--debug",
            action="store_true",
            default=False if p is parser else argparse.SUPPRESS,
            help="on an internal error (exit status 3, a bug: please report it), "
            "print the traceback",
        )
        p.formatter_class = _HelpFormatter
        _misc_last(p)
        if "3 internal error" not in (p.epilog or ""):
            p.epilog = f"{p.epilog}\n{EXIT_STATUS_HELP}" if p.epilog else EXIT_STATUS_HELP
    return parser


def _say(text: str) -> None:
    """One paragraph on standard error; a closed stderr does not change the exit status."""
    try:
        print(text, file=sys.stderr, flush=True)
    except (OSError, ValueError):
        pass


def _silence_stdout() -> None:
    """After a broken pipe, point stdout at /dev/null so the exit flush cannot fail."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError, io.UnsupportedOperation):
        pass


def _locate(exc: LtlkitError, spec: str) -> None:
    """A mistake found in a spec's contents by a later stage names the spec, and the
    line of its key when the key is written in the spec."""
    exc.file = spec
    if exc.key and exc.line is None and spec.endswith(".toml"):
        try:
            from ltlkit.spec import load_mission

            exc.line = load_mission(spec).source.line_of(exc.key)
        except (LtlkitError, OSError):
            pass


def _run_verb(args: argparse.Namespace) -> int:
    """The verb's status; with ``capture_output`` and ``-o FILE``, what it prints goes
    to FILE, written whole once the verb has returned (never when it raised, nor
    when it printed nothing and found bad input)."""
    from ltlkit.cli._common import check_command_line

    check_command_line(args)
    output = getattr(args, "output", None)
    if not getattr(args, "capture_output", False) or output in (None, "-"):
        return int(args.func(args))
    from ltlkit.cli._atomic import write_file

    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        status = int(args.func(args))
    if buffer.getvalue() or status != 2:  # bad input and nothing to show: keep the file
        write_file(output, buffer.getvalue())
    return status


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status (also used by ``python -m ltlkit``).

    0 holds, 1 checked and does not hold, 2 bad input or a failed write, 3 an
    internal error (any unexpected exception: one line, the traceback only with
    ``--debug``).
    """
    raw = list(sys.argv[1:] if argv is None else argv)
    verb = "ltlkit"
    args: argparse.Namespace | None = None
    try:
        parser = build_parser()
        args = parser.parse_args(raw)
        if getattr(args, "func", None) is None:
            parser.print_help()
            return 2
        verb = f"ltlkit {args.verb}"
        status = _run_verb(args)
        sys.stdout.flush()
        return status
    except LtlkitError as exc:
        spec = getattr(args, "spec", None)
        if exc.file is None and isinstance(spec, str):
            _locate(exc, spec)
        _say(f"{verb}: error: {exc}")
        return 2
    except RecursionError:
        spec = getattr(args, "spec", None)
        where = f"{spec}: " if isinstance(spec, str) else ""
        _say(f"{verb}: error: {where}the input is nested too deeply to process")
        return 2
    except MemoryError:
        _say(f"{verb}: error: the input needs more memory than is available")
        return 2
    except BrokenPipeError:
        _silence_stdout()
        _say(f"{verb}: error: standard output was closed before the output was complete")
        return 2
    except OSError as exc:
        if exc.errno in _WRITE_ERRNOS:
            _silence_stdout()
            _say(f"{verb}: error: cannot write the output: {exc.strerror}")
            return 2
        return _internal(verb, exc, raw)
    except KeyboardInterrupt:
        _say(f"{verb}: interrupted")
        return 130
    except Exception as exc:
        return _internal(verb, exc, raw)


#: Errors of a write to standard output (a full disk, a closed pipe, a quota).
_WRITE_ERRNOS = frozenset({errno.ENOSPC, errno.EPIPE, errno.EDQUOT, errno.EFBIG})


def _internal(verb: str, exc: BaseException, raw: list[str]) -> int:
    text = f"{type(exc).__name__}: {exc}" if str(exc) else type(exc).__name__
    _say(f"{verb}: internal error: {text:.300}, please report it (run with --debug for details)")
    if "--debug" in raw:
        import traceback

        _say("".join(traceback.format_exception(exc)).rstrip())
    return 3


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
