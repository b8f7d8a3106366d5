"""One line of figures about an automaton, printf-style like Spot's ``--stats``.

Directives:

====  ==================================================================
%s    number of states
%e    number of edges
%t    number of transitions: (edge, letter) pairs
%a    number of acceptance sets
%d    1 if deterministic, else 0
%p    1 if complete, else 0
%c    number of strongly connected components
%n    number of nondeterministic states (two edges share a letter)
%f    the formula (needs ``formula=``)
%r    the translation time in seconds, 6 decimals (needs ``seconds=``)
%%    a percent sign
====  ==================================================================

The default, :data:`DEFAULT_STATS`, is
``states=%s edges=%e transitions=%t sets=%a deterministic=%d complete=%p``.
"""

from __future__ import annotations

from collections.abc import Callable

from ltlkit.automata.automaton import Automaton
from ltlkit.errors import LtlkitError

__all__ = ["format_stats", "DEFAULT_STATS", "nondeterministic_states"]

#: The line printed when no format is given.
DEFAULT_STATS = "states=%s edges=%e transitions=%t sets=%a deterministic=%d complete=%p"


def nondeterministic_states(aut: Automaton) -> int:
    """States with two outgoing edges that share a letter."""
    sigma = aut.alphabet
    count = 0
    for edges in aut.out:
        seen = sigma.false
        for e in edges:
            if sigma.overlaps(seen, e.label):
                count += 1
                break
            seen = sigma.disj(seen, e.label)
    return count


def format_stats(aut: Automaton, fmt: str = DEFAULT_STATS, *, formula: object | None = None,
                 seconds: float | None = None) -> str:
    """``fmt`` with each ``%x`` directive replaced by its figure (see the module doc).

    Raises
    ------
    LtlkitError
        For an unknown directive, a lone ``%`` at the end, or ``%f`` / ``%r``
        without ``formula`` / ``seconds``.
    """

    def need(value: object | None, directive: str, argument: str) -> str:
        if value is None:
            raise LtlkitError(f"the --stats format uses {directive} but no {argument} was given")
        return f"{value:.6f}" if isinstance(value, float) else str(value)

    figures: dict[str, Callable[[], str]] = {
        "s": lambda: str(aut.num_states),
        "e": lambda: str(len(aut.edges)),
        "t": lambda: str(sum(aut.alphabet.count(e.label) for e in aut.edges)),
        "a": lambda: str(aut.num_sets),
        "d": lambda: str(int(aut.is_deterministic)),
        "p": lambda: str(int(aut.is_complete)),
        "c": lambda: str(len(aut.sccs())),
        "n": lambda: str(nondeterministic_states(aut)),
        "f": lambda: need(formula, "%f", "formula"),
        "r": lambda: need(None if seconds is None else float(seconds), "%r", "time"),
        "%": lambda: "%",
    }
    out: list[str] = []
    i = 0
    while i < len(fmt):
        ch = fmt[i]
        if ch != "%":
            out.append(ch)
            i += 1
            continue
        if i + 1 == len(fmt):
            raise LtlkitError("the --stats format ends with a lone '%' (write %% for a percent "
                              "sign)")
        directive = fmt[i + 1]
        if directive not in figures:
            known = " ".join("%" + k for k in figures)
            raise LtlkitError(f"unknown --stats directive %{directive}; the directives are "
                              f"{known}")
        out.append(figures[directive]())
        i += 2
    return "".join(out)
