"""``ltlkit translate``: LTL formulas to Büchi automata in HOA, never claim, DOT, ..."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from ltlkit.cli._common import (
    DEPRECATED_SINCE,
    FormulaInput,
    Options,
    add_formula_options,
    add_output_dir_option,
    add_output_option,
    iter_nonempty,
    option_groups,
    read_formulas,
    report,
    warn,
    write_output,
)
from ltlkit.errors import LimitError, LtlkitError
from ltlkit.planning.gc_pause import frozen_gc, paused_gc
from ltlkit.progress import ProgressBar

#: Default of ``--max-states`` (the library's ``ltlkit.translation.translator.MAX_STATES``, spelt
#: out so that ``--help`` does not import the translator).
MAX_STATES = 50_000

__all__ = ["register", "add_translation_options", "translate_input"]

#: The automaton's formats; ``stats`` is the old spelling of ``--stats``, hidden.
FORMATS = ("hoa", "never", "dot", "svg", "png", "text")
_DEFAULT_STATS = "\0default"
_PROG = "ltlkit translate"


def add_translation_options(p: Options) -> None:
    """Processing options shared by ``translate`` and ``draw``."""
    p.add_argument(
        "--alphabet",
        choices=("propositional", "events"),
        default="propositional",
        help="letters are valuations of the atoms (default) or single events",
    )
    p.add_argument(
        "--events",
        action="append",
        default=[],
        metavar="E1,E2,...",
        help="the alphabet's names, a superset of the formula's atoms (default: its atoms)",
    )
    p.add_argument(
        "--type",
        dest="kind",
        choices=("tgba", "ba"),
        default="tgba",
        help="transition-based generalized Büchi (default) or state-based Büchi",
    )
    p.add_argument("--no-simplify", action="store_true", help="do not rewrite the formula first")


def add_max_states_option(p: Options) -> None:
    """``--max-states N`` of ``translate`` (``draw`` has the checker's, which bounds its
    translations too)."""
    p.add_argument(
        "--max-states",
        type=_positive,
        default=MAX_STATES,
        metavar="N",
        help=f"give up (exit 2) on a formula whose automaton passes N states "
        f"(default {MAX_STATES})",
    )


def translate_input(  # type: ignore[no-untyped-def]
    item: FormulaInput, args: argparse.Namespace, *, progress: bool = True
):
    """Translate one formula with the command line's options; returns (automaton, seconds)."""
    from ltlkit.translation.translator import translate

    events = command_line_events(args.events)
    limit = getattr(args, "max_states", None) or MAX_STATES
    start = time.perf_counter()
    try:
        # A bar against the state bound, drawn only on a terminal and only for a
        # translation that takes more than a second (docs/cli.md).
        with ProgressBar(limit, label=f"{item.origin}: states (of at most)", erase=True,
                         delay=1.0, estimate=False, enabled=progress) as bar:
            aut = translate(
                item.formula,
                alphabet=args.alphabet,
                kind=args.kind,
                events=events,
                simplify_formula=not args.no_simplify,
                max_states=limit,
                progress=bar.advance if bar.enabled else None,
            )
    except LimitError as exc:
        hint = ""
        if "states" in exc.message:
            hint = f" (--max-states, now {limit})"
        raise LimitError(f"{item.origin}: {exc.message}{hint}") from None
    except LtlkitError as exc:
        raise type(exc)(f"{item.origin}: {exc.message}") from None
    return aut, time.perf_counter() - start


def command_line_events(values: list[str]) -> list[str] | None:
    """The names of ``--events``; a name given twice is bad input on the command line."""
    events = list(iter_nonempty(values))
    seen: set[str] = set()
    for name in events:
        if name in seen:
            raise LtlkitError(f"--events names {name!r} twice", file="command line")
        seen.add(name)
    return events or None


