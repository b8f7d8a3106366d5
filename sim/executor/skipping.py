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
    from sim.executor.executor import Executor

__all__ = ["frame", "at_rest", "skip"]


def frame(ex: Executor) -> Frame:
    """The world now, with who works on which box and who has broken down."""
    r, b = ex.world.snapshot()
    links = tuple((i, a.job.box, a.phase.value) for a in ex.attempts for i in a.joined)
    broken = tuple(i for a in ex.attempts for i in a.broken)
    return Frame(ex.clock.t, r, b, links, broken)


def at_rest(ex: Executor) -> bool:
    """Nothing moves and nothing is due before ``next_check``: no robot is driven,
    no box is pushed or loose (every attempt is travelling and its robots parked)."""
    if ex.clock.dirty or ex.boxes.watch or ex.world.touched:
        return False
    if ex.motion.movers:
        return False
    return all(a.phase is Phase.TRAVEL for a in ex.attempts)


def skip(ex: Executor) -> None:
    """Jump over the steps at which nothing can happen, to the step before
    ``next_check`` (the world is at rest: stepping it would change nothing that
    the executor looks at), recording the frames that fall in between."""
    until = min(ex.clock.next_check, ex.max_time)
    if not math.isfinite(until):
        return
    last = math.ceil(until / ex.clock.dt - 1e-9) - 1
    if last <= ex.clock.step_count:
        return
    if ex.log.frame_every:
        now = frame(ex)
        first = ex.clock.step_count + 1
        for n in range(first + (-first) % ex.log.frame_every, last + 1, ex.log.frame_every):
            ex.log.frames.append(replace(now, time=n * ex.clock.dt))
    ex.clock.step_count = last
    ex.clock.t = last * ex.clock.dt
