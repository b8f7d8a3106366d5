"""Planning again from the state a robot is in (``docs/navigation.md``, "Failures and
replanning").

* A robot with its own task over atoms: the least-cost lasso from its region over the
  workspace without the blocked lanes, from its automaton state set
  (``optimal_walk(ws, aut.replace(initial=before), region)``).  The walk driven so far
  followed by the new plan is certified on lasso semantics before it is used.
* A robot of a global task: a new route of its P_i from its P_i state, restricted to
  take its remaining shared events in the order it had promised its partners
  (:func:`ltlkit.planning.team_plans.sequenced`), so the rendezvous still match and
  their times adjust at run time.  A robot of a group planned on the team product
  shares the group's A_S state: the whole team plans again on the team product from its
  joint state (its A_S state, where each member stands or is driving to).
"""

from __future__ import annotations

import heapq
from dataclasses import replace

from ltlkit.automata.alphabet import Propositional
from ltlkit.ltl.semantics import Lasso, satisfies
from ltlkit.planning.event_search import cosafe_route
from ltlkit.planning.single import NoWalk, optimal_walk
from ltlkit.planning.team_plans import sequenced
from ltlkit.planning.workspace import Workspace
from sim.navigation.gates import AtomGate
from sim.navigation.recurrence import recurrence_agenda
from sim.navigation.result import Incident
from sim.navigation.state import Lane, RunState, Walker, lane_of

__all__ = ["open_workspace", "replan", "certified", "atom_path", "route_agenda"]

#: Bound on the product states of one replan.
REPLAN_STATES = 400_000


def open_workspace(ws: Workspace, closed: set[Lane]) -> Workspace:
    """``ws`` without the moves along the ``closed`` lanes."""
    if not closed:
        return ws
    return replace(ws, moves=tuple(m for m in ws.moves if lane_of(m.src, m.dst) not in closed))


def atom_path(prefix: tuple[int, ...], suffix: tuple[int, ...], turns: int) -> tuple[int, ...]:
    """A robot's agenda over atoms: the prefix, then ``turns`` turns of the suffix."""
    return prefix + suffix * turns


def route_agenda(
    regions: tuple[int, ...], events: tuple[tuple[int, str], ...]
) -> tuple[tuple[str, ...], ...]:
    """The events to take at each step of ``regions`` (``events``: ``(step, event)``)."""
    at: list[list[str]] = [[] for _ in regions]
    for k, e in events:
        at[k].append(e)
    return tuple(tuple(x) for x in at)


def certified(gate: AtomGate, ws: Workspace, walked: list[int], prefix: tuple[int, ...],
              cycle: tuple[int, ...]) -> bool:
    """Does ``walked`` (up to, without, the new prefix's start) then ``prefix ·
    cycle^ω`` satisfy the task?"""
    sigma = Propositional(gate.formula.atoms())
    names = set(sigma.names)

    def letters(path: list[int] | tuple[int, ...]) -> tuple[int, ...]:
        return tuple(sigma.letter_of(ws.regions[s].atoms & names) for s in path)

    return satisfies(gate.formula, Lasso(letters(walked) + letters(prefix), letters(cycle)),
                     sigma)


def replan(st: RunState, w: Walker, avoid: set[Lane], why: str) -> str | None:
    """Give ``w`` a new agenda from where it stands, avoiding the blocked lanes and
    ``avoid``; None on success, else the reason there is none."""
    setup = st.setup
    closed = {lane for lane, until in st.blocked.items() if until > st.t} | avoid
    ws = open_workspace(setup.workspace, closed)
    if setup.kind == "independent":
        found = _atom_replan(st, w, ws)
    else:
        found = _event_replan(st, w, ws)
    if found is None:
        w.incidents.append(Incident(st.t, w.name, "replan", f"{why}: new plan from "
                                    f"{setup.workspace.names[w.region]}"))
    return found


