"""What a robot's automaton allows (``docs/navigation.md``, "Automaton gating").

* :class:`AtomGate`: a robot with its own task over atoms holds a *set* of states of
  the task's Büchi automaton (the tableau translation, degeneralised), the states it
  may be in *before* reading the letter of the region it is at (the planner's product
  convention).  Reading a region's letter advances the set; states from which no
  accepting cycle can be reached are dropped, so the set stays non-empty exactly while
  the task can still be done.
* :class:`EventGate`: a robot of a global task holds the state of its P_i (the
  decomposition of its group, as :func:`ltlkit.planning.team.plan_group` computes it),
  or, in a group planned on the team product, the group's A_S state shared by its
  robots.  An event may be taken when the automaton has a transition for it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from ltlkit.automata.automaton import Automaton
from ltlkit.ltl.formula import Formula
from ltlkit.planning.bindings import Bindings
from ltlkit.planning.event_search import transitions
from ltlkit.planning.product import Product, buchi_of
from ltlkit.planning.task_groups import TaskGroup
from ltlkit.planning.workspace import Workspace

__all__ = ["AtomGate", "EventGate", "EventTask", "atom_gate", "event_task"]


@dataclass(frozen=True)
class AtomGate:
    """A task over atoms as a gate: ``table[q][l]``, the successors of state ``q``
    reading letter ``l``; ``letter[s]``, region ``s``'s letter; ``live``, the states
    from which an accepting cycle is reachable."""

    formula: Formula
    automaton: Automaton
    letter: tuple[int, ...]
    table: tuple[tuple[frozenset[int], ...], ...]
    live: frozenset[int]

    @property
    def initial(self) -> frozenset[int]:
        return frozenset(self.automaton.initial) & self.live

    def read(self, states: frozenset[int], region: int) -> frozenset[int]:
        """The live states after reading region ``region``'s letter from ``states``."""
        row = self.letter[region]
        out: set[int] = set()
        for q in states:
            out |= self.table[q][row]
        return frozenset(out) & self.live

    def allows(self, before: frozenset[int], here: int, there: int) -> bool:
        """May a robot at ``here`` (``before`` its letter) move to ``there``?"""
        return bool(self.read(self.read(before, here), there))


def atom_gate(formula: Formula, workspace: Workspace) -> AtomGate:
    """The gate of ``formula`` over ``workspace``'s regions."""
    from ltlkit.translation.translator import translate

    aut = buchi_of(translate(formula))
    product = Product(workspace, aut, 0)
    table = tuple(tuple(frozenset(cell) for cell in row) for row in product.successor_states)
    used = sorted(set(product.region_letter))
    succ = [set().union(*(table[q][k] for k in used)) if used else set()
            for q in range(aut.num_states)]
    accepting = [
        (q, q2) for q in range(aut.num_states) for k in used
        for q2, acc in product.forward[q][k] if acc
    ]
    reach = [_reach(succ, q) for q in range(aut.num_states)]
    good = {q for q, q2 in accepting if q in reach[q2] or q == q2}
    live = frozenset(q for q in range(aut.num_states) if (reach[q] | {q}) & good)
    return AtomGate(formula, aut, product.region_letter, table, live)


def _reach(succ: list[set[int]], q: int) -> set[int]:
    seen: set[int] = set()
    todo = list(succ[q])
    while todo:
        x = todo.pop()
        if x not in seen:
            seen.add(x)
            todo.extend(succ[x])
    return seen


@dataclass(frozen=True)
class EventGate:
    """One robot's automaton over its events: P_i, or its group's A_S (``shared``)."""

    robot: str
    automaton: Automaton
    delta: tuple[Mapping[str, int], ...]
    group: int
    shared: bool

    @property
    def initial(self) -> int:
        return self.automaton.initial[0]

    def step(self, q: int, event: str) -> int | None:
        return self.delta[q].get(event)

    def done(self, q: int) -> bool:
        return bool(self.automaton.state_marks[q] & 1)


@dataclass(frozen=True)
class EventTask:
    """A global task: its bindings, groups, every robot's gate and notes."""

    bindings: Bindings
    groups: tuple[TaskGroup, ...]
    gates: Mapping[str, EventGate]
    notes: tuple[str, ...]


def event_task(mission: object, workspace: Workspace) -> EventTask:
    """The gates of ``mission``'s global task: P_i of a group that decomposes (the
    observer reading), A_S itself for a group of one robot, and A_S shared by the
    robots of a group that does not decompose (planned on the team product)."""
    from ltlkit.decomposition.checker import decompose
    from ltlkit.planning.team import global_task

    bindings, groups, notes = global_task(mission, workspace)  # type: ignore[arg-type]
    gates: dict[str, EventGate] = {}
    for g, group in enumerate(groups):
        aut = group.automaton
        subtasks: dict[str, Automaton] = {}
        if len(group.robots) == 1 or group.kind == "deterministic-büchi":
            subtasks = {r: aut for r in group.robots}
        else:
            sets = [bindings.local[r] for r in group.robots]
            report = decompose(aut, sets, agents=group.robots, projection="observer")
            if report.decomposable:
                subtasks = {s.agent: s.automaton for s in report.subtasks}
        for r in group.robots:
            own = subtasks.get(r)
            chosen = aut if own is None else own
            gates[r] = EventGate(r, chosen, transitions(chosen), g, own is None)
    return EventTask(bindings, groups, gates, notes)
