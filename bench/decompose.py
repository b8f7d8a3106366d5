"""Benchmark: strong bisimulation on random event automata, and task decomposition.

Part 1 times :func:`ltlkit.automata.bisimulation_classes` on seeded random event
automata with m = 10³ … 10⁶ transitions (doubling steps), n = m/5 states, 10
events and half of the states marked (target: 10⁶ transitions under 10 s), in
1-2-5 steps, for the default engine (vectorised signature rounds, then Valmari)
and for Valmari's algorithm alone, and prints each time with its ratio to the
previous size beside the ratio of m·log n, so that the growth can be judged.  A second family, rings
(one marked state, n events deep), is the worst case for signature rounds.

Part 2 (:func:`bench_decomposition`) times :func:`ltlkit.decomposition.decompose`
on generated n-robot tasks for n = 2..10: the parallel composition of n small
random per-robot DFAs over private events and a few shared events.

Part 3 (:func:`bench_chain`) checks the chain-plus-permutation family under the
observer reading, each size in a fresh process so that its peak memory is its
own: n states, state q has ``next`` to q+1 (mod n) and ``jump`` to π(q) for a
seeded random permutation π, every tenth state marked, robot 1 owning ``next``
and robot 2 ``jump`` (the family with 2n transitions).  Hiding ``jump`` makes
the ε-graph the cycles of π, hiding ``next`` one cycle of n states: the
ε-closure projection of either robot has about n² transitions, which the checker
never lists (it works on ε-components).  Targets: 10⁴ states ≤ 30 s and ≤ 1 GB,
10⁵ states answered (result or a clean limit) within 4 GB.

It prints tables; it never asserts.  Run:
``python bench/decompose.py [--max-m M] [--seed S] [--no-valmari] [--robots N]
[--chain N1,N2,...]``.
"""

from __future__ import annotations

import argparse
import math
import random
import time
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.bisimulation import bisimulation_classes
from ltlkit.automata.compose import compose
from ltlkit.automata.lts import LTS
from ltlkit.errors import LtlkitError

if TYPE_CHECKING:
    import multiprocessing.connection

EVENTS = tuple(f"e{i}" for i in range(10))


