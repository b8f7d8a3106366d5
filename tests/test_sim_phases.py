"""The attempt's phases (sim.executor.phases) and the functions of the run's state
around them, each on its own in a small world: one robot, one box, the function
called directly on the run's state (sim.executor.run.RunState), the physics stepped
by hand."""

from __future__ import annotations

import ast
from collections.abc import Callable
from pathlib import Path

import pytest

from ltlkit.spec import parse_mission
from sim.executor import events as ev
from sim.executor.attempts import join
from sim.executor.forwarding import forward
from sim.executor.jobs import Attempt, BoxState, Phase
from sim.executor.phases import DOCK_LIMIT, advance, dock, overdue, push, travel
from sim.executor.run import RunState
from sim.executor.stepping import drive_movers, notice_touches
from sim.executor.trace import emit
from sim.executor.work import give_up, retry, set_box
from sim.physics.behaviours import Push, Stand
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

EXECUTOR = Path(__file__).resolve().parent.parent / "sim" / "executor"


class Automata:
    """A stand-in for the robots' automata (sim.executor.gating.Gate): it owns every
    event and allows those not in ``blocked``."""

    def __init__(self, blocked: set[str]) -> None:
        self.blocked = blocked
        self.waiting = False
        self.seen: list[str] = []

    def owns(self, event: str) -> bool:
        return True

    def ready(self, event: str) -> bool:
        return event not in self.blocked

    def advance(self, event: str) -> bool:
        self.seen.append(event)
        return True

    def close(self, k: int) -> None:
        pass

    def dead(self) -> str | None:
        return None


def _taken_up(failures: bool = False) -> tuple[RunState, Attempt]:
    """The box put down and robot A's attempt at it begun, at time 0."""
    spec = SPEC if not failures else SPEC.replace("failures = false", "failures = true")
    run = prepare(parse_mission(spec, file="phases.toml"), seed=0)
    run.world.place_box(0, run.setup.layout.spots[0])
    set_box(run, 0, BoxState.PRESENT)
    join(run, run.robots[0], run.work.box_jobs[0][0])
    attempt = run.robots[0].attempt
    assert attempt is not None and attempt.phase is Phase.TRAVEL
    return run, attempt


def _step(run: RunState) -> None:
    """One physics step, without the attempts' state machine."""
    drive_movers(run)
    run.world.step()
    if run.world.bumped:
        notice_touches(run)
    run.clock.step_count += 1
    run.clock.t = run.clock.step_count * run.clock.dt


PHASE: dict[Phase, Callable[[RunState, Attempt], None]] = {
    Phase.TRAVEL: travel,
    Phase.DOCK: dock,
    Phase.PUSH: push,
}


def _run(run: RunState, attempt: Attempt, phase: Phase, limit: float = 60.0) -> None:
    """Step the world and the phase function of ``phase`` until the attempt leaves it."""
    step = PHASE[phase]
    while attempt.phase is phase and attempt in run.work.attempts:
        assert run.clock.t < limit, f"still in {phase} at {run.clock.t:.1f} s"
        _step(run)
        step(run, attempt)


def _events(run: RunState) -> list[str]:
    return [name for _, name in run.log.trace]


def _results(run: RunState) -> list[str]:
    return [r.result for r in run.log.records]


def _docked() -> tuple[RunState, Attempt]:
    run, attempt = _taken_up()
    _run(run, attempt, Phase.TRAVEL)
    _run(run, attempt, Phase.DOCK)
    return run, attempt


# ---------------------------------------------------------------------- travel


def test_travel_arrives_and_docks() -> None:
    run, attempt = _taken_up()
    _run(run, attempt, Phase.TRAVEL)
    assert attempt.phase is Phase.DOCK and attempt.reached == run.clock.t
    assert _events(run)[-1] == "A to X"


def test_travel_waits_while_the_box_is_not_there() -> None:
    run, attempt = _taken_up()
    run.world.remove_box(0)
    for _ in range(50):
        _step(run)
        travel(run, attempt)
    assert attempt.phase is Phase.TRAVEL and "A to X" not in _events(run)


