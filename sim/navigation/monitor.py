"""The monitor (``docs/navigation.md``, "The monitor"): reads a finished run's trace
on its own, with none of the executor's state.

* A robot's task over atoms: the regions it started at, entered and stayed at give a
  word; the run ends with ``turns`` turns of its last plan's suffix ``v``, so the lasso
  is everything up to the start of the last turn, then ``v`` repeated for ever.  It is
  accepted when the lasso satisfies the formula (:func:`ltlkit.ltl.semantics.satisfies`,
  no automaton).  On a rejection, the first step after which the task's automaton has
  no state left from which it could accept is named (region, time, states before).
* A global task: the timed trace of task events is read by A_S of each group, and
  each robot's own events by its P_i; accepted when every monitor ends in a marked
  state.  A recurrence group's A_S (deterministic Büchi) must end in an accepting
  state it was in before: the events since then, repeated for ever, are accepted.
  Region entries that are no task event are left out (and listed).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from ltlkit.automata.alphabet import Propositional
from ltlkit.ltl.formula import Formula
from ltlkit.ltl.semantics import Lasso, satisfies
from ltlkit.planning.workspace import Workspace
from sim.navigation.result import NavigationResult, Verdict

__all__ = ["check_walk", "check_events", "check_recurrence", "monitor"]


def check_walk(
    robot: str, formula: Formula, ws: Workspace, walk: Sequence[tuple[float, str]],
    suffix: Sequence[str], turns: int,
) -> tuple[bool, str]:
    """Is robot's ``walk`` (``(time, region)`` for each step) a legal walk that ends in
    ``turns`` turns of ``suffix`` and whose lasso satisfies ``formula``?  With a line."""
    names = [r for _, r in walk]
    index = ws.index
    for (t, a), (_, b) in zip(walk, walk[1:], strict=False):
        if b != a and not any(s == index[b] for s, _ in ws.out[index[a]]):
            return False, f"{robot}: REJECTED: at {t:.2f} s, {a} -> {b} is no move"
    n = len(suffix)
    if n == 0 or len(names) < n * turns or names[len(names) - n * turns:] != list(suffix) * turns:
        return False, (f"{robot}: REJECTED: the walk does not end in {turns} turns of its "
                       f"suffix {' '.join(suffix)}")
    sigma = Propositional(formula.atoms())
    known = set(sigma.names)

    def letter(region: str) -> int:
        return sigma.letter_of(ws.regions[index[region]].atoms & known)

    lasso = Lasso(tuple(letter(r) for r in names[: len(names) - n]),
                  tuple(letter(r) for r in suffix))
    shown = f"{len(names) - n} steps, then ({' '.join(suffix)})^ω"
    if satisfies(formula, lasso, sigma):
        return True, f"{robot}: accepted: {shown} satisfies {formula}"
    where = _dead_end(formula, walk, letter)
    return False, f"{robot}: REJECTED: {shown} does not satisfy {formula}{where}"


def _dead_end(formula: Formula, walk: Sequence[tuple[float, str]], letter) -> str:  # type: ignore[no-untyped-def]
    """Where the task's automaton is left with no state that can still accept."""
    from ltlkit.planning.product import buchi_of
    from ltlkit.translation.translator import translate

    aut = buchi_of(translate(formula))
    sigma = aut.alphabet
    states = set(aut.initial)
    for t, region in walk:
        here = letter(region)
        nxt = {e.dst for q in states for e in aut.out[q] if sigma.contains(e.label, here)}
        if not nxt:
            return (f"; at {t:.2f} s at {region} the automaton had no move from states "
                    f"{sorted(states)}")
        states = nxt
    return ""


def _read(
    label: str, aut, trace: Sequence[tuple[float, str]]  # type: ignore[no-untyped-def]
) -> tuple[list[int], str]:
    """The states the deterministic event automaton ``aut`` passes reading the events of
    ``trace`` it knows (the initial state first), and a rejection line ("" if none)
    naming the event without a move, its time and the state."""
    from ltlkit.planning.event_search import transitions

    delta = transitions(aut)
    known = set(aut.alphabet.names)
    seen = [aut.initial[0]]
    for t, e in trace:
        if e not in known:
            continue
        nxt = delta[seen[-1]].get(e)
        if nxt is None:
            return seen, (f"{label}: REJECTED: {e} at {t:.2f} s has no transition from "
                          f"state {_name(aut, seen[-1])}")
        seen.append(nxt)
    return seen, ""


