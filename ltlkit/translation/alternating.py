"""The very weak alternating automaton of an NNF formula, its transitions computed symbolically.

Each temporal subformula is a state; a transition is ``(label, targets, fulfilled)``,
targets and fulfilled eventualities as bitsets over the states (Gastin & Oddoux,
*Fast LTL to Büchi automata translation*, CAV 2001).  :mod:`ltlkit.translation.translator`
builds the TGBA from products of these transitions; ``docs/translator.md`` explains
the refinements (``G F p`` obligations, pruning of dominated transitions, suspension).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from ltlkit.automata.alphabet import Alphabet, Label, bits, label_of_formula
from ltlkit.ltl.eventual import is_suspendable
from ltlkit.ltl.formula import TRUE, Formula, Op
from ltlkit.ltl.printer import conjunction_text
from ltlkit.ltl.simplify import is_gf
from ltlkit.ltl.syntactic_implication import Implication

__all__ = ["Alternating", "Trans", "MAX_CROSSED_GF", "product_of", "one_at_a_time", "minimal",
           "prune_alternating", "postponed", "fulfil"]

#: Up to this many ``G F p`` obligations of one state are crossed (``2**n`` edges, which
#: can be deterministic); beyond, each is offered on its own edge (docs/translator.md).
MAX_CROSSED_GF = 6

# A transition of the alternating automaton: (label, target states, fulfilled eventualities),
# the last two as bitsets over the indices of :class:`Alternating`'s states.
Trans = tuple[Label, int, int]


@dataclass
class Alternating:
    """Symbolic transitions of the alternating automaton of one NNF formula."""

    alphabet: Alphabet
    states: list[Formula] = field(default_factory=list)
    index: dict[Formula, int] = field(default_factory=dict)
    eventualities: int = 0  # bitset of states that are U / F / M / GF obligations
    gf_states: int = 0  # bitset of the G F p states (p Boolean)
    suspendable_f: int = 0  # bitset of the suspendable F states
    boolean_f: int = 0  # bitset of the F p states (p Boolean)
    memo: dict[Formula, tuple[Trans, ...]] = field(default_factory=dict)
    implication: Implication | None = None
    # Conjunctions whose obligations make a target set alone (alone_conjunctions):
    # there they postpone as states do (_waiting_conjuncts).
    alone: frozenset[Formula] = frozenset()
    # For each state bit g: (bitset of the states checked, bitset of those f with f -> g).
    implied_by: dict[int, tuple[int, int]] = field(default_factory=dict)

    def implied_mask(self, g: int, among: int) -> int:
        """The bitset of the states of ``among`` that imply state ``g`` (each pair is
        decided once; states outside ``among`` may be missing)."""
        if self.implication is None:
            return 1 << g
        checked, mask = self.implied_by.get(g, (1 << g, 1 << g))
        todo = among & ~checked
        if todo:
            goal = self.states[g]
            implies = self.implication.implies
            for f in bits(todo):
                if implies(self.states[f], goal):
                    mask |= 1 << f
            self.implied_by[g] = (checked | todo, mask)
        return mask

    def implied_masks(self, among: int) -> list[tuple[int, int]]:
        """``(1 << g, implied_mask(g, among))`` for each state ``g`` of ``among``: with
        :func:`closure`, the conjunction of ``strong`` implies that of any ``weak``
        within ``among`` iff ``weak & ~closure(strong, masks) == 0``.  (The loop of
        :meth:`implied_mask`, written out: the translator asks for every state.)"""
        if self.implication is None:
            return [(1 << g, 1 << g) for g in bits(among)]
        implied_by, states, implies = self.implied_by, self.states, self.implication.implies
        out = []
        for g in bits(among):
            bit = 1 << g
            checked, mask = implied_by.get(g, (bit, bit))
            todo = among & ~checked
            if todo:
                goal = states[g]
                for f in bits(todo):
                    if implies(states[f], goal):
                        mask |= 1 << f
                implied_by[g] = (checked | todo, mask)
            out.append((bit, mask))
        return out

    def bit(self, f: Formula) -> int:
        i = self.index.get(f)
        if i is None:
            i = len(self.states)
            self.index[f] = i
            self.states.append(f)
            gf = is_gf(f)
            if f.op in (Op.U, Op.F, Op.M) or gf:
                self.eventualities |= 1 << i
            if gf:
                self.gf_states |= 1 << i
            if f.op is Op.F:
                if f.args[0].is_boolean:
                    self.boolean_f |= 1 << i
                elif is_suspendable(f):
                    self.suspendable_f |= 1 << i
        return 1 << i

    def bar(self, f: Formula) -> list[int]:
        """``f`` as a disjunction of conjunctions of states (target sets)."""
        if f is TRUE:
            return [0]
        if f.op is Op.FALSE:
            return []
        if f.op is Op.AND:
            out = [0]
            for a in f.args:
                out = minimal({x | y for x in out for y in self.bar(a)})
            return out
        if f.op is Op.OR:
            return minimal({t for a in f.args for t in self.bar(a)})
        return [self.bit(f)]

    def delta(self, f: Formula) -> tuple[Trans, ...]:
        """The transitions of ``f`` (Gastin & Oddoux's δ, extended to W, M and GF)."""
        found = self.memo.get(f)
        if found is not None:
            return found
        sigma = self.alphabet
        full = sigma.true
        op = f.op
        out: list[Trans]
        if f.is_boolean:
            label = label_of_formula(sigma, f)
            out = [] if sigma.is_false(label) else [(label, 0, 0)]
        elif op is Op.AND:
            out = [(full, 0, 0)]
            waiting = _waiting_conjuncts(f) if f in self.alone else ()
            for a in f.args:
                own = ((full, self.bit(a), 0),) if a in waiting else self.delta(a)
                out = product_of(sigma, out, own)
        elif op is Op.OR:
            out = [t for a in f.args for t in self.delta(a)]
        elif op is Op.X:
            out = [(full, t, 0) for t in self.bar(f.args[0])]
        else:
            me = self.bit(f)
            stay = ((full, me, 0),)
            if is_gf(f):
                p = label_of_formula(sigma, f.args[0].args[0])
                out = [(full, me, 0)] + ([] if sigma.is_false(p) else [(p, me, me)])
            elif op is Op.F:
                out = fulfil(self.delta(f.args[0]), me) + list(stay)
            elif op is Op.G:
                out = product_of(sigma, self.delta(f.args[0]), stay)
            elif op is Op.U:
                a, b = f.args
                out = fulfil(self.delta(b), me) + product_of(sigma, self.delta(a), stay)
            elif op is Op.W:
                a, b = f.args
                out = list(self.delta(b)) + product_of(sigma, self.delta(a), stay)
            elif op is Op.R:
                a, b = f.args
                both = product_of(sigma, self.delta(a), self.delta(b))
                out = both + product_of(sigma, self.delta(b), stay)
            elif op is Op.M:
                a, b = f.args
                both = product_of(sigma, self.delta(a), self.delta(b))
                out = fulfil(both, me) + product_of(sigma, self.delta(b), stay)
            else:  # pragma: no cover - nnf leaves no other operator
                raise AssertionError(op)
        result = tuple(prune_alternating(sigma, out))
        self.memo[f] = result
        return result

    def marks(self, targets: int, fulfilled: int) -> int:
        """Eventualities whose set an edge visits: not pending after it, or fulfilled by it."""
        return self.eventualities & (~targets | fulfilled)

    def name(self, targets: int) -> str:
        """The conjunction of the obligations ``targets``, as Spot prints it."""
        return conjunction_text([self.states[i] for i in bits(targets)])


def closure(strong: int, masks: list[tuple[int, int]]) -> int:
    """``strong`` and every state ``g`` of ``masks`` (pairs ``(1 << g, implied_mask(g, ...))``
    from :meth:`Alternating.implied_masks`) that a state of ``strong`` implies."""
    out = strong
    for bit, mask in masks:
        if mask & strong:
            out |= bit
    return out


def fulfil(trans: Iterable[Trans], me: int) -> list[Trans]:
    return [(c, t, f | me) for c, t, f in trans]


def product_of(sigma: Alphabet, xs: Iterable[Trans], ys: Iterable[Trans]) -> list[Trans]:
    ys = tuple(ys)
    out = []
    if not sigma.symbolic:  # bitset labels: the same products by integer operations
        for c1, t1, f1 in xs:
            for c2, t2, f2 in ys:
                c = c1 & c2  # type: ignore[operator]
                if c:
                    out.append((c, t1 | t2, f1 | f2))
        return out
    conj, is_false = sigma.conj, sigma.is_false
    for c1, t1, f1 in xs:
        for c2, t2, f2 in ys:
            c = conj(c1, c2)
            if not is_false(c):
                out.append((c, t1 | t2, f1 | f2))
    return out


def one_at_a_time(
    sigma: Alphabet, xs: Iterable[Trans], gf: list[tuple[int, Label]]
) -> list[Trans]:
    """The product of ``xs`` with the ``G F p`` obligations ``gf`` (state bit, label of
    ``p``), each edge fulfilling at most one of them: the same language as the full
    product, whose edge fulfilling a set of them a run can replace by edges
    fulfilling one at a time, round robin (docs/translator.md, "Many G F")."""
    stay = 0
    for bit, _ in gf:
        stay |= bit
    out = []
    for c, t, f in xs:
        out.append((c, t | stay, f))
        for bit, p in gf:
            c2 = sigma.conj(c, p)
            if not sigma.is_false(c2):
                out.append((c2, t | stay, f | bit))
    return out


def minimal(sets: Iterable[int]) -> list[int]:
    """The subset-minimal elements (a conjunction implies its sub-conjunctions)."""
    ordered = sorted(set(sets), key=lambda s: (s.bit_count(), s))
    out: list[int] = []
    for s in ordered:
        if not any(m & ~s == 0 for m in out):
            out.append(s)
    return out


def _target_count(x: Trans) -> int:
    return x[1].bit_count()


def prune_alternating(sigma: Alphabet, trans: list[Trans]) -> list[Trans]:
    """Merge transitions that differ only in label; drop dominated ones.

    ``(c, t, f)`` is dominated by ``(c', t', f')`` when ``c ⊆ c'``, ``t' ⊆ t`` and every
    eventuality fulfilled by the first is fulfilled or not pending in the second
    (Gastin & Oddoux, §4 "simplification").
    """
    if len(trans) < 2:
        return list(trans)  # nothing to merge or dominate
    if not sigma.symbolic:
        return _prune_bitsets(trans)
    return _prune_labels(sigma, trans)


def _prune_labels(sigma: Alphabet, trans: list[Trans]) -> list[Trans]:
    """:func:`prune_alternating` for any label algebra."""
    implies, disj = sigma.implies, sigma.disj
    merged: dict[tuple[int, int], Label] = {}
    for c, t, f in trans:
        key = (t, f)
        found = merged.get(key)
        merged[key] = c if found is None else disj(found, c)
    items = sorted(((c, t, f) for (t, f), c in merged.items()), key=_target_count)
    kept: list[Trans | None] = []  # None: dropped since
    with_targets: dict[int, list[int]] = {}  # the positions in kept of each target set
    for c, t, f in items:
        for x in kept:
            if x is not None:
                c2, t2, f2 = x
                if t2 & ~t == 0 and f & ~f2 & t2 == 0 and implies(c, c2):
                    break  # dominated by a kept transition
        else:
            # A kept transition has no more targets than this one (the order), so
            # this one can only dominate those with exactly its targets.
            same = with_targets.setdefault(t, [])
            for i in same:
                x = kept[i]
                if x is not None and x[2] & ~f & t == 0 and implies(x[0], c):
                    kept[i] = None
            same.append(len(kept))
            kept.append((c, t, f))
    return [x for x in kept if x is not None]


def _prune_bitsets(trans: list[Trans]) -> list[Trans]:
    """:func:`prune_alternating` on bitset labels (the same transitions, in the same
    order, by integer operations: ``c`` implies ``c2`` iff ``c & ~c2 == 0``)."""
    merged: dict[tuple[int, int], int] = {}
    for c, t, f in trans:
        key = (t, f)
        found = merged.get(key)
        merged[key] = c if found is None else found | c  # type: ignore[operator, assignment]
    items = sorted(((c, t, f) for (t, f), c in merged.items()), key=_target_count)
    kept: list[tuple[int, int, int] | None] = []  # None: dropped since
    with_targets: dict[int, list[int]] = {}  # the positions in kept of each target set
    for c, t, f in items:
        for x in kept:
            if x is not None:
                c2, t2, f2 = x
                if not t2 & ~t and not f & ~f2 & t2 and not c & ~c2:
                    break  # dominated by a kept transition
        else:
            same = with_targets.setdefault(t, [])
            for i in same:
                x = kept[i]
                if x is not None and not x[2] & ~f & t and not x[0] & ~c:
                    kept[i] = None
            same.append(len(kept))
            kept.append((c, t, f))
    return [x for x in kept if x is not None]  # type: ignore[misc]


def _waiting_conjuncts(f: Formula) -> tuple[Formula, ...]:
    """The suspendable ``F`` conjuncts of the conjunction ``f`` that may wait one step,
    as :func:`postponed` lets them wait in a state: when every other conjunct is
    Boolean or ``F p`` with ``p`` Boolean (and there is one such ``F p``).  A suspendable
    ``F u`` holds now iff it holds at the next position, so staying once loses no word.
    Used for the conjunctions of :func:`alone_conjunctions`, whose obligations no
    state has seen yet (``(F!a & FGb) | (Ga & GF!b)`` gets no state ``G b & F !a``)."""
    waiting = []
    boolean_f = False
    for a in f.args:
        if a.op is Op.F:
            if a.args[0].is_boolean:
                boolean_f = True
                continue
            if is_suspendable(a):
                waiting.append(a)
                continue
        if not a.is_boolean:
            return ()
    return tuple(waiting) if boolean_f else ()


def alone_conjunctions(f: Formula, initial: bool) -> frozenset[Formula]:
    """The conjunctions of ``f`` whose transitions' targets are their own obligations
    alone: the disjuncts of the initial state (``initial``: ``f`` is a state), and those
    of the operand of ``F``, of the right operand of ``U`` and ``W``, wherever these
    occur (the transitions that fulfil or leave them carry no other obligation of
    theirs)."""
    out: set[Formula] = set()

    def disjuncts(g: Formula) -> None:
        if g.op is Op.OR:
            for a in g.args:
                disjuncts(a)
        elif g.op is Op.AND:
            out.add(g)
            temporal = [a for a in g.args if not a.is_boolean]
            if len(temporal) == 1:  # p & (x | y): the disjuncts of x | y alone too
                disjuncts(temporal[0])

    if initial:
        disjuncts(f)
    seen: set[Formula] = set()
    todo = [f]
    while todo:
        g = todo.pop()
        if g in seen or g.is_boolean:
            continue
        seen.add(g)
        if g.op is Op.F:
            disjuncts(g.args[0])
        elif g.op in (Op.U, Op.W):
            disjuncts(g.args[1])
        todo.extend(g.args)
    return frozenset(out)


def postponed(builder: Alternating, state: int) -> set[int]:
    """Suspendable ``F`` obligations that wait while the rest of the state is ``F p``
    obligations with Boolean ``p``: a suspendable formula holds at a position iff
    it holds at any later one, and those ``F p`` leave the state for good once
    fulfilled (an accepting run fulfils them), so committing later loses no word
    (Babiak et al., TACAS 2012, suspension).  ``state`` is a bitset of the builder's
    states."""
    waiting = state & builder.suspendable_f
    rest = state & ~waiting
    if not waiting or not rest or rest & ~builder.boolean_f:
        return set()
    return set(bits(waiting))
