"""Benchmark: 100 robots, one global decomposable task, on a 1,000-region grid.

Every robot visits three of its own places in order (``F("Ri at a" & F("Ri at b" & F
"Ri at c"))``) and ten pairs of robots meet once each at a rendezvous (``F meetj``,
bound to both robots and a region by ``[[task.events]]``); all of it in one conjoined
formula over a 25 × 40 grid.  The mission is written as a spec file and planned by
``ltlkit plan`` in a subprocess, so the figures are those of the command (start-up,
reading, decomposition per group, planning, scheduling and the re-check against each
group's A_S): wall time and the subprocess's peak memory (targets 60 s and 2 GB).
Prints a table; never asserts.  Run: ``python bench/plan_team.py [--quick]``.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def mission_text(robots: int, pairs: int, rows: int = 25, columns: int = 40) -> str:
    """The spec: grid, robots with starts, the conjoined task and the rendezvous."""
    n = rows * columns
    names = [f"r{r}c{c}" for r in range(rows) for c in range(columns)]
    lines = ['name = "team-bench"', "[workspace.grid]", f"rows = {rows}", f"columns = {columns}"]
    conj = []
    for i in range(robots):
        a, b, c = (names[(37 * i + d) % n] for d in (0, 401, 777))
        conj.append(f'F("R{i} at {a}" & F("R{i} at {b}" & F "R{i} at {c}"))')
    events = []
    for j in range(pairs):
        conj.append(f'F "meet{j}"')
        events.append(
            f'[[task.events]]\nname = "meet{j}"\nrobots = ["R{2 * j}", "R{2 * j + 1}"]\n'
            f'region = "{names[(53 * j) % n]}"'
        )
    for i in range(robots):
        lines.append(f'[[robots]]\nname = "R{i}"\nstart = "{names[(7 * i) % n]}"')
    lines.append(f"[task]\nformula = '''{' & '.join(conj)}'''")
    lines.extend(events)
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="20 robots, 4 pairs")
    args = parser.parse_args()
    robots, pairs = (20, 4) if args.quick else (100, 10)
    exe = Path(sys.executable).parent / "ltlkit"
    with tempfile.TemporaryDirectory() as tmp:
        spec = Path(tmp) / "team.toml"
        spec.write_text(mission_text(robots, pairs))
        began = time.perf_counter()
        done = subprocess.run(
            [str(exe), "plan", str(spec), "--format", "json"], capture_output=True, text=True
        )
        seconds = time.perf_counter() - began
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    if done.returncode not in (0, 1):
        print(done.stderr)
        return
    plan = json.loads(done.stdout)
    planned = sum(p is not None for p in plan["robots"].values())
    checked = any("re-checked against A_S: accepted" in n for n in plan.get("notes", []))
    cost = sum(p["cost"] for p in plan["robots"].values() if p is not None)
    waits = sum(
        e["wait"] for p in plan["robots"].values() if p is not None for e in p.get("events", [])
    )
    print(f"{'robots':>6}  {'regions':>7}  {'rendezvous':>10}  {'planned':>7}  {'seconds':>7}  "
          f"{'peak MB':>7}  {'total cost':>10}  {'waits s':>7}  re-checked")
    print(f"{robots:>6}  {1000:>7}  {pairs:>10}  {planned:>7}  {seconds:>7.2f}  {peak:>7.0f}  "
          f"{cost:>10.1f}  {waits:>7.1f}  {checked}")


if __name__ == "__main__":
    main()
