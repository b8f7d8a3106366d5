"""Boxes and lanes: which box a clear lane gets next (docs/simulation.md, "The executor").

With more boxes than lanes, a lane's boxes wait; when the lane is clear (no box of
it in the world and its spot free of robots and boxes), the box put down next is,
with ``placement = "plan"`` (the default), the one whose job comes first in the
robots' queues (the order the plan needs them; the seed's boxes are put down by
hand, §4.2), and with ``"spec"`` the next in spec order.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from sim.executor.jobs import BoxState
from sim.executor.work import set_box

if TYPE_CHECKING:
    from sim.executor.run import RunState

__all__ = ["next_box", "place_boxes"]


def next_box(run: RunState, waiting: list[int]) -> int:
    """The lane's box needed first: the smallest key of its jobs (then spec order)."""
    best = waiting[0]
    best_key: tuple[float, ...] = (math.inf,)
    for k in waiting:
        key = min((j.key for j in run.work.box_jobs[k]), default=(math.inf,))
        if key < best_key:
            best, best_key = k, key
    return best


def place_boxes(run: RunState) -> None:
    """Put a box down in every clear lane."""
    for lane, boxes in run.boxes.lanes.items():
        if not boxes or lane in run.boxes.floor:  # done, or a box of it is in the world
            continue
        boxes[:] = [k for k in boxes if run.boxes.state[k] is BoxState.WAITING]
        if not boxes:
            continue
        k = next_box(run, boxes) if run.setup.settings.placement == "plan" else boxes[0]
        spot = run.setup.layout.spots[k]
        if run.clock.t == 0.0 or run.world.spot_clear(spot):
            run.world.place_box(k, spot)
            set_box(run, k, BoxState.PRESENT)
            run.clock.dirty = True