def check_events(
    label: str, aut, trace: Sequence[tuple[float, str]]  # type: ignore[no-untyped-def]
) -> tuple[bool, str]:
    """Does the deterministic event automaton ``aut`` read the events of ``trace`` it
    knows into a marked state?  With a line naming, on a rejection, the event, its
    time and the state."""
    seen, rejected = _read(label, aut, trace)
    if rejected:
        return False, rejected
    q = seen[-1]
    if not aut.state_marks[q] & 1:
        return False, f"{label}: REJECTED: the trace ends in state {_name(aut, q)}, not marked"
    return True, (f"{label}: accepted ({len(seen) - 1} events, ends in marked state "
                  f"{_name(aut, q)})")


def check_recurrence(
    label: str, aut, trace: Sequence[tuple[float, str]]  # type: ignore[no-untyped-def]
) -> tuple[bool, str]:
    """Is the trace of a deterministic Büchi ``aut``'s events ``u · v`` with
    ``u · v^ω`` accepted: it ends in an accepting state it was in before, ``v`` the
    events since then?  With a line naming, on a rejection, the event, its time and
    the state, or the state the trace ended in."""
    seen, rejected = _read(label, aut, trace)
    if rejected:
        return False, rejected
    q = seen[-1]
    if not aut.state_marks[q] & 1 or q not in seen[:-1]:
        return False, (f"{label}: REJECTED: the trace ends in state {_name(aut, q)}, not an "
                       "accepting state it was in before (no cycle through an accepting state)")
    j = len(seen) - 2 - seen[-2::-1].index(q)
    return True, (f"{label}: accepted ({len(seen) - 1} events; the last {len(seen) - 1 - j} "
                  f"repeated for ever pass accepting state {_name(aut, q)})")


def _name(aut, q: int) -> str:  # type: ignore[no-untyped-def]
    return aut.state_names[q] if aut.state_names else str(q)


def monitor(mission, result: NavigationResult) -> Verdict | None:  # type: ignore[no-untyped-def]
    """The verdict on ``result``'s trace (None when the run did not complete: a run
    that stopped is not judged)."""
    if not result.completed:
        return None
    from ltlkit.planning.workspace_read import workspace_from_mission

    ws = workspace_from_mission(mission)
    assert ws is not None
    if result.kind == "global":
        return _global(mission, ws, result)
    from ltlkit.ltl.parser import parse

    lines: list[str] = []
    ok = True
    for robot, run in zip(mission.robots, result.robots, strict=True):
        if robot.task is None:
            continue
        good, line = check_walk(robot.name, parse(robot.task), ws,
                                [(s.time, s.region) for s in run.steps], run.suffix,
                                result.turns)
        ok, lines = ok and good, [*lines, line]
    reason = next((x for x in lines if "REJECTED" in x), "")
    return Verdict(ok, tuple(lines), reason)


def _global(mission, ws: Workspace, result: NavigationResult) -> Verdict:  # type: ignore[no-untyped-def]
    from ltlkit.decomposition.checker import decompose
    from ltlkit.planning.team import global_task

    bindings, groups, _ = global_task(mission, ws)
    trace = sorted(((e.time, e.event) for e in result.events), key=lambda x: x[0])
    own: Mapping[str, list[tuple[float, str]]] = {
        r.name: [(e.time, e.event) for e in result.events if r.name in e.robots]
        for r in mission.robots
    }
    lines: list[str] = []
    ok = True
    for group in groups:
        check = check_recurrence if group.kind == "deterministic-büchi" else check_events
        good, line = check(f"A_S of {group.label}", group.automaton, trace)
        ok, lines = ok and good, [*lines, line]
        if len(group.robots) < 2:
            continue
        report = decompose(group.automaton, [bindings.local[r] for r in group.robots],
                           agents=group.robots, projection="observer")
        for sub in report.subtasks if report.decomposable else ():
            good, line = check(f"P_i of {sub.agent}", sub.automaton, own[sub.agent])
            ok, lines = ok and good, [*lines, line]
    events = set(bindings.events)
    entries = sorted({f"{r.name} at {s.region}" for r in result.robots for s in r.steps})
    left = tuple(x for x in entries if x not in events)
    reason = next((x for x in lines if "REJECTED" in x), "")
    return Verdict(ok, tuple(lines), reason, left)
