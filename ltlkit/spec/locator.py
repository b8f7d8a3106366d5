"""Where a key of a TOML text is: :mod:`tomllib` keeps no positions, so the text is
scanned once and each key path (``robots[2].thrust``) is mapped to its line.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

__all__ = ["SourceMap", "join_key"]


@dataclass(frozen=True)
class SourceMap:
    """Where each key path of a TOML text starts: ``line_of("robots[2].thrust")``.

    Paths are canonical: tables and keys joined by dots, array elements (arrays of
    tables and elements of multi-line arrays) by ``[i]``.  A path that was not seen
    falls back to its nearest recorded ancestor, so an error always gets a line when
    any part of its path is in the text.
    """

    file: str | None
    lines: Mapping[str, int]

    @classmethod
    def from_text(cls, text: str, file: str | None = None) -> SourceMap:
        return cls(file, MappingProxyType(_index_lines(text)))

    def line_of(self, path: str) -> int | None:
        while path:
            if path in self.lines:
                return self.lines[path]
            path = _parent_path(path)
        return None


def join_key(prefix: str, key: str) -> str:
    return f"{prefix}.{key}" if prefix else key


def _parent_path(path: str) -> str:
    if path.endswith("]"):
        return path[: path.rindex("[")]
    return path.rpartition(".")[0]


_BARE_KEY = r"[A-Za-z0-9_-]+"
_KEY = rf'(?:{_BARE_KEY}|"(?:[^"\\]|\\.)*"|\'[^\']*\')'
_DOTTED = rf"{_KEY}(?:\s*\.\s*{_KEY})*"
_HEADER_AOT = re.compile(rf"^\s*\[\[\s*({_DOTTED})\s*\]\]")
_HEADER = re.compile(rf"^\s*\[\s*({_DOTTED})\s*\]")
_KEYVAL = re.compile(rf"^\s*({_DOTTED})\s*=\s*(.*)$")
_KEY_PART = re.compile(_KEY)


def _key_parts(dotted: str) -> list[str]:
    parts = []
    for m in _KEY_PART.finditer(dotted):
        k = m.group(0)
        if k[0] in "\"'":
            k = k[1:-1]
        parts.append(k)
    return parts


class _ArrayScan:
    """Records the line where each element of a (possibly multi-line) array starts."""

    def __init__(self, base: str, record: dict[str, int]) -> None:
        self.stack: list[list[Any]] = []  # [path, index, expecting] per open array
        self.base = base
        self.record = record
        self.quote: str | None = None  # inside a multi-line string of an array
        self.started = False

    @property
    def done(self) -> bool:
        return self.started and not self.stack

    def feed(self, text: str, lineno: int) -> None:
        i = 0
        while i < len(text):
            c = text[i]
            if self.quote is not None:
                if c == "\\" and self.quote == '"':
                    i += 2
                    continue
                if text.startswith(self.quote, i):
                    i += len(self.quote)
                    self.quote = None
                    continue
                i += 1
                continue
            if c == "#":
                return
            if c.isspace():
                i += 1
                continue
            top = self.stack[-1] if self.stack else None
            if top is not None and c not in ",]}" and top[2]:
                top[2] = False
                if top[0] is not None:
                    self.record.setdefault(f"{top[0]}[{top[1]}]", lineno)
            if c == "[":
                if top is None:
                    path: str | None = self.base
                else:
                    path = f"{top[0]}[{top[1]}]" if top[0] is not None else None
                self.stack.append([path, 0, True])
                self.started = True
            elif c == "{":
                self.stack.append([None, 0, False])
            elif c in "]}":
                if self.stack:
                    self.stack.pop()
                if self.done:
                    return
            elif c == ",":
                if top is not None and top[0] is not None:
                    top[1] += 1
                    top[2] = True
            elif c in "\"'":
                triple = text[i : i + 3]
                if triple in ('"""', "'''"):
                    self.quote = triple
                    i += 3
                    continue
                self.quote = c
            i += 1


def _index_lines(text: str) -> dict[str, int]:
    record: dict[str, int] = {}
    aot: dict[str, int] = {}
    prefix = ""
    scan: _ArrayScan | None = None
    string_end: str | None = None

    def resolve(parts: list[str]) -> str:
        cur = ""
        for p in parts:
            cur = join_key(cur, p)
            if cur in aot:
                cur = f"{cur}[{aot[cur]}]"
        return cur

    for lineno, line in enumerate(text.splitlines(), 1):
        if string_end is not None:
            if string_end in line:
                string_end = None
            continue
        if scan is not None:
            scan.feed(line, lineno)
            if scan.done:
                scan = None
            continue
        m = _HEADER_AOT.match(line)
        if m:
            parts = _key_parts(m.group(1))
            name = join_key(resolve(parts[:-1]), parts[-1])
            aot[name] = aot.get(name, -1) + 1
            record.setdefault(name, lineno)
            prefix = f"{name}[{aot[name]}]"
            record.setdefault(prefix, lineno)
            continue
        m = _HEADER.match(line)
        if m:
            prefix = resolve(_key_parts(m.group(1)))
            record.setdefault(prefix, lineno)
            continue
        m = _KEYVAL.match(line)
        if not m:
            continue
        path = join_key(prefix, ".".join(_key_parts(m.group(1))))
        record.setdefault(path, lineno)
        value = m.group(2)
        for quote in ('"""', "'''"):
            if value.startswith(quote) and value.count(quote) == 1:
                string_end = quote
        if value.startswith("["):
            scan = _ArrayScan(path, record)
            scan.feed(value, lineno)
            if scan.done:
                scan = None
    return record
