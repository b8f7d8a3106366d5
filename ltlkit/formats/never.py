"""Promela never claims in the shape ltl2ba prints, for Spin and the tools that parse them.

The shape, which ltl2ba fixed (Gastin & Oddoux, "Fast LTL to Büchi automata
translation", CAV 2001; Holzmann, *The SPIN Model Checker*, 2003); the lines
inside a state are indented with one tab::

    never { /* F(a && F b) */
    T0_init:
        if
        :: (1) -> goto T0_init
        :: (a) -> goto T0_S1
        fi;
    T0_S1:
        if
        :: (1) -> goto T0_S1
        :: (b) -> goto accept_all
        fi;
    accept_all:
        skip
    }

* The initial state is ``T0_init`` (``accept_init`` if accepting), state ``i``
  is ``T0_S{i}`` or ``accept_S{i}``; with several initial states a fresh
  ``T0_init`` offers the edges of all of them.
* An accepting state whose only edge is a ``true`` self-loop is
  ``accept_all: skip`` (propositional alphabets only).
* A state without successors is ``false;``.
* Conditions use ``&&``, ``||``, ``!`` and ``(1)`` for true.  Over the event
  alphabet each event is its full minterm (``(a && !b && !c)``), as in the HOA
  writer, so the claim holds without assuming that one event happens per step.

Atom names.  An atom that is a Promela identifier (``[A-Za-z_][A-Za-z0-9_]*``,
not a keyword) is written as it is.  Any other (``"R1 to D1"``, ``x-y``,
``if``) is written as an identifier made from it — each other character
becomes ``_``, a leading digit gets a ``p_`` prefix, a keyword a ``_`` suffix,
and a numeric suffix keeps the names distinct — and a comment before
``never {`` lists these renamings so the model can ``#define`` them.
:func:`promela_names` gives the mapping.
"""

from __future__ import annotations

import re

from ltlkit.automata.alphabet import Alphabet, Cube, Label, bits
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.errors import AutomatonError
from ltlkit.formats.hoa import cube_order

__all__ = ["to_never", "promela_names", "PROMELA_KEYWORDS"]

#: Reserved words of Promela (Spin 6), which cannot name a proposition.
PROMELA_KEYWORDS = frozenset("""
    active assert atomic bit bool break byte c_code c_decl c_expr c_state c_track chan
    d_proctype d_step do else empty enabled eval false fi for full get_priority goto hidden
    if in init inline int len local ltl mtype nempty never nfull notrace np_ od of pc_value
    pid print printf printm priority proctype provided run select set_priority short show
    skip timeout trace true typedef unless unsigned xr xs _ _last _nr_pr _pid _priority
""".split())

_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def _is_identifier(name: str) -> bool:
    return bool(_IDENT.match(name)) and name not in PROMELA_KEYWORDS


def promela_names(alphabet: Alphabet) -> dict[str, str]:
    """The Promela identifier used for each atom (or event) of the alphabet."""
    taken = {name for name in alphabet.names if _is_identifier(name)}
    out: dict[str, str] = {}
    for name in alphabet.names:
        if _is_identifier(name):
            out[name] = name
            continue
        base = re.sub(r"[^A-Za-z0-9_]", "_", name) or "p"
        if base[0].isdigit():
            base = "p_" + base
        if base in PROMELA_KEYWORDS:
            base += "_"
        candidate, k = base, 1
        while candidate in taken:
            k += 1
            candidate = f"{base}_{k}"
        taken.add(candidate)
        out[name] = candidate
    return out


def _quoted(name: str) -> str:
    """An atom's name inside a Promela comment (which must not close early)."""
    escaped = name.replace("\\", "\\\\").replace('"', '\\"').replace("\n", " ")
    return '"' + escaped.replace("*/", "* /") + '"'


def _cube_text(cube: Cube, ids: list[str]) -> str:
    pos, neg = cube
    literals = sorted([(i, ids[i]) for i in bits(pos)] + [(i, "!" + ids[i]) for i in bits(neg)])
    return " && ".join(text for _, text in literals) or "1"


def _condition(alphabet: Alphabet, label: Label, ids: list[str]) -> str:
    if alphabet.kind == "events":
        every = (1 << len(alphabet.names)) - 1
        cubes = [(1 << e, every & ~(1 << e)) for e in alphabet.letters_of(label)]
    else:
        cubes = sorted(alphabet.cubes(label), key=cube_order)
    texts = [_cube_text(c, ids) for c in cubes]
    if len(texts) == 1:
        return f"({texts[0]})"
    return "(" + " || ".join(f"({t})" for t in texts) + ")"


def _check(aut: Automaton) -> None:
    if aut.semantics != "omega":
        raise AutomatonError("a never claim describes infinite words; this automaton is over "
                             "finite words")
    if aut.num_sets > 1 or not aut.is_state_based:
        where = "edges" if not aut.is_state_based else "states"
        raise AutomatonError(
            f"a never claim needs a state-based Büchi automaton (one acceptance set, on states); "
            f"this one has {aut.num_sets} sets on {where}: degeneralize it first "
            "(ltlkit translate --type ba)")


def to_never(aut: Automaton, formula_text: str | None = None) -> str:
    """The state-based Büchi automaton ``aut`` as a Promela never claim.

    ``formula_text`` goes in the opening comment, as ltl2ba prints it.  An
    automaton with no acceptance set (every run accepting) is taken as one whose
    states all accept.

    Raises
    ------
    AutomatonError
        When ``aut`` is not a state-based Büchi automaton over infinite words.
    """
    _check(aut)
    alphabet = aut.alphabet
    names = promela_names(alphabet)
    ids = [names[n] for n in alphabet.names]
    accepting = (set(range(aut.num_states)) if aut.num_sets == 0 else set(aut.accepting_states))

    def accept_all(q: int) -> bool:
        out = aut.out[q]
        return (alphabet.kind == "propositional" and q in accepting and len(out) == 1
                and out[0].dst == q and out[0].label == alphabet.true)

    fresh_init = len(aut.initial) != 1
    init = None if fresh_init else aut.initial[0]

    def state_label(q: int) -> str:
        if q == init:
            return "accept_init" if q in accepting else "T0_init"
        if accept_all(q):
            return "accept_all"
        return f"accept_S{q}" if q in accepting else f"T0_S{q}"

    def block(label: str, edges: list[Edge]) -> list[str]:
        if not edges:
            return [f"{label}:", "\tfalse;"]
        lines = [f"{label}:", "\tif"]
        lines += [f"\t:: {_condition(alphabet, e.label, ids)} -> goto {state_label(e.dst)}"
                  for e in edges]
        return lines + ["\tfi;"]

    lines: list[str] = []
    renamed = [(n, i) for n, i in names.items() if n != i]
    if renamed:
        lines.append("/* atoms renamed as Promela identifiers:")
        lines += [f"   {i} is {_quoted(n)}" for n, i in renamed]
        lines.append("*/")
    comment = ""
    if formula_text is not None:
        comment = " /* " + formula_text.replace("*/", "* /").replace("\n", " ") + " */"
    lines.append("never {" + comment)
    if fresh_init:
        lines += block("T0_init", [e for q in aut.initial for e in aut.out[q]])
    elif init is not None:
        lines += block(state_label(init), list(aut.out[init]))
    used_all = False
    for q in range(aut.num_states):
        if q == init:
            continue
        if accept_all(q):
            used_all = True
            continue
        lines += block(state_label(q), list(aut.out[q]))
    if used_all:
        lines += ["accept_all:", "\tskip"]
    lines.append("}")
    return "\n".join(lines) + "\n"
