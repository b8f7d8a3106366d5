"""The fuzz suite's inputs at scale, tallied per input kind.

    python bench/fuzz.py [--examples 2000] [--kinds formula,hoa,toml,json,simulate] [--seed 0]

For each kind (see ``tests/fuzz/inputs.py``) hypothesis generates ``--examples``
inputs; each runs through the kind's commands in this process.  Printed per kind:
the cases (command runs), clean errors (exit 2 with a message naming the culprit),
results (exit 0 or 1), crashes (anything else, which must be 0) and the slowest
case by CPU time (wall time beside it: on a shared machine it also counts waiting).
The first crashes are listed with their command lines.  See ``docs/cli.md``.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from hypothesis import HealthCheck, given, seed, settings  # noqa: E402

from tests.fuzz.inputs import KINDS, Kind, run_kind  # noqa: E402


@dataclass
class Tally:
    cases: int = 0
    errors: int = 0
    results: int = 0
    crashes: list[str] = field(default_factory=list)
    slowest: tuple[float, float, str] = (0.0, 0.0, "")


def _fuzz(kind: Kind, examples: int, start: int) -> Tally:
    tally = Tally()

    @seed(start)
    @settings(
        max_examples=examples, deadline=None, database=None, suppress_health_check=list(HealthCheck)
    )
    @given(text=kind.strategy)
    def run(text: str) -> None:
        with tempfile.TemporaryDirectory() as folder:
            for argv, outcome, broken in run_kind(kind, text, Path(folder)):
                tally.cases += 1
                if outcome.cpu > tally.slowest[0]:
                    tally.slowest = (outcome.cpu, outcome.seconds, f"{argv[0]} {text!r:.60}")
                if broken is not None:
                    tally.crashes.append(f"{broken}: ltlkit {argv[0]} on {text!r:.200}")
                elif outcome.status == 2:
                    tally.errors += 1
                else:
                    tally.results += 1

    run()
    return tally


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--examples", type=int, default=2000, help="inputs per kind (default 2000)")
    p.add_argument("--kinds", default=",".join(k.name for k in KINDS))
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args()
    wanted = args.kinds.split(",")
    print(f"{'kind':<10} {'cases':>7} {'errors':>7} {'results':>7} {'crashes':>7}  slowest case")
    crashes: list[str] = []
    for kind in KINDS:
        if kind.name not in wanted:
            continue
        examples = max(1, args.examples // 20) if kind.name == "simulate" else args.examples
        t = _fuzz(kind, examples, args.seed)
        crashes += t.crashes
        print(
            f"{kind.name:<10} {t.cases:>7} {t.errors:>7} {t.results:>7} {len(t.crashes):>7}"
            f"  {t.slowest[0]:.2f} s CPU ({t.slowest[1]:.2f} s wall): {t.slowest[2]}",
            flush=True,
        )
    for line in crashes[:10]:
        print("crash:", line)
    sys.exit(1 if crashes else 0)


if __name__ == "__main__":
    main()
