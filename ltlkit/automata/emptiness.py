"""Products, complements of deterministic automata and Büchi emptiness with witnesses.

The language of a generalized Büchi automaton is non-empty iff a strongly
connected component reachable from an initial state has an edge and, among its
internal edges, visits every acceptance set (Couvreur, *On-the-fly verification of
linear temporal logic*, FM 1999, whose criterion we apply to an offline SCC
decomposition: Tarjan, *Depth-first search and linear graph algorithms*, SIAM J.
Comput. 1972, ltlkit.automata.scc).  A state mark counts as a mark on every edge leaving
the state, as in :func:`ltlkit.automata.acceptance.accepts`.

:func:`accepting_lasso` returns a word ``u·v^ω`` of the language (a
:class:`~ltlkit.ltl.semantics.Lasso`, checkable with
:func:`ltlkit.automata.acceptance.accepts`); :func:`~ltlkit.automata.compose.product`
intersects two languages and :func:`complement_deterministic` complements a
deterministic one, so that inclusions reduce to emptiness:
``L(A) ⊆ L(D)`` iff ``product(A, complement_deterministic(D))`` is empty.

Examples
--------
>>> from ltlkit.translation.translator import translate
>>> a = translate("GFa", alphabet="events", events=["a", "b"])
>>> w = accepting_lasso(a)
>>> w.text(a.alphabet)
'(a)^ω'
>>> from ltlkit.automata.compose import product
>>> is_empty(product(a, translate("FG!a", alphabet="events", events=["a", "b"])))
True
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable

from ltlkit.automata.alphabet import Label
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.trim import reachable_part
from ltlkit.errors import AutomatonError
from ltlkit.ltl.semantics import Lasso

__all__ = [
    "complement_deterministic",
    "accepting_lasso",
    "is_empty",
    "shortest_form",
]


def _omega(aut: Automaton, what: str) -> None:
    if aut.semantics != "omega":
        raise AutomatonError(f"{what} needs ω-automata, not a finite-word automaton")


def complement_deterministic(aut: Automaton) -> Automaton:
    """A state-based Büchi automaton of the complement of a deterministic ``aut``.

    ``aut`` (generalized Büchi, ``k`` sets, marks on edges or states, possibly
    incomplete) is first completed with a rejecting sink.  Its unique run on a word
    is rejecting iff from some point on it avoids some set ``j``.  The complement
    guesses that point: copy 0 is ``aut`` without acceptance, and on every edge it
    may also jump into copy ``j`` (``1 <= j <= k``), which keeps only the edges
    outside set ``j`` and whose states are all accepting (the classic construction
    for deterministic Büchi automata, e.g. Kurshan 1987; Kupferman & Vardi's
    co-Büchi view).  At most ``(k + 1)(n + 1)`` states.

    Raises
    ------
    AutomatonError
        ``aut`` is not a deterministic ω-automaton.
    """
    _omega(aut, "complement_deterministic()")
    if not aut.is_deterministic:
        raise AutomatonError("complement_deterministic() needs a deterministic automaton")
    k = max(aut.num_sets, 1)
    everything = (1 << k) - 1
    n = aut.num_states + 1  # the last one is the rejecting sink
    sink = n - 1
    # The completed automaton, its marks all on edges (k == 0: every run accepts).
    sigma = aut.alphabet
    done: list[list[tuple[Label, int, int]]] = [[] for _ in range(n)]
    for q in range(aut.num_states):
        covered = sigma.false
        for e in aut.out[q]:
            marks = aut.visited_sets(e) if aut.num_sets else everything
            done[q].append((e.label, e.dst, marks))
            covered = sigma.disj(covered, e.label)
        rest = sigma.negate(covered)
        if not sigma.is_false(rest):
            done[q].append((rest, sink, 0))
    done[sink].append((sigma.true, sink, 0))
    start = aut.initial[0] if aut.initial else sink

    def state(q: int, copy: int) -> int:
        return copy * n + q

    edges: list[Edge] = []
    for q in range(n):
        for label, dst, marks in done[q]:
            edges.append(Edge(state(q, 0), label, state(dst, 0)))
            for j in range(1, k + 1):
                edges.append(Edge(state(q, 0), label, state(dst, j)))
                if not marks >> (j - 1) & 1:
                    edges.append(Edge(state(q, j), label, state(dst, j)))
    labels = [aut.state_label(q) for q in range(aut.num_states)] + ["sink"]
    names = tuple(
        labels[q] if copy == 0 else f"{labels[q]} [avoid {copy - 1}]"
        for copy in range(k + 1)
        for q in range(n)
    )
    full = Automaton(
        alphabet=aut.alphabet,
        num_states=n * (k + 1),
        initial=(state(start, 0),),
        edges=tuple(edges),
        num_sets=1,
        state_marks=tuple(0 if copy == 0 else 1 for copy in range(k + 1) for _ in range(n)),
        state_names=names,
        name=f"!({aut.name})" if aut.name else None,
    )
    return reachable_part(full)


def _path(
    aut: Automaton, start: int, inside: set[int] | None, goal: Callable[[Edge], bool]
) -> list[Edge] | None:
    """A shortest non-empty path of edges from ``start`` (within ``inside`` when given)
    whose last edge satisfies ``goal``; ``None`` when there is none."""
    parent: dict[int, Edge | None] = {start: None}
    queue = deque([start])
    while queue:
        q = queue.popleft()
        for e in aut.out[q]:
            if inside is not None and e.dst not in inside:
                continue
            if goal(e):
                path = [e]
                back = parent[q]
                while back is not None:
                    path.append(back)
                    back = parent[back.src]
                path.reverse()
                return path
            if e.dst not in parent:
                parent[e.dst] = e
                queue.append(e.dst)
    return None


def _visits(aut: Automaton, sets: int) -> Callable[[Edge], bool]:
    """Does an edge visit one of ``sets`` (any edge when ``sets`` is 0)?"""
    return lambda e: not sets or bool(aut.visited_sets(e) & sets)


def _reach(aut: Automaton) -> dict[int, Edge | None]:
    """Breadth-first search from the initial states: each reachable state's tree edge
    (``None`` for initial states), in BFS order (nondecreasing distance)."""
    parent: dict[int, Edge | None] = {}
    queue: deque[int] = deque()
    for q in aut.initial:
        if q not in parent:
            parent[q] = None
            queue.append(q)
    while queue:
        q = queue.popleft()
        for e in aut.out[q]:
            if e.dst not in parent:
                parent[e.dst] = e
                queue.append(e.dst)
    return parent


def _accepting_sccs(aut: Automaton, parent: dict[int, Edge | None]) -> list[set[int]]:
    """The SCCs among the states of ``parent`` that have an edge and visit every set."""
    from ltlkit.automata.scc import strongly_connected_components

    states = list(parent)
    index = {q: k for k, q in enumerate(states)}
    succ = [[index[e.dst] for e in aut.out[q] if e.dst in index] for q in states]
    want = (1 << aut.num_sets) - 1
    found: list[set[int]] = []
    for members in strongly_connected_components(succ):
        comp = {states[k] for k in members}
        got, cyclic = 0, False
        for q in comp:
            for e in aut.out[q]:
                if e.dst in comp:
                    cyclic = True
                    got |= aut.visited_sets(e)
        if cyclic and got & want == want:
            found.append(comp)
    return found


def accepting_lasso(aut: Automaton) -> Lasso | None:
    """A word ``u·v^ω`` accepted by the ω-automaton ``aut``, or ``None`` when L(aut) = ∅.

    ``u`` is a shortest path to the nearest accepting SCC; ``v`` goes round that
    SCC through an edge of each missing acceptance set (each leg a shortest path)
    and back; the word is then written in its :func:`shortest_form`.
    ``ltlkit.ltl.semantics.accepts(aut, accepting_lasso(aut))`` always holds.
    """
    _omega(aut, "accepting_lasso()")
    parent = _reach(aut)
    sccs = _accepting_sccs(aut, parent)
    if not sccs:
        return None
    rank = {q: i for i, q in enumerate(parent)}
    entry = min((q for comp in sccs for q in comp), key=rank.__getitem__)
    comp = next(c for c in sccs if entry in c)
    prefix: list[Edge] = []
    back_edge = parent[entry]
    while back_edge is not None:
        prefix.append(back_edge)
        back_edge = parent[back_edge.src]
    prefix.reverse()
    want = (1 << aut.num_sets) - 1
    covered = 0
    cycle: list[Edge] = []
    here = entry
    while covered != want or not cycle:
        missing = want & ~covered
        leg = _path(aut, here, comp, _visits(aut, missing))
        assert leg is not None, "an accepting SCC reaches each of its sets"
        for e in leg:
            covered |= aut.visited_sets(e)
        cycle += leg
        here = leg[-1].dst
    if here != entry:
        home = _path(aut, here, comp, lambda e: e.dst == entry)
        assert home is not None
        cycle += home
    pick = aut.alphabet.pick
    return shortest_form(
        Lasso(tuple(pick(e.label) for e in prefix), tuple(pick(e.label) for e in cycle))
    )


def shortest_form(word: Lasso) -> Lasso:
    """The same infinite word with the shortest prefix and cycle.

    The cycle is reduced to its primitive root (``(a; a)^ω`` is ``(a)^ω``) and
    rolled back over the prefix while their last letters agree
    (``b; a; (b; a)^ω`` is ``(b; a)^ω``).
    """
    prefix, cycle = list(word.prefix), list(word.cycle)
    n = len(cycle)
    for d in range(1, n + 1):
        if n % d == 0 and cycle == cycle[:d] * (n // d):
            cycle = cycle[:d]
            break
    while prefix and prefix[-1] == cycle[-1]:
        prefix.pop()
        cycle = cycle[-1:] + cycle[:-1]
    return Lasso(tuple(prefix), tuple(cycle))


def is_empty(aut: Automaton) -> bool:
    """Does the ω-automaton ``aut`` accept no word at all?"""
    _omega(aut, "is_empty()")
    return not _accepting_sccs(aut, _reach(aut))