def random_lts(m: int, seed: int) -> LTS:
    """m random transitions over n = m/5 states and 10 events, half of the states marked."""
    rng = np.random.default_rng(seed)
    n = max(2, m // 5)
    return LTS.from_arrays(
        EVENTS, n, [0], rng.random(n) < 0.5,
        rng.integers(0, n, m), rng.integers(0, len(EVENTS), m), rng.integers(0, n, m),
    )


def ring_lts(m: int, seed: int) -> LTS:
    """n = m/5 states on a ring, 5 events from each state to the next, one marked state:
    every state is its own class, found only after n/2 rounds of naive refinement."""
    del seed
    n = max(2, m // 5)
    q = np.repeat(np.arange(n), 5)
    marked = np.zeros(n, dtype=bool)
    marked[0] = True
    return LTS.from_arrays(EVENTS, n, [0], marked, q, np.tile(np.arange(5), n), (q + 1) % n)


def timed(fn: Callable[[], object]) -> tuple[float, object]:
    start = time.perf_counter()
    out = fn()
    return time.perf_counter() - start, out


def bench_bisimulation(max_m: int, seed: int, valmari_too: bool) -> None:
    sizes = [k * 10**d for d in range(3, 8) for k in (1, 2, 5) if k * 10**d <= max_m]
    for family, make in (("random", random_lts), ("ring", ring_lts)):
        print(f"\nbisimulation_classes, {family} event automata (seed {seed})")
        head = f"{'m':>9} {'n':>8} {'classes':>8} {'m log n x':>9} {'default s':>10} {'x':>6}"
        if valmari_too:
            head += f" {'Valmari s':>10} {'x':>6}"
        print(head)
        prev: tuple[float, float, float] | None = None
        for m in sizes:
            lts = make(m, seed)
            n = lts.num_states
            work = lts.num_transitions * math.log2(n)
            t_default, classes = timed(lambda lts=lts: bisimulation_classes(lts))
            t_valmari = 0.0
            agree = ""
            if valmari_too:
                t_valmari, other = timed(lambda lts=lts: bisimulation_classes(lts, max_rounds=0))
                agree = "" if other == classes else "  (the engines disagree!)"
            count = max(classes) + 1 if isinstance(classes, list) else 0
            grow = f"{work / prev[0]:9.2f}" if prev else f"{'':>9}"
            x_default = f"{t_default / prev[1]:6.2f}" if prev else f"{'':>6}"
            line = f"{lts.num_transitions:9d} {n:8d} {count:8d} {grow} {t_default:10.3f}"
            line += f" {x_default}"
            if valmari_too:
                x_valmari = f"{t_valmari / prev[2]:6.2f}" if prev else f"{'':>6}"
                line += f" {t_valmari:10.3f} {x_valmari}"
            print(line + agree, flush=True)
            prev = (work, t_default, t_valmari)


# Part 2: decomposition --------------------------------------------------------------


def robot_automaton(i: int, n: int, rng: random.Random) -> Automaton:
    """Robot i's random DFA: 2 states (home, away) over two private events and the
    shared events ``s{i-1}``, ``s{i}`` it has in common with its neighbours on a line.
    ``r{i}a`` toggles home/away; the other events are defined at random; home is marked."""
    events = [f"r{i}a", f"r{i}b"]
    if i > 0:
        events.append(f"s{i - 1}")
    if i < n - 1:
        events.append(f"s{i}")
    ab = Events(tuple(events))
    k = 2
    edges = [Edge(q, 1, (q + 1) % k) for q in range(k)]
    for q in range(k):
        for e in range(1, len(events)):
            if rng.random() < 0.7:
                edges.append(Edge(q, 1 << e, rng.randrange(k)))
    marks = (1, 0)
    return Automaton(alphabet=ab, num_states=k, initial=(0,), edges=tuple(edges),
                     state_marks=marks, semantics="finite",
                     state_names=tuple(f"R{i}.{q}" for q in range(k)))


def robot_task(n: int, seed: int) -> tuple[Automaton, list[list[str]]]:
    """A generated n-robot task A_S = R_1 ‖ … ‖ R_n and the robots' local event sets."""
    rng = random.Random(seed * 1000 + n)
    robots = [robot_automaton(i, n, rng) for i in range(n)]
    return compose(robots), [list(r.alphabet.names) for r in robots]


def bench_decomposition(max_robots: int, seed: int) -> None:
    """Time ``decompose`` on generated n-robot tasks (n = 2..max_robots)."""
    print("\ndecompose, generated n-robot tasks (composition of random per-robot DFAs)")
    try:
        from ltlkit.decomposition import decompose
    except ImportError:
        print("not available yet (ltlkit.decomposition is missing)")
        return
    print(f"{'robots':>6} {'states':>7} {'edges':>7} {'events':>6} {'seconds':>8}  verdict")
    for n in range(2, max_robots + 1):
        task, local = robot_task(n, seed)
        try:
            t, report = timed(lambda task=task, local=local: decompose(task, local))
        except LtlkitError as err:
            print(f"{n:6d} {task.num_states:7d} {len(task.edges):7d}  error: {err}")
            continue
        failed = [c.name for c in getattr(report, "conditions", ()) if not c.holds]
        verdict = "decomposable" if getattr(report, "decomposable", False) else "not decomposable"
        if failed:
            verdict += f" ({', '.join(failed)} fail)"
        print(f"{n:6d} {task.num_states:7d} {len(task.edges):7d} {len(task.alphabet.names):6d} "
              f"{t:8.3f}  {verdict}", flush=True)


# Part 3: the chain-plus-permutation family ---------------------------------------


def chain_task(n: int, seed: int) -> tuple[Automaton, list[list[str]]]:
    """The chain-plus-permutation task of n states and its two local event sets."""
    rng = random.Random(seed)
    perm = list(range(n))
    rng.shuffle(perm)
    edges = []
    for q in range(n):
        edges.append(Edge(q, 0b01, (q + 1) % n))
        edges.append(Edge(q, 0b10, perm[q]))
    marks = tuple(1 if q % 10 == 0 else 0 for q in range(n))
    task = Automaton(alphabet=Events(("next", "jump")), num_states=n, initial=(0,),
                     edges=tuple(edges), state_marks=marks, semantics="finite",
                     name=f"chain-{n}")
    return task, [["next"], ["jump"]]


def _chain_child(n: int, seed: int, out: multiprocessing.connection.Connection) -> None:
    import resource

    from ltlkit.decomposition import decompose

    task, local = chain_task(n, seed)
    start = time.perf_counter()
    try:
        report = decompose(task, local)
        verdict = "decomposable" if report.decomposable else "NOT decomposable"
        verdict += f"; nondeterministic reading {report.decomposable_nondeterministic}"
    except LtlkitError as err:
        verdict = f"limit: {err}"
    seconds = time.perf_counter() - start
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    out.send((seconds, peak_mb, verdict))


def bench_chain(sizes: list[int], seed: int) -> None:
    """Check chain-plus-permutation tasks of the given sizes, one process each."""
    import multiprocessing

    print("\ndecompose, chain plus permutation (observer reading; each size in its own process)")
    print(f"{'states':>8} {'seconds':>8} {'peak MB':>8}  verdict")
    ctx = multiprocessing.get_context("spawn")
    for n in sizes:
        here, there = ctx.Pipe(duplex=False)
        child = ctx.Process(target=_chain_child, args=(n, seed, there))
        child.start()
        seconds, peak, verdict = here.recv()
        child.join()
        print(f"{n:8d} {seconds:8.2f} {peak:8.0f}  {verdict}", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--max-m", type=int, default=1_000_000, help="largest transition count")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--no-valmari", action="store_true", help="skip the Valmari-only column")
    parser.add_argument("--robots", type=int, default=10, help="largest robot count")
    parser.add_argument("--chain", default="1000,10000,100000",
                        help="sizes of the chain-plus-permutation tasks (comma-separated)")
    args = parser.parse_args()
    bench_bisimulation(args.max_m, args.seed, not args.no_valmari)
    bench_decomposition(args.robots, args.seed)
    bench_chain([int(x) for x in args.chain.split(",") if x], args.seed)


if __name__ == "__main__":
    main()
