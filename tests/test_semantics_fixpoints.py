"""The oracle's written-out fixpoints (U, W, R, M, F, G) against the generic iteration of
each operator's step, on random formulas and lasso words."""

from __future__ import annotations

from collections.abc import Callable

from hypothesis import given, settings

from ltlkit.automata.alphabet import Propositional
from ltlkit.ltl.formula import Formula, Op
from ltlkit.ltl.semantics import Lasso, satisfies
from tests.formula_strategies import formulas, lassos

SIGMA = Propositional(("a", "b"))

_STEPS: dict[Op, tuple[bool, Callable[[bool, bool, bool], bool]]] = {
    # operator: (start of the iteration, val[i] from a[i], b[i] and val[succ[i]])
    Op.F: (False, lambda a, _b, nxt: a or nxt),
    Op.G: (True, lambda a, _b, nxt: a and nxt),
    Op.U: (False, lambda a, b, nxt: b or (a and nxt)),
    Op.W: (True, lambda a, b, nxt: b or (a and nxt)),
    Op.R: (True, lambda a, b, nxt: b and (a or nxt)),
    Op.M: (False, lambda a, b, nxt: b and (a or nxt)),
}


def _reference(f: Formula, word: Lasso) -> list[bool]:
    """The truth of ``f`` at each position, each fixpoint by the generic iteration."""
    n = len(word)
    succ = [word.successor(i) for i in range(n)]
    letters = word.prefix + word.cycle
    if f.op is Op.TRUE:
        return [True] * n
    if f.op is Op.FALSE:
        return [False] * n
    if f.op is Op.AP:
        assert f.name is not None
        return [SIGMA.holds(f.name, x) for x in letters]
    args = [_reference(a, word) for a in f.args]
    if f.op in _STEPS:
        init, step = _STEPS[f.op]
        a, b = args if len(args) == 2 else (args[0], args[0])
        val = [init] * n
        changed = True
        while changed:
            changed = False
            for i in range(n - 1, -1, -1):
                v = step(a[i], b[i], val[succ[i]])
                if v != val[i]:
                    val[i], changed = v, True
        return val
    if f.op is Op.X:
        return [args[0][succ[i]] for i in range(n)]
    ops: dict[Op, Callable[[list[bool]], bool]] = {
        Op.NOT: lambda v: not v[0],
        Op.AND: all,
        Op.OR: any,
        Op.XOR: lambda v: v[0] != v[1],
        Op.IMPLIES: lambda v: (not v[0]) or v[1],
        Op.EQUIV: lambda v: v[0] == v[1],
    }
    return [ops[f.op]([a[i] for a in args]) for i in range(n)]


@settings(max_examples=300, deadline=None)
@given(formulas(("a", "b"), 4), lassos(SIGMA, max_prefix=2, max_cycle=3))
def test_the_fixpoints_are_the_generic_iteration(f: Formula, word: Lasso) -> None:
    for g in f.walk():  # every subformula, on the word and on each of its suffixes
        for start in range(len(word.prefix) + 1):
            suffix = Lasso(word.prefix[start:], word.cycle)
            assert satisfies(g, suffix, SIGMA) == _reference(g, suffix)[0], (str(g), suffix)


def test_every_operator_on_literals_and_short_words() -> None:
    from itertools import product

    from ltlkit.ltl.formula import FALSE, TRUE, F, G, M, Not, R, U, W, ap

    operands = [ap("a"), Not(ap("a")), ap("b"), TRUE, FALSE]
    shapes = [F(x) for x in operands] + [G(x) for x in operands]
    shapes += [op(x, y) for op in (U, W, R, M) for x in operands for y in operands]
    words = [Lasso(tuple(p), tuple(c)) for k in range(2) for p in product(range(4), repeat=k)
             for j in (1, 2) for c in product(range(4), repeat=j)]
    for f in shapes:
        for word in words:
            assert satisfies(f, word, SIGMA) == _reference(f, word)[0], (str(f), word)
