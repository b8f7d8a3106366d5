"""The Lark grammars (``ltl.lark``, ``hoa.lark``) and their parsers, built once.

Building an LALR parser from a grammar takes longer than starting Python, so the
built tables are kept in lark's cache, one file per grammar in the user's cache
folder (``$LTLKIT_CACHE_DIR``, else ``$XDG_CACHE_HOME/ltlkit``, else
``~/.cache/ltlkit``; ``LTLKIT_CACHE_DIR=`` with no value turns the cache off).
The cache file records a digest of the grammar, the options and the versions of
lark and Python: when any of them changes the file is stale and lark builds the
parser again and rewrites it.  An unreadable or unwritable cache only costs the
build.  See ``docs/cli.md``.

Line numbers: lark counts lines at ``\\n`` only; :func:`split_lines` is that one
rule, used by every message that quotes a line, so line, column and caret agree
for any text (``\\f``, ``\\v``, ``\\r``, ``\\x85``, ``\\u2028`` stay inside a line).
"""

from __future__ import annotations

import functools
import os
from pathlib import Path
from typing import Any

__all__ = ["load", "cache_file", "split_lines", "LINE_BREAK"]

#: The only character that ends a line, for lark and for every message.
LINE_BREAK = "\n"

_HERE = Path(__file__).resolve().parent


def split_lines(text: str) -> list[str]:
    """The lines of ``text`` as lark numbers them (``['']`` for the empty text)."""
    return text.split(LINE_BREAK)


def _cache_dir() -> Path | None:
    given = os.environ.get("LTLKIT_CACHE_DIR")
    if given is not None:
        return Path(given) if given else None
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "ltlkit"


def cache_file(name: str) -> Path | None:
    """Where the built parser of grammar ``name`` is cached (None: no cache)."""
    folder = _cache_dir()
    if folder is None:
        return None
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None
    return folder / f"{name}.lark-cache"


@functools.cache
def load(name: str, **options: Any) -> Any:
    """The LALR parser of ``grammars/<name>.lark`` with lark ``options``, built once."""
    from lark import Lark

    path = cache_file(name)
    grammar = (_HERE / f"{name}.lark").read_text(encoding="utf-8")
    kwargs: dict[str, Any] = {"parser": "lalr", **options}
    if path is not None:
        kwargs["cache"] = str(path)
    return Lark(grammar, import_paths=[str(_HERE)], **kwargs)
