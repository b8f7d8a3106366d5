"""Are two event automata bisimilar?  The verdict, and a shortest play that tells them apart.

States x, y are *bisimilar* when they are both marked or both unmarked and each
event move of one is matched by a move of the other on the same event into
bisimilar states (Milner, *Communication and Concurrency*, 1989; with marking as
in discrete-event systems); the classes come from
:func:`~ltlkit.automata.bisimulation.bisimulation_classes` on the disjoint union.

When two automata are not bisimilar, :func:`bisimilar` explains why by a play of
the bisimulation game (Stirling, "Local model checking games", CONCUR 1995): an
*attacker* moves on either side, the *defender* must answer on the other side
with the same event; the attacker wins when the two current states differ in
marking or the defender cannot answer.  See :class:`BisimulationResult`.
"""


from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Literal

import numpy as np

from ltlkit.automata.automaton import Automaton
from ltlkit.automata.bisimulation import bisimulation_classes
from ltlkit.automata.lts import LTS, as_lts
from ltlkit.automata.partition import canonical_numbering
from ltlkit.automata.refinement import signature_round

__all__ = ["BisimulationResult", "bisimilar"]

Side = Literal["a", "b"]
SIDES: tuple[Side, Side] = ("a", "b")


@dataclass(frozen=True)
class BisimulationResult:
    """The verdict of :func:`bisimilar` and, when it fails, a witness.

    Attributes
    ----------
    holds:
        Whether the two automata are bisimilar (every initial state of each is
        bisimilar to an initial state of the other).
    distinguishing:
        ``None`` when ``holds``.  Otherwise the events ``s = e1 … ek`` of a
        *shortest winning play* of the bisimulation game from the pair
        ``states``: at step j the attacker fires ``ej`` on side ``attacker[j]``
        and the defender answers with ``ej`` on the other side, reaching
        ``play[j+1]``; the play ends at a pair whose states differ in marking, or
        where the defender cannot fire ``ek`` (that side is ``None`` in
        ``play[-1]``).  The defender always answers so as to survive longest, so
        ``k`` is the least number of moves in which the attacker can force a win
        (the least modal depth of a Hennessy–Milner formula telling the states
        apart); no shorter distinguishing play or formula exists.

        For **deterministic** automata the answers are forced, the sides do not
        matter and ``s`` is exactly a shortest string of
        (L(a) △ L(b)) ∪ (L_m(a) △ L_m(b)): possible from one initial state and not
        the other, or leading to a marked state in one only.  The same holds
        whenever one of the two automata is deterministic and the languages
        differ.  For two nondeterministic automata ``s`` may lie in no symmetric
        difference (trace-equivalent but not bisimilar); ``play`` and
        ``attacker`` then say which transitions the attacker picks.
        ``()`` when exactly one automaton has no initial state.
    states:
        The names ``(name in a, name in b)`` of the two initial states that the
        play separates (``None`` when one side has no initial state).  With several
        initial states: an initial state bisimilar to none of the other side's,
        paired with the one of those it resembles longest.
    play:
        The pairs of state indices ``(state of a, state of b)`` visited, from the
        separated initial pair (``len(distinguishing) + 1`` pairs).
    attacker:
        Which automaton (``"a"`` or ``"b"``) the attacker moves at each step.
    reason:
        One sentence for people: what differs at the end of the play.
    """

    holds: bool
    distinguishing: tuple[str, ...] | None = None
    states: tuple[str, str] | None = None
    play: tuple[tuple[int | None, int | None], ...] | None = None
    attacker: tuple[Side, ...] | None = None
    reason: str = ""

    def __bool__(self) -> bool:
        return self.holds



# The disjoint union and its witnesses ---------------------------------------------


def _union(la: LTS, lb: LTS) -> LTS:
    na = la.num_states
    return LTS.from_arrays(
        la.events,
        na + lb.num_states,
        (),
        np.concatenate((la.marked, lb.marked)),
        np.concatenate((la.src, lb.src + na)),
        np.concatenate((la.event, lb.event)),
        np.concatenate((la.dst, lb.dst + na)),
    )


