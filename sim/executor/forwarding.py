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
(:mod:`sim.executor.housekeeping`), so it never waits on a lane; it can wait for the members
of its team.  :func:`find_cycle` looks for a circular wait among the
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
from sim.executor.jobs import Attempt, Phase, Source
from sim.executor.trace import emit
from sim.executor.work import drop_job, give_up, new_job, queue_forward

if TYPE_CHECKING:
    from sim.executor.run import RunState

__all__ = ["issued", "withdraw_overdue", "forward", "find_cycle", "resolve_deadlocks"]


def issued(run: RunState) -> int:
    """The tasks the method has issued so far, where a rotation continues: its plan's
    and the reallocations (§4.1's homologous opening is no allocation)."""
    plan = run.setup.plan
    planned = 0 if plan.method == "homologous" else len(plan.assignments)
    return planned + run.tally.reallocations


def _undecided(run: RunState) -> bool:
    return any(
        a.phase is Phase.DOCK or (a.phase is Phase.PUSH and not a.decided)
        for a in run.work.attempts
    )


def withdraw_overdue(run: RunState) -> None:
    """Queued jobs whose t_e has passed before they started are withdrawn too."""
    t = run.clock.t
    for job in run.work.timed:  # the jobs with a deadline
        if (
            job.attempt is None
            and job.deadline is not None
            and t > job.deadline + 1e-9
            and any(job in run.robots[i].queue for i in job.team)
        ):
            drop_job(run, job)
            queue_forward(run, job)


def _commitments(run: RunState) -> list[Assignment]:
    """The forwarded jobs still to do, with the times the allocator should expect
    (each after its team's earlier forwarded jobs, taking its box's remaining way at
    the team's speed); work on plan jobs can be interrupted, so it is not a
    commitment."""
    setup, world, t = run.setup, run.world, run.clock.t
    free = [t] * len(run.robots)
    out = []
    outstanding = {
        id(job): job for robot in run.robots for job in robot.queue if job.source is Source.FORWARD
    }
    for job in sorted(outstanding.values(), key=lambda j: j.key):
        start = max(t, *(free[i] for i in job.team))
        x = (
            world.box_position(job.box)[0]
            if world.present[job.box]
            else setup.layout.spots[job.box][0]
        )
        speed = min(run.robots[i].speed for i in job.team)
        # not taken up yet: the way to the box too, as the allocators expect it
        way = 0.0 if job.attempt is not None else setup.problem.tasks[job.box].approach
        end = start + (way + max(0.0, setup.layout.x3 - x)) / speed
        for i in job.team:
            free[i] = end
        out.append(replace(job.assignment, start=setup.t0 + start, end=setup.t0 + end))
    return out


def forward(run: RunState) -> None:
    """Reallocate the pending tasks, once every push under way is decided."""
    pending, setup, clock = run.pending, run.setup, run.clock
    if not pending.jobs:
        return
    stall_time = setup.settings.stall_time
    if _undecided(run) and clock.t < pending.since + stall_time:
        clock.next_check = min(clock.next_check, pending.since + stall_time)
        return
    gate = run.gate
    if gate is not None and gate.owns(ev.FORWARD) and not gate.ready(ev.FORWARD):
        gate.waiting = True  # FWD is shared: every robot that holds it must allow it
        return
    jobs, pending.jobs = pending.jobs, []
    pending.since = math.inf
    run.tally.forwards += 1
    pending.batches += 1
    emit(run, ev.FORWARD)
    names = [setup.box_names[j.box] for j in jobs]
    failed = Plan(
        method=setup.plan.method,
        assignments=(*_commitments(run), *(j.assignment for j in jobs)),
    )
    new = reallocate(
        setup.allocator,
        setup.problem,
        failed,
        names,
        setup.t0 + clock.t,
        run.reputation,
        seed=pending.rng.randrange(2**31),
        issued=issued(run),
    )
    called: set[int] = set()
    withdrawn = set(names)
    order = 0
    for a in new.assignments:
        if a.task not in withdrawn:
            continue
        k = setup.box_index[a.task]
        team = tuple(setup.index[r] for r in a.robots)
        deadline = a.deadline - setup.t0 if setup.windowed[k] and a.deadline is not None else None
        key = (0.0, float(pending.batches), float(order))
        new_job(run, k, team, clock.t, key, deadline, Source.FORWARD, a)
        order += 1
        run.tally.reallocations += 1
        run.boxes.reallocations[k] += 1
        if a.start - setup.t0 <= clock.t + clock.dt:
            called.update(team)  # the allocator counted on them now: interrupt plan work
    for name in new.unassigned:
        give_up(run, setup.box_index[name], "no robot or coalition left to push it")
    for i in sorted(called):
        attempt = run.robots[i].attempt
        if attempt is not None and attempt.job.source is Source.PLAN:
            suspend(run, attempt)


