"""The stall test follows the physics.

One robot of 0.05 m/s pushes a 2 N box 0.6 m.  The world moves the box whenever the
thrust exceeds the need (at 1.005 × the need, 2.5 mm/s); the executor's stall test
(``progress`` within ``stall_time`` at full force) must not call such a push stalled.
Below the need the box does not move and the attempt stalls.  The opening is
homologous so the robot tries the box even when the allocator would not give it.
"""

from __future__ import annotations

import pytest

from ltlkit.spec import Mission, parse_mission
from sim import simulate


def one_robot(ratio: float) -> Mission:
    return parse_mission(
        f"""name = "one"
[simulation]
failures = false
opening = "homologous"
max_attempts = 2
[[robots]]
name = "A"
thrust = {2.0 * ratio!r}
speed = 0.05
[[boxes]]
name = "X"
need = 2.0
distance = 0.6
""",
        file="one.toml",
    )


@pytest.mark.parametrize("ratio", [1.005, 1.02, 1.05])
def test_a_push_a_little_over_the_need_delivers(ratio: float) -> None:
    r = simulate(one_robot(ratio), seed=0)
    assert [a.result for a in r.attempts] == ["delivered"], r.attempts
    assert r.completed
    # the box moves at the speed the drive line gives: v = 10 · 0.05 · (1 - 1 / ratio)
    attempt = r.attempts[0]
    assert attempt.pushing is not None
    speed = 0.5 * (1 - 1 / ratio)
    assert attempt.ended - attempt.pushing == pytest.approx(0.6 / speed, rel=0.15)


@pytest.mark.parametrize("ratio", [0.995, 1.0])
def test_a_push_at_or_below_the_need_stalls(ratio: float) -> None:
    r = simulate(one_robot(ratio), seed=0)
    assert r.attempts and all(a.result == "stalled" for a in r.attempts)
    assert r.undone == ("X",) and not r.completed