def bisimilar(a: Automaton | LTS, b: Automaton | LTS) -> BisimulationResult:
    """Whether event automata ``a`` and ``b`` are bisimilar, marking respected.

    Both are compared over the union of their alphabets: an event missing from one
    alphabet is never enabled there.  Several initial states are compared as sets:
    each initial state must be bisimilar to some initial state of the other side.
    The witness is described in :class:`BisimulationResult`.

    Notes
    -----
    The verdict costs one partition refinement of the disjoint union,
    O(m log n).  A witness for two deterministic automata costs a breadth-first
    search of the pairs reachable in their product; otherwise k signature
    rounds over the part reachable from the two initial states, k the length
    of the witness (the rounds give each pair's level: the round that
    separates it).

    Examples
    --------
    >>> from ltlkit.automata.alphabet import Events
    >>> from ltlkit.automata.automaton import Edge
    >>> def aut(edges, marks):
    ...     return Automaton(alphabet=Events(("a", "b")), num_states=len(marks), initial=(0,),
    ...                      edges=tuple(Edge(*e) for e in edges), state_marks=marks,
    ...                      semantics="finite")
    >>> r = bisimilar(aut([(0, 1, 1), (1, 2, 2)], (0, 0, 1)), aut([(0, 1, 1)], (0, 0)))
    >>> r.holds, r.distinguishing, r.reason
    (False, ('a', 'b'), "after a, a's state 1 can do b and b's state 1 cannot")
    """
    la, lb = as_lts(a, "bisimilar()"), as_lts(b, "bisimilar()")
    events = tuple(dict.fromkeys(la.events + lb.events))
    la, lb = la.relabel(events), lb.relabel(events)
    union = _union(la, lb)
    na = la.num_states
    cls = bisimulation_classes(union)
    ia = {cls[x]: x for x in reversed(la.initial)}
    ib = {cls[na + y]: y for y in reversed(lb.initial)}
    if ia.keys() == ib.keys():
        return BisimulationResult(True)
    if not la.initial or not lb.initial:
        side = "a" if la.initial else "b"
        return BisimulationResult(
            False,
            distinguishing=(),
            play=(),
            attacker=(),
            reason=f"{side} has an initial state and the other automaton has none",
        )
    if la.is_deterministic and lb.is_deterministic:
        return _product_witness(la, lb, la.initial[0], lb.initial[0])
    return _game_witness(la, lb, union, cls, ia, ib)


Pair = tuple[int | None, int | None]


def _finish(
    la: LTS, lb: LTS, play: list[Pair], events: list[int], attacker: list[Side]
) -> BisimulationResult:
    """The result for a finished play: ``play[-1]`` differs in marking or has a ``None``."""
    s = tuple(la.events[e] for e in events)
    x, y = play[0]
    assert x is not None and y is not None
    p, q = play[-1]
    if p is not None and q is not None:
        after = f"after {' '.join(s)}, " if s else ""
        pa, pb = f"a's state {la.state_label(p)}", f"b's state {lb.state_label(q)}"
        yes, no = (pa, pb) if la.marked[p] else (pb, pa)
        reason = f"{after}{yes} is marked and {no} is not"
    else:
        p, q = play[-2]
        assert p is not None and q is not None
        after = f"after {' '.join(s[:-1])}, " if len(s) > 1 else ""
        able, unable = ("a", "b") if attacker[-1] == "a" else ("b", "a")
        names = {"a": la.state_label(p), "b": lb.state_label(q)}
        reason = (
            f"{after}{able}'s state {names[able]} can do {s[-1]} and "
            f"{unable}'s state {names[unable]} cannot"
        )
    return BisimulationResult(
        False,
        distinguishing=s,
        states=(la.state_label(x), lb.state_label(y)),
        play=tuple(play),
        attacker=tuple(attacker),
        reason=reason,
    )


def _product_witness(la: LTS, lb: LTS, x: int, y: int) -> BisimulationResult:
    """Shortest witness for two deterministic automata: BFS in their product."""
    ta, tb = la.successor_lists(), lb.successor_lists()
    ma, mb = la.marked.tolist(), lb.marked.tolist()
    parent: dict[tuple[int, int], tuple[tuple[int, int], int] | None] = {(x, y): None}

    def finish(node: tuple[int, int], last: Pair | None, event: int | None) -> BisimulationResult:
        pairs: list[Pair] = [node]
        events: list[int] = []
        while (link := parent[node]) is not None:
            node, e = link
            pairs.append(node)
            events.append(e)
        pairs.reverse()
        events.reverse()
        attacker: list[Side] = ["a"] * len(events)
        if last is not None and event is not None:
            pairs.append(last)
            events.append(event)
            attacker.append("a" if last[0] is not None else "b")
        return _finish(la, lb, pairs, events, attacker)

    if ma[x] != mb[y]:
        return finish((x, y), None, None)
    queue = deque([(x, y)])
    while queue:
        node = queue.popleft()
        rp, rq = ta[node[0]], tb[node[1]]
        for e in sorted(rp.keys() | rq.keys()):
            dp, dq = rp.get(e), rq.get(e)
            if dp is None or dq is None:
                return finish(node, (dp[0] if dp else None, dq[0] if dq else None), e)
            nxt = (dp[0], dq[0])
            if nxt in parent:
                continue
            parent[nxt] = (node, e)
            if ma[nxt[0]] != mb[nxt[1]]:
                return finish(nxt, None, None)
            queue.append(nxt)
    raise AssertionError("non-bisimilar deterministic automata without a witness")


