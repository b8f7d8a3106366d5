"""Minimal weak deterministic Büchi automata (WDBA) for obligation properties.

An ω-language that a weak deterministic Büchi automaton recognises (an
*obligation* property: every safety and every guarantee property, and their
Boolean combinations) has a unique minimal such automaton.  It is built in three
steps:

1. the subset construction of the automaton, acceptance ignored;
2. each SCC of the result is made accepting or not by one of its cycles: the
   SCC accepts iff the original automaton accepts the lasso word that reaches the
   SCC and goes round that cycle (Dax, Eisinger & Klaedtke, *Mechanizing the
   powerset construction for restricted classes of ω-automata*, ATVA 2007: for a
   WDBA-recognisable language every cycle of an SCC gives the same answer, and
   the powerset automaton so labelled recognises the language);
3. Löding's minimisation (*Efficient minimization of deterministic weak
   ω-automata*, IPL 79, 2001): a maximal colouring of the complete automaton,
   non-increasing along edges, even exactly on accepting SCCs, after which the
   minimal WDBA is the minimal DFA whose final states are the even ones.

Whether the language is an obligation at all is not decided here: the caller
checks the result against the automata of the formula and of its negation
(:func:`ltlkit.automata.inclusion.equivalent`), as Spot's ``minimize_obligation``
does, and keeps the original automaton when they differ or the subset construction grows too large.
Both inclusions are tried on a few words first (:func:`refuted_by_cycles`): on
the random formulas of ``bench/``, a word of a cycle on which the original
automaton and the candidate disagree spares most of the automata of negations.
Earlier still, :func:`minimize_wdba` with ``refute`` tries words round cycles of the
subset construction's SCCs, before the colouring and the minimisation: on the
1,000 random formulas of ``bench/``, 395 of the 889 subset constructions are
refuted there, which spares their minimisation and the checks of the candidate.
"""

from __future__ import annotations

from collections import deque

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Alphabet, Label, bits
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.scc import strongly_connected_components
from ltlkit.automata.trim import useful_part
from ltlkit.ltl.semantics import Lasso

__all__ = [
    "powerset",
    "minimize_wdba",
    "refuted_by_cycles",
]


# A complete deterministic transition structure: for each state, (label, successor) pairs
# whose labels partition the alphabet.
_Det = list[list[tuple[Label, int]]]


def powerset(aut: Automaton, max_states: int) -> tuple[list[frozenset[int]], _Det] | None:
    """The complete subset construction of ``aut`` (state 0 is the initial set; the
    empty set, when reached, is a state), or ``None`` beyond ``max_states`` states."""
    sigma = aut.alphabet
    start = 0  # the sets of states as bitsets, made frozensets at the end
    for q in aut.initial:
        start |= 1 << q
    number = {start: 0}
    order = [start]
    det: _Det = []
    out = aut.out
    k = 0
    while k < len(order):
        here = order[k]
        targets = _successor_sets(sigma, [e for q in bits(here) for e in out[q]], max_states)
        if targets is None:
            return None
        row = []
        for t, label in targets.items():
            if t not in number:
                if len(order) >= max_states:
                    return None
                number[t] = len(order)
                order.append(t)
            row.append((label, number[t]))
        det.append(row)
        k += 1
    return [frozenset(bits(t)) for t in order], det


def _successor_sets(sigma: Alphabet, edges: list[Edge], limit: int) -> dict[int, Label] | None:
    """For each set of states reached on some letter by ``edges``, the letters that reach
    it (``None`` beyond ``limit`` sets): split by one edge at a time, so the parts are as
    many as the successor sets, never the atoms of the Boolean algebra of all labels
    (2**30 for 30 ``G F p``)."""
    if not sigma.symbolic:
        return _successor_bitsets(sigma.true, edges, limit)  # type: ignore[arg-type]
    conj, disj, diff, is_false = sigma.conj, sigma.disj, sigma.diff, sigma.is_false
    into: dict[int, Label] = {}  # each target, the letters of the edges towards it
    for _, label, dst, _ in edges:
        found = into.get(dst)
        into[dst] = label if found is None else disj(found, label)
    targets: dict[int, Label] = {0: sigma.true}  # successor sets as bitsets of states
    for dst, label in into.items():
        # No set holds dst yet, so the parts below never meet under one key.
        bit = 1 << dst
        split: dict[int, Label] = {}
        for t, part in targets.items():
            inside = conj(part, label)
            if is_false(inside):
                split[t] = part
            elif inside == part:
                split[t | bit] = part
            else:
                split[t | bit] = inside
                split[t] = diff(part, label)
        if len(split) > limit:
            return None
        targets = split
    return targets


