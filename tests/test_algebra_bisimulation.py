"""Bisimulation: classes against naive refinement, quotients, verdicts and witnesses."""

from __future__ import annotations

import random

import numpy as np
from hypothesis import example, given, settings
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.automata.bisimulation import (
    REDUCED,
    _bitset_signature_classes,
    _labelled_signature_classes,
    bisimulation_classes,
    mark_width,
    quotient,
    signature_classes,
)
from ltlkit.automata.bisimulation_game import bisimilar
from ltlkit.automata.lts import LTS
from ltlkit.automata.minimize import minimize
from ltlkit.automata.reduce import merge_parallel_edges
from ltlkit.automata.refinement import coarsest_partition, hopcroft, valmari
from tests.automaton_strategies import automata
from tests.event_automata_strategies import (
    all_words,
    deterministic_event_automata,
    event_alphabets,
    event_automata,
    run,
)

SETTINGS = settings()

AB = Events(("a", "b", "c"))


def aut(n: int, edges: list[tuple[int, str, int]], marked: set[int] | None = None,
        initial: tuple[int, ...] = (0,), events: Events = AB) -> Automaton:
    """A small event automaton from ``(src, event, dst)`` triples (all marked by default)."""
    marks = tuple(int(marked is None or q in marked) for q in range(n))
    return Automaton(
        alphabet=events, num_states=n, initial=initial,
        edges=tuple(Edge(s, events.atom(e), d) for s, e, d in edges),
        state_marks=marks, semantics="finite",
    )


# Naive oracles ---------------------------------------------------------------------


def naive_levels(a: Automaton) -> list[list[int]]:
    """Partitions P_0 (marking), P_1, … of naive signature refinement up to the fixpoint."""
    succ: list[set[tuple[str, int]]] = [set() for _ in range(a.num_states)]
    for e in a.edges:
        for i in range(len(a.alphabet.names)):
            if e.label >> i & 1:
                succ[e.src].add((a.alphabet.names[i], e.dst))
    blocks = [m & 1 for m in a.state_marks]
    levels = [blocks]
    while True:
        sigs: dict[object, int] = {}
        new = [
            sigs.setdefault((blocks[q], frozenset((x, blocks[d]) for x, d in succ[q])), len(sigs))
            for q in range(a.num_states)
        ]
        if len(sigs) == len(set(blocks)):
            return levels
        blocks = new
        levels.append(blocks)


def same_partition(x: list[int], y: list[int]) -> bool:
    return all((x[p] == x[q]) == (y[p] == y[q]) for p in range(len(x)) for q in range(len(x)))


def disjoint_union(a: Automaton, b: Automaton) -> Automaton:
    """a + b over the union of the alphabets (b's states shifted by a's count)."""
    names = tuple(dict.fromkeys(a.alphabet.names + b.alphabet.names))
    ab = Events(names)

    def lift(x: Automaton, shift: int) -> list[Edge]:
        out = []
        for e in x.edges:
            for i, name in enumerate(x.alphabet.names):
                if e.label >> i & 1:
                    out.append(Edge(e.src + shift, ab.atom(name), e.dst + shift))
        return out

    return Automaton(
        alphabet=ab, num_states=a.num_states + b.num_states, initial=(),
        edges=tuple(lift(a, 0) + lift(b, a.num_states)),
        state_marks=a.state_marks + b.state_marks, semantics="finite",
    )


# Classes ---------------------------------------------------------------------------


@SETTINGS
@given(event_automata(max_states=6, max_edges=14, max_initial=2))
def test_bisimulation_agrees_with_naive_refinement(a: Automaton) -> None:
    want = naive_levels(a)[-1]
    assert same_partition(bisimulation_classes(a), want)
    lts = LTS.from_automaton(a)
    marks = lts.marked.astype(int)
    assert same_partition(valmari(lts, marks), want)  # Valmari alone
    assert same_partition(coarsest_partition(lts, marks, max_rounds=1, min_growth=1.0), want)
    assert same_partition(signature_classes(a), want)  # the labelled refinement ω-automata use


