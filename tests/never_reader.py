"""Read a Promela never claim (the shape ltl2ba and ltlkit print) back into a Büchi automaton.

Only for the tests: it checks that what the never claim says is what the
automaton it was printed from accepts.  States are the labels (``T0_init``,
``accept_S3``, ``accept_all``, ...); a label starting with ``accept`` is accepting;
``skip`` is a ``true`` self-loop; ``false;`` is a state without edges.  Conditions
are Boolean formulas in Spin syntax, which :func:`ltlkit.ltl.parser.parse` reads.
"""

from __future__ import annotations

import re

from ltlkit.automata.alphabet import Alphabet, label_of_formula
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.ltl.parser import parse

_LABEL = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*):\s*$")
_EDGE = re.compile(r"^::\s*(.*?)\s*->\s*goto\s+([A-Za-z_][A-Za-z0-9_]*)\s*$")


def read_never(text: str, alphabet: Alphabet) -> Automaton:
    """The state-based Büchi automaton of a never claim over ``alphabet``'s names."""
    body = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    blocks: list[tuple[str, list[tuple[str, str]], bool]] = []
    for raw in body.splitlines():
        line = raw.strip()
        if not line or line in ("if", "fi;", "}") or line.startswith("never"):
            continue
        m = _LABEL.match(line)
        if m:
            blocks.append((m.group(1), [], False))
            continue
        name, edges, _ = blocks[-1]
        if line == "skip":
            blocks[-1] = (name, edges, True)
        elif line == "false;":
            continue
        else:
            e = _EDGE.match(line)
            assert e, f"unexpected never-claim line {line!r}"
            edges.append((e.group(1), e.group(2)))
    number = {name: i for i, (name, _, _) in enumerate(blocks)}
    edges_out: list[Edge] = []
    for name, edges, skip in blocks:
        src = number[name]
        if skip:
            edges_out.append(Edge(src, alphabet.full, src))
        for cond, dst in edges:
            label = label_of_formula(alphabet, parse(cond))
            if not alphabet.is_false(label):
                edges_out.append(Edge(src, label, number[dst]))
    marks = tuple(1 if name.startswith("accept") else 0 for name, _, _ in blocks)
    return Automaton(
        alphabet=alphabet,
        num_states=len(blocks),
        initial=(number["T0_init"] if "T0_init" in number else number["accept_init"],),
        edges=tuple(edges_out),
        num_sets=1,
        state_marks=marks,
    )
