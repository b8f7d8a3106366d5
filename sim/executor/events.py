"""The names of the events a run emits (seed §4.1, eq. 14; ``specs/box_pushing.toml``).

One naming for every mission, which is the box-pushing spec's where it applies:

================  ===========================================================
``h<k>``          robot k (1-based, spec order) receives an assignment from the
                  allocating robot (``h1`` … ``hn``)
``<team> to <b>`` the team has reached box b: every member stands at its place
                  behind the box (``R1 to D1``; a coalition's names are joined
                  in fleet order: ``R1R3 to D2``)
``<team> on <b>`` every member is in contact with box b and starts pushing
``<b> to 3``      box b's centre has entered area 3
``FWD``           tasks are forwarded: a robot asked for a box it cannot move
                  alone passes it on (delegation at planning time), or the
                  allocating robot withdraws the failed and overdue tasks and
                  allocates them again (one ``FWD`` for all the tasks forwarded
                  at that moment)
``r``             every task is settled and every robot is back home in area 1
================  ===========================================================
"""

from __future__ import annotations

from collections.abc import Sequence

__all__ = ["FORWARD", "RETURNED", "received", "team_label", "reached", "pushing", "delivered"]

FORWARD = "FWD"
RETURNED = "r"


def received(index: int) -> str:
    """``h<k>`` for the robot at 0-based fleet ``index``."""
    return f"h{index + 1}"


def team_label(names: Sequence[str]) -> str:
    """A team's name in events: its members' names joined (``R1R3``)."""
    return "".join(names)


def reached(team: str, box: str) -> str:
    return f"{team} to {box}"


def pushing(team: str, box: str) -> str:
    return f"{team} on {box}"


def delivered(box: str) -> str:
    return f"{box} to 3"
