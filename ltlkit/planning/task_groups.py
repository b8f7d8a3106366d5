"""A global task split into independent groups (``docs/planning-team.md``, "Splitting").

A_S of a conjunction over many robots cannot be built as one automaton (the
product of a hundred 4-state parts has 4^100 states).  So the task's top-level
conjunction is split: two conjuncts are joined when they share an event or a
robot (a robot that an event of each is bound to), and each connected group gets
its own A_S over its own events, its own decomposition check, plan and re-check.

The split is exact only when each group's formula ignores the events of the
others.  That is checked, not assumed: the group's A_S is built over its events
and one more event τ standing for every foreign event, and τ must loop on every
state.  For a co-safe group (a minimal DFA) this holds exactly when inserting
or deleting foreign events never changes whether a word is a good prefix, so the
joint word is a good prefix of the conjunction iff its projection onto each
group's events is one of the group's (a deterministic Büchi group: the same,
for words with infinitely many of the group's events).  ``"R1 at a"`` as a
first-event requirement, or ``X``, fails the check; then the whole task is
one group.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton
from ltlkit.ltl.formula import And, Formula, Op
from ltlkit.planning.bindings import Bindings
from ltlkit.translation.task import TaskKind, task_automaton

__all__ = ["TaskGroup", "conjuncts", "connected_groups", "task_groups", "strip_event"]


@dataclass(frozen=True)
class TaskGroup:
    """One group: its formula (None for an explicit automaton), events, robots (in
    mission order) and A_S over exactly its events."""

    formula: Formula | None
    events: tuple[str, ...]
    robots: tuple[str, ...]
    automaton: Automaton
    kind: TaskKind

    @property
    def label(self) -> str:
        return "(" + ", ".join(self.robots) + ")"


def conjuncts(formula: Formula) -> tuple[Formula, ...]:
    """The operands of a top-level ``&`` (the formula itself otherwise)."""
    return formula.args if formula.op is Op.AND else (formula,)


def connected_groups(
    parts: Sequence[Formula], bindings: Bindings
) -> list[tuple[int, ...]]:
    """The indices of ``parts`` joined by shared events or robots, in order."""
    parent = list(range(len(parts)))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    owner: dict[str, int] = {}
    for i, f in enumerate(parts):
        for event in f.atoms():
            for key in (f"event {event}", *(f"robot {r}" for r in bindings.partners(event))):
                j = owner.setdefault(key, i)
                parent[find(i)] = find(j)
    groups: dict[int, list[int]] = {}
    for i in range(len(parts)):
        groups.setdefault(find(i), []).append(i)
    return sorted(tuple(g) for g in groups.values())


def strip_event(aut: Automaton, event: str) -> Automaton | None:
    """``aut`` without ``event`` (the last event of its alphabet) when that event
    loops on every state; None otherwise."""
    names = aut.alphabet.names
    k = names.index(event)
    assert k == len(names) - 1
    bit = 1 << k
    loops = {e.src for e in aut.edges if e.label & bit and e.dst == e.src}
    if len(loops) < aut.num_states or any(e.label & bit and e.dst != e.src for e in aut.edges):
        return None
    edges = tuple(e._replace(label=e.label & ~bit) for e in aut.edges if e.label & ~bit)
    return aut.replace(alphabet=Events(names[:k]), edges=edges)


def _fresh(events: Sequence[str]) -> str:
    name = "τ (other events)"
    while name in events:
        name += "'"
    return name


def _robots(events: Sequence[str], bindings: Bindings, order: Sequence[str]) -> tuple[str, ...]:
    found = {r for e in events for r in bindings.partners(e)}
    return tuple(r for r in order if r in found)


def task_groups(
    formula: Formula, bindings: Bindings, robots: Sequence[str], *, split: bool = True
) -> tuple[tuple[TaskGroup, ...], tuple[str, ...]]:
    """The groups of ``formula`` (see the module doc) and notes on the split.

    ``robots`` gives the mission's order.  With ``split`` false, or when a group's
    formula reads foreign events, the whole formula is one group.
    """
    parts = conjuncts(formula)
    indices = connected_groups(parts, bindings) if split else [tuple(range(len(parts)))]
    if len(indices) > 1:
        groups: list[TaskGroup] = []
        for idx in indices:
            f = And(*(parts[i] for i in idx))
            events = f.atoms()
            other = _fresh(events)
            built = task_automaton(f, [*events, other])
            aut = strip_event(built.automaton, other)
            if aut is None:
                whole = task_groups(formula, bindings, robots, split=False)[0]
                return whole, (
                    f"the conjunct {f} depends on events outside it (they change whether it "
                    "holds), so the task was not split",
                )
            groups.append(TaskGroup(f, events, _robots(events, bindings, robots), aut,
                                    built.kind))
        note = (
            f"the task's conjunction was split into {len(groups)} groups over disjoint "
            "events and robots; each group's formula was checked to ignore the others' "
            "events, so each group's A_S is exact for it"
        )
        return tuple(groups), (note,)
    events = formula.atoms()
    built = task_automaton(formula, events)
    group = TaskGroup(formula, events, _robots(events, bindings, robots), built.automaton,
                      built.kind)
    return (group,), ()


def automaton_group(aut: Automaton, bindings: Bindings, robots: Sequence[str]) -> TaskGroup:
    """The one group of a task given as an automaton (finite-word: co-safe reading)."""
    events = aut.alphabet.names
    kind: TaskKind = "co-safe" if aut.semantics == "finite" else "deterministic-büchi"
    return TaskGroup(None, events, _robots(events, bindings, robots), aut, kind)
