"""Pictures of a navigation run (matplotlib and Pillow, imported only here;
``docs/navigation.md``, "Options"): the regions as circles with their atoms, the moves
as grey lanes, each robot's plan in its colour (prefix solid, suffix dashed, as
:mod:`ltlkit.planning.drawing` draws it) and the robots at each frame, ringed in black
when they hold still and in red when broken down.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

from ltlkit.planning.values import Plan, RobotPlan
from ltlkit.planning.workspace import Workspace
from sim.navigation.result import Frame, NavigationResult

__all__ = ["render_frames", "render_gif", "select_frames"]


def select_frames(frames: Sequence[Frame], limit: int) -> list[Frame]:
    """At most ``limit`` frames, evenly spaced, the last one kept."""
    if len(frames) <= limit:
        return list(frames)
    step = (len(frames) - 1) / (limit - 1) if limit > 1 else 0
    return [frames[round(k * step)] for k in range(limit)] if limit > 1 else [frames[-1]]


def _images(result: NavigationResult, ws: Workspace, plan: Plan, limit: int) -> Iterator[Any]:
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.patches import Circle
    from PIL import Image

    xs = [r.position[0] for r in ws.regions]
    ys = [r.position[1] for r in ws.regions]
    width, height = max(xs) - min(xs) + 2, max(ys) - min(ys) + 2
    scale = 7.0 / max(width, height)
    fig = Figure(figsize=(max(3.0, width * scale), max(3.0, height * scale)), dpi=80)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ax.set_aspect("equal")
    ax.set_xlim(min(xs) - 1, max(xs) + 1)
    ax.set_ylim(min(ys) - 1, max(ys) + 1)
    for m in ws.moves:
        (x0, y0), (x1, y1) = ws.regions[m.src].position, ws.regions[m.dst].position
        ax.plot([x0, x1], [y0, y1], color="0.85", lw=0.8, zorder=1)
    labels = len(ws) <= 60
    for r in ws.regions:
        ax.add_patch(Circle(r.position, result.region_radius, fc="0.95" if not r.atoms else
                            "#e8f0d8", ec="0.6", lw=0.6, zorder=1))
        if labels and r.atoms:
            ax.annotate(",".join(sorted(r.atoms)), r.position, fontsize=6, ha="center",
                        va="center", zorder=2)
    colours = [f"C{k % 10}" for k in range(len(result.robots))]
    for k, run in enumerate(result.robots):
        p = plan.robots.get(run.name)
        if isinstance(p, RobotPlan):
            at = [ws.regions[ws.index[n]].position for n in p.prefix]
            ring = [ws.regions[ws.index[n]].position for n in (*p.suffix, p.suffix[0])]
            pre = [*at, ring[0]]
            ax.plot([x for x, _ in pre], [y for _, y in pre], color=colours[k], lw=1.5, zorder=2)
            ax.plot([x for x, _ in ring], [y for _, y in ring], color=colours[k], lw=1.5,
                    ls="--", zorder=2)
    discs = [Circle((0, 0), result.radius, fc=c, ec="k", lw=0.5, zorder=4) for c in colours]
    for disc in discs:
        ax.add_patch(disc)
    title = ax.set_title("", fontsize=8)
    for f in select_frames(result.frames, limit):
        for disc, pos, mode in zip(discs, f.positions, f.modes, strict=True):
            disc.center = pos
            disc.set_edgecolor("red" if mode == "repair" else "k")
            disc.set_linewidth(0.5 if mode == "drive" else 1.5)
        title.set_text(f"{result.mission}: t = {f.time:.1f} s")
        canvas.draw()
        rgba = canvas.buffer_rgba()
        yield Image.frombuffer("RGBA", canvas.get_width_height(), rgba, "raw", "RGBA", 0, 1)


def render_frames(result: NavigationResult, ws: Workspace, plan: Plan, folder: str | Path, *,
                  limit: int = 300) -> list[Path]:
    """One PNG per selected frame in ``folder``; their paths."""
    out = []
    for k, image in enumerate(_images(result, ws, plan, limit)):
        path = Path(folder) / f"frame{k:04d}.png"
        image.save(path)
        out.append(path)
    return out


def render_gif(result: NavigationResult, ws: Workspace, plan: Plan, path: str | Path, *,
               limit: int = 300, duration_ms: int = 100) -> None:
    """The selected frames as an animated GIF."""
    images = [im.convert("P") for im in _images(result, ws, plan, limit)]
    if not images:
        raise ValueError("no frames were recorded")
    images[0].save(path, save_all=True, append_images=images[1:], duration=duration_ms,
                   loop=0, format="GIF")
