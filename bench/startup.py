"""Startup and throughput of the ``ltlkit`` command.

    python bench/startup.py [--runs 21] [--count 1000]

Prints the wall-time medians of ``python -c pass``, ``ltlkit --help`` and
``ltlkit translate a`` (each a fresh process, pinned to one core where the system
allows it), then the time of one ``ltlkit translate -F FILE`` process over
``--count`` seeded random formulas (size 15, 4 atoms: ``bench/randformulas.py``).
Targets: 0.25 s for the two commands, 5 s for the file.  When Spot's ``ltl2tgba``
is found (``--spot PATH``, else on ``PATH``), the two translate the file in turns,
``--turns`` times each, and the medians and their ratio are printed beside the
target of 1.5 × Spot's time (a rival measured on the same machine, never a
dependency).  The commands run with
bytecode caching on, as an installed package has it.  See ``docs/cli.md``.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def _one_core() -> list[str]:
    """``taskset -c N`` for one core this process may use, when taskset exists."""
    try:
        core = min(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return []
    from shutil import which

    return ["taskset", "-c", str(core)] if which("taskset") else []


def _cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


#: The children run with bytecode caching on, as an installed package has it: with
#: ``PYTHONDONTWRITEBYTECODE`` set, every start would compile every module again.
CHILD_ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def _wall(argv: list[str], runs: int) -> tuple[float, float]:
    """Median wall time and median CPU time (user + system) of ``runs`` processes."""
    walls, cpus = [], []
    for _ in range(runs):
        start, cpu = time.perf_counter(), _cpu()
        subprocess.run(
            argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True, env=CHILD_ENV
        )
        walls.append(time.perf_counter() - start)
        cpus.append(_cpu() - cpu)
    return statistics.median(walls), statistics.median(cpus)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=21, help="processes per command (default 21)")
    p.add_argument("--count", type=int, default=1000, help="formulas in the file (default 1000)")
    p.add_argument("--spot", default=None, help="Spot's ltl2tgba (default: the one on PATH)")
    p.add_argument("--turns", type=int, default=3, help="side-by-side runs each (default 3)")
    args = p.parse_args()
    report(args.runs, args.count, args.spot, args.turns)


def report(runs: int, count: int, spot: str | None = None, turns: int = 3) -> None:
    """Print the startup medians over ``runs`` processes and the throughput on ``count``
    formulas (also a section of ``bench/translate.py``), and beside Spot's when its
    ``ltl2tgba`` is found."""
    pin = _one_core()
    py = [*pin, sys.executable]
    cli = [*py, "-m", "ltlkit"]
    _wall([*cli, "translate", "a"], 1)  # warm the parser, bytecode and OS file caches
    if "PYTHONDONTWRITEBYTECODE" in os.environ:
        print("(PYTHONDONTWRITEBYTECODE is set here; the commands ran without it)")
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(
        f"startup, medians of {runs} runs{' on one core' if pin else ''} "
        f"(load average {load:.1f} on {os.cpu_count()} CPUs):"
    )
    rows = [
        ("python -c pass", [*py, "-c", "pass"]),
        ("ltlkit --help", [*cli, "--help"]),
        ("ltlkit translate a", [*cli, "translate", "a"]),
    ]
    for label, argv in rows:
        wall, cpu = _wall(argv, runs)
        print(f"  {label:<22} {wall:6.3f} s wall  {cpu:6.3f} s CPU")
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "random.ltl"
        with path.open("w", encoding="utf-8") as fh:
            subprocess.run(
                [sys.executable, str(HERE / "randformulas.py"), "--count", str(count)],
                stdout=fh,
                check=True,
            )
        ours = [*cli, "translate", "-F", str(path), "--stats", "%s"]
        wall, cpu = _wall(ours, 1)
        print(
            f"throughput: {count} random formulas (size 15, 4 atoms, seed 0) in one "
            f"process: {wall:.2f} s wall, {cpu:.2f} s CPU ({count / wall:.0f} formulas/s)"
        )
        _beside_spot(ours, path, spot, turns, pin)


def _beside_spot(ours: list[str], path: Path, spot: str | None, turns: int, pin: list[str]) -> None:
    """Time ``ours`` and Spot's ``ltl2tgba -F path`` in turns; print the CPU medians."""
    from shutil import which

    found = spot or which("ltl2tgba")
    if not found:
        print("side by side: no ltl2tgba found (--spot PATH); the target is read against "
              "the figure of the issue, 1.69 s for Spot 2.12")
        return
    theirs = [*pin, found, "-F", str(path), "--stats=%s"]
    version = subprocess.run([found, "--version"], capture_output=True, text=True, check=False)
    mine, spots = [], []
    for _ in range(turns):
        mine.append(_wall(ours, 1)[1])
        spots.append(_wall(theirs, 1)[1])
    a, b = statistics.median(mine), statistics.median(spots)
    label = (version.stdout.splitlines() or ["ltl2tgba"])[0]
    met = "met" if a <= 1.5 * b else "not met"
    runs_of = ", ".join(f"{x:.2f}" for x in mine), ", ".join(f"{x:.2f}" for x in spots)
    print(
        f"side by side ({turns} turns, CPU medians): ltlkit {a:.2f} s, {label} {b:.2f} s, "
        f"ratio {a / b:.2f} (target 1.5: {met}); ltlkit runs {runs_of[0]}, "
        f"Spot runs {runs_of[1]}"
    )


if __name__ == "__main__":
    main()
