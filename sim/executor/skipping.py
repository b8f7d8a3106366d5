"""Skipping the steps at which nothing can happen, and the frames of a run.

When nothing moves (no robot driven, no box pushed or loose: every attempt travels
and its robots are parked) and nothing is due before ``next_check``, stepping the
world would change nothing the executor looks at: :func:`skip` jumps to the step
before it, recording the frames (:func:`frame`) that fall in between
(docs/simulation.md, "Speed").
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING

from sim.executor.jobs import Phase
from sim.executor.result import Frame

if TYPE_CHECKING:
    from sim.executor.run import RunState

__all__ = ["frame", "at_rest", "skip"]


def frame(run: RunState) -> Frame:
    """The world now, with who works on which box and who has broken down."""
    r, b = run.world.snapshot()
    links = tuple((i, a.job.box, a.phase.value) for a in run.work.attempts for i in a.joined)
    broken = tuple(i for a in run.work.attempts for i in a.broken)
    return Frame(run.clock.t, r, b, links, broken)


def at_rest(run: RunState) -> bool:
    """Nothing moves and nothing is due before ``next_check``: no robot is driven,
    no box is pushed or loose (every attempt is travelling and its robots parked)."""
    if run.clock.dirty or run.boxes.watch or run.world.touched:
        return False
    if run.motion.movers:
        return False
    return all(a.phase is Phase.TRAVEL for a in run.work.attempts)


def skip(run: RunState) -> None:
    """Jump over the steps at which nothing can happen, to the step before
    ``next_check`` (the world is at rest: stepping it would change nothing that
    the executor looks at), recording the frames that fall in between."""
    until = min(run.clock.next_check, run.setup.max_time)
    if not math.isfinite(until):
        return
    last = math.ceil(until / run.clock.dt - 1e-9) - 1
    if last <= run.clock.step_count:
        return
    if run.log.frame_every:
        now = frame(run)
        first = run.clock.step_count + 1
        for n in range(first + (-first) % run.log.frame_every, last + 1, run.log.frame_every):
            run.log.frames.append(replace(now, time=n * run.clock.dt))
    run.clock.step_count = last
    run.clock.t = last * run.clock.dt
