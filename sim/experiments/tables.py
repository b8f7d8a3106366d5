"""Plain-text reports of comparisons: our figures beside the paper's, said plainly.

:func:`format_comparison` prints one table per comparison (per task count): runs,
our mean with its 95 % interval, the paper's statistic of our runs when it is the
trimmed mean, failures and reallocations per run, and the paper's figure where it
gives one; then one sentence per figure of the paper saying whether it lies inside
our interval ("consistent") or not ("differs", by how much), and whether the ranking
of the methods is the paper's.  :func:`comparison_dict` is the same as plain data.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

from reputation.text_table import format_table
from sim.experiments.comparison import Comparison, MethodRuns
from sim.experiments.paper import PAPER_NAMES
from sim.experiments.stats import Interval, relative_improvement, second_best

__all__ = ["format_comparison", "format_comparisons", "comparison_dict", "verdict"]


def _name(method: str) -> str:
    paper = PAPER_NAMES.get(method)
    return f"{method} ({paper})" if paper else method


def _num(x: float | None, digits: int = 2) -> str:
    return "-" if x is None or not math.isfinite(x) else f"{x:.{digits}f}"


def _pct(x: float) -> str:
    return f"{100 * x:+.2f} %"


def verdict(paper: float, ours: Interval, *, percent: bool = False) -> str:
    """``consistent`` if the paper's figure lies in our interval, else how we differ."""
    show = _pct if percent else (lambda v: f"{v:.2f} s")
    if paper in ours:
        return f"consistent: the paper's {show(paper)} lies inside our 95 % interval"
    side = "above" if paper > ours.high else "below"
    if percent:
        gap = f"{100 * (ours.value - paper):+.2f} points"
    else:
        gap = f"{ours.value - paper:+.2f} s, {100 * (ours.value / paper - 1):+.1f} %"
    return (
        f"DIFFERS: the paper's {show(paper)} lies {side} our 95 % interval (ours − paper = {gap})"
    )


def _row(c: Comparison, m: MethodRuns) -> list[str]:
    ci = m.interval if m.times else None
    row = [
        _name(m.method),
        str(len(m.times)) + (f" + {m.incomplete} DID NOT COMPLETE" if m.incomplete else ""),
        "DID NOT COMPLETE" if m.never_completed else _num(ci.value if ci else None),
        f"[{_num(ci.low)}, {_num(ci.high)}]" if ci else "-",
    ]
    if c.protocol == "trimmed":
        row.append(_num(m.trimmed))
    row += [_num(m.mean_of("failures"), 1), _num(m.mean_of("reallocations"), 1)]
    if any(r.deadlocks for mr in c.methods for r in mr.records):
        row.append(_num(m.mean_of("deadlocks"), 1))
    if c.paper_times:
        row.append(_num(c.paper_times.get(m.method)))
    if any(r.accepted is not None for r in m.records):
        row.append(f"{m.rejected}")
    return row


def format_comparison(c: Comparison) -> str:
    """The table and the plain sentences for one comparison."""
    first, last = c.seeds[0], c.seeds[-1]
    lines = [
        f"{c.title} ({c.mission}, {c.n_tasks} tasks): {len(c.seeds)} seeded runs per "
        f"method (seeds {first}-{last}, the same for every method)",
    ]
    head = ["method", "runs", "mean (s)", "95 % CI (s)"]
    if c.protocol == "trimmed":
        head.append("drop max+min (s)")
    head += ["failures/run", "realloc/run"]
    if any(r.deadlocks for m in c.methods for r in m.records):
        head.append("deadlocks broken/run")
    if c.paper_times:
        head.append(f"paper (s, {c.paper_runs or '?'} runs)")
    if any(r.accepted is not None for m in c.methods for r in m.records):
        head.append("rejected")
    lines += format_table(head, [_row(c, m) for m in c.methods]).splitlines()
    lines += [""] + _sentences(c)
    return "\n".join(lines)


