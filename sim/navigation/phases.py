"""The phases of a navigation run (``docs/navigation.md``, "Execution"): what a robot
does at a region (:func:`decide`), entering one (:func:`arrive`), taking task events
(:func:`take_events`, a rendezvous emitted once when every partner is there) and
trying a lane (:func:`try_lane`, where failures are drawn).  Each is a function of the
run state and one robot's record.
"""

from __future__ import annotations

import heapq

from sim.navigation.replan import replan
from sim.navigation.result import Incident, Step, TakenEvent
from sim.navigation.state import RunState, Walker, lane_of

__all__ = ["decide", "arrive", "take_events", "try_lane", "hold", "wake", "stop"]


def stop(st: RunState, reason: str) -> None:
    """End the run: it cannot complete, for ``reason``."""
    if not st.stop:
        st.stop = reason


def hold(st: RunState, w: Walker, mode: str, until: float = 0.0) -> None:
    """``w`` holds still in ``mode`` (woken at ``until`` if that is later than now)."""
    w.mode, w.until, w.check_at = mode, until, float("inf")
    w.waiting = None
    st.world.command(w.index, 0.0, 0.0)
    if until > st.t:
        heapq.heappush(st.pending, (until, w.index))


def wake(st: RunState, w: Walker) -> None:
    """``w`` goes on at the next step."""
    w.mode, w.until = "idle", st.t
    heapq.heappush(st.pending, (st.t, w.index))


def decide(st: RunState, w: Walker) -> None:
    """``w`` stands at its region: take its events there, then start its next move,
    stay, wait, or finish."""
    setup = st.setup
    for _ in range(10_000):
        if st.stop:
            return
        if w.events_at and not take_events(st, w):
            return
        if w.k >= len(w.path) - 1:
            hold(st, w, "done")
            return
        nxt = w.path[w.k + 1]
        if nxt == w.region:  # a stay: the robot reads its region's letter again
            _advance(st, w, nxt, "stay")
            continue
        gate = setup.atom_gates.get(w.name)
        if gate is not None and not gate.allows(w.before, w.region, nxt):
            why = replan(st, w, set(), "its automaton does not allow the move")
            if why is not None:
                stop(st, f"{w.name} cannot go on from {setup.workspace.names[w.region]}: {why}")
                return
            continue
        outcome = try_lane(st, w, nxt)
        if outcome == "go":
            w.mode, w.target = "drive", nxt
            w.best, w.progress_at, w.check_at = float("inf"), st.t, st.t
            w.last = st.world.position(w.index)
            return
        if outcome != "replanned":
            return
    stop(st, f"{w.name} stays at {setup.workspace.names[w.region]} for ever (no move)")


def _advance(st: RunState, w: Walker, region: int, kind: str) -> None:
    gate = st.setup.atom_gates.get(w.name)
    if gate is not None:
        w.before = gate.read(w.before, w.region)
    w.region, w.k, w.taken = region, w.k + 1, 0
    w.steps.append(Step(st.t, st.setup.workspace.names[region], kind))


def arrive(st: RunState, w: Walker) -> None:
    """``w`` has entered the region it drove to (or is back at its own)."""
    if w.returning:
        w.returning = False
    else:
        _advance(st, w, w.target, "enter")
    w.target = -1
    decide(st, w)


def take_events(st: RunState, w: Walker) -> bool:
    """Take the events of ``w``'s step that its automaton allows; False when it must
    wait (for rendezvous partners, or for its group's A_S)."""
    task = st.setup.task
    assert task is not None
    gate = task.gates[w.name]
    while w.taken < len(w.at_step):
        e = w.at_step[w.taken]
        q = st.group_q.get(gate.group, gate.initial) if gate.shared else w.q
        if gate.step(q, e) is None:
            if gate.shared:
                _wait(st, w, "gate", f"its group's A_S does not allow {e} yet")
                return False
            why = replan(st, w, set(), f"its P_i does not allow {e}")
            if why is not None:
                stop(st, f"{w.name} cannot go on: {why}")
                return False
            continue
        partners = task.bindings.partners(e)
        ready = st.ready.setdefault(e, {})
        ready.setdefault(w.index, st.t)
        index = {name: i for i, name in enumerate(st.setup.names)}
        if not all(index[p] in ready for p in partners):
            _wait(st, w, "partner", f"waits at {st.setup.workspace.names[w.region]} for the "
                  f"partners of {e}")
            return False
        _fire(st, e, [st.robots[index[p]] for p in partners], w)
    return True