@SETTINGS
@given(event_automata(max_states=6, max_edges=14, max_initial=2))
def test_labelled_quotient_of_an_omega_reading_keeps_the_classes(a: Automaton) -> None:
    """Read as a Büchi automaton (marked = accepting), the quotient merges the same states."""
    omega = a.replace(semantics="omega", num_sets=1)
    cls = bisimulation_classes(omega)
    assert same_partition(cls, naive_levels(a)[-1])
    assert quotient(omega).num_states == max(cls, default=-1) + 1


@SETTINGS
@given(deterministic_event_automata(max_states=6))
def test_hopcroft_agrees_with_naive_refinement_on_deterministic(a: Automaton) -> None:
    lts = LTS.from_automaton(a)
    assert same_partition(hopcroft(lts, lts.marked.astype(int)), naive_levels(a)[-1])


def test_valmari_handles_long_refinement_chains() -> None:
    # A cycle with one marked state needs n/2 naive rounds; the hybrid hands over early.
    n = 301
    ring = aut(n, [(q, "a", (q + 1) % n) for q in range(n)], marked={0})
    assert bisimulation_classes(ring) == list(range(n))
    lts = LTS.from_automaton(ring)
    assert coarsest_partition(lts, lts.marked.astype(int), max_rounds=3) == list(range(n))
    # Doubling a ring gives pairs of bisimilar states.
    double = aut(2 * n, [(q, "a", (q + 1) % (2 * n)) for q in range(2 * n)], marked={0, n})
    assert bisimulation_classes(double) == list(range(n)) * 2


def test_classes_are_numbered_by_first_state_and_accept_lts() -> None:
    a = aut(4, [(0, "a", 1), (0, "a", 2), (2, "b", 3), (1, "b", 3)], marked={3})
    assert bisimulation_classes(a) == [0, 1, 1, 2]
    assert bisimulation_classes(LTS.from_automaton(a)) == [0, 1, 1, 2]


@SETTINGS
@given(event_automata(max_states=6, max_edges=14, max_initial=2))
def test_quotient_is_bisimilar_and_has_no_bisimilar_states(a: Automaton) -> None:
    q = quotient(a)
    assert bisimilar(a, q).holds
    classes = bisimulation_classes(q)
    assert classes == list(range(q.num_states))


@SETTINGS
@given(automata(max_states=6, max_edges=14, num_sets=None, state_based=None))
def test_an_omega_quotient_is_known_to_be_reduced(a: Automaton) -> None:
    # quotient() records that its result has no bisimilar states and returns such an
    # automaton as it is: the record must be true.
    q = quotient(a)
    assert q.memo.get(REDUCED)
    assert signature_classes(q) == list(range(q.num_states))
    assert quotient(q) is q
    merged = merge_parallel_edges(q)  # keeps the fact: it must stay true
    assert signature_classes(merged) == list(range(merged.num_states))


@SETTINGS
@given(automata(max_states=6, max_edges=14, num_sets=None, state_based=None), st.booleans())
@example(  # two states apart only by the marks of their edges
    Automaton(alphabet=AB, num_states=2, initial=(0,), num_sets=1,
              edges=(Edge(0, 0b111, 0, 1), Edge(1, 0b111, 0, 0))),
    False,
)
def test_bitset_signatures_give_the_labelled_classes(a: Automaton, finite: bool) -> None:
    # The one-integer signatures of bitset labels must split exactly as the unions of
    # labels per (target class, visited sets) do.
    if finite:
        a = a.replace(semantics="finite", num_sets=0, edges=tuple(
            Edge(e.src, e.label, e.dst) for e in a.edges), state_marks=tuple(
            m & 1 for m in a.state_marks))
    stride = (1 << mark_width(a)) * a.alphabet.num_letters
    assert _bitset_signature_classes(a, stride) == _labelled_signature_classes(a)


# Verdicts --------------------------------------------------------------------------


@SETTINGS
@given(
    event_alphabets(max_events=2).flatmap(
        lambda ab: st.tuples(deterministic_event_automata(alphabet=ab, max_states=4),
                             deterministic_event_automata(alphabet=ab, max_states=4))
    )
)
def test_bisimilar_iff_same_languages_for_deterministic(pair: tuple[Automaton, Automaton]) -> None:
    a, b = pair
    k = a.num_states + b.num_states  # differing DFAs differ on a string of length < n_a + n_b
    same = all(run(a, w) == run(b, w) for w in all_words(a.alphabet.names, k))
    assert bisimilar(a, b).holds == same


