"""The label algebra: truth tables and BDDs against their definition.

A label of a Boolean formula holds exactly the letters (valuations) where the
formula is true; both backends must agree with that definition and with each
other on every operation, and print the same covers.  The translator is then
checked with the BDD backend forced (the self-check of :mod:`tests.crosscheck`), and
on three formulas of 30 and 500 atoms, far beyond what truth tables can hold.
"""

from __future__ import annotations

import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Alphabet, Propositional, label_of_formula
from ltlkit.automata.compose import product
from ltlkit.automata.emptiness import accepting_lasso, is_empty
from ltlkit.errors import LimitError
from ltlkit.formats.hoa import from_hoa, to_hoa
from ltlkit.formats.never import to_never
from ltlkit.labels.bdd import BddLabel
from ltlkit.ltl.formula import FALSE, TRUE, And, Formula, Not, Or, Xor, ap
from ltlkit.ltl.parser import parse
from ltlkit.ltl.semantics import Lasso, satisfies
from ltlkit.translation.translator import translate
from tests.crosscheck import crosscheck
from tests.formula_strategies import FIVE_ATOMS, nested_formulas
from tests.never_reader import read_never

NAMES = ("a", "b", "c", "d", "e")
TABLES = Propositional(NAMES, symbolic_labels=False)
BDDS = Propositional(NAMES, symbolic_labels=True)
LETTERS = range(1 << len(NAMES))

