"""Plan a robot's least-cost walk over a small workspace written in Python.

Shows ``ltlkit.spec.parse_mission`` on a mission's TOML text (three regions, one
robot whose task is an LTL formula over the regions' atoms) and ``ltlkit.plan``:
the plan is a lasso, a prefix of regions then a suffix repeated forever, whose
word satisfies the task (docs/planning.md).
"""

import ltlkit
from ltlkit.spec import parse_mission

MISSION = """
name = "corridor"
[workspace]
regions = [
  { name = "dock", position = [0, 0], atoms = ["home"] },
  { name = "hall", position = [4, 0] },
  { name = "lab", position = [4, 3], atoms = ["sample"] },
]
edges = [{ between = ["dock", "hall"] }, { between = ["hall", "lab"] }]
[[robots]]
name = "R1"
start = "dock"
task = "F sample & G F home"
"""

plan = ltlkit.plan(parse_mission(MISSION))
for name, robot in plan.robots.items():
    print(f"{name}: prefix {' '.join(robot.prefix)}; suffix {' '.join(robot.suffix)}")
    costs = f"prefix {robot.prefix_cost:g}, cycle {robot.suffix_cost:g}"
    print(f"{name}: cost {robot.cost:g} ({costs})")
