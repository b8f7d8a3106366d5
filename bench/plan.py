"""Benchmark of the planner (``ltlkit/planning/``): prints tables, never asserts.

Sections (``--section NAME``, default all but ``pmas``):

- ``single``: one robot on large grids, ``GF a & GF b & G !c`` (a and b a few cells
  apart in one corner, ``c`` on 5 % of the cells), with the robot starting near them
  and at the far corner (so that the search must cross the whole product): the
  reachable product's size, the states the search settled, the time to build the
  grid and to plan (target: a product of 10^6 states planned in <= 10 s);
- ``cli``: ``ltlkit plan`` on a 20-region workspace, wall time including start-up
  (target <= 0.3 s), median of 7 runs;
- ``quality``: small random workspaces (5-20 regions in a 10 m square, a random
  spanning tree plus extra edges, Euclidean costs, free stays, atoms p1..p5 each with
  probability 0.3) and four tasks: ltlkit's cost against the usual method (Dijkstra to
  an accepting product state, then the cheapest cycle back, run on ltlkit's product),
  and against P_MAS_TG itself when ``bench/pmas_tg.py`` finds it (``PMAS_TG_DIR``,
  ``LTL2BA``); on the smallest ones also against the brute-force oracle of the tests;
- ``many``: 100 robots, each its own task, on a 1,000-region grid, in this process and
  on local worker processes;
- ``team``: 100 robots on a 1,000-region grid, one global decomposable task (every
  robot visits three of its own places in order, ten rendezvous pairs): time and peak
  memory (target <= 60 s, <= 2 GB).

Run: ``python bench/plan.py [--section single|cli|quality|many|team] [--quick]``.
"""

from __future__ import annotations

import argparse
import math
import os
import random
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from ltlkit.planning.product import Product, buchi_of  # noqa: E402
from ltlkit.planning.search import Frontier, forward  # noqa: E402
from ltlkit.planning.single import NoWalk, Walk, optimal_walk  # noqa: E402
from ltlkit.planning.workspace import Move, Region, Workspace  # noqa: E402
from ltlkit.planning.workspace_read import grid_workspace  # noqa: E402
from ltlkit.translation.translator import translate  # noqa: E402

TASKS = ("GF p1 & GF p2", "GF p5 & GF p1 & GF p4", "F(p1 & F p2)", "GF p3 & G !p4")


def _table(rows: list[list[str]], head: list[str]) -> None:
    widths = [max(len(str(x)) for x in col) for col in zip(head, *rows, strict=False)]
    print("  ".join(h.ljust(w) for h, w in zip(head, widths, strict=True)))
    for row in rows:
        print("  ".join(str(x).ljust(w) for x, w in zip(row, widths, strict=True)))
    print()


# ----------------------------------------------------------------------------- single


def _corner_grid(n: int, seed: int = 1) -> Workspace:
    rng = random.Random(seed)
    a, b = (n - 1, n - 1), (n - 1, n - 4)
    blocked_c = [
        (r, c)
        for r in range(n)
        for c in range(n)
        if rng.random() < 0.05 and (r, c) not in (a, b, (0, 0), (n - 3, n - 3))
    ]
    return grid_workspace(n, n, atoms={"a": [a], "b": [b], "c": blocked_c})


def _reachable(ws: Workspace, aut, start: int) -> int:  # type: ignore[no-untyped-def]
    product = Product(ws, buchi_of(aut), start)
    frontier = Frontier(product, [(x, 0.0) for x in product.initial])
    frontier.run()
    return len(frontier.dist)


def section_single(quick: bool) -> None:
    print("## one robot on a grid: GF a & GF b & G !c\n")
    aut = translate("GF a & GF b & G !c")
    rows = []
    for n in (100, 250) if quick else (250, 500, 710):
        t = time.perf_counter()
        ws = _corner_grid(n)
        ws.out  # noqa: B018 - the moves, built once
        build = time.perf_counter() - t
        reachable = _reachable(ws, aut, 0)
        for label, start in (("near", ws.index[f"r{n - 3}c{n - 3}"]), ("far", 0)):
            t = time.perf_counter()
            walk = optimal_walk(ws, aut, start)
            seconds = time.perf_counter() - t
            assert isinstance(walk, Walk)
            rows.append([
                f"{n} x {n}", label, f"{reachable:,}", f"{walk.product_states:,}",
                f"{build:.2f}", f"{seconds:.2f}", f"{walk.cost:g}", str(walk.exact),
            ])
    _table(rows, ["grid", "start", "product states", "settled", "build s", "plan s", "cost",
                  "exact"])


# -------------------------------------------------------------------------------- cli

