"""The one explicit automaton type of ltlkit.

An :class:`Automaton` has states ``0..n-1``, an :mod:`alphabet <ltlkit.automata.alphabet>`,
initial states, labelled edges and an acceptance condition:

* ``semantics="omega"``: generalized Büchi over ``num_sets`` acceptance sets.  A
  set is visited by taking an edge whose ``marks`` hold its bit or by visiting a
  state whose ``state_marks`` hold it.  A run is accepting when it visits every
  set infinitely often (``num_sets == 0``: every infinite run).  A state-based
  Büchi automaton (BA) has one set, carried by states only; a transition-based
  generalized Büchi automaton (TGBA) carries its sets on edges.
* ``semantics="finite"``: finite words, accepted when they end in a *marked*
  state (``state_marks`` bit 0): the task automata of the decomposition theory.

Deterministic and complete are properties to check, not subclasses.  The value
is immutable; every algorithm returns a new automaton.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from functools import partial
from typing import TYPE_CHECKING, Any, Literal, NamedTuple

from ltlkit.automata.alphabet import Alphabet, Label, bits
from ltlkit.automata.cached import cached_property
from ltlkit.errors import AutomatonError

if TYPE_CHECKING:
    import networkx as nx

__all__ = ["Edge", "new_edge", "Automaton", "renumber"]


class Edge(NamedTuple):
    """An edge ``src --label--> dst`` with the acceptance sets it visits (a bitmask)."""

    src: int
    label: Label
    dst: int
    marks: int = 0


#: ``new_edge((src, label, dst, marks))``: the :class:`Edge` of a 4-tuple, made in C
#: (without the named tuple's Python-level constructor; the reductions make many).
new_edge: Callable[[tuple[int, Label, int, int]], Edge] = partial(tuple.__new__, Edge)


@dataclass(frozen=True, eq=False)
class Automaton:
    """An ω-automaton (generalized Büchi) or a finite-word automaton; see the module doc."""

    alphabet: Alphabet
    num_states: int
    initial: tuple[int, ...]
    edges: tuple[Edge, ...]
    num_sets: int = 0
    state_marks: tuple[int, ...] = ()
    semantics: Literal["omega", "finite"] = "omega"
    state_names: tuple[str, ...] | None = None
    name: str | None = None
    properties: frozenset[str] = field(default_factory=frozenset)

    def __post_init__(self) -> None:
        n = self.num_states
        if not self.state_marks:
            object.__setattr__(self, "state_marks", (0,) * n)
        if len(self.state_marks) != n:
            raise AutomatonError(f"{len(self.state_marks)} state marks for {n} states")
        if self.state_names is not None and len(self.state_names) != n:
            raise AutomatonError(f"{len(self.state_names)} state names for {n} states")
        for q in self.initial:
            if not 0 <= q < n:
                raise AutomatonError(f"initial state {q} is not a state (0..{n - 1})")
        allowed = (1 << self.num_sets) - 1 if self.semantics == "omega" else 0
        is_edge_label = self.alphabet.is_edge_label
        for e in self.edges:
            src, label, dst, marks = e
            if not (0 <= src < n and 0 <= dst < n):
                raise AutomatonError(f"edge {src} -> {dst} names a state outside 0..{n - 1}")
            if not is_edge_label(label):
                raise AutomatonError(f"edge {src} -> {dst} has an empty or foreign label")
            if marks & ~allowed:
                raise AutomatonError(
                    f"edge {src} -> {dst} marks a set outside 0..{self.num_sets - 1}"
                )
        state_allowed = allowed if self.semantics == "omega" else 1
        for q, m in enumerate(self.state_marks):
            if m & ~state_allowed:
                raise AutomatonError(f"state {q} has marks outside the acceptance sets")

    # Views ---------------------------------------------------------------------

    @cached_property
    def out(self) -> tuple[tuple[Edge, ...], ...]:
        """Outgoing edges of each state."""
        lists: list[list[Edge]] = [[] for _ in range(self.num_states)]
        for e in self.edges:
            lists[e.src].append(e)
        return tuple(tuple(x) for x in lists)

    @cached_property
    def targets(self) -> tuple[list[int], ...]:
        """The target of each edge of each state, in the order of the edges (for
        searches that need no labels: reachability, SCCs)."""
        succ: list[list[int]] = [[] for _ in range(self.num_states)]
        for src, _, dst, _ in self.edges:
            succ[src].append(dst)
        return tuple(succ)

    @cached_property
    def memo(self) -> dict[str, Any]:
        """Facts that other modules derive from the automaton, each computed once (the
        automaton is immutable, so they never go stale): ``memo["scc_info"]``, ..."""
        return {}

    @property
    def is_state_based(self) -> bool:
        """No edge carries an acceptance mark."""
        return all(e.marks == 0 for e in self.edges)

    def visited_sets(self, e: Edge) -> int:
        """The acceptance sets an edge visits: its own marks and its source state's."""
        return e.marks | self.state_marks[e.src]

    @property
    def accepting_states(self) -> frozenset[int]:
        """States whose marks include set 0 (the accepting / marked states of a BA or DFA)."""
        return frozenset(q for q, m in enumerate(self.state_marks) if m & 1)

    @cached_property
    def is_deterministic(self) -> bool:
        """At most one initial state and, from each state, pairwise disjoint labels (the
        HOA definition: two overlapping edges to one state count as nondeterminism;
        :func:`~ltlkit.automata.reduce.merge_parallel_edges` joins them first where meant)."""
        if len(self.initial) > 1:
            return False
        sigma = self.alphabet
        if not sigma.symbolic:  # bitset labels: the letters seen so far from each state
            seen_from = [0] * self.num_states
            for src, label, _, _ in self.edges:
                seen_here = seen_from[src]
                if seen_here & label:  # type: ignore[operator]
                    return False
                seen_from[src] = seen_here | label  # type: ignore[operator]
            return True
        for edges in self.out:
            seen = sigma.false
            for e in edges:
                if sigma.overlaps(seen, e.label):
                    return False
                seen = sigma.disj(seen, e.label)
        return True

    @cached_property
    def is_complete(self) -> bool:
        """Some initial state exists and every state has a successor on every letter."""
        if not self.initial:
            return False
        sigma = self.alphabet
        for edges in self.out:
            if sigma.disj_all(e.label for e in edges) != sigma.true:
                return False
        return True

    def successors(self, state: int, letter: int) -> Iterable[Edge]:
        """Edges leaving ``state`` whose label holds ``letter``."""
        contains = self.alphabet.contains
        return (e for e in self.out[state] if contains(e.label, letter))

    def over(self, alphabet: Alphabet) -> Automaton:
        """The same automaton with its labels moved to an equal ``alphabet`` (the labels of
        two symbolic alphabets live apart, see :meth:`Alphabet.transfer`)."""
        if alphabet is self.alphabet:
            return self
        if alphabet != self.alphabet:
            raise AutomatonError("over() needs an equal alphabet")
        move = alphabet.transfer
        edges = tuple(e._replace(label=move(e.label, self.alphabet)) for e in self.edges)
        return self.replace(alphabet=alphabet, edges=edges)

    def state_label(self, q: int) -> str:
        """The state's name for people (its index when unnamed)."""
        return self.state_names[q] if self.state_names is not None else str(q)

    def acceptance_text(self) -> str:
        """The acceptance condition in HOA syntax: ``Inf(0)&Inf(1)``, ``t``, ..."""
        if self.semantics == "finite":
            return "finite words, marked states"
        if self.num_sets == 0:
            return "t"
        return "&".join(f"Inf({i})" for i in range(self.num_sets))

    # Conversions ---------------------------------------------------------------

    def to_networkx(self) -> nx.MultiDiGraph:
        """A networkx multigraph: node attrs ``initial``, ``marks``; edge attrs ``label``
        (the bitmask), ``text`` (readable) and ``marks``."""
        import networkx as nx

        g = nx.MultiDiGraph(name=self.name or "", semantics=self.semantics, num_sets=self.num_sets)
        init = set(self.initial)
        for q in range(self.num_states):
            g.add_node(q, initial=q in init, marks=self.state_marks[q], name=self.state_label(q))
        for e in self.edges:
            g.add_edge(
                e.src, e.dst, label=e.label, text=self.alphabet.format(e.label), marks=e.marks
            )
        return g

    def sccs(self) -> list[list[int]]:
        """The strongly connected components, without networkx (:mod:`ltlkit.automata.scc`)."""
        from ltlkit.automata.scc import strongly_connected_components

        return strongly_connected_components(self.targets)

    def graph(self) -> nx.DiGraph:
        """The plain successor graph (labels dropped), for SCCs and reachability."""
        import networkx as nx

        g = nx.DiGraph()
        g.add_nodes_from(range(self.num_states))
        g.add_edges_from((e.src, e.dst) for e in self.edges)
        return g

    def replace(self, **changes: Any) -> Automaton:
        """A copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)

    def replace_unchecked(self, **changes: Any) -> Automaton:
        """A copy with some fields changed, its edges *not* validated again.

        For ltlkit's own reductions (trimming, quotients, mark normalisation), whose
        results keep every state, label and mark in range by construction; the test
        suite validates them on random formulas and automata
        (``tests/test_derived_automata.py``, see ``docs/translator.md``).  Anything
        built from outside input goes through :meth:`replace` or the constructor.
        """
        values = {name: self.__dict__[name] for name in _FIELDS}
        values.update(changes)
        n = values["num_states"]
        if len(values["state_marks"]) != n or (
            values["state_names"] is not None and len(values["state_names"]) != n
        ):
            raise AutomatonError(
                f"replace_unchecked(): state marks or names do not match {n} states"
            )
        new = object.__new__(Automaton)
        new.__dict__.update(values)  # the fields of a frozen dataclass, set once
        return new

    def mark_text(self, marks: int) -> str:
        """``{0 1}`` for a marks bitmask, '' for none."""
        return "{" + " ".join(str(i) for i in bits(marks)) + "}" if marks else ""

    def __repr__(self) -> str:
        kind = "finite" if self.semantics == "finite" else f"{self.num_sets} sets"
        return (
            f"<Automaton {self.name or ''!s} {self.num_states} states, {len(self.edges)} edges, "
            f"{kind}, {self.alphabet.kind}>"
        )


_FIELDS = tuple(f.name for f in dataclasses.fields(Automaton))


def renumber(aut: Automaton, keep: Sequence[int]) -> Automaton:
    """The sub-automaton on the states ``keep`` (in that order), renumbered from 0."""
    new = {q: i for i, q in enumerate(keep)}
    edges = tuple(
        new_edge((new[src], label, new[dst], marks))
        for src, label, dst, marks in aut.edges
        if src in new and dst in new
    )
    names = tuple(aut.state_label(q) for q in keep) if aut.state_names is not None else None
    return aut.replace_unchecked(
        num_states=len(keep),
        initial=tuple(new[q] for q in aut.initial if q in new),
        edges=edges,
        state_marks=tuple(aut.state_marks[q] for q in keep),
        state_names=names,
    )
