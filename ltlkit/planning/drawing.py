"""A picture of a plan over its workspace (matplotlib, imported only here).

Regions are dots with their names and atoms, moves grey lines (arrows when
directed); each robot's plan is drawn in its own colour, the prefix solid and the
suffix dashed, with its start ringed.  Large workspaces (grids) drop the labels.
"""

from __future__ import annotations

from pathlib import Path

from ltlkit.planning.values import Plan, RobotPlan
from ltlkit.planning.workspace import Workspace

__all__ = ["draw_plan", "LABELS_UP_TO"]

#: Region names and atoms are written on workspaces of at most this many regions.
LABELS_UP_TO = 60


def draw_plan(workspace: Workspace, plan: Plan, path: str | Path, *, title: str = "") -> None:
    """Write the picture to ``path`` (the suffix chooses the format: .png, .svg, .pdf)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    xs = [r.position[0] for r in workspace.regions]
    ys = [r.position[1] for r in workspace.regions]
    width = max(xs) - min(xs) if xs else 1.0
    height = max(ys) - min(ys) if ys else 1.0
    scale = 8.0 / max(width, height, 1e-9)
    fig, ax = plt.subplots(figsize=(max(4.0, width * scale + 2), max(3.0, height * scale + 2)))
    for m in workspace.moves:
        (x0, y0), (x1, y1) = workspace.regions[m.src].position, workspace.regions[m.dst].position
        if m.directed:
            ax.annotate(
                "", xy=(x1, y1), xytext=(x0, y0),
                arrowprops={"arrowstyle": "->", "color": "0.75", "lw": 0.8},
            )
        else:
            ax.plot([x0, x1], [y0, y1], color="0.85", lw=0.8, zorder=1)
    ax.scatter(xs, ys, s=12 if len(workspace) > LABELS_UP_TO else 40, color="0.45", zorder=2)
    if len(workspace) <= LABELS_UP_TO:
        for r in workspace.regions:
            text = r.name + (f"\n{{{', '.join(sorted(r.atoms))}}}" if r.atoms else "")
            ax.annotate(text, r.position, textcoords="offset points", xytext=(5, 5), fontsize=7)
    else:
        atom_regions = [r for r in workspace.regions if r.atoms]
        ax.scatter(
            [r.position[0] for r in atom_regions], [r.position[1] for r in atom_regions],
            s=18, marker="s", color="tab:olive", zorder=2,
        )
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    handles = []
    index = workspace.index
    planned = [q for q in plan.robots.values() if isinstance(q, RobotPlan)]
    step = 0.012 * max(width, height, 1.0)  # robots on one lane are drawn side by side
    for k, p in enumerate(planned):
        colour = colours[k % len(colours)]
        shift = (k - (len(planned) - 1) / 2) * step if len(planned) <= 12 else 0.0
        _draw_robot(ax, workspace, p, colour, index, shift)
        handles.append(Line2D([], [], color=colour, label=f"{p.robot} (cost {p.cost:.4g})"))
    if handles:
        handles.append(Line2D([], [], color="0.3", label="prefix"))
        handles.append(Line2D([], [], color="0.3", ls="--", label="suffix (repeated)"))
        ax.legend(handles=handles, fontsize=7, loc="best")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(title or f"plan of {plan.mission}", fontsize=9)
    fig.tight_layout()
    fig.savefig(str(path))
    plt.close(fig)


def _draw_robot(  # type: ignore[no-untyped-def]
    ax, workspace: Workspace, p: RobotPlan, colour: str, index, shift: float
) -> None:
    """One robot's prefix (solid) and suffix (dashed), moved by ``shift`` along both axes."""

    def at(name: str) -> tuple[float, float]:
        x, y = workspace.regions[index[name]].position
        return x + shift, y + shift

    pos = [at(name) for name in p.prefix]
    ring = [at(name) for name in (*p.suffix, p.suffix[0])]
    prefix = [*pos, ring[0]]
    ax.plot([x for x, _ in prefix], [y for _, y in prefix], color=colour, lw=2.0, zorder=3)
    ax.plot([x for x, _ in ring], [y for _, y in ring], color=colour, lw=2.0, ls="--", zorder=3)
    ax.scatter([pos[0][0]], [pos[0][1]], s=120, facecolors="none", edgecolors=colour, zorder=4)
