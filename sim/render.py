"""Pictures of a run for a person to look at: PNG frames and an animated GIF.

Draws the frames a run recorded (``simulate(..., frame_interval=...)``) on
matplotlib's Agg canvas (no pyplot, no global backend switch); docs/simulation.md,
"Pictures".  Each picture shows areas 1, 2, 3, the boxes (grey once delivered, in
area 3; grey where last seen once given up), the robots with their names, a line
from each robot to the box it works on (dotted while it travels, solid while it
docks and pushes), on each box being pushed the pushing thrust against the box's
need (green when it is more, red otherwise), a red cross on a robot that has broken
down, the clock, and the last events of the trace as a caption.

One figure is drawn once with everything that does not move (the background); each
frame restores it and draws only the artists that change (blitting), so a frame
costs a few milliseconds.  :func:`render_gif` writes the GIF straight from the
canvas, one shared palette, without writing PNG files.  The simulator never imports
this module.
"""

from __future__ import annotations

import bisect
import itertools
import math
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from ltlkit.errors import LtlkitError
from sim.executor.result import Frame, SimulationResult

if TYPE_CHECKING:
    from PIL.Image import Image

__all__ = ["render_frames", "render_gif", "select_frames", "Scene", "CAPTION_EVENTS"]

_AREA_COLOURS = ("#dbe9f6", "#f6ecd2", "#dcefd9")
_BOX, _DONE, _ROBOT = "#b5651d", "#9e9e9e", "#1f77b4"
_PUSH, _OK, _LINK = "#d62728", "#2ca02c", "#555555"
_MARKS = (_PUSH, _OK, _LINK, "#000000", "#ffffff")
#: How many of the last events the caption shows.
CAPTION_EVENTS = 3


def select_frames(frames: Sequence[Frame], limit: int) -> list[Frame]:
    """At most ``limit`` frames, evenly spaced, always keeping the last."""
    if limit < 1:
        raise LtlkitError("the number of frames must be at least 1")
    if len(frames) <= limit:
        return list(frames)
    step = (len(frames) - 1) / (limit - 1) if limit > 1 else 0
    picked = sorted({round(k * step) for k in range(limit)}) if limit > 1 else [len(frames) - 1]
    return [frames[k] for k in picked]


def _corners(x: float, y: float, angle: float, half: float) -> list[tuple[float, float]]:
    c, s = math.cos(angle), math.sin(angle)
    return [
        (x + c * dx - s * dy, y + s * dx + c * dy)
        for dx, dy in ((-half, -half), (half, -half), (half, half), (-half, half))
    ]


