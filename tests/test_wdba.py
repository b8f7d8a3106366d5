"""The minimal weak deterministic Büchi automaton (translation.wdba) against its source.

Definitions checked: the candidate is deterministic; when :func:`equivalent` accepts
it, it accepts exactly the words the original automaton accepts (the lasso
oracle, independent of the emptiness check) in both alphabets; on syntactic
obligation formulas (Boolean combinations of syntactic safety and guarantee
formulas, which WDBAs recognise) the candidate is always equivalent; it is
minimal on known cases; and a language that no WDBA recognises (``GF a``) is
refused.
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.automata.inclusion import equivalent
from ltlkit.automata.reduce import reduce_automaton
from ltlkit.ltl.formula import And, F, Formula, G, M, Not, Or, R, U, W, X, ap
from ltlkit.ltl.nnf import nnf
from ltlkit.ltl.parser import parse
from ltlkit.translation.translator import translate_tgba
from ltlkit.translation.wdba import minimize_wdba, powerset, refuted_by_cycles
from tests.formula_strategies import lassos, nested_formulas

SETTINGS = settings(max_examples=settings().max_examples // 2)
ATOMS = ("a", "b", "c")


def _alphabet(kind: str) -> Propositional | Events:
    return Propositional(ATOMS) if kind == "propositional" else Events(ATOMS)


def _tgba(f: Formula, sigma: Propositional | Events):  # type: ignore[no-untyped-def]
    return reduce_automaton(translate_tgba(nnf(f), sigma))


def _literals() -> st.SearchStrategy[Formula]:
    return st.sampled_from([ap(a) for a in ATOMS] + [Not(ap(a)) for a in ATOMS])


def _fragment(ops_1: tuple, ops_2: tuple) -> st.SearchStrategy[Formula]:  # type: ignore[type-arg]
    def extend(children: st.SearchStrategy[Formula]) -> st.SearchStrategy[Formula]:
        one = st.tuples(st.sampled_from(ops_1), children).map(lambda t: t[0](t[1]))
        two = st.tuples(st.sampled_from(ops_2), children, children).map(
            lambda t: t[0](t[1], t[2])
        )
        return one | two

    return st.recursive(_literals(), extend, max_leaves=5)


#: Syntactic safety (G, R, W, X over literals) and guarantee (F, U, M, X) formulas.
SAFETY = _fragment((X, G), (And, Or, R, W))
GUARANTEE = _fragment((X, F), (And, Or, U, M))
OBLIGATION = st.recursive(
    SAFETY | GUARANTEE,
    lambda c: st.tuples(st.sampled_from((And, Or)), c, c).map(lambda t: t[0](t[1], t[2])),
    max_leaves=3,
)


@SETTINGS
@given(nested_formulas(ATOMS, max_size=15), st.sampled_from(["propositional", "events"]),
       st.data())
def test_an_accepted_candidate_accepts_the_words_of_the_original(
    f: Formula, kind: str, data: st.DataObject
) -> None:
    sigma = _alphabet(kind)
    aut = _tgba(f, sigma)
    candidate = minimize_wdba(aut)
    if candidate is None:
        return
    assert candidate.is_deterministic
    if not equivalent(candidate, aut, _tgba(Not(f), sigma)):
        return
    for _ in range(20):
        w = data.draw(lassos(sigma))
        assert accepts(candidate, w) == accepts(aut, w), (str(f), w.text(sigma))


@SETTINGS
@given(OBLIGATION, st.sampled_from(["propositional", "events"]), st.data())
def test_an_obligation_always_has_an_equivalent_wdba(
    f: Formula, kind: str, data: st.DataObject
) -> None:
    sigma = _alphabet(kind)
    aut = _tgba(f, sigma)
    candidate = minimize_wdba(aut, max_states=4096)
    assert candidate is not None
    assert equivalent(candidate, aut, _tgba(Not(f), sigma)), str(f)
    for _ in range(10):
        w = data.draw(lassos(sigma))
        assert accepts(candidate, w) == accepts(aut, w), (str(f), w.text(sigma))


def test_minimal_sizes_of_known_obligations() -> None:
    sigma = Propositional(("p0", "p1"))
    for text, states in [("Fp0", 2), ("Gp0", 1), ("Fp0 -> (!p1 U p0)", 3),
                         ("p0 U p1", 2), ("G(p0 -> G!p1)", 2), ("true", 1)]:
        candidate = minimize_wdba(_tgba(parse(text), sigma))
        assert candidate is not None
        assert candidate.num_states == states, text


def test_gf_is_not_an_obligation() -> None:
    sigma = Propositional(("a",))
    for text, refuted in (("GFa", False), ("GF!a", True)):
        f = parse(text)
        aut = _tgba(f, sigma)
        candidate = minimize_wdba(aut)  # one cycle decides the SCC: a wrong candidate
        assert candidate is not None
        assert not equivalent(candidate, aut, _tgba(Not(f), sigma))
        # Decided by its cycle on !a, the SCC of GF !a accepts, and its cycle on a
        # is a counterexample.  That of GF a rejects and is trimmed away: no cycle
        # is left to try, the exact inclusion refutes it.
        assert refuted_by_cycles(candidate, aut) == refuted


@SETTINGS
@given(nested_formulas(ATOMS, max_size=15), st.sampled_from(["propositional", "events"]))
def test_a_refuted_candidate_is_never_equivalent(f: Formula, kind: str) -> None:
    sigma = _alphabet(kind)
    aut = _tgba(f, sigma)
    candidate = minimize_wdba(aut)
    if candidate is not None and refuted_by_cycles(candidate, aut):
        assert not equivalent(candidate, aut, _tgba(Not(f), sigma)), str(f)


def test_an_equivalent_candidate_is_never_refuted() -> None:
    sigma = Propositional(("p0", "p1"))
    obligations = ("Fp0", "Gp0", "Fp0 -> (!p1 U p0)", "p0 U p1", "G(p0 -> G!p1)",
                   "F(p0 & XXp1) | Gp1")
    for text in obligations:
        f = parse(text)
        aut = _tgba(f, sigma)
        candidate = minimize_wdba(aut)
        assert candidate is not None and equivalent(candidate, aut, _tgba(Not(f), sigma))
        assert not refuted_by_cycles(candidate, aut), text


def test_the_subset_construction_is_complete_and_deterministic() -> None:
    sigma = Propositional(("a", "b"))
    built = powerset(_tgba(parse("F(a & XFb) | G(a U b)"), sigma), 100)
    assert built is not None
    sets, det = built
    assert frozenset() in sets or all(sets)
    for row in det:
        labels = [label for label, _ in row]
        assert sum(x.bit_count() for x in labels) == sigma.num_letters
        union = 0
        for x in labels:
            union |= x
        assert union == sigma.full


def test_too_large_a_subset_construction_gives_up() -> None:
    sigma = Propositional(("a", "b"))
    assert powerset(_tgba(parse("F(a & XXXb)"), sigma), 2) is None


@SETTINGS
@given(nested_formulas(ATOMS, max_size=15), st.sampled_from(["propositional", "events"]))
def test_a_candidate_refuted_in_the_subsets_is_never_equivalent(f: Formula, kind: str) -> None:
    # minimize_wdba(refute=True) gives None where a cycle of the subset construction
    # refutes its result: that result is then not equivalent, and the same otherwise.
    sigma = _alphabet(kind)
    aut = _tgba(f, sigma)
    candidate = minimize_wdba(aut)
    checked = minimize_wdba(aut, refute=True)
    if checked is not None:
        assert candidate is not None and checked.edges == candidate.edges
    elif candidate is not None:
        assert not equivalent(candidate, aut, _tgba(Not(f), sigma)), str(f)


def test_refuting_in_the_subsets_keeps_an_obligation() -> None:
    sigma = Propositional(("p0", "p1"))
    for text in ("Fp0", "Gp0", "Fp0 -> (!p1 U p0)", "p0 U p1", "F(p0 & XXp1) | Gp1"):
        aut = _tgba(parse(text), sigma)
        assert minimize_wdba(aut, refute=True) is not None, text
    assert minimize_wdba(_tgba(parse("FG p0"), sigma), refute=True) is None  # !p0 or p0 forever
