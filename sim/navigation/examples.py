"""Planning missions made up from a seed, as spec text (``docs/navigation.md``,
"Measured"): small random ones for the tests and the 100-robot grid of the benchmark.
Randomness only through the ``random.Random`` passed in.
"""

from __future__ import annotations

import random

__all__ = ["random_mission", "random_global_mission", "grid_fleet", "ATOM_TASKS"]

#: Task patterns over the atoms a, b and c.
ATOM_TASKS = (
    "GF a & GF b",
    "F(a & F b)",
    "G !c & F a",
    "GF a & G !c",
    "F a & F b & G !c",
    "G(a -> F b) & GF a",
)


def _cells(rng: random.Random, rows: int, cols: int, k: int) -> list[tuple[int, int]]:
    every = [(r, c) for r in range(rows) for c in range(cols)]
    return rng.sample(every, k)


def _grid(rows: int, cols: int, cell: float, atoms: dict[str, list[tuple[int, int]]]) -> str:
    lines = ["[workspace]", "", "[workspace.grid]", f"rows = {rows}", f"columns = {cols}",
             f"cell = {cell}", "", "[workspace.grid.atoms]"]
    lines += [f"{a} = [{', '.join(f'[{r}, {c}]' for r, c in cells)}]" for a, cells in atoms.items()]
    return "\n".join(lines) + "\n"


def _robot(name: str, cell: tuple[int, int], rng: random.Random, task: str | None) -> str:
    out = [
        "[[robots]]", f'name = "{name}"', f'start = "r{cell[0]}c{cell[1]}"',
        f"speed = {rng.uniform(0.6, 1.4):.2f}", f"reliability = {rng.uniform(0.8, 1.0):.2f}",
    ]
    if task is not None:
        out.append(f'task = "{task}"')
    return "\n".join(out) + "\n"


def random_mission(rng: random.Random) -> str:
    """2–5 robots on a small grid, each with a task of :data:`ATOM_TASKS`."""
    rows, cols = rng.randint(3, 4), rng.randint(3, 5)
    cells = _cells(rng, rows, cols, 6)
    atoms = {"a": cells[0:2], "b": cells[2:3], "c": cells[3:4]}
    robots = rng.randint(2, 5)
    starts = [rng.choice(cells[4:]) for _ in range(robots)]
    text = 'name = "random"\n\n'
    for i in range(robots):
        text += _robot(f"R{i + 1}", starts[i], rng, rng.choice(ATOM_TASKS)) + "\n"
    return text + _grid(rows, cols, rng.choice((1.0, 1.5, 2.0)), atoms)


def random_global_mission(rng: random.Random) -> str:
    """2–5 robots of one global task: each picks at its own place, R1 and R2 meet
    after their picks (a rendezvous), and R2 drops after the meeting."""
    robots = rng.randint(2, 5)
    rows, cols = rng.randint(3, 4), rng.randint(3 if robots <= 3 else 4, 5)
    cells = _cells(rng, rows, cols, robots + 2 + robots)
    text = 'name = "random-global"\n\n'
    for i in range(robots):
        text += _robot(f"R{i + 1}", cells[robots + 2 + i], rng, None) + "\n"
    parts = ["F(pick_1 & F meet)", "F(pick_2 & F meet)", "F(meet & F drop)"]
    parts += [f"F pick_{i + 1}" for i in range(2, robots)]
    text += f"[task]\nformula = \"{' & '.join(parts)}\"\n\n"
    binds = [(f"pick_{i + 1}", [f"R{i + 1}"], cells[i]) for i in range(robots)]
    binds += [("meet", ["R1", "R2"], cells[robots]), ("drop", ["R2"], cells[robots + 1])]
    for name, who, (r, c) in binds:
        names = ", ".join(f'"{x}"' for x in who)
        text += f'[[task.events]]\nname = "{name}"\nrobots = [{names}]\nregion = "r{r}c{c}"\n\n'
    return text + _grid(rows, cols, rng.choice((1.0, 1.5, 2.0)), {})


def grid_fleet(rng: random.Random, robots: int = 100, rows: int = 25, cols: int = 40) -> str:
    """``robots`` robots on a ``rows`` × ``cols`` grid (cells of 1 m), each with its own
    recurrence (``GF a_k & GF b_k``) or sequence (``F(a_k & F b_k)``) over two places."""
    cells = _cells(rng, rows, cols, 3 * robots)
    atoms: dict[str, list[tuple[int, int]]] = {}
    text = 'name = "grid-fleet"\n\n[plan]\nmax_states = 2000000\n\n'
    for i in range(robots):
        atoms[f"a{i}"] = [cells[3 * i]]
        atoms[f"b{i}"] = [cells[3 * i + 1]]
        task = f"GF a{i} & GF b{i}" if i % 2 == 0 else f"F(a{i} & F b{i})"
        text += _robot(f"R{i + 1}", cells[3 * i + 2], rng, task).replace(
            "reliability", "# reliability") + "\n"
    return text + _grid(rows, cols, 1.0, atoms)
