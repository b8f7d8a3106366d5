"""Benchmark: allocation of 10,000 tasks to 1,000 robots (target: reputation and beta
under 1 s each), and the learning figure.

Timing: a seeded random fleet (thrust 1-6 N, speeds 0.2-1 m/s, hidden reliabilities
0.3-0.95, four groups, a random DRM and Ω) and random tasks (needs 0.5-5.5 N, about
1 % needing a coalition of two or more); a few rounds of outcomes are played into the
state so that γ, t_ij, Ψ and the beta evidence are not at their initial values; then
each method's ``allocate`` is timed (best of ``--repeat``).

Learning (``reputation.learning``): 7 robots, reliabilities evenly spread over
[0.3, 0.95], equal priors, random single-robot outcomes; the median Spearman ρ between
the hidden reliabilities and the mean Γ over raters (both dynamics) or the beta E,
after 50, 100 and 300 outcomes, over ``--seeds`` seeds, and the share of seeds with
ρ ≥ 0.8.  It prints tables; it never asserts.
Run: ``python bench/allocate.py [--robots N] [--tasks M] [--repeat R] [--seeds S]``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from reputation.allocators import Problem, Robot, Task, make_allocator
from reputation.learning import learning_run
from reputation.state import ReputationState
from reputation.update import Outcome, observe_round

TIMED = ("reputation", "beta", "reputation-paper", "oracle", "greedy", "sequence", "random")
CHECKPOINTS = (50, 100, 300)


def build(robots: int, tasks: int, seed: int) -> tuple[Problem, ReputationState]:
    rng = np.random.default_rng(seed)
    names = [f"R{i}" for i in range(robots)]
    fleet = tuple(
        Robot(name=n, thrust=float(th), speed=float(sp), reliability=float(rel))
        for n, th, sp, rel in zip(
            names,
            rng.uniform(1, 6, robots),
            rng.uniform(0.2, 1, robots),
            rng.uniform(0.3, 0.95, robots),
            strict=True,
        )
    )
    needs = rng.uniform(0.5, 5.5, tasks)
    heavy = rng.random(tasks) < 0.01
    needs[heavy] = rng.uniform(6.5, 10.0, heavy.sum())
    work = tuple(
        Task(name=f"T{k}", need=float(nd), distance=float(d))
        for k, (nd, d) in enumerate(zip(needs, rng.uniform(1, 20, tasks), strict=True))
    )
    drm = rng.uniform(0.3, 1.0, (robots, robots))
    np.fill_diagonal(drm, 1.0)
    state = ReputationState.initial(
        names,
        groups=[f"G{g}" for g in rng.integers(0, 4, robots)],
        omega=rng.uniform(0.3, 0.9, robots),
        drm=drm,
    )
    for r in range(5):  # some history: 200 outcomes per round
        pairs = rng.integers(0, robots, (200, 2))
        outcomes = [
            Outcome(names[a], names[b], bool(ok))
            for (a, b), ok in zip(pairs, rng.random(200) < 0.8, strict=True)
            if a != b
        ]
        state = observe_round(state, outcomes, 10.0 * (r + 1))
    return Problem(tasks=work, robots=fleet, time=state.clock), state


def timing(args: argparse.Namespace) -> None:
    t0 = time.perf_counter()
    problem, state = build(args.robots, args.tasks, args.seed)
    setup = time.perf_counter() - t0
    print(f"{args.tasks} tasks, {args.robots} robots (setup {setup:.2f} s, best of {args.repeat})")
    print(f"{'method':<18}{'seconds':>10}{'assigned':>10}{'coalitions':>12}{'makespan s':>12}")
    for method in TIMED:
        allocator = make_allocator(method, interval=30.0)
        best = float("inf")
        plan = None
        for _ in range(args.repeat):
            start = time.perf_counter()
            plan = allocator.allocate(problem, state, seed=args.seed)
            best = min(best, time.perf_counter() - start)
        assert plan is not None
        coalitions = sum(a.is_coalition for a in plan.assignments)
        print(
            f"{method:<18}{best:>10.3f}{len(plan.assignments):>10}{coalitions:>12}"
            f"{plan.makespan:>12.1f}"
        )
    print("target: reputation and beta under 1 s each")


def learning(args: argparse.Namespace) -> None:
    runs = {d: [learning_run(s, d, CHECKPOINTS) for s in range(args.seeds)] for d in DYN}
    series = {
        "Γ, calibrated": [[r[k][0] for r in runs["calibrated"]] for k in CHECKPOINTS],
        "Γ, paper": [[r[k][0] for r in runs["paper"]] for k in CHECKPOINTS],
        "beta E": [[r[k][1] for r in runs["calibrated"]] for k in CHECKPOINTS],
    }
    print(f"\nlearning: median Spearman ρ over {args.seeds} seeds (share of seeds with ρ ≥ 0.8)")
    print(f"{'learner':<16}" + "".join(f"{f'after {k}':>18}" for k in CHECKPOINTS))
    for name, columns in series.items():
        cells = []
        for values in columns:
            v = np.nan_to_num(np.array(values), nan=0.0)  # a constant ranking knows nothing
            cells.append(f"{np.median(v):.3f} ({np.mean(v >= 0.8):4.0%})")
        print(f"{name:<16}" + "".join(f"{c:>18}" for c in cells))


DYN = ("calibrated", "paper")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, default=1000)
    parser.add_argument("--tasks", type=int, default=10_000)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--seeds", type=int, default=100, help="seeds of the learning figure")
    args = parser.parse_args()
    timing(args)
    learning(args)


if __name__ == "__main__":
    main()
