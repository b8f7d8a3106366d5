"""Coalitions: the fewest robots whose summed thrust strictly exceeds a need.

§4.1: box D2 needs 6 N, more than any of R1, R2, R3 (2, 3, 5 N) gives alone, so
two robots push it together; R1 + R3 = 7 N > 6 N moves it.  "Strictly greater" is
the paper's moving condition, and the simulator's physics (a box tied to the
ground with a maximum force equal to its need) agrees.

:func:`minimal_coalition` finds the smallest size k that any subset of the
eligible robots can reach, then, among the k-subsets that exceed the need, the one
with the highest mean score (ties: the lexicographically first by fleet index).
It enumerates when there are at most ``exact_limit`` k-subsets and otherwise fills
the k places greedily by score, keeping the remainder feasible (a heuristic: it
still returns a feasible minimal-size coalition).
"""

from __future__ import annotations

import bisect
import itertools
import math

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["minimal_coalition", "can_move", "GrowingCoalitions"]


def can_move(thrust: float, need: float) -> bool:
    """The moving condition: the thrust must be strictly greater than the need."""
    return thrust > need


def minimal_coalition(
    thrust: ArrayLike,
    need: float,
    score: ArrayLike | None = None,
    eligible: ArrayLike | None = None,
    *,
    exact_limit: int = 5000,
) -> tuple[int, ...] | None:
    """Indices (ascending) of a minimal coalition of eligible robots whose summed
    thrust is strictly greater than ``need``; ``None`` if even all of them fall short."""
    th = np.asarray(thrust, dtype=float)
    sc = np.zeros_like(th) if score is None else np.asarray(score, dtype=float)
    mask = np.ones(th.shape, dtype=bool) if eligible is None else np.asarray(eligible, dtype=bool)
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return None
    sums = np.cumsum(np.sort(th[idx])[::-1])
    reach = np.flatnonzero(sums > need)
    if reach.size == 0:
        return None
    size = int(reach[0]) + 1
    if size == 1:
        ok = idx[th[idx] > need]
        return (int(ok[np.argmax(sc[ok])]),)
    if math.comb(idx.size, size) <= exact_limit:
        return _exhaustive(th, sc, idx.tolist(), need, size)
    return _greedy(th, sc, idx, need, size)


def _exhaustive(
    th: np.ndarray, sc: np.ndarray, idx: list[int], need: float, size: int
) -> tuple[int, ...] | None:
    """The ``size``-subset of ``idx`` (ascending) of highest mean score that exceeds the
    need; ties: the first in :func:`itertools.combinations` order."""
    if size == 2:
        return _exhaustive_pairs(th.tolist(), sc.tolist(), idx, need)
    best: tuple[int, ...] | None = None
    best_score = -math.inf
    for combo in itertools.combinations(idx, size):
        if th[list(combo)].sum() > need:
            s = float(sc[list(combo)].mean())
            if s > best_score:
                best, best_score = combo, s
    return best


def _exhaustive_pairs(
    th: list[float], sc: list[float], idx: list[int], need: float
) -> tuple[int, ...] | None:
    """:func:`_exhaustive` for pairs, in Python: the sum and the mean of two values are
    the ones numpy computes."""
    best: tuple[int, ...] | None = None
    best_score = -math.inf
    for a, b in itertools.combinations(idx, 2):
        if th[a] + th[b] > need:
            s = (sc[a] + sc[b]) / 2
            if s > best_score:
                best, best_score = (a, b), s
    return best


def _greedy(
    th: np.ndarray, sc: np.ndarray, idx: np.ndarray, need: float, size: int
) -> tuple[int, ...]:
    """The greedy fill, one array pass per place: the candidates in order of score
    (ties: index), the first whose thrust with the most the other places can still add
    exceeds the need takes the place.  The same choices, made with the same
    floating-point operations, as :func:`_greedy_plain`'s loop over the candidates
    (``tests/test_allocators_tail.py`` compares the two); it keeps the coalition search of
    the remaining-work methods under a second for 1,000 robots (docs/reputation.md)."""
    order = idx[np.lexsort((idx, -sc[idx]))]  # by score, then index
    cand = th[order]
    alive = np.ones(order.size, dtype=bool)
    chosen: list[int] = []
    total = 0.0
    for slot in range(size):
        left = size - slot - 1
        if left == 0:
            ok = alive & (total + cand + 0.0 > need)
        else:
            pool = np.sort(cand[alive])[::-1]
            top = pool[: left + 1]
            with_c = top.sum() - cand  # c among the `left + 1` strongest: the others
            without_c = float(pool[:left].sum())
            others = np.where(cand >= top[-1], with_c, without_c)
            ok = alive & (total + cand + others > need)
        pos = int(np.argmax(ok))
        if ok[pos]:
            chosen.append(int(order[pos]))
            total += cand[pos]
            alive[pos] = False
    return tuple(sorted(chosen))


