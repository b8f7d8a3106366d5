"""The collector's two modes (ltlkit.planning.gc_pause): paused, and kept off what exists."""

from __future__ import annotations

import gc
import weakref

from ltlkit.planning.gc_pause import frozen_gc, paused_gc


class _Node:
    def __init__(self) -> None:
        self.other: _Node | None = None


def _cycle() -> weakref.ref[_Node]:
    a, b = _Node(), _Node()
    a.other, b.other = b, a
    return weakref.ref(a)


def test_paused_gc_pauses_and_restores_nested() -> None:
    assert gc.isenabled()
    with paused_gc():
        assert not gc.isenabled()
        with paused_gc():
            assert not gc.isenabled()
        assert not gc.isenabled()
    assert gc.isenabled()


def test_frozen_gc_leaves_out_what_exists_and_frees_what_the_block_leaves() -> None:
    gc.collect()
    before = gc.get_freeze_count()
    with frozen_gc():
        assert gc.isenabled()
        assert gc.get_freeze_count() > before  # the objects alive at the start
        garbage = _cycle()
        gc.collect()
        assert garbage() is None  # a cycle made within the block is still freed
    assert gc.get_freeze_count() == 0
