"""The forwarding policy: failed, overdue and deadlocked tasks are allocated again.

docs/simulation.md, "Forwarding".  Failed and withdrawn tasks are forwarded
(``FWD``) by the allocating robot, which reallocates them with the same method at
that moment (:func:`reputation.periodic.reallocate`: away from the team that
failed, unless only it can).  It waits until every push under way has been decided
(the box moves, or the push has failed), at most ``stall_time``, so the tasks found
impossible together are forwarded by one ``FWD`` (§4.1: R1 and R2 fail on D1 and D2,
and one forward sends R2 to D1 and R1 + R3 to D2).  Forwarded tasks come first: the
allocator sees a robot as busy only with the forwarded tasks it already holds, and a
robot it counts on at once leaves the planned task it is doing (§4.1: R3 leaves D3
to help with D2), to resume it after.

Deadlock.  A robot takes up only jobs whose box is in the world
(:mod:`sim.executor.executor`), so it never waits on a lane; it can wait for the members of
its team.  :meth:`Forwarding.find_cycle` looks for a circular wait among the
attempts (a team waiting for a member held by an attempt that waits for it, or
longer chains): the cycle is broken by withdrawing the job in it that comes last,
reported ``circular wait``; a run in which no event has happened for
``wait_limit`` while no box is being pushed withdraws the longest-waiting attempt,
reported ``stuck``.  Both are reallocated like any failed task.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING

from reputation.allocators import Assignment, Plan
from reputation.periodic import reallocate
from sim.executor import events as ev
from sim.executor.attempts import suspend, withdraw
from sim.executor.jobs import Attempt, Job, Phase, Source

if TYPE_CHECKING:
    from sim.executor.executor import Executor

__all__ = ["Forwarding"]


class Forwarding:
    """The allocating robot's pending forwards of one run."""

    def __init__(self, ex: Executor) -> None:
        self.ex = ex
        self.pending: list[Job] = []
        self.since = math.inf
        self.batches = 0

    def queue(self, job: Job) -> None:
        if not self.pending:
            self.since = self.ex.clock.t
        self.pending.append(job)

    def issued(self) -> int:
        """The tasks the method has issued so far, where a rotation continues: its
        plan's and the reallocations (§4.1's homologous opening is no allocation)."""
        ex = self.ex
        planned = 0 if ex.plan.method == "homologous" else len(ex.plan.assignments)
        return planned + ex.tally.reallocations

    def discard_box(self, k: int) -> None:
        self.pending = [j for j in self.pending if j.box != k]

    def _undecided(self) -> bool:
        return any(
            a.phase is Phase.DOCK or (a.phase is Phase.PUSH and not a.decided)
            for a in self.ex.attempts
        )

    def withdraw_overdue(self) -> None:
        """Queued jobs whose t_e has passed before they started are withdrawn too."""
        ex = self.ex
        for job in ex.jobs:
            if (
                job.attempt is None
                and job.deadline is not None
                and ex.clock.t > job.deadline + 1e-9
                and any(job in ex.robots[i].queue for i in job.team)
            ):
                ex.drop_job(job)
                self.queue(job)

    def _commitments(self) -> list[Assignment]:
        """The forwarded jobs still to do, with the times the allocator should expect
        (each after its team's earlier forwarded jobs, taking its box's remaining
        way at the team's speed); work on plan jobs can be interrupted, so it is not
        a commitment."""
        ex = self.ex
        free = [ex.clock.t] * len(ex.robots)
        out = []
        outstanding = {
            id(job): job
            for robot in ex.robots
            for job in robot.queue
            if job.source is Source.FORWARD
        }
        for job in sorted(outstanding.values(), key=lambda j: j.key):
            start = max(ex.clock.t, *(free[i] for i in job.team))
            x = (
                ex.world.box_position(job.box)[0]
                if ex.world.present[job.box]
                else ex.layout.spots[job.box][0]
            )
            speed = min(ex.robots[i].speed for i in job.team)
            # not taken up yet: the way to the box too, as the allocators expect it
            way = 0.0 if job.attempt is not None else ex.problem.tasks[job.box].approach
            end = start + (way + max(0.0, ex.layout.x3 - x)) / speed
            for i in job.team:
                free[i] = end
            out.append(replace(job.assignment, start=ex.t0 + start, end=ex.t0 + end))
        return out

    def forward(self) -> None:
        """Reallocate the pending tasks, once every push under way is decided."""
        ex = self.ex
        if not self.pending:
            return
        if self._undecided() and ex.clock.t < self.since + ex.settings.stall_time:
            ex.clock.next_check = min(ex.clock.next_check, self.since + ex.settings.stall_time)
            return
        gate = ex.gate
        if gate is not None and gate.owns(ev.FORWARD) and not gate.ready(ev.FORWARD):
            gate.waiting = True  # FWD is shared: every robot that holds it must allow it
            return
        jobs, self.pending = self.pending, []
        self.since = math.inf
        ex.tally.forwards += 1
        self.batches += 1
        ex.emit(ev.FORWARD)
        names = [ex.box_names[j.box] for j in jobs]
        failed = Plan(
            method=ex.plan.method,
            assignments=(*self._commitments(), *(j.assignment for j in jobs)),
        )
        new = reallocate(
            ex.allocator,
            ex.problem,
            failed,
            names,
            ex.t0 + ex.clock.t,
            ex.state,
            seed=ex.alloc_rng.randrange(2**31),
            issued=self.issued(),
        )
        called: set[int] = set()
        withdrawn = set(names)
        order = 0
        for a in new.assignments:
            if a.task not in withdrawn:
                continue
            k = ex.box_index[a.task]
            team = tuple(ex.index[r] for r in a.robots)
            deadline = a.deadline - ex.t0 if ex.windowed[k] and a.deadline is not None else None
            key = (0.0, float(self.batches), float(order))
            ex.new_job(k, team, ex.clock.t, key, deadline, Source.FORWARD, a)
            order += 1
            ex.tally.reallocations += 1
            ex.boxes.reallocations[k] += 1
            if a.start - ex.t0 <= ex.clock.t + ex.clock.dt:
                called.update(team)  # the allocator counted on them now: interrupt plan work
        for name in new.unassigned:
            ex.give_up(ex.box_index[name], "no robot or coalition left to push it")
        for i in sorted(called):
            attempt = ex.robots[i].attempt
            if attempt is not None and attempt.job.source is Source.PLAN:
                suspend(ex, attempt)

    # ------------------------------------------------------------------ deadlock

    def _waits_on(self, attempt: Attempt) -> list[Attempt]:
        """The attempts that hold members ``attempt`` still waits for."""
        if attempt.phase is not Phase.TRAVEL:
            return []  # docking or pushing: bounded by the dock limit and the stall test
        out: list[Attempt] = []
        for i in attempt.job.team:
            other = self.ex.robots[i].attempt
            if other is not None and other is not attempt:
                out.append(other)
        return out

    def find_cycle(self) -> list[Attempt] | None:
        """A circular wait among the attempts under way, or None (iterative DFS)."""
        done: set[int] = set()
        for root in self.ex.attempts:
            if id(root) in done:
                continue
            path: list[Attempt] = [root]
            on_path = {id(root)}
            todo = [iter(self._waits_on(root))]
            while todo:
                nxt = next(todo[-1], None)
                if nxt is None:
                    todo.pop()
                    finished = path.pop()
                    on_path.discard(id(finished))
                    done.add(id(finished))
                elif id(nxt) in on_path:
                    return path[path.index(nxt) :]
                elif id(nxt) not in done:
                    path.append(nxt)
                    on_path.add(id(nxt))
                    todo.append(iter(self._waits_on(nxt)))
        return None

    def resolve_deadlocks(self) -> None:
        """Break a circular wait (the job of the cycle that comes last is reallocated),
        or an unbounded one: no event for ``wait_limit`` while no box is pushed (the
        attempt that has waited longest is reallocated)."""
        ex = self.ex
        short = any(
            a.phase is Phase.TRAVEL and len(a.joined) < len(a.job.team) for a in ex.attempts
        )
        cycle = self.find_cycle() if short else None  # a cycle needs a team kept waiting
        if cycle is not None:
            withdraw(ex, max(cycle, key=lambda a: a.job.key).job, "circular wait")
            return
        clock = ex.clock
        if clock.t - clock.last_event < ex.settings.wait_limit:
            clock.next_check = min(clock.next_check, clock.last_event + ex.settings.wait_limit)
            return
        if any(a.phase is Phase.PUSH and not a.held for a in ex.attempts):
            return
        travelling = [a for a in ex.attempts if a.phase is Phase.TRAVEL or a.held]
        if travelling:
            ex.clock.last_event = ex.clock.t
            withdraw(ex, min(travelling, key=lambda a: a.dispatched).job, "stuck")
        elif ex.gate is not None and ex.gate.waiting:
            ex.stopped = self._gate_deadlock()

    def _gate_deadlock(self) -> str:
        """Why nothing can go on: the work left waits for the robots' automata."""
        ex = self.ex
        gate = ex.gate
        assert gate is not None
        why = []
        jobs = {id(j): j for r in ex.robots for j in r.queue}.values()
        names = sorted({ex.box_names[j.box] for j in jobs})
        if names:
            why.append(f"the robots' automata allow no job for {', '.join(names)}")
        if self.pending and not gate.ready(ev.FORWARD):
            pending = ", ".join(sorted({ex.box_names[j.box] for j in self.pending}))
            why.append(f"the forward of {pending} waits: {gate.blocked_by(ev.FORWARD)}")
        return f"no event for {ex.settings.wait_limit:g} s: {'; '.join(why) or 'nothing allowed'}"
