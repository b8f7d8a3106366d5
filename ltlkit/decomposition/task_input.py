"""Read a task to decompose: the task automaton A_S and the robots' local event sets.

Three inputs are understood, chosen by the file's extension:

* a TOML mission spec (``.toml``): the robots' ``events`` lists are the local event
  sets (seed eq. 14) and ``[task]`` gives A_S either as ``formula = "..."`` (turned
  into a deterministic task automaton by :mod:`ltlkit.translation.task`) or explicitly as
  ``[task.automaton]`` with ``initial``, ``transitions`` and optional ``marked``;
* a JSON automaton (``.json``)::

      {"events": [...], "states": [...], "initial": "q0",
       "transitions": [["q0", "a", "q1"], ...], "marked": [...],
       "local_event_sets": [[...], [...]]}

  ``states`` and ``marked`` are optional: without ``marked`` the task is
  prefix-closed and every state counts as marked;
* a HOA file (``.hoa``) read under event semantics (one atomic proposition per
  event), with the local event sets given by the caller.

Every mistake is a :class:`~ltlkit.errors.SpecError` naming the file, the key and,
where it can be found, the line.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.errors import SpecError

if TYPE_CHECKING:
    from ltlkit.spec import Mission

__all__ = ["TaskInput", "load_task", "task_from_mission", "automaton_from_table"]


@dataclass(frozen=True)
class TaskInput:
    """A task automaton with the local event sets of the agents that share it."""

    task: Automaton
    local_event_sets: tuple[tuple[str, ...], ...]
    agents: tuple[str, ...]
    source: str
    notes: tuple[str, ...] = ()
    #: ``[task] max_states``: the spec's bound on the checker's automata (None: default).
    max_states: int | None = None


def _json_line(text: str, key: str) -> int | None:
    match = re.search(r'"' + re.escape(key) + r'"\s*:', text)
    return text.count("\n", 0, match.start()) + 1 if match else None


def automaton_from_table(
    *,
    initial: Any,
    transitions: Any,
    marked: Any = None,
    states: Any = None,
    events: Sequence[str] | None,
    name: str | None,
    error: Any,
) -> Automaton:
    """A finite-word event automaton from named states and ``[src, event, dst]`` triples.

    ``error(message, key)`` builds the exception for a mistake at ``key``.  States
    are numbered in order of appearance (``states`` first, then ``initial``, then
    the transitions); events follow ``events`` when given, else first appearance.
    Without ``marked`` every state is marked (a prefix-closed task).
    """
    if not isinstance(initial, str) or not initial:
        raise error("the initial state must be a non-empty string", "initial")
    if not isinstance(transitions, (list, tuple)):
        raise error("transitions must be a list of [source, event, target] triples", "transitions")
    names: dict[str, int] = {}

    def state(value: Any, key: str) -> int:
        if not isinstance(value, str) or not value:
            raise error(f"a state must be a non-empty string, not {value!r}", key)
        return names.setdefault(value, len(names))

    if states is not None:
        if not isinstance(states, (list, tuple)):
            raise error("states must be a list of names", "states")
        for k, s in enumerate(states):
            if isinstance(s, str) and s in names:
                raise error(f"state {s!r} is listed twice", f"states[{k}]")
            state(s, f"states[{k}]")
    init = state(initial, "initial")
    event_names: dict[str, int] = {e: i for i, e in enumerate(events or ())}
    triples: list[tuple[int, int, int]] = []
    for k, t in enumerate(transitions):
        key = f"transitions[{k}]"
        if not isinstance(t, (list, tuple)) or len(t) != 3:
            raise error("a transition is a [source, event, target] triple", key)
        src, ev, dst = t
        if not isinstance(ev, str) or not ev:
            raise error(f"an event must be a non-empty string, not {ev!r}", key)
        if ev not in event_names:
            if events is not None:
                raise error(f"event {ev!r} is not among the events {list(events)}", key)
            event_names[ev] = len(event_names)
        triples.append((state(src, key), event_names[ev], state(dst, key)))
    if states is not None and len(names) > len(states):
        extra = [n for n, i in names.items() if i >= len(states)]
        raise error(f"states {extra} are used but not listed in states", "states")
    if marked is None:
        marks = [1] * len(names)
    else:
        if not isinstance(marked, (list, tuple)):
            raise error("marked must be a list of state names", "marked")
        marks = [0] * len(names)
        for k, m in enumerate(marked):
            if not isinstance(m, str) or m not in names:
                raise error(f"marked state {m!r} is not a state", f"marked[{k}]")
            marks[names[m]] = 1
    if not event_names:
        raise error("the task has no events", "transitions")
    alphabet = Events(tuple(event_names))
    seen: set[tuple[int, int, int]] = set()
    edges = []
    for src, ev, dst in triples:
        if (src, ev, dst) not in seen:
            seen.add((src, ev, dst))
            edges.append(Edge(src, 1 << ev, dst, 0))
    return Automaton(
        alphabet=alphabet,
        num_states=len(names),
        initial=(init,),
        edges=tuple(edges),
        state_marks=tuple(marks),
        semantics="finite",
        state_names=tuple(names),
        name=name,
    )


def _event_sets(value: Any, error: Any, key: str) -> tuple[tuple[str, ...], ...]:
    if not isinstance(value, (list, tuple)) or not value:
        raise error("local_event_sets must be a non-empty list of lists of events", key)
    out = []
    for k, s in enumerate(value):
        if not isinstance(s, (list, tuple)) or not all(isinstance(e, str) and e for e in s):
            raise error("each local event set is a list of event names", f"{key}[{k}]")
        out.append(tuple(dict.fromkeys(s)))
    return tuple(out)


def _load_json(path: Path, text: str) -> TaskInput:
    file = str(path)
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as exc:
        raise SpecError(
            f"JSON syntax error: {exc.msg}", file=file, line=exc.lineno, column=exc.colno
        ) from None
    except RecursionError:
        raise SpecError(
            "the JSON text is nested too deeply (a task file holds one flat object)",
            file=file,
            line=1,
        ) from None

    def error(message: str, key: str) -> SpecError:
        top = key.split("[")[0]
        return SpecError(message, file=file, line=_json_line(text, top), key=key)

    if not isinstance(doc, dict):
        raise SpecError("a JSON task file holds one object", file=file, line=1)
    allowed = {
        "events",
        "states",
        "initial",
        "transitions",
        "marked",
        "local_event_sets",
        "name",
        "agents",
    }
    for key in doc:
        if key not in allowed:
            raise error(f"unknown key {key!r}; expected one of {sorted(allowed)}", key)
    for key in ("initial", "transitions", "local_event_sets"):
        if key not in doc:
            raise SpecError(f"the key {key!r} is missing", file=file, key=key)
    events = doc.get("events")
    if events is not None and not (
        isinstance(events, list) and all(isinstance(e, str) and e for e in events)
    ):
        raise error("events must be a list of names", "events")
    name = doc.get("name")
    if name is not None and not (isinstance(name, str) and name.strip()):
        raise error(f"name must be a non-empty string, not {name!r:.40}", "name")
    aut = automaton_from_table(
        initial=doc["initial"],
        transitions=doc["transitions"],
        marked=doc.get("marked"),
        states=doc.get("states"),
        events=events,
        name=name or path.stem,
        error=error,
    )
    sets = _event_sets(doc["local_event_sets"], error, "local_event_sets")
    agents = doc.get("agents") or [f"agent {i + 1}" for i in range(len(sets))]
    if not isinstance(agents, list) or len(agents) != len(sets):
        raise error("agents must name one agent per local event set", "agents")
    for k, agent in enumerate(agents):
        if not isinstance(agent, str) or not agent.strip():
            raise error(
                f"an agent is named by a non-empty string, not {agent!r:.40}", f"agents[{k}]"
            )
    if len(set(agents)) != len(agents):
        raise error("the agents' names must differ", "agents")
    return TaskInput(aut, sets, tuple(agents), file)


def _load_toml(path: Path) -> TaskInput:
    from ltlkit.spec import load_mission

    mission = load_mission(path)
    if mission.task is None:
        raise SpecError(
            "the spec has no [task] table (a formula or an automaton)", file=str(path), key="task"
        )
    found = task_from_mission(mission)
    assert found is not None
    return found


def task_from_mission(mission: Mission) -> TaskInput | None:
    """A_S and the local event sets of a loaded mission (None when it has no ``[task]``).

    Works on the mission value itself, so missions built in memory work too.
    """
    task = mission.task
    if task is None:
        return None
    file = mission.file or mission.name
    sets = []
    for k, robot in enumerate(mission.robots):
        if robot.events is None:
            raise mission.spec_error(
                f"robot {robot.name} has no local event set (events = [...])", f"robots[{k}]"
            )
        sets.append(tuple(dict.fromkeys(robot.events)))
    allowed = {"formula", "events", "automaton", "description", "reconstruction", "max_states"}
    for key in task:
        if key not in allowed:
            raise mission.spec_error(
                f"unknown key {key!r} in [task]; expected one of {sorted(allowed)}", f"task.{key}"
            )
    union = list(dict.fromkeys(e for s in sets for e in s))
    events = union
    if "events" in task:
        given = task["events"]
        if not isinstance(given, (list, tuple)) or not all(
            isinstance(e, str) and e.strip() for e in given
        ):
            raise mission.spec_error(
                f'task.events must be a list of event names such as ["a", "b"], not {given!r:.60}',
                "task.events",
            )
        events = list(dict.fromkeys(given))
    if ("formula" in task) == ("automaton" in task):
        raise mission.spec_error("[task] needs exactly one of formula or [task.automaton]", "task")
    notes: list[str] = []
    if "formula" in task:
        from ltlkit.ltl.parser import parse
        from ltlkit.translation.task import task_automaton

        formula = task["formula"]
        if not isinstance(formula, str):
            raise mission.spec_error("task.formula must be a string", "task.formula")
        line = mission.source.line_of("task.formula")
        f = parse(formula, source=file, line_offset=(line or 1) - 1)
        built = task_automaton(f, events)
        aut = built.automaton
        notes.append(built.explanation)
    else:
        table = task["automaton"]
        if not isinstance(table, Mapping):
            raise mission.spec_error("[task.automaton] must be a table", "task.automaton")
        for key in table:
            if key not in ("initial", "transitions", "marked", "states"):
                raise mission.spec_error(
                    f"unknown key {key!r} in [task.automaton]", f"task.automaton.{key}"
                )
        for key in ("initial", "transitions"):
            if key not in table:
                raise mission.spec_error(f"[task.automaton] needs {key}", "task.automaton")

        def error(message: str, key: str) -> SpecError:
            return mission.spec_error(message, f"task.automaton.{key}")

        aut = automaton_from_table(
            initial=table["initial"],
            transitions=table["transitions"],
            marked=table.get("marked"),
            states=table.get("states"),
            events=events,
            name=mission.name,
            error=error,
        )
    max_states = None
    if "max_states" in task:
        from ltlkit.spec.schema import check_integer

        max_states = check_integer(task["max_states"], "task.max_states", mission.spec_error,
                                   low=1)
    return TaskInput(aut, tuple(sets), mission.robot_names(), file, tuple(notes), max_states)


def _load_hoa(path: Path, text: str, local: Sequence[Sequence[str]] | None) -> TaskInput:
    from ltlkit.formats import from_hoa

    if not local:
        raise SpecError(
            "a HOA task needs the local event sets: give --robot-events E1,E2,... once per robot",
            file=str(path),
        )
    aut = from_hoa(text, source=str(path), semantics="events")
    if aut.semantics == "omega":
        # A Büchi task: its accepting states are read as marked states (see decompose).
        aut = aut.replace(
            semantics="finite",
            num_sets=0,
            edges=tuple(e._replace(marks=0) for e in aut.edges),
            state_marks=tuple(1 if m & 1 else 0 for m in aut.state_marks),
        )
    sets = tuple(tuple(dict.fromkeys(s)) for s in local)
    return TaskInput(
        aut,
        sets,
        tuple(f"agent {i + 1}" for i in range(len(sets))),
        str(path),
        ("Büchi acceptance read as marking",),
    )


def load_task(path: str | Path, *, local: Sequence[Sequence[str]] | None = None) -> TaskInput:
    """Load A_S and the local event sets from a TOML spec, a JSON automaton or a HOA file.

    ``local`` overrides (for HOA: supplies) the local event sets.
    """
    p = Path(path)
    if p.suffix == ".toml":
        result = _load_toml(p)
    else:
        try:
            text = p.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise SpecError(f"cannot read the task file: {exc}", file=str(p)) from None
        if p.suffix == ".json":
            result = _load_json(p, text)
        elif p.suffix == ".hoa" or text.lstrip().startswith("HOA:"):
            result = _load_hoa(p, text, local)
        else:
            raise SpecError(
                "unknown task file type: expected a .toml spec, a .json automaton or a .hoa file",
                file=str(p),
            )
    if local and p.suffix != ".hoa":
        sets = tuple(tuple(dict.fromkeys(s)) for s in local)
        agents = (
            result.agents
            if len(result.agents) == len(sets)
            else tuple(f"agent {i + 1}" for i in range(len(sets)))
        )
        result = TaskInput(result.task, sets, agents, result.source, result.notes)
    return result
