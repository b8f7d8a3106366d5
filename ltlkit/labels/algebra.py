"""The label algebra's interface, and the choice of backend for a propositional alphabet.

A *label* stands for a set of letters; a letter is an ``int`` (a valuation of the
atoms, bit ``i`` for atom ``i``, or the index of an event).  Labels are hashable and
canonical (equal sets, equal labels) and are combined only through a
:class:`LabelAlgebra`.  Three implementations (docs/translator.md, "Labels"):

* :class:`~ltlkit.labels.tables.TruthTables` — truth tables of ``2**k`` bits (``int``);
* :class:`~ltlkit.labels.tables.EventSets` — sets of ``k`` events (``int``, ``k`` bits);
* :class:`~ltlkit.labels.bdd.BddAlgebra` — nodes of one reduced ordered BDD
  (:class:`~ltlkit.labels.bdd.BddLabel`), for many atoms.

Algorithms never iterate over every letter of a propositional alphabet (there may be
``2**500``): they pick a letter of a label (:meth:`LabelAlgebra.pick`), test one
(:meth:`LabelAlgebra.contains`) or split labels by what they lead to.
"""

from __future__ import annotations

from collections.abc import Hashable, Iterable, Iterator, Sequence
from functools import cache
from typing import TYPE_CHECKING, Any, Protocol, TypeAlias, TypeVar

from ltlkit.errors import LimitError
from ltlkit.labels.bitset import Cube
from ltlkit.labels.tables import TruthTables

if TYPE_CHECKING:
    from ltlkit.labels.bdd import BddLabel

__all__ = [
    "Label",
    "LabelAlgebra",
    "TABLE_ATOMS",
    "MAX_TABLE_ATOMS",
    "propositional_algebra",
]

#: Above this many atoms a propositional alphabet's labels are BDDs rather than truth
#: tables (``bench/translate.py --section labels`` measures both; see docs/translator.md).
TABLE_ATOMS = 14

#: Largest alphabet whose labels may be forced to be truth tables (2**k bits each).
MAX_TABLE_ATOMS = 20

#: An edge label: an ``int`` bitset (truth table or event set) or a BDD node.
Label: TypeAlias = "int | BddLabel"

L = TypeVar("L", bound=Hashable)


class LabelAlgebra(Protocol[L]):
    """Boolean operations on the labels of one alphabet of ``k`` atoms or events."""

    @property
    def true(self) -> L:
        """Every letter."""
        ...

    @property
    def false(self) -> L:
        """No letter."""
        ...

    @property
    def atoms(self) -> Sequence[L]:
        """The label of atom (or event) ``i``, for each ``i``."""
        ...

    def conj(self, a: L, b: L, /) -> L:
        """``a ∧ b``."""
        ...

    def disj(self, a: L, b: L, /) -> L:
        """``a ∨ b``."""
        ...

    def xor(self, a: L, b: L, /) -> L:
        """``a ⊕ b``."""
        ...

    def diff(self, a: L, b: L, /) -> L:
        """``a ∧ ¬b``."""
        ...

    def negate(self, a: L, /) -> L:
        """The complement."""
        ...

    def implies(self, a: L, b: L, /) -> bool:
        """Every letter of ``a`` is in ``b``."""
        ...

    def overlaps(self, a: L, b: L, /) -> bool:
        """``a`` and ``b`` share a letter."""
        ...

    def is_false(self, a: L, /) -> bool:
        """Is the label empty?"""
        ...

    def is_label(self, value: object, /) -> bool:
        """Is ``value`` a label of this algebra (possibly empty)?"""
        ...

    def is_edge_label(self, value: object, /) -> bool:
        """Is ``value`` a non-empty label of this algebra?"""
        ...

    def conj_all(self, labels: Iterable[L], /) -> L:
        """The conjunction (``true`` for none)."""
        ...

    def disj_all(self, labels: Iterable[L], /) -> L:
        """The disjunction (``false`` for none)."""
        ...

    def contains(self, label: L, letter: int, /) -> bool:
        """Does ``label`` hold ``letter``?"""
        ...

    def pick(self, label: L, /) -> int:
        """The least letter of a non-empty label (the same in every backend)."""
        ...

    def letters_of(self, label: L, /) -> Iterator[int]:
        """Every letter of the label, least first."""
        ...

    def count(self, label: L, /) -> int:
        """How many letters the label holds."""
        ...

    def cubes(self, label: L, /) -> list[Cube]:
        """A small sum of products equal to the label (the same in every backend)."""
        ...


def propositional_algebra(k: int, symbolic: bool | None = None) -> LabelAlgebra[Any]:
    """The algebra of a propositional alphabet of ``k`` atoms: truth tables up to
    :data:`TABLE_ATOMS` atoms and BDDs above, or as ``symbolic`` says.

    ``dd`` is imported only for BDDs (the start-up of ``ltlkit translate a`` does not load it).
    """
    if symbolic is None:
        symbolic = k > TABLE_ATOMS
    if symbolic:
        from ltlkit.labels.bdd import BddAlgebra

        return BddAlgebra(k)
    if k > MAX_TABLE_ATOMS:
        raise LimitError(
            f"{k} atomic propositions is more than the {MAX_TABLE_ATOMS} "
            "whose labels can be truth tables; let them be BDDs"
        )
    return _truth_tables(k)


@cache
def _truth_tables(k: int) -> TruthTables:
    """One :class:`TruthTables` per number of atoms for the process: its operations are
    pure, and the covers it keeps (printed for every edge) then serve every alphabet
    of ``k`` atoms."""
    return TruthTables(k)