RANDOM = settings()
FEW = settings(
    max_examples=max(10, settings().max_examples // 5),
)


def boolean_formulas() -> st.SearchStrategy[Formula]:
    leaves = st.sampled_from([ap(n) for n in NAMES] + [TRUE, FALSE])
    return st.recursive(
        leaves,
        lambda sub: st.one_of(
            sub.map(Not),
            st.tuples(sub, sub).map(lambda p: And(*p)),
            st.tuples(sub, sub).map(lambda p: Or(*p)),
            st.tuples(sub, sub).map(lambda p: Xor(*p)),
        ),
        max_leaves=8,
    )


def _holds(f: Formula, letter: int) -> bool:
    return satisfies(f, Lasso((), (letter,)), TABLES)


def _letters(sigma: Alphabet, label: object) -> list[int]:
    return [x for x in LETTERS if sigma.contains(label, x)]


def test_the_backend_follows_the_number_of_atoms() -> None:
    assert not Propositional(("a",)).symbolic
    assert Propositional(tuple(f"p{i}" for i in range(30))).symbolic
    with pytest.raises(LimitError):
        Propositional(tuple(f"p{i}" for i in range(30)), symbolic_labels=False)
    assert isinstance(BDDS.atom("a"), BddLabel)


def test_a_bdd_label_has_no_truth_value_and_no_integer_operations() -> None:
    x = BDDS.atom("a")
    with pytest.raises(TypeError):
        bool(x)
    with pytest.raises(TypeError):
        x | 1  # type: ignore[operator]
    with pytest.raises(ValueError, match="another alphabet"):
        Propositional(NAMES, symbolic_labels=True).conj(x, x)


@RANDOM
@given(boolean_formulas(), boolean_formulas())
def test_both_backends_agree_with_the_definition(f: Formula, g: Formula) -> None:
    want_f = [x for x in LETTERS if _holds(f, x)]
    want_g = set(x for x in LETTERS if _holds(g, x))
    for sigma in (TABLES, BDDS):
        lf, lg = label_of_formula(sigma, f), label_of_formula(sigma, g)
        assert _letters(sigma, lf) == want_f
        assert list(sigma.letters_of(lf)) == want_f
        assert sigma.count(lf) == len(want_f)
        assert sigma.is_false(lf) == (not want_f)
        assert (lf == sigma.true) == (len(want_f) == len(LETTERS))
        assert set(_letters(sigma, sigma.conj(lf, lg))) == set(want_f) & want_g
        assert set(_letters(sigma, sigma.disj(lf, lg))) == set(want_f) | want_g
        assert set(_letters(sigma, sigma.diff(lf, lg))) == set(want_f) - want_g
        assert set(_letters(sigma, sigma.xor(lf, lg))) == set(want_f) ^ want_g
        assert set(_letters(sigma, sigma.negate(lf))) == set(LETTERS) - set(want_f)
        assert sigma.implies(lf, lg) == (set(want_f) <= want_g)
        assert sigma.overlaps(lf, lg) == bool(set(want_f) & want_g)
        assert (lf == lg) == (set(want_f) == want_g)  # canonical
        if want_f:
            assert sigma.pick(lf) == want_f[0]
    # the same covers, hence the same HOA, never and DOT text in both backends
    lt, lb = label_of_formula(TABLES, f), label_of_formula(BDDS, f)
    assert TABLES.cubes(lt) == BDDS.cubes(lb)
    assert TABLES.format(lt) == BDDS.format(lb)
    assert label_of_formula(BDDS, TABLES.to_formula(lt)) == lb
    assert BDDS.transfer(lt, TABLES) == lb
    other = Propositional(NAMES, symbolic_labels=True)
    assert other.transfer(lb, BDDS) == label_of_formula(other, f)


@FEW
@given(nested_formulas(), st.integers(1, 5), st.integers(0, 2**16))
def test_random_formulas_pass_the_self_check_with_bdd_labels(
    f: Formula, k: int, seed: int
) -> None:
    names = tuple(dict.fromkeys(f.atoms() + FIVE_ATOMS[:k]))
    try:
        problems = crosscheck(f, "propositional", names, words=12, seed=seed,
                              symbolic_labels=True, with_never=True)
    except LimitError:
        return
    assert problems == []


@pytest.mark.parametrize(
    "text", ["GFa & GFb & GFc & GFd & GFe & GF(a & b)", "G(a -> F b) & GFc", "a U (b R c)"]
)
def test_both_backends_give_the_same_automaton(text: str) -> None:
    for kind in ("tgba", "ba"):
        t = translate(text, kind=kind, symbolic_labels=False)  # type: ignore[arg-type]
        b = translate(text, kind=kind, symbolic_labels=True)  # type: ignore[arg-type]
        assert to_hoa(t) == to_hoa(b)


# Three formulas of 30 and 500 atoms ------------------------------------------------

GF30 = " & ".join(f"GFp{i}" for i in range(30))
OR30 = " | ".join(f"p{i}" for i in range(30))
AND500 = " & ".join(f"p{i}" for i in range(500))


def _words(sigma: Alphabet, rng: random.Random, f: Formula) -> list[Lasso]:
    """Random lasso words, and words built to satisfy the formula's obvious cases."""
    k = len(sigma.names)
    everything = (1 << k) - 1
    words = [Lasso((), (everything,)), Lasso((0,), (everything,)), Lasso((), (0,))]
    words += [Lasso((), tuple(1 << i for i in range(k)))]  # each atom in turn
    words += [Lasso((), tuple(1 << i for i in range(k) if i != j)) for j in (0, k - 1)]
    words += [Lasso((everything ^ (1 << j),), (0,)) for j in (0, k // 2)]
    for _ in range(20):
        prefix = tuple(rng.getrandbits(k) for _ in range(rng.randint(0, 3)))
        cycle = tuple(rng.getrandbits(k) for _ in range(rng.randint(1, 3)))
        words.append(Lasso(prefix, cycle))
    return words


@pytest.mark.parametrize("text", [GF30, OR30, AND500])
@pytest.mark.parametrize("kind", ["tgba", "ba"])
def test_the_many_atom_formulas_translate_to_their_language(text: str, kind: str) -> None:
    f = parse(text)
    aut = translate(f, kind=kind)  # type: ignore[arg-type]
    sigma = aut.alphabet
    assert sigma.symbolic
    rng = random.Random(12)
    hoa = from_hoa(to_hoa(aut))
    readers = [aut, hoa.over(sigma)]
    if kind == "ba":
        readers.append(read_never(to_never(aut), sigma))
    for w in _words(sigma, rng, f):
        truth = satisfies(f, w, sigma)
        for a in readers:
            assert accepts(a, w) == truth, (w.text(sigma)[:80], a)
    lasso = accepting_lasso(aut)
    assert lasso is not None and satisfies(f, lasso, sigma)


def test_the_many_atom_formulas_have_small_automata() -> None:
    gf = translate(GF30)
    assert (gf.num_states, len(gf.edges), gf.num_sets) == (1, 31, 30)
    assert translate(GF30, kind="ba").num_states == 31
    for text in (OR30, AND500):
        for kind in ("tgba", "ba"):
            assert translate(text, kind=kind).num_states == 2  # type: ignore[arg-type]


def test_gf30_and_its_negation_share_no_word() -> None:
    pos = translate(GF30)
    neg = translate(Not(parse(GF30)))
    assert is_empty(product(pos, neg))
    assert not is_empty(neg)


@pytest.mark.parametrize("text", [GF30, OR30, AND500])
@pytest.mark.parametrize(
    ("kind", "fmt"),
    [("tgba", "hoa"), ("tgba", "dot"), ("tgba", "text"), ("ba", "hoa"), ("ba", "never"),
     ("ba", "dot"), ("ba", "stats")],
)
def test_the_many_atom_formulas_through_the_command_line(
    text: str, kind: str, fmt: str, capsys: pytest.CaptureFixture[str]
) -> None:
    from ltlkit.cli import main

    output = ["--stats"] if fmt == "stats" else ["--format", fmt]
    assert main(["translate", text, "--type", kind, *output]) == 0
    out, err = capsys.readouterr()
    assert out and not err
    if fmt == "hoa":
        back = from_hoa(out)
        assert len(back.alphabet.names) == len(parse(text).atoms())
        assert back.num_states == translate(text, kind=kind).num_states  # type: ignore[arg-type]
