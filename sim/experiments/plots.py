"""Bar charts of comparisons in the manner of the seed's Figs. 8 and 10-12.

Methods side by side, one bar each: our mean completion time with its 95 % interval
as an error bar.  Where the paper gives a method's time (Fig. 8, §4.1) a hatched
second bar stands beside ours; where the protocol is the paper's trimmed mean
(Figs. 10-12, §4.2) a diamond marks it on our bar, and the panel's caption gives the
improvement of the focus method over the second best, ours and the paper's.  Several
comparisons (task counts) are drawn as panels side by side.  Matplotlib's Agg canvas
is used directly; no pyplot, no global state.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ltlkit.errors import LtlkitError
from reputation.plot import save_figure
from sim.experiments.comparison import Comparison
from sim.experiments.paper import PAPER_NAMES

__all__ = ["plot_comparisons"]

_OURS = "#4878a8"
_PAPER = "#c8c8c8"


def _label(method: str) -> str:
    return PAPER_NAMES.get(method, method)


def _panel(ax: Any, c: Comparison) -> None:
    methods = [m for m in c.methods if m.times]
    x = np.arange(len(methods))
    has_paper = any(m.method in c.paper_times for m in methods)
    width = 0.38 if has_paper else 0.6
    means = [m.interval.value for m in methods]
    errors = np.array(
        [
            [m.interval.value - m.interval.low, m.interval.high - m.interval.value]
            if len(m.times) >= 2
            else [0.0, 0.0]
            for m in methods
        ]
    ).T.reshape(2, len(methods))
    offset = -width / 2 if has_paper else 0.0
    ax.bar(
        x + offset,
        means,
        width,
        yerr=errors,
        capsize=4,
        color=_OURS,
        label=f"ours: mean of {len(c.seeds)} runs, 95 % CI",
    )
    if has_paper:
        px = [i for i, m in enumerate(methods) if m.method in c.paper_times]
        ax.bar(
            np.array(px) + width / 2,
            [c.paper_times[methods[i].method] for i in px],
            width,
            color=_PAPER,
            hatch="//",
            edgecolor="#606060",
            label=f"paper ({c.paper_runs or '?'} runs)",
        )
    if c.protocol == "trimmed":
        tx = [i for i, m in enumerate(methods) if m.trimmed is not None]
        ax.plot(
            np.array(tx) + offset,
            [methods[i].trimmed for i in tx],
            "D",
            color="#d08020",
            label="ours, drop max + min (paper's protocol)",
        )
    ax.set_xticks(x, [_label(m.method) for m in methods], fontsize=8)
    ax.set_ylabel("completion time (s)")
    title = f"N = {c.n_tasks}" if c.protocol == "trimmed" else c.title
    imp = c.improvement
    if imp is not None and c.protocol == "trimmed":
        title += f"\n{imp.method} over {_label(imp.versus)}: ours {100 * imp.protocol:+.2f} %"
        paper = c.paper_improvement
        title += "\npaper: " + ("no figure" if paper is None else f"{100 * paper:+.2f} %")
    ax.set_title(title, fontsize=9)


def plot_comparisons(comparisons: Sequence[Comparison], path: str | Path) -> Path:
    """Write the chart of ``comparisons`` (one panel each) to ``path``; the format
    comes from the suffix (.png, .svg, .pdf)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    if not comparisons:
        raise LtlkitError("nothing to plot: no comparison")
    n = len(comparisons)
    fig = Figure(figsize=(max(6.4, 4.6 * n), 5.0))
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, n, squeeze=False)[0]
    for ax, c in zip(axes, comparisons, strict=True):
        _panel(ax, c)
    if n > 1:
        fig.suptitle(comparisons[0].title)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=8, frameon=False)
    fig.tight_layout(rect=(0.0, 0.06, 1.0, 1.0))
    return save_figure(fig, path, dpi=120)
