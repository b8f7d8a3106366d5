"""A :class:`~ltlkit.planning.values.Plan` as text for people and as JSON for tools.

The JSON shape is fixed (``docs/planning.md``, "Output"): ``{"robots": {name: plan or
null}, "reasons": {name: [...]}, ...}``, each plan with ``prefix``, ``suffix``,
``prefix_cost``, ``suffix_cost`` and ``cost``.
"""

from __future__ import annotations

import json

from ltlkit.planning.values import NoPlan, Plan, RobotPlan

__all__ = ["plan_text", "plan_json"]


def plan_json(plan: Plan) -> str:
    """The plan as indented JSON."""
    return json.dumps(plan.to_dict(), indent=2)


def _number(x: float) -> str:
    return f"{x:.2f}"


def _robot_text(p: RobotPlan, beta: float) -> list[str]:
    exact = "" if p.exact else " (least over the product's lassos; see docs/planning.md)"
    lines = [
        f"{p.robot}: cost {_number(p.cost)} = prefix {_number(p.prefix_cost)} + "
        f"{beta:g} × suffix {_number(p.suffix_cost)}{exact}",
        f"  prefix: {' → '.join(p.prefix)}  ({_number(p.prefix_time)} s at "
        f"{p.speed:g} m/s)",
        f"  suffix: ({' → '.join(p.suffix)})^ω  ({_number(p.suffix_time)} s a turn)",
    ]
    for e in p.events:
        wait = f", waits {_number(e.wait)} s" if e.wait > 0 else ""
        lines.append(f"    {_number(e.time):>9} s  {e.event} at {e.region}{wait}")
    return lines


def plan_text(plan: Plan) -> str:
    """One block per robot: costs, prefix, suffix, times (and events with their times)."""
    planned = sum(p.ok for p in plan.robots.values())
    head = (
        f"mission {plan.mission}: {planned} of {len(plan.robots)} robots planned "
        f"({plan.kind} tasks, suffix weight β = {plan.suffix_weight:g})"
    )
    lines = [head]
    for p in plan.robots.values():
        if isinstance(p, NoPlan):
            lines.append(f"{p.robot}: no plan")
            lines.extend(f"  - {reason}" for reason in p.reasons)
        else:
            lines.extend(_robot_text(p, plan.suffix_weight))
    lines.extend(f"note: {note}" for note in plan.notes)
    return "\n".join(lines)
