"""Conjunctions over disjoint atoms: translated apart, composed as a product.

When the conjuncts of a formula fall into groups that share no atom, ``f = g_1 ∧ … ∧
g_k``, each group is translated over its own atoms and the automata are composed
by the synchronous product: a word satisfies ``f`` iff its projection on the atoms
of each ``g_i`` satisfies ``g_i``, and a label over the atoms of ``g_i`` read over
all the atoms is the same condition (a cylinder), so
``L(A_1 × … × A_k) = L(f)``.  Spot's translator splits conjunctions in the same way
(its ``ltl-split`` option).

The tableau of the whole formula prunes its edges pairwise, and with many atoms
(BDD labels) that is what costs: ``G(p0 -> F p1) & … & GF(p14 & p15)`` of 16 atoms
took 187 s and 893 MB for its 96 states (2026-12-23, ``bench/translate.py
--section atoms``).  Apart, each group has a few atoms (truth tables) and a few
states; the product is built once.

The product is folded one part at a time, each partial product over the atoms of
its parts so far (truth tables while they are few) and reduced (trimming and
bisimulation, :func:`~ltlkit.automata.reduce.reduce_automaton`; then the
simulations, :func:`~ltlkit.automata.cosimulation.iterated_simulations`, over truth
tables or up to :data:`SIMULATION_EDGES` edges of BDD labels: their worklist is
quadratic in the edges).  Parts with a non-accepting SCC go first: the states of
a product merge where one part waits in such an SCC (its marks do not matter
there), as ``(p8 U p9) & FG(p12 | p13)``'s four pairs make three, so those
products are reduced while they are small.  Skipping a reduction never changes the
language, only the size.  See ``docs/translator.md``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Literal

from ltlkit.automata.alphabet import Alphabet, Label, Propositional, bits
from ltlkit.automata.automaton import Automaton, new_edge
from ltlkit.automata.compose import product
from ltlkit.automata.cosimulation import iterated_simulations
from ltlkit.automata.reduce import reduce_automaton
from ltlkit.automata.trim import scc_info
from ltlkit.labels.algebra import TABLE_ATOMS
from ltlkit.ltl.formula import And, Formula, Op
from ltlkit.translation.degeneralize import smallest_degeneralization

__all__ = [
    "MIN_SPLIT_ATOMS",
    "SIMULATION_EDGES",
    "MAX_PRODUCT_DEGREE",
    "atom_groups",
    "lift",
    "compose_parts",
    "translate_split",
]

#: The translator splits a conjunction only over more atoms than truth tables take:
#: below, its tableau is fast and its automata are the ones the benches measured.
MIN_SPLIT_ATOMS = TABLE_ATOMS + 1

#: A partial product with BDD labels is reduced by simulation only up to this many edges.
SIMULATION_EDGES = 600

#: No split when a state of the product could have more edges than this (the product of
#: the parts' largest out-degrees): ``GFp0 & … & GFp29`` would have 2**30 edges on its one
#: state, where the tableau offers the ``G F`` one at a time (31 edges; see
#: docs/translator.md, "Many ``G F``").
MAX_PRODUCT_DEGREE = 4096


def atom_groups(f: Formula) -> list[Formula]:
    """The conjuncts of ``f`` grouped so that no two groups share an atom (each group
    their conjunction, in order of first appearance); ``[f]`` when there is one group."""
    if f.op != Op.AND:
        return [f]
    groups: list[tuple[set[str], list[Formula]]] = []
    for g in f.args:
        atoms = set(g.atoms())
        joined = [grp for grp in groups if grp[0] & atoms]
        if not joined:
            groups.append((atoms, [g]))
            continue
        first = joined[0]
        first[0].update(atoms)
        first[1].append(g)
        for other in joined[1:]:
            first[0].update(other[0])
            first[1].extend(other[1])
            groups.remove(other)
    if len(groups) <= 1 or any(not atoms for atoms, _ in groups):
        return [f]
    # Each group's conjuncts in the order of f.
    position = {g: i for i, g in enumerate(f.args)}
    return [And(*sorted(members, key=position.__getitem__)) for _, members in groups]


def lift(aut: Automaton, sigma: Alphabet) -> Automaton:
    """``aut`` (over a propositional alphabet whose atoms ``sigma`` has) over ``sigma``:
    each label the same condition on the atoms it names."""
    source = aut.alphabet
    if source == sigma:
        return aut.over(sigma)
    names = source.names
    memo: dict[Label, Label] = {}

    def moved(label: Label) -> Label:
        found = memo.get(label)
        if found is None:
            found = memo[label] = sigma.disj_all(
                sigma.cube([names[i] for i in bits(p)], [names[i] for i in bits(n)])
                for p, n in source.cubes(label)
            )
        return found

    edges = tuple(new_edge((e.src, moved(e.label), e.dst, e.marks)) for e in aut.edges)
    return aut.replace_unchecked(alphabet=sigma, edges=edges)


def _waits(aut: Automaton) -> bool:
    """Has ``aut`` a non-accepting SCC (where its marks do not matter)?"""
    _, accepting = scc_info(aut)
    return not all(accepting)


def _reduced(aut: Automaton) -> Automaton:
    aut = reduce_automaton(aut)
    if not aut.alphabet.symbolic or len(aut.edges) <= SIMULATION_EDGES:
        aut = iterated_simulations(aut)
    return aut


def compose_parts(
    parts: Sequence[Automaton], sigma: Propositional, *, max_states: int | None = None
) -> Automaton:
    """The reduced TGBA of the product of ``parts`` (automata over pairwise disjoint
    atoms, all of them atoms of ``sigma``), over ``sigma``."""
    order = sorted(range(len(parts)), key=lambda i: (not _waits(parts[i]), i))
    position = sigma.index
    acc = parts[order[0]]
    atoms = set(acc.alphabet.names)
    for i in order[1:]:
        part = parts[i]
        atoms |= set(part.alphabet.names)
        # Over sigma itself once past truth tables: a BDD label is moved only once.
        over = (
            sigma
            if len(atoms) > TABLE_ATOMS or len(atoms) == len(sigma.names)
            else Propositional(tuple(sorted(atoms, key=position.__getitem__)))
        )
        acc = _reduced(product(lift(acc, over), lift(part, over), max_states=max_states))
    return lift(acc, sigma)


def _reduce_ba(ba: Automaton) -> Automaton:
    ba = reduce_automaton(ba, keep_acceptance=True)
    if not ba.alphabet.symbolic or len(ba.edges) <= SIMULATION_EDGES:
        ba = iterated_simulations(ba, keep_acceptance=True)
    return ba


def translate_split(
    f: Formula,
    sigma: Propositional,
    kind: Literal["tgba", "ba"],
    translate_part: Callable[[Formula], Automaton],
    *,
    max_states: int | None = None,
) -> Automaton | None:
    """The automaton of the NNF formula ``f`` over ``sigma`` from its groups of disjoint
    atoms (:func:`atom_groups`), each translated by ``translate_part`` into a TGBA over
    its own atoms; ``None`` when ``f`` has one group, too few atoms
    (:data:`MIN_SPLIT_ATOMS`) or parts whose product could have too many edges on a
    state (:data:`MAX_PRODUCT_DEGREE`)."""
    if len(f.atoms()) < MIN_SPLIT_ATOMS:
        return None
    groups = atom_groups(f)
    if len(groups) == 1:
        return None
    parts = [translate_part(g) for g in groups]
    degree = 1
    for part in parts:
        degree *= max((len(row) for row in part.out), default=1)
        if degree > MAX_PRODUCT_DEGREE:
            return None
    tgba = compose_parts(parts, sigma, max_states=max_states)
    if kind == "tgba":
        return tgba
    return smallest_degeneralization(tgba, _reduce_ba)
