"""The Hanoi Omega-Automata format (HOA v1): writer and reader.

HOA is the exchange format of Spot, Owl, Rabinizer and most ω-automata tools:
Babiak, Blahoudek, Duret-Lutz, Klein, Křetínský, Müller, Parker and Strejček,
"The Hanoi Omega-Automata Format", CAV 2015 (https://adl.github.io/hoaf/).

ltlkit writes and reads explicit edge labels with state- or transition-based
(or mixed) marks and the acceptance conditions ``t``, ``f`` and conjunctions of
``Inf(i)`` (Büchi, generalized Büchi).  Two ltlkit notions have no HOA
counterpart; they are encoded so that a tool that knows nothing of ltlkit
still reads exactly the same language, and a header ``ltlkit-semantics:``
(HOA lets tools ignore headers that start with a lower-case letter) lets
:func:`from_hoa` restore the original automaton:

* **Events** (``ltlkit-semantics: events``): each event is written as a full
  minterm over the events (event 1 of 3 is ``!0&1&!2``), so a propositional
  reader accepts exactly the words whose letters are single events.
* **Finite words** (``ltlkit-semantics: finite``): the encoding Spot uses for
  LTLf.  A last atomic proposition ``alive`` (``alive_2``, ... if that name is
  taken) is added; every edge requires it, and a Büchi-accepting sink is reached
  on ``!alive`` from each marked state.  The ω-language is exactly
  ``{w · (!alive)^ω : w accepted}`` with ``alive`` true along ``w``; the reader
  marks the states from which an accepting ``!alive`` run exists and drops the
  states entered only on ``!alive``.

Examples
--------
>>> from ltlkit.automata.alphabet import Propositional
>>> from ltlkit.automata.automaton import Automaton, Edge
>>> ab = Propositional(("a",))
>>> aut = Automaton(alphabet=ab, num_states=1, initial=(0,), num_sets=1,
...                 edges=(Edge(0, ab.atom("a"), 0, 1), Edge(0, ab.negate(ab.atom("a")), 0)))
>>> print(to_hoa(aut))  # doctest: +NORMALIZE_WHITESPACE
HOA: v1
States: 1
Start: 0
AP: 1 "a"
acc-name: Buchi
Acceptance: 1 Inf(0)
properties: trans-labels explicit-labels trans-acc deterministic complete
--BODY--
State: 0
[0] 0 {0}
[!0] 0
--END--
>>> from_hoa(to_hoa(aut)).edges == aut.edges
True
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from functools import cache
from typing import TYPE_CHECKING

from ltlkit.automata.alphabet import Alphabet, Cube, Label, bits
from ltlkit.automata.automaton import Automaton
from ltlkit.errors import FormatError

if TYPE_CHECKING:  # the reader (and lark) is imported by from_hoa, not by to_hoa
    from ltlkit.formats._hoa_build import Semantics

__all__ = ["to_hoa", "from_hoa", "from_hoa_many", "hoa_string", "cube_order"]

_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_-]*\Z")


def hoa_string(text: str) -> str:
    """``text`` as a HOA string: double quotes, with ``"`` and ``\\`` escaped."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _cubes(alphabet: Alphabet, label: Label) -> list[Cube]:
    """Cubes over the HOA atomic propositions (events become full minterms)."""
    if alphabet.kind == "events":
        every = (1 << len(alphabet.names)) - 1
        return [(1 << e, every & ~(1 << e)) for e in alphabet.letters_of(label)]
    return sorted(alphabet.cubes(label), key=cube_order)


def _cube_text(pos: int, neg: int) -> str:
    literals = sorted([(i, str(i)) for i in bits(pos)] + [(i, f"!{i}") for i in bits(neg)])
    return "&".join(text for _, text in literals) or "t"


def cube_order(cube: Cube) -> list[tuple[int, int]]:
    """Sort key printing cubes by atom index, ``!i`` before ``i``: ``!0 | !1``, ``0&!1 | 2``."""
    pos, neg = cube
    return sorted([(i, 1) for i in bits(pos)] + [(i, 0) for i in bits(neg)])


def _label_text(cubes: Iterable[Cube]) -> str:
    return " | ".join(_cube_text(p, n) for p, n in cubes) or "f"


@cache
def _marks_text(marks: int) -> str:
    return " {" + " ".join(str(i) for i in bits(marks)) + "}" if marks else ""


#: The text of each label printed so far over bitset labels, by (kind of alphabet,
#: number of names, label, the ``alive`` bit): it depends on nothing else.
_LABEL_TEXTS: dict[tuple[str, int, Label, int], str] = {}
#: At most this many are kept (all are forgotten when it is reached).
MAX_LABEL_TEXTS = 65_536


def _edge_label_text(alphabet: Alphabet, label: Label, alive: int) -> str:
    """The HOA text of an edge label (``alive``: the bit of the finite-word atom)."""
    if alphabet.symbolic:
        return _label_text([(p | alive, m) for p, m in _cubes(alphabet, label)])
    key = (alphabet.kind, len(alphabet.names), label, alive)
    text = _LABEL_TEXTS.get(key)
    if text is None:
        if len(_LABEL_TEXTS) >= MAX_LABEL_TEXTS:
            _LABEL_TEXTS.clear()
        text = _LABEL_TEXTS[key] = _label_text(
            [(p | alive, m) for p, m in _cubes(alphabet, label)]
        )
    return text


def _alive_name(names: tuple[str, ...]) -> str:
    name, k = "alive", 1
    while name in names:
        k += 1
        name = f"alive_{k}"
    return name


