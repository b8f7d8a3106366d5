"""Degeneralization: a generalized Büchi automaton into a state-based Büchi automaton.

The classic counter construction (Courcoubetis et al. 1992; Gastin & Oddoux 2001)
with the refinements of Babiak et al., *Effective translation of LTL to
deterministic Rabin automata: beyond the (F,G)-fragment* and Spot's ``degen``:

* a BA state is ``(q, level)``, ``level`` = how many sets (in a fixed order) have
  been seen since the last accepting visit; ``level == k`` is accepting;
* an edge advances the level over *every* consecutive set it carries (level
  jumping), so an edge with all marks goes straight to the accepting level;
* levels are kept only inside accepting SCCs: states of other SCCs get one copy;
* the initial state and every state entered from another SCC start at the
  accepting level ``k``: one visit more or less of an accepting state does not
  change Büchi acceptance, and from level ``k`` the count restarts at 0 exactly
  as from level 0, so the entry copy coincides with the copy reached after a
  completed round (Spot's degeneralization does the same);
* then every edge entering an SCC from another one (and the initial state) is
  sent to a copy of its target that the SCC's own edges reach, when there is one
  (Spot's level cache, Babiak et al., *Compact and efficient LTL to Büchi
  translation*, 2013): the level a run enters an SCC with does not change
  acceptance, as every copy ``(q, level)`` of ``q`` accepts the words ``q``
  accepts.  Copies no longer reached are dropped.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from itertools import permutations

from ltlkit.automata.automaton import Automaton, Edge, new_edge
from ltlkit.automata.reduce import implied_sets_per_scc
from ltlkit.automata.trim import reachable_part, scc_info

__all__ = [
    "degeneralize",
    "degeneralize_tba",
    "permute_sets",
    "ordered_per_scc",
    "saturate_marks",
    "smallest_degeneralization",
]

#: Up to this many acceptance sets, every order of the sets is tried.
MAX_ORDERED_SETS = 4


def saturate_marks(aut: Automaton) -> Automaton:
    """``aut`` with every edge inside an accepting SCC also carrying the sets that
    need no visit of their own there: a set on every edge of the SCC, or one carried
    by every edge that carries another set (keep one set of those on the same edges).

    A run that stays in the SCC visits every set infinitely often iff it visits the
    sets left (each of the others is on every edge, or on every edge of a set left),
    so the language is the same; the degeneralization's level counter then jumps
    over the saturated sets and keeps no copy for them (Spot's degeneralization
    ignores such sets per SCC as well).  ``aut`` itself when nothing changes."""
    k = aut.num_sets
    if k < 2 or aut.semantics != "omega":
        return aut
    scc_of, _ = scc_info(aut)
    extra = {c: mask for c, mask in implied_sets_per_scc(aut).items() if mask}
    if not extra:
        return aut
    new_edges = tuple(
        Edge(e.src, e.label, e.dst, e.marks | extra[scc_of[e.src]])
        if scc_of[e.src] in extra and scc_of[e.dst] == scc_of[e.src]
        else e
        for e in aut.edges
    )
    return aut.replace_unchecked(edges=new_edges)


def degeneralize(aut: Automaton) -> Automaton:
    """A state-based Büchi automaton (one set, on states) with the language of ``aut``
    (its marks saturated first: :func:`saturate_marks`)."""
    if aut.semantics != "omega":
        raise ValueError("degeneralize() needs an ω-automaton")
    aut = saturate_marks(aut)
    k = aut.num_sets
    if k == 0:
        # Every infinite run accepts: every state is accepting.
        return aut.replace_unchecked(
            num_sets=1,
            edges=tuple(Edge(e.src, e.label, e.dst) for e in aut.edges),
            state_marks=(1,) * aut.num_states,
        )
    scc_of, accepting = scc_info(aut)
    # With one set, a state whose inner edges are all marked is accepting itself (its
    # one copy), and the mark of an edge leaving it is then counted: a target that
    # no other edge needs in its accepting copy gets none for it.
    sources, plain = _accepting_sources(aut, scc_of, accepting) if k == 1 else (set(), set())

    def step(level: int, marks: int) -> int:
        if level == k:
            level = 0
        while level < k and marks >> level & 1:
            level += 1
        return level

    def move(e: Edge, level: int) -> tuple[int, int]:
        if not accepting[scc_of[e.dst]]:
            return 0, 0
        if scc_of[e.src] != scc_of[e.dst] or e.dst in sources:
            return k, 0
        if e.src in sources and e.dst in plain:
            return 0, 0
        return step(level, aut.visited_sets(e)), 0

    start = [(q, k if accepting[scc_of[q]] else 0) for q in aut.initial]
    return _counter_automaton(
        aut, start, move, lambda level: 1 if level == k else 0, k > 1, scc_of, accepting
    )


def _accepting_sources(
    aut: Automaton, scc_of: list[int], accepting: list[bool]
) -> tuple[set[int], set[int]]:
    """With one set: the states of accepting SCCs whose inner edges are all marked
    (the next step from one of them is marked, so the state itself can be
    accepting), and the other states of accepting SCCs whose inner edges from the
    rest are all unmarked (a marked edge from a state of the first kind then needs
    no accepting copy of its target: that state has counted its mark)."""
    inner = [
        (e.src, e.dst, bool(aut.visited_sets(e) & 1))
        for e in aut.edges
        if scc_of[e.src] == scc_of[e.dst] and accepting[scc_of[e.src]]
    ]
    sources = {src for src, _, _ in inner} - {src for src, _, marked in inner if not marked}
    entered = [(dst, marked) for src, dst, marked in inner if src not in sources]
    marked_into = {dst for dst, marked in entered if marked}
    return sources, {dst for dst, marked in entered if not marked} - marked_into - sources


def degeneralize_tba(aut: Automaton) -> Automaton:
    """A transition-based Büchi automaton (one set, on edges) with the language of ``aut``.

    The same counter as :func:`degeneralize`, kept on edges: a state ``(q, level)``
    has ``level < k``; an edge advances the level over the consecutive sets it
    carries, and when it completes the round it is marked and the count starts
    again at 0 (over the rest of its marks, which it visits too).  Levels are kept
    only inside accepting SCCs, and an edge entering an SCC goes to a copy that the
    SCC's own edges reach.  No accepting copy is needed, so it is often one state
    smaller than the state-based automaton.
    """
    if aut.semantics != "omega":
        raise ValueError("degeneralize_tba() needs an ω-automaton")
    k = aut.num_sets
    if k <= 1:
        return aut
    aut = saturate_marks(aut)
    scc_of, accepting = scc_info(aut)

    def step(level: int, marks: int) -> tuple[int, int]:
        while level < k and marks >> level & 1:
            level += 1
        if level < k:
            return level, 0
        level = 0
        while level < k and marks >> level & 1:  # a full edge ends a round and leaves
            level += 1  # its marks to the next one, which it cannot complete alone
        return min(level, k - 1), 1

    def move(e: Edge, level: int) -> tuple[int, int]:
        if scc_of[e.src] == scc_of[e.dst] and accepting[scc_of[e.src]]:
            return step(level, aut.visited_sets(e))
        return 0, 0

    start = [(q, 0) for q in aut.initial]
    return _counter_automaton(aut, start, move, lambda level: 0, True, scc_of, accepting)


def _counter_automaton(
    aut: Automaton,
    start: list[tuple[int, int]],
    move: Callable[[Edge, int], tuple[int, int]],
    state_mark: Callable[[int], int],
    show_levels: bool,
    scc_of: list[int],
    accepting: list[bool],
) -> Automaton:
    """The one-set automaton on the pairs ``(state, level)`` reachable from ``start``:
    ``move(e, level)`` gives the level after edge ``e`` and the edge's mark,
    ``state_mark(level)`` a copy's mark; then :func:`_enter_reached_copies`."""
    number: dict[tuple[int, int], int] = {}
    order: list[tuple[int, int]] = []
    for s in start:
        if s not in number:
            number[s] = len(order)
            order.append(s)
    edges: list[Edge] = []
    i = 0
    while i < len(order):
        q, level = order[i]
        for e in aut.out[q]:
            level2, mark = move(e, level)
            target = (e.dst, level2)
            if target not in number:
                number[target] = len(order)
                order.append(target)
            edges.append(new_edge((i, e.label, number[target], mark)))
        i += 1
    names = None
    if aut.state_names is not None:
        names = tuple(
            aut.state_label(q) + (f" [{lv}]" if accepting[scc_of[q]] and show_levels else "")
            for q, lv in order
        )
    initial, edges = _enter_reached_copies(
        [q for q, _ in order], scc_of, [number[s] for s in dict.fromkeys(start)], edges
    )
    return reachable_part(
        aut.replace_unchecked(
            num_states=len(order),
            initial=tuple(initial),
            edges=tuple(edges),
            num_sets=1,
            state_marks=tuple(state_mark(lv) for _, lv in order),
            state_names=names,
        )
    )