def test_travel_not_picked_up_in_its_period_is_withdrawn() -> None:
    run, attempt = _taken_up()
    attempt.pickup_by = -1.0
    _step(run)
    travel(run, attempt)
    assert _results(run) == ["withdrawn"]
    assert attempt not in run.work.attempts and run.tally.withdrawals == 1
    assert run.pending.jobs == [attempt.job]  # to be forwarded


def test_travel_at_the_place_waits_for_the_automata() -> None:
    run, attempt = _taken_up()
    run.gate = Automata({"A to X"})  # type: ignore[assignment]
    while not attempt.held:
        assert run.clock.t < 60.0, "never arrived"
        _step(run)
        travel(run, attempt)
    for _ in range(20):  # it stays at its place
        _step(run)
        travel(run, attempt)
    assert attempt.phase is Phase.TRAVEL and attempt.held and "A to X" not in _events(run)
    run.gate.blocked.clear()  # type: ignore[union-attr]
    _step(run)
    travel(run, attempt)
    assert attempt.phase is Phase.DOCK and not attempt.held and _events(run)[-1] == "A to X"


# ---------------------------------------------------------------------- dock


def test_dock_touches_and_pushes() -> None:
    run, attempt = _docked()
    assert attempt.phase is Phase.PUSH and attempt.pushing == run.clock.t
    assert _events(run)[-1] == "A on X"
    assert run.boxes.last_team[0] == ("A",)


def test_dock_not_touching_within_the_limit_stalls() -> None:
    run, attempt = _taken_up()
    _run(run, attempt, Phase.TRAVEL)
    attempt.reached = run.clock.t - DOCK_LIMIT - 1.0
    dock(run, attempt)
    assert _results(run) == ["stalled"]
    assert run.tally.failures == 1


# ---------------------------------------------------------------------- push


def test_push_delivers_past_x3() -> None:
    run, attempt = _docked()
    _run(run, attempt, Phase.PUSH)
    assert _results(run) == ["delivered"]
    assert _events(run)[-1] == "X to 3" and run.boxes.state[0] is BoxState.DELIVERED
    assert run.boxes.delivered_at[0] == run.clock.t and run.tally.successes == 1
    assert run.boxes.open == 0 and not run.world.present[0]


def test_push_without_progress_stalls() -> None:
    run, attempt = _docked()
    x, y = run.world.box_position(0)
    attempt.ref_x, attempt.ref_y = x, y
    attempt.ref_t = run.clock.t - run.setup.settings.stall_time
    push(run, attempt)
    assert _results(run) == ["stalled"]


def test_push_with_a_member_broken_down_breaks_down() -> None:
    run, attempt = _docked()
    attempt.breaks = {0: 0.0}  # A breaks down as soon as the push starts
    _step(run)
    push(run, attempt)
    behaviour = run.robots[0].behaviour
    assert attempt.broken == [0] and isinstance(behaviour, Push) and behaviour.dead
    attempt.ref_t = run.clock.t - run.setup.settings.stall_time
    attempt.ref_x, attempt.ref_y = run.world.box_position(0)
    push(run, attempt)
    assert _results(run) == ["broke down"] and run.robots[0].breakdowns == 1


def test_push_held_short_of_x3_until_the_delivery_is_allowed() -> None:
    run, attempt = _docked()
    gate = Automata({"X to 3"})
    run.gate = gate  # type: ignore[assignment]
    attempt.deadline = 1000.0
    while not attempt.held:
        assert run.clock.t < 120.0 and not run.log.records, "never held"
        _step(run)
        push(run, attempt)
    assert attempt.held and isinstance(run.robots[0].behaviour, Stand)
    assert run.world.box_position(0)[0] < run.setup.layout.x3
    held_at = attempt.held_at
    for _ in range(20):
        _step(run)
        push(run, attempt)
    assert attempt.held and not run.log.records  # no stall test while held
    gate.blocked.clear()
    _step(run)
    push(run, attempt)
    assert not attempt.held and isinstance(run.robots[0].behaviour, Push)
    assert attempt.deadline == pytest.approx(1000.0 + run.clock.t - held_at)
    _run(run, attempt, Phase.PUSH)
    assert _results(run) == ["delivered"]


# ---------------------------------------------------------------------- the deadline


