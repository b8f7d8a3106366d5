"""The one text progress bar of ltlkit, written to standard error.

It draws only when enabled and its stream is a terminal, so piped or captured
output (CI logs, tests, ``2> file``) stays clean.  No dependency: one carriage
return and one line per redraw, redrawn at most every ``interval`` seconds.  The
command line (``translate -F``) and the simulator's batches (:mod:`ltlkit.parallel`)
both use it; see ``docs/cli.md``.  A stream that fails (closed, full) turns it off.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from types import TracebackType
from typing import TextIO

__all__ = ["ProgressBar", "format_duration"]


def format_duration(seconds: float) -> str:
    """``m:ss`` (or ``h:mm:ss``) for a non-negative number of seconds."""
    total = max(0, int(round(seconds)))
    hours, rest = divmod(total, 3600)
    minutes, secs = divmod(rest, 60)
    return f"{hours}:{minutes:02d}:{secs:02d}" if hours else f"{minutes}:{secs:02d}"


class ProgressBar:
    """``label |#####.....| done/total pct elapsed, ~left`` on one terminal line.

    Use as a context manager and call :meth:`advance` as items finish; leaving the
    context draws the final state and ends the line (with ``erase``, clears it
    instead).  ``enabled=False``, or a stream that is not a TTY, makes every call a
    no-op.  With ``delay``, nothing is drawn before that many seconds have passed, so
    that quick work leaves no trace; ``estimate=False`` leaves out the time left
    (for a bound rather than a known total).
    """

    def __init__(
        self,
        total: int,
        *,
        label: str = "",
        stream: TextIO | None = None,
        enabled: bool = True,
        width: int = 28,
        interval: float = 0.1,
        clock: Callable[[], float] = time.monotonic,
        erase: bool = False,
        delay: float = 0.0,
        estimate: bool = True,
    ) -> None:
        self.total = max(0, total)
        self.label = label
        self.stream = sys.stderr if stream is None else stream
        isatty = getattr(self.stream, "isatty", None)
        try:
            self.enabled = bool(enabled and callable(isatty) and isatty())
        except (OSError, ValueError):
            self.enabled = False
        self.erase = erase
        self.delay = delay
        self.estimate = estimate
        self.width = width
        self.interval = interval
        self.clock = clock
        self.done = 0
        self._start = clock()
        self._last_draw = -float("inf")
        self._closed = False

    def line(self) -> str:
        """The bar's current text (without the carriage return)."""
        frac = self.done / self.total if self.total else 1.0
        filled = int(round(frac * self.width))
        bar = "#" * filled + "." * (self.width - filled)
        elapsed = self.clock() - self._start
        text = f"|{bar}| {self.done}/{self.total} {frac:4.0%} {format_duration(elapsed)}"
        if self.estimate and 0 < self.done < self.total:
            left = elapsed * (self.total - self.done) / self.done
            text += f", ~{format_duration(left)} left"
        return f"{self.label} {text}" if self.label else text

    def advance(self, n: int = 1) -> None:
        """Count ``n`` more finished items and redraw if it is time to."""
        self.done = min(self.total, self.done + n)
        now = self.clock()
        if now - self._start < self.delay:
            return
        if self.done >= self.total or now - self._last_draw >= self.interval:
            self._draw(now)

    def close(self) -> None:
        """Draw the final state and end the line (once)."""
        if self._closed:
            return
        self._closed = True
        if self.enabled and self._last_draw > -float("inf"):
            self._draw(self.clock())
            self._write("\r\x1b[K" if self.erase else "\n")

    def _draw(self, now: float) -> None:
        if not self.enabled:
            return
        self._last_draw = now
        self._write("\r" + self.line() + "\x1b[K")

    def _write(self, text: str) -> None:
        try:
            self.stream.write(text)
            self.stream.flush()
        except (OSError, ValueError):
            self.enabled = False

    def __enter__(self) -> ProgressBar:
        if self.enabled and not self.delay:
            self._draw(self.clock())
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()