def _successor_bitsets(true: int, edges: list[Edge], limit: int) -> dict[int, Label] | None:
    """:func:`_successor_sets` on bitset labels (the same parts, in the same order)."""
    into: dict[int, int] = {}
    for _, label, dst, _ in edges:
        into[dst] = into.get(dst, 0) | label  # type: ignore[operator]
    targets: dict[int, int] = {0: true}
    for dst, label in into.items():
        bit = 1 << dst
        split: dict[int, int] = {}
        for t, part in targets.items():
            inside = part & label
            if not inside:
                split[t] = part
            elif inside == part:
                split[t | bit] = part
            else:
                split[t | bit] = inside
                split[t] = part & ~label
        if len(split) > limit:
            return None
        targets = split
    return targets  # type: ignore[return-value]


def _scc_index(det: _Det) -> tuple[list[int], int]:
    """The SCC of each state, SCCs numbered sinks first, and their number."""
    comps = strongly_connected_components([[d for _, d in row] for row in det])
    of = [0] * len(det)
    for i, comp in enumerate(comps):
        for q in comp:
            of[q] = i
    return of, len(comps)


def _cycle_word(
    det: _Det,
    scc_of: list[int],
    target: int,
    sigma: Alphabet,
    first: tuple[int, int] | None = None,
    initial: int = 0,
    prefix: tuple[int, ...] | None = None,
) -> Lasso:
    """A word reaching ``target`` from ``initial`` (by ``prefix`` when given) and then
    going round a cycle of its SCC (the shortest one, or the shortest that starts
    with ``first``: a letter and the successor it leads to)."""

    def path(start: int, goal: int, inside: int | None) -> list[int]:
        # Breadth-first; ``start`` is left unseen when it is the goal (a non-empty cycle).
        parent: dict[int, tuple[int, int]] = {}
        seen = {start} if start != goal else set()
        queue = deque([start])
        while queue:
            q = queue.popleft()
            for label, d in det[q]:
                if d in seen or (inside is not None and scc_of[d] != inside):
                    continue
                seen.add(d)
                parent[d] = (q, sigma.pick(label))
                if d == goal:
                    letters = []
                    node = d
                    while True:
                        src, letter = parent[node]
                        letters.append(letter)
                        if src == start:
                            return letters[::-1]
                        node = src
                queue.append(d)
        raise AssertionError("the goal is reachable")

    if prefix is None:
        prefix = () if target == initial else tuple(path(initial, target, None))
    if first is None:
        return Lasso(tuple(prefix), tuple(path(target, target, scc_of[target])))
    letter, d = first
    back = [] if d == target else path(d, target, scc_of[target])
    return Lasso(tuple(prefix), (letter, *back))


def _colours(det: _Det, accepting_scc: list[bool], scc_of: list[int], count: int) -> list[int]:
    """Löding's maximal colouring: non-increasing along edges, even exactly where the
    SCC (with a cycle) is accepting; transient states take their successors' minimum."""
    top = 2 * count + 1
    colour_of_scc = [top] * count
    members: list[list[int]] = [[] for _ in range(count)]
    for q, c in enumerate(scc_of):
        members[c].append(q)
    for c in range(count):  # sinks first: successors are coloured before
        k = top
        cyclic = False
        for q in members[c]:
            for _, d in det[q]:
                if scc_of[d] == c:
                    cyclic = True
                else:
                    k = min(k, colour_of_scc[scc_of[d]])
        if cyclic and (k % 2 == 0) != accepting_scc[c]:
            k -= 1
        colour_of_scc[c] = k
    return [colour_of_scc[scc_of[q]] for q in range(len(det))]


