"""The workspace a robot plans over: a labelled, weighted graph of regions.

A :class:`Workspace` is a frozen value: regions (a name, a position and the atoms
true there), moves between them (undirected unless marked directed; cost =
``unit_cost`` × Euclidean distance unless given) and, unless ``stay`` is false, a
free stay at every region.  Regions are numbered in their order; the search reads
:attr:`Workspace.out` and :attr:`Workspace.into`, the moves of each region with
their costs, stays included.  See ``docs/planning.md``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import NamedTuple

from ltlkit.errors import SpecError
from ltlkit.planning.gc_pause import paused_gc

__all__ = ["Region", "Move", "Workspace"]


def _cheapest(moves: list[tuple[int, float]]) -> tuple[tuple[int, float], ...]:
    """``moves`` with only the cheapest of parallel moves to one target, in first order."""
    if len({t for t, _ in moves}) == len(moves):
        return tuple(moves)
    best: dict[int, float] = {}
    for t, c in moves:
        if c < best.get(t, math.inf):
            best[t] = c
    return tuple(best.items())


class Region(NamedTuple):
    """A region: its name, the position of its centre (m) and the atoms true there.

    A named tuple rather than a dataclass: grids make hundreds of thousands of them."""

    name: str
    position: tuple[float, float]
    atoms: frozenset[str] = frozenset()


class Move(NamedTuple):
    """A move from region ``src`` to region ``dst`` (indices) at ``cost``; both ways
    unless ``directed``."""

    src: int
    dst: int
    cost: float
    directed: bool = False


@dataclass(frozen=True, eq=False)
class Workspace:
    """Regions, moves and the stay rule (see the module doc).

    Built by :mod:`ltlkit.planning.workspace_read` from a spec, a node-link JSON
    file or a grid; constructed directly, it checks that names are unique, moves
    name regions and costs are finite and non-negative.
    """

    regions: tuple[Region, ...]
    moves: tuple[Move, ...] = ()
    stay: bool = True
    unit_cost: float = 1.0
    #: Where the workspace came from, for messages ("specs/x.toml", "map.json").
    source: str | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        seen: set[str] = set()
        for region in self.regions:
            if region.name in seen:
                raise SpecError(f"duplicate region name '{region.name}'", file=self.source)
            seen.add(region.name)
        n = len(self.regions)
        for move in self.moves:
            if not (0 <= move.src < n and 0 <= move.dst < n):
                raise SpecError(
                    f"a move names a region outside 0..{n - 1}: {move.src} -> {move.dst}",
                    file=self.source,
                )
            if not (math.isfinite(move.cost) and move.cost >= 0):
                raise SpecError(
                    f"the move {self.regions[move.src].name} -> {self.regions[move.dst].name} "
                    f"has cost {move.cost}; costs are finite and non-negative",
                    file=self.source,
                )

    # Views ---------------------------------------------------------------------

    def __len__(self) -> int:
        return len(self.regions)

    @cached_property
    def index(self) -> Mapping[str, int]:
        """The index of each region by name."""
        return {r.name: i for i, r in enumerate(self.regions)}

    @cached_property
    def names(self) -> tuple[str, ...]:
        return tuple(r.name for r in self.regions)

    @cached_property
    def out(self) -> tuple[tuple[tuple[int, float], ...], ...]:
        """Each region's moves ``(target, cost)``: its stay (cost 0) first when stays are
        allowed, then its moves in their order; of parallel moves the cheapest is kept
        (a stay beside a move from a region to itself included)."""
        return self._adjacency(forward=True)

    @cached_property
    def into(self) -> tuple[tuple[tuple[int, float], ...], ...]:
        """Each region's incoming moves ``(source, cost)`` (the reverse of :attr:`out`)."""
        return self._adjacency(forward=False)

    def _adjacency(self, *, forward: bool) -> tuple[tuple[tuple[int, float], ...], ...]:
        with paused_gc():
            return self._lists(forward)

    def _lists(self, forward: bool) -> tuple[tuple[tuple[int, float], ...], ...]:
        n = len(self.regions)
        lists: list[list[tuple[int, float]]] = (
            [[(i, 0.0)] for i in range(n)] if self.stay else [[] for _ in range(n)]
        )
        for src, dst, cost, directed in self.moves:
            a, b = (src, dst) if forward else (dst, src)
            lists[a].append((b, cost))
            if not directed:
                lists[b].append((a, cost))
        return tuple(_cheapest(x) for x in lists)

    def cost(self, src: int, dst: int) -> float:
        """The cost of one step ``src -> dst`` (a stay or the cheapest move); a step that
        the workspace does not allow is an error."""
        for target, c in self.out[src]:
            if target == dst:
                return c
        raise ValueError(
            f"no move from {self.regions[src].name} to {self.regions[dst].name} in the workspace"
        )

    def distance(self, src: int, dst: int) -> float:
        """Euclidean distance between two regions' centres (m)."""
        (x0, y0), (x1, y1) = self.regions[src].position, self.regions[dst].position
        return math.hypot(x1 - x0, y1 - y0)

    @cached_property
    def atoms(self) -> frozenset[str]:
        """Every atom that some region carries."""
        return frozenset().union(*(r.atoms for r in self.regions))

    def reachable_from(self, start: int) -> frozenset[int]:
        """The regions a robot at ``start`` can reach."""
        seen = {start}
        todo = [start]
        out = self.out
        while todo:
            i = todo.pop()
            for j, _ in out[i]:
                if j not in seen:
                    seen.add(j)
                    todo.append(j)
        return frozenset(seen)
