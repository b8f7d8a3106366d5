"""A plain-text listing of an automaton, for terminals and diffs."""

from __future__ import annotations

from ltlkit.automata.automaton import Automaton

__all__ = ["to_text"]


def to_text(aut: Automaton) -> str:
    """One header line, then each state with its marks and edges.

    >>> from ltlkit.translation.translator import translate
    >>> print(to_text(translate("F a")))  # doctest: +NORMALIZE_WHITESPACE
    Fa: 2 states, 3 edges, acceptance Inf(0), propositional alphabet a
    state 0 (initial) Fa
      !a -> 0
      a -> 1 {0}
    state 1 true
      true -> 1 {0}
    """
    names = ", ".join(aut.alphabet.names)
    header = (
        f"{aut.name + ': ' if aut.name else ''}{aut.num_states} states, {len(aut.edges)} edges, "
        f"acceptance {aut.acceptance_text()}, {aut.alphabet.kind} alphabet {names}"
    )
    lines = [header]
    init = set(aut.initial)
    for q in range(aut.num_states):
        tags = []
        if q in init:
            tags.append("initial")
        if aut.state_marks[q]:
            tags.append(
                "marked" if aut.semantics == "finite" else aut.mark_text(aut.state_marks[q])
            )
        tag = f" ({', '.join(tags)})" if tags else ""
        name = f" {aut.state_names[q]}" if aut.state_names else ""
        lines.append(f"state {q}{tag}{name}")
        for e in sorted(aut.out[q], key=lambda e: (e.dst, e.marks, e.label)):
            marks = f" {aut.mark_text(e.marks)}" if e.marks else ""
            lines.append(f"  {aut.alphabet.format(e.label)} -> {e.dst}{marks}")
    return "\n".join(lines)
