"""``G F ψ`` from a terminal automaton of ``F ψ`` (Spot's ``gf-guarantee``).

When ``F ψ`` is a guarantee property, its minimal weak deterministic automaton
``D`` is *terminal*: one accepting sink, reached exactly on the good prefixes.
``G F ψ`` holds iff ``F ψ`` holds again after each of its good prefixes, so the
automaton of ``G F ψ`` runs ``D`` and, on each edge into the sink, marks the edge
and restarts ``D`` on the same letter (the check of ``F ψ`` then starts at the
letter that ended the last one: witnesses still move on, since every accepting
edge reads a letter).  Each state of the result accepts exactly ``G F ψ``: a state
is pending on a suffix of a check of ``F ψ``, which any word of ``G F ψ``
completes, and every later check is the same.  So the initial state can be any
state; the one with the fewest reachable states is kept, which drops the states
``D`` needs only before its first good prefix.  ``G(F ψ₁ & … & F ψₙ)`` is read as
``G F(ψ₁ & F(ψ₂ & … F ψₙ))``.

This is a candidate beside the tableau's automaton: it is deterministic and often
smaller (``G F(a <-> X X b)``: 4 states where the tableau gives 9).  See
``docs/translator.md``, "Recurrence of a guarantee".
"""

from __future__ import annotations

from collections.abc import Iterable

from ltlkit.automata.alphabet import Alphabet, Label
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.trim import reachable_part, scc_info
from ltlkit.ltl.formula import TRUE, And, F, Formula, Op

__all__ = ["recurrence_goal", "is_terminal", "restarted"]


def recurrence_goal(f: Formula) -> Formula | None:
    """``F ψ`` when ``f`` is ``G F ψ``; ``F(ψ₁ & F(ψ₂ & … F ψₙ))`` when ``f`` is
    ``G(F ψ₁ & … & F ψₙ)`` (the same language under ``G``); else ``None``, and also
    when every ``ψ`` is Boolean: the tableau's ``G F p`` costs no state, and its
    automata of those are already the smallest (``G(F p0 & … & F p15)``, 16 atoms,
    would take minutes here)."""
    if f.op is not Op.G:
        return None
    body = f.args[0]
    goals = (body,) if body.op is Op.F else body.args if body.op is Op.AND else ()
    if not goals or any(c.op is not Op.F for c in goals):
        return None
    if all(c.args[0].is_boolean for c in goals):
        return None
    nested = TRUE
    for c in reversed(goals):
        nested = F(And(c.args[0], nested))
    return nested


def _terminal_states(aut: Automaton) -> set[int]:
    """The states of the accepting SCCs of a one-set automaton."""
    scc_of, accepting = scc_info(aut)
    return {q for q in range(aut.num_states) if accepting[scc_of[q]]}


def is_terminal(aut: Automaton) -> bool:
    """A one-set automaton whose accepting SCCs are closed under successors, complete
    and marked on every edge: a run reaches one of them exactly when a good prefix of
    the language has been read.  The minimal WDBA of a guarantee property is terminal,
    and the tableau of one often is."""
    terminal = _terminal_states(aut)
    if aut.num_sets != 1 or not terminal or any(aut.state_marks):
        return False
    sigma = aut.alphabet
    for q in terminal:
        out = aut.out[q]
        if any(e.dst not in terminal or not e.marks & 1 for e in out):
            return False
        covered = sigma.disj_all(e.label for e in out)
        if not sigma.is_false(sigma.diff(sigma.true, covered)):
            return False
    return True


