"""Allocators behind one interface (:class:`Allocator`): reputation by expected
completion and the paper's own rule, the methods the paper compares with (§4), and
baselines: the beta reputation system, an oracle, a greedy control, an optimum."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import Any

from ltlkit.errors import LtlkitError
from reputation.allocators.auction import AuctionAllocator, auction_winners
from reputation.allocators.base import Allocator, Assignment, Plan, Problem, Robot, Task
from reputation.allocators.by_reputation import PaperReputationAllocator
from reputation.allocators.coalition import can_move, minimal_coalition
from reputation.allocators.expected import (
    BetaAllocator,
    ExpectedCompletionAllocator,
    OracleAllocator,
    ReputationAllocator,
)
from reputation.allocators.greedy import GreedyAllocator
from reputation.allocators.optimal import OptimalAllocator
from reputation.allocators.schedule import Schedule
from reputation.allocators.sequence import SequenceAllocator, SimultaneousAllocator, sequence_robot
from reputation.allocators.tail import (
    ClairvoyantAllocator,
    TailAllocator,
    TailRuleAllocator,
    ThompsonAllocator,
)
from reputation.allocators.uniform import RandomAllocator
from reputation.state import ReputationState

__all__ = [
    "Allocator",
    "Assignment",
    "Plan",
    "Problem",
    "Robot",
    "Task",
    "Schedule",
    "ReputationAllocator",
    "PaperReputationAllocator",
    "ExpectedCompletionAllocator",
    "BetaAllocator",
    "OracleAllocator",
    "TailAllocator",
    "TailRuleAllocator",
    "ThompsonAllocator",
    "ClairvoyantAllocator",
    "GreedyAllocator",
    "SequenceAllocator",
    "SimultaneousAllocator",
    "RandomAllocator",
    "AuctionAllocator",
    "OptimalAllocator",
    "METHODS",
    "make_allocator",
    "allocate",
    "auction_winners",
    "sequence_robot",
    "minimal_coalition",
    "can_move",
]

#: Method name → a factory taking the method's options (``interval`` for sequence,
#: ``reallocation_delay`` for the expected-completion methods).
METHODS: Mapping[str, Callable[..., Allocator]] = MappingProxyType(
    {
        "reputation": lambda reallocation_delay=None, **_: ReputationAllocator(reallocation_delay),
        "reputation-paper": lambda **_: PaperReputationAllocator(),
        "beta": lambda reallocation_delay=None, **_: BetaAllocator(reallocation_delay),
        "oracle": lambda reallocation_delay=None, **_: OracleAllocator(reallocation_delay),
        "thompson": lambda reallocation_delay=None, **_: ThompsonAllocator(reallocation_delay),
        "tail": lambda reallocation_delay=None, **_: TailRuleAllocator(reallocation_delay),
        "clairvoyant": lambda reallocation_delay=None, **_: ClairvoyantAllocator(
            reallocation_delay
        ),
        "greedy": lambda **_: GreedyAllocator(),
        "sequence": lambda interval=30.0, **_: SequenceAllocator(interval=interval),
        "simultaneous": lambda **_: SimultaneousAllocator(),
        "random": lambda **_: RandomAllocator(),
        "auction": lambda bids=None, bid=None, **_: AuctionAllocator(bids=bids, bid=bid),
        "optimal": lambda **_: OptimalAllocator(),
    }
)


def make_allocator(method: str, **options: Any) -> Allocator:
    """The allocator named ``method`` (one of :data:`METHODS`)."""
    try:
        factory = METHODS[method]
    except KeyError:
        raise LtlkitError(
            f"unknown allocation method '{method}'; choose one of {', '.join(METHODS)}"
        ) from None
    return factory(**options)


def allocate(
    problem: Problem,
    method: str,
    state: ReputationState | None = None,
    *,
    seed: int | None = None,
    **options: Any,
) -> Plan:
    """Allocate ``problem`` with the method named ``method``."""
    return make_allocator(method, **options).allocate(problem, state, seed=seed)
