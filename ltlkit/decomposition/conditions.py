"""The four decomposition conditions and the marking check (see ``docs/decomposition.md``).

Karimadini & Lin (Automatica 2011; arXiv 1101.2002), the seed's §3.1, eqs. 2-5,
in the exact reading of ``docs/decomposition.md``: quantifiers over the reachable
states of the trimmed A_S; DC1 (choice) and DC2 (order) compare the states that
``e1 e2`` and ``e2 e1`` reach by their futures; DC3 in its language form
``‖ p_i(L) ⊆ L``; DC4 (local determinism) on each robot's ε-closure projection
before determinisation, with the marking respected; the marking check
``L_m = ‖ p_i(L_m)``, which DC1-DC4 ignore.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ltlkit.automata.alphabet import bits
from ltlkit.automata.automaton import Automaton
from ltlkit.automata.bisimulation import bisimulation_classes
from ltlkit.automata.language import shortest_difference
from ltlkit.automata.lts import LTS
from ltlkit.automata.project import epsilon_closure_quotient
from ltlkit.automata.quotient import quotient_by
from ltlkit.decomposition.witnesses import (
    ChoiceWitness,
    InterleavingWitness,
    LocalDeterminismWitness,
    MarkingWitness,
    OrderWitness,
    Witness,
)

__all__ = [
    "Condition",
    "EpsilonView",
    "check_dc1",
    "check_dc2",
    "check_dc3",
    "check_dc4",
    "check_marking",
    "epsilon_view",
]


@dataclass(frozen=True)
class Condition:
    """One decomposition condition: whether it holds and, if not, a witness."""

    name: str
    holds: bool | None  # None: not decided (a resource limit; ``note`` says which)
    witness: Witness | None = None
    note: str = ""

    def text(self) -> str:
        """One line for people."""
        if self.holds is None:
            return f"{self.name}: not decided ({self.note})"
        if self.holds:
            return f"{self.name}: holds" + (f" ({self.note})" if self.note else "")
        return f"{self.name}: FAILS: {self.witness.text() if self.witness else 'no witness'}"


def _successor(aut: Automaton, q: int, event: int) -> int | None:
    for e in aut.out[q]:
        if e.label >> event & 1:  # type: ignore[operator]
            return e.dst
    return None


def _enabled(aut: Automaton, q: int) -> list[int]:
    label = 0
    for e in aut.out[q]:
        label |= e.label  # type: ignore[operator]
    return list(bits(label))


def all_marked(aut: Automaton) -> Automaton:
    """The same automaton with every state marked: only L (defined strings) matters."""
    return aut.replace(state_marks=(1,) * aut.num_states)


def _rooted(aut: Automaton, q: int) -> Automaton:
    return aut.replace(initial=(q,))


def _future_difference(
    aut: Automaton, x: int, y: int, *, marking: bool = False
) -> tuple[str, ...] | None:
    """A shortest string defined from one of x, y and not the other, or (``marking``)
    marked from one and not the other; None when the futures agree."""
    plain = all_marked(aut)
    candidates = [
        shortest_difference(_rooted(plain, x), _rooted(plain, y)),
        shortest_difference(_rooted(plain, y), _rooted(plain, x)),
    ]
    if marking:
        a, b = _rooted(aut, x), _rooted(aut, y)
        candidates += [
            shortest_difference(a, b, marked=True),
            shortest_difference(b, a, marked=True),
        ]
    found = [c for c in candidates if c is not None]
    return min(found, key=len) if found else None


def _co_owned(sets: Sequence[frozenset[int]], e1: int, e2: int) -> bool:
    return any(e1 in s and e2 in s for s in sets)


def check_dc1(aut: Automaton, sets: Sequence[frozenset[int]]) -> Condition:
    """DC1 (choice, seed eq. 2): two enabled events that no robot sees together must
    be possible in either order."""
    names = aut.alphabet.names
    for q in range(aut.num_states):
        enabled = _enabled(aut, q)
        for i, e1 in enumerate(enabled):
            for e2 in enabled[i + 1 :]:
                if _co_owned(sets, e1, e2):
                    continue
                q1, q2 = _successor(aut, q, e1), _successor(aut, q, e2)
                assert q1 is not None and q2 is not None
                for first, second, mid in ((e1, e2, q1), (e2, e1, q2)):
                    if _successor(aut, mid, second) is None:
                        return Condition("DC1", False, ChoiceWitness(
                            state=q,
                            state_name=aut.state_label(q),
                            events=(names[e1], names[e2]),
                            string=(names[first], names[second]),
                            why="both events can happen here and no robot sees both, "
                            "but this order is forbidden",
                        ))
    return Condition("DC1", True)


def check_dc2(aut: Automaton, sets: Sequence[frozenset[int]]) -> Condition:
    """DC2 (order, seed eq. 3): for events no robot sees together, ``e1 e2 s`` is
    defined iff ``e2 e1 s`` is; the two orders must reach states with one future."""
    names = aut.alphabet.names
    # A_S is deterministic: same future (L) <=> same bisimulation class, marks ignored.
    future = bisimulation_classes(all_marked(aut))
    for q in range(aut.num_states):
        for e1 in _enabled(aut, q):
            q1 = _successor(aut, q, e1)
            assert q1 is not None
            for e2 in _enabled(aut, q1):
                if e2 == e1 or _co_owned(sets, e1, e2):
                    continue
                r1 = _successor(aut, q1, e2)
                q2 = _successor(aut, q, e2)
                r2 = _successor(aut, q2, e1) if q2 is not None else None
                assert r1 is not None
                where = {"state": q, "state_name": aut.state_label(q),
                         "events": (names[e1], names[e2])}
                if r2 is None:
                    return Condition("DC2", False, OrderWitness(
                        **where,  # type: ignore[arg-type]
                        string=(names[e2], names[e1]),
                        why=f"{names[e1]!r} then {names[e2]!r} is allowed, "
                        "the swapped order is not",
                    ))
                if future[r1] != future[r2]:
                    diff = _future_difference(aut, r1, r2)
                    assert diff is not None
                    return Condition("DC2", False, OrderWitness(
                        **where,  # type: ignore[arg-type]
                        string=diff,
                        why=f"this string may follow only one of {names[e1]!r} "
                        f"{names[e2]!r} and {names[e2]!r} {names[e1]!r}",
                    ))
    return Condition("DC2", True)


def check_dc3(task: Automaton, composition: Automaton) -> Condition:
    """DC3 (seed eq. 4) in its exact language form: ‖ p_i(L) ⊆ L."""
    extra = shortest_difference(all_marked(composition), all_marked(task))
    if extra is None:
        return Condition("DC3", True, note="‖ p_i(L) = L")
    return Condition("DC3", False, InterleavingWitness(
        string=extra,
        why="the robots' local strings recombine into this string, which A_S forbids",
    ))


def check_marking(task: Automaton, composition: Automaton) -> Condition:
    """The marking (``docs/decomposition.md``, "What is true" 4): L_m = ‖ p_i(L_m)."""
    extra = shortest_difference(composition, task, marked=True)
    if extra is None:
        return Condition("marking", True, note="L_m = ‖ p_i(L_m)")
    return Condition("marking", False, MarkingWitness(
        string=extra,
        why="every robot considers its part done after this string, but A_S does not",
    ))


@dataclass(frozen=True)
class EpsilonView:
    """One robot's ε-closure projection, its ε-components collapsed (states bisimilar
    there): as arrays, its bisimulation classes, its quotient, and for each of its
    states the A_S state that names it (the smallest of the component)."""

    lts: LTS
    classes: list[int]
    quotient: Automaton
    representative: tuple[int, ...]


def epsilon_view(
    aut: Automaton, local: Sequence[str], *, max_transitions: int | None = None
) -> EpsilonView:
    """The ε-closure projection of ``aut`` onto ``local`` with its bisimulation quotient.

    Built on the ε-components (:func:`~ltlkit.automata.project.epsilon_closure_quotient`),
    never as the up to n² transitions of the full projection.
    """
    lts, comp = epsilon_closure_quotient(aut, local, max_transitions=max_transitions)
    representative = np.full(lts.num_states, aut.num_states, dtype=np.int64)
    np.minimum.at(representative, comp, np.arange(aut.num_states, dtype=np.int64))
    classes = bisimulation_classes(lts)
    return EpsilonView(lts, classes, quotient_by(lts, classes), tuple(representative.tolist()))


def check_dc4(views: Sequence[EpsilonView], agents: Sequence[str]) -> Condition:
    """DC4 (local determinism, seed eq. 5) on the ε-closure projections: the
    e-successors of a state must all have one future (defined and marked strings).

    Bisimilar states have one future, so only successors in different
    bisimulation classes are compared by language; language equivalence is
    transitive, so each successor is compared with the first one of its group.
    The views have their ε-components collapsed, which changes no future; the
    witness names A_S states (each component's smallest state).
    """
    for agent, view in zip(agents, views, strict=True):
        lts = view.lts
        if lts.num_transitions == 0:
            continue
        cls = np.asarray(view.classes, dtype=np.int64)
        group = lts.src * max(1, len(lts.events)) + lts.event
        starts = np.flatnonzero(np.r_[True, group[1:] != group[:-1]])
        first = np.repeat(starts, np.diff(np.r_[starts, len(group)]))
        differs = np.flatnonzero(cls[lts.dst] != cls[lts.dst[first]])
        if not len(differs):
            continue
        nfa = lts.to_automaton()
        checked: set[tuple[int, int]] = set()
        for i in differs.tolist():
            x1, x2 = int(lts.dst[first[i]]), int(lts.dst[i])
            key = (view.classes[x1], view.classes[x2])
            if key in checked:
                continue
            checked.add(key)
            diff = _future_difference(nfa, x1, x2, marking=True)
            if diff is not None:
                x = int(lts.src[i])
                rep = view.representative
                return Condition("DC4", False, LocalDeterminismWitness(
                    agent=agent,
                    state=rep[x],
                    state_name=nfa.state_label(x),
                    events=(lts.events[int(lts.event[i])],),
                    successors=(rep[x1], rep[x2]),
                    successor_names=(nfa.state_label(x1), nfa.state_label(x2)),
                    string=diff,
                    why="the robot cannot tell which of two states with different "
                    "futures it is in",
                ), note="on the ε-closure projection")
    return Condition("DC4", True, note="on the ε-closure projection, before determinisation")