def _minimal_dfa_classes(det: _Det, final: list[bool], sigma: Alphabet) -> list[int]:
    """Moore's partition refinement of a complete DFA (classes numbered from state 0)."""
    block = [1 if f else 0 for f in final]
    count = len(set(block))
    if not sigma.symbolic:
        return _minimal_dfa_bitsets(det, block, count, sigma.num_letters)
    while True:
        sigs: dict[tuple[object, ...], int] = {}
        new = []
        for q in range(len(det)):
            grouped: dict[int, Label] = {}
            for label, d in det[q]:
                b = block[d]
                grouped[b] = sigma.disj(grouped[b], label) if b in grouped else label
            sig = (block[q], frozenset(grouped.items()))
            new.append(sigs.setdefault(sig, len(sigs)))
        if len(sigs) == count or len(sigs) == len(det):  # stable, or nothing left to split
            return new
        block, count = new, len(sigs)


def _minimal_dfa_bitsets(det: _Det, block: list[int], count: int, width: int) -> list[int]:
    """:func:`_minimal_dfa_classes` on bitset labels: a state's signature is one
    integer, the letters towards block ``b`` shifted to bit ``b * width`` (the same
    classes, numbered alike)."""
    n = len(det)
    while True:
        sigs: dict[tuple[int, int], int] = {}
        new = []
        for q in range(n):
            s = 0
            for label, d in det[q]:
                s |= label << (block[d] * width)  # type: ignore[operator]
            new.append(sigs.setdefault((block[q], s), len(sigs)))
        if len(sigs) == count or len(sigs) == n:
            return new
        block, count = new, len(sigs)


#: Cycles tried per SCC by :func:`refuted_by_cycles`.
CYCLES_PER_SCC = 16


def refuted_by_cycles(candidate: Automaton, aut: Automaton, cycles: int = CYCLES_PER_SCC) -> bool:
    """Do ``aut`` and the weak deterministic ``candidate`` disagree on a word that goes
    round one of up to ``cycles`` cycles of an SCC of ``candidate`` (for each SCC)?

    True is a proof that the two languages differ (the word is a counterexample),
    found without the automaton of the negation; False proves nothing.  The cycles
    come in rounds over the edges of the SCC: each starts with one edge, on a letter
    that one edge of ``aut`` also takes (so that the runs of ``aut`` vary), and
    returns by a shortest path.
    """
    if not candidate.initial:
        return False
    det: _Det = [[(e.label, e.dst) for e in edges] for edges in candidate.out]
    scc_of, count = _scc_index(det)
    accepting = [False] * count
    for e in candidate.edges:
        if scc_of[e.src] == scc_of[e.dst] and e.marks | candidate.state_marks[e.src]:
            accepting[scc_of[e.src]] = True  # weak: one marked cycle edge marks them all
    return _disagrees(det, scc_of, count, accepting, aut, candidate.initial[0], cycles)


def _disagrees(
    det: _Det,
    scc_of: list[int],
    count: int,
    accepting: list[bool],
    aut: Automaton,
    init: int,
    cycles: int,
) -> bool:
    """Does ``aut`` accept, against ``accepting``, a word that goes round one of up to
    ``cycles`` cycles of an SCC of the weak deterministic structure ``det`` (from
    ``init``)?  The cycles of :func:`refuted_by_cycles`."""
    sigma = aut.alphabet
    labels = list(dict.fromkeys(e.label for e in aut.edges))
    starts: list[list[tuple[int, int, int, int]]] = [[] for _ in range(count)]
    for q, row in enumerate(det):
        c = scc_of[q]
        for label, d in row:
            if scc_of[d] != c:
                continue
            letters = [sigma.pick(label)]
            for other in labels:
                inside = sigma.conj(label, other)
                if not sigma.is_false(inside):
                    letters.append(sigma.pick(inside))
            for rank, letter in enumerate(dict.fromkeys(letters)):
                starts[c].append((rank, q, letter, d))
    for c, tried in enumerate(starts):
        chosen = sorted(tried)[:cycles]
        words = {_cycle_word(det, scc_of, q, sigma, (x, d), init) for _, q, x, d in chosen}
        if any(accepts(aut, word) != accepting[c] for word in words):
            return True
    return False


#: Cycles tried per SCC of the subset construction by :func:`minimize_wdba` with ``refute``.
SUBSET_CYCLES_PER_SCC = 5