def _greedy_plain(
    th: np.ndarray, sc: np.ndarray, idx: np.ndarray, need: float, size: int
) -> tuple[int, ...]:
    """The greedy fill as a loop over the candidates (the reference :func:`_greedy`
    is checked against)."""
    chosen: list[int] = []
    total = 0.0
    remaining = list(idx[np.lexsort((idx, -sc[idx]))])  # by score, then index
    for slot in range(size):
        left = size - slot - 1
        pool = np.sort(th[remaining])[::-1]
        for pos, c in enumerate(remaining):
            # the most the other `left` places can add without c
            top = pool[: left + 1]
            if left == 0:
                others = 0.0
            elif th[c] >= top[-1]:
                others = float(top.sum() - th[c])
            else:
                others = float(pool[:left].sum())
            if total + th[c] + others > need:
                chosen.append(int(c))
                total += th[c]
                del remaining[pos]
                break
    return tuple(sorted(chosen))


class GrowingCoalitions:
    """:func:`minimal_coalition` over an eligible set that only grows, with the same
    answers: robots join one by one (:meth:`add`) and :meth:`best` gives what
    ``minimal_coalition(thrust, need, score, eligible, exact_limit=...)`` gives for the
    robots joined so far.

    The coalition search of the remaining-work methods asks this for every time a robot
    becomes free (:func:`~.tail.place_team`); recomputing the score order, the sorted
    thrusts and the greedy fill over the whole fleet at each of these times took most of
    a 10,000-task plan for 1,000 robots (docs/reputation.md, "Speed").  Here the score
    order of the fleet is computed once, the joined robots' thrusts are kept sorted, and
    the greedy fill scans the fleet in score order, skipping the robots not joined, and
    stops at the first that fits, with the same floating-point operations as
    :func:`_greedy_plain` (``tests/test_allocators_tail.py`` compares the answers with
    :func:`minimal_coalition` after each batch of joining robots on random problems).
    """

    def __init__(self, thrust: ArrayLike, score: ArrayLike, *, exact_limit: int = 5000) -> None:
        self._th_arr = np.asarray(thrust, dtype=float)
        self._sc_arr = np.asarray(score, dtype=float)
        self.th: list[float] = self._th_arr.tolist()
        self.sc: list[float] = self._sc_arr.tolist()
        n = len(self.th)
        # the fleet by score, then index: the order the greedy fill tries them in
        self.order: list[int] = np.lexsort((np.arange(n), -self._sc_arr)).tolist()
        self.exact_limit = exact_limit
        self.joined = bytearray(n)  # 1 for the robots that have joined
        self.members: list[int] = []  # the joined robots, in the order they joined
        self.thrusts: list[float] = []  # the joined robots' thrusts, ascending

    def add(self, robots: list[int]) -> None:
        """These robots join the eligible set."""
        th, joined, thrusts = self.th, self.joined, self.thrusts
        for j in robots:
            joined[j] = 1
        if len(robots) < 32:
            for j in robots:
                bisect.insort(thrusts, th[j])
        else:
            thrusts += [th[j] for j in robots]
            thrusts.sort()
        self.members += robots

    def best(self, need: float) -> tuple[int, ...] | None:
        """The minimal coalition of the joined robots, as :func:`minimal_coalition`."""
        thrusts = self.thrusts
        if not thrusts:
            return None
        total = 0.0
        size = 0
        for t in reversed(thrusts):  # the cumulative sums of the strongest
            total += t
            size += 1
            if total > need:
                break
        else:
            return None
        th, order, joined = self.th, self.order, self.joined
        if size == 1:
            for c in order:
                if joined[c] and th[c] > need:
                    return (c,)
        if math.comb(len(self.members), size) <= self.exact_limit:
            if size == 2:
                return _exhaustive_pairs(self.th, self.sc, sorted(self.members), need)
            return _exhaustive(self._th_arr, self._sc_arr, sorted(self.members), need, size)
        chosen: list[int] = []
        taken: list[float] = []  # the chosen robots' thrusts (removed from the pool)
        picked = 0.0
        for slot in range(size):
            left = size - slot - 1
            if left:
                pool = _strongest(thrusts, taken, left + 1)
                with_c = _sum(pool)
                without_c = _sum(pool[:left])
                floor = pool[-1]
            for c in order:
                if not joined[c] or c in chosen:
                    continue
                t = th[c]
                if left == 0:
                    others = 0.0
                elif t >= floor:
                    others = with_c - t
                else:
                    others = without_c
                if picked + t + others > need:
                    chosen.append(c)
                    taken.append(t)
                    picked += t
                    break
        return tuple(sorted(chosen))


def _strongest(ascending: list[float], taken: list[float], k: int) -> list[float]:
    """The k largest of ``ascending`` once each value of ``taken`` is removed once,
    largest first."""
    skip = list(taken)
    out: list[float] = []
    for t in reversed(ascending):
        if t in skip:
            skip.remove(t)
            continue
        out.append(t)
        if len(out) == k:
            break
    return out


def _sum(values: list[float]) -> float:
    """The sum as :func:`_greedy_plain` takes it (``ndarray.sum``, numpy's order of
    additions, which is not the sequential one beyond two values)."""
    if len(values) <= 2:
        return values[0] + values[1] if len(values) == 2 else values[0]
    return float(np.array(values).sum())