def _sentences(c: Comparison) -> list[str]:
    out: list[str] = []
    for m in c.methods:
        if m.incomplete:
            out.append(
                f"{_name(m.method)}: {m.incomplete} of {len(m.records)} runs DID NOT COMPLETE "
                "(a task left undone or the time limit reached); the statistics leave them out"
            )
        paper = c.paper_times.get(m.method)
        if paper is not None and len(m.times) >= 2:
            out.append(
                f"{_name(m.method)}: ours {m.interval.format()} s; {verdict(paper, m.interval)}"
            )
    scores = {m.method: c.statistic(m.method) for m in c.methods}
    ranked = sorted((m for m, v in scores.items() if v is not None), key=lambda m: scores[m] or 0.0)
    if ranked:
        line = "ranking, fastest first: ours " + " < ".join(ranked)
        paper_ranked = sorted(
            (m for m in ranked if m in c.paper_times), key=lambda m: c.paper_times[m]
        )
        if len(paper_ranked) == len(ranked):
            same = paper_ranked == ranked
            line += f"; the paper's {' < '.join(paper_ranked)} ({'same' if same else 'DIFFERENT'})"
        out.append(line)
    imp = c.improvement
    if imp is not None:
        by = "drop max+min" if c.protocol == "trimmed" else "means"
        line = (
            f"{imp.method} over the second best ({_name(imp.versus)}): ours "
            f"{_pct(imp.protocol)} ({by}), 95 % CI [{_pct(imp.interval.low)}, "
            f"{_pct(imp.interval.high)}]"
        )
        if imp.interval.low <= 0.0 <= imp.interval.high:
            line += " (contains 0: no difference shown at 95 %)"
        implied = _paper_implied(c, imp.method)
        if c.paper_improvement is not None:
            line += f"; the paper {_pct(c.paper_improvement)}: "
            line += verdict(c.paper_improvement, imp.interval, percent=True)
        elif implied is not None:
            line += f"; the paper's times give {_pct(implied[1])} over {_name(implied[0])}: "
            line += verdict(implied[1], imp.interval, percent=True)
        elif c.protocol == "trimmed":
            line += "; the paper gives no figure for this N"
        out.append(line)
    rejected = sum(m.rejected for m in c.methods)
    if rejected:
        out.append(f"WARNING: the runtime monitor rejected {rejected} run(s)")
    return out


def _paper_implied(c: Comparison, method: str) -> tuple[str, float] | None:
    """The paper's own second best and the improvement its times give (§4.1)."""
    if method not in c.paper_times or len(c.paper_times) < 2:
        return None
    versus = second_best(c.paper_times, method)
    return versus, relative_improvement(c.paper_times[method], c.paper_times[versus])


def format_comparisons(comparisons: Iterable[Comparison]) -> str:
    return "\n\n".join(format_comparison(c) for c in comparisons)


def _finite(x: float) -> float | None:
    return x if math.isfinite(x) else None


def comparison_dict(c: Comparison) -> dict[str, Any]:
    """A JSON-ready summary (runs kept as records of plain numbers)."""
    imp = c.improvement
    return {
        "mission": c.mission,
        "title": c.title,
        "n_tasks": c.n_tasks,
        "seeds": list(c.seeds),
        "protocol": c.protocol,
        "methods": [
            {
                "method": m.method,
                "runs": len(m.records),
                "completed": len(m.times),
                "did_not_complete": m.incomplete,
                "mean": m.interval.value if m.times else None,
                "ci95": [m.interval.low, m.interval.high] if len(m.times) >= 2 else None,
                "trimmed_mean": m.trimmed,
                "paper": c.paper_times.get(m.method),
                "records": [
                    {
                        "seed": r.seed,
                        "completion_time": _finite(r.completion_time),
                        "successes": r.successes,
                        "failures": r.failures,
                        "reallocations": r.reallocations,
                        "deadlocks": r.deadlocks,
                        "accepted": r.accepted,
                    }
                    for r in m.records
                ],
            }
            for m in c.methods
        ],
        "improvement": None
        if imp is None
        else {
            "method": imp.method,
            "versus": imp.versus,
            "protocol": imp.protocol,
            "ci95": [imp.interval.low, imp.interval.high],
            "paper": c.paper_improvement,
        },
    }
