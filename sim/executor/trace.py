"""Events emitted, jobs gated and attempts rated: where the run meets the robots'
automata (:mod:`sim.executor.gating`), the runtime monitor and the reputation state
(docs/simulation.md, "Gating" and "Reputation").

Plain functions of the run's state (:class:`sim.executor.run.RunState`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from sim.executor import events as ev
from sim.executor.jobs import Attempt, Job, RobotState, Source
from sim.executor.rating import rate

if TYPE_CHECKING:
    from sim.executor.run import RunState

__all__ = ["emit", "team_label", "job_events", "allowed", "rate_members"]


def emit(run: RunState, name: str) -> None:
    """Event ``name`` happens now: traced, monitored, and read by the automata."""
    clock = run.clock
    run.log.trace.append((clock.t, name))
    clock.last_event = clock.t
    if run.monitor is not None:
        run.monitor.feed(clock.t, name)
    gate = run.gate
    if gate is not None and gate.advance(name) and gate.waiting:
        clock.dirty = True  # a robot waited for its automaton: look again


def team_label(run: RunState, job: Job) -> str:
    """The name of ``job``'s team in events (``R1R3``)."""
    names = run.setup.names
    return ev.team_label([names[i] for i in job.team])


def job_events(run: RunState, job: Job, robot: RobotState) -> list[str]:
    """The events ``job`` leads to when ``robot`` takes it up, in order: ``FWD``
    (a delegated job's first pick-up), ``h<k>`` (a planned job's announcement),
    ``<team> to <b>``, ``<team> on <b>``, ``<b> to 3``."""
    out = []
    if job.attempt is None and job.delegated_from is not None and not job.forwarded:
        out.append(ev.FORWARD)
    if job.source is Source.PLAN and robot.index not in job.announced:
        out.append(ev.received(robot.index))
    team, box = team_label(run, job), run.setup.box_names[job.box]
    out += [ev.reached(team, box), ev.pushing(team, box), ev.delivered(box)]
    return out


def allowed(run: RunState, job: Job, robot: RobotState) -> bool:
    """May ``robot`` take ``job`` up (:mod:`sim.executor.gating`; always, for an
    ungated mission)?"""
    gate = run.gate
    if gate is None or gate.job_allowed(job_events(run, job, robot), job.team):
        return True
    gate.waiting = True
    return False


def rate_members(run: RunState, attempt: Attempt, ok: dict[int, bool]) -> None:
    """Rate the attempt's members (:func:`sim.executor.rating.rate`; ``ok``: per
    member, whether it did its part) and keep the new reputation state."""
    setup = run.setup
    names = setup.names
    run.reputation = rate(
        run.reputation,
        commander=setup.commander,
        team=[names[i] for i in attempt.job.team],
        ok={names[i]: v for i, v in ok.items()},
        task=setup.box_names[attempt.job.box],
        now=setup.t0 + run.clock.t,
        ledger=setup.ledger,
        mission=setup.mission.name,
    )
