"""LTL → transition-based generalized Büchi automaton (TGBA) → state-based Büchi (BA).

The construction follows Gastin & Oddoux (*Fast LTL to Büchi automata
translation*, CAV 2001): each temporal subformula of the negation normal form is
a state of a very weak alternating automaton whose transitions are computed
symbolically; a TGBA state is a set of those states (a conjunction of
obligations) and its edges are products of their transitions.  Acceptance is on
transitions, one set per eventuality (``U``, ``F``, ``M``): an edge is in the set
of ``η`` when ``η`` is not among its targets or the edge fulfils ``η``.  Two
refinements keep automata small:

* ``G F p`` (``p`` Boolean) is one state-less obligation whose set is visited
  exactly when ``p`` holds (as in Couvreur's and Spot's translations), so
  ``GFa & GFb`` is a one-state TGBA;
* an edge is never kept on letters where another edge of the same state goes
  to fewer obligations with at least the same marks (Gastin & Oddoux's
  simplification, applied to labels rather than only to whole edges), which
  makes ``F a``'s waiting loop ``!a`` rather than ``true``.

The formula is rewritten first (:mod:`ltlkit.ltl.simplify`,
:mod:`ltlkit.translation.containment`), the TGBA reduced afterwards
(:mod:`ltlkit.automata.cosimulation`, :mod:`ltlkit.translation.postprocess`); see
``docs/translator.md``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Literal

from ltlkit.automata.alphabet import (
    Alphabet,
    Events,
    Label,
    Propositional,
    bits,
    label_of_formula,
)
from ltlkit.automata.automaton import Automaton, new_edge
from ltlkit.automata.cosimulation import iterated_simulations
from ltlkit.automata.emptiness import is_empty
from ltlkit.automata.reduce import reduce_automaton
from ltlkit.errors import LimitError
from ltlkit.ltl.formula import Formula
from ltlkit.ltl.nnf import nnf
from ltlkit.ltl.parser import parse
from ltlkit.ltl.printer import to_spot
from ltlkit.ltl.simplify import simplify
from ltlkit.ltl.syntactic_implication import Implication
from ltlkit.translation.alternating import (
    MAX_CROSSED_GF,
    Alternating,
    Trans,
    alone_conjunctions,
    closure,
    one_at_a_time,
    postponed,
    product_of,
    prune_alternating,
)
from ltlkit.translation.containment import (
    CHECK_MAX_STATES,
    Probe,
    simplify_by_containment,
)
from ltlkit.translation.postprocess import finish
from ltlkit.translation.split import translate_split

__all__ = [
    "translate",
    "translate_tgba",
    "unsatisfiable_over",
    "make_alphabet",
    "MAX_STATES",
    "EDGES_PER_STATE",
    "MAX_TGBA_SIMULATION_STATES",
]

#: Default bound on TGBA states before the translation gives up with a LimitError.
MAX_STATES = 50_000

#: Edges allowed per allowed state: the bound on edges (and so on time) is this times the
#: bound on states (200,000 edges by default, some 20 s of construction).
EDGES_PER_STATE = 4

#: One state's edges are pruned pairwise (quadratic): at most the edge bound over this
#: many (4,166 by default, some 15 s for that state).
STATE_SHARE = 48

#: A small ``max_states`` bounds the states, not the edges: never fewer edges than this.
MIN_EDGES = 48_000

#: The formula's TGBA is reduced by simulation up to this many states, the
#: post-processing's candidates up to ``MAX_SIMULATION_STATES`` (400): a 603-state
#: TGBA of a random formula gets 460 states in 4 s (docs/translator.md, step 4).
MAX_TGBA_SIMULATION_STATES = 1_000

def make_alphabet(
    formula: Formula,
    kind: Literal["propositional", "events"] = "propositional",
    events: Sequence[str] | None = None,
    symbolic_labels: bool | None = None,
) -> Alphabet:
    """The alphabet of ``formula``: its atoms, or ``events`` (which must contain them);
    ``symbolic_labels`` forces BDD labels (or truth tables) on a propositional one."""
    atoms = formula.atoms()
    if kind == "propositional":
        names = tuple(events) if events is not None else atoms
        missing = [a for a in atoms if a not in names]
        if missing:
            raise LimitError(f"atoms {missing} of the formula are not in the given propositions")
        return Propositional(names, symbolic_labels=symbolic_labels)
    names = tuple(events) if events is not None else atoms
    missing = [a for a in atoms if a not in names]
    if missing:
        raise LimitError(
            f"the formula names {', '.join(map(repr, missing))}, which "
            f"{'is' if len(missing) == 1 else 'are'} not among the events {list(names)}"
        )
    if not names:
        names = ("e",)  # a formula without atoms still needs one letter per step
    return Events(names)


class _TooManyEdges(Exception):
    """A state's edges would pass the edge budget of :func:`translate_tgba`."""


