"""ltlkit: LTL, Büchi automata and task decomposition for multi-robot task planning.

The package root only re-exports the main entry points; each lives in its module
and is imported on first use (PEP 562), so that ``import ltlkit`` and the command
line's start stay fast (see ``docs/cli.md``).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from ltlkit.automaton import Automaton as Automaton
    from ltlkit.automaton import Edge as Edge
    from ltlkit.errors import LtlkitError as LtlkitError
    from ltlkit.errors import LtlSyntaxError as LtlSyntaxError
    from ltlkit.formula import Formula as Formula
    from ltlkit.parser import parse as parse
    from ltlkit.translate import translate as translate

__version__ = "0.1.0"

#: Each exported name and the module that defines it.
_EXPORTS = {
    "Automaton": "ltlkit.automaton",
    "Edge": "ltlkit.automaton",
    "Formula": "ltlkit.formula",
    "LtlkitError": "ltlkit.errors",
    "LtlSyntaxError": "ltlkit.errors",
    "parse": "ltlkit.parser",
    "translate": "ltlkit.translate",
}

__all__ = [*_EXPORTS, "__version__"]


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'ltlkit' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(__all__)
