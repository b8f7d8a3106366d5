"""The runtime monitor: the trace against A_S, and each robot's projection against P_i.

Seed §3.1: the task automaton A_S is decomposed into subtasks P_i = P_{E_i}(A_S), one
per robot (:func:`ltlkit.decomposition.decompose`).  While a run goes on, every event is
fed to a :class:`TraceMonitor` for A_S and, if it is one of robot i's events E_i, to
robot i's monitor for P_i.  Each is a deterministic finite automaton read step by
step: an event with no transition from the current state rejects the trace there, and
the rejection names the event, its time, the state and the events the state allowed.
At the end a trace is accepted when it was never rejected and ends in a marked state
(the task is done); otherwise it is reported as incomplete in its last state.

The alphabet: an event the task does not name (not in A_S's alphabet: e.g. ``h1``,
``FWD`` or ``r`` when no robot's E_i holds them) is no task event.  A_S leaves it out,
as each P_i leaves out the events outside E_i, and the verdict lists the events left
out.  A task that names them (``specs/box_pushing.toml``) has them checked.

:func:`task_monitor` builds the monitors of a mission with a ``[task]`` table: A_S
from the formula or the explicit automaton, the local event sets from the robots'
``events``, the subtasks from the decomposition checker.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from ltlkit.automata.automaton import Automaton
from ltlkit.decomposition import DecompositionReport
from ltlkit.errors import AutomatonError, LtlkitError
from ltlkit.spec import Mission

__all__ = [
    "Rejection",
    "TraceVerdict",
    "MonitorVerdict",
    "TraceMonitor",
    "TaskMonitor",
    "task_of",
    "task_monitor",
    "check_trace",
]


@dataclass(frozen=True)
class Rejection:
    """The first event an automaton could not take: its position in the (projected)
    trace, time, name, the state it arrived in and what that state allowed."""

    index: int
    time: float
    event: str
    state: str
    expected: tuple[str, ...]

    def text(self) -> str:
        allowed = ", ".join(repr(e) for e in self.expected) or "nothing"
        return (
            f"event {self.index + 1} {self.event!r} at t = {self.time:.2f} s is not allowed "
            f"in state {self.state} (allowed: {allowed})"
        )


@dataclass(frozen=True)
class TraceVerdict:
    """One automaton's verdict on its (projected) trace."""

    name: str
    accepted: bool
    steps: int
    state: str
    rejection: Rejection | None = None

    @property
    def incomplete(self) -> bool:
        """Not rejected, but the trace ended before the task was done."""
        return self.rejection is None and not self.accepted

    def text(self) -> str:
        if self.accepted:
            return f"{self.name}: accepted ({self.steps} events, ends in {self.state})"
        if self.rejection is not None:
            return f"{self.name}: REJECTED: {self.rejection.text()}"
        return f"{self.name}: INCOMPLETE: {self.steps} events end in {self.state}, not marked"


@dataclass(frozen=True)
class MonitorVerdict:
    """A_S's verdict on the global trace and each robot's P_i on its projection."""

    task: TraceVerdict
    robots: tuple[TraceVerdict, ...]
    #: the events of the trace that the task does not name (left out), first seen first
    left_out: tuple[str, ...] = ()

    @property
    def accepted(self) -> bool:
        return self.task.accepted and all(v.accepted for v in self.robots)

    @property
    def first_rejection(self) -> tuple[str, Rejection] | None:
        """The earliest rejection (by time, then A_S first): who rejected and where."""
        found = [
            (v.rejection.time, k, v)
            for k, v in enumerate((self.task, *self.robots))
            if v.rejection is not None
        ]
        if not found:
            return None
        _, _, v = min(found, key=lambda item: (item[0], item[1]))
        assert v.rejection is not None
        return v.name, v.rejection

    def left_out_text(self) -> str | None:
        """``left out (not task events): h1, r``, or None when nothing was left out."""
        return "left out (not task events): " + ", ".join(self.left_out) if self.left_out else None

    def text(self) -> str:
        lines = [v.text() for v in (self.task, *self.robots)]
        extra = self.left_out_text()
        return "\n".join(lines if extra is None else [*lines, extra])


