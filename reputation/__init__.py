"""reputation: the seed paper's reputation mechanism (§3.2) and the allocators it is
compared with (§4): parameters, state, observe, queries, allocators, ledger
(``docs/reputation.md``)."""

from reputation.allocators import (
    METHODS,
    Allocator,
    Assignment,
    AuctionAllocator,
    BetaAllocator,
    GreedyAllocator,
    OptimalAllocator,
    OracleAllocator,
    PaperReputationAllocator,
    Plan,
    Problem,
    RandomAllocator,
    ReputationAllocator,
    Robot,
    SequenceAllocator,
    SimultaneousAllocator,
    Task,
    allocate,
    make_allocator,
    minimal_coalition,
)
from reputation.calibration import (
    attenuation_curve,
    decay_factor,
    group_calibration,
    time_calibration,
)
from reputation.fleet import (
    join_state,
    merge_state,
    params_from_mission,
    problem_from_mission,
    state_from_mission,
)
from reputation.ledger import Ledger, LedgerError, LedgerRound, OutcomeRecord, default_ledger_path
from reputation.observers import collaboration_outcomes, observers
from reputation.params import DYNAMICS, GROUP_TYPES, GroupType, ReputationParams
from reputation.periodic import overdue, reallocate
from reputation.queries import direct, gamma, group, individual, overall, overall_row, tau
from reputation.ranking import Ranking, learned_ranking, spearman, standing
from reputation.state import ReputationState
from reputation.update import Outcome, observe, observe_round

__all__ = [
    "METHODS",
    "Allocator",
    "Assignment",
    "AuctionAllocator",
    "BetaAllocator",
    "GreedyAllocator",
    "OracleAllocator",
    "PaperReputationAllocator",
    "OptimalAllocator",
    "Plan",
    "Problem",
    "RandomAllocator",
    "ReputationAllocator",
    "Robot",
    "SequenceAllocator",
    "SimultaneousAllocator",
    "Task",
    "allocate",
    "make_allocator",
    "minimal_coalition",
    "attenuation_curve",
    "decay_factor",
    "group_calibration",
    "time_calibration",
    "join_state",
    "merge_state",
    "params_from_mission",
    "problem_from_mission",
    "state_from_mission",
    "Ledger",
    "LedgerError",
    "LedgerRound",
    "OutcomeRecord",
    "default_ledger_path",
    "DYNAMICS",
    "GROUP_TYPES",
    "GroupType",
    "ReputationParams",
    "overdue",
    "reallocate",
    "direct",
    "gamma",
    "group",
    "individual",
    "overall",
    "overall_row",
    "tau",
    "ReputationState",
    "Ranking",
    "learned_ranking",
    "spearman",
    "standing",
    "Outcome",
    "collaboration_outcomes",
    "observers",
    "observe",
    "observe_round",
]