def _refuted_in_subsets(
    det: _Det,
    scc_of: list[int],
    count: int,
    accepting: list[bool],
    sets: list[frozenset[int]],
    aut: Automaton,
) -> bool:
    """Does ``aut`` accept, against ``accepting``, a word that reaches a non-empty set
    of the subset construction ``det`` and goes round a cycle of its SCC starting with
    one of the first :data:`SUBSET_CYCLES_PER_SCC` edges inside that SCC?"""
    sigma = aut.alphabet
    tried = [0] * count
    parent = _first_steps(det, sigma)
    for q, row in enumerate(det):
        c = scc_of[q]
        if tried[c] >= SUBSET_CYCLES_PER_SCC or not sets[q]:
            continue
        prefix = _steps_to(parent, q)
        for label, d in row:
            if scc_of[d] != c:
                continue
            word = _cycle_word(det, scc_of, q, sigma, (sigma.pick(label), d), prefix=prefix)
            if accepts(aut, word) != accepting[c]:
                return True
            tried[c] += 1
            if tried[c] >= SUBSET_CYCLES_PER_SCC:
                break
    return False


def _first_steps(det: _Det, sigma: Alphabet) -> list[tuple[int, int] | None]:
    """The breadth-first tree of ``det`` from state 0: for each state its parent and
    the letter from it (``None`` for state 0), as :func:`_cycle_word`'s search finds
    them (it stops at its goal, whose path is the same)."""
    parent: list[tuple[int, int] | None] = [None] * len(det)
    seen = [False] * len(det)
    seen[0] = True
    queue = deque([0])
    while queue:
        q = queue.popleft()
        for label, d in det[q]:
            if not seen[d]:
                seen[d] = True
                parent[d] = (q, sigma.pick(label))
                queue.append(d)
    return parent


def _steps_to(parent: list[tuple[int, int] | None], q: int) -> tuple[int, ...]:
    """The letters from state 0 to ``q`` along the tree of :func:`_first_steps`."""
    letters: list[int] = []
    while True:
        step = parent[q]
        if step is None:
            return tuple(letters[::-1])
        q, letter = step
        letters.append(letter)


def minimize_wdba(
    aut: Automaton, max_states: int = 256, *, refute: bool = False
) -> Automaton | None:
    """The minimal WDBA of ``L(aut)`` *if that language is WDBA-recognisable*.

    The result is deterministic, has one acceptance set carried by the edges that
    leave accepting states, and no rejecting sink.  It is only a candidate: check
    it with :func:`equivalent`.  ``None`` when the subset construction exceeds
    ``max_states`` states, and with ``refute`` also when a word round a cycle of an
    SCC of the subset construction (:func:`_refuted_in_subsets`) shows
    that the result would not accept ``L(aut)``: the colouring and the minimisation
    keep the language of the subset construction read as a weak automaton (each SCC
    accepting as decided), so such a word is a counterexample for the result too.
    """
    built = powerset(aut, max_states)
    if built is None:
        return None
    sets, det = built
    scc_of, count = _scc_index(det)
    # One cycle decides each SCC; the empty set (no run at all) and SCCs without a
    # cycle are rejecting.
    accepting = [False] * count
    decided = [False] * count
    for q in range(len(det)):
        c = scc_of[q]
        if not decided[c] and sets[q] and any(scc_of[d] == c for _, d in det[q]):
            decided[c] = True
            accepting[c] = accepts(aut, _cycle_word(det, scc_of, q, aut.alphabet))
    if refute and _refuted_in_subsets(det, scc_of, count, accepting, sets, aut):
        return None
    colour = _colours(det, accepting, scc_of, count)
    sigma = aut.alphabet
    cls = _minimal_dfa_classes(det, [c % 2 == 0 for c in colour], sigma)
    n = max(cls) + 1
    rep = [-1] * n
    for q, c in enumerate(cls):
        if rep[c] < 0:
            rep[c] = q
    edges: dict[tuple[int, int], Label] = {}
    for c in range(n):
        for label, d in det[rep[c]]:
            key = (c, cls[d])
            edges[key] = sigma.disj(edges[key], label) if key in edges else label
    even = [colour[rep[c]] % 2 == 0 for c in range(n)]
    result = Automaton(
        alphabet=aut.alphabet,
        num_states=n,
        initial=(cls[0],),
        edges=tuple(Edge(s, label, d, 1 if even[s] else 0) for (s, d), label in edges.items()),
        num_sets=1,
        name=aut.name,
    )
    return useful_part(result)