class TraceMonitor:
    """Reads events into a deterministic finite-word automaton, one at a time.

    ``events``: the events this automaton watches (a robot's E_i); others are skipped.
    ``None``: it watches its alphabet; other events are skipped and listed in
    ``left_out``.
    """

    def __init__(self, automaton: Automaton, name: str, events: Iterable[str] | None = None):
        if not automaton.is_deterministic or len(automaton.initial) != 1:
            raise AutomatonError(f"the monitor of {name} needs a deterministic automaton")
        index = automaton.alphabet.index
        self.name = name
        self.automaton = automaton
        self.watch = frozenset(automaton.alphabet.names if events is None else events)
        #: events outside ``watch`` seen in the trace, first seen first
        self.left_out: dict[str, None] = {}
        self.delta: dict[tuple[int, str], int] = {}
        names = automaton.alphabet.names
        for e in automaton.edges:
            for letter in automaton.alphabet.letters_of(e.label):
                self.delta[(e.src, names[letter])] = e.dst
        self._names = names
        self._index = index
        self.state = automaton.initial[0]
        self.steps = 0
        self.rejection: Rejection | None = None

    def allowed(self, state: int) -> tuple[str, ...]:
        return tuple(e for e in self._names if (state, e) in self.delta)

    def feed(self, time: float, event: str) -> Rejection | None:
        """Take one event; returns the rejection if this event is the offending one."""
        if event not in self.watch:
            self.left_out[event] = None
            return None
        if self.rejection is not None:
            return None
        nxt = self.delta.get((self.state, event))
        if nxt is None:
            self.rejection = Rejection(
                self.steps,
                time,
                event,
                self.automaton.state_label(self.state),
                self.allowed(self.state),
            )
            return self.rejection
        self.state = nxt
        self.steps += 1
        return None

    def verdict(self) -> TraceVerdict:
        marked = bool(self.automaton.state_marks[self.state] & 1)
        return TraceVerdict(
            name=self.name,
            accepted=self.rejection is None and marked,
            steps=self.steps,
            state=self.automaton.state_label(self.state),
            rejection=self.rejection,
        )


class TaskMonitor:
    """A_S and every robot's P_i, fed together."""

    def __init__(
        self,
        task: Automaton,
        subtasks: Sequence[tuple[str, Automaton, Sequence[str]]],
    ) -> None:
        self.task = TraceMonitor(task, "A_S")
        self.robots = tuple(TraceMonitor(a, f"P({name})", events) for name, a, events in subtasks)

    def feed(self, time: float, event: str) -> None:
        self.task.feed(time, event)
        for m in self.robots:
            m.feed(time, event)

    def verdict(self) -> MonitorVerdict:
        return MonitorVerdict(
            self.task.verdict(),
            tuple(m.verdict() for m in self.robots),
            tuple(self.task.left_out),
        )


def task_of(mission: Mission) -> tuple[Automaton, tuple[tuple[str, ...], ...]] | None:
    """A_S and the local event sets of a mission with a ``[task]`` table (None without);
    see :func:`ltlkit.decomposition.task_input.task_from_mission`."""
    from ltlkit.decomposition.task_input import task_from_mission

    found = task_from_mission(mission)
    if found is None:
        return None
    return found.task, found.local_event_sets


def task_monitor(
    mission: Mission, report: DecompositionReport | None = None
) -> TaskMonitor | None:
    """The monitors of ``mission``'s task (None if it has no ``[task]``), built from
    ``report`` when the mission was already checked, else from a new check.

    Raises :class:`LtlkitError` if the task does not decompose: there are then no
    subtasks P_i whose composition is A_S to hold the robots to.
    """
    from ltlkit.decomposition import decompose

    if report is None:
        found = task_of(mission)
        if found is None:
            return None
        automaton, sets = found
        report = decompose(automaton, sets, agents=mission.robot_names())
    if not report.decomposable:
        failed = [c.name for c in (*report.conditions, report.marking) if not c.holds]
        raise LtlkitError(
            f"the task of mission '{mission.name}' does not decompose over the robots' "
            f"local event sets ({', '.join(failed)} fail): check it with 'ltlkit check'"
        )
    return TaskMonitor(
        report.task,
        [(s.agent, s.automaton, s.events) for s in report.subtasks],
    )


def check_trace(monitor: TaskMonitor, trace: Iterable[tuple[float, str]]) -> MonitorVerdict:
    """Feed a whole trace to a fresh ``monitor`` and return the verdict."""
    for time, event in trace:
        monitor.feed(time, event)
    return monitor.verdict()
