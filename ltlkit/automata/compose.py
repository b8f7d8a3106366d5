"""Parallel composition (synchronous product) of event automata.

``A_1 ‖ … ‖ A_n`` (the seed's eq. 1; Cassandras & Lafortune, *Introduction to
Discrete Event Systems*, 2nd ed., §2.3.2): an event fires only when every
automaton whose alphabet holds it can take it, and all of those move; the other
automata stay.  A private event moves its owner alone.  A tuple is marked iff
every component is, so that L(‖A_i) = ∩ p_i⁻¹(L(A_i)) and likewise for L_m.
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import product

from ltlkit.automata.automaton import Automaton
from ltlkit.automata.lts import LTS, events_alphabet_union, make_edges, require_event_automaton
from ltlkit.errors import AutomatonError, LimitError

__all__ = ["compose"]


def compose(automata: Sequence[Automaton], *, max_states: int | None = None) -> Automaton:
    """The parallel composition of event automata, on the fly over reachable tuples.

    Parameters
    ----------
    automata:
        One or more event automata; nondeterministic ones (several initial states,
        several successors on an event) are allowed.
    max_states:
        Raise :class:`~ltlkit.errors.LimitError` as soon as more tuples are reached.

    Returns
    -------
    Automaton
        States are the reachable tuples in BFS order, named ``(q1, q2, …)`` after the
        components' state names; the alphabet is the union of the alphabets in order
        of first appearance; one event per edge; a tuple is marked iff every
        component is.

    Notes
    -----
    Time O(T · Σ_e |owners(e)| + m) for T reachable tuples and m edges of the
    result (per tuple, each event is tried on its owners).

    Examples
    --------
    >>> from ltlkit.automata.alphabet import Events
    >>> from ltlkit.automata.automaton import Edge
    >>> a = Automaton(alphabet=Events(("a", "s")), num_states=2, initial=(0,),
    ...               edges=(Edge(0, 0b01, 1), Edge(1, 0b10, 1)), state_marks=(0, 1),
    ...               semantics="finite")
    >>> b = Automaton(alphabet=Events(("s",)), num_states=1, initial=(0,),
    ...               edges=(Edge(0, 1, 0),), state_marks=(1,), semantics="finite")
    >>> c = compose([a, b])
    >>> c.num_states, c.alphabet.names, c.state_names
    (2, ('a', 's'), ('(0, 0)', '(1, 0)'))
    """
    if not automata:
        raise AutomatonError("compose() needs at least one automaton")
    for a in automata:
        require_event_automaton(a, "compose()")
    union = events_alphabet_union(a.alphabet for a in automata)
    k = len(automata)
    num_events = len(union.names)
    # succ[i][q]: {union event: successors of q in component i}
    succ: list[list[dict[int, tuple[int, ...]]]] = []
    owners: list[list[int]] = [[] for _ in range(num_events)]
    for i, a in enumerate(automata):
        lts = LTS.from_automaton(a, union.names)
        table = [{e: tuple(ds) for e, ds in row.items()} for row in lts.successor_lists()]
        succ.append(table)
        for name in a.alphabet.names:
            owners[union.index[name]].append(i)
    owned = [(e, tuple(own)) for e, own in enumerate(owners)]

    index: dict[tuple[int, ...], int] = {}
    order: list[tuple[int, ...]] = []
    initial: list[int] = []
    limit = max_states if max_states is not None else -1

    def add(t: tuple[int, ...]) -> int:
        j = index.get(t)
        if j is None:
            j = index[t] = len(order)
            if j == limit:
                raise LimitError(
                    f"the parallel composition has more than {max_states} reachable states"
                )
            order.append(t)
        return j

    for t in product(*(a.initial for a in automata)):
        initial.append(add(t))

    src: list[int] = []
    ev: list[int] = []
    dst: list[int] = []
    pos = 0
    while pos < len(order):
        t = order[pos]
        rows = [succ[i][t[i]] for i in range(k)]
        for e, own in owned:
            if len(own) == 1:
                i = own[0]
                ds = rows[i].get(e)
                if ds is None:
                    continue
                for d in ds:
                    nt = t[:i] + (d,) + t[i + 1 :]
                    src.append(pos)
                    ev.append(e)
                    dst.append(add(nt))
                continue
            choices = []
            for i in own:
                ds = rows[i].get(e)
                if ds is None:
                    break
                choices.append(ds)
            else:
                for pick in product(*choices):
                    lst = list(t)
                    for i, d in zip(own, pick, strict=True):
                        lst[i] = d
                    src.append(pos)
                    ev.append(e)
                    dst.append(add(tuple(lst)))
        pos += 1

    labels = [[a.state_label(q) for q in range(a.num_states)] for a in automata]
    marks = [[m & 1 for m in a.state_marks] for a in automata]
    names = tuple("(" + ", ".join(labels[i][q] for i, q in enumerate(t)) + ")" for t in order)
    state_marks = tuple(int(all(marks[i][q] for i, q in enumerate(t))) for t in order)
    edges = make_edges(src, [1 << e for e in ev], dst)
    return Automaton(
        alphabet=union,
        num_states=len(order),
        initial=tuple(dict.fromkeys(initial)),
        edges=edges,
        state_marks=state_marks,
        semantics="finite",
        state_names=names,
        name=" ‖ ".join(a.name or "" for a in automata) if all(a.name for a in automata) else None,
    )