def restarted(aut: Automaton, *, state_based: bool, replay: bool = True) -> Automaton:
    """The Büchi automaton of ``G F ψ`` from a terminal automaton ``aut`` of ``F ψ``
    (:func:`is_terminal`): transition-based (one set) or, with ``state_based``, one
    accepting state that stands for a restart.

    A deterministic ``aut`` restarts on the letter that ended the check; with
    ``replay``, where the letters that every run to the edge's source has just read
    lead from the initial state (Spot's histories), as if the new check had started
    that many letters earlier.  Its initial state is then the one that reaches the
    fewest states.  A nondeterministic one restarts in its initial state, on the
    same letter only when that state is on no cycle (as Spot does)."""
    terminal = _terminal_states(aut)
    init = aut.initial[0]
    if init in terminal:  # F ψ is valid, and so is G F ψ
        return _true_loop(aut.alphabet, state_based)
    sigma = aut.alphabet
    det = aut.is_deterministic
    scc_of, _ = scc_info(aut)
    on_cycle = any(scc_of[e.dst] == scc_of[init] for e in aut.out[init])
    history = _histories(aut, terminal) if replay and det and not state_based else None
    edges: list[Edge] = []
    for e in aut.edges:
        if e.src in terminal:
            continue
        if e.dst not in terminal:
            edges.append(Edge(e.src, e.label, e.dst, 0))
        elif state_based:
            edges.append(Edge(e.src, e.label, aut.num_states, 0))
        elif e.src == init or (not det and on_cycle):
            edges.append(Edge(e.src, e.label, init, 1))
        else:  # restart on the same letter, within e's label
            start = init if history is None else _replayed(aut, terminal, history[e.src], e)
            for r in aut.out[start]:
                label = sigma.conj(e.label, r.label)
                if not sigma.is_false(label):
                    dst = init if r.dst in terminal else r.dst
                    edges.append(Edge(e.src, label, dst, 1))
    marks = [0] * aut.num_states
    starts = [q for q in range(aut.num_states) if q not in terminal] if det else [init]
    if state_based:  # the accepting state leaves as init does
        accepting = aut.num_states
        edges += [Edge(accepting, r.label, accepting if r.dst in terminal else r.dst, 0)
                  for r in aut.out[init]]
        marks.append(1)
        starts = [*starts, accepting] if det else [accepting]
    whole = Automaton(
        alphabet=sigma,
        num_states=len(marks),
        initial=(init,),
        edges=tuple(edges),
        num_sets=1,
        state_marks=tuple(marks),
        name=aut.name,
    )
    candidates = [reachable_part(whole.replace_unchecked(initial=(q,))) for q in starts]
    return min(candidates, key=lambda a: a.num_states)


def _histories(dfa: Automaton, terminal: set[int]) -> list[list[Label]]:
    """For each state, ``h[0]``, ``h[1]``, …: a label that holds of the last letter,
    of the one before, … on every path into the state (as long as each is not
    ``false`` and every path is that long; at most as long as the longest path)."""
    sigma = dfa.alphabet
    into: list[list[Edge]] = [[] for _ in range(dfa.num_states)]
    for e in dfa.edges:
        if e.src not in terminal:
            into[e.dst].append(e)
    hist: list[list[Label]] = [
        [sigma.disj_all(e.label for e in into[q])] if into[q] else []
        for q in range(dfa.num_states)
    ]
    for depth in range(1, dfa.num_states):
        longer = False
        for q in range(dfa.num_states):
            if len(hist[q]) != depth or q in terminal:
                continue
            if any(len(hist[e.src]) < depth for e in into[q]):
                continue
            label = sigma.disj_all(hist[e.src][depth - 1] for e in into[q])
            if not sigma.is_false(label):
                hist[q].append(label)
                longer = True
        if not longer:
            break
    return hist


def _replayed(dfa: Automaton, terminal: set[int], history: list[Label], e: Edge) -> int:
    """The state the longest usable suffix of ``history`` leads to from the initial
    state: each letter within one edge's label, no terminal state on the way, and no
    edge out of the state into a terminal one on ``e``'s label (the restarted check
    must not end on the letter that starts it)."""
    sigma = dfa.alphabet
    for length in range(len(history), 0, -1):
        q = _follow(dfa, terminal, reversed(history[:length]))
        if q is not None and not any(
            r.dst in terminal and sigma.overlaps(r.label, e.label) for r in dfa.out[q]
        ):
            return q
    return dfa.initial[0]


def _follow(dfa: Automaton, terminal: set[int], labels: Iterable[Label]) -> int | None:
    """Where ``labels`` lead from the initial state of the deterministic ``dfa``, each
    within one edge's label and avoiding ``terminal``; ``None`` where that fails."""
    q = dfa.initial[0]
    for label in labels:
        step = [r for r in dfa.out[q] if dfa.alphabet.implies(label, r.label)]
        if not step or step[0].dst in terminal:
            return None
        q = step[0].dst
    return q


def _true_loop(sigma: Alphabet, state_based: bool) -> Automaton:
    return Automaton(
        alphabet=sigma,
        num_states=1,
        initial=(0,),
        edges=(Edge(0, sigma.true, 0, 0 if state_based else 1),),
        num_sets=1,
        state_marks=(1 if state_based else 0,),
    )