class Scene:
    """One reusable figure for the frames of ``result`` (see the module docs)."""

    def __init__(self, result: SimulationResult, *, dpi: int = 80) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.collections import LineCollection
        from matplotlib.figure import Figure
        from matplotlib.patches import Circle, Polygon, Rectangle

        self.result = result
        lay = result.layout
        x0, x1 = lay.area1.x0 - 0.3, lay.area3.x1 + 0.3
        y0, y1 = lay.area1.y0 - 0.3, lay.area1.y1 + 0.3
        width = 8.0
        height = max(3.5, min(12.0, width * (y1 - y0) / max(x1 - x0, 1e-9) + 1.0))
        fig = Figure(figsize=(width, height), dpi=dpi)
        self.canvas = FigureCanvasAgg(fig)  # Agg, without touching pyplot's global state
        ax = fig.add_axes((0.08, 0.16, 0.9, 0.76))
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(f"{result.mission}: {result.method}, seed {result.seed} (areas 1, 2, 3)")
        for k, (area, colour) in enumerate(
            zip((lay.area1, lay.area2, lay.area3), _AREA_COLOURS, strict=True), start=1
        ):
            ax.add_patch(
                Rectangle((area.x0, area.y0), area.x1 - area.x0, area.y1 - area.y0, color=colour)
            )
            ax.text((area.x0 + area.x1) / 2, area.y1, str(k), ha="center", va="bottom")
        self.fig, self.ax = fig, ax
        self.half = lay.box_size / 2
        self.box_names = [t.name for t in result.tasks]
        self.robot_names = [r.name for r in result.robots]
        label = max(6.0, min(8.0, 400 * lay.box_size))
        self.boxes = [
            Polygon(_corners(0, 0, 0, self.half), closed=True, color=_BOX, animated=True)
            for _ in self.box_names
        ]
        self.box_labels = [
            ax.text(0, 0, "", ha="center", va="center", fontsize=label, animated=True)
            for _ in self.box_names
        ]
        self.forces = [
            ax.text(0, 0, "", ha="center", va="bottom", fontsize=7, animated=True)
            for _ in self.box_names
        ]
        for patch in self.boxes:
            ax.add_patch(patch)
        r = lay.robot_radius
        self.robots = [Circle((0, 0), r, color=_ROBOT, animated=True) for _ in self.robot_names]
        for disc in self.robots:
            ax.add_patch(disc)
        self.robot_labels = [
            ax.text(0, 0, name, ha="center", fontsize=7, animated=True)
            for name in self.robot_names
        ]
        self.offset = r * 1.3
        self.pushing = LineCollection([], colors=_PUSH, linewidths=1.5, animated=True)
        self.going = LineCollection(
            [], colors=_LINK, linewidths=0.8, linestyles="dotted", animated=True
        )
        ax.add_collection(self.pushing)
        ax.add_collection(self.going)
        (self.crosses,) = ax.plot(
            [], [], "x", color=_PUSH, markersize=10, markeredgewidth=2.5, animated=True
        )
        self.clock = ax.text(
            0.01, 0.98, "", transform=ax.transAxes, ha="left", va="top", animated=True
        )
        self.caption = fig.text(0.02, 0.02, "", ha="left", va="bottom", fontsize=8, animated=True)
        self.times = [t for t, _ in result.trace]
        self.events = [e for _, e in result.trace]
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(fig.bbox)
        self.last: list[tuple[float, float, float] | None] = [None] * len(self.box_names)

    def _artists(self) -> Iterator[object]:
        yield from self.boxes
        yield from self.box_labels
        yield from self.forces
        yield self.going
        yield self.pushing
        yield from self.robots
        yield from self.robot_labels
        yield self.crosses
        yield self.clock

    def draw(self, frame: Frame) -> None:
        """Show ``frame`` (frames must come in time order: a box absent from a frame is
        drawn grey where the scene last saw it)."""
        result, lay, half = self.result, self.result.layout, self.half
        pushers: dict[int, list[int]] = {}
        travel, push = [], []
        for i, k, phase in frame.links:
            box = frame.boxes[k]
            if box is None:
                continue
            segment = [frame.robots[i], (box[0], box[1])]
            if phase == "travel":
                travel.append(segment)
            else:
                push.append(segment)
                pushers.setdefault(k, []).append(i)
        for k, box in enumerate(frame.boxes):
            patch, label, force = self.boxes[k], self.box_labels[k], self.forces[k]
            seen = box if box is not None else self.last[k]
            if box is not None:
                self.last[k] = box
            if seen is None:
                patch.set_visible(False)
                label.set_visible(False)
                force.set_visible(False)
                continue
            x, y, angle = seen
            done = result.tasks[k].delivered
            if box is None and done is not None and frame.time >= done:
                x, angle = max(x, lay.x3 + half), 0.0  # delivered: shown in area 3
            patch.set_xy(_corners(x, y, angle, half))
            patch.set_color(_DONE if box is None else _BOX)
            patch.set_visible(True)
            label.set_position((x, y))
            label.set_text(self.box_names[k])
            label.set_color("white")
            label.set_visible(True)
            team = pushers.get(k)
            if team and result.needs and result.thrusts:
                thrust = sum(result.thrusts[i] for i in team if i not in frame.broken)
                need = result.needs[k]
                force.set_text(f"{thrust:g} / {need:g} N")
                force.set_color(_OK if thrust > need else _PUSH)
                force.set_position((x, y + half * 1.2))
                force.set_visible(True)
            else:
                force.set_visible(False)
        for i, (x, y) in enumerate(frame.robots):
            self.robots[i].set_center((x, y))
            self.robot_labels[i].set_position((x, y + self.offset))
        self.pushing.set_segments(push)
        self.going.set_segments(travel)
        self.crosses.set_data(
            [frame.robots[i][0] for i in frame.broken], [frame.robots[i][1] for i in frame.broken]
        )
        self.clock.set_text(f"t = {frame.time:.1f} s")
        n = bisect.bisect_right(self.times, frame.time + 1e-9)
        recent = [
            f"{self.times[j]:.1f} s {self.events[j]}" for j in range(max(0, n - CAPTION_EVENTS), n)
        ]
        self.caption.set_text("last events: " + ("; ".join(recent) if recent else "none"))
        canvas = self.canvas
        canvas.restore_region(self.background)
        for artist in self._artists():
            self.ax.draw_artist(artist)  # type: ignore[arg-type]
        self.fig.draw_artist(self.caption)

    def image(self) -> Image:
        """The canvas as a PIL image (RGB)."""
        from PIL import Image as PILImage

        rgba = self.canvas.buffer_rgba()
        size = self.canvas.get_width_height()
        return PILImage.frombuffer("RGBA", size, rgba, "raw", "RGBA", 0, 1).convert("RGB")


