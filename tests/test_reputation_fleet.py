"""From a mission to parameters, state and problem; a ledger state meeting a newer spec."""

from __future__ import annotations

import numpy as np
import pytest

from ltlkit.errors import LtlkitError
from ltlkit.spec import parse_mission
from reputation.fleet import merge_state, problem_from_mission, state_from_mission
from reputation.queries import overall
from reputation.update import Outcome, observe


def _spec(drm, names, group="G", extra=""):
    rows = ", ".join("[" + ", ".join(str(x) for x in row) + "]" for row in drm)
    robots = "".join(
        f'[[robots]]\nname = "{n}"\nthrust = 1\nreputation = 0.{k + 5}\ngroup = "{group}"\n'
        for k, n in enumerate(names)
    )
    return parse_mission(f"drm = [{rows}]\n{extra}{robots}")


def test_state_from_mission_uses_drm_reputations_and_groups():
    m = _spec([[1, 0.2], [0.3, 1]], ["R1", "R2"])
    s = state_from_mission(m)
    assert s.drm.tolist() == [[1, 0.2], [0.3, 1]] and s.omega.tolist() == [0.5, 0.6]
    assert s.units == ("G",) and s.psi[0, 0] == pytest.approx(0.25)  # mean of 0.2, 0.3


def test_merge_keeps_history_and_adds_newcomers_from_the_spec():
    old = observe(
        state_from_mission(_spec([[1, 0.2], [0.3, 1]], ["R1", "R2"])),
        Outcome("R1", "R2", True),
        5.0,
    )
    newer = _spec([[1, 0.2, 0.4], [0.3, 1, 0.5], [0.6, 0.7, 1]], ["R1", "R2", "R3"])
    m = merge_state(old, newer)
    assert m.robots == ("R1", "R2", "R3") and (m.rounds, m.clock) == (1, 5.0)
    assert m.drm[0, 1] == pytest.approx(0.21)  # the ledger's value, after the success
    assert m.drm[0, 2] == 0.4 and m.drm[2, 1] == 0.7  # newcomer pairs: the spec's
    assert m.omega[2] == 0.7 and np.isnan(m.last[0, 2]) and m.last[0, 1] == 5.0
    assert m.gamma[0, 1] == old.gamma[0, 1] and m.psi_time[0, 0] == old.psi_time[0, 0]
    assert 0 <= overall(m, "R1", "R3", 6.0) <= 1


def test_merge_refuses_a_changed_group():
    old = state_from_mission(_spec([[1, 0.2], [0.3, 1]], ["R1", "R2"]))
    with pytest.raises(LtlkitError, match="in group 'G' in the ledger"):
        merge_state(old, _spec([[1, 0.2], [0.3, 1]], ["R1", "R2"], group="H"))


def test_problem_shifts_windows_to_the_ledger_clock():
    m = _spec([[1]], ["R1"], extra="")
    text = 'drm = [[1]]\n[[robots]]\nname = "R1"\nthrust = 3\n'
    text += '[[boxes]]\nname = "B"\nneed = 1\nwindow = [5, 35]\n'
    problem = problem_from_mission(parse_mission(text), time=100.0)
    assert problem.tasks[0].window == (105.0, 135.0) and problem.robots[0].available == 100.0
    assert problem.tasks[0].distance == 1.0 and m.robots[0].name == "R1"