def _wait(st: RunState, w: Walker, mode: str, detail: str) -> None:
    """``w`` waits in ``mode`` (a partner's wait is logged when the event fires)."""
    if w.mode != mode and mode == "gate":
        w.incidents.append(Incident(st.t, w.name, mode, detail))
    hold(st, w, mode)


def _fire(st: RunState, e: str, walkers: list[Walker], me: Walker) -> None:
    """Emit ``e`` once for all its robots; the others go on at the next step."""
    task = st.setup.task
    assert task is not None
    ready = st.ready.pop(e, {})
    t = st.t
    waits = tuple(t - ready.get(p.index, t) for p in walkers)
    region = st.setup.workspace.names[me.region]
    st.log.append(TakenEvent(t, e, region, tuple(p.name for p in walkers), waits))
    done_groups: set[int] = set()
    for p, waited in zip(walkers, waits, strict=True):
        gate = task.gates[p.name]
        if gate.shared:
            if gate.group not in done_groups:
                q = st.group_q.get(gate.group, gate.initial)
                st.group_q[gate.group] = gate.step(q, e)  # type: ignore[assignment]
                done_groups.add(gate.group)
        else:
            nxt = gate.step(p.q, e)
            assert nxt is not None
            p.q = nxt
        p.events.append(e)
        p.taken += 1
        if waited > 0:
            p.incidents.append(Incident(t, p.name, "partner", f"waited for {e}", waited))
        if p is not me:
            wake(st, p)
    for g in done_groups:  # robots waiting for their group's A_S try again
        for other in st.robots:
            if other.mode == "gate" and task.gates[other.name].group == g:
                wake(st, other)


def try_lane(st: RunState, w: Walker, nxt: int) -> str:
    """May ``w`` take the lane to ``nxt`` now?  ``go``; ``replanned`` (a new agenda);
    ``wait`` (broken down, or its lane blocked with no way round); ``stop``."""
    setup, s = st.setup, st.setup.settings
    lane = lane_of(w.region, nxt)
    names = setup.workspace.names
    if st.blocked.get(lane, 0.0) <= st.t:
        st.blocked.pop(lane, None)
        if s.failures and st.rng.random() < s.block_rate:
            until = st.t + s.block_time * st.rng.uniform(0.5, 1.5)
            st.blocked[lane] = until
            w.incidents.append(Incident(st.t, w.name, "blocked", f"lane {names[w.region]}–"
                                        f"{names[nxt]} blocked", until - st.t))
        elif s.failures and st.rng.random() >= setup.reliabilities[w.index]:
            if setup.reliabilities[w.index] <= 0:
                stop(st, f"{w.name} broke down for good at {names[w.region]} (reliability 0)")
                return "stop"
            repair = s.repair_time * st.rng.uniform(0.5, 1.5)
            w.incidents.append(Incident(st.t, w.name, "breakdown", f"at {names[w.region]}, "
                                        f"repaired in {repair:.1f} s", repair))
            hold(st, w, "repair", st.t + repair)
            return "wait"
        else:
            return "go"
    why = replan(st, w, set(), f"lane {names[w.region]}–{names[nxt]} blocked")
    if why is None:
        return "replanned"
    until = st.blocked[lane]
    w.incidents.append(Incident(st.t, w.name, "lane", f"no way round the blocked lane to "
                                f"{names[nxt]}: waits for it", until - st.t))
    hold(st, w, "lane", until)
    return "wait"
