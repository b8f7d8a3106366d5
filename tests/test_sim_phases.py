"""The attempt's phases (sim.executor.phases), each on its own in a small world: one
robot, one box, the phase function called directly, the physics stepped by hand."""

from __future__ import annotations

import pytest

from ltlkit.spec import parse_mission
from sim.executor.attempts import join
from sim.executor.executor import Executor
from sim.executor.jobs import Attempt, BoxState, Phase
from sim.executor.phases import DOCK_LIMIT, dock, overdue, push, travel
from sim.executor.stepping import drive_movers, notice_touches
from sim.runner import prepare

SPEC = """
name = "phases"
[allocation]
method = "sequence"
[simulation]
failures = false
[[robots]]
name = "A"
thrust = 3.0
speed = 0.2
reliability = 1.0
reputation = 0.9
[[boxes]]
name = "X"
need = 1.0
distance = 1.0
"""


def _taken_up() -> tuple[Executor, Attempt]:
    """The box put down and robot A's attempt at it begun, at time 0."""
    ex = prepare(parse_mission(SPEC, file="phases.toml"), seed=0)
    ex.world.place_box(0, ex.layout.spots[0])
    ex.set_box(0, BoxState.PRESENT)
    join(ex, ex.robots[0], ex.box_jobs[0][0])
    attempt = ex.robots[0].attempt
    assert attempt is not None and attempt.phase is Phase.TRAVEL
    return ex, attempt


def _step(ex: Executor) -> None:
    """One physics step, without the attempts' state machine."""
    drive_movers(ex)
    ex.world.step()
    if ex.world.bumped:
        notice_touches(ex)
    ex.clock.step_count += 1
    ex.clock.t = ex.clock.step_count * ex.clock.dt


def _run(ex: Executor, attempt: Attempt, phase: Phase, limit: float = 60.0) -> None:
    """Step the world and the phase function of ``phase`` until the attempt leaves it."""
    step = {Phase.TRAVEL: travel, Phase.DOCK: dock, Phase.PUSH: push}[phase]
    while attempt.phase is phase and attempt in ex.attempts:
        assert ex.clock.t < limit, f"still in {phase} at {ex.clock.t:.1f} s"
        _step(ex)
        step(ex, attempt)


def _events(ex: Executor) -> list[str]:
    return [name for _, name in ex.log.trace]


def test_travel_arrives_and_docks() -> None:
    ex, attempt = _taken_up()
    _run(ex, attempt, Phase.TRAVEL)
    assert attempt.phase is Phase.DOCK and attempt.reached == ex.clock.t
    assert _events(ex)[-1] == "A to X"


def test_travel_waits_while_the_box_is_not_there() -> None:
    ex, attempt = _taken_up()
    ex.world.remove_box(0)
    for _ in range(50):
        _step(ex)
        travel(ex, attempt)
    assert attempt.phase is Phase.TRAVEL and "A to X" not in _events(ex)


def test_travel_not_picked_up_in_its_period_is_withdrawn() -> None:
    ex, attempt = _taken_up()
    attempt.pickup_by = -1.0
    _step(ex)
    travel(ex, attempt)
    assert [r.result for r in ex.log.records] == ["withdrawn"]
    assert attempt not in ex.attempts and ex.tally.withdrawals == 1


def test_dock_touches_and_pushes() -> None:
    ex, attempt = _taken_up()
    _run(ex, attempt, Phase.TRAVEL)
    _run(ex, attempt, Phase.DOCK)
    assert attempt.phase is Phase.PUSH and attempt.pushing == ex.clock.t
    assert _events(ex)[-1] == "A on X"


def test_dock_not_touching_within_the_limit_stalls() -> None:
    ex, attempt = _taken_up()
    _run(ex, attempt, Phase.TRAVEL)
    attempt.reached = ex.clock.t - DOCK_LIMIT - 1.0
    dock(ex, attempt)
    assert [r.result for r in ex.log.records] == ["stalled"]
    assert ex.tally.failures == 1


def test_push_delivers_past_x3() -> None:
    ex, attempt = _taken_up()
    _run(ex, attempt, Phase.TRAVEL)
    _run(ex, attempt, Phase.DOCK)
    _run(ex, attempt, Phase.PUSH)
    assert [r.result for r in ex.log.records] == ["delivered"]
    assert _events(ex)[-1] == "X to 3" and ex.boxes.state[0] is BoxState.DELIVERED
    assert ex.boxes.delivered_at[0] == ex.clock.t and ex.tally.successes == 1


def test_push_without_progress_stalls() -> None:
    ex, attempt = _taken_up()
    _run(ex, attempt, Phase.TRAVEL)
    _run(ex, attempt, Phase.DOCK)
    x, y = ex.world.box_position(0)
    attempt.ref_x, attempt.ref_y = x, y
    attempt.ref_t = ex.clock.t - ex.settings.stall_time
    push(ex, attempt)
    assert [r.result for r in ex.log.records] == ["stalled"]


def test_an_attempt_past_its_deadline_is_overdue() -> None:
    ex, attempt = _taken_up()
    _step(ex)
    assert not overdue(ex, attempt)
    attempt.deadline = ex.clock.t - 1.0
    assert overdue(ex, attempt)
    assert [r.result for r in ex.log.records] == ["overdue"]
    attempt.held = True  # held by the automata, the deadline does not count
    assert not overdue(ex, attempt)


@pytest.mark.parametrize("phase", [Phase.TRAVEL, Phase.DOCK, Phase.PUSH])
def test_each_phase_is_reached_by_the_ones_before_it(phase: Phase) -> None:
    ex, attempt = _taken_up()
    for earlier in (Phase.TRAVEL, Phase.DOCK, Phase.PUSH):
        if earlier is phase:
            break
        _run(ex, attempt, earlier)
    assert attempt.phase is phase and ex.attempts == [attempt] and not ex.log.records
