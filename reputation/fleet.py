"""From a mission spec (:class:`ltlkit.spec.Mission`) to the values of this package.

- :func:`params_from_mission`: the ``[reputation]`` table validated as
  :class:`ReputationParams`; mistakes are :class:`SpecError` with the spec's line.
- :func:`state_from_mission`: the initial state: Ω from the robots' ``reputation``
  (eq. 17), the ``drm`` matrix (eqs. 15, 18), the robots' groups.
- :func:`merge_state`: a ledger's state brought up to the spec's fleet: robots the
  ledger has never seen join as newcomers with the spec's values; robots the spec
  no longer lists stay in the state (their history is kept).  :func:`join_state`
  does the same with a state for the fleet.
- :func:`problem_from_mission`: the allocation problem: boxes as tasks, robots.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ltlkit.errors import LtlkitError
from ltlkit.spec import Mission
from reputation.allocators.base import Problem, Robot, Task
from reputation.params import ReputationParams
from reputation.state import DEFAULT_DRM, ReputationState, group_means

__all__ = [
    "params_from_mission",
    "state_from_mission",
    "merge_state",
    "join_state",
    "problem_from_mission",
]


def params_from_mission(mission: Mission) -> ReputationParams:
    """The mission's ``[reputation]`` table as validated parameters."""
    return ReputationParams.from_mapping(mission.reputation, error=mission.spec_error)


def state_from_mission(
    mission: Mission, params: ReputationParams | None = None, *, t0: float = 0.0
) -> ReputationState:
    """The state before any collaboration, from the spec's robots and DRM."""
    return ReputationState.initial(
        mission.robot_names(),
        groups=[r.group for r in mission.robots],
        omega=[r.reputation for r in mission.robots],
        drm=mission.drm,
        params=params or params_from_mission(mission),
        t0=t0,
    )


def merge_state(
    state: ReputationState, mission: Mission, params: ReputationParams | None = None
) -> ReputationState:
    """``state`` (from a ledger) with the mission's parameters and every spec robot.

    A robot whose group in the spec differs from the ledger's is an error: group
    reputations were built on the old groups.
    """
    params = params or params_from_mission(mission)
    return join_state(state, state_from_mission(mission, params, t0=state.t0), params)


def join_state(
    state: ReputationState, fleet: ReputationState, params: ReputationParams | None = None
) -> ReputationState:
    """``state`` with ``params`` (default ``fleet.params``) and every robot of ``fleet``:
    the robots ``state`` lacks join with ``fleet``'s values (Ω, Ω⁰, DRM pairs, group),
    as newcomers that have collaborated with no one; ``state``'s history is kept."""
    params = params or fleet.params
    for name, grp in zip(fleet.robots, fleet.groups, strict=True):
        if name in state.robots and state.groups[state.index(name)] != grp:
            raise LtlkitError(
                f"robot '{name}' is in group {state.groups[state.index(name)]!r} in the "
                f"ledger but {grp!r} in the spec; keep its group or use a new ledger (--db)"
            )
    new = [k for k, name in enumerate(fleet.robots) if name not in state.robots]
    if not new:
        return replace(state, params=params)
    robots = state.robots + tuple(fleet.robots[k] for k in new)
    groups = state.groups + tuple(fleet.groups[k] for k in new)
    n_old, n = len(state.robots), len(robots)
    pos = np.array([fleet.robots.index(r) if r in fleet.robots else -1 for r in robots])
    drm = np.full((n, n), DEFAULT_DRM)
    drm[:n_old, :n_old] = state.drm
    newcomer = np.arange(n) >= n_old
    known = pos >= 0
    a, b = np.nonzero((newcomer[:, None] | newcomer[None, :]) & np.outer(known, known))
    drm[a, b] = fleet.drm[pos[a], pos[b]]  # pairs with a newcomer take the fleet's values
    np.fill_diagonal(drm, 1.0)
    gamma = np.ones((n, n))
    gamma[:n_old, :n_old] = state.gamma
    last = np.full((n, n), np.nan)
    last[:n_old, :n_old] = state.last
    opinion = np.full((n, n), np.nan)
    opinion[:n_old, :n_old] = state.opinion
    omega = np.concatenate([state.omega, fleet.omega[new]])
    prior = np.concatenate([state.prior, fleet.prior[new]])
    evidence = np.concatenate([state.evidence, np.zeros((len(new), 2))])
    probe = ReputationState.initial(robots, groups=groups, drm=drm, params=params, t0=state.t0)
    units = probe.units
    psi = group_means(drm, probe.unit_of, len(units))
    psi_time = np.full(psi.shape, state.clock)
    old = {u: i for i, u in enumerate(state.units)}
    for ia, ua in enumerate(units):
        for ib, ub in enumerate(units):
            if ua in old and ub in old:
                psi[ia, ib] = state.psi[old[ua], old[ub]]
                psi_time[ia, ib] = state.psi_time[old[ua], old[ub]]
    return replace(
        probe,
        gamma=gamma,
        last=last,
        omega=omega,
        prior=prior,
        evidence=evidence,
        opinion=opinion,
        psi=psi,
        psi_time=psi_time,
        clock=state.clock,
        rounds=state.rounds,
    )


def problem_from_mission(mission: Mission, *, time: float = 0.0) -> Problem:
    """Boxes as tasks (distance: the box's, else ``[allocation] distance``), robots free at
    ``time`` (with their hidden reliability, for the oracle only), the allocating robot,
    bid matrix and default window. Spec times are counted from the mission's start, so
    windows are shifted by ``time`` (the ledger's clock when the mission starts)."""
    default = mission.allocation.distance
    return Problem(
        tasks=tuple(
            Task(
                name=b.name,
                need=b.need,
                window=None if b.window is None else (time + b.window[0], time + b.window[1]),
                distance=default if b.distance is None else b.distance,
            )
            for b in mission.boxes
        ),
        robots=tuple(
            Robot(
                name=r.name,
                thrust=r.thrust,
                speed=r.speed,
                available=time,
                reliability=r.reliability,
            )
            for r in mission.robots
        ),
        allocator=mission.allocation.allocator,
        bids=mission.bids,
        window=mission.allocation.window,
        time=time,
    )