def _acceptance_lines(num_sets: int) -> list[str]:
    if num_sets == 0:
        return ["acc-name: all", "Acceptance: 0 t"]
    name = "Buchi" if num_sets == 1 else f"generalized-Buchi {num_sets}"
    cond = "&".join(f"Inf({i})" for i in range(num_sets))
    return [f"acc-name: {name}", f"Acceptance: {num_sets} {cond}"]


def to_hoa(aut: Automaton) -> str:
    """The automaton in HOA v1 (see the module doc for events and finite words).

    The ``properties:`` line lists ``trans-labels explicit-labels``, then
    ``state-acc`` (no edge carries marks) or ``trans-acc`` (no state does),
    ``deterministic`` and ``complete`` when they hold, and the automaton's own
    :attr:`~ltlkit.automata.automaton.Automaton.properties` that are HOA identifiers.
    """
    alphabet = aut.alphabet
    finite = aut.semantics == "finite"
    aps = list(alphabet.names)
    alive = 0
    if finite:
        alive = 1 << len(aps)
        aps.append(_alive_name(alphabet.names))
    n = aut.num_states + (1 if finite else 0)

    lines = ["HOA: v1"]
    if aut.name is not None:
        lines.append(f"name: {hoa_string(aut.name)}")
    lines.append(f"States: {n}")
    lines += [f"Start: {q}" for q in aut.initial]
    lines.append(" ".join([f"AP: {len(aps)}", *(hoa_string(a) for a in aps)]))
    lines += _acceptance_lines(1 if finite else aut.num_sets)

    edge_marks = any(e.marks for e in aut.edges)
    state_marks = finite or any(aut.state_marks)
    props = ["trans-labels", "explicit-labels"]
    if not edge_marks:
        props.append("state-acc")
    elif not state_marks:
        props.append("trans-acc")
    if aut.is_deterministic:
        props.append("deterministic")
    if not finite and alphabet.kind == "propositional" and aut.is_complete:
        props.append("complete")
    if aut.properties:
        from ltlkit.formats._hoa_build import STRUCTURAL_PROPERTIES

        props += sorted(p for p in aut.properties
                        if _IDENTIFIER.match(p) and p not in STRUCTURAL_PROPERTIES)
    lines.append("properties: " + " ".join(props))
    semantics = [s for s, on in (("events", alphabet.kind == "events"), ("finite", finite)) if on]
    if semantics:
        lines.append("ltlkit-semantics: " + " ".join(semantics))

    lines.append("--BODY--")
    label_texts: dict[Label, str] = {}  # edges share their labels: each printed once
    for q in range(aut.num_states):
        head = f"State: {q}"
        if aut.state_names is not None:
            head += " " + hoa_string(aut.state_names[q])
        lines.append(head + ("" if finite else _marks_text(aut.state_marks[q])))
        for e in aut.out[q]:
            text = label_texts.get(e.label)
            if text is None:
                text = label_texts[e.label] = _edge_label_text(alphabet, e.label, alive)
            lines.append(f"[{text}] {e.dst}{_marks_text(e.marks)}")
        if finite and aut.state_marks[q] & 1:
            lines.append(f"[!{len(aps) - 1}] {aut.num_states}")
    if finite:  # the sink reached once the word has ended
        sink = f"State: {aut.num_states}"
        if aut.state_names is not None:
            sink += " " + hoa_string("end of word")
        lines += [sink + " {0}", f"[!{len(aps) - 1}] {aut.num_states}"]
    lines.append("--END--")
    return "\n".join(lines) + "\n"


def from_hoa_many(text: str, *, source: str | None = None,
                  semantics: Semantics = None) -> list[Automaton]:
    """Every automaton of a HOA text, in order (automata cut by ``--ABORT--`` are skipped).

    Parameters
    ----------
    text:
        HOA v1 text holding zero or more automata.
    source:
        The file name, for error messages.
    semantics:
        ``"events"`` reads each label as the set of events whose singleton
        valuation satisfies it; ``"propositional"`` as a truth table; ``None``
        (default) follows the file's ``ltlkit-semantics:`` header, else
        propositional.

    Raises
    ------
    FormatError
        For any malformed file or unsupported feature (Fin or Rabin-like
        acceptance, alternation, state labels, implicit labels), with the file,
        line and column.
    """
    _check_semantics(semantics)
    from ltlkit.formats._hoa_build import build
    from ltlkit.formats._hoa_syntax import parse_automata

    return [build(tree, source=source, semantics=semantics)
            for tree in parse_automata(text, source)]


def from_hoa(text: str, *, source: str | None = None, semantics: Semantics = None) -> Automaton:
    """The one automaton of a HOA text; see :func:`from_hoa_many` for the parameters.

    Raises
    ------
    FormatError
        Also when the text holds no automaton or more than one.
    """
    _check_semantics(semantics)
    from ltlkit.formats._hoa_build import build
    from ltlkit.formats._hoa_syntax import parse_automata

    trees = parse_automata(text, source)
    if len(trees) != 1:
        if not trees:
            raise FormatError("expected one automaton, the text holds none (no 'HOA: v1' line)",
                              file=source)
        second = trees[1].meta
        raise FormatError(f"expected one automaton, the text holds {len(trees)}; the second "
                          "starts here (read them with from_hoa_many)",
                          file=source, line=second.line, column=second.column)
    return build(trees[0], source=source, semantics=semantics)


def _check_semantics(semantics: object) -> None:
    if semantics not in (None, "events", "propositional"):
        raise ValueError(f"semantics must be 'events', 'propositional' or None, not {semantics!r}")
