"""Pause Python's cyclic garbage collector while a search builds millions of tuples,
or keep it off what lives through a long loop.

Each tuple that a Dijkstra pushes, or an adjacency list holds, counts towards the
collector's next pass over every tracked object, and none of them can form a cycle;
pausing it halved the time to build the moves of a 710 × 710 grid (3.4 s to 1.7 s,
measured 2026-12-23).  The previous state is restored on leaving.  A long loop
that makes a little cyclic garbage (the simulator's step loop) keeps the collector on
but takes what exists before it out of the collector's full passes
(:func:`frozen_gc`).
"""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager

__all__ = ["paused_gc", "frozen_gc"]


@contextmanager
def paused_gc() -> Iterator[None]:
    """Within the block, no automatic collection (nesting is fine)."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


@contextmanager
def frozen_gc() -> Iterator[None]:
    """Within the block, the objects that exist when it starts (the modules, the
    run's set-up) are left out of the collector's passes (``gc.freeze``); they are
    handed back when it ends.  The collector still frees what the block leaves
    behind."""
    gc.freeze()
    try:
        yield
    finally:
        gc.unfreeze()
