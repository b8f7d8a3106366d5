"""A global task split into independent groups (``docs/planning-team.md``, "Splitting").

A joint plan does finitely many events of the task, with time passing between
them, and then nothing more.  So a group's A_S is built over its events and one
more event τ ("no task event": idle time, or events of other groups), and the
plan's word is its events followed by τ forever.  When τ loops on every state,
idle steps and foreign events never matter, and τ is simply dropped.  Otherwise a
co-safe A_S keeps the events' edges, a state marked when τ alone leads it to a
marked state (the formula reads the sequence of the task's events; ``"R1 at a"``
alone means "the first of them is R1 at a"); a recurrence task is built over its
events alone, and it ignores τ when it agrees with its reading on the projection
onto its events (:mod:`ltlkit.planning.foreign_events`).

A_S of a conjunction over many robots cannot be built as one automaton (the
product of a hundred 4-state parts has 4^100 states).  So the task's top-level
conjunction is split: two conjuncts are joined when they share an event or a
robot (a robot that an event of each is bound to), and each connected group gets
its own A_S, decomposition check, plan and re-check.  The split is exact when τ
loops on every state of each group's A_S, or, for a recurrence group, when its
formula ignores τ on words with infinitely many own events: then a word is a good
prefix of the conjunction iff its projection onto each group's events is one of
the group's (for recurrence groups: for words with infinitely many of each group's
events, as every group's lasso plan has).
When some group fails that check the whole task is one group.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.ltl.formula import And, Formula, Op
from ltlkit.planning.bindings import Bindings
from ltlkit.planning.foreign_events import ignores_foreign_events
from ltlkit.translation.task import TaskKind, task_automaton

__all__ = [
    "TaskGroup",
    "conjuncts",
    "connected_groups",
    "task_groups",
    "group_automaton",
    "strip_event",
    "idle_closure",
]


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
    sigma, names = aut.alphabet, aut.alphabet.names
    k = names.index(event)
    assert k == len(names) - 1
    loops = {e.src for e in aut.edges if sigma.contains(e.label, k) and e.dst == e.src}
    if len(loops) < aut.num_states or any(
        sigma.contains(e.label, k) and e.dst != e.src for e in aut.edges
    ):
        return None
    return aut.replace(alphabet=Events(names[:k]), edges=_without(aut, k))


def _without(aut: Automaton, k: int) -> tuple[Edge, ...]:
    """The edges of ``aut`` without event ``k`` (the last), those left with none dropped."""
    sigma = aut.alphabet
    rest = sigma.negate(sigma.algebra.atoms[k])
    edges = (e._replace(label=sigma.conj(e.label, rest)) for e in aut.edges)
    return tuple(e for e in edges if not sigma.is_false(e.label))


def idle_closure(aut: Automaton, event: str) -> Automaton:
    """``aut`` (finite words) without ``event`` (the last of its alphabet), a state
    marked when ``event`` repeated leads it to a marked state: a word is accepted
    when it is accepted followed by nothing but ``event``."""
    names = aut.alphabet.names
    k = names.index(event)
    idle = {e.src: e.dst for e in aut.edges if aut.alphabet.contains(e.label, k)}
    marks = []
    for q in range(aut.num_states):
        seen: set[int] = set()
        x: int | None = q
        while x is not None and x not in seen and not aut.state_marks[x] & 1:
            seen.add(x)
            x = idle.get(x)
        marks.append(int(x is not None and bool(aut.state_marks[x] & 1)))
    return aut.replace(alphabet=Events(names[:k]), edges=_without(aut, k), state_marks=tuple(marks))


def _fresh(events: Sequence[str]) -> str:
    name = "τ (no task event)"
    while name in events:
        name += "'"
    return name


def _robots(events: Sequence[str], bindings: Bindings, order: Sequence[str]) -> tuple[str, ...]:
    found = {r for e in events for r in bindings.partners(e)}
    return tuple(r for r in order if r in found)


def group_automaton(formula: Formula, events: Sequence[str]) -> tuple[Automaton, TaskKind, bool]:
    """A_S of ``formula`` over ``events`` read with "then nothing happens" after the
    last event, and whether it ignores idle steps (τ loops on every state)."""
    other = _fresh(events)
    built = task_automaton(formula, [*events, other])
    stripped = strip_event(built.automaton, other)
    if stripped is not None:
        return stripped, built.kind, True
    if built.kind == "co-safe":
        return idle_closure(built.automaton, other), built.kind, False
    plain = task_automaton(formula, events)
    return plain.automaton, plain.kind, ignores_foreign_events(formula, events, other)


def task_groups(
    formula: Formula, bindings: Bindings, robots: Sequence[str]
) -> tuple[tuple[TaskGroup, ...], tuple[str, ...]]:
    """The groups of ``formula`` (see the module doc) and notes on the split.

    ``robots`` gives the mission's order.  When a group's formula reads idle steps
    (so also the others' events), the whole formula is one group.
    """
    parts = conjuncts(formula)
    indices = connected_groups(parts, bindings)
    if len(indices) > 1:
        groups: list[TaskGroup] = []
        for idx in indices:
            f = And(*(parts[i] for i in idx))
            events = f.atoms()
            aut, kind, exact = group_automaton(f, events)
            if not exact:
                whole = task_groups_whole(formula, bindings, robots)
                return whole, (
                    f"the conjunct {f} depends on when other events happen, so the task "
                    "was not split",
                )
            groups.append(TaskGroup(f, events, _robots(events, bindings, robots), aut, kind))
        note = (
            f"the task's conjunction was split into {len(groups)} groups over disjoint "
            "events and robots; each group's formula was checked to ignore the others' "
            "events, so each group's A_S is exact for it"
        )
        return tuple(groups), (note,)
    return task_groups_whole(formula, bindings, robots), ()


def task_groups_whole(
    formula: Formula, bindings: Bindings, robots: Sequence[str]
) -> tuple[TaskGroup, ...]:
    """The whole formula as one group."""
    events = formula.atoms()
    aut, kind, _ = group_automaton(formula, events)
    return (TaskGroup(formula, events, _robots(events, bindings, robots), aut, kind),)


def automaton_group(aut: Automaton, bindings: Bindings, robots: Sequence[str]) -> TaskGroup:
    """The one group of a task given as an automaton (finite-word: co-safe reading)."""
    events = aut.alphabet.names
    kind: TaskKind = "co-safe" if aut.semantics == "finite" else "deterministic-büchi"
    return TaskGroup(None, events, _robots(events, bindings, robots), aut, kind)
