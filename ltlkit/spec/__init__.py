"""The mission spec file: one TOML document describing robots, boxes and settings.

:func:`load_mission` reads a file with the standard library's :mod:`tomllib`, checks
every key and value, and returns a frozen :class:`Mission`.  Every mistake is a
:class:`~ltlkit.errors.SpecError` that names the file, the key path (for example
``robots[2].thrust``) and the line of the TOML text.  :mod:`tomllib` keeps no
positions, so :class:`SourceMap` scans the text once and maps key paths to lines.

Tables whose contents belong to other stages are kept raw (deeply frozen):
``[reputation]`` is validated by ``reputation.params``, ``[simulation]`` by the
simulator, the optional ``[task]`` table by the task-automaton loader, and
``[workspace]`` and ``[plan]`` by the planner (:mod:`ltlkit.planning`); they report
their own mistakes through :meth:`Mission.spec_error`, which adds the line.
The schema is documented in ``specs/README.md``.

This package only re-exports: the values (:mod:`~ltlkit.spec.values`), the
reader (:mod:`~ltlkit.spec.reader`) and the line locator
(:mod:`~ltlkit.spec.locator`).
"""

from ltlkit.spec.locator import SourceMap
from ltlkit.spec.reader import load_mission, parse_mission
from ltlkit.spec.values import AllocationSpec, BoxSpec, Mission, RobotSpec

__all__ = [
    "Mission",
    "RobotSpec",
    "BoxSpec",
    "AllocationSpec",
    "SourceMap",
    "load_mission",
    "parse_mission",
]
