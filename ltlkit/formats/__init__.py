"""Automaton formats: HOA (read and write), Promela never claims, DOT, rendering, stats.

Each name is imported from its module on first use (PEP 562), so that writing one
format does not load the readers of the others (see ``docs/cli.md``, startup).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

# ``render`` is also the name of its module: bound now, or importing the module
# ``ltlkit.formats.render`` would leave the package attribute pointing at it.
from ltlkit.formats.render import render

if TYPE_CHECKING:
    from ltlkit.formats.dot import to_dot as to_dot
    from ltlkit.formats.hoa import from_hoa as from_hoa
    from ltlkit.formats.hoa import from_hoa_many as from_hoa_many
    from ltlkit.formats.hoa import to_hoa as to_hoa
    from ltlkit.formats.never import promela_names as promela_names
    from ltlkit.formats.never import to_never as to_never
    from ltlkit.formats.stats import DEFAULT_STATS as DEFAULT_STATS
    from ltlkit.formats.stats import format_stats as format_stats
    from ltlkit.formats.text import to_text as to_text

_EXPORTS = {
    "to_hoa": "hoa",
    "from_hoa": "hoa",
    "from_hoa_many": "hoa",
    "to_never": "never",
    "promela_names": "never",
    "to_dot": "dot",
    "format_stats": "stats",
    "DEFAULT_STATS": "stats",
    "to_text": "text",
}

__all__ = [*_EXPORTS, "render"]


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'ltlkit.formats' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"ltlkit.formats.{module}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(__all__)
