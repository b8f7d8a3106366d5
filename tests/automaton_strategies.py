"""Hypothesis strategies for small random valid automata (shared by the tests).

Everything is drawn directly (``st.composite``, ``.map``), never filtered:
labels are non-empty subsets of the alphabet's letters, marks lie within the
acceptance sets, states within ``0..n-1``.

>>> from hypothesis import given
>>> @given(automata(alphabet_kind="events", num_sets=2, state_based=False))
... def test(aut): ...
"""

from __future__ import annotations

from typing import Literal

from hypothesis import strategies as st

from ltlkit.automata.alphabet import Alphabet, Events, Propositional
from ltlkit.automata.automaton import Automaton, Edge

__all__ = ["alphabets", "automata", "SIMPLE_NAMES", "TRICKY_NAMES"]

#: Plain atom names.
SIMPLE_NAMES = ("a", "b", "c", "d", "e")
#: Names that need quoting or renaming in some format.
TRICKY_NAMES = ("R1 to D1", 'say "hi"', "back\\slash", "x-y", "if", "2go", "*/", "FWD", "t")

AlphabetKind = Literal["propositional", "events"]


@st.composite
def alphabets(
    draw: st.DrawFn,
    kind: AlphabetKind | None = None,
    *,
    min_names: int = 1,
    max_names: int = 3,
    names: st.SearchStrategy[str] | None = None,
) -> Alphabet:
    """A propositional or event alphabet with ``min_names..max_names`` distinct names."""
    chosen_kind = kind or draw(st.sampled_from(["propositional", "events"]))
    pool = names if names is not None else st.sampled_from(SIMPLE_NAMES)
    low = max(min_names, 1 if chosen_kind == "events" else 0)
    picked = draw(st.lists(pool, min_size=low, max_size=max(low, max_names), unique=True))
    return Events(tuple(picked)) if chosen_kind == "events" else Propositional(tuple(picked))


@st.composite
def automata(
    draw: st.DrawFn,
    alphabet_kind: AlphabetKind | None = None,
    *,
    max_states: int = 4,
    min_states: int = 1,
    num_sets: int | None = 1,
    state_based: bool | None = True,
    semantics: Literal["omega", "finite"] = "omega",
    max_edges: int = 8,
    max_initial: int = 1,
    max_names: int = 3,
    names: st.SearchStrategy[str] | None = None,
    alphabet: Alphabet | None = None,
    named: bool | None = False,
) -> Automaton:
    """A random valid automaton.

    Parameters
    ----------
    alphabet_kind:
        ``"propositional"``, ``"events"`` or ``None`` (either).
    num_sets:
        Acceptance sets (``None``: 0 to 3).  Ignored for ``semantics="finite"``,
        where bit 0 of the state marks says which states are marked.
    state_based:
        ``True``: marks on states only (a BA when ``num_sets == 1``); ``False``:
        on edges only (a TGBA); ``None``: on both.
    max_initial:
        At most this many initial states (at least one).
    names, max_names, alphabet:
        The atom or event names (strategy and count), or a fixed alphabet.
    named:
        Give the automaton and its states names (``None``: sometimes).
    """
    ab = alphabet if alphabet is not None else draw(
        alphabets(alphabet_kind, max_names=max_names, names=names))
    n = draw(st.integers(min_states, max(min_states, max_states)))
    finite = semantics == "finite"
    k = 0 if finite else (num_sets if num_sets is not None else draw(st.integers(0, 3)))
    all_marks = (1 << k) - 1
    on_states = finite or state_based in (True, None)
    on_edges = not finite and state_based in (False, None)

    initial: tuple[int, ...] = ()
    if n:
        initial = tuple(draw(st.lists(st.integers(0, n - 1), min_size=1,
                                      max_size=min(max_initial, n), unique=True)))
    edge = st.builds(
        Edge,
        st.integers(0, n - 1),
        st.integers(1, ab.full),
        st.integers(0, n - 1),
        st.integers(0, all_marks) if on_edges else st.just(0),
    )
    edges = tuple(draw(st.lists(edge, max_size=max_edges))) if n else ()
    state_mark = st.integers(0, 1 if finite else all_marks) if on_states else st.just(0)
    state_marks = tuple(draw(st.lists(state_mark, min_size=n, max_size=n)))
    give_names = draw(st.booleans()) if named is None else named
    state_names = None
    name = None
    if give_names:
        state_names = tuple(draw(st.lists(st.sampled_from(["s0", "init", "q 1", 'x"y', "a\\b"]),
                                          min_size=n, max_size=n)))
        name = draw(st.sampled_from(["G(Fa & Fb)", 'F"R1 to D1"', "aut"]))
    return Automaton(
        alphabet=ab,
        num_states=n,
        initial=initial,
        edges=edges,
        num_sets=k,
        state_marks=state_marks,
        semantics=semantics,
        state_names=state_names,
        name=name,
    )


def made_deterministic(aut: Automaton) -> Automaton:
    """``aut`` with each state's edges cut down to the letters no earlier edge took."""
    sigma = aut.alphabet
    edges = []
    seen = [sigma.false] * aut.num_states
    for e in aut.edges:
        label = sigma.diff(e.label, seen[e.src])
        if not sigma.is_false(label):
            seen[e.src] = sigma.disj(seen[e.src], label)
            edges.append(e._replace(label=label))
    return aut.replace(edges=tuple(edges))
