"""A one-line progress bar on standard error, drawn only when it is a terminal.

Used by verbs that work through many inputs (``translate -F FILE``): piped or
captured stderr (CI logs, tests, ``2> file``) stays clean.  See ``docs/cli.md``.
"""

from __future__ import annotations

import sys
import time
from types import TracebackType

__all__ = ["Progress"]

_WIDTH = 28


class Progress:
    """``label |###.....| 412/1000 41%`` redrawn at most every ``interval`` seconds."""

    def __init__(self, total: int, label: str, *, interval: float = 0.1) -> None:
        self.total = total
        self.label = label
        self.interval = interval
        self.done = 0
        self._last = 0.0
        stream = sys.stderr
        try:
            self.enabled = total > 1 and stream is not None and stream.isatty()
        except (AttributeError, ValueError, OSError):
            self.enabled = False

    def advance(self) -> None:
        """One more input done."""
        self.done += 1
        now = time.monotonic()
        if self.enabled and (now - self._last >= self.interval or self.done == self.total):
            self._last = now
            frac = self.done / self.total
            filled = round(frac * _WIDTH)
            bar = "#" * filled + "." * (_WIDTH - filled)
            self._write(f"\r{self.label} |{bar}| {self.done}/{self.total} {frac:4.0%}")

    def _write(self, text: str) -> None:
        try:
            sys.stderr.write(text)
            sys.stderr.flush()
        except (OSError, ValueError):
            self.enabled = False

    def __enter__(self) -> Progress:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if self.enabled and self.done:
            self._write("\r\x1b[K")
