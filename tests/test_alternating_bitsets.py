"""The bitset paths of the alternating automaton's transitions give what the plain
definitions (any label algebra) give, on small random transitions; the implied masks of
many states are those of each."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Propositional
from ltlkit.ltl.formula import Formula
from ltlkit.ltl.nnf import nnf
from ltlkit.translation.alternating import Alternating, _prune_bitsets, _prune_labels, product_of
from tests.formula_strategies import formulas

SIGMA = Propositional(("a", "b", "c"))  # 8 letters, bitset labels

transitions = st.lists(
    st.tuples(st.integers(0, 255), st.integers(0, 15), st.integers(0, 15)), max_size=12
)


@settings(max_examples=300, deadline=None)
@given(transitions)
def test_pruning_on_bitsets_is_the_plain_pruning(trans: list[tuple[int, int, int]]) -> None:
    # Labels of 0 included: the plain definition keeps or drops them as it does any other.
    assert _prune_bitsets(trans) == _prune_labels(SIGMA, trans)


@settings(max_examples=200, deadline=None)
@given(transitions, transitions)
def test_product_on_bitsets_is_the_plain_product(
    xs: list[tuple[int, int, int]], ys: list[tuple[int, int, int]]
) -> None:
    plain = [
        (SIGMA.conj(c1, c2), t1 | t2, f1 | f2)
        for c1, t1, f1 in xs
        for c2, t2, f2 in ys
        if not SIGMA.is_false(SIGMA.conj(c1, c2))
    ]
    assert product_of(SIGMA, xs, ys) == plain


@settings(max_examples=100, deadline=None)
@given(formulas(("a", "b", "c"), 6), st.integers(0, (1 << 12) - 1))
def test_implied_masks_are_implied_mask_of_each_state(f: Formula, among: int) -> None:
    from ltlkit.ltl.syntactic_implication import Implication

    def builder() -> Alternating:
        b = Alternating(SIGMA, implication=Implication(SIGMA.formula_labels))
        b.delta(nnf(f))  # its states: the temporal subformulas
        return b

    one, other = builder(), builder()
    among &= (1 << len(one.states)) - 1
    assert one.implied_masks(among) == [
        (1 << g, other.implied_mask(g, among)) for g in range(len(other.states)) if among >> g & 1
    ]
