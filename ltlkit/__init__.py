"""ltlkit: LTL, Büchi automata and task decomposition for multi-robot task planning.

The package root only re-exports the main entry points; each lives in its module
and is imported on first use (PEP 562), so that ``import ltlkit`` and the command
line's start stay fast (see ``docs/cli.md``).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from ltlkit.automata.automaton import Automaton as Automaton
    from ltlkit.automata.automaton import Edge as Edge
    from ltlkit.decomposition import DecompositionReport as DecompositionReport
    from ltlkit.decomposition import check as check
    from ltlkit.decomposition import decompose as decompose
    from ltlkit.errors import LtlkitError as LtlkitError
    from ltlkit.errors import LtlSyntaxError as LtlSyntaxError
    from ltlkit.formats.hoa import from_hoa as from_hoa
    from ltlkit.formats.hoa import to_hoa as to_hoa
    from ltlkit.ltl.formula import Formula as Formula
    from ltlkit.ltl.parser import parse as parse
    from ltlkit.planning.mission import plan as plan
    from ltlkit.planning.values import Plan as Plan
    from ltlkit.planning.workspace import Workspace as Workspace
    from ltlkit.spec import Mission as Mission
    from ltlkit.spec import load_mission as load_mission
    from ltlkit.translation.task import TaskAutomaton as TaskAutomaton
    from ltlkit.translation.task import task_automaton as task_automaton
    from ltlkit.translation.translator import translate as translate

__version__ = "0.1.0"

#: Each exported name and the module that defines it.
_EXPORTS = {
    "Automaton": "ltlkit.automata.automaton",
    "Edge": "ltlkit.automata.automaton",
    "Formula": "ltlkit.ltl.formula",
    "LtlkitError": "ltlkit.errors",
    "LtlSyntaxError": "ltlkit.errors",
    "parse": "ltlkit.ltl.parser",
    "translate": "ltlkit.translation.translator",
    "to_hoa": "ltlkit.formats.hoa",
    "from_hoa": "ltlkit.formats.hoa",
    "Mission": "ltlkit.spec",
    "load_mission": "ltlkit.spec",
    "TaskAutomaton": "ltlkit.translation.task",
    "task_automaton": "ltlkit.translation.task",
    "plan": "ltlkit.planning.mission",
    "Plan": "ltlkit.planning.values",
    "Workspace": "ltlkit.planning.workspace",
    "DecompositionReport": "ltlkit.decomposition",
    "check": "ltlkit.decomposition",
    "decompose": "ltlkit.decomposition",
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