def _edges_of_state(builder: Alternating, state: int, budget: int) -> list[tuple[Label, int, int]]:
    """The TGBA edges ``(label, target set, fulfilled eventualities)`` of ``state`` (a
    bitset of the builder's states).

    Raises :class:`_TooManyEdges` as soon as more than ``budget`` are in the making
    (the pruning below is quadratic in them).

    The marks are not returned: they depend on every eventuality of the formula,
    and eventualities nested under ``X`` or inside another eventuality are only
    discovered when a later state is expanded.  :func:`translate_tgba` computes the
    marks once the whole automaton is built.  (Within this function the marks
    only decide between edges of the same state through bits of their targets,
    which are all known, so the partial view is exact there.)
    """
    sigma = builder.alphabet
    members = list(bits(state))
    waiting = postponed(builder, state)
    gf = list(bits(state & builder.gf_states))
    if len(gf) <= MAX_CROSSED_GF:
        gf = []
    trans: list[Trans] = [(sigma.true, 0, 0)]
    for i in members:
        if i in gf:
            continue
        own = ((sigma.true, 1 << i, 0),) if i in waiting else None
        step = product_of(sigma, trans, own or builder.delta(builder.states[i]))
        if len(step) > budget:
            raise _TooManyEdges
        trans = prune_alternating(sigma, step)
    if gf:
        fulfil = [(1 << i, label_of_formula(sigma, builder.states[i].args[0].args[0])) for i in gf]
        trans = prune_alternating(sigma, one_at_a_time(sigma, trans, fulfil))
    reduced = _reduced_targets(builder, trans)
    # Edges with the same target and marks are one; keep the union of what they fulfil.
    by_key: dict[tuple[int, int], tuple[Label, int]] = {}
    ev = builder.eventualities
    for c, t, f in trans:
        t = reduced.get(t, t)
        key = (t, ev & (~t | f))  # builder.marks(t, f)
        found = by_key.get(key)
        if found is None:
            by_key[key] = (c, f & ev)
        else:
            by_key[key] = (sigma.disj(found[0], c), found[1] | (f & ev))
    items = [(c, t, m, f) for (t, m), (c, f) in by_key.items()]
    if len(items) > budget:
        raise _TooManyEdges
    if len(items) == 1:  # no other edge to restrict it
        ((c, t, _, f),) = items
        return [(c, t, f)]
    # Restrict each edge to the letters where no better edge is kept: one towards
    # weaker obligations (implied by its own) that visits every set of an
    # eventuality the first one fulfils and the second still has pending.  Then,
    # for every word, the edges that fulfil all they can are kept or replaced by
    # better ones, which is what an accepting run needs (the argument of Gastin &
    # Oddoux's simplification, with implication in place of inclusion).  Only kept
    # edges restrict others, so no letter is lost; weak targets go first.
    among = 0
    for _, t, _, _ in items:
        among |= t
    # up[i]: the states item i's target implies, so "t_i implies t_j" is t_j & ~up[i] == 0.
    masks = builder.implied_masks(among)
    up = [closure(t, masks) for _, t, _, _ in items]
    weakness = [sum(1 for u in up if t & ~u == 0) for _, t, _, _ in items]
    order = sorted(
        range(len(items)),
        key=lambda i: (
            -weakness[i],
            items[i][1].bit_count(),
            -items[i][2].bit_count(),
            items[i][1:3],
        ),
    )
    out: list[tuple[Label, int, int]] = []
    kept_marks: list[int] = []
    for i in order:
        c, t, m, f = items[i]
        up_t = up[i]
        empty = False
        for (c2, t2, _), m2 in zip(out, kept_marks, strict=True):
            if f & t2 & ~m2 == 0 and t2 & ~up_t == 0 and sigma.overlaps(c, c2):
                c = sigma.diff(c, c2)
                if sigma.is_false(c):
                    empty = True
                    break
        if not empty:
            out.append((c, t, f))
            kept_marks.append(m)
    return out


