"""The decomposition checker: DC1-DC4 with witnesses, and P_1 ‖ … ‖ P_n ≅ A_S directly.

Given a deterministic task automaton A_S over events and the robots' local event
sets E_1..E_n, :func:`decompose` decides whether the task splits into per-robot
subtasks whose parallel composition is bisimilar to A_S (Karimadini & Lin,
Automatica 2011 and arXiv 1101.2002; the seed's §3.1, eqs. 2-5), in the reading
of ``docs/decomposition.md``: A_S is trimmed first; the conditions are in
:mod:`ltlkit.decomposition.conditions`; the literal "merge the ε-related states"
quotient is never used.  ``docs/decomposition.md`` ("What is true") says
``observer direct check ⇔ DC3 ∧ marking`` and ``nondeterministic direct check ⇔
DC3 ∧ DC4 ∧ marking``; the property tests check that the verdicts agree.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, TypeVar

from ltlkit.automata.alphabet import Events, bits
from ltlkit.automata.automaton import Automaton
from ltlkit.automata.bisimulation_game import bisimilar
from ltlkit.automata.compose import compose
from ltlkit.automata.minimize import minimize
from ltlkit.automata.project import project
from ltlkit.automata.reduce import merge_parallel_edges
from ltlkit.automata.trim import trim
from ltlkit.decomposition.conditions import (
    Condition,
    check_dc1,
    check_dc2,
    check_dc3,
    check_dc4,
    check_marking,
    epsilon_view,
)
from ltlkit.decomposition.verdict import PROJECTIONS, DecompositionReport, Projection, Subtask
from ltlkit.errors import AutomatonError, LimitError

if TYPE_CHECKING:
    from ltlkit.decomposition.task_input import TaskInput
    from ltlkit.spec import Mission

__all__ = ["check", "decompose", "validate_task", "MAX_STATES", "EPSILON_FACTOR"]

#: Default bound on the states of every automaton the checker builds.
MAX_STATES = 1_000_000
#: An ε-closure view may hold this many transitions and closure members per state bound.
EPSILON_FACTOR = 5
_RAISE = "raise the bound with --max-states (or [task] max_states in the spec)"

T = TypeVar("T")


def _limited(build: Callable[[], T], what: str) -> T:
    """``build()``, with a LimitError that names ``what`` was built and how to go on."""
    try:
        return build()
    except LimitError as exc:
        raise LimitError(f"{what}: {exc.message}; {_RAISE}") from None


def validate_task(task: Automaton, local_event_sets: Sequence[Sequence[str]]) -> Automaton:
    """Check the inputs; return A_S as a finite-word automaton (Büchi acceptance as marking).

    Raises :class:`AutomatonError` for a propositional or nondeterministic A_S, local
    events outside its alphabet, or events in no local set.
    """
    if not isinstance(task.alphabet, Events):
        raise AutomatonError("the task automaton must be over events (use --alphabet events)")
    if not local_event_sets:
        raise AutomatonError("no local event sets: give one per robot")
    names = set(task.alphabet.names)
    for i, local in enumerate(local_event_sets, start=1):
        if isinstance(local, str):
            raise AutomatonError(
                f"local event set {i} is the string {local!r}; give a list of event names"
            )
        outside = [e for e in local if e not in names]
        if outside:
            raise AutomatonError(
                f"local event set {i} names {', '.join(map(repr, outside))}, which "
                f"{'is' if len(outside) == 1 else 'are'} not events of the task"
            )
    owned = {e for local in local_event_sets for e in local}
    orphans = [e for e in task.alphabet.names if e not in owned]
    if orphans:
        raise AutomatonError(
            f"event{'s' if len(orphans) > 1 else ''} {', '.join(map(repr, orphans))} "
            "belong to no local event set: every event needs an owner"
        )
    task = merge_parallel_edges(task)  # repeated edges to one state are not a choice
    if not task.is_deterministic:
        for q, edges in enumerate(task.out):
            target: dict[int, int] = {}
            for e in edges:
                for ev in bits(e.label):  # type: ignore[arg-type]
                    if target.setdefault(ev, e.dst) != e.dst:
                        raise AutomatonError(
                            f"the task automaton is not deterministic: state "
                            f"{task.state_label(q)} has two {task.alphabet.names[ev]!r} "
                            "transitions"
                        )
        raise AutomatonError("the task automaton must have exactly one initial state")
    if task.semantics == "omega":
        return task.replace(
            semantics="finite",
            num_sets=0,
            edges=tuple(e._replace(marks=0) for e in task.edges),
            state_marks=tuple(1 if m & 1 else 0 for m in task.state_marks),
        )
    return task


def decompose(
    task: Automaton,
    local_event_sets: Sequence[Sequence[str]],
    *,
    agents: Sequence[str] | None = None,
    projection: Projection = "observer",
    max_states: int = MAX_STATES,
) -> DecompositionReport:
    """Decide whether ``task`` (A_S) decomposes over ``local_event_sets`` (E_1..E_n).

    Returns a :class:`DecompositionReport`: DC1..DC4 and the marking check with
    typed witnesses, the direct bisimulation checks of both readings with a
    shortest distinguishing string, and the minimised observer subtasks P_i.
    ``projection`` picks the reading of the headline verdict (``decomposable``):
    ``"observer"`` (determinised projections, the default) or
    ``"nondeterministic"`` (ε-closure projections, with DC4).

    ``max_states`` bounds every automaton the checker builds: the subsets of each
    projection, the composition's tuples, and (times :data:`EPSILON_FACTOR`) the
    transitions and closure members of each ε-closure view.  Under the observer
    reading an ε-closure view over its bound leaves DC4 and the nondeterministic
    reading "not decided" (said in the report); any other bound raises.

    Raises
    ------
    AutomatonError
        A_S not over events or not deterministic, local events outside its
        alphabet, events in no local set, an unknown ``projection``.
    LimitError
        An automaton over its bound (see ``max_states``).
    """
    if projection not in PROJECTIONS:
        raise AutomatonError(f"unknown projection {projection!r}: use observer or nondeterministic")
    agents = (
        tuple(agents)
        if agents is not None
        else tuple(f"agent {i + 1}" for i in range(len(local_event_sets)))
    )
    if len(agents) != len(local_event_sets):
        raise AutomatonError("one agent name per local event set")
    notes: list[str] = []
    if task.semantics == "omega":
        notes.append(
            "Büchi acceptance is outside the published theory: the accepting states were "
            "compared as marked states, which is sound only for the marked-state reading"
        )
    base = validate_task(task, local_event_sets)
    if not any(m & 1 for m in base.state_marks):
        notes.append("no state is marked: the task was read as prefix-closed")
        base = base.replace(state_marks=(1,) * base.num_states)
    a = trim(base)
    if a.num_states < base.num_states:
        notes.append(
            f"trimmed {base.num_states - a.num_states} states that cannot reach a marked state"
        )
    index = a.alphabet.index
    sets = [frozenset(index[e] for e in local) for local in local_event_sets]

    dc1, dc2 = check_dc1(a, sets), check_dc2(a, sets)

    def subtask(agent: str, local: Sequence[str]) -> Subtask:
        observer = _limited(lambda: project(a, local, max_states=max_states),
                            f"the projection onto {agent}'s events")
        return Subtask(agent, tuple(local), minimize(observer))

    subtasks = tuple(
        subtask(agent, local) for agent, local in zip(agents, local_event_sets, strict=True)
    )
    composition = _limited(lambda: compose([s.automaton for s in subtasks],
                                           max_states=max_states),
                           "the composition of the subtasks")
    dc3 = check_dc3(a, composition)
    marking = check_marking(a, composition)
    observer = bisimilar(a, composition)
    try:
        views = [epsilon_view(a, local, max_transitions=EPSILON_FACTOR * max_states)
                 for local in local_event_sets]
    except LimitError as exc:
        if projection == "nondeterministic":
            raise LimitError(f"{exc.message}; {_RAISE}") from None
        dc4 = Condition("DC4", None, note=f"{exc.message}; {_RAISE}")
        nondeterministic = None
    else:
        dc4 = check_dc4(views, agents)
        # Bisimilarity is a congruence for ‖: quotient each ε-closure projection first.
        nondeterministic = _limited(
            lambda: bisimilar(a, compose([v.quotient for v in views], max_states=max_states)),
            "the composition of the ε-closure projections")
    return DecompositionReport(
        task=a,
        conditions=(dc1, dc2, dc3, dc4),
        marking=marking,
        observer_check=observer,
        nondeterministic_check=nondeterministic,
        subtasks=subtasks,
        composition=composition,
        projection=projection,
        notes=tuple(notes),
    )


def check(
    source: str | Path | Mission | TaskInput,
    *,
    projection: Projection = "observer",
    max_states: int | None = None,
) -> DecompositionReport:
    """Decompose a mission: a spec, JSON or HOA file's path, a loaded
    :class:`~ltlkit.spec.Mission`, or a :class:`~ltlkit.decomposition.task_input.TaskInput`.

    The robots' local event sets and names come with the mission; the options are
    :func:`decompose`'s (``max_states`` by default the spec's ``[task] max_states``,
    else :data:`MAX_STATES`).

    Raises
    ------
    LtlkitError
        A file that does not load (naming it), a mission without a ``[task]``, or
        any error of :func:`decompose`.
    """
    from ltlkit.decomposition.task_input import TaskInput, load_task, task_from_mission
    from ltlkit.errors import SpecError
    from ltlkit.spec import Mission

    if isinstance(source, TaskInput):
        item = source
    elif isinstance(source, Mission):
        found = task_from_mission(source)
        if found is None:
            raise SpecError(f"mission '{source.name}' has no [task] to check",
                            file=source.file, key="task")
        item = found
    else:
        item = load_task(source)
    bound = max_states or item.max_states or MAX_STATES
    return decompose(item.task, item.local_event_sets, agents=item.agents,
                     projection=projection, max_states=bound)
