"""The verbs' reference in ``docs/cli.md``, written from the argparse parsers.

``python -m ltlkit.cli.docgen`` rewrites the part of ``docs/cli.md`` between
:data:`BEGIN` and :data:`END` (the hand-written contract above it stays as it is);
``--check`` changes nothing and exits 1 when the file differs from the parsers.
The text is built from each parser's actions, not from ``format_help``, so it is
the same on every Python version.  ``tests/test_cli_docs.py`` runs the check.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterator, Sequence
from pathlib import Path

from ltlkit.cli import build_parser

__all__ = ["BEGIN", "END", "DOC", "reference", "render", "main"]

BEGIN = "<!-- BEGIN reference: written by `python -m ltlkit.cli.docgen`; do not edit -->"
END = "<!-- END reference -->"
#: The page, from the repository's root.
DOC = Path("docs") / "cli.md"


def _verbs(
    parser: argparse.ArgumentParser,
) -> Iterator[tuple[argparse.ArgumentParser, str]]:
    """Every verb's parser below ``parser`` (sub-verbs too) with its one-line help."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            helps = {a.dest: a.help or "" for a in action._choices_actions}
            for name, child in action.choices.items():
                yield child, helps.get(name, "")
                yield from _verbs(child)


def _metavar(action: argparse.Action) -> str:
    if action.metavar is not None:
        return str(action.metavar)
    if action.choices is not None:
        return "{" + ",".join(str(c) for c in action.choices) + "}"
    return action.dest.upper()


def _invocation(action: argparse.Action) -> str:
    """``-o FILE``, ``--output FILE`` (or the positional's name), in backquotes."""
    m = _metavar(action)
    if not action.option_strings:
        shown = {"?": f"[{m}]", "*": f"[{m} ...]", "+": f"{m} [{m} ...]"}.get(
            action.nargs, m  # type: ignore[arg-type]
        )
        return f"`{shown}`"
    if action.nargs == 0:
        tail = ""
    elif action.nargs == "?":
        tail = f"[={m}]"
    else:
        tail = f" {m}"
    return ", ".join(f"`{s}{tail}`" for s in action.option_strings)


def _help(parser: argparse.ArgumentParser, action: argparse.Action) -> str:
    text = parser._get_formatter()._expand_help(action) if action.help else ""
    return " ".join(text.split())


def _paragraphs(text: str | None) -> list[str]:
    """A description or epilog: its newline-separated parts, each on one line."""
    return [" ".join(part.split()) for part in (text or "").split("\n") if part.strip()]


def _verb_section(parser: argparse.ArgumentParser, summary: str) -> list[str]:
    lines = [f"### `{parser.prog}`", ""]
    if summary:
        lines += [summary[0].upper() + summary[1:] + ".", ""]
    for part in _paragraphs(parser.description):
        lines += [part, ""]
    for group in parser._action_groups:
        shown = [
            a
            for a in group._group_actions
            if a.help is not argparse.SUPPRESS and not isinstance(a, argparse._SubParsersAction)
        ]
        if not shown:
            continue
        title = group.title or "options"
        lines += [f"{title[0].upper()}{title[1:]}:", ""]
        for action in shown:
            help_text = _help(parser, action)
            lines.append(f"- {_invocation(action)}" + (f": {help_text}" if help_text else ""))
        lines.append("")
    subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    for action in subs:
        names = ", ".join(f"`{name}`" for name in action.choices)
        lines += [f"Sub-verbs: {names}.", ""]
    for part in _paragraphs(parser.epilog):
        lines += [part, ""]
    return lines


def reference() -> str:
    """The reference block, markers included, as the parsers give it."""
    root = build_parser()
    lines = [
        BEGIN,
        "",
        "## Reference",
        "",
        "Every verb's options as its parser defines them (`ltlkit VERB --help` prints "
        "the same).  The groups come in one order: input, processing, output, "
        "miscellaneous.",
        "",
    ]
    for parser, summary in _verbs(root):
        lines += _verb_section(parser, summary)
    lines.append(END)
    return "\n".join(lines) + "\n"


def render(current: str) -> str:
    """``current`` (the page's text) with its reference block replaced, or appended
    after the hand-written part when the page has none yet."""
    block = reference()
    start = current.find(BEGIN)
    end = current.find(END)
    if start == -1 or end == -1 or end < start:
        head = current.rstrip("\n")
        return f"{head}\n\n{block}" if head else block
    return current[:start] + block + current[end + len(END) :].lstrip("\n")


def main(argv: Sequence[str] | None = None) -> int:
    """Rewrite the page (or, with ``--check``, say whether it is up to date)."""
    parser = argparse.ArgumentParser(
        prog="python -m ltlkit.cli.docgen",
        description="Write the verbs' reference in docs/cli.md from the parsers.",
    )
    parser.add_argument("--check", action="store_true", help="change nothing; exit 1 if stale")
    parser.add_argument("--doc", metavar="FILE", default=str(DOC), help=f"default {DOC}")
    args = parser.parse_args(argv)
    path = Path(args.doc)
    try:
        current = path.read_text(encoding="utf-8")
    except OSError as exc:
        print(f"docgen: error: {path}: cannot read: {exc.strerror}", file=sys.stderr)
        return 2
    wanted = render(current)
    if args.check:
        if wanted != current:
            print(f"docgen: {path} differs from the parsers: run python -m ltlkit.cli.docgen",
                  file=sys.stderr)
            return 1
        return 0
    if wanted != current:
        from ltlkit.cli._atomic import write_file

        write_file(path, wanted, "the page")
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
