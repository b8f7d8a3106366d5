"""Benchmark: 100 robots executing their plans in the pymunk world (docs/navigation.md,
"Measured").

A 25 × 40 grid (1,000 regions, cells of 1 m); each robot has its own task over two
places of its own, a recurrence ``GF a_k & GF b_k`` (even k) or a sequence
``F(a_k & F b_k)`` (odd k), and starts at a third (``sim.navigation.examples.grid_fleet``).
The plans are made first (``ltlkit.planning.mission.plan``, worker processes), then
driven with failures off, ``--turns`` turns of each suffix, physics step ``--dt``.  The
figure is simulated seconds per wall second of the simulation (target ≥ 100× real time
on one core); the monitor's time is shown apart.  Prints a table; never asserts.
Run: ``python bench/navigation.py [--robots N] [--turns N] [--dt S] [--seeds N]``;
``run(robots, turns, dt, seed)`` returns one row's figures as a dict (for a caller such
as ``bench/sim.py``).  ``--random N`` instead runs the guarantee of
``tests/test_navigation.py`` on N seeded random missions (``random_runs``).
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from ltlkit.planning.mission import plan  # noqa: E402
from ltlkit.spec import parse_mission  # noqa: E402
from reputation.text_table import format_table  # noqa: E402
from sim.navigation.examples import grid_fleet  # noqa: E402
from sim.navigation.executor import simulate_plan  # noqa: E402
from sim.navigation.monitor import monitor  # noqa: E402
from sim.navigation.settings import NavSettings  # noqa: E402


def run(robots: int = 100, turns: int = 2, dt: float = 0.05, seed: int = 0) -> dict[str, Any]:
    """One row: plan and drive the ``robots``-robot grid fleet of ``seed``; its figures
    (times in s, ``real_time`` simulated per wall second, ``closest_mm`` the closest
    approach of two discs, negative when they overlapped)."""
    mission = parse_mission(grid_fleet(random.Random(seed), robots=robots))
    t0 = time.perf_counter()
    plans = plan(mission)
    planned = time.perf_counter() - t0
    t1, c1 = time.perf_counter(), time.process_time()
    result = simulate_plan(mission, plans, NavSettings(dt=dt, turns=turns), seed=seed)
    wall, cpu = time.perf_counter() - t1, time.process_time() - c1
    t2 = time.perf_counter()
    result = replace(result, verdict=monitor(mission, result))
    checked = time.perf_counter() - t2
    return {
        "seed": seed, "robots": robots, "turns": turns, "dt": dt, "plan_s": planned,
        "simulated_s": result.end_time, "wall_s": wall, "real_time": result.end_time / wall,
        "cpu_s": cpu, "real_time_cpu": result.end_time / cpu,
        "steps": result.steps, "steps_per_s": result.steps / wall,
        "contacts": result.contacts, "yields": sum(r.count("yield") for r in result.robots),
        "closest_mm": result.min_gap * 1000, "completed": result.completed,
        "accepted": result.accepted, "monitor_s": checked,
    }


def random_runs(seeds: int = 200) -> dict[str, Any]:
    """The guarantee of tests/test_navigation.py on ``seeds`` seeded random planning
    missions (half over atoms, half global with a rendezvous; 2–5 robots; failures on):
    how many completed, were accepted, were rejected; failures, replans, closest mm."""
    from sim.navigation.cli import run_mission
    from sim.navigation.examples import random_global_mission, random_mission

    out = {"seeds": seeds, "completed": 0, "accepted": 0, "rejected": 0, "failures": 0,
           "replans": 0, "closest_mm": float("inf"), "not_completed": []}
    t0 = time.perf_counter()
    for seed in range(seeds):
        rng = random.Random(seed)
        text = random_mission(rng) if seed % 2 == 0 else random_global_mission(rng)
        _, result = run_mission(parse_mission(text), seed=seed, failures=True)
        out["failures"] += sum(r.count("breakdown") + r.count("blocked") for r in result.robots)
        out["replans"] += sum(r.count("replan") for r in result.robots)
        if result.completed:
            out["completed"] += 1
            out["accepted" if result.accepted else "rejected"] += 1
            out["closest_mm"] = min(out["closest_mm"], result.min_gap * 1000)
        else:
            out["not_completed"].append((seed, result.reason))
    out["wall_s"] = time.perf_counter() - t0
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", type=int, default=100)
    ap.add_argument("--turns", type=int, default=2)
    ap.add_argument("--dt", type=float, default=0.05)
    ap.add_argument("--seeds", type=int, default=1, help="missions (grids) to run")
    ap.add_argument("--random", type=int, default=0, metavar="N",
                    help="instead: the guarantee on N seeded random missions")
    args = ap.parse_args()
    if args.random:
        x = random_runs(args.random)
        print(f"{x['seeds']} random missions, failures on: {x['completed']} completed, "
              f"{x['accepted']} accepted, {x['rejected']} rejected; {x['failures']} "
              f"breakdowns and blocked lanes, {x['replans']} replans; closest approach "
              f"{x['closest_mm']:+.0f} mm; {x['wall_s']:.0f} s")
        for seed, reason in x["not_completed"]:
            print(f"  seed {seed}: DID NOT COMPLETE: {reason}")
        return
    rows = []
    for seed in range(args.seeds):
        x = run(args.robots, args.turns, args.dt, seed)
        rows.append([
            str(seed), str(args.robots), f"{x['plan_s']:.1f}", f"{x['simulated_s']:.1f}",
            f"{x['wall_s']:.2f}", f"{x['real_time']:.0f}×", f"{x['steps']:,}",
            f"{x['steps_per_s']:,.0f}", str(x["contacts"]), str(x["yields"]),
            f"{x['closest_mm']:+.0f}", "yes" if x["completed"] else "NO", str(x["accepted"]),
            f"{x['monitor_s']:.2f}",
        ])
    print(f"grid 25 × 40 (1,000 regions), dt {args.dt} s, {args.turns} turns, failures off")
    print(format_table(
        ["seed", "robots", "plan (s)", "simulated (s)", "wall (s)", "real time", "steps",
         "steps/s", "contacts", "yields", "closest (mm)", "completed", "accepted",
         "monitor (s)"], rows))


if __name__ == "__main__":
    main()
