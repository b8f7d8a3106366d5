"""Robots collide and wait or yield, never pass through one another (docs/navigation.md,
"Right of way"): the closest approach of two discs on a head-on and a crossing case."""

from __future__ import annotations

import itertools
import math

import pytest

from ltlkit.spec import parse_mission
from sim.navigation.cli import run_mission
from sim.navigation.settings import NavSettings
from sim.navigation.traffic import CRAWL
from tests.test_navigation import CROSSING

#: m two discs may overlap: about one step at the speed at which robots in contact may
#: still close in (on 2026-12-23: +6 mm head-on, -20 mm crossing; -54 mm head-on before
#: the brake of sim/navigation/traffic.py)
BOUND = 0.03

HEAD_ON = """
name = "head-on"
[[robots]]
name = "R1"
start = "w"
speed = 1.4
task = "F east"
[[robots]]
name = "R2"
start = "e"
speed = 1.4
task = "F west"
[workspace]
[[workspace.regions]]
name = "w"
position = [-3.0, 0.0]
atoms = ["west"]
[[workspace.regions]]
name = "m"
position = [0.0, 0.0]
[[workspace.regions]]
name = "e"
position = [3.0, 0.0]
atoms = ["east"]
[[workspace.edges]]
between = ["w", "m"]
[[workspace.edges]]
between = ["m", "e"]
"""


@pytest.mark.parametrize("text", [HEAD_ON, CROSSING], ids=["head-on", "crossing"])
def test_the_closest_approach_of_two_discs_stays_within_the_bound(text: str) -> None:
    _, result = run_mission(parse_mission(text), frame_interval=0.05)
    assert result.completed and result.accepted, result.reason
    assert result.contacts > 0 or result.min_gap < 0.1  # they did meet
    assert CRAWL * NavSettings().dt < BOUND
    assert result.min_gap > -BOUND, result.min_gap
    for frame in result.frames:
        for a, b in itertools.combinations(frame.positions, 2):
            assert math.dist(a, b) > 2 * result.radius - BOUND, frame.time
