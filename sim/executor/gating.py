"""The robots' automata at run time: each robot holds its subtask P_i and gates its actions.

docs/simulation.md, "Gating".  A mission with a ``[task]`` that decomposes gives every
robot its subtask P_i (the decomposition report's observer projection onto E_i).  The
:class:`Gate` keeps each robot's P_i state, advanced by every emitted event of E_i,
and answers two questions for the executor:

- :meth:`Gate.job_allowed`: may a team take a job up?  The job's events (``h<k>``,
  ``FWD``, ``<team> to <b>``, ``<team> on <b>``, ``<b> to 3``) are read by every robot
  that owns one, in order from its state, as far as its P_i defines them; a member
  must allow all of its own but the delivery (which may wait: the push then stops
  short of x3), and every robot's P_i must stay *live* (below).
- :meth:`Gate.ready`: may an event happen now?  Every robot whose E_i holds it must
  allow it and stay live; otherwise the action that leads to it waits.

*Live*: a marked state can still be reached with the boxes left.  A box is delivered
once: its ``<b> to 3`` can happen only while it is open (neither delivered nor given
up) and closes it, and its ``to``/``on`` events only while it is open.  So a formula
task's P_i, which allows every event everywhere, still refuses ``D2 to 3`` before
``D1 to 3`` under ``F("D1 to 3" & F "D2 to 3")``: after it no marked state is left.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from ltlkit.automata.automaton import Automaton
from sim.executor import events as ev

__all__ = ["Gate", "box_of_event"]


def box_of_event(event: str, boxes: Sequence[str]) -> tuple[int, bool] | None:
    """The box an event of the box-pushing action model is about, and whether it is
    the box's delivery (``<b> to 3``); None for other events (``h<k>``, ``FWD``, ``r``)."""
    for k, b in enumerate(boxes):
        if event == ev.delivered(b):
            return k, True
    for k, b in enumerate(boxes):
        if event.endswith(f" to {b}") or event.endswith(f" on {b}"):
            return k, False
    return None


@dataclass(eq=False)
class _Local:
    """One robot's P_i: its transition table, marks, events and current state."""

    robot: int
    name: str
    automaton: Automaton
    events: tuple[str, ...]
    delta: dict[tuple[int, str], int]
    state: int
    #: (state, open boxes of E_i) -> a marked state is reachable
    memo: dict[tuple[int, frozenset[int]], bool] = field(default_factory=dict)

    def marked(self, state: int) -> bool:
        return bool(self.automaton.state_marks[state] & 1)

    def label(self, state: int | None = None) -> str:
        return self.automaton.state_label(self.state if state is None else state)