def _positive(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, not {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {value}")
    return value


def _render(aut, fmt: str, stats_format: str | None, seconds: float):  # type: ignore[no-untyped-def]
    from ltlkit import formats

    if fmt == "hoa":
        return formats.to_hoa(aut)
    if fmt == "never":
        return formats.to_never(aut, aut.name)
    if fmt == "dot":
        return formats.to_dot(aut)
    if fmt in ("svg", "png"):
        return formats.render(formats.to_dot(aut), fmt)
    if fmt == "stats":
        if stats_format is None:
            return formats.format_stats(aut, formula=aut.name, seconds=seconds)
        return formats.format_stats(aut, stats_format, formula=aut.name, seconds=seconds)
    return formats.to_text(aut)


def _output_dir(args: argparse.Namespace, fmt: str, count: int) -> str | None:
    """The folder of one file per formula, if the command line asks for one (the old
    ``-o DIR`` of images too, with a warning); bad combinations are errors."""
    out_dir = args.output_dir
    if out_dir is None and fmt in ("svg", "png") and args.output and Path(args.output).is_dir():
        warn(_PROG, f"-o DIR for a folder of images is deprecated since {DEPRECATED_SINCE}: "
             "use --output-dir DIR (-o names one file)")
        out_dir, args.output = args.output, None
    if out_dir is not None and args.output is not None:
        raise LtlkitError("give -o FILE or --output-dir DIR, not both", file="command line")
    if out_dir is not None and fmt == "stats":
        raise LtlkitError(
            "--stats prints one line per formula: use -o FILE, not --output-dir",
            file="command line",
        )
    if fmt in ("svg", "png") and out_dir is None:
        if args.output is None:
            raise LtlkitError(
                f"--format {fmt} writes binary images: give -o FILE or --output-dir DIR",
                file="command line",
            )
        if count > 1:
            raise LtlkitError(
                f"{count} formulas make {count} images: give --output-dir DIR, not -o FILE",
                file="command line",
            )
    return out_dir


def _run(args: argparse.Namespace) -> int:
    if args.format == "stats":
        warn(_PROG, f"--format stats is deprecated since {DEPRECATED_SINCE}: use --stats[=FMT]")
        args.format = "hoa"
        if args.stats is None:
            args.stats = _DEFAULT_STATS
    fmt = "stats" if args.stats is not None else args.format
    stats_format = None if args.stats in (None, _DEFAULT_STATS) else args.stats
    if fmt == "never" and args.kind != "ba":
        args.kind = "ba"  # a never claim is a state-based Büchi automaton
    inputs, bad = read_formulas(args, "translate")
    out_dir = _output_dir(args, fmt, len(inputs))
    outputs: list[str | bytes] = []
    done: list[FormulaInput] = []
    # The collector leaves alone what exists now (the modules, the parsed formulas,
    # which live to the end); with no collection within one formula, it visits only
    # what a formula leaves behind, once (docs/translator.md, "Throughput").
    with frozen_gc(), ProgressBar(
        len(inputs), label="translate", enabled=len(inputs) > 1, erase=True
    ) as progress:
        for item in inputs:
            try:
                # No cyclic collection within one formula: the translation's many
                # short-lived tuples form no cycles, and each pass would visit them.
                with paused_gc():
                    aut, seconds = translate_input(item, args, progress=len(inputs) == 1)
                    outputs.append(_render(aut, fmt, stats_format, seconds))
                done.append(item)
            except LtlkitError as exc:
                report(exc, "translate")
                bad += 1
            progress.advance()
    if out_dir is not None:
        suffix = "txt" if fmt == "text" else fmt
        for item, data in zip(done, outputs, strict=True):
            name = item.origin.replace(":", "-").replace(" ", "-").replace("/", "_")
            write_output(data, str(Path(out_dir) / f"{name}.{suffix}"))
    elif fmt in ("svg", "png"):
        if outputs:
            write_output(outputs[0], args.output)
    elif outputs:
        texts = [o if isinstance(o, str) else o.decode() for o in outputs]
        write_output("\n".join(t.rstrip("\n") for t in texts), args.output)
    return 2 if bad else 0


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the ``translate`` verb."""
    from ltlkit.cli import EXIT_STATUS_HELP

    p = sub.add_parser(
        "translate",
        help="translate LTL formulas into Büchi automata",
        description="Translate LTL formulas into transition-based generalized Büchi automata "
        "(TGBA) or state-based Büchi automata (BA), over propositional valuations or "
        "single events.  A file with bad lines reports each and translates the others.",
        epilog="stats codes: %s states, %e edges, %t transitions, %a acceptance sets, "
        "%d deterministic, %p complete, %c SCCs, %n nondeterministic states, %f formula, "
        "%r seconds.\n" + EXIT_STATUS_HELP,
    )
    groups = option_groups(p)
    add_formula_options(groups.input)
    add_translation_options(groups.processing)
    add_max_states_option(groups.processing)
    groups.output.add_argument(
        "--format",
        choices=(*FORMATS, "stats"),
        metavar="FMT",
        default="hoa",
        help=f"the automaton's format: {', '.join(FORMATS)} (default hoa)",
    )
    groups.output.add_argument(
        "--stats",
        metavar="FMT",
        nargs="?",
        const=_DEFAULT_STATS,
        default=None,
        help="print a printf-style statistics line per formula instead of the automaton "
        "(FMT: the codes below; default: states, edges, transitions, sets, deterministic, "
        "complete)",
    )
    add_output_option(groups.output, captured=False)
    add_output_dir_option(groups.output, "one file per formula (FORMULA-ORIGIN.FMT)")
    p.set_defaults(func=_run)