def _reachable(lts: LTS, roots: list[int]) -> tuple[LTS, list[int]]:
    """The part of ``lts`` reachable from ``roots``, and the old index of each new state."""
    start = lts.out_start.tolist()
    dst = lts.dst.tolist()
    order = list(dict.fromkeys(roots))
    seen = set(order)
    pos = 0
    while pos < len(order):
        q = order[pos]
        for d in dst[start[q] : start[q + 1]]:
            if d not in seen:
                seen.add(d)
                order.append(d)
        pos += 1
    new = np.full(lts.num_states, -1, dtype=np.int64)
    new[order] = np.arange(len(order))
    keep = new[lts.src] >= 0
    sub = LTS.from_arrays(
        lts.events,
        len(order),
        (),
        lts.marked[order],
        new[lts.src[keep]],
        lts.event[keep],
        new[lts.dst[keep]],
    )
    return sub, order


def _game_witness(
    la: LTS, lb: LTS, union: LTS, cls: list[int], ia: dict[int, int], ib: dict[int, int]
) -> BisimulationResult:
    """Shortest winning play of the bisimulation game, from the levels of signature rounds.

    Round j of signature refinement separates exactly the pairs that are not
    j-step bisimilar; the *level* of a pair is the round that separates it.  From
    a pair of level k ≥ 1 the attacker has a move all of whose answers have level
    ≤ k-1, and the defender an answer of level exactly k-1; level 0 differs in
    marking.
    """
    na = la.num_states
    a_side = [x for x in la.initial if cls[x] not in ib]
    if a_side:
        start, others = a_side[0], [na + y for y in lb.initial]
    else:
        start = na + next(y for y in lb.initial if cls[na + y] not in ia)
        others = list(la.initial)
    sub, old = _reachable(union, [start, *others])
    new = {q: i for i, q in enumerate(old)}
    u, vs = new[start], [new[v] for v in others]
    first = np.asarray(canonical_numbering(sub.marked), dtype=np.int64)
    levels = [first]
    count = int(first.max()) + 1
    while any(levels[-1][u] == levels[-1][v] for v in vs):
        blocks, count = signature_round(sub, levels[-1], count)
        levels.append(blocks)

    def level(p: int, q: int) -> int:
        return next(j for j, blocks in enumerate(levels) if blocks[p] != blocks[q])

    v = max(vs, key=lambda w: level(u, w))
    pa, pb = (u, v) if a_side else (v, u)
    succ = sub.successor_lists()
    pairs: list[tuple[int | None, int | None]] = [(pa, pb)]
    events: list[int] = []
    attacker: list[Side] = []
    while (k := level(pa, pb)) > 0:
        before = levels[k - 1]
        best: tuple[int, int, Side, int, int, list[int]] | None = None
        for rank, side in enumerate(SIDES):
            mover, other = (pa, pb) if side == "a" else (pb, pa)
            for e in sorted(succ[mover]):
                replies = succ[other].get(e, [])
                for t in succ[mover][e]:
                    if all(before[t] != before[r] for r in replies):
                        cand = (len(replies), rank, side, e, t, replies)
                        if best is None or cand[:2] < best[:2]:
                            best = cand
        assert best is not None, "a pair of level k ≥ 1 has an attacking move"
        _, _, side, e, t, replies = best
        events.append(e)
        attacker.append(side)
        if not replies:
            pairs.append((t, None) if side == "a" else (None, t))
            break
        if k >= 2:
            twice = levels[k - 2]
            r = next(r for r in replies if twice[t] == twice[r])
        else:
            r = replies[0]
        pa, pb = (t, r) if side == "a" else (r, t)
        pairs.append((pa, pb))
    # Back to the indices of a and b.
    def back(p: int | None, side: Side) -> int | None:
        if p is None:
            return None
        q = old[p]
        return q if side == "a" else q - na

    play = [(back(p, "a"), back(q, "b")) for p, q in pairs]
    return _finish(la, lb, play, events, attacker)
