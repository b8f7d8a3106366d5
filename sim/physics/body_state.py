"""The bodies' state, read once per physics step, and the lookups in it.

:class:`BodyState` is the base of :class:`sim.physics.world.World`.  :meth:`BodyState.refresh`
reads every body's angle, position and velocity with one call of pymunk's batch API
and keeps the result as a view of pymunk's buffer (floats are made only where they
are read); the index of each robot and box in it is rebuilt only when the bodies'
order changes (a body added, removed, asleep or woken).  A box out of the solver
(dozing, :meth:`sim.physics.world.World.doze`) is not in the buffer: its pose is kept here
and it is at rest.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import pymunk

__all__ = ["BodyState"]

Point = tuple[float, float]


class BodyState:
    """Every body's (angle, x, y, vx, vy) as of the last :meth:`refresh`, and where each
    robot (by fleet index) and each box (by box index) sits in it."""

    def __init__(
        self, space: pymunk.Space, robots: list[pymunk.Body], boxes: list[pymunk.Body]
    ) -> None:
        self.space = space
        self.robots = robots
        self.boxes = boxes
        #: every body's (angle, x, y, vx, vy), read once per step (see :meth:`refresh`)
        self._state: Sequence[float] = []
        self._ids = b""
        #: (angle, x, y) of the boxes out of the solver (dozing)
        self._still: dict[int, tuple[float, float, float]] = {}
        #: the boxes in the solver
        self._awake: set[int] = set()
        self._robot_ids = [b.id for b in robots]
        #: pymunk's is_sleeping of boxes, as asked since the bodies' order last changed
        self._sleeping: dict[int, bool] = {}
        self._box_ids = [b.id for b in boxes]
        self._robot_at: list[int] = []
        #: where box k's state starts in ``_state``: -1 absent, -2 out of the solver
        self._box_at: list[int] = [-1] * len(boxes)
        #: the bodies' order may have changed: rebuild the index at the next refresh
        self._reindex = True
        #: how often the index has been rebuilt: the same epoch, the same boxes in the
        #: world, dozing and asleep (what :meth:`World.asleep` answers is kept)
        self.epoch = 0
        #: reads every body's state into pymunk's batch buffer (None: no batch API)
        self._read: Callable[[], tuple[Sequence[float], bytes]] | None = _batch_reader(space)

    # -- which boxes are read from the solver

    def _box_enters(self, k: int) -> None:
        """Box k has joined the solver (put down, or woken at rest where it was)."""
        self._awake.add(k)
        self._still.pop(k, None)
        self._reindex = True

    def _box_rests(self, k: int) -> None:
        """Box k is leaving the solver: its pose (read now) is kept until it enters."""
        self._still[k] = (self.box_angle(k), *self.box_position(k))
        self._awake.discard(k)
        self._box_at[k] = -2
        self._reindex = True

    def _box_leaves(self, k: int) -> None:
        """Box k has left the world."""
        self._awake.discard(k)
        self._still.pop(k, None)
        self._box_at[k] = -1
        self._reindex = True

    # -- reading

    def refresh(self) -> None:
        """Read every body's angle, position and velocity: one batch call per step,
        kept as a view of pymunk's buffer (floats are made only where they are read)."""
        read = self._read
        if read is None:  # the same layout, read body by body
            self._read_bodies()
            return
        self._state, ids = read()
        if self._reindex or ids != self._ids:  # bodies added, removed, asleep or woken
            self.epoch += 1
            self._ids = ids
            self._sleeping.clear()
            order = memoryview(ids).cast("q").tolist()
            where = dict(zip(order, range(0, 5 * len(order), 5), strict=True))  # id: its start
            self._robot_at = list(map(where.__getitem__, self._robot_ids))
            at, box_ids = self._box_at, self._box_ids
            for k in self._awake:  # the others are absent (-1) or dozing (-2)
                at[k] = where[box_ids[k]]
            self._reindex = False

    def _read_bodies(self) -> None:  # pragma: no cover - pymunk < 6.6 has no batch API
        """:meth:`refresh` without the batch API: body by body, robots then boxes."""
        self._sleeping.clear()
        self.epoch += 1
        n = len(self.robots)
        self._state = [
            x
            for b in [*self.robots, *self.boxes]
            for x in (b.angle, b.position.x, b.position.y, b.velocity.x, b.velocity.y)
        ]
        self._robot_at = [5 * i for i in range(n)]
        for k in self._awake:
            self._box_at[k] = 5 * (n + k)

    # -- robots

    def robot_position(self, i: int) -> Point:
        at = self._robot_at[i]
        state = self._state
        return (state[at + 1], state[at + 2])

    def robot_velocity(self, i: int) -> Point:
        at = self._robot_at[i]
        state = self._state
        return (state[at + 3], state[at + 4])

    def robot_speed(self, i: int) -> float:
        at = self._robot_at[i]
        return math.hypot(self._state[at + 3], self._state[at + 4])

    # -- boxes

    def box_position(self, k: int) -> Point:
        """Box k's centre (box k must be present)."""
        at = self._box_at[k]
        if at < 0:
            _, x, y = self._still[k]
            return (x, y)
        state = self._state
        return (state[at + 1], state[at + 2])

    def box_angle(self, k: int) -> float:
        at = self._box_at[k]
        return self._still[k][0] if at < 0 else self._state[at]

    def box_speed(self, k: int) -> float:
        at = self._box_at[k]
        if at < 0:
            return 0.0
        return math.hypot(self._state[at + 3], self._state[at + 4])


def _batch_reader(space: pymunk.Space) -> Callable[[], tuple[Sequence[float], bytes]] | None:
    """A call that reads every body's (angle, x, y, vx, vy) and id with pymunk's batch
    API into one reused buffer: the floats as a view of it, the ids as bytes.  The
    iteration's arguments are built once (what ``pymunk.batch.get_space_bodies``
    builds at each call); None without the batch API (pymunk < 6.6)."""
    try:
        import pymunk.batch as batch
        from pymunk._chipmunk_cffi import ffi, lib
    except ImportError:  # pragma: no cover - pymunk < 6.6 has no batch API
        return None
    fields = (
        batch.BodyFields.BODY_ID
        | batch.BodyFields.ANGLE
        | batch.BodyFields.POSITION
        | batch.BodyFields.VELOCITY
    )
    buffer = batch.Buffer()
    try:
        floats, ints = buffer._float_arr, buffer._int_arr
        data = ffi.new("pmBatchedData *")
        data.fields = fields.value
        data.floatArray = floats
        data.intArray = ints
        each_body = lib.cpSpaceEachBody
        handle = space._space
        iterator = ffi.addressof(lib, "pmSpaceBodyGetIteratorFuncBatched")
        float_size, int_size = ffi.sizeof("cpFloat"), ffi.sizeof("uintptr_t")
        as_bytes = ffi.buffer
    except AttributeError:  # pragma: no cover - another layout of pymunk's batch module

        def read_public() -> tuple[Sequence[float], bytes]:
            buffer.clear()
            batch.get_space_bodies(space, fields, buffer)
            return memoryview(buffer.float_buf()).cast("d"), bytes(buffer.int_buf())

        return read_public

    def read() -> tuple[Sequence[float], bytes]:
        floats.num = 0
        ints.num = 0
        each_body(handle, iterator, data)
        state = memoryview(as_bytes(floats.arr, float_size * floats.num)).cast("d")
        return state, as_bytes(ints.arr, int_size * ints.num)[:]

    return read
