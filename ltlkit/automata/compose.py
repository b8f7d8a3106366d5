"""Products of automata: the synchronous product over one alphabet, and parallel composition.

* :func:`product` — two automata over one alphabet (propositional or events) read
  the same letter together: ``L = L(left) ∩ L(right)``; the ω-acceptance is the
  conjunction of both (generalized Büchi on edges).  The translator and its
  checks use it for inclusion and emptiness tests.
* :func:`compose` — ``A_1 ‖ … ‖ A_n`` of event automata over different alphabets
  (the seed's eq. 1; Cassandras & Lafortune, *Introduction to Discrete Event
  Systems*, 2nd ed., §2.3.2): an event fires only when every automaton whose
  alphabet holds it can take it, and all of those move; the other automata stay.
  A private event moves its owner alone.  A tuple is marked iff every component
  is, so that L(‖A_i) = ∩ p_i⁻¹(L(A_i)) and likewise for L_m.  Over one common
  alphabet it is the product of the finite-word automata.

Both explore only the reachable tuples, numbered in BFS order by one
:class:`_Reached`, which also enforces ``max_states``.
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import product as cartesian

from ltlkit.automata.automaton import Automaton, Edge, new_edge
from ltlkit.errors import AutomatonError, LimitError

__all__ = ["product", "compose"]


class _Reached:
    """The reachable tuples of a product, numbered in order of discovery."""

    def __init__(self, max_states: int | None, what: str) -> None:
        self.index: dict[tuple[int, ...], int] = {}
        self.order: list[tuple[int, ...]] = []
        self.limit = max_states if max_states is not None else -1
        self.what = what

    def add(self, key: tuple[int, ...]) -> int:
        """The number of ``key``, new ones appended (LimitError past ``max_states``)."""
        j = self.index.get(key)
        if j is None:
            j = self.index[key] = len(self.order)
            if j == self.limit:
                raise LimitError(f"{self.what} has more than {self.limit} reachable states")
            self.order.append(key)
        return j


def product(left: Automaton, right: Automaton, *, max_states: int | None = None) -> Automaton:
    """The synchronous product: ``L = L(left) ∩ L(right)`` (reachable part only).

    Acceptance is generalized Büchi on edges: the sets of ``left`` (state marks
    moved onto the leaving edges) followed by those of ``right``.  A product of
    deterministic automata is deterministic.

    Raises
    ------
    AutomatonError
        The automata are not both ω-automata over the same alphabet.
    LimitError
        More than ``max_states`` pairs are reachable.
    """
    for a in (left, right):
        if a.semantics != "omega":
            raise AutomatonError("product() needs ω-automata, not a finite-word automaton")
    if left.alphabet != right.alphabet:
        raise AutomatonError(
            f"product() needs one alphabet; got {list(left.alphabet.names)} "
            f"({left.alphabet.kind}) and {list(right.alphabet.names)} ({right.alphabet.kind})"
        )
    right = right.over(left.alphabet)
    sigma = left.alphabet
    shift = left.num_sets
    reached = _Reached(max_states, "the product")
    order = reached.order
    initial = tuple(dict.fromkeys(reached.add((p, q)) for p in left.initial for q in right.initial))
    edges: list[Edge] = []
    k = 0
    while k < len(order):
        p, q = order[k]
        for e in left.out[p]:
            for f in right.out[q]:
                label = sigma.conj(e.label, f.label)
                if sigma.is_false(label):
                    continue
                marks = left.visited_sets(e) | right.visited_sets(f) << shift
                edges.append(new_edge((k, label, reached.add((e.dst, f.dst)), marks)))
        k += 1
    names = tuple(f"{left.state_label(p)} × {right.state_label(q)}" for p, q in order)
    return Automaton(
        alphabet=left.alphabet,
        num_states=len(order),
        initial=initial,
        edges=tuple(edges),
        num_sets=left.num_sets + right.num_sets,
        state_names=names,
        name=f"({left.name or 'A'}) × ({right.name or 'B'})",
    )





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
    from ltlkit.automata.lts import LTS, events_alphabet_union, make_edges, require_event_automaton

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

    reached = _Reached(max_states, "the parallel composition")
    add, order = reached.add, reached.order
    initial: list[int] = []
    for t in cartesian(*(a.initial for a in automata)):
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
                for pick in cartesian(*choices):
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
