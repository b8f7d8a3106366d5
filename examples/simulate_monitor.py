"""Simulate one seeded run of the paper's box-pushing mission and read its verdict.

Shows ``sim.simulate`` on ``specs/box_pushing.toml`` with seed 0: the robots push
the boxes in a pymunk world, each acting on its subtask P_i, and the runtime monitor
checks the timed trace of events against the task automaton A_S and every P_i.
The same seed gives the same run.
"""

from pathlib import Path

import sim

SPEC = Path(__file__).resolve().parent.parent / "specs" / "box_pushing.toml"

result = sim.simulate(SPEC, seed=0)
print(f"completed: {result.completed} in {result.completion_time:.2f} s")
print(f"{result.successes} delivered, {result.failures} failed attempts")
print("monitor accepted the trace:", result.monitor.accepted)
for time, event in result.trace[:4]:
    print(f"  {time:7.2f} s  {event}")