def _enter_reached_copies(
    state_of: list[int], scc_of: list[int], initial: list[int], edges: list[Edge]
) -> tuple[list[int], list[Edge]]:
    """Send the initial states and the edges that enter an SCC to a copy of the same
    state that an edge inside the SCC reaches (the lowest such copy), if any."""
    inner: dict[int, int] = {}  # original state -> a copy reached from inside its SCC
    for e in edges:
        q = state_of[e.dst]
        if scc_of[state_of[e.src]] == scc_of[q]:
            inner[q] = min(inner.get(q, e.dst), e.dst)

    def target(copy: int) -> int:
        return inner.get(state_of[copy], copy)

    new_edges = [
        e
        if scc_of[state_of[e.src]] == scc_of[state_of[e.dst]]
        else new_edge((e.src, e.label, target(e.dst), e.marks))
        for e in edges
    ]
    return list(dict.fromkeys(target(i) for i in initial)), new_edges


def permute_sets(aut: Automaton, order: Sequence[int]) -> Automaton:
    """The same automaton with set ``order[i]`` renamed ``i``."""
    new_of = {old: new for new, old in enumerate(order)}

    def rename(m: int) -> int:
        out = 0
        for old, new in new_of.items():
            if m >> old & 1:
                out |= 1 << new
        return out

    return aut.replace_unchecked(
        edges=tuple(Edge(e.src, e.label, e.dst, rename(e.marks)) for e in aut.edges),
        state_marks=tuple(rename(m) for m in aut.state_marks),
    )


