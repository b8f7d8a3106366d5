"""Promela never claims: ltl2ba's exact shape, atom renaming, refusals, read-back property."""

from __future__ import annotations

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.automata.alphabet import Events, Propositional, label_of_formula
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.errors import AutomatonError
from ltlkit.formats.hoa import from_hoa
from ltlkit.formats.never import promela_names, to_never
from ltlkit.ltl.parser import parse
from tests.automaton_strategies import TRICKY_NAMES, automata
from tests.test_hoa import SPOT_F_A_FB

AB = Propositional(("a", "b"))
A, B = AB.atom("a"), AB.atom("b")


def buchi(edges, accepting, initial=(0,), n=None, alphabet=AB) -> Automaton:
    n = n if n is not None else 1 + max([q for e in edges for q in (e[0], e[2])] + [0])
    return Automaton(alphabet=alphabet, num_states=n, initial=initial, num_sets=1,
                     edges=tuple(Edge(*e) for e in edges),
                     state_marks=tuple(1 if q in accepting else 0 for q in range(n)))


def test_shape_of_f_a_and_f_b_with_accept_all() -> None:
    aut = from_hoa(SPOT_F_A_FB)
    assert to_never(aut, "F(a && F b)") == (
        "never { /* F(a && F b) */\n"
        "T0_init:\n"
        "\tif\n"
        "\t:: (!a) -> goto T0_init\n"
        "\t:: (a && !b) -> goto T0_S2\n"
        "\t:: (a && b) -> goto accept_all\n"
        "\tfi;\n"
        "T0_S2:\n"
        "\tif\n"
        "\t:: (!b) -> goto T0_S2\n"
        "\t:: (b) -> goto accept_all\n"
        "\tfi;\n"
        "accept_all:\n"
        "\tskip\n"
        "}\n"
    )


def test_shape_of_gf_a() -> None:
    aut = buchi([(0, AB.negate(A), 0), (0, A, 1), (1, AB.negate(A), 0), (1, A, 1)], {1})
    assert to_never(aut, "[]<>a") == (
        "never { /* []<>a */\n"
        "T0_init:\n\tif\n\t:: (!a) -> goto T0_init\n\t:: (a) -> goto accept_S1\n\tfi;\n"
        "accept_S1:\n\tif\n\t:: (!a) -> goto T0_init\n\t:: (a) -> goto accept_S1\n\tfi;\n"
        "}\n"
    )


def test_accepting_initial_state_true_and_disjunctions() -> None:
    aut = buchi([(0, AB.full, 0)], {0})
    assert to_never(aut) == "never {\naccept_init:\n\tif\n\t:: (1) -> goto accept_init\n\tfi;\n}\n"
    either = buchi([(0, (A & AB.negate(B)) | AB.negate(A) & B, 0)], {0})
    assert ":: ((!a && b) || (a && !b)) -> goto accept_init" in to_never(either)


def test_state_without_successors_is_false() -> None:
    aut = buchi([(0, A, 1), (0, AB.full, 0)], {0}, n=2)
    text = to_never(aut)
    assert "T0_S1:\n\tfalse;\n" in text
    assert ":: (a) -> goto T0_S1" in text


def test_several_or_no_initial_states_get_a_fresh_init() -> None:
    aut = buchi([(0, A, 1), (1, B, 0), (1, AB.full, 1)], {1}, initial=(0, 1))
    text = to_never(aut)
    init = text.split("T0_S0:")[0]
    assert init.endswith("T0_init:\n\tif\n\t:: (a) -> goto accept_S1\n\t:: (b) -> goto T0_S0\n"
                         "\t:: (1) -> goto accept_S1\n\tfi;\n")
    assert "accept_S1:\n" in text and text.count("T0_init:") == 1
    none = buchi([(0, A, 0)], {0}, initial=())
    assert to_never(none).startswith("never {\nT0_init:\n\tfalse;\naccept_S0:")


def test_no_acceptance_set_means_every_state_accepts() -> None:
    aut = Automaton(alphabet=AB, num_states=2, initial=(0,), num_sets=0,
                    edges=(Edge(0, A, 1), Edge(1, A, 1)))
    text = to_never(aut)
    assert "accept_init:" in text and "accept_S1:" in text and "T0_" not in text


def test_events_are_written_as_minterms_and_never_as_skip() -> None:
    ev = Events(("x", "y"))
    aut = Automaton(alphabet=ev, num_states=1, initial=(0,), num_sets=1, state_marks=(1,),
                    edges=(Edge(0, ev.full, 0),))
    text = to_never(aut)
    assert ":: ((x && !y) || (!x && y)) -> goto accept_init" in text
    two = aut.replace(num_states=2, initial=(0,), state_marks=(0, 1),
                      edges=(Edge(0, 0b01, 1), Edge(1, ev.full, 1)))
    assert "skip" not in to_never(two) and "accept_S1:" in to_never(two)


