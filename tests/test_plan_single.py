"""The single-robot planner against its definition (docs/planning.md).

On random tiny workspaces and random formulas (the pattern families and random
LTL), for every Büchi automaton of the formula we can build (the TGBA degeneralised,
the state-based BA, the minimal WDBA where the formula has one): the plan's word
satisfies the formula, its costs are those recomputed from the moves, there is no
plan exactly when no bounded lasso satisfies the formula, and the cost is the least
over all lassos up to the plan's length (tests/plan_brute.py).
"""

from __future__ import annotations

import math

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Propositional
from ltlkit.automata.automaton import Automaton
from ltlkit.automata.inclusion import equivalent
from ltlkit.ltl.formula import And, Formula, Not
from ltlkit.ltl.parser import parse
from ltlkit.ltl.semantics import Lasso, satisfies
from ltlkit.patterns.library import load_library
from ltlkit.planning.lasso import lasso_costs, primitive_period, recut
from ltlkit.planning.single import NoWalk, Walk, optimal_walk
from ltlkit.planning.workspace import Move, Region, Workspace
from ltlkit.translation.translator import translate
from ltlkit.translation.wdba import minimize_wdba
from tests.formula_strategies import formulas
from tests.plan_brute import least_lasso

SETTINGS = settings(max_examples=settings().max_examples * 60 // 150)

ATOMS = ("a", "b", "c")
#: Lassos up to this length are enumerated by the oracle.
MAX_LENGTH = 6


def _pattern_formulas() -> list[Formula]:
    out = []
    for pattern in load_library().values():
        try:
            out.append(pattern.instantiate(**_params(pattern)))
        except Exception:  # a pattern whose parameters do not fit two atoms
            continue
    return out


def _params(pattern) -> dict[str, object]:  # type: ignore[no-untyped-def]
    params: dict[str, object] = {}
    atoms = iter(ATOMS)
    for p in pattern.params:
        if p.kind == "atoms":
            params[f"{p.name}1"] = next(atoms)
            params[f"{p.name}2"] = next(atoms)
        elif p.kind == "count":
            params[p.name] = 2
        else:
            params[p.name] = next(atoms)
    return params


PATTERNS = _pattern_formulas()


@st.composite
def workspaces(draw: st.DrawFn) -> Workspace:
    """3-5 regions joined by a random tree of two-way moves, plus random moves (some
    one-way), random costs (zero included, ties likely) and stays or not."""
    n = draw(st.integers(3, 5))
    regions = tuple(
        Region(
            f"r{i}",
            (float(draw(st.integers(0, 3))), float(draw(st.integers(0, 3)))),
            frozenset(draw(st.sets(st.sampled_from(ATOMS), max_size=3))),
        )
        for i in range(n)
    )
    cost = st.integers(0, 6).map(float)
    moves = [Move(draw(st.integers(0, i - 1)), i, draw(cost)) for i in range(1, n)]
    for _ in range(draw(st.integers(0, 3))):
        a, b = draw(st.integers(0, n - 1)), draw(st.integers(0, n - 1))
        if a != b:
            moves.append(Move(a, b, draw(cost), draw(st.booleans())))
    return Workspace(regions, tuple(moves), stay=draw(st.booleans()))


_patterns = st.sampled_from(PATTERNS)
#: Pattern formulas (alone and two at once, as missions combine them) and random LTL.
task_formulas = st.one_of(
    _patterns,
    st.builds(And, _patterns, _patterns),
    st.builds(And, _patterns, _patterns),
    formulas(ATOMS, max_leaves=4),
)


def automata_of(f: Formula) -> list[tuple[str, Automaton]]:
    """Every correct Büchi automaton of f that the project builds."""
    ba = translate(f, kind="ba")
    out = [("tgba", translate(f)), ("ba", ba)]
    wdba = minimize_wdba(ba)
    if wdba is not None and equivalent(wdba, ba, translate(Not(f), kind="ba")):
        out.append(("wdba", wdba))
    return out


def _word(ws: Workspace, f: Formula, path: tuple[int, ...]) -> tuple[int, ...]:
    sigma = Propositional(f.atoms())
    names = set(sigma.names)
    return tuple(sigma.letter_of(ws.regions[i].atoms & names) for i in path)


def _check_against_oracle(ws: Workspace, f: Formula, beta: float) -> None:
    least, lasso = least_lasso(ws, f, 0, beta, MAX_LENGTH)
    for kind, aut in automata_of(f):
        found = optimal_walk(ws, aut, 0, beta=beta)
        if isinstance(found, NoWalk):
            assert lasso is None, (kind, least, lasso)
            continue
        assert isinstance(found, Walk) and found.exact
        sigma = Propositional(f.atoms())
        word = Lasso(_word(ws, f, found.prefix), _word(ws, f, found.cycle))
        assert satisfies(f, word, sigma), kind
        assert found.prefix[0] == 0
        pre, suf = lasso_costs(ws, found.prefix, found.cycle)
        assert math.isclose(found.prefix_cost, pre, abs_tol=1e-9)
        assert math.isclose(found.cycle_cost, suf, abs_tol=1e-9)
        assert math.isclose(found.cost, pre + beta * suf, abs_tol=1e-9)
        # The oracle's best is a lasso too, so the planner is never dearer; and when
        # the plan fits the oracle's bound, the oracle saw it, so they are equal.
        assert found.cost <= least + 1e-9, (kind, found, least, lasso)
        if len(found.prefix) + len(found.cycle) <= MAX_LENGTH:
            assert math.isclose(found.cost, least, abs_tol=1e-9), (kind, found, least, lasso)


@SETTINGS
@given(workspaces(), task_formulas, st.sampled_from([1.0, 0.5, 2.0]))
def test_plan_is_the_least_lasso_satisfying_the_task(
    ws: Workspace, f: Formula, beta: float
) -> None:
    _check_against_oracle(ws, f, beta)


def test_settling_automaton_is_charged_the_workspace_cycle_once() -> None:
    # Found by the oracle: the product's best lasso costs 19 (or 17 re-cut), but the
    # workspace lasso r0 r1 (r3 r2)^ω costs 14: the automaton needs one turn of the
    # cycle r3 r2 before it repeats, which the product search charges again.
    ws = Workspace(
        (
            Region("r0", (0.0, 0.0), frozenset({"b"})),
            Region("r1", (1.0, 0.0), frozenset({"c"})),
            Region("r2", (2.0, 0.0), frozenset({"a", "c"})),
            Region("r3", (3.0, 0.0), frozenset({"b"})),
        ),
        (Move(0, 1, 3.0), Move(0, 2, 9.0), Move(1, 2, 3.0), Move(1, 3, 3.0), Move(2, 3, 4.0)),
        stay=False,
    )
    f = parse("F a & F b & G(c -> X !c)")
    for _kind, aut in automata_of(f):
        found = optimal_walk(ws, aut, 0)
        assert isinstance(found, Walk)
        assert found.cost == 14.0 and found.exact
        assert found.prefix == (0, 1) and found.cycle in ((3, 2),)
    product_only = optimal_walk(ws, translate(f), 0, exact_budget=0)
    assert isinstance(product_only, Walk) and not product_only.exact
    assert product_only.cost > 14.0


def test_entry_far_from_the_accepting_state_is_found() -> None:
    # p (r1) is next to the start, the accepting region r2 far from it one way and
    # near it the other way back; the best cycle is entered at p, not at r2.
    ws = Workspace(
        (
            Region("s", (0.0, 0.0)),
            Region("p", (1.0, 0.0)),
            Region("acc", (5.0, 0.0), frozenset({"a"})),
            Region("q", (3.0, 0.0)),
        ),
        (
            Move(0, 1, 1.0, True),
            Move(1, 2, 10.0, True),
            Move(2, 1, 1.0, True),
            Move(0, 3, 1.0, True),
            Move(3, 2, 9.0, True),
        ),
        stay=False,
    )
    found = optimal_walk(ws, translate("GF a"), 0)
    assert isinstance(found, Walk)
    assert found.cost == least_lasso(ws, parse("GF a"), 0, 1.0, 6)[0] == 12.0


@pytest.mark.parametrize("text", ["GF a & GF b", "F(a & F b)", "G !a"])
def test_no_plan_names_the_reason(text: str) -> None:
    ws = Workspace(
        (Region("x", (0.0, 0.0), frozenset({"a"})), Region("y", (1.0, 0.0), frozenset({"b"}))),
        (Move(0, 1, 1.0, True),),
        stay=False,
    )
    found = optimal_walk(ws, translate(text), 0)
    assert isinstance(found, NoWalk)
    assert least_lasso(ws, parse(text), 0, 1.0, 5)[1] is None
    assert found.reasons


def test_cosafe_task_ends_in_a_free_stay() -> None:
    ws = Workspace(
        (Region("x", (0.0, 0.0)), Region("y", (3.0, 4.0), frozenset({"a"}))),
        (Move(0, 1, 5.0),),
    )
    found = optimal_walk(ws, translate("F a"), 0)
    assert isinstance(found, Walk)
    assert (found.prefix, found.cycle, found.cost) == ((0,), (1,), 5.0)
    assert found.cycle_cost == 0.0


@given(st.lists(st.integers(0, 3), max_size=5), st.lists(st.integers(0, 3), min_size=1, max_size=5))
@example([0, 1, 2, 1, 2], [1, 2])
@SETTINGS
def test_recut_is_the_same_walk_with_the_shortest_prefix_and_period(
    prefix: list[int], cycle: list[int]
) -> None:
    u, v = recut(prefix, cycle)
    assert len(u) >= 1 and primitive_period(v) == len(v)

    def unroll(p: tuple[int, ...] | list[int], c: tuple[int, ...] | list[int]) -> list[int]:
        out = list(p)
        while len(out) < 40:
            out += list(c)
        return out[:40]

    assert unroll(u, v) == unroll(prefix or [], cycle)
    # No shorter prefix (of at least one region) or period writes the same walk.
    walk = unroll(prefix, cycle)
    for k in range(1, len(u) + 1):
        for m in range(1, len(v) + 1):
            if (k, m) < (len(u), len(v)) and (k < len(u) or m < len(v)):
                if all(walk[i] == walk[i + m] for i in range(k, 30)):
                    raise AssertionError((k, m, u, v))