def _images(result: SimulationResult, limit: int) -> Iterator[Image]:
    """The pictures of at most ``limit`` frames (every frame passes through the scene,
    so a box absent from a picture is drawn where any earlier frame last saw it)."""
    if not result.frames:
        raise LtlkitError("the run recorded no frames: simulate with frame_interval")
    chosen = {id(f) for f in select_frames(result.frames, limit)}
    scene = Scene(result)
    for frame in result.frames:
        if id(frame) in chosen:
            scene.draw(frame)
            yield scene.image()
        else:
            for k, box in enumerate(frame.boxes):
                if box is not None:
                    scene.last[k] = box


def render_frames(
    result: SimulationResult, directory: str | Path, *, limit: int = 300
) -> list[Path]:
    """Write at most ``limit`` frames as ``frame_0000.png``… into ``directory``."""
    out = Path(directory)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise LtlkitError(f"cannot create the frames folder: {exc}", file=str(out)) from None
    paths = []
    for n, image in enumerate(_images(result, limit)):
        path = out / f"frame_{n:04d}.png"
        try:
            image.save(path, compress_level=1)
        except OSError as exc:
            raise LtlkitError(f"cannot write a frame: {exc}", file=str(path)) from None
        paths.append(path)
    return paths


def render_gif(
    result: SimulationResult, path: str | Path, *, limit: int = 300, fps: float = 10.0
) -> Path:
    """Write the run as an animated GIF of at most ``limit`` frames, straight from the
    canvas (one palette, taken from the first picture, for every frame)."""
    from PIL import Image as PILImage
    from PIL import ImageDraw

    target = Path(path)
    pictures = _images(result, limit)
    first = next(pictures)
    swatch = first.copy()  # every colour a later frame may use gets into the palette
    draw = ImageDraw.Draw(swatch)
    for n, colour in enumerate((*_AREA_COLOURS, _BOX, _DONE, _ROBOT, *_MARKS)):
        draw.rectangle((n * 4, 0, n * 4 + 3, 3), fill=colour)
    palette = swatch.quantize(colors=96, dither=PILImage.Dither.NONE)
    frames = (
        p.quantize(palette=palette, dither=PILImage.Dither.NONE)
        for p in itertools.chain([first], pictures)
    )
    head = next(frames)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        head.save(
            target,
            format="GIF",
            save_all=True,
            append_images=frames,
            duration=max(1, round(1000 / fps)),
            loop=0,
        )
    except OSError as exc:
        raise LtlkitError(f"cannot write the GIF: {exc}", file=str(target)) from None
    return target