# ---------------------------------------------------------------------- deadlock


def _waits_on(run: RunState, attempt: Attempt) -> list[Attempt]:
    """The attempts that hold members ``attempt`` still waits for."""
    if attempt.phase is not Phase.TRAVEL:
        return []  # docking or pushing: bounded by the dock limit and the stall test
    out: list[Attempt] = []
    for i in attempt.job.team:
        other = run.robots[i].attempt
        if other is not None and other is not attempt:
            out.append(other)
    return out


def find_cycle(run: RunState) -> list[Attempt] | None:
    """A circular wait among the attempts under way, or None (iterative DFS)."""
    done: set[int] = set()
    for root in run.work.attempts:
        if id(root) in done:
            continue
        path: list[Attempt] = [root]
        on_path = {id(root)}
        todo = [iter(_waits_on(run, root))]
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
                todo.append(iter(_waits_on(run, nxt)))
    return None


def resolve_deadlocks(run: RunState) -> None:
    """Break a circular wait (the job of the cycle that comes last is reallocated), or
    an unbounded one: no event for ``wait_limit`` while no box is pushed (the attempt
    that has waited longest is reallocated)."""
    attempts = run.work.attempts
    short = any(a.phase is Phase.TRAVEL and len(a.joined) < len(a.job.team) for a in attempts)
    cycle = find_cycle(run) if short else None  # a cycle needs a team kept waiting
    if cycle is not None:
        withdraw(run, max(cycle, key=lambda a: a.job.key).job, "circular wait")
        return
    clock = run.clock
    wait_limit = run.setup.settings.wait_limit
    if clock.t - clock.last_event < wait_limit:
        clock.next_check = min(clock.next_check, clock.last_event + wait_limit)
        return
    if any(a.phase is Phase.PUSH and not a.held for a in attempts):
        return
    travelling = [a for a in attempts if a.phase is Phase.TRAVEL or a.held]
    if travelling:
        clock.last_event = clock.t
        withdraw(run, min(travelling, key=lambda a: a.dispatched).job, "stuck")
    elif run.gate is not None and run.gate.waiting:
        run.stopped = _gate_deadlock(run)


def _gate_deadlock(run: RunState) -> str:
    """Why nothing can go on: the work left waits for the robots' automata."""
    gate = run.gate
    assert gate is not None
    names = run.setup.box_names
    why = []
    jobs = {id(j): j for r in run.robots for j in r.queue}.values()
    boxes = sorted({names[j.box] for j in jobs})
    if boxes:
        why.append(f"the robots' automata allow no job for {', '.join(boxes)}")
    pending = run.pending.jobs
    if pending and not gate.ready(ev.FORWARD):
        waiting = ", ".join(sorted({names[j.box] for j in pending}))
        why.append(f"the forward of {waiting} waits: {gate.blocked_by(ev.FORWARD)}")
    limit = run.setup.settings.wait_limit
    return f"no event for {limit:g} s: {'; '.join(why) or 'nothing allowed'}"