#: Every order of an SCC's sets is tried only up to this many inner edges; beyond, the
#: sets are picked one at a time.  On 2026-12-24 the 16-atom conjunction of
#: ``bench/atoms.py`` (one SCC of some 10,000 edges, 5 sets) spent 6 of its 10 s
#: (profiled) on the 120 orders, for no state less; no SCC of the random formulas of
#: ``bench/translate.py`` has as many.
ALL_ORDERS_EDGES = 2000


def ordered_per_scc(aut: Automaton) -> Automaton:
    """``aut`` with the marks of each accepting SCC's inner edges renamed so that its
    level counter visits the sets in the order that leaves it the fewest copies of
    its states (:func:`_best_order`: every order of the sets it needs up to
    :data:`MAX_ORDERED_SETS` + 1 of them, else the sets picked one at a time).  The
    levels are counted afresh in each SCC and a run that stays in one visits every
    set infinitely often whatever their names, so each SCC may have an order of its
    own: the language is the same."""
    aut = saturate_marks(aut)
    k = aut.num_sets
    if k < 2:
        return aut
    scc_of, accepting = scc_info(aut)
    entered: dict[int, list[int]] = {}
    for q in aut.initial:
        entered.setdefault(scc_of[q], []).append(q)
    for e in aut.edges:
        if scc_of[e.dst] != scc_of[e.src]:
            entered.setdefault(scc_of[e.dst], []).append(e.dst)
    orders: dict[int, tuple[int, ...]] = {}  # SCC -> its order, when not the given one
    for c, entries in entered.items():
        if accepting[c]:
            order = _best_order(aut, c, scc_of, list(dict.fromkeys(entries)))
            if order != tuple(range(k)):
                orders[c] = order
    if not orders:
        return aut
    edges = tuple(
        Edge(e.src, e.label, e.dst, _renamed(aut.visited_sets(e), orders[scc_of[e.src]]))
        if scc_of[e.src] in orders and scc_of[e.dst] == scc_of[e.src]
        else Edge(e.src, e.label, e.dst, aut.visited_sets(e))
        for e in aut.edges
    )
    return aut.replace_unchecked(edges=edges, state_marks=(0,) * aut.num_states)


