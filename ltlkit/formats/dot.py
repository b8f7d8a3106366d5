"""Graphviz DOT diagrams of automata, in the style of Spot's ``--dot``.

Left to right, an arrow from an invisible point to each initial state, states
as circles (double circles for the accepting states of a Büchi or finite-word
automaton; rounded boxes, double-bordered when accepting, for names longer than
three characters, such as the formulas the translator gives), edge labels in
readable Spot syntax, and the acceptance sets of generalized Büchi automata
drawn on edges (and states) as ``{0 1}``, each set number bold in its colour,
after Spot's coloured ⓿ ❶ (digits, because DejaVu, the font Graphviz finds on
a bare system, has no ⓿).  When some state's name is longer than twelve characters
(the sets of states of a projection, the tuples of a composition), every state is
shown as its number and its full name is the node's tooltip.  Highlighted states
and edges (a decomposition witness, a run) are drawn bold in a colour.  The text
is plain DOT (Gansner & North, "An open graph visualization system and its
applications to software engineering", 2000); no Graphviz is needed to make
it, only to render it (:mod:`ltlkit.formats.render`).
"""

from __future__ import annotations

from collections.abc import Iterable

from ltlkit.automata.alphabet import bits
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.errors import AutomatonError

__all__ = ["to_dot", "dot_string", "marks_html", "MARK_COLORS"]

#: The colour of each acceptance set (cycled), Spot's palette.
MARK_COLORS = ("#1F78B4", "#FF4DA0", "#FF7F00", "#6A3D9A", "#33A02C", "#E31A1C", "#C4C400",
            "#505050", "#6BF6FF", "#FFA6A6")


# Longer state names go in rounded boxes: circles around formulas grow too large.
_CIRCLE_TEXT = 3
# Longer names still (sets of states, tuples of a composition) are shown as the
# state's number, the full name in the node's tooltip (an SVG shows it on hover).
_COMPACT_TEXT = 12


def dot_string(text: str) -> str:
    """``text`` as a double-quoted DOT string (``\\`` and ``"`` escaped, newlines as ``\\n``)."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def _html(text: str) -> str:
    return (text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
            .replace('"', "&quot;").replace("\n", "<br/>"))


def marks_html(marks: int) -> str:
    """``{0 2}`` for a marks bitmask, each number bold in its set's colour (DOT HTML)."""
    numbers = " ".join(f'<font color="{MARK_COLORS[i % len(MARK_COLORS)]}"><b>{i}</b></font>'
                       for i in bits(marks))
    return "{" + numbers + "}"


def _edge_keys(aut: Automaton, highlight_edges: Iterable[Edge | tuple[int, int]]) -> set[Edge]:
    chosen: set[Edge] = set()
    for h in highlight_edges:
        if isinstance(h, Edge):
            matches = [e for e in aut.edges if e == h]
        else:
            src, dst = h
            matches = [e for e in aut.edges if e.src == src and e.dst == dst]
        if not matches:
            raise AutomatonError(f"cannot highlight edge {tuple(h)}: the automaton has no such "
                                 "edge")
        chosen.update(matches)
    return chosen


def _subtitle(aut: Automaton) -> str:
    if aut.semantics == "finite":
        return "finite words: accepted in double-circled states"
    if aut.num_sets == 0:
        return "t [all runs accept]"
    if aut.num_sets == 1:
        return "Inf(0) [Büchi]"
    return f"{aut.acceptance_text()} [generalized Büchi {aut.num_sets}]"


def to_dot(aut: Automaton, *, title: str | None = None,
           highlight_states: Iterable[int] = (),
           highlight_edges: Iterable[Edge | tuple[int, int]] = (),
           color: str = "red") -> str:
    """The automaton as a DOT digraph.

    Parameters
    ----------
    title:
        The diagram's heading (default: the automaton's name, if any), shown
        above the acceptance condition.
    highlight_states, highlight_edges:
        States, and edges (an :class:`~ltlkit.automata.automaton.Edge`, or ``(src, dst)``
        for every edge between the two states) to draw bold in ``color``.

    Raises
    ------
    AutomatonError
        When a highlighted state or edge is not in the automaton.
    """
    hot_states = set(highlight_states)
    for q in hot_states:
        if not 0 <= q < aut.num_states:
            raise AutomatonError(f"cannot highlight state {q}: the automaton has states "
                                 f"0..{aut.num_states - 1}")
    hot_edges = _edge_keys(aut, highlight_edges)
    hot = f"color={dot_string(color)}, fontcolor={dot_string(color)}, penwidth=2"
    double = aut.semantics == "finite" or aut.num_sets == 1

    heading = title if title is not None else aut.name
    caption = _subtitle(aut) if heading is None else f"{heading}\n{_subtitle(aut)}"
    lines = [
        f"digraph {dot_string(aut.name or 'automaton')} {{",
        "  rankdir=LR",
        f"  label={dot_string(caption)}",
        '  labelloc="t"',
        '  fontname="Helvetica"',
        '  node [shape="circle", fontname="Helvetica"]',
        '  edge [fontname="Helvetica"]',
    ]
    if aut.initial:
        lines.append('  I [label="", shape=point, style=invis, width=0]')
        lines += [f"  I -> {q}" for q in aut.initial]
    compact = any(len(aut.state_label(q)) > _COMPACT_TEXT for q in range(aut.num_states))
    if compact:
        lines.append("  ranksep=0.3")  # small numbered nodes: closer ranks still read well
    for q in range(aut.num_states):
        name = str(q) if compact else aut.state_label(q)
        marks = aut.state_marks[q]
        accepting = double and bool(marks & 1)
        attrs, styles = [], []
        if len(name) > _CIRCLE_TEXT:
            attrs.append('shape="box"')
            styles.append("rounded")
            if accepting:
                attrs.append("peripheries=2")
        elif accepting:
            attrs.append('shape="doublecircle"')
        if marks and not accepting:
            attrs.append(f"label=<{_html(name)}<br/>{marks_html(marks)}>")
        else:
            attrs.append(f"label={dot_string(name)}")
        if compact:
            attrs.append(f"tooltip={dot_string(f'{q}: {aut.state_label(q)}')}")
        if q in hot_states:
            attrs.append(hot)
            styles.append("bold")
        if styles:
            attrs.append(f"style={dot_string(','.join(styles))}")
        lines.append(f"  {q} [{', '.join(attrs)}]")
    for e in aut.edges:
        text = _html(aut.alphabet.format(e.label))
        if e.marks:
            text += " " + marks_html(e.marks)
        attrs = [f"label=<{text}>"]
        if e in hot_edges:
            attrs.append(hot + ", style=bold")
        lines.append(f"  {e.src} -> {e.dst} [{', '.join(attrs)}]")
    lines.append("}")
    return "\n".join(lines) + "\n"
