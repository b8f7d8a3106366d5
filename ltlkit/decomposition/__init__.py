"""Task decomposition: the four conditions, the checker, its report, repair, highlighting.

See ``docs/decomposition.md`` for the definitions and the two readings of the
projections.  This package only re-exports; each job lives in its module.
"""

from ltlkit.decomposition.checker import check, decompose, validate_task
from ltlkit.decomposition.conditions import Condition
from ltlkit.decomposition.highlight import Highlight, path_of, witness_highlights
from ltlkit.decomposition.repair import RepairProposal, propose_repair
from ltlkit.decomposition.verdict import PROJECTIONS, DecompositionReport, Projection, Subtask
from ltlkit.decomposition.witnesses import (
    ChoiceWitness,
    InterleavingWitness,
    LocalDeterminismWitness,
    MarkingWitness,
    OrderWitness,
    Witness,
)

__all__ = [
    "PROJECTIONS",
    "ChoiceWitness",
    "Condition",
    "DecompositionReport",
    "Highlight",
    "InterleavingWitness",
    "LocalDeterminismWitness",
    "MarkingWitness",
    "OrderWitness",
    "Projection",
    "RepairProposal",
    "Subtask",
    "Witness",
    "check",
    "decompose",
    "path_of",
    "propose_repair",
    "validate_task",
    "witness_highlights",
]
