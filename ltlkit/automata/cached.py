"""``cached_property`` without a lock, for the automata's and alphabets' cached views.

Python 3.11's :func:`functools.cached_property` takes a lock on every first read of
a property; the translator makes thousands of automata per formula batch and reads
a few views of each once, so that lock cost 1 % of the instructions of the random
formulas of ``bench/`` (docs/translator.md, "Measuring").  The value is computed on
the first read and stored in the instance's ``__dict__``, where later reads find it
first (a non-data descriptor); for type checkers it is ``functools.cached_property``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any, Generic, TypeVar

__all__ = ["cached_property"]

if TYPE_CHECKING:
    from functools import cached_property
else:
    _T = TypeVar("_T")

    class cached_property(Generic[_T]):  # noqa: N801 (the name of what it stands for)
        """The value of ``func(obj)``, computed once per instance."""

        def __init__(self, func: Callable[[Any], _T]) -> None:
            self.func = func
            self.attrname = func.__name__
            self.__doc__ = func.__doc__

        def __set_name__(self, owner: type, name: str) -> None:
            self.attrname = name

        def __get__(self, obj: Any, owner: type | None = None) -> Any:
            if obj is None:
                return self
            value = obj.__dict__[self.attrname] = self.func(obj)
            return value
