"""Write seeded random LTL formulas, one a line, for ``ltlkit translate -F``.

    python bench/randformulas.py [--count 1000] [--size 15] [--atoms 4] [--seed 0] > f.ltl

The formulas come from :func:`ltlkit.ltl.randltl.random_formulas` (temporal operators
weighted up, see ``docs/cli.md``); the same arguments always give the same file.
"""

from __future__ import annotations

import argparse

from ltlkit.ltl.printer import to_spot
from ltlkit.ltl.randltl import random_formulas


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--count", type=int, default=1000)
    p.add_argument("--size", type=int, default=15)
    p.add_argument("--atoms", type=int, default=4)
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args()
    atoms = [f"p{i}" for i in range(args.atoms)]
    for f in random_formulas(args.count, args.size, atoms, seed=args.seed):
        print(to_spot(f))


if __name__ == "__main__":
    main()
