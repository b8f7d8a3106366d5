"""Unbiased reallocation (docs/simulation.md, "Forwarding").

A failed task goes through the method's own rule over the fleet's state: the
sequence and the simultaneous allocation continue their rotation, random draws
again.  Before, the one-task sub-problem gave "task 1 → the first robot" and R1
took 18 of 23 repeat attempts.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest
from scipy.stats import binom

from sim.runner import simulate

SPEC = Path(__file__).resolve().parent.parent / "specs" / "seven_robots.toml"
FAILED = {"stalled", "broke down", "overdue", "withdrawn", "circular wait", "stuck"}


def repeat_attempts(method: str, seeds: range) -> Counter[str]:
    """Per robot, the attempts it made on a task whose previous attempt failed."""
    out: Counter[str] = Counter()
    for seed in seeds:
        result = simulate(SPEC, method=method, seed=seed, monitor=False)
        last: dict[str, str] = {}
        for a in sorted(result.attempts, key=lambda a: a.dispatched):
            if last.get(a.task) in FAILED:
                out.update(a.team)
            last[a.task] = a.result
    return out


@pytest.mark.parametrize("method", ["sequence", "simultaneous", "random"])
def test_no_robot_takes_more_than_its_share_of_repeat_attempts(method: str) -> None:
    counts = repeat_attempts(method, range(30))
    total = sum(counts.values())
    robots = 7
    assert total >= 30  # enough failures in 30 runs for the bound to mean something
    # The bound: a repeat attempt goes to one of the 6 robots other than the one that
    # failed, so under no bias a robot's count is at most Binomial(total, 1/6).  A
    # count whose upper tail P(X >= k) is below 0.001 / 7 (Bonferroni over the robots)
    # is more than chance.
    for robot, k in counts.items():
        tail = float(binom.sf(k - 1, total, 1 / (robots - 1)))
        assert tail > 0.001 / robots, (robot, k, total, dict(counts))