class Gate:
    """Every gated robot's P_i state (see the module docs)."""

    def __init__(
        self,
        subtasks: Sequence[tuple[str, Automaton, Sequence[str]]],
        robots: Sequence[str],
        boxes: Sequence[str],
    ) -> None:
        index = {name: i for i, name in enumerate(robots)}
        self.boxes = tuple(boxes)
        self.locals: list[_Local] = []
        self.owners: dict[str, list[_Local]] = {}
        #: event -> (box, is its delivery), for the events of some E_i that name a box
        self.about: dict[str, tuple[int, bool]] = {}
        for name, automaton, events in subtasks:
            delta: dict[tuple[int, str], int] = {}
            names = automaton.alphabet.names
            for e in automaton.edges:
                for letter in automaton.alphabet.letters_of(e.label):
                    delta[(e.src, names[letter])] = e.dst
            local = _Local(
                index[name], name, automaton, tuple(events), delta, automaton.initial[0]
            )
            self.locals.append(local)
            for event in local.events:
                self.owners.setdefault(event, []).append(local)
                found = box_of_event(event, self.boxes)
                if found is not None:
                    self.about[event] = found
        self.open = set(range(len(self.boxes)))
        #: something waited for the gate since the last event (the executor then
        #: looks again after each event)
        self.waiting = False

    # ------------------------------------------------------------------ liveness

    def _live(self, local: _Local, state: int, open_boxes: frozenset[int]) -> bool:
        """A marked state of P_i is reachable from ``state`` with ``open_boxes``."""
        key = (state, open_boxes)
        memo = local.memo
        if key in memo:
            return memo[key]
        seen = {key}
        todo = [key]
        found = False
        while todo and not found:
            s, left = todo.pop()
            if local.marked(s):
                found = True
                break
            for e in local.events:
                nxt = local.delta.get((s, e))
                if nxt is None:
                    continue
                about = self.about.get(e)
                after = left
                if about is not None:
                    if about[0] not in left:
                        continue
                    if about[1]:
                        after = left - {about[0]}
                item = (nxt, after)
                if item in memo:
                    if memo[item]:
                        found = True
                        break
                    continue
                if item not in seen:
                    seen.add(item)
                    todo.append(item)
        if found:
            memo[key] = True
        else:
            for item in seen:  # nothing reachable from any of them is marked
                memo[item] = False
        return found

    def _boxes_of(self, local: _Local, open_boxes: Iterable[int]) -> frozenset[int]:
        mine = {about[0] for e in local.events if (about := self.about.get(e)) is not None}
        return frozenset(k for k in open_boxes if k in mine)

    # ------------------------------------------------------------------ questions

    def owns(self, event: str) -> bool:
        return event in self.owners

    def job_allowed(self, events: Sequence[str], members: Iterable[int]) -> bool:
        """May a team with ``members`` (fleet indices) take up a job leading to
        ``events``, in this order?  See the module docs."""
        team = set(members)
        touched: dict[int, list[str]] = {}
        for event in events:
            for local in self.owners.get(event, ()):
                touched.setdefault(id(local), []).append(event)
        for local in self.locals:
            own = touched.get(id(local))
            if own is None:
                continue
            state = local.state
            left = set(self.open)
            for event in own:
                nxt = local.delta.get((state, event))
                about = self.about.get(event)
                if nxt is None or (about is not None and about[0] not in left):
                    if local.robot in team and not (about is not None and about[1]):
                        return False  # a member's automaton does not allow this step
                    break  # the delivery (or a partner's event) waits until allowed
                state = nxt
                if about is not None and about[1]:
                    left.discard(about[0])
            if not self._live(local, state, self._boxes_of(local, left)):
                return False
        return True

    def ready(self, event: str) -> bool:
        """May ``event`` happen now: every owner allows it and stays live."""
        about = self.about.get(event)
        for local in self.owners.get(event, ()):
            nxt = local.delta.get((local.state, event))
            if nxt is None:
                return False
            left = set(self.open)
            if about is not None:
                if about[0] not in left:
                    return False
                if about[1]:
                    left.discard(about[0])
            if not self._live(local, nxt, self._boxes_of(local, left)):
                return False
        return True

    def blocked_by(self, event: str) -> str:
        """Who does not allow ``event`` now, in words (for reasons)."""
        for local in self.owners.get(event, ()):
            if (local.state, event) not in local.delta:
                return f"P({local.name}) does not allow {event!r} in state {local.label()}"
        return f"{event!r} would leave a robot's task undone"

    # ------------------------------------------------------------------ changes

    def advance(self, event: str) -> bool:
        """An event was emitted: its owners move (an owner whose P_i does not define
        it stays: the monitor reports the rejection).  True if some state changed."""
        changed = False
        for local in self.owners.get(event, ()):
            nxt = local.delta.get((local.state, event))
            if nxt is not None and nxt != local.state:
                local.state = nxt
                changed = True
        return changed

    def close(self, k: int) -> None:
        """Box k was delivered or given up: its events cannot happen any more."""
        self.open.discard(k)

    def dead(self) -> str | None:
        """Why the task can no longer be done (a robot's P_i cannot reach a marked
        state with the boxes left), or None."""
        for local in self.locals:
            if not self._live(local, local.state, self._boxes_of(local, self.open)):
                return (
                    f"P({local.name}) cannot reach a marked state from {local.label()} "
                    "with the boxes left"
                )
        return None

    def unfinished(self) -> str | None:
        """A robot whose P_i is not in a marked state, in words, or None."""
        for local in self.locals:
            if not local.marked(local.state):
                return f"P({local.name}) ends in {local.label()}, not marked"
        return None
