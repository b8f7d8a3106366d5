"""DOT diagrams (checked against the DOT grammar without Graphviz) and rendering."""

from __future__ import annotations

import re
import shutil

import graphviz
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from lark import Lark

from ltlkit.automata.alphabet import Propositional
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.errors import AutomatonError, LtlkitError
from ltlkit.formats.dot import dot_string, marks_html, to_dot
from ltlkit.formats.hoa import from_hoa
from ltlkit.formats.render import MISSING_DOT, render
from tests.automaton_strategies import TRICKY_NAMES, automata
from tests.test_hoa import SPOT_F_A_FB, SPOT_GFA_GFB

# The statement grammar of DOT (graphviz.org/doc/info/lang.html), enough for our output.
DOT = Lark(r"""
    start: "digraph" id "{" stmt* "}"
    ?stmt: node_stmt | edge_stmt | attr_stmt | assign
    assign: id "=" id
    node_stmt: id attr_list?
    edge_stmt: id "->" id attr_list?
    attr_stmt: ("graph" | "node" | "edge") attr_list
    attr_list: "[" (assign ","?)* "]"
    id: ID | NUMBER | QUOTED | html
    html: "<" html_body* ">"
    html_body: HTML_TEXT | "<" html_body* ">"
    ID: /[A-Za-z_][A-Za-z0-9_]*/
    NUMBER: /-?[0-9]+(\.[0-9]+)?/
    QUOTED: /"(?:[^"\\]|\\.)*"/s
    HTML_TEXT: /[^<>]+/
    %ignore /\s+/
""", parser="earley", lexer="dynamic")

AB = Propositional(("a", "b"))


def parse_dot(text: str) -> None:
    DOT.parse(text)


def test_buchi_diagram_has_initial_arrow_double_circles_and_readable_labels() -> None:
    aut = from_hoa(SPOT_F_A_FB)
    text = to_dot(aut)
    parse_dot(text)
    assert "rankdir=LR" in text
    assert re.search(r'^  I \[label="", shape=point, style=invis, width=0\]$', text, re.M)
    assert re.findall(r"^  I -> (\d+)$", text, re.M) == ["1"]
    assert '0 [shape="doublecircle", label="0"]' in text
    assert '1 [label="1"]' in text and '2 [label="2"]' in text
    assert "1 -> 2 [label=<a &amp; !b>]" in text
    assert "2 -> 0 [label=<b>]" in text
    assert 'label="F(a & Fb)\\nInf(0) [Büchi]"' in text


def test_tgba_marks_are_coloured_set_numbers_on_edges() -> None:
    text = to_dot(from_hoa(SPOT_GFA_GFB))
    parse_dot(text)
    assert "doublecircle" not in text
    both = re.search(r"0 -> 0 \[label=<a &amp; b(.*)>\]", text)
    assert both and both.group(1) == (' {<font color="#1F78B4"><b>0</b></font> '
                                      '<font color="#FF4DA0"><b>1</b></font>}')
    assert "generalized Büchi 2" in text
    assert marks_html(0b100000000001).count("<b>") == 2
    assert '"#1F78B4"><b>10</b>' in marks_html(1 << 10)  # the palette cycles


def test_state_marks_of_a_generalized_automaton_are_shown_in_the_state() -> None:
    aut = Automaton(alphabet=AB, num_states=1, initial=(0,), num_sets=2, state_marks=(2,),
                    edges=(Edge(0, AB.full, 0),))
    text = to_dot(aut)
    parse_dot(text)
    assert '0 [label=<0<br/>{<font color="#FF4DA0"><b>1</b></font>}>]' in text