def test_atoms_that_are_not_promela_identifiers_are_renamed_and_listed() -> None:
    ab = Propositional(("R1 to D1", "R1_to_D1", "if", "2go", "ok"))
    names = promela_names(ab)
    assert names == {"R1 to D1": "R1_to_D1_2", "R1_to_D1": "R1_to_D1", "if": "if_",
                     "2go": "p_2go", "ok": "ok"}
    aut = buchi([(0, ab.atom("R1 to D1") & ab.atom("if"), 0)], {0}, alphabet=ab)
    text = to_never(aut, "G(a */ b)")
    head, body = text.split("never {", 1)
    assert head == ("/* atoms renamed as Promela identifiers:\n   R1_to_D1_2 is \"R1 to D1\"\n"
                    "   if_ is \"if\"\n   p_2go is \"2go\"\n*/\n")
    assert body.startswith(" /* G(a * / b) */\n")
    assert ":: (R1_to_D1_2 && if_) -> goto accept_init" in body
    assert "never {" not in to_never(buchi([(0, A, 0)], {0})).split("never {")[0]


def test_non_buchi_automata_are_refused_with_advice() -> None:
    tgba = Automaton(alphabet=AB, num_states=1, initial=(0,), num_sets=2,
                     edges=(Edge(0, A, 0, 1), Edge(0, B, 0, 2)))
    advice = r"degeneralize it first \(ltlkit translate --type ba\)"
    with pytest.raises(AutomatonError, match=advice):
        to_never(tgba)
    edge_ba = tgba.replace(num_sets=1, edges=(Edge(0, A, 0, 1),))
    with pytest.raises(AutomatonError, match="1 sets on edges"):
        to_never(edge_ba)
    two_on_states = tgba.replace(edges=(Edge(0, A, 0),), state_marks=(3,))
    with pytest.raises(AutomatonError, match="2 sets on states"):
        to_never(two_on_states)
    finite = Automaton(alphabet=AB, num_states=1, initial=(0,), semantics="finite",
                       edges=(Edge(0, A, 0),), state_marks=(1,))
    with pytest.raises(AutomatonError, match="finite words"):
        to_never(finite)


# Read back ---------------------------------------------------------------------

_OPTION = re.compile(r"\t:: (.*) -> goto (\w+)\Z")


def _read_never(text: str) -> dict[str, list[tuple[str, str]] | str]:
    """label -> options (condition, target), or 'skip' / 'false'."""
    body = text.split("never {", 1)[1].splitlines()[1:]
    assert body[-1] == "}"
    states: dict[str, list[tuple[str, str]] | str] = {}
    current = None
    for line in body[:-1]:
        if re.fullmatch(r"\w+:", line):
            current = line[:-1]
            assert current not in states, f"label {current} defined twice"
            states[current] = []
        elif line in ("\tskip", "\tfalse;"):
            assert current is not None
            states[current] = line.strip(" \t;")
        elif line in ("\tif", "\tfi;"):
            continue
        else:
            m = _OPTION.match(line)
            assert m, line
            options = states[current]
            assert isinstance(options, list)
            options.append((m.group(1), m.group(2)))
    return states


@settings(max_examples=60)
@given(automata(None, num_sets=1,
                state_based=True, max_initial=2, max_names=3,
                names=st.sampled_from(TRICKY_NAMES + ("a", "b"))))
def test_never_claim_reads_back_as_the_automaton(aut: Automaton) -> None:
    text = to_never(aut, "phi")
    states = _read_never(text)
    targets = {t for opts in states.values() if isinstance(opts, list) for _, t in opts}
    assert targets <= set(states), "every goto has its label"
    ids = promela_names(aut.alphabet)
    prop = Propositional(tuple(ids[n] for n in aut.alphabet.names))

    def label(cond: str) -> int:
        table = label_of_formula(prop, parse(cond))
        if aut.alphabet.kind == "propositional":
            return table
        return sum(1 << e for e in range(len(prop.names)) if table >> (1 << e) & 1)

    single = len(aut.initial) == 1
    for q in range(aut.num_states):
        names = [lab for lab in (f"T0_S{q}", f"accept_S{q}") if lab in states]
        if single and q == aut.initial[0]:
            names = [lab for lab in ("T0_init", "accept_init") if lab in states]
        if not names:
            assert "accept_all" in states and q in aut.accepting_states
            assert [(e.label, e.dst) for e in aut.out[q]] == [(aut.alphabet.full, q)]
            continue
        (name,) = names
        assert name.startswith("accept") == (q in aut.accepting_states)
        options = states[name]
        if not aut.out[q]:
            assert options == "false"
            continue
        assert isinstance(options, list)
        assert [label(c) for c, _ in options] == [e.label for e in aut.out[q]]
        for (_, target), e in zip(options, aut.out[q], strict=True):
            if target == "accept_all":
                assert aut.out[e.dst] == (Edge(e.dst, aut.alphabet.full, e.dst),)
            elif target.endswith("_init"):
                assert single and e.dst == aut.initial[0]
            else:
                assert int(target.split("_S")[1]) == e.dst
