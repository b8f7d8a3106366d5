"""Benchmark: simulated seconds per wall-clock second of ``sim.simulate``.

Three missions: the paper's scenario (b) (``specs/seven_robots.toml``: seven robots,
14 boxes; target ≥ 1000× real time) and a generated one of 100 robots and 1,000
boxes (target ≥ 500×; seeded: thrust 3-6 N, speed 0.3-0.7 m/s, reliability 0.5-0.95 with the
initial reputation equal to it, one group, boxes needing 1-5 N moved 5-20 m, boxes
needing more than one robot's thrust left to coalitions), and 100 robots executing
their plans on a 1,000-region grid (``bench/navigation.py``'s fleet, target ≥ 100×).
Each method runs on a few
seeds; the figure is the simulated time the run covered (``end_time``: its completion,
or the time limit for a run that did not complete) divided by the wall time of the
call, and by the CPU time this process spent in it (the one-core figure when other
work shares the machine; the targets are checked on it, and said for wall time too).
The machine's CPU count and load average are printed before and after, so that a
wall figure below the CPU figure can be read.  Then the runs of (b) go through
``ltlkit.parallel.run_many`` with 1 and with K local workers, to show what the pool
gains.  It prints tables; it never asserts.
Run: ``python bench/sim.py [--runs R] [--robots N --boxes M] [--workers K]
[--sections b,large,nav,pool] [--digest]`` (``--sections large``: only the generated
mission; ``--digest``: the SHA-256 of each large run's result, to check that a change
to the simulator's speed left the run byte for byte the same).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from types import MappingProxyType

# This script is bench/sim.py: run as a file, its folder comes first on sys.path and
# would shadow the sim package.  Drop it (spawned workers inherit the fixed path).
_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]

import numpy as np  # noqa: E402

from ltlkit.parallel import default_workers, run_many  # noqa: E402
from ltlkit.spec import AllocationSpec, BoxSpec, Mission, RobotSpec, load_mission  # noqa: E402
from sim.experiments.paper import RunParams, run_one  # noqa: E402

SPECS = Path(__file__).resolve().parent.parent / "specs"
TARGET = 1000.0
TARGET_LARGE = 500.0
TARGET_NAV = 100.0


def navigation_row(robots: int, seed: int) -> str:
    """The navigation fleet's row, from ``bench/navigation.py``'s ``run``."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("bench_navigation", _HERE / "navigation.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    r = module.run(robots=robots, seed=seed)
    met = "yes" if r["real_time_cpu"] >= TARGET_NAV else f"no (< {TARGET_NAV:.0f}x)"
    label = f"{robots} robots, 1,000 regions"
    return (
        f"{label:<28} {'plans':<13} {1:>4} {r['simulated_s']:>10.1f} {r['wall_s']:>9.2f} "
        f"{r['real_time']:>9.0f}x {r['real_time_cpu']:>9.0f}x  {met} (completed "
        f"{r['completed']}, accepted {r['accepted']})"
    )


def large_mission(robots: int, boxes: int, seed: int) -> Mission:
    """The generated fleet and boxes (see the module docstring)."""
    rng = np.random.default_rng(seed)
    reliability = rng.uniform(0.5, 0.95, robots)
    fleet = tuple(
        RobotSpec(
            name=f"R{i + 1}",
            thrust=float(th),
            speed=float(sp),
            reliability=float(rel),
            reputation=float(rel),
            group="G",
        )
        for i, (th, sp, rel) in enumerate(
            zip(rng.uniform(3, 6, robots), rng.uniform(0.3, 0.7, robots), reliability, strict=True)
        )
    )
    work = tuple(
        BoxSpec(name=f"B{k + 1}", need=float(nd), distance=float(d))
        for k, (nd, d) in enumerate(
            zip(rng.uniform(1, 5, boxes), rng.uniform(5, 20, boxes), strict=True)
        )
    )
    return Mission(
        name=f"bench-{robots}-robots-{boxes}-boxes",
        robots=fleet,
        boxes=work,
        reputation=MappingProxyType({"m0": 0.6, "m1": 0.5}),
        allocation=AllocationSpec(interval=30.0, distance=10.0),
    )


def time_runs(
    mission: Mission, method: str, seeds: range, digests: list[str] | None = None
) -> tuple[float, float, float, int]:
    """Simulated seconds (up to where each run stopped: ``end_time``), wall seconds,
    CPU seconds of this process and the number of runs that did not complete, of
    ``method`` over ``seeds``; with ``digests``, each run's :func:`digest` is appended
    to it (outside the timing)."""
    from sim import simulate

    simulated = wall = cpu = 0.0
    incomplete = 0
    for seed in seeds:
        start, start_cpu = time.perf_counter(), time.process_time()
        result = simulate(mission, method=method, seed=seed)
        wall += time.perf_counter() - start
        cpu += time.process_time() - start_cpu
        simulated += float(result.end_time)
        incomplete += not result.completed
        if digests is not None:
            digests.append(digest(result))
    return simulated, wall, cpu, incomplete