@SETTINGS
@given(st.data())
def test_bisimilar_agrees_with_the_union_partition(data: st.DataObject) -> None:
    a = data.draw(event_automata(max_states=4, max_edges=8, max_initial=2))
    b = data.draw(event_automata(max_states=4, max_edges=8, max_initial=2))
    blocks = naive_levels(disjoint_union(a, b))[-1]
    ia = {blocks[x] for x in a.initial}
    ib = {blocks[a.num_states + y] for y in b.initial}
    assert bisimilar(a, b).holds == (ia == ib)


def test_bisimilar_compares_over_the_union_of_alphabets() -> None:
    a = aut(2, [(0, "a", 1)], events=Events(("a",)))
    b = aut(2, [(0, "a", 1)], events=Events(("a", "z")))
    assert bisimilar(a, b).holds
    c = aut(2, [(0, "a", 1), (1, "z", 1)], events=Events(("a", "z")))
    r = bisimilar(a, c)
    assert not r.holds and r.distinguishing == ("a", "z")


def test_several_initial_states_are_compared_as_sets() -> None:
    two = aut(3, [(0, "a", 0), (1, "b", 1)], initial=(0, 1))
    swapped = aut(3, [(1, "a", 1), (2, "b", 2)], initial=(2, 1))
    assert bisimilar(two, swapped).holds
    one = aut(2, [(0, "a", 0)])
    r = bisimilar(two, one)
    assert not r.holds and r.distinguishing == ("b",) and r.states == ("1", "0")
    none = aut(1, [], initial=())
    r = bisimilar(one, none)
    assert not r.holds and r.distinguishing == () and r.states is None


def test_trace_equivalent_automata_are_told_apart_by_a_play() -> None:
    # a.(b + c) against a.b + a.c: the same strings, not bisimilar.
    x = aut(4, [(0, "a", 1), (1, "b", 2), (1, "c", 3)])
    y = aut(5, [(0, "a", 1), (0, "a", 2), (1, "b", 3), (2, "c", 4)])
    r = bisimilar(x, y)
    assert not r.holds
    assert len(r.distinguishing or ()) == 2
    # The attacker moves into one of y's branches, then plays what that branch lacks.
    assert r.attacker == ("b", "a") and r.play is not None and r.play[-1][1] is None
    assert "cannot" in r.reason


# Witnesses -------------------------------------------------------------------------


def level(levels: list[list[int]], p: int, q: int) -> int | None:
    return next((j for j, blocks in enumerate(levels) if blocks[p] != blocks[q]), None)


def check_play(a: Automaton, b: Automaton, r, union_levels: list[list[int]]) -> None:
    """The play is legal, each attacker move wins fastest, each answer resists longest."""
    s, play, attacker = r.distinguishing, r.play, r.attacker
    assert s is not None and play is not None and attacker is not None
    assert len(play) == len(s) + 1 == len(attacker) + 1
    n = a.num_states
    ua, ub = {**a.alphabet.index}, {**b.alphabet.index}

    def moves(x: Automaton, index: dict[str, int], q: int, e: str) -> set[int]:
        return {t.dst for t in x.out[q] if e in index and t.label >> index[e] & 1}

    for j, (e, side) in enumerate(zip(s, attacker, strict=True)):
        p, q = play[j]
        assert p is not None and q is not None
        k = level(union_levels, p, n + q)
        assert k == len(s) - j  # the play is as long as the pair's level: no shorter win
        p2, q2 = play[j + 1]
        if side == "a":
            assert p2 in moves(a, ua, p, e)
            replies, got = moves(b, ub, q, e), q2
            others = [n + y for y in replies]
            mover = p2
        else:
            assert q2 in moves(b, ub, q, e)
            replies, got = moves(a, ua, p, e), p2
            others = list(replies)
            mover = n + q2
        assert all((level(union_levels, mover, o) or 0) <= k - 1 for o in others)
        assert all(level(union_levels, mover, o) is not None for o in others)
        if got is None:
            assert not replies and j == len(s) - 1
        else:
            assert got in replies
    p, q = play[-1]
    if p is not None and q is not None:
        assert (a.state_marks[p] & 1) != (b.state_marks[q] & 1)


