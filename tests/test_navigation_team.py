"""A group planned on the team product (a task that does not decompose) plans again
from its joint state after a failure (docs/navigation.md, "Failures and replanning")."""

from __future__ import annotations

from ltlkit.spec import parse_mission
from sim.navigation.cli import run_mission

TEAM = """
name = "team"

[[robots]]
name = "R1"
start = "r2c3"

[[robots]]
name = "R2"
start = "r1c0"

[task]
formula = 'F "R2 at r0c3" & (!"R2 at r0c3" U "R1 at r2c0")'

[workspace]

[workspace.grid]
rows = 3
columns = 4
cell = 1.5

[simulation]
block_rate = 0.25
repair_time = 1.0
"""


def test_a_team_product_group_replans_from_its_joint_state() -> None:
    replans = 0
    for seed in range(6):
        plan, result = run_mission(parse_mission(TEAM), seed=seed, failures=True)
        assert any("team product" in n for n in plan.notes)
        assert result.completed and result.accepted, (seed, result.reason, result.verdict)
        assert [e.event for e in result.events] == ["R1 at r2c0", "R2 at r0c3"]
        replans += sum(r.count("replan") for r in result.robots)
    assert replans > 0