def test_finite_and_multiple_initial_states() -> None:
    aut = Automaton(alphabet=AB, num_states=3, initial=(0, 2), semantics="finite",
                    edges=(Edge(0, AB.atom("a"), 1),), state_marks=(0, 1, 0),
                    state_names=("start", 'say "x"', "back\\"))
    text = to_dot(aut, title="task")
    parse_dot(text)
    assert re.findall(r"^  I -> (\d+)$", text, re.M) == ["0", "2"]
    assert '0 [shape="box", label="start", style="rounded"]' in text
    assert '1 [shape="box", peripheries=2, label="say \\"x\\"", style="rounded"]' in text
    assert '2 [shape="box", label="back\\\\", style="rounded"]' in text
    assert "task\\nfinite words" in text


def test_highlighted_states_and_edges_are_bold_and_coloured() -> None:
    aut = from_hoa(SPOT_F_A_FB)
    a, b = aut.alphabet.atom("a"), aut.alphabet.atom("b")
    text = to_dot(aut, highlight_states=[2], highlight_edges=[(1, 2), Edge(2, b, 0)],
                  color="#00AA00")
    parse_dot(text)
    hot = 'color="#00AA00", fontcolor="#00AA00", penwidth=2'
    assert f'2 [label="2", {hot}, style="bold"]' in text
    assert f"1 -> 2 [label=<a &amp; !b>, {hot}, style=bold]" in text
    assert f"2 -> 0 [label=<b>, {hot}, style=bold]" in text
    assert text.count(hot) == 3
    with pytest.raises(AutomatonError, match="state 5"):
        to_dot(aut, highlight_states=[5])
    with pytest.raises(AutomatonError, match="no such edge"):
        to_dot(aut, highlight_edges=[Edge(0, a, 1)])


@settings(max_examples=40)
@given(automata(None, num_sets=None, state_based=None, max_initial=2, named=None,
                names=st.sampled_from(TRICKY_NAMES + ("<b>", "a&b", "x\ny"))),
       st.text(max_size=12))
def test_every_diagram_is_valid_dot(aut: Automaton, title: str) -> None:
    text = to_dot(aut, title=title, highlight_states=range(aut.num_states))
    parse_dot(text)
    assert len(re.findall(r"^  \d+ -> \d+ ", text, re.M)) == len(aut.edges)
    assert len(re.findall(r"^  I -> ", text, re.M)) == len(aut.initial)


@pytest.mark.parametrize("bad", ['digraph "x" { a [label="open] }', "digraph x { a [label=<a <b> }",
                                 "digraph x { a -> }", 'digraph x { a [label="a"b"] }'])
def test_the_dot_checker_rejects_invalid_dot(bad: str) -> None:
    with pytest.raises(Exception):  # noqa: B017 - any lark error
        parse_dot(bad)


def test_dot_string_escapes() -> None:
    assert dot_string('a "b" \\ c\nd') == '"a \\"b\\" \\\\ c\\nd"'


# Rendering ----------------------------------------------------------------------

HAVE_DOT = shutil.which("dot") is not None


@pytest.mark.skipif(not HAVE_DOT, reason="Graphviz's dot is not installed")
def test_render_svg_and_png() -> None:
    text = to_dot(from_hoa(SPOT_F_A_FB))
    svg = render(text, "svg")
    assert b"<svg" in svg and b"F(a &amp; Fb)" in svg
    assert render(text, "png").startswith(b"\x89PNG")
    with pytest.raises(LtlkitError, match="could not render"):
        render("digraph { a -> }", "svg")


def test_missing_dot_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    def no_dot(self, *args, **kwargs):
        raise graphviz.ExecutableNotFound(["dot", "-Tsvg"])

    monkeypatch.setattr(graphviz.Source, "pipe", no_dot)
    with pytest.raises(LtlkitError) as info:
        render("digraph { }", "svg")
    assert str(info.value) == MISSING_DOT
    assert "apt-get install graphviz" in MISSING_DOT and "--format dot" in MISSING_DOT


def test_unknown_image_format() -> None:
    with pytest.raises(LtlkitError, match="cannot render to 'gif'"):
        render("digraph { }", "gif")
