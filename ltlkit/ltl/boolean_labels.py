"""The label of a Boolean formula: the set of letters where it holds, in a label algebra."""

from __future__ import annotations

from collections.abc import Callable, Hashable
from dataclasses import dataclass, field
from typing import Generic, TypeVar

from ltlkit.labels.algebra import LabelAlgebra
from ltlkit.ltl.formula import Formula, Op

__all__ = ["BooleanLabels"]

L = TypeVar("L", bound=Hashable)


@dataclass
class BooleanLabels(Generic[L]):
    """The labels of Boolean formulas in ``algebra``, where ``atom(name)`` is the label of
    an atomic proposition (or event); each formula's label is kept, since the translator
    asks for the same subformulas' labels again and again.

    >>> from ltlkit.labels.tables import TruthTables
    >>> from ltlkit.ltl.formula import Or, ap
    >>> tables = TruthTables(2)
    >>> labels = BooleanLabels(tables, {"a": tables.atoms[0], "b": tables.atoms[1]}.__getitem__)
    >>> bin(labels(Or(ap("a"), ap("b"))))
    '0b1110'
    """

    algebra: LabelAlgebra[L]
    atom: Callable[[str], L]
    known: dict[Formula, L] = field(default_factory=dict)

    def __call__(self, f: Formula) -> L:
        """The label of the Boolean formula ``f``."""
        found = self.known.get(f)
        if found is None:
            found = self.known[f] = self._label(f)
        return found

    def _label(self, f: Formula) -> L:
        if not f.is_boolean:
            raise ValueError(f"{f} is not a Boolean formula")
        algebra, op = self.algebra, f.op
        if op is Op.TRUE:
            return algebra.true
        if op is Op.FALSE:
            return algebra.false
        if op is Op.AP:
            assert f.name is not None
            return self.atom(f.name)
        args = [self(a) for a in f.args]
        if op is Op.NOT:
            return algebra.negate(args[0])
        if op is Op.AND:
            return algebra.conj_all(args)
        if op is Op.OR:
            return algebra.disj_all(args)
        a, b = args
        if op is Op.XOR:
            return algebra.xor(a, b)
        if op is Op.IMPLIES:
            return algebra.disj(algebra.negate(a), b)
        if op is Op.EQUIV:
            return algebra.negate(algebra.xor(a, b))
        raise AssertionError(op)