TWENTY = """
name = "twenty"
[workspace]
{regions}
{edges}
[[robots]]
name = "R1"
start = "r0"
task = "GF p1 & GF p2"
"""


def _random_workspace(rng: random.Random, n: int) -> tuple[list, list]:  # type: ignore[type-arg]
    regions = [
        (f"r{i}", (round(rng.uniform(0, 10), 3), round(rng.uniform(0, 10), 3)),
         sorted(p for p in ("p1", "p2", "p3", "p4", "p5") if rng.random() < 0.3))
        for i in range(n)
    ]
    edges = {(rng.randrange(i), i) for i in range(1, n)}
    while len(edges) < n - 1 + n // 2:
        a, b = sorted(rng.sample(range(n), 2))
        edges.add((a, b))
    return regions, sorted(edges)


def _workspace(regions: list, edges: list, stay: bool = True) -> Workspace:  # type: ignore[type-arg]
    rs = tuple(Region(name, pos, frozenset(atoms)) for name, pos, atoms in regions)
    moves = tuple(
        Move(a, b, math.dist(rs[a].position, rs[b].position)) for a, b in edges
    )
    return Workspace(rs, moves, stay=stay)


def section_cli(quick: bool) -> None:
    print("## ltlkit plan on a 20-region workspace (wall time, start-up included)\n")
    rng = random.Random(3)
    while True:
        regions, edges = _random_workspace(rng, 20)
        atoms = {a for _, _, at in regions for a in at}
        if {"p1", "p2"} <= atoms:
            break
    text = TWENTY.format(
        regions="\n".join(
            f'[[workspace.regions]]\nname = "{n}"\nposition = [{x}, {y}]\natoms = {a!r}'.replace(
                "'", '"'
            )
            for n, (x, y), a in regions
        ),
        edges="\n".join(
            f'[[workspace.edges]]\nbetween = ["r{a}", "r{b}"]' for a, b in edges
        ),
    )
    exe = Path(sys.executable).parent / "ltlkit"
    with tempfile.TemporaryDirectory() as tmp:
        spec = Path(tmp) / "twenty.toml"
        spec.write_text(text)
        # Bytecode written and warm, as on a user's machine (some shells forbid writing it).
        env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        subprocess.run([str(exe), "plan", str(spec)], capture_output=True, env=env)
        times = []
        for _ in range(3 if quick else 7):
            t = time.perf_counter()
            done = subprocess.run(
                [str(exe), "plan", str(spec)], capture_output=True, text=True, env=env
            )
            times.append(time.perf_counter() - t)
            if done.returncode != 0:
                print(done.stdout, done.stderr)
                break
        t = time.perf_counter()
        subprocess.run([sys.executable, "-c", "pass"], check=True)
        bare = time.perf_counter() - t
    _table(
        [[f"{statistics.median(times):.3f}", f"{min(times):.3f}", f"{max(times):.3f}",
          f"{bare:.3f}"]],
        ["median s", "min s", "max s", "python -c pass s"],
    )


# ---------------------------------------------------------------------------- quality


def usual_method(ws: Workspace, aut, start: int, beta: float) -> float:  # type: ignore[no-untyped-def]
    """Dijkstra to every accepting product state a, then the cheapest cycle a ⇒ a:
    min d(init ⇒ a) + β · cycle(a) (P_MAS_TG's method, on ltlkit's product)."""
    product = Product(ws, buchi_of(aut), start)
    seeds = [(y, c) for x in product.initial for y, c, _ in product.successors(x)]
    d0 = Frontier(product, seeds)
    d0.run()
    best = math.inf
    for a in d0.sources:
        seeds3 = [(y, c, -1) for y, c in product.accepting_steps(a)]
        ahead, _ = forward(product, seeds3, target=a, slack=0.0)
        if a in ahead:
            best = min(best, d0.dist[a] + beta * ahead[a])
    return best


