"""The product of a workspace with a Büchi automaton, explored on the fly.

A product state ``(s, q)`` is the robot at region ``s`` with the automaton in state
``q`` *before* reading the region's letter; it is numbered ``s * |Q| + q``.  A step
``(s, q) -> (s', q')`` exists when the workspace moves ``s -> s'`` (a stay counts)
and the automaton reads the letter of ``s`` (the atoms true at ``s``) along an edge
``q -> q'``; the step is *accepting* when that edge visits the acceptance set.  So
the regions of a product path are the robot's walk, and its word is the automaton's
input.  See ``docs/planning.md``, "The product".
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from functools import cached_property

from ltlkit.automata.alphabet import Propositional
from ltlkit.automata.automaton import Automaton
from ltlkit.errors import LimitError
from ltlkit.planning.workspace import Workspace

__all__ = ["Product", "buchi_of"]


def buchi_of(aut: Automaton) -> Automaton:
    """``aut`` with at most one acceptance set (a generalized Büchi automaton is
    degeneralised; with none, every edge is accepting)."""
    if aut.semantics != "omega":
        raise LimitError("planning needs an ω-automaton (a Büchi automaton of the task)")
    if aut.num_sets <= 1:
        return aut
    from ltlkit.translation.degeneralize import degeneralize_tba

    return degeneralize_tba(aut)


@dataclass(frozen=True, eq=False)
class Product:
    """The product of ``workspace`` and the Büchi automaton ``automaton`` (at most one
    acceptance set) for a robot starting at region ``start``."""

    workspace: Workspace
    automaton: Automaton
    start: int

    @cached_property
    def width(self) -> int:
        """|Q|: product state ``x`` is region ``x // width``, automaton state ``x % width``."""
        return self.automaton.num_states

    @cached_property
    def letters(self) -> tuple[int, ...]:
        """The automaton's letter of each region (its atoms that the automaton names)."""
        sigma = self.automaton.alphabet
        if not isinstance(sigma, Propositional):
            raise LimitError("planning over atoms needs an automaton over propositions")
        names = set(sigma.names)
        return tuple(sigma.letter_of(r.atoms & names) for r in self.workspace.regions)

    @cached_property
    def _letter_ids(self) -> tuple[tuple[int, ...], dict[int, int]]:
        distinct = {letter: i for i, letter in enumerate(dict.fromkeys(self.letters))}
        return tuple(distinct[x] for x in self.letters), distinct

    @cached_property
    def region_letter(self) -> tuple[int, ...]:
        """Each region's letter as an index into the distinct letters."""
        return self._letter_ids[0]

    @cached_property
    def forward(self) -> tuple[tuple[tuple[tuple[int, bool], ...], ...], ...]:
        """``forward[q][l]``: ``(q', accepting)`` for the edges of ``q`` reading letter ``l``."""
        aut = self.automaton
        sigma = aut.alphabet
        every = aut.num_sets == 0
        distinct = list(self._letter_ids[1])
        table = []
        for q in range(aut.num_states):
            row = []
            for letter in distinct:
                found: dict[int, bool] = {}
                for e in aut.out[q]:
                    if sigma.contains(e.label, letter):
                        acc = every or bool(aut.visited_sets(e) & 1)
                        found[e.dst] = found.get(e.dst, False) or acc
                row.append(tuple(found.items()))
            table.append(tuple(row))
        return tuple(table)

    @cached_property
    def successor_states(self) -> tuple[tuple[tuple[int, ...], ...], ...]:
        """``successor_states[q][l]``: the states ``q'`` of :attr:`forward`, without the flags."""
        return tuple(tuple(tuple(q2 for q2, _ in cell) for cell in row) for row in self.forward)

    @cached_property
    def accepting_letters(self) -> tuple[tuple[bool, ...], ...]:
        """``accepting_letters[q][l]``: ``q`` has an accepting edge reading letter ``l``."""
        return tuple(tuple(any(a for _, a in cell) for cell in row) for row in self.forward)

    @property
    def initial(self) -> tuple[int, ...]:
        """The initial product states."""
        return tuple(self.start * self.width + q for q in self.automaton.initial)

    def region(self, x: int) -> int:
        return x // self.width

    def successors(self, x: int) -> Iterator[tuple[int, float, bool]]:
        """``(y, cost, accepting)`` for every step out of product state ``x``."""
        w = self.width
        s, q = divmod(x, w)
        moves = self.workspace.out[s]
        for q2, acc in self.forward[q][self.region_letter[s]]:
            for s2, c in moves:
                yield s2 * w + q2, c, acc

    def accepting_steps(self, x: int) -> Iterator[tuple[int, float]]:
        """``(y, cost)`` for every accepting step out of ``x``."""
        w = self.width
        s, q = divmod(x, w)
        moves = self.workspace.out[s]
        for q2, acc in self.forward[q][self.region_letter[s]]:
            if acc:
                for s2, c in moves:
                    yield s2 * w + q2, c

    def accepting_sources(self, states: Iterable[int]) -> list[int]:
        """The states among ``states`` with an accepting step out."""
        w = self.width
        table = self.accepting_letters
        letter = self.region_letter
        out = self.workspace.out
        return [x for x in states if table[x % w][letter[x // w]] and out[x // w]]
