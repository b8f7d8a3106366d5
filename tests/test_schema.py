"""One schema checker for every TOML table: the same rules and messages everywhere."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ltlkit.errors import SpecError
from ltlkit.spec.schema import (
    check_bool,
    check_choice,
    check_integer,
    check_keys,
    check_number,
    plain_error,
)
from reputation.params import ReputationParams
from sim.settings import SimSettings


@given(st.floats(allow_nan=True, allow_infinity=True), st.floats(-10, 10), st.floats(0, 10))
def test_check_number_accepts_exactly_the_finite_values_in_range(
    x: float, low: float, width: float
) -> None:
    high = low + width
    ok = math.isfinite(x) and low <= x <= high
    try:
        assert check_number(x, "k", plain_error, low=low, high=high) == x
        assert ok
    except SpecError as exc:
        assert not ok and exc.key == "k" and "'k' must be" in exc.message


def test_open_bounds_and_types() -> None:
    with pytest.raises(SpecError, match="greater than 0"):
        check_number(0, "k", plain_error, low=0, low_open=True)
    with pytest.raises(SpecError, match="less than 1"):
        check_number(1, "k", plain_error, high=1, high_open=True)
    with pytest.raises(SpecError, match="must be a number, not a boolean"):
        check_number(True, "k", plain_error)
    with pytest.raises(SpecError, match="must be an integer, not the number 1.5"):
        check_integer(1.5, "k", plain_error)
    with pytest.raises(SpecError, match="at least 2, not 1"):
        check_integer(1, "k", plain_error, low=2)
    with pytest.raises(SpecError, match="one of 'a', 'b', not the string 'c'"):
        check_choice("c", "k", ("a", "b"), plain_error)
    with pytest.raises(SpecError, match="true or false"):
        check_bool(1, "k", plain_error)
    with pytest.raises(SpecError, match="did you mean 'speed'") as info:
        check_keys({"sped": 1}, ["speed"], "robots[0]", plain_error)
    assert info.value.key == "robots[0].sped"


def test_simulation_and_reputation_tables_speak_the_same_way() -> None:
    with pytest.raises(SpecError) as sim:
        SimSettings.from_mapping({"dt": -1})
    with pytest.raises(SpecError) as rep:
        ReputationParams.from_mapping({"alpha": -1})
    assert sim.value.message == "'simulation.dt' must be at least 0.001, not -1"
    assert rep.value.message.startswith("'alpha' (") and rep.value.message.endswith(
        "must be at least 0, not -1"
    )
    assert rep.value.key == "reputation.alpha" and sim.value.key == "simulation.dt"
