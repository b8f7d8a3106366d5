"""Startup and throughput of the ``ltlkit`` command (issue 8, points 2 and 3).

    python bench/startup.py [--runs 21] [--count 1000]

Prints the wall-time medians of ``python -c pass``, ``ltlkit --help`` and
``ltlkit translate a`` (each a fresh process, pinned to one core where the system
allows it), then the time of one ``ltlkit translate -F FILE`` process over
``--count`` seeded random formulas (size 15, 4 atoms: ``bench/randformulas.py``).
Targets: 0.25 s for the two commands, 5 s for the file.  See ``docs/cli.md``.
"""

from __future__ import annotations

import argparse
import os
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


def _wall(argv: list[str], runs: int) -> float:
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=21, help="processes per command (default 21)")
    p.add_argument("--count", type=int, default=1000, help="formulas in the file (default 1000)")
    args = p.parse_args()
    pin = _one_core()
    py = [*pin, sys.executable]
    cli = [*py, "-m", "ltlkit"]
    _wall([*cli, "translate", "a"], 1)  # warm the parser cache and the OS file cache
    print(f"startup, wall median of {args.runs} runs{' on one core' if pin else ''}:")
    rows = [
        ("python -c pass", [*py, "-c", "pass"]),
        ("ltlkit --help", [*cli, "--help"]),
        ("ltlkit translate a", [*cli, "translate", "a"]),
    ]
    for label, argv in rows:
        print(f"  {label:<22} {_wall(argv, args.runs):6.3f} s")
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "random.ltl"
        with path.open("w", encoding="utf-8") as fh:
            subprocess.run(
                [sys.executable, str(HERE / "randformulas.py"), "--count", str(args.count)],
                stdout=fh,
                check=True,
            )
        start = time.perf_counter()
        subprocess.run(
            [*cli, "translate", "-F", str(path), "--stats", "%s"],
            stdout=subprocess.DEVNULL,
            check=True,
        )
        wall = time.perf_counter() - start
    print(
        f"throughput: {args.count} random formulas (size 15, 4 atoms, seed 0) in one "
        f"process: {wall:.2f} s ({args.count / wall:.0f} formulas/s)"
    )


if __name__ == "__main__":
    main()
