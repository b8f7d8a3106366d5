"""Planning missions executed in pymunk (``docs/navigation.md``).

:func:`~sim.navigation.executor.simulate_plan` drives a plan of
:func:`ltlkit.planning.mission.plan` in the pymunk world, each robot gated by its own
automaton; :func:`~sim.navigation.monitor.monitor` reads the trace on its own;
:func:`~sim.navigation.cli.run_planning_mission` is the entry point of
``ltlkit simulate`` and ``ltlkit run`` for a spec with a ``[workspace]``.
"""

from __future__ import annotations

from sim.navigation.executor import simulate_plan
from sim.navigation.monitor import monitor
from sim.navigation.result import NavigationResult
from sim.navigation.settings import NavSettings, nav_settings

__all__ = ["simulate_plan", "monitor", "NavigationResult", "NavSettings", "nav_settings"]
