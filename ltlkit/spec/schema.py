"""The one schema checker of every TOML table of a mission (``specs/README.md``).

:mod:`ltlkit.spec.reader` (robots, boxes, allocation), :mod:`sim.settings`
(``[simulation]``) and :mod:`reputation.params` (``[reputation]``) check their
values with these functions, so every mistake reads the same way:
``'robots[1].speed' must be at least 0.001, not 0``.  Each function takes the key
path and an ``error(message, key_path)`` factory (for a mission,
:meth:`~ltlkit.spec.Mission.spec_error`, which adds the file and line).
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Callable, Collection, Mapping, Sequence
from typing import Any

from ltlkit.errors import SpecError
from ltlkit.spec.locator import join_key

__all__ = [
    "ErrorFactory",
    "kind_of",
    "check_keys",
    "check_number",
    "check_integer",
    "check_choice",
    "check_bool",
    "plain_error",
]

#: Builds the exception for a mistake at a key path.
ErrorFactory = Callable[[str, str], Exception]


def plain_error(message: str, key: str) -> SpecError:
    """The default factory: a :class:`SpecError` naming the key (no file known)."""
    return SpecError(message, key=key)


def kind_of(value: Any) -> str:
    """What a TOML value is, for messages ("the string 'x'", "an array", ...)."""
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, int | float):
        return f"the number {value}"
    if isinstance(value, str):
        return f"the string {value!r}"
    if isinstance(value, list | tuple):
        return "an array"
    if isinstance(value, Mapping):
        return "a table"
    return type(value).__name__


def check_keys(
    table: Mapping[str, Any], allowed: Sequence[str], path: str, error: ErrorFactory
) -> None:
    """Every key of ``table`` is ``allowed``; else name the first stray, with a guess."""
    for key in table:
        if key not in allowed:
            close = difflib.get_close_matches(key, allowed, n=1)
            hint = f"; did you mean '{close[0]}'?" if close else ""
            where = f"in [{path}]" if path else "at the top level"
            raise error(f"unknown key '{key}' {where}{hint}", join_key(path, key))


def check_number(
    value: Any,
    path: str,
    error: ErrorFactory,
    *,
    low: float | None = None,
    high: float | None = None,
    low_open: bool = False,
    high_open: bool = False,
    what: str = "",
) -> float:
    """``value`` as a finite float within the bounds (``*_open``: the bound excluded).

    ``what`` says what the value means, e.g. ``"the direct reputation weight"``.
    """
    name = f"'{path}'" + (f" ({what})" if what else "")
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise error(f"{name} must be a number, not {kind_of(value)}", path)
    x = float(value)
    if not math.isfinite(x):
        raise error(f"{name} must be a finite number, not {value}", path)
    if low is not None and (x < low or (low_open and x == low)):
        bound = f"greater than {low:g}" if low_open else f"at least {low:g}"
        raise error(f"{name} must be {bound}, not {value}", path)
    if high is not None and (x > high or (high_open and x == high)):
        bound = f"less than {high:g}" if high_open else f"at most {high:g}"
        raise error(f"{name} must be {bound}, not {value}", path)
    return x


def check_integer(
    value: Any, path: str, error: ErrorFactory, *, low: int | None = None
) -> int:
    """``value`` as an integer (not a boolean), at least ``low``."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise error(f"'{path}' must be an integer, not {kind_of(value)}", path)
    if low is not None and value < low:
        raise error(f"'{path}' must be at least {low}, not {value}", path)
    return value


def check_choice(value: Any, path: str, choices: Collection[str], error: ErrorFactory) -> str:
    """``value`` is one of ``choices`` (strings)."""
    if not isinstance(value, str) or value not in choices:
        raise error(
            f"'{path}' must be one of {', '.join(map(repr, choices))}, not {kind_of(value)}", path
        )
    return value


def check_bool(value: Any, path: str, error: ErrorFactory) -> bool:
    """``value`` is ``true`` or ``false``."""
    if not isinstance(value, bool):
        raise error(f"'{path}' must be true or false, not {kind_of(value)}", path)
    return value