def _atom_replan(st: RunState, w: Walker, ws: Workspace) -> str | None:
    setup = st.setup
    gate = setup.atom_gates[w.name]
    if not w.before:
        return "its automaton state set is empty"
    aut = gate.automaton.replace(initial=tuple(sorted(w.before)))
    walk = optimal_walk(ws, aut, w.region, beta=setup.beta, max_states=REPLAN_STATES)
    if isinstance(walk, NoWalk):
        return "; ".join(walk.reasons)
    index = setup.workspace.index
    walked = [index[s.region] for s in w.steps][:-1]
    if not certified(gate, setup.workspace, walked, walk.prefix, walk.cycle):
        raise AssertionError(f"the new plan of {w.name} does not satisfy its task")
    w.path = atom_path(walk.prefix, walk.cycle, setup.settings.turns)
    w.events_at = ()
    w.cycle_from, w.suffix = len(walk.prefix), walk.cycle
    w.k, w.taken = 0, 0
    return None


def _event_replan(st: RunState, w: Walker, ws: Workspace) -> str | None:
    task = st.setup.task
    assert task is not None
    gate = task.gates[w.name]
    if gate.shared:
        return _team_replan(st, w, ws)
    aut = gate.automaton.replace(initial=(w.q,))
    if task.groups[gate.group].kind == "deterministic-büchi":
        done = w.turns()
        agenda = recurrence_agenda(ws, aut, task.bindings.offers[w.name], w.region,
                                   max(1, st.setup.settings.turns - done), beta=st.setup.beta,
                                   max_states=REPLAN_STATES)
        if agenda is None:
            return (f"no lasso from {st.setup.workspace.names[w.region]} passes an accepting "
                    "state of its A_S infinitely often")
        w.path, w.events_at = agenda.path, agenda.events_at
        w.cycle_from, w.suffix = agenda.cycle_from, agenda.suffix
        w.k, w.taken, w.turns_before = 0, 0, min(done, st.setup.settings.turns - 1)
        return None
    rest = [e for at in w.events_at[w.k:] for e in at][w.taken:]
    shared = {e for e in task.bindings.local[w.name] if task.bindings.events[e].shared}
    order = [e for e in rest if e in shared]
    if shared:
        aut = sequenced(aut, shared, order)
    route = cosafe_route(ws, aut, task.bindings.offers[w.name], w.region,
                         max_states=REPLAN_STATES)
    if route is None:
        return f"no walk from {st.setup.workspace.names[w.region]} takes its events to a done state"
    w.path, w.events_at = route.regions, route_agenda(route.regions, route.events)
    w.cycle_from, w.suffix = len(route.regions) - 1, route.regions[-1:]
    w.k, w.taken = 0, 0
    return None


def _team_replan(st: RunState, w: Walker, ws: Workspace) -> str | None:
    """A team-product group plans again from its joint state: its A_S state and where
    each member stands (a member driving on goes on to its target first; ``w`` plans
    from its own region)."""
    from ltlkit.planning.team_product import team_route

    setup = st.setup
    task = setup.task
    assert task is not None
    g = task.gates[w.name].group
    group = task.groups[g]
    index = {name: i for i, name in enumerate(setup.names)}
    members = [st.robots[index[r]] for r in group.robots]
    q = st.group_q.get(g, task.gates[w.name].initial)
    onward = {m.name: m.mode == "drive" and not m.returning and m.target >= 0 and m is not w
              for m in members}
    starts = {m.name: m.target if onward[m.name] else m.region for m in members}
    team = team_route(ws, group.automaton.replace(initial=(q,)), group.robots, starts,
                      task.bindings, max_states=REPLAN_STATES)
    if team is None:
        return "its team's product reaches no marked state of A_S from here"
    for m in members:
        route = team.routes[m.name]
        path, at = route.regions, route_agenda(route.regions, route.events)
        if onward[m.name]:
            path, at = (m.region, *path), ((), *at)
        for e in set(task.bindings.local[m.name]):
            st.ready.get(e, {}).pop(m.index, None)
        m.path, m.events_at = path, at
        m.cycle_from, m.suffix = len(path) - 1, path[-1:]
        m.k, m.taken = 0, 0
        if m is not w and m.mode in ("partner", "gate", "done"):
            m.mode, m.until = "idle", st.t
            heapq.heappush(st.pending, (st.t, m.index))
        if m is not w:
            m.incidents.append(Incident(st.t, m.name, "replan", f"its team planned again "
                                        f"after {w.name}'s failure"))
    return None