def test_an_attempt_past_its_deadline_is_overdue() -> None:
    run, attempt = _taken_up()
    _step(run)
    assert not overdue(run, attempt)
    attempt.deadline = run.clock.t - 1.0
    assert overdue(run, attempt)
    assert _results(run) == ["overdue"]
    attempt.held = True  # held by the automata, the deadline does not count
    assert not overdue(run, attempt)


def test_advance_looks_at_the_deadline_before_the_phase() -> None:
    run, attempt = _taken_up()
    _run(run, attempt, Phase.TRAVEL)
    attempt.deadline = run.clock.t - 1.0
    advance(run, attempt)
    assert _results(run) == ["overdue"] and _events(run)[-1] == "A to X"


@pytest.mark.parametrize("phase", [Phase.TRAVEL, Phase.DOCK, Phase.PUSH])
def test_each_phase_is_reached_by_the_ones_before_it(phase: Phase) -> None:
    run, attempt = _taken_up()
    for earlier in (Phase.TRAVEL, Phase.DOCK, Phase.PUSH):
        if earlier is phase:
            break
        _run(run, attempt, earlier)
    assert attempt.phase is phase and run.work.attempts == [attempt] and not run.log.records


# ---------------------------------------------------------------------- around the phases


def test_a_failed_task_is_forwarded_then_given_up_after_max_attempts() -> None:
    run, attempt = _taken_up()
    job = attempt.job
    retry(run, job)
    assert run.pending.jobs == [job] and run.pending.since == run.clock.t
    run.pending.jobs.clear()
    run.boxes.attempts[0] = run.setup.settings.max_attempts
    retry(run, job)
    assert not run.pending.jobs and run.boxes.state[0] is BoxState.UNDONE
    assert "max_attempts" in run.boxes.given_up[0] and run.boxes.open == 0


def test_forward_reallocates_the_pending_tasks_in_one_event() -> None:
    run, attempt = _taken_up()
    _step(run)
    travel(run, attempt)
    attempt.pickup_by = -1.0
    travel(run, attempt)  # withdrawn: queued for forwarding
    forward(run)
    assert _events(run)[-1] == ev.FORWARD and run.tally.forwards == 1
    assert run.tally.reallocations == 1 and not run.pending.jobs
    assert run.work.box_jobs[0] and run.robots[0].queue == run.work.box_jobs[0]


def test_emit_traces_and_feeds_the_automata() -> None:
    run, _ = _taken_up()
    gate = Automata(set())
    gate.waiting = True
    run.gate = gate  # type: ignore[assignment]
    run.clock.dirty = False
    emit(run, "A to X")
    assert run.log.trace[-1] == (run.clock.t, "A to X") and gate.seen == ["A to X"]
    assert run.clock.dirty  # a robot waited for its automaton: housekeeping looks again


def test_give_up_frees_the_lane() -> None:
    run, _ = _taken_up()
    lane = run.setup.layout.lane_of[0]
    assert run.boxes.floor[lane] == 0
    give_up(run, 0, "a test")
    assert lane not in run.boxes.floor and not run.world.present[0]


def test_no_module_of_the_executor_imports_the_step_loop_back() -> None:
    """The phase functions take the run's state; only the step loop's module
    (sim/executor/executor.py) and nothing below it imports sim.executor.executor."""
    for path in sorted(EXECUTOR.glob("*.py")):
        if path.name == "executor.py":
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        imported = {
            node.module
            for node in ast.walk(tree)
            if isinstance(node, ast.ImportFrom) and node.module is not None
        } | {alias.name for node in ast.walk(tree) if isinstance(node, ast.Import)
             for alias in node.names}  # fmt: skip
        assert "sim.executor.executor" not in imported, path.name


def test_the_docs_table_lists_every_module_of_the_executor() -> None:
    """docs/simulation.md, "The executor": one row per module of sim/executor/."""
    text = (EXECUTOR.parent.parent / "docs" / "simulation.md").read_text(encoding="utf-8")
    section = text.split("## The executor\n", 1)[1].split("\n## ", 1)[0]
    listed = {
        line.split("`")[1] for line in section.splitlines() if line.startswith("| `sim/executor/")
    }
    modules = {f"sim/executor/{p.name}" for p in EXECUTOR.glob("*.py") if p.name != "__init__.py"}
    assert listed == modules
