"""Conjunctions over many atoms: translation time and peak memory by number of atoms.

    python bench/atoms.py [--kind tgba|ba] [--sizes 8,12,16,20,24,32]

The family (:func:`conjunction`) is the 16-atom formula of ``docs/translator.md``
("Measuring") cut down to 8 and 12 atoms, and beyond 16 the same with
``F(p18 & p19)`` and invariants ``G(p_i -> p_j)`` over the further atoms (so the
automaton stops growing at 20 atoms: what is left is the cost of the atoms).
Each size runs in a fresh process, so that its peak resident memory
(``ru_maxrss``) is its own; the time is that process's CPU time in ``translate``.
Also the ``atoms`` section of ``bench/translate.py``.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: The pieces of the 16-atom formula, two atoms each, in the order they are cut off.
PIECES = (
    "G(p0 -> F p1)",
    "(p8 U p9)",
    "FG(p12 | p13)",
    "GF(p14 & p15)",
    "G(p2 -> F p3)",
    "G(p10 -> X p11)",
    "G(p4 -> F p5)",
    "G(p6 -> F p7)",
)

#: The order of the atoms in the 16-atom formula.
_ORDER = (0, 4, 6, 7, 1, 5, 2, 3)


def conjunction(atoms: int) -> str:
    """The member of the family with ``atoms`` atoms (even, at least 8)."""
    if atoms % 2 or atoms < 8:
        raise ValueError("the family has an even number of atoms, 8 or more")
    pairs = atoms // 2
    pieces = sorted(PIECES[: min(pairs, 8)], key=lambda p: _ORDER[PIECES.index(p)])
    for j in range(8, pairs):
        a, b = 2 * j, 2 * j + 1
        pieces.append(f"F(p{a} & p{b})" if j == 9 else f"G(p{a} -> p{b})")
    return " & ".join(pieces)


def one(atoms: int, kind: str) -> dict[str, float | int]:
    """Translate the member with ``atoms`` atoms in this process: its size, CPU time and
    peak resident memory."""
    sys.path.insert(0, str(ROOT))
    from ltlkit.translation.translator import translate

    start = time.process_time()
    aut = translate(conjunction(atoms), kind=kind)  # type: ignore[arg-type]
    cpu = time.process_time() - start
    return {
        "states": aut.num_states,
        "edges": len(aut.edges),
        "sets": aut.num_sets,
        "cpu": cpu,
        "rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
    }


def report(sizes: list[int], kinds: list[str]) -> None:
    """Print one line per size and kind, each measured in a fresh process."""
    print("\n== atoms: conjunctions over disjoint atoms (bench/atoms.py), one process each")
    print("   16 atoms: " + conjunction(16))
    head = (f"{'atoms':>5} {'kind':>5} {'states':>7} {'edges':>7} {'sets':>4} "
            f"{'CPU s':>8} {'peak MB':>8}")
    print(head)
    print("-" * len(head))
    for n in sizes:
        for kind in kinds:
            done = subprocess.run(
                [sys.executable, __file__, "--one", str(n), "--kind", kind],
                capture_output=True, text=True, check=False,
            )
            if done.returncode:
                print(f"{n:>5} {kind:>5} error: {done.stderr.strip().splitlines()[-1:]}")
                continue
            r = json.loads(done.stdout)
            print(f"{n:>5} {kind:>5} {r['states']:>7} {r['edges']:>7} {r['sets']:>4} "
                  f"{r['cpu']:8.2f} {r['rss_mb']:8.0f}")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--kind", action="append", choices=("tgba", "ba"))
    p.add_argument("--sizes", default="8,12,16,20,24,32")
    p.add_argument("--one", type=int, help=argparse.SUPPRESS)
    args = p.parse_args()
    kinds = args.kind or ["tgba", "ba"]
    if args.one is not None:
        print(json.dumps(one(args.one, kinds[0])))
        return
    report([int(s) for s in args.sizes.split(",")], kinds)


if __name__ == "__main__":
    main()
