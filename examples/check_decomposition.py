"""Check whether a mission's task splits into per-robot subtasks, and repair it.

Shows ``ltlkit.check`` on ``specs/exclusive_push.toml`` (R1 or R2 pushes box D1,
never both): each decomposition condition with its witness, then
``ltlkit.decomposition.propose_repair``, which finds the fewest events to add to the
robots' local event sets so that the task becomes decomposable.
"""

from pathlib import Path

import ltlkit
from ltlkit.decomposition import propose_repair

SPEC = Path(__file__).resolve().parent.parent / "specs" / "exclusive_push.toml"

mission = ltlkit.load_mission(SPEC)
report = ltlkit.check(mission)
print(f"{mission.name}: decomposable: {report.decomposable}")
for condition in (*report.conditions, report.marking):
    why = "holds" if condition.holds else f"fails, witness {condition.witness.string}"
    print(f"  {condition.name}: {why}")

robots = [r.name for r in mission.robots]
repair = propose_repair(report.task, [s.events for s in report.subtasks], agents=robots)
assert repair is not None
for event, robot in repair.additions:
    print(f"repair: let {robot} observe {event!r}")
print("after the repair, decomposable:", repair.report.decomposable)
