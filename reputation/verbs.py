"""What the ``ltlkit allocate`` and ``ltlkit reputation`` verbs do, as library calls.

:func:`allocate_spec` loads a spec, reads its ledger (``--db`` or beside the spec,
if there is one), takes the stored state (or the spec's initial state, saved only
with ``create``), allocates and returns an :class:`AllocationReport`;
:func:`reputation_spec` returns the state for :func:`format_state`.  The
``format_*`` functions render plain-text tables.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ltlkit.spec import Mission, load_mission
from reputation.allocators import METHODS, Plan, make_allocator
from reputation.fleet import (
    merge_state,
    params_from_mission,
    problem_from_mission,
    state_from_mission,
)
from reputation.ledger import Ledger, default_ledger_path, ledger_exists
from reputation.queries import group_matrix
from reputation.ranking import Ranking
from reputation.state import ReputationState
from reputation.text_table import format_table

__all__ = [
    "AllocationReport",
    "allocate_spec",
    "reputation_spec",
    "format_plan",
    "format_state",
    "format_ranking",
    "hidden_reliabilities",
]


@dataclass(frozen=True)
class AllocationReport:
    mission: Mission
    plan: Plan
    ledger: Path | None
    time: float


def _state(
    mission: Mission, db: str | Path | None, spec: str | Path, create: bool = False
) -> tuple[ReputationState, Path | None]:
    """The ledger's state (brought up to the spec's fleet) and the ledger read, or the
    spec's initial state and None; only ``create`` writes a missing ledger."""
    params = params_from_mission(mission)
    path = Path(db) if db is not None else default_ledger_path(spec)
    if create:
        with Ledger(path) as ledger, ledger.round(params) as r:  # one atomic read (and write)
            if r.state is None:
                r.state = state_from_mission(mission, params)
                return r.state, path
            return merge_state(r.state, mission, params), path
    if db is None and not ledger_exists(path):
        return state_from_mission(mission, params), None
    with Ledger(path, read_only=True) as ledger:  # a named ledger that is missing: an error
        stored = ledger.load_state(params)
    if stored is None:
        return state_from_mission(mission, params), path
    return merge_state(stored, mission, params), path


def allocate_spec(
    spec: str | Path,
    method: str | None = None,
    *,
    db: str | Path | None = None,
    seed: int | None = None,
    create: bool = False,
) -> AllocationReport:
    """Allocate the boxes of the mission at ``spec`` with ``method`` (default: the
    spec's ``[allocation] method``) at the ledger's clock; writes no ledger unless
    ``create`` (then a missing one is created from the spec)."""
    mission = load_mission(spec)
    name = method or mission.allocation.method
    if name not in METHODS:
        key = "allocation.method"
        raise mission.spec_error(
            f"unknown allocation method '{name}'; choose one of {', '.join(METHODS)}", key
        )
    if name == "auction" and mission.bids is None:
        raise mission.spec_error("the auction needs a bid matrix: add 'bids' to the spec", "bids")
    state, path = _state(mission, db, spec, create)
    problem = problem_from_mission(mission, time=state.clock)
    allocator = make_allocator(name, interval=mission.allocation.interval)
    plan = allocator.allocate(
        problem, state, seed=seed if seed is not None else mission.allocation.seed
    )
    return AllocationReport(mission=mission, plan=plan, ledger=path, time=state.clock)


def reputation_spec(
    spec: str | Path, *, db: str | Path | None = None, create: bool = False
) -> ReputationState:
    """The reputation state of the mission at ``spec``: its ledger's, brought up to
    the spec's fleet, or the spec's initial state (written only with ``create``)."""
    mission = load_mission(spec)
    return _state(mission, db, spec, create)[0]


def hidden_reliabilities(mission: Mission, state: ReputationState) -> list[float] | None:
    """The spec's hidden reliabilities in state order, or ``None`` when the spec gives
    none (every robot at the default 1.0) or the ledger has robots the spec lacks."""
    given = {r.name: r.reliability for r in mission.robots}
    if all(v == 1.0 for v in given.values()) or not set(state.robots) <= set(given):
        return None
    return [given[name] for name in state.robots]


def format_ranking(ranking: Ranking, dynamics: str) -> str:
    """The learned ranking (mean Γ over raters) beside Ω, the beta E and, when the
    spec gives them, the hidden reliabilities and their rank."""
    header = ["rank", "robot", "mean Γ", "Ω", "beta E"]
    reliability = ranking.reliability
    if reliability is not None:
        header += ["reliability", "its rank"]
        by_reliability = sorted(range(len(reliability)), key=lambda k: -reliability[k])
        place = {k: pos for pos, k in enumerate(by_reliability, start=1)}
    rows = []
    for k, name in enumerate(ranking.robots):
        row = [str(k + 1), name, f"{ranking.standing[k]:.3f}", f"{ranking.omega[k]:.3f}"]
        row.append(f"{ranking.beta[k]:.3f}")
        if reliability is not None:
            row += [f"{reliability[k]:.2f}", str(place[k])]
        rows.append(row)
    title = f"learned ranking ({dynamics} dynamics; mean Γ over the other robots, eq. 6)"
    text = title + "\n" + format_table(header, rows, left=2)
    if ranking.rho is not None:
        text += f"\nSpearman ρ(mean Γ, hidden reliability) = {ranking.rho:.3f}"
    return text


def format_plan(plan: Plan) -> str:
    """The assignment table: task, robot or coalition, score, start (and end)."""
    rows = []
    for a in plan.assignments:
        team = "+".join(a.robots)
        if a.delegated_from is not None:
            team += f" (from {a.delegated_from})"
        score = "-" if a.score is None else f"{a.score:.4f}"
        rows.append([a.task, team, score, f"{a.start:.2f}", f"{a.end:.2f}"])
    for name in plan.unassigned:
        rows.append([name, "(no robot or coalition can move it)", "-", "-", "-"])
    table = format_table(["task", "robot or coalition", "score", "start", "end"], rows, left=2)
    return (
        f"{table}\nmethod {plan.method}: {len(plan.assignments)} assigned, "
        f"{len(plan.unassigned)} unassigned, expected makespan {plan.makespan:.2f} s"
    )


def _matrix(labels: Sequence[str], m: np.ndarray) -> str:
    rows = [[label, *(f"{x:.3f}" for x in row)] for label, row in zip(labels, m, strict=True)]
    return format_table(["", *labels], rows)


def format_state(state: ReputationState, t: float | None = None) -> str:
    """DRM (eq. 10), Ω (eq. 8) and Ψ at time t (eq. 9) as tables; t = the clock."""
    when = state.clock if t is None else t
    omega = format_table(
        ["robot", "group", "Ω"],
        [
            [r, g or "-", f"{o:.3f}"]
            for r, g, o in zip(state.robots, state.groups, state.omega, strict=True)
        ],
    )
    return "\n\n".join(
        [
            f"reputation state at t = {when:g} s after {state.rounds} rounds "
            f"({state.params.dynamics} dynamics)",
            "DRM (row rates column, eq. 10)\n" + _matrix(state.robots, state.drm),
            "individual reputation Ω (eq. 8)\n" + omega,
            f"group reputation Ψ at t = {when:g} s (eq. 9)\n"
            + _matrix(state.units, group_matrix(state, when)),
        ]
    )