def digest(result: object) -> str:
    """The SHA-256 of the run's whole result as ``repr`` spells it (the trace with its
    times, the attempts' records, the outcomes, the counts): equal digests, the same
    run byte for byte."""
    import hashlib

    return hashlib.sha256(repr(result).encode("utf-8")).hexdigest()


def row(
    name: str,
    method: str,
    runs: int,
    simulated: float,
    wall: float,
    cpu: float,
    incomplete: int,
    target: float = TARGET,
) -> str:
    """One line: the ratio to wall time, and to this process's CPU time (the figure
    for one core when other work shares the machine); the target is checked on CPU."""
    ratio = simulated / wall if wall > 0 else float("inf")
    per_cpu = simulated / cpu if cpu > 0 else float("inf")
    mark = f"yes (>= {target:.0f}x)" if per_cpu >= target else f"no (< {target:.0f}x)"
    mark += ", on wall too" if ratio >= target else ", not on wall"
    note = f"  ({incomplete} incomplete: time limit)" if incomplete else ""
    return (
        f"{name:<28} {method:<13} {runs:>4} {simulated / runs:>10.1f} {wall / runs:>9.3f} "
        f"{ratio:>9.0f}x {per_cpu:>9.0f}x  {mark}{note}"
    )


def machine(when: str) -> str:
    """The CPU count and the 1-, 5- and 15-minute load averages, labelled ``when``."""
    try:
        load = "/".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:  # pragma: no cover - not on every platform
        load = "unknown"
    return f"machine {when}: {os.cpu_count()} CPUs, load average {load}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5, help="seeds per method (default 5)")
    parser.add_argument("--robots", type=int, default=100)
    parser.add_argument("--boxes", type=int, default=1000)
    parser.add_argument("--large-runs", type=int, default=1, help="seeds per method, large")
    parser.add_argument(
        "--large-methods",
        default="sequence,reputation",
        help="methods on the large mission (default sequence,reputation)",
    )
    parser.add_argument("--workers", type=int, default=None, help="K for the pool (default CPUs)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--sections",
        default="b,large,nav,pool",
        help="what to time: b (scenario (b)), large (the generated mission), nav (100 "
        "robots executing their plans), pool (run_many on (b)); default all four",
    )
    parser.add_argument(
        "--digest",
        action="store_true",
        help="print the SHA-256 of each large run's result (trace, attempts, outcomes)",
    )
    args = parser.parse_args()
    sections = {x.strip() for x in args.sections.split(",") if x.strip()}

    import sim

    if not hasattr(sim, "simulate"):
        print(
            "sim.simulate is not available (the simulator core is not installed); nothing to time"
        )
        return

    print(machine("before"))
    print(f"{'mission':<28} {'method':<13} {'runs':>4} {'sim s/run':>10} {'wall s/run':>9} "
          f"{'sim/wall':>10} {'sim/cpu':>10}  target met (on CPU)")  # fmt: skip
    seven = load_mission(SPECS / "seven_robots.toml")
    seeds = range(args.seed, args.seed + args.runs)
    if "b" in sections:
        for method in ("sequence", "auction", "reputation"):
            timed = time_runs(seven, method, seeds)
            print(row("(b) seven robots, 14 boxes", method, args.runs, *timed))
    if "large" in sections:
        large = large_mission(args.robots, args.boxes, args.seed)
        large_seeds = range(args.seed, args.seed + args.large_runs)
        label = f"{args.robots} robots, {args.boxes} boxes"
        for method in [m.strip() for m in args.large_methods.split(",") if m.strip()]:
            digests: list[str] | None = [] if args.digest else None
            timed = time_runs(large, method, large_seeds, digests)
            print(row(label, method, args.large_runs, *timed, target=TARGET_LARGE))
            for seed, sha in zip(large_seeds, digests or [], strict=False):
                print(f"  digest {method} seed {seed}: sha256 {sha}")
    if "nav" in sections:
        print(navigation_row(args.robots, args.seed))
    print(machine("after"))
    if "pool" not in sections:
        return

    text = (SPECS / "seven_robots.toml").read_text(encoding="utf-8")
    params = [
        RunParams(spec_text=text, spec_file="seven_robots.toml", method=m, seed=s)
        for m in ("sequence", "auction", "reputation")
        for s in range(args.seed, args.seed + max(args.runs, 10))
    ]
    k = args.workers or default_workers(len(params))
    print(f"\nrun_many on (b): {len(params)} runs")
    print(f"{'workers':>8} {'wall s':>8} {'runs/s':>8} {'sim s per wall s':>17}")
    for workers in sorted({1, k}):
        start = time.perf_counter()
        records = run_many(run_one, params, workers=workers, progress=False)
        wall = time.perf_counter() - start
        simulated = sum(r.completion_time for r in records if r.completed)
        print(f"{workers:>8} {wall:>8.2f} {len(params) / wall:>8.1f} {simulated / wall:>17.0f}")
    print("(sim s per wall s of the pool: completed runs only)")


if __name__ == "__main__":
    main()
