"""Characteristic 2's attenuation curves, drawn with matplotlib's Agg canvas.

The figure shows γ(t) of eq. 11 without outcomes for k = 0.1, 0.2, 0.3, 0.4 with
k3 and k0 from the parameters (the paper: k3 = 0.5, k0·γ(t0) = 1); k = 0.2 is the
"natural attenuation curve".  No global matplotlib state is touched (no pyplot).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ltlkit.errors import LtlkitError
from reputation.calibration import attenuation_curve
from reputation.params import ReputationParams

__all__ = ["plot_attenuation", "save_figure", "CHARACTERISTIC_2_KS"]

CHARACTERISTIC_2_KS = (0.1, 0.2, 0.3, 0.4)


def plot_attenuation(
    path: str | Path,
    params: ReputationParams | None = None,
    ks: Sequence[float] = CHARACTERISTIC_2_KS,
    horizon: float = 40.0,
) -> Path:
    """Write the curves to ``path`` (format from its suffix, e.g. .png, .svg, .pdf)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    p = params or ReputationParams()
    t = np.linspace(0.0, horizon, 400)
    fig = Figure(figsize=(6.4, 4.0))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    for k in ks:
        label = f"k = {k:g}" + (" (natural)" if k == 0.2 else "")
        ax.plot(t, attenuation_curve(t, k, k3=p.k3, k0=p.k0), label=label)
    ax.axhline(max(p.k0 - p.k3, 0.0), color="grey", lw=0.8, ls="--", label="k0 − k3")
    ax.set_xlabel("time since the last collaboration t − t_ab (s)")
    ax.set_ylabel("time calibration γ")
    ax.set_title(f"Attenuation curves (eq. 11, k3 = {p.k3:g}, k0 = {p.k0:g})")
    ax.set_ylim(0.0, 1.05)
    ax.legend()
    fig.tight_layout()
    return save_figure(fig, path)


def save_figure(fig: Any, path: str | Path, *, dpi: float | None = None) -> Path:
    """Write a matplotlib figure to ``path`` (its folder made if missing; the format
    from the suffix); a write that fails is an :class:`LtlkitError` naming the file."""
    out = Path(path)
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(out, dpi=dpi if dpi is not None else "figure")
    except (OSError, ValueError) as exc:
        raise LtlkitError(f"cannot write the plot: {exc}", file=str(out)) from exc
    return out