def _reduced_targets(builder: Alternating, trans: list[Trans]) -> dict[int, int]:
    """The target sets of ``trans`` that lose an obligation implied by a smaller one of
    theirs (``a & b`` is ``a`` when ``a -> b``), each mapped to what is left; Spot's
    translator merges such states by their expansions (docs/translator.md)."""
    among = 0
    for _, t, _ in trans:
        if t & (t - 1):
            among |= t
    if not among:
        return {}
    masks = dict(builder.implied_masks(among))
    states = builder.states
    reduced: dict[int, int] = {}
    for _, t, _ in trans:
        if t & (t - 1) and t not in reduced:
            r = t
            for g in bits(t):
                bit = 1 << g
                implied_by = masks[bit] & r & ~bit
                if implied_by and any(_smaller(states, f, g) for f in bits(implied_by)):
                    r &= ~bit
            if r != t:
                reduced[t] = r
    return reduced


def _smaller(states: list[Formula], f: int, g: int) -> bool:
    """Is state ``f`` before state ``g`` in the order of size, then index?  Only a
    smaller obligation may stand for another: that every obligation of an accepting
    run holds is shown by induction on this order, in which subformulas come first
    (``F(b & F c)`` must not stand for ``F c``: the ``F c`` it leaves when fulfilled
    would be dropped again, and ``c`` never required; docs/translator.md)."""
    return (states[f].size, f) < (states[g].size, g)


def translate_tgba(
    formula: Formula,
    alphabet: Alphabet,
    *,
    max_states: int = MAX_STATES,
    names: bool = True,
    progress: Callable[[int], None] | None = None,
    implication: Implication | None = None,
) -> Automaton:
    """The TGBA of an NNF ``formula`` over ``alphabet``, before reduction (its states
    named by their obligations unless ``names`` is false; ``progress(1)`` after each
    state is expanded).  ``implication`` is a checker over ``alphabet`` to share
    with other translations (its memo serves them all)."""
    if implication is None:
        implication = Implication(alphabet.formula_labels)
    builder = Alternating(alphabet, implication=implication)
    # One initial state: the conjunction of obligations of the formula, or, for a
    # disjunction, the formula itself as a state (its transitions are δ(formula)).
    start = builder.bar(formula)
    builder.alone = alone_conjunctions(formula, initial=len(start) > 1)
    init = start[0] if len(start) == 1 else builder.bit(formula)
    number: dict[int, int] = {init: 0}
    order = [init]
    raw_edges: list[tuple[int, Label, int, int]] = []
    max_edges = max(EDGES_PER_STATE * max_states, MIN_EDGES)
    per_state = max_edges // STATE_SHARE
    k = 0
    while k < len(order):
        s = order[k]
        try:
            budget = min(per_state, max_edges - len(raw_edges))
            edges_of_s = _edges_of_state(builder, s, budget)
        except _TooManyEdges:
            raise LimitError(
                f"the automaton of {to_spot(formula)} has more edges than the {max_states} "
                f"states allowed bound ({max_edges} in all, {per_state} from one state); "
                "simplify the formula or raise the limit"
            ) from None
        if progress is not None:
            progress(1)
        for label, t, fulfilled in edges_of_s:
            if t not in number:
                if len(order) >= max_states:
                    raise LimitError(
                        f"the automaton of {to_spot(formula)} exceeds {max_states} states; "
                        "simplify the formula or raise the limit"
                    )
                number[t] = len(order)
                order.append(t)
            raw_edges.append((number[s], label, t, fulfilled))
        k += 1
    # Acceptance sets: one per eventuality, numbered in order of first appearance.
    ev_bits = list(bits(builder.eventualities))
    set_of = {b: i for i, b in enumerate(ev_bits)}
    edges = []
    renumbered: dict[int, int] = {}  # the marks of the builder's states, as sets
    for src, label, targets, fulfilled in raw_edges:
        marks = builder.marks(targets, fulfilled)
        m = renumbered.get(marks)
        if m is None:
            m = 0
            for b in bits(marks):
                m |= 1 << set_of[b]
            renumbered[marks] = m
        edges.append(new_edge((src, label, number[targets], m)))
    return Automaton(
        alphabet=alphabet,
        num_states=len(order),
        initial=(0,),
        edges=tuple(edges),
        num_sets=len(ev_bits),
        state_names=tuple(builder.name(s) for s in order) if names else None,
        name=to_spot(formula),
    )


