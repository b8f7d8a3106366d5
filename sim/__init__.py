"""sim: pymunk execution of verified, allocated plans (seed §4).

``simulate(mission, method=..., seed=...)`` runs one seeded mission in the pymunk
world of :mod:`sim.physics` (read :mod:`sim.physics.world` first), following the plan
through the behaviours of :mod:`sim.physics.behaviours` and the executor of
:mod:`sim.executor` (read :mod:`sim.executor.executor` first), with the runtime
monitor of :mod:`sim.executor.monitor`; it returns a picklable
:class:`SimulationResult`.  Rendering (:mod:`sim.render`) is separate and never
imported here.  ``docs/simulation.md``, "Layout", says where everything else is.
"""

from sim.executor.monitor import MonitorVerdict, Rejection, TaskMonitor, TraceVerdict, task_monitor
from sim.executor.result import AttemptRecord, Frame, RobotOutcome, SimulationResult, TaskOutcome
from sim.runner import homologous_plan, simulate
from sim.settings import SimSettings, settings_from_mission

__all__ = [
    "simulate",
    "homologous_plan",
    "SimulationResult",
    "AttemptRecord",
    "TaskOutcome",
    "RobotOutcome",
    "Frame",
    "SimSettings",
    "settings_from_mission",
    "MonitorVerdict",
    "TraceVerdict",
    "Rejection",
    "TaskMonitor",
    "task_monitor",
]
