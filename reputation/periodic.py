"""The periodical constraint (t_b, t_e) of §2: withdrawal and reallocation.

"(t_b, t_e) … means that the task allocation is valid in the period from the time
t_b to t_e.  If a task cannot be accomplished in the arranged time, it will be
withdrawn."  :func:`overdue` lists the assignments whose deadline has passed without
the task being done; :func:`reallocate` withdraws them and allocates each again at
time ``now`` with the same method, with a fresh window of the same length starting
at ``now``, away from the team that did not finish it (delegation to other robots,
§2) unless only that team can do it.  If the allocating robot itself is excluded,
the new allocation is seen from the robot of highest Ω (the reputation default).

Each withdrawn task goes through the method's own rule: the allocator sees the
fleet's state (every robot free when its kept work ends) and, through
``Problem.rotation``, how many tasks were issued before, so the sequence and the
simultaneous allocation continue their rotation and random draws again with the
given seed, instead of a fresh one-task problem whose task 1
always goes to the first robot.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import replace

import numpy as np

from reputation.allocators.base import Allocator, Assignment, Plan, Problem
from reputation.state import ReputationState

__all__ = ["overdue", "reallocate"]


def overdue(plan: Plan, finished: Mapping[str, float], now: float) -> tuple[Assignment, ...]:
    """Assignments whose deadline t_e is at or before ``now`` and whose task was not
    finished by its deadline (``finished``: task name → completion time)."""
    return tuple(
        a
        for a in plan.assignments
        if a.deadline is not None
        and a.deadline <= now
        and not (a.task in finished and finished[a.task] <= a.deadline)
    )


def reallocate(
    allocator: Allocator,
    problem: Problem,
    plan: Plan,
    withdrawn: Iterable[str],
    now: float,
    state: ReputationState | None = None,
    *,
    seed: int | None = None,
    issued: int | None = None,
) -> Plan:
    """``plan`` with the tasks named in ``withdrawn`` taken back and allocated again
    from time ``now`` (see the module docs).  Kept assignments are unchanged; a robot
    is free at ``now`` or when its last kept assignment ends, whichever is later.
    ``issued``: the tasks the method has issued so far (default: ``plan``'s
    assignments), where the rotation of a sequence continues."""
    gone = set(withdrawn)
    rotation = len(plan.assignments) if issued is None else issued
    kept = [a for a in plan.assignments if a.task not in gone]
    free = {r.name: max(now, r.available) for r in problem.robots}
    for a in kept:
        for name in a.robots:
            free[name] = max(free[name], a.end)
    previous = {a.task: a.robots for a in plan.assignments}
    tasks = {t.name: (k, t) for k, t in enumerate(problem.tasks)}
    new: list[Assignment] = []
    unassigned = [name for name in plan.unassigned if name not in gone]
    for name in [a.task for a in plan.assignments if a.task in gone]:
        k, task = tasks[name]
        window = None
        if task.window is not None:
            window = (now, now + task.window[1] - task.window[0])
        retry = replace(task, window=window)
        fleet = [r for r in problem.robots if r.name not in previous.get(name, ())]
        if not _possible(fleet, retry.need):
            fleet = list(problem.robots)
        chosen = {id(r) for r in fleet}  # fleet's robots are problem.robots' own
        rows = [i for i, r in enumerate(problem.robots) if id(r) in chosen]
        sub = Problem(
            tasks=(retry,),
            robots=tuple(replace(r, available=free[r.name]) for r in fleet),
            allocator=problem.allocator if problem.allocator in {r.name for r in fleet} else None,
            bids=None if problem.bids is None else tuple((problem.bids[i][k],) for i in rows),
            window=problem.window,
            time=now,
            rotation=rotation,
        )
        rotation += 1
        result = allocator.allocate(sub, state, seed=None if seed is None else seed + rotation)
        unassigned.extend(result.unassigned)
        for a in result.assignments:
            new.append(a)
            for member in a.robots:
                free[member] = a.end
    order = {t.name: k for k, t in enumerate(problem.tasks)}
    return Plan(
        method=plan.method,
        assignments=tuple(sorted(kept + new, key=lambda a: order[a.task])),
        unassigned=tuple(sorted(unassigned, key=order.__getitem__)),
    )


def _possible(fleet: list, need: float) -> bool:
    thrust = np.array([r.thrust for r in fleet], dtype=float)
    return bool(thrust.size) and (bool((thrust > need).any()) or float(thrust.sum()) > need)
