"""The robots' drive: commanding a robot's velocity and force, and parking it.

:class:`Drive` (a base of :class:`sim.physics.world.World`) writes a robot's command to its
control body: the velocity capped at its speed and at most one step of its
acceleration away from its actual velocity, the force on the motor's line (from the
thrust at rest to 0 at ``no_load`` × its speed).  Writes within :data:`NO_OP` of the
command in effect are skipped.  A robot that holds still is *parked*: its drive's
joints give way to a hold on the floor with the same caps, so that pymunk can put it
to sleep (docs/simulation.md, "Speed"); driving it again unparks it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from math import hypot
from typing import Any

import pymunk

from sim.physics.bodies import RobotParts
from sim.physics.body_state import BodyState
from sim.settings import SimSettings

__all__ = ["Drive", "NO_OP"]

#: m/s (and fraction of the thrust): :meth:`Drive.drive` does not write a command (a
#: drive force) this close to the one in effect.
NO_OP = 1e-9

Point = tuple[float, float]

# The two writes of every step, as the calls pymunk's ``Body.velocity`` and
# ``Constraint.max_force`` setters make (on the Chipmunk handles: the drive's hot
# path); pymunk's own setters where its binding is not at hand.
try:
    from pymunk._chipmunk_cffi import lib as _lib

    _SET_VELOCITY: Callable[[Any, Point], None] = _lib.cpBodySetVelocity
    _SET_MAX_FORCE: Callable[[Any, float], None] = _lib.cpConstraintSetMaxForce

    def _handle(body: pymunk.Body) -> Any:
        return body._body

    def _constraint_handle(joint: pymunk.Constraint) -> Any:
        return joint._constraint

except (ImportError, AttributeError):  # pragma: no cover - another pymunk binding
    _SET_VELOCITY = vars(pymunk.Body)["velocity"].fset
    _SET_MAX_FORCE = vars(pymunk.Constraint)["max_force"].fset

    def _handle(body: pymunk.Body) -> Any:
        return body

    def _constraint_handle(joint: pymunk.Constraint) -> Any:
        return joint


class Drive(BodyState):
    """The drive of each robot (by fleet index) over the state of :class:`BodyState`."""

    def __init__(
        self,
        space: pymunk.Space,
        robots: Sequence[RobotParts],
        boxes: list[pymunk.Body],
        thrusts: Sequence[float],
        speeds: Sequence[float],
        settings: SimSettings,
    ) -> None:
        super().__init__(space, [parts.body for parts in robots], boxes)
        thrust = [float(t) for t in thrusts]
        self.speed = [float(v) for v in speeds]
        self.command: list[list[float]] = [[0.0, 0.0] for _ in thrusts]
        #: what :meth:`write_drive` reads of robot i, in one record: the acceleration
        #: step, the no-load speed, the thrust and the handles its two writes take
        self._drive_constants: list[tuple[float, float, float, Any, Any]] = [
            (
                v / settings.accel_time * settings.dt,
                settings.no_load * v,
                t,
                _handle(parts.control),
                _constraint_handle(parts.pivot),
            )
            for v, t, parts in zip(self.speed, thrust, robots, strict=True)
        ]
        self._drive_parts: list[tuple[pymunk.Body, pymunk.Constraint, pymunk.Constraint]] = [
            (parts.control, parts.pivot, parts.gear) for parts in robots
        ]
        #: the joints that hold a parked robot: to the floor, as its control at rest did
        self._holds: list[tuple[pymunk.PivotJoint, pymunk.GearJoint]] = [
            (parts.hold, parts.hold_turn) for parts in robots
        ]
        #: robots parked (see :meth:`park`)
        self.parked = [False] * len(thrusts)
        #: the drive force in effect
        self.force = thrust

    def drive(self, i: int, vx: float, vy: float, effort: float = 1.0) -> bool:
        """Command robot i's velocity: capped at its speed and at most one step of its
        acceleration cap away from its actual velocity (so a blocked robot does not
        wind its command up); the drive force follows the motor line, scaled by
        ``effort`` in [0, 1] (a push leans in gradually).  Changes under
        :data:`NO_OP` are not written; True if nothing was written."""
        unchanged = True
        if self.parked[i]:
            self._unpark(i)
            unchanged = False
        speed = self.speed[i]
        norm = hypot(vx, vy)
        if norm > speed:
            vx, vy = vx * speed / norm, vy * speed / norm
        return self.write_drive(i, vx, vy, effort) and unchanged

    def write_drive(self, i: int, vx: float, vy: float, effort: float) -> bool:
        """The writes of :meth:`drive` for an unparked robot i and a velocity already
        capped at its speed (the steering's fast path calls it too); True if nothing
        was written."""
        at = self._robot_at[i]
        state = self._state
        rx = state[at + 3]
        ry = state[at + 4]
        limit, no_load, thrust, control, joint = self._drive_constants[i]
        dx = vx - rx
        dy = vy - ry
        step = hypot(dx, dy)
        if step > limit:
            dx, dy = dx * limit / step, dy * limit / step
        unchanged = True
        command = self.command[i]
        cx = rx + dx
        cy = ry + dy
        if abs(cx - command[0]) + abs(cy - command[1]) > NO_OP:  # skip no-op writes
            command[0] = cx
            command[1] = cy
            _SET_VELOCITY(control, (cx, cy))
            unchanged = False
        line = 1.0 - hypot(rx, ry) / no_load
        force = effort * thrust * (line if line > 0.0 else 0.0)
        forces = self.force
        if abs(force - forces[i]) > NO_OP * thrust:
            forces[i] = force
            _SET_MAX_FORCE(joint, force)
            unchanged = False
        return unchanged

    def park(self, i: int) -> None:
        """Command robot i to stand still and hold it there until it is driven again:
        its drive's joints go from the control body (now at rest) to the floor, with
        the same force caps, so the robot, joined to nothing that moves, can sleep."""
        if self.parked[i]:
            return
        self.drive(i, 0.0, 0.0)
        control, pivot, gear = self._drive_parts[i]
        hold, hold_turn = self._holds[i]
        hold.max_force = pivot.max_force
        self.space.remove(control, pivot, gear)
        self.space.add(hold, hold_turn)
        self.parked[i] = True
        self._reindex = True

    def _unpark(self, i: int) -> None:
        control, pivot, gear = self._drive_parts[i]
        self.space.remove(*self._holds[i])
        control.velocity = (0.0, 0.0)  # = self.command[i] (see park)
        self.space.add(control, pivot, gear)
        self.parked[i] = False
        self._reindex = True

    def stopped(self, i: int) -> bool:
        """Robot i is commanded to stand still and has stopped."""
        c = self.command[i]
        return abs(c[0]) + abs(c[1]) < 1e-9 and self.robot_speed(i) < 1e-6
