"""The run's work: jobs made and dropped, failed tasks queued for forwarding or given
up, and the boxes' states (docs/simulation.md, "The executor").

Plain functions of the run's state (:class:`sim.executor.run.RunState`): each
changes the records it names and marks the clock dirty when housekeeping must see
the change.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from reputation.allocators import Assignment
from sim.executor.jobs import BoxState, Job, Source

if TYPE_CHECKING:
    from sim.executor.run import RunState

__all__ = [
    "new_job",
    "drop_job",
    "queue_forward",
    "discard_pending",
    "retry",
    "set_box",
    "give_up",
]

_CLOSED = (BoxState.DELIVERED, BoxState.UNDONE)


def new_job(
    run: RunState,
    k: int,
    team: tuple[int, ...],
    start: float,
    key: tuple[float, ...],
    deadline: float | None,
    source: Source,
    assignment: Assignment,
    delegated_from: int | None = None,
) -> Job:
    """A job for box k and ``team`` from ``start``, put in every member's queue by
    ``key``."""
    work = run.work
    job = Job(len(work.jobs), k, team, start, key, deadline, source, assignment, delegated_from)
    work.jobs.append(job)
    if deadline is not None:
        work.timed.append(job)
    work.box_jobs[k].append(job)
    for i in team:
        queue = run.robots[i].queue
        queue.append(job)
        queue.sort(key=lambda j: j.key)
    run.clock.dirty = True
    return job


def drop_job(run: RunState, job: Job) -> None:
    """Take ``job`` out of its members' queues and its box's jobs."""
    for i in job.team:
        queue = run.robots[i].queue
        if job in queue:
            queue.remove(job)
    live = run.work.box_jobs[job.box]
    if job in live:
        live.remove(job)
    run.clock.dirty = True


def queue_forward(run: RunState, job: Job) -> None:
    """``job`` waits to be forwarded (:func:`sim.executor.forwarding.forward`)."""
    pending = run.pending
    if not pending.jobs:
        pending.since = run.clock.t
    pending.jobs.append(job)


def discard_pending(run: RunState, k: int) -> None:
    """Box k's jobs no longer wait to be forwarded (it was delivered after all)."""
    run.pending.jobs = [j for j in run.pending.jobs if j.box != k]


def retry(run: RunState, job: Job) -> None:
    """A task whose attempt failed or was withdrawn: forward it, or give it up after
    ``max_attempts``."""
    attempts = run.boxes.attempts[job.box]
    if attempts >= run.setup.settings.max_attempts:
        give_up(run, job.box, f"{attempts} attempts (max_attempts)")
    else:
        queue_forward(run, job)


def set_box(run: RunState, k: int, state: BoxState) -> None:
    """Box k is now in ``state``: the count of open boxes, the lane's box in the world
    and the automata's view of it follow."""
    boxes = run.boxes
    boxes.open += (boxes.state[k] in _CLOSED) - (state in _CLOSED)
    boxes.state[k] = state
    if state in _CLOSED and run.gate is not None:
        run.gate.close(k)
    lane = run.setup.layout.lane_of[k]
    if state is BoxState.PRESENT:
        boxes.floor[lane] = k
    elif boxes.floor.get(lane) == k:
        del boxes.floor[lane]


def give_up(run: RunState, k: int, reason: str) -> None:
    """Task k stays undone (``reason``); its box is taken out of the world (freeing
    its lane).  If a robot's automaton cannot be done without it, the run stops."""
    run.boxes.given_up[k] = reason
    set_box(run, k, BoxState.UNDONE)
    run.world.remove_box(k)
    run.clock.dirty = True
    if run.gate is not None and run.stopped is None:
        dead = run.gate.dead()
        if dead is not None:
            run.stopped = f"{run.setup.box_names[k]} was given up ({reason}), so {dead}"
