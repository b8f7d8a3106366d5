"""Benchmark: 100 robots executing their plans in the pymunk world (docs/navigation.md,
"Measured").

A 25 × 40 grid (1,000 regions, cells of 1 m); each robot has its own task over two
places of its own, a recurrence ``GF a_k & GF b_k`` (even k) or a sequence
``F(a_k & F b_k)`` (odd k), and starts at a third (``sim.navigation.examples.grid_fleet``).
The plans are made first (``ltlkit.planning.mission.plan``, worker processes), then
driven with failures off, ``--turns`` turns of each suffix, physics step ``--dt``.  The
figure is simulated seconds per wall second of the simulation (target ≥ 100× real time
on one core); the monitor's time is shown apart.  Prints a table; never asserts.
Run: ``python bench/navigation.py [--robots N] [--turns N] [--dt S] [--seeds N]``.
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from dataclasses import replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from ltlkit.planning.mission import plan  # noqa: E402
from ltlkit.spec import parse_mission  # noqa: E402
from reputation.report import format_table  # noqa: E402
from sim.navigation.examples import grid_fleet  # noqa: E402
from sim.navigation.executor import simulate_plan  # noqa: E402
from sim.navigation.monitor import monitor  # noqa: E402
from sim.navigation.settings import NavSettings  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", type=int, default=100)
    ap.add_argument("--turns", type=int, default=2)
    ap.add_argument("--dt", type=float, default=0.05)
    ap.add_argument("--seeds", type=int, default=1, help="missions (grids) to run")
    args = ap.parse_args()
    rows = []
    for seed in range(args.seeds):
        mission = parse_mission(grid_fleet(random.Random(seed), robots=args.robots))
        t0 = time.perf_counter()
        plans = plan(mission)
        planned = time.perf_counter() - t0
        settings = NavSettings(dt=args.dt, turns=args.turns)
        t1 = time.perf_counter()
        result = simulate_plan(mission, plans, settings, seed=seed)
        wall = time.perf_counter() - t1
        t2 = time.perf_counter()
        result = replace(result, verdict=monitor(mission, result))
        checked = time.perf_counter() - t2
        yields = sum(r.count("yield") for r in result.robots)
        rows.append([
            str(seed), str(args.robots), f"{planned:.1f}", f"{result.end_time:.1f}", f"{wall:.2f}",
            f"{result.end_time / wall:.0f}×", f"{result.steps:,}",
            f"{result.steps / wall:,.0f}", str(result.contacts), str(yields),
            f"{result.min_gap * 1000:+.0f}", "yes" if result.completed else "NO",
            str(result.accepted), f"{checked:.2f}",
        ])
    print(f"grid 25 × 40 (1,000 regions), dt {args.dt} s, {args.turns} turns, failures off")
    print(format_table(
        ["seed", "robots", "plan (s)", "simulated (s)", "wall (s)", "real time", "steps",
         "steps/s", "contacts", "yields", "closest (mm)", "completed", "accepted",
         "monitor (s)"], rows))


if __name__ == "__main__":
    main()