def section_quality(quick: bool) -> None:
    print("## plan cost on small random workspaces (β = 1)\n")
    try:
        sys.path.insert(0, str(ROOT / "bench"))
        from pmas_tg import plan_with_pmas_tg, unavailable_reason
        why = unavailable_reason()
    except ImportError as exc:  # pragma: no cover
        why = str(exc)
    from ltlkit.ltl.parser import parse
    from tests.plan_brute import least_lasso

    rng = random.Random(20261223)
    stats = {t: {"cases": 0, "usual dearer": 0, "usual worst": 1.0, "pmas dearer": 0,
                 "pmas worst": 1.0, "pmas cases": 0, "brute": 0, "brute equal": 0,
                 "ours s": 0.0}
             for t in TASKS}
    n_cases = 10 if quick else 30
    for _ in range(n_cases):
        n = rng.randint(5, 20)
        regions, edges = _random_workspace(rng, n)
        ws = _workspace(regions, edges)
        for task in TASKS:
            aut = translate(task)
            t = time.perf_counter()
            ours = optimal_walk(ws, aut, 0)
            s = stats[task]
            s["ours s"] += time.perf_counter() - t
            if isinstance(ours, NoWalk):
                continue
            s["cases"] += 1
            usual = usual_method(ws, aut, 0, 1.0)
            if usual > ours.cost + 1e-9:
                s["usual dearer"] += 1
                s["usual worst"] = max(s["usual worst"], usual / max(ours.cost, 1e-12))
            if why is None:
                got = plan_with_pmas_tg(
                    regions, [(f"r{a}", f"r{b}", math.dist(regions[a][1], regions[b][1]))
                              for a, b in edges], task, "r0", timeout=60.0,
                )
                if got is not None:
                    s["pmas cases"] += 1
                    if got[4] > ours.cost + 1e-9:
                        s["pmas dearer"] += 1
                        s["pmas worst"] = max(s["pmas worst"], got[4] / max(ours.cost, 1e-12))
            if n <= 6:
                least, _ = least_lasso(ws, parse(task), 0, 1.0, 6)
                s["brute"] += 1
                s["brute equal"] += math.isclose(least, ours.cost, abs_tol=1e-9)
    rows = []
    for task, s in stats.items():
        rows.append([
            task, str(s["cases"]), f"{s['usual dearer']}", f"{s['usual worst']:.2f}",
            f"{s['pmas dearer']} of {s['pmas cases']}" if why is None else "-",
            f"{s['pmas worst']:.2f}" if why is None else "-",
            f"{s['brute equal']} of {s['brute']}", f"{s['ours s'] / n_cases * 1000:.1f}",
        ])
    _table(rows, ["task", "plans", "usual dearer", "usual worst ratio", "P_MAS_TG dearer",
                  "P_MAS_TG worst", "= brute force", "ltlkit ms/case"])
    if why is not None:
        print(f"P_MAS_TG: {why}\n")


# ------------------------------------------------------------------------------- many


def section_many(quick: bool) -> None:
    from ltlkit.ltl.parser import parse
    from ltlkit.parallel import default_workers, run_many
    from ltlkit.planning.mission import RobotJob, plan_robot

    print("## many robots, each its own task, on a 25 x 40 grid\n")
    rng = random.Random(5)
    cells = [(r, c) for r in range(25) for c in range(40)]
    atoms = {f"p{k}": rng.sample(cells, 3) for k in range(1, 11)}
    ws = grid_workspace(25, 40, atoms=atoms)
    robots = 20 if quick else 100
    jobs = []
    for i in range(robots):
        x, y = rng.sample(range(1, 11), 2)
        task = parse(f"GF p{x} & GF p{y}" if i % 2 else f"F(p{x} & F p{y})")
        jobs.append(RobotJob(f"R{i}", ws, rng.randrange(len(ws)), task, 1.0, 1.0, 2_000_000))
    rows = []
    for workers in (1, default_workers(robots)):
        t = time.perf_counter()
        results = run_many(plan_robot, jobs, workers=workers, progress=False)
        rows.append([str(robots), str(workers), f"{time.perf_counter() - t:.2f}",
                     str(sum(r.ok for r in results))])
    _table(rows, ["robots", "workers", "seconds", "planned"])


# ------------------------------------------------------------------------------- team


def section_team(quick: bool) -> None:
    print("## 100 robots, one global task, 1,000-region grid\n")
    script = ROOT / "bench" / "plan_team.py"
    if not script.exists():
        print("bench/plan_team.py is missing\n")
        return
    args = [sys.executable, str(script)] + (["--quick"] if quick else [])
    done = subprocess.run(args, capture_output=True, text=True)
    print(done.stdout)
    if done.returncode:
        print(done.stderr)


SECTIONS = {
    "single": section_single,
    "cli": section_cli,
    "quality": section_quality,
    "many": section_many,
    "team": section_team,
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--section", choices=sorted(SECTIONS), action="append")
    parser.add_argument("--quick", action="store_true", help="smaller cases")
    args = parser.parse_args()
    print(f"machine: {os.cpu_count()} CPUs, load {os.getloadavg()[0]:.2f}\n")
    for name in args.section or list(SECTIONS):
        SECTIONS[name](args.quick)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak memory of this process: {peak:.0f} MB")


if __name__ == "__main__":
    main()