def unsatisfiable_over(
    sigma: Alphabet, implication: Implication | None = None, probe: Probe | None = None
) -> Callable[[Formula], bool]:
    """A test of unsatisfiability of NNF formulas over ``sigma`` by the translator's
    own automata (False when the automaton grows beyond
    :data:`~ltlkit.translation.containment.CHECK_MAX_STATES`), after the words of
    ``probe`` (a new :class:`~ltlkit.translation.containment.Probe` when not given),
    sharing the translator's ``implication`` checker when given."""
    models = Probe(sigma) if probe is None else probe

    def empty(g: Formula) -> bool:
        if models(g):
            return False  # a model: no automaton needed
        try:
            aut = translate_tgba(
                simplify(g),
                sigma,
                max_states=CHECK_MAX_STATES,
                names=False,
                implication=implication,
            )
        except LimitError:
            return False
        return is_empty(aut)

    return empty


def translate(
    formula: Formula | str,
    *,
    alphabet: Literal["propositional", "events"] = "propositional",
    kind: Literal["tgba", "ba"] = "tgba",
    events: Sequence[str] | None = None,
    simplify_formula: bool = True,
    max_states: int = MAX_STATES,
    symbolic_labels: bool | None = None,
    progress: Callable[[int], None] | None = None,
) -> Automaton:
    """Translate an LTL formula into a reduced TGBA or state-based BA.

    Parameters
    ----------
    formula:
        A :class:`Formula` or its text.
    alphabet:
        ``"propositional"`` (letters are valuations of the atoms) or ``"events"``
        (exactly one event per step).
    kind:
        ``"tgba"`` (transition-based generalized Büchi) or ``"ba"`` (state-based Büchi).
    events:
        The alphabet's names (a superset of the formula's atoms); by default the atoms.
    simplify_formula:
        Rewrite the formula with :func:`ltlkit.ltl.simplify.simplify` first.
    max_states:
        Give up with :class:`~ltlkit.errors.LimitError` beyond this many TGBA states.
    symbolic_labels:
        Propositional labels as BDDs (``True``) or truth tables (``False``); by default
        BDDs above :data:`~ltlkit.labels.algebra.TABLE_ATOMS` atoms.
    progress:
        Called with ``1`` for every TGBA state of the formula expanded (the command
        line draws it against ``max_states`` on a terminal).

    Examples
    --------
    >>> aut = translate("GFa & GFb")
    >>> aut.num_states, aut.num_sets
    (1, 2)
    >>> translate("GFa & GFb", kind="ba").num_states
    3
    """
    f = parse(formula) if isinstance(formula, str) else formula
    sigma = make_alphabet(f, alphabet, events, symbolic_labels)
    # One implication checker for every translation over sigma below.
    implication = Implication(sigma.formula_labels)
    try:
        g = nnf(f)
        if isinstance(sigma, Propositional):
            # Conjuncts over disjoint atoms, many of them: apart, then their product.
            split = translate_split(
                g,
                sigma,
                kind,
                lambda part: translate(
                    part,
                    simplify_formula=simplify_formula,
                    max_states=max_states,
                    progress=progress,
                ),
                max_states=max_states,
            )
            if split is not None:
                return split.replace_unchecked(name=to_spot(f))
        if simplify_formula:
            probe = Probe(sigma)
            empty = unsatisfiable_over(sigma, implication, probe)
            g = simplify(simplify_by_containment(simplify(g), empty, probe))
        tgba = reduce_automaton(
            translate_tgba(
                g, sigma, max_states=max_states, progress=progress, implication=implication
            )
        )
        tgba = iterated_simulations(tgba, max_states=MAX_TGBA_SIMULATION_STATES)

        def tgba_of(h: Formula) -> Automaton:  # built only if postprocess needs it
            return reduce_automaton(translate_tgba(
                simplify(h) if simplify_formula else h,
                sigma, max_states=max_states, names=False, implication=implication,
            ))

        return finish(g, tgba, kind, tgba_of, max_states).replace_unchecked(name=to_spot(f))
    except RecursionError:
        raise LimitError(
            f"the formula is nested too deeply to translate ({f.size} nodes); "
            "flatten it or split it into several formulas"
        ) from None
