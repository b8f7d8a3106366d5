"""Benchmark: pictures per wall-clock second of ``sim.render`` (target ≥ 20).

Scenario (a) (``specs/box_pushing.toml``, seed 0) recorded every 0.5 s of simulated
time, then drawn as PNG frames and as a GIF at most ``--frames`` pictures (default
300).  The figure's set-up (matplotlib's import and the background) is timed apart.
It prints figures; it never asserts.  Run: ``python bench/render.py [--frames N]``.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

# This script is bench/render.py: its folder would shadow the sim package.
_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]

from ltlkit.spec import load_mission  # noqa: E402

SPEC = Path(__file__).resolve().parent.parent / "specs" / "box_pushing.toml"
TARGET = 20.0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=300, help="pictures (default 300)")
    args = parser.parse_args()
    from sim import simulate
    from sim.render import Scene, render_frames, render_gif, select_frames

    start = time.perf_counter()
    result = simulate(load_mission(SPEC), seed=0, frame_interval=0.5)
    print(f"simulated {result.end_time:.1f} s in {time.perf_counter() - start:.2f} s wall, "
          f"{len(result.frames)} frames recorded")  # fmt: skip
    start = time.perf_counter()
    scene = Scene(result)
    print(f"set-up (matplotlib, background): {time.perf_counter() - start:.2f} s")
    frames = select_frames(result.frames, args.frames)
    start = time.perf_counter()
    for frame in frames:
        scene.draw(frame)
        scene.image()
    wall = time.perf_counter() - start
    mark = "yes" if len(frames) / wall >= TARGET else "no"
    print(f"draw: {len(frames)} pictures in {wall:.2f} s = {len(frames) / wall:.1f} per s "
          f"(>= {TARGET:.0f}: {mark})")  # fmt: skip
    with tempfile.TemporaryDirectory() as tmp:
        for label, write in (
            ("PNG frames", lambda: render_frames(result, Path(tmp) / "f", limit=args.frames)),
            ("GIF", lambda: render_gif(result, Path(tmp) / "run.gif", limit=args.frames)),
        ):
            start = time.perf_counter()
            write()
            wall = time.perf_counter() - start
            rate = len(frames) / wall
            mark = "yes" if rate >= TARGET else "no"
            print(f"{label}: {len(frames)} pictures in {wall:.2f} s = {rate:.1f} per s, "
                  f"set-up included (>= {TARGET:.0f}: {mark})")  # fmt: skip


if __name__ == "__main__":
    main()