def _renamed(marks: int, order: Sequence[int]) -> int:
    """``marks`` with set ``order[i]`` renamed ``i``."""
    return sum(1 << new for new, old in enumerate(order) if marks >> old & 1)


def _best_order(aut: Automaton, scc: int, scc_of: list[int], entries: list[int]) -> tuple[int, ...]:
    """The order of the sets for which :func:`degeneralize` keeps the fewest copies of
    the states of SCC ``scc`` (entered at ``entries``): the construction run on that
    SCC alone; ties go to the first order."""
    states = [q for q, c in enumerate(scc_of) if c == scc]
    number = {q: n for n, q in enumerate(states)}
    part = aut.replace_unchecked(
        num_states=len(states),
        initial=tuple(number[q] for q in entries),
        edges=tuple(
            Edge(number[e.src], e.label, number[e.dst], aut.visited_sets(e))
            for e in aut.edges
            if scc_of[e.src] == scc and scc_of[e.dst] == scc
        ),
        state_marks=(0,) * len(states),
        state_names=None,
    )
    k = aut.num_sets
    everywhere = (1 << k) - 1
    for e in part.edges:
        everywhere &= e.marks
    # Sets on every edge (saturated) are passed at once wherever they stand: last.
    needed = [i for i in range(k) if not everywhere >> i & 1]
    tail = [i for i in range(k) if everywhere >> i & 1]
    if len(needed) < 2:
        return tuple(range(k))

    def cost(order: Sequence[int]) -> int:
        return degeneralize(permute_sets(part, [*order, *tail])).num_states

    if len(needed) <= MAX_ORDERED_SETS + 1 and len(part.edges) <= ALL_ORDERS_EDGES:
        return (*min(permutations(needed), key=cost), *tail)
    chosen: list[int] = []
    while len(chosen) < len(needed):
        rest = [i for i in needed if i not in chosen]
        chosen.append(min(rest, key=lambda i: cost([*chosen, i, *(j for j in rest if j != i)])))
    return (*chosen, *tail)


def smallest_degeneralization(
    aut: Automaton, reduce: Callable[[Automaton], Automaton]
) -> Automaton:
    """The smallest ``reduce(degeneralize(...))`` over every order of the acceptance
    sets (the level counter visits them in that order; up to :data:`MAX_ORDERED_SETS`
    sets, otherwise the given order and an order of each SCC's own:
    :func:`ordered_per_scc`); ties go to the deterministic one, then to the first
    order."""
    orders = (
        list(permutations(range(aut.num_sets)))
        if 2 <= aut.num_sets <= MAX_ORDERED_SETS
        else [tuple(range(aut.num_sets))]
    )
    candidates = [permute_sets(aut, order) for order in orders]
    if aut.num_sets > MAX_ORDERED_SETS:  # (with fewer, every global order is tried)
        candidates.append(ordered_per_scc(aut))
    best: Automaton | None = None
    for candidate in candidates:
        ba = reduce(degeneralize(candidate))
        if best is None or (ba.num_states, not ba.is_deterministic) < (
            best.num_states,
            not best.is_deterministic,
        ):
            best = ba
    assert best is not None
    return best
