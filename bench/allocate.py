"""Benchmark: allocation of 10,000 tasks to 1,000 robots (target: reputation, beta,
thompson, tail and clairvoyant under 1 s each), and the learning figure.

Timing: a seeded random fleet (thrust 1-6 N, speeds 0.2-1 m/s, hidden reliabilities
0.3-0.95, four groups, a random DRM and Ω) and random tasks (needs 0.5-5.5 N, about
1 % needing a coalition of two or more); a few rounds of outcomes are played into the
state so that γ, t_ij, Ψ and the beta evidence are not at their initial values; then
each method's ``allocate`` is timed (best of ``--repeat``, wall clock and this
process's CPU time, with the load average before and after: on a loaded machine the
CPU time is the nearer figure to a quiet one).

Learning (``reputation.learning``): 7 robots, reliabilities evenly spread over
[0.3, 0.95], equal priors, random single-robot outcomes, commanded by the allocating
robot (the highest Ω) or by a uniformly drawn one; Spearman's ρ between the hidden
reliabilities and Γ(c, ·) of the allocating robot c (the ranking allocation uses), the
mean Γ over raters, the beta E and the ideal estimator of the same outcomes (each
robot's posterior mean (s + 1)/(n + 2)), after 50, 100 and 300 outcomes, over
``--seeds`` seeds from ``--first-seed`` (the ``paper`` dynamics over the first
``--paper-seeds``): the median with a distribution-free 95 % interval and the share of
seeds with ρ ≥ 0.8 with its 95 % Wilson interval.  It prints tables; it never asserts.
Run: ``python bench/allocate.py [--robots N] [--tasks M] [--repeat R] [--seeds S]
[--first-seed F] [--paper-seeds P] [--no-timing]``.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np
from scipy.stats import binom, binomtest

from reputation.allocators import Problem, Robot, Task, make_allocator
from reputation.learning import learning_run
from reputation.state import ReputationState
from reputation.update import Outcome, observe_round

TIMED = (
    "thompson",
    "tail",
    "clairvoyant",
    "reputation",
    "beta",
    "reputation-paper",
    "oracle",
    "greedy",
    "sequence",
    "random",
)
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
    print(f"load average before: {_load()}")
    print(
        f"{'method':<18}{'seconds':>10}{'CPU s':>10}{'assigned':>10}{'coalitions':>12}"
        f"{'makespan s':>12}"
    )
    for method in TIMED:
        allocator = make_allocator(method, interval=30.0)
        best = cpu = float("inf")
        plan = None
        for _ in range(args.repeat):
            start, start_cpu = time.perf_counter(), time.process_time()
            plan = allocator.allocate(problem, state, seed=args.seed)
            best = min(best, time.perf_counter() - start)
            cpu = min(cpu, time.process_time() - start_cpu)
        assert plan is not None
        coalitions = sum(a.is_coalition for a in plan.assignments)
        print(
            f"{method:<18}{best:>10.3f}{cpu:>10.3f}{len(plan.assignments):>10}{coalitions:>12}"
            f"{plan.makespan:>12.1f}"
        )
    print(f"load average after: {_load()} ({os.cpu_count()} CPUs)")
    print("target: reputation, beta, thompson, tail and clairvoyant under 1 s each")
    print(
        "seconds: wall clock; CPU s: this process's CPU time, which other processes on the"
        " machine inflate less (compare with greedy's on the same run)"
    )


def _load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def learning(args: argparse.Namespace) -> None:
    n = args.seeds
    if n < 1:
        return
    seeds = range(args.first_seed, args.first_seed + n)
    alloc = [learning_run(s, "calibrated", CHECKPOINTS, commander="allocator") for s in seeds]
    uniform = [learning_run(s, "calibrated", CHECKPOINTS) for s in seeds]
    paper = [learning_run(s, "paper", CHECKPOINTS) for s in seeds[: args.paper_seeds]]
    series = {
        "Γ(c,·), c commands": [[r[k].row for r in alloc] for k in CHECKPOINTS],
        "mean Γ, c commands": [[r[k].gamma for r in alloc] for k in CHECKPOINTS],
        "Γ(c,·), uniform": [[r[k].row for r in uniform] for k in CHECKPOINTS],
        "mean Γ, uniform": [[r[k].gamma for r in uniform] for k in CHECKPOINTS],
        "Γ(c,·), paper, unif.": [[r[k].row for r in paper] for k in CHECKPOINTS],
        "beta E, c commands": [[r[k].beta for r in alloc] for k in CHECKPOINTS],
        "ideal, c commands": [[r[k].ideal for r in alloc] for k in CHECKPOINTS],
    }
    print(f"\nlearning: seeds {seeds.start}-{seeds.stop - 1}")
    medians, shares = [], []
    for name, columns in series.items():
        if not columns[0]:
            continue  # e.g. ``--paper-seeds 0``
        mid, share = [], []
        for values in columns:
            v = np.nan_to_num(np.array(values), nan=0.0)  # a constant ranking knows nothing
            lo, hi = median_interval(v)
            hits = int(np.sum(v >= 0.8))
            ci = binomtest(hits, len(v)).proportion_ci(0.95, method="wilson")
            mid.append(f"{np.median(v):.3f} [{lo:.3f}, {hi:.3f}]")
            share.append(f"{hits / len(v):.1%} [{ci.low:.1%}, {ci.high:.1%}]")
        medians.append(f"{name:<22}" + "".join(f"{c:>24}" for c in mid))
        shares.append(f"{name:<22}" + "".join(f"{c:>24}" for c in share))
    head = f"{'learner':<22}" + "".join(f"{f'after {k}':>24}" for k in CHECKPOINTS)
    print("median Spearman ρ [distribution-free 95 % interval]")
    print("\n".join([head, *medians]))
    print("share of seeds with ρ ≥ 0.8 [95 % Wilson interval]")
    print("\n".join([head, *shares]))
    print(
        "c: the allocating robot (highest Ω); 'c commands': it commands every outcome,"
        " 'uniform': a commander drawn per outcome; ideal: each robot's posterior mean of"
        " its own outcomes, each counted once"
    )


def median_interval(values: np.ndarray, confidence: float = 0.95) -> tuple[float, float]:
    """A distribution-free interval for the median: order statistics at the binomial
    quantiles of Bin(n, 1/2)."""
    v = np.sort(values)
    n = len(v)
    low = int(binom.ppf((1 - confidence) / 2, n, 0.5))
    high = n - low - 1
    return float(v[max(low - 1, 0)]), float(v[min(high + 1, n - 1)])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, default=1000)
    parser.add_argument("--tasks", type=int, default=10_000)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--seeds", type=int, default=1000, help="seeds of the learning figure")
    parser.add_argument("--paper-seeds", type=int, default=200, help="of them, for `paper`")
    parser.add_argument("--no-timing", dest="timing", action="store_false")
    parser.add_argument("--first-seed", type=int, default=0, help="first learning seed")
    args = parser.parse_args()
    if args.timing:
        timing(args)
    learning(args)


if __name__ == "__main__":
    main()