@SETTINGS
@given(st.data())
def test_distinguishing_play_is_a_shortest_winning_play(data: st.DataObject) -> None:
    ab = data.draw(event_alphabets(max_events=3))
    a = data.draw(event_automata(alphabet=ab, max_states=4, max_edges=8))
    b = data.draw(event_automata(alphabet=ab, max_states=4, max_edges=8))
    r = bisimilar(a, b)
    if r.holds:
        return
    levels = naive_levels(disjoint_union(a, b))
    assert r.states == (a.state_label(a.initial[0]), b.state_label(b.initial[0]))
    check_play(a, b, r, levels)


def test_defender_answers_resist_longest() -> None:
    # Found by random search: answering with an arbitrary successor ends the play early.
    a = aut(3, [(1, "b", 0), (1, "a", 1), (0, "b", 0), (0, "b", 2), (2, "a", 1), (2, "b", 0),
                (0, "b", 1)], marked=set())
    b = aut(3, [(0, "b", 0), (0, "b", 1), (0, "b", 2), (2, "b", 2), (1, "a", 1), (1, "b", 0)],
            marked=set())
    r = bisimilar(a, b)
    assert not r.holds
    check_play(a, b, r, naive_levels(disjoint_union(a, b)))


@SETTINGS
@given(
    event_alphabets(max_events=3).flatmap(
        lambda ab: st.tuples(deterministic_event_automata(alphabet=ab, max_states=4),
                             deterministic_event_automata(alphabet=ab, max_states=4))
    )
)
@example((aut(3, [(0, "a", 1), (1, "b", 2)], marked={2}), aut(2, [(0, "a", 1)], marked={1})))
def test_distinguishing_string_is_shortest_and_distinguishes(
    pair: tuple[Automaton, Automaton],
) -> None:
    a, b = pair
    r = bisimilar(a, b)
    if r.holds:
        return
    s = r.distinguishing
    assert s is not None
    names = tuple(dict.fromkeys(a.alphabet.names + b.alphabet.names))
    assert run(a, s) != run(b, s)  # in L(a) △ L(b) or in L_m(a) △ L_m(b)
    assert all(run(a, w) == run(b, w) for w in all_words(names, len(s) - 1))
    check_play(a, b, r, naive_levels(disjoint_union(a, b)))
    assert r.reason


def test_reason_names_the_states_and_the_event() -> None:
    a = aut(3, [(0, "a", 1), (1, "b", 2)], marked={2})
    b = aut(3, [(0, "a", 1), (1, "b", 2)], marked=set())
    r = bisimilar(a, b)
    assert r.distinguishing == ("a", "b")
    assert r.reason == "after a b, a's state 2 is marked and b's state 2 is not"
    assert r.play == ((0, 0), (1, 1), (2, 2))
    r = bisimilar(b, aut(2, [(0, "a", 1)], marked=set()))
    assert r.reason == "after a, a's state 1 can do b and b's state 1 cannot"
    assert r.play == ((0, 0), (1, 1), (2, None))


def test_bisimulation_is_invariant_under_renaming_states() -> None:
    rng = random.Random(7)
    for _ in range(30):
        n = rng.randint(2, 7)
        edges = [(rng.randrange(n), rng.choice("abc"), rng.randrange(n)) for _ in range(2 * n)]
        marked = {q for q in range(n) if rng.random() < 0.5}
        a = aut(n, edges, marked)
        perm = list(range(n))
        rng.shuffle(perm)
        b = aut(n, [(perm[s], e, perm[d]) for s, e, d in edges], {perm[q] for q in marked},
                initial=(perm[0],))
        ca, cb = bisimulation_classes(a), bisimulation_classes(b)
        assert same_partition(ca, [cb[perm[q]] for q in range(n)])
        assert bisimilar(a, b).holds
        assert bisimilar(minimize_or_self(a), a).holds


def minimize_or_self(a: Automaton) -> Automaton:
    return minimize(a) if a.is_deterministic and a.accepting_states else a


def test_large_random_automaton_agrees_between_both_engines() -> None:
    rng = np.random.default_rng(3)
    n, m = 3000, 12000
    lts = LTS.from_arrays(("a", "b", "c"), n, [0], rng.random(n) < 0.3,
                          rng.integers(0, n, m), rng.integers(0, 3, m), rng.integers(0, n // 2, m))
    marks = lts.marked.astype(int)
    assert valmari(lts, marks) == coarsest_partition(lts, marks)
