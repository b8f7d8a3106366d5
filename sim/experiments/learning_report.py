"""Tables and learning curves of the experiment ``learning`` (:mod:`sim.experiments.learning`).

docs/simulation.md, "The learning experiment".  Text tables use
:func:`reputation.text_table.format_table`; the curves are drawn on matplotlib's Agg
canvas (no pyplot, no global state), one panel per measure, each method's mean over
runs with its 95 % interval as a band.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from ltlkit.errors import LtlkitError
from reputation.plot import save_figure
from reputation.text_table import format_table
from sim.experiments.learning import LAST_ROUNDS, LearningResult, MethodCurve
from sim.experiments.stats import Interval, mean_ci

__all__ = [
    "MEASURES",
    "RATIOS",
    "format_learning",
    "learning_dict",
    "plot_learning",
    "recommendation",
]

#: (attribute, title, digits) of the per-round measures.
MEASURES = (
    ("completion_time", "completion time, s", 0),
    ("failures", "failures", 1),
    ("success_rate", "success rate of attempts", 2),
    ("reallocations", "reallocations", 1),
    ("rho", "Spearman ρ(allocation's ranking, hidden reliability)", 2),
    ("rho_raters", "Spearman ρ(mean Γ over raters, hidden reliability)", 2),
)
#: The baselines of the final table's paired ratios.
RATIOS = ("greedy", "random", "clairvoyant", "oracle")


def _cell(i: Interval | None, digits: int) -> str:
    if i is None or math.isnan(i.value):
        return "-"
    if not math.isfinite(i.low):
        return f"{i.value:.{digits}f}"
    return i.format(digits)


def _last_ci(curve: MethodCurve, attribute: str) -> Interval | None:
    values = [v for v in curve.last(attribute) if math.isfinite(v)]
    return mean_ci(values) if values else None


def _round_table(result: LearningResult, attribute: str, digits: int) -> str:
    header = ["round", *(m.label for m in result.methods)]
    cols = [m.per_round(attribute) for m in result.methods]
    rows = [[str(r + 1), *(_cell(col[r], digits) for col in cols)] for r in range(result.rounds)]
    return format_table(header, rows)


def _final_table(result: LearningResult) -> str:
    last = min(LAST_ROUNDS, result.rounds)
    present = {m.label for m in result.methods}
    ratios = [b for b in RATIOS if b in present]
    header = [
        "method",
        "completion time, s",
        "failures",
        "success rate",
        "reallocations",
        "ρ",
        "ρ raters",
        *(f"time / {b}" for b in ratios),
        "incomplete",
    ]
    rows = []
    for m in result.methods:
        rows.append(
            [
                m.label,
                _cell(_last_ci(m, "completion_time"), 0),
                _cell(_last_ci(m, "failures"), 1),
                _cell(_last_ci(m, "success_rate"), 3),
                _cell(_last_ci(m, "reallocations"), 1),
                _cell(_last_ci(m, "rho"), 2),
                _cell(_last_ci(m, "rho_raters"), 2),
                *(_cell(result.ratio(m.label, b), 3) for b in ratios),
                str(m.incomplete),
            ]
        )
    return (
        f"Last {last} rounds (per run the mean over them; 95 % interval over runs; "
        "ratios paired by seed)\n" + format_table(header, rows) + "\n" + recommendation(result)
    )


def recommendation(result: LearningResult) -> str:
    """One sentence: the fastest method and the one with fewest failures over the
    last rounds, with their intervals (and the fastest's paired ratio to the next)."""
    timed: list[tuple[MethodCurve, Interval]] = []
    failed: list[tuple[MethodCurve, Interval]] = []
    for m in result.methods:
        t, f = _last_ci(m, "completion_time"), _last_ci(m, "failures")
        if t is not None and math.isfinite(t.value):
            timed.append((m, t))
        if f is not None:
            failed.append((m, f))
    if not timed or not failed:
        return f"On {result.mission} no method completed its last rounds."
    timed.sort(key=lambda x: x[1].value)
    fast, fast_ci = timed[0]
    text = f"On {result.mission} the fastest method is {fast.label} ({fast_ci.format(0)} s"
    if len(timed) > 1:
        second = timed[1][0].label
        text += f"; time / {second} {_cell(result.ratio(fast.label, second), 3)}"
    few, few_ci = min(failed, key=lambda x: x[1].value)
    return text + f"), and {few.label} has the fewest failures ({few_ci.format(1)} per round)."


def format_learning(result: LearningResult, *, per_round: bool = True) -> str:
    """The report: hidden reliabilities, per-round tables (with ``per_round``) and
    the final table over the last rounds."""
    rel = ", ".join(f"{name} {r:g}" for name, r in result.reliabilities)
    parts = [
        f"Experiment learning: {result.mission}, {result.rounds} rounds × "
        f"{len(result.seeds)} runs (seeds {result.seeds[0]}-{result.seeds[-1]}), "
        f"state carried over rounds; hidden reliabilities {rel}"
    ]
    if per_round:
        for attribute, title, digits in MEASURES:
            parts.append(f"{title} per round (mean, 95 % interval over runs)\n")
            parts[-1] += _round_table(result, attribute, digits)
    parts.append(_final_table(result))
    return "\n\n".join(parts) + "\n"


def _interval_dict(i: Interval | None) -> dict[str, float | None] | None:
    if i is None:
        return None

    def f(x: float) -> float | None:
        return x if math.isfinite(x) else None

    return {"mean": f(i.value), "low": f(i.low), "high": f(i.high), "n": i.n}


def learning_dict(result: LearningResult) -> dict[str, Any]:
    """The result as JSON-ready data: per method the per-round intervals, the
    last-rounds intervals and the ratios to oracle and greedy."""
    return {
        "experiment": "learning",
        "mission": result.mission,
        "recommendation": recommendation(result),
        "rounds": result.rounds,
        "seeds": list(result.seeds),
        "reliabilities": dict(result.reliabilities),
        "methods": [
            {
                "method": m.label,
                "per_round": {
                    a: [_interval_dict(i) for i in m.per_round(a)] for a, _, _ in MEASURES
                },
                "last_rounds": {a: _interval_dict(_last_ci(m, a)) for a, _, _ in MEASURES},
                **{f"time_over_{b}": _interval_dict(result.ratio(m.label, b)) for b in RATIOS},
                "incomplete_rounds": m.incomplete,
            }
            for m in result.methods
        ],
    }


def plot_learning(result: LearningResult, path: str | Path) -> Path:
    """Draw the learning curves (one panel per measure) to ``path`` (.png, .svg)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.ticker import MaxNLocator

    if not result.methods:
        raise LtlkitError("nothing to plot: no method")
    fig = Figure(figsize=(15.0, 8.5))
    FigureCanvasAgg(fig)
    axes = fig.subplots(2, 3).ravel()
    rounds = list(range(1, result.rounds + 1))
    for ax, (attribute, title, _) in zip(axes, MEASURES, strict=True):
        for k, m in enumerate(result.methods):
            cis = m.per_round(attribute)
            mean = [i.value for i in cis]
            low = [i.low if math.isfinite(i.low) else i.value for i in cis]
            high = [i.high if math.isfinite(i.high) else i.value for i in cis]
            style = "--" if "@paper" in m.label else "-"
            (line,) = ax.plot(rounds, mean, style, label=m.label, color=f"C{k % 10}", lw=1.4)
            ax.fill_between(rounds, low, high, color=line.get_color(), alpha=0.12, lw=0)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("round")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.grid(alpha=0.3)
    fig.suptitle(f"Experiment learning: {result.mission}, {len(result.seeds)} runs, 95 % intervals")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=5, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0.0, 0.07, 1.0, 0.97))
    return save_figure(fig, path, dpi=110)
