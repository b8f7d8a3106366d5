"""The decomposition checker: the paper's mission, witnesses, errors, and the theorem."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Events
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.decomposition import decompose
from ltlkit.decomposition.task_input import load_task
from ltlkit.errors import AutomatonError

SPECS = Path(__file__).resolve().parent.parent / "specs"


def dfa(events: str, edges: list[tuple[int, str, int]], marked: set[int] | None = None,
        n: int | None = None) -> Automaton:
    alphabet = Events(tuple(events))
    num = n if n is not None else 1 + max(max(s, d) for s, _, d in edges)
    return Automaton(
        alphabet=alphabet,
        num_states=num,
        initial=(0,),
        edges=tuple(Edge(s, alphabet.atom(e), d) for s, e, d in edges),
        state_marks=tuple(1 if marked is None or q in marked else 0 for q in range(num)),
        semantics="finite",
    )


def test_box_pushing_mission_is_decomposable_into_three_subtasks() -> None:
    item = load_task(SPECS / "box_pushing.toml")
    assert item.task.num_states == 93
    report = decompose(item.task, item.local_event_sets, agents=item.agents)
    assert report.decomposable and report.bisimilar and report.bisimilar_determinized
    assert [s.agent for s in report.subtasks] == ["R1", "R2", "R3"]
    # Each robot's subtask is its own sequence of §4.1: 8, 8 and 11 events.
    assert [s.states for s in report.subtasks] == [9, 9, 12]
    assert [s.transitions for s in report.subtasks] == [8, 8, 11]


def test_exclusive_push_fails_dc1_and_dc3_with_witnesses() -> None:
    item = load_task(SPECS / "exclusive_push.toml")
    report = decompose(item.task, item.local_event_sets, agents=item.agents)
    assert not report.decomposable and not report.bisimilar
    dc1 = report.condition("DC1")
    assert not dc1.holds and dc1.witness is not None
    assert dc1.witness.state_name == "q0"
    assert set(dc1.witness.events) == {"R1 on D1", "R2 on D1"}
    dc3 = report.condition("DC3")
    assert not dc3.holds and dc3.witness is not None
    # Shortest: each robot's view allows "D1 to 3" at once (the other may have pushed).
    assert dc3.witness.string == ("D1 to 3",)
    assert report.direct.distinguishing == ("D1 to 3",)


def test_merged_quotient_counterexample_decomposes_with_our_projections() -> None:
    item = load_task(SPECS / "tasks" / "merged_quotient_counterexample.json")
    report = decompose(item.task, item.local_event_sets, agents=item.agents)
    assert report.decomposable and report.bisimilar
    # The literal reading "merge the ε-related states" joins q2 and q1 for R1
    # (E_1 = {a, b}, c is ε for R1), and that quotient allows "b a":
    from ltlkit.automata.bisimulation_game import bisimilar
    from ltlkit.automata.compose import compose
    from ltlkit.automata.minimize import minimize
    from ltlkit.automata.project import project

    r1_merged = dfa("ab", [(0, "a", 1), (1, "a", 0), (0, "b", 1)])  # {q0}, {q1, q2}
    r2 = minimize(project(report.task, ["a", "c"]))
    merged = bisimilar(report.task, compose([r1_merged, r2]))
    assert not merged.holds
    assert merged.distinguishing is not None and merged.distinguishing[:2] == ("b", "a")


def test_marking_is_checked_apart_from_dc1_dc4() -> None:
    # The complete DFA of good prefixes of F(a & F b), a and b seen by different
    # robots: every transition is defined, so DC1-DC4 hold trivially, and the whole
    # task sits in the marking (docs/decomposition.md, "What is true", 4).
    task = dfa("ab", [(0, "a", 1), (0, "b", 0), (1, "a", 1), (1, "b", 2), (2, "a", 2),
                      (2, "b", 2)], marked={2})
    report = decompose(task, [["a"], ["b"]])
    assert all(c.holds for c in report.conditions if c.name != "DC4")
    # DC4 respects the marking: after its own "b", the robot that sees only b
    # cannot tell "a came first" (done) from "a did not" (not done).
    assert not report.condition("DC4").holds
    assert not report.marking.holds and not report.decomposable
    assert report.marking.witness is not None
    assert report.marking.witness.string == ("b", "a")
    assert not report.bisimilar


def test_dc2_witness_names_the_state_and_events() -> None:
    # a and b private to different robots; after "a b" c may follow, after "b a" not.
    task = dfa("abc", [(0, "a", 1), (0, "b", 2), (1, "b", 3), (2, "a", 4), (3, "c", 5)])
    report = decompose(task, [["a", "c"], ["b"]])
    dc2 = report.condition("DC2")
    assert not dc2.holds and dc2.witness is not None
    assert dc2.witness.state_name == "0" and set(dc2.witness.events) == {"a", "b"}
    assert not report.decomposable and not report.bisimilar


def test_bad_inputs_are_clear_errors() -> None:
    task = dfa("abc", [(0, "a", 1), (1, "b", 2), (1, "c", 2)])
    with pytest.raises(AutomatonError, match="'c'.*no local event set"):
        decompose(task, [["a"], ["b"]])
    with pytest.raises(AutomatonError, match="'z'.*not events of the task"):
        decompose(task, [["a", "z"], ["b", "c"]])
    nondet = Automaton(
        alphabet=Events(("a",)), num_states=2, initial=(0,),
        edges=(Edge(0, 1, 0), Edge(0, 1, 1)), semantics="finite", state_marks=(1, 1),
    )
    with pytest.raises(AutomatonError, match="not deterministic"):
        decompose(nondet, [["a"]])


# --------------------------------------------------------------------- the theorem, as a test


@st.composite
def deterministic_tasks(draw: st.DrawFn) -> tuple[Automaton, list[list[str]]]:
    """A small random deterministic event automaton and 2-3 local event sets covering it."""
    events = "abcd"[: draw(st.integers(2, 4))]
    n = draw(st.integers(1, 5))
    edges = []
    for q in range(n):
        for e in events:
            target = draw(st.one_of(st.none(), st.integers(0, n - 1)))
            if target is not None:
                edges.append((q, e, target))
    marked = set(draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=n)))
    k = draw(st.integers(2, 3))
    owner = [draw(st.integers(0, k - 1)) for _ in events]
    sets: list[list[str]] = [[] for _ in range(k)]
    for e, o in zip(events, owner, strict=True):
        sets[o].append(e)
    for e in events:  # some events shared with another robot
        extra = draw(st.integers(0, k))
        if extra < k and e not in sets[extra]:
            sets[extra].append(e)
    sets = [s if s else [events[0]] for s in sets]
    return dfa(events, edges, marked, n), sets


@settings(max_examples=settings().max_examples * 300 // 150)
@given(deterministic_tasks())
def test_conditions_agree_with_the_direct_bisimulation_verdict(
    case: tuple[Automaton, list[list[str]]],
) -> None:
    task, sets = case
    report = decompose(task, sets)
    dc = {c.name: c.holds for c in report.conditions}
    # docs/decomposition.md, "What is true": 1 and 2, with the marking checked apart (4).
    assert report.bisimilar_determinized == (dc["DC3"] and report.marking.holds)
    assert report.bisimilar == (dc["DC3"] and dc["DC4"] and report.marking.holds)
    # Each reading's condition verdict agrees with its own direct check.
    assert report.decomposable_observer == report.bisimilar_determinized
    assert report.decomposable_nondeterministic == report.bisimilar
    assert report.projection == "observer"
    assert report.decomposable == report.decomposable_observer
    other = decompose(task, sets, projection="nondeterministic")
    assert other.decomposable == report.bisimilar
    assert other.direct is other.nondeterministic_check
    if dc["DC3"]:  # DC1 and DC2 are necessary
        assert dc["DC1"] and dc["DC2"]


def test_one_robot_owning_every_event_decomposes_under_the_observer_reading() -> None:
    """E_2 = E: robot 2's observer P_2 is A_S itself (minimised), so P_1 ‖ P_2 ≅ A_S,
    while robot 1's ε-closure projection is nondeterministic (state 0 has two
    c-successors with different futures), so the nondeterministic reading says no."""
    a, b, c = 0b001, 0b010, 0b100
    task = Automaton(
        alphabet=Events(("a", "b", "c")), num_states=4, initial=(0,), semantics="finite",
        edges=(Edge(0, a, 1), Edge(0, c, 0), Edge(1, a | c, 2), Edge(2, a, 0), Edge(2, c, 3),
               Edge(3, a, 0), Edge(3, b, 2), Edge(3, c, 3)),
        state_marks=(0, 1, 0, 1),
    )
    sets = [["b", "c"], ["a", "b", "c"]]
    report = decompose(task, sets)
    assert report.decomposable and report.bisimilar_determinized
    assert not report.decomposable_nondeterministic and not report.bisimilar
    assert report.to_json()["projection"] == "observer"
    assert "nondeterministic reading: NOT decomposable" in report.text()
    strict = decompose(task, sets, projection="nondeterministic")
    assert not strict.decomposable and strict.to_json()["projection"] == "nondeterministic"
    assert not strict.condition("DC4").holds


def test_projection_option_chooses_the_reading_of_the_exit_status(capsys) -> None:  # type: ignore[no-untyped-def]
    from ltlkit.cli import main

    path = str(SPECS / "tasks" / "observer_only.json")
    assert main(["check", path]) == 0
    assert "nondeterministic reading: NOT decomposable" in capsys.readouterr().out
    assert main(["check", path, "--projection", "nondeterministic"]) == 1
    assert main(["check", path, "--format", "json"]) == 0
    assert '"projection": "observer"' in capsys.readouterr().out


def _chain_task(n: int) -> tuple[Automaton, list[list[str]]]:
    import random

    perm = list(range(n))
    random.Random(1).shuffle(perm)
    edges = [Edge(q, 0b01, (q + 1) % n) for q in range(n)]
    edges += [Edge(q, 0b10, perm[q]) for q in range(n)]
    task = Automaton(alphabet=Events(("next", "jump")), num_states=n, initial=(0,),
                     edges=tuple(edges), state_marks=tuple(int(q % 10 == 0) for q in range(n)),
                     semantics="finite")
    return task, [["next"], ["jump"]]


def test_epsilon_views_are_built_on_epsilon_components_not_n_squared_edges() -> None:
    from ltlkit.decomposition.conditions import epsilon_view

    task, sets = _chain_task(3000)
    view = epsilon_view(task, ["jump"])  # hiding next: one ε-cycle through every state
    assert view.lts.num_states == 1 and view.lts.num_transitions == 1
    assert epsilon_view(task, ["next"]).lts.num_transitions <= 2 * 3000


def test_an_epsilon_view_over_its_bound_leaves_dc4_undecided_under_the_observer() -> None:
    from ltlkit.errors import LimitError

    # A long acyclic ε-path (R1 hides a) makes the closures quadratic: 80,000 > 5 x 450.
    n = 400
    ev = Events(("a", "b"))
    edges = tuple(Edge(q, 0b01, q + 1) for q in range(n - 1)) + (Edge(n - 1, 0b10, 0),)
    task = Automaton(alphabet=ev, num_states=n, initial=(0,), edges=edges,
                     state_marks=(1,) * n, semantics="finite")
    report = decompose(task, [["b"], ["a"]], max_states=450)
    dc4 = report.condition("DC4")
    assert dc4.holds is None and "--max-states" in dc4.note
    assert report.bisimilar is None
    # Known without DC4 when the observer reading already fails.
    expected = None if report.decomposable_observer else False
    assert report.decomposable_nondeterministic is expected
    assert "not decided" in report.text() and report.to_json()["nondeterministic_check"] is None
    with pytest.raises(LimitError, match="--max-states"):
        decompose(task, [["b"], ["a"]], max_states=450, projection="nondeterministic")


def test_max_states_option_gives_a_limit_error_naming_the_automaton(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    from ltlkit.cli import main

    path = str(SPECS / "box_pushing.toml")
    assert main(["check", path, "--max-states", "5"]) == 2
    err = capsys.readouterr().err
    assert "projection onto R1's events" in err and "--max-states" in err
    assert main(["check", path, "--max-states", "0"]) == 2
    assert "command line" in capsys.readouterr().err


def test_the_spec_key_task_max_states_bounds_the_checker(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    from ltlkit.cli import main

    text = (SPECS / "box_pushing.toml").read_text(encoding="utf-8")
    spec = tmp_path / "bounded.toml"
    spec.write_text(text.replace("[task]\n", "[task]\nmax_states = 5\n", 1), encoding="utf-8")
    assert main(["check", str(spec)]) == 2
    assert "[task] max_states" in capsys.readouterr().err
    assert main(["check", str(spec), "--max-states", "100000"]) == 0  # the command line wins
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace("[task]\n", "[task]\nmax_states = 0\n", 1), encoding="utf-8")
    assert main(["check", str(bad)]) == 2
    assert "'task.max_states' must be at least 1" in capsys.readouterr().err
