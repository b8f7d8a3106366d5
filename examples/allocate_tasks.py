"""Allocate the paper's seven-robot mission by three methods and compare the plans.

Shows ``reputation.problem_from_mission`` (the robots and boxes of
``specs/seven_robots.toml``), ``reputation.state_from_mission`` (the initial
reputations and the DRM) and ``reputation.allocate`` with ``thompson`` (the
default), ``reputation`` (the expected-completion rule) and ``greedy``; each plan
says which robot or coalition pushes which box, and when.
"""

from pathlib import Path

import ltlkit
import reputation

SPEC = Path(__file__).resolve().parent.parent / "specs" / "seven_robots.toml"

mission = ltlkit.load_mission(SPEC)
problem = reputation.problem_from_mission(mission)
for method in ("thompson", "reputation", "greedy"):
    state = reputation.state_from_mission(mission)
    plan = reputation.allocate(problem, method, state, seed=0)
    first = plan.assignments[0]
    print(
        f"{method}: {len(plan.assignments)} assigned, expected makespan "
        f"{plan.makespan:.1f} s; box {first.task} to {'+'.join(first.robots)}"
    )
