"""ReputationParams: Table 2 / docs/reputation.md defaults, validation naming the parameter,
Table 1 presets."""

from __future__ import annotations

import dataclasses
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlkit.errors import SpecError
from ltlkit.spec import parse_mission
from reputation.fleet import params_from_mission
from reputation.params import _RANGES, GROUP_TYPES, ReputationParams


def test_defaults_are_table_2_and_design():
    p = ReputationParams()
    assert (p.alpha, p.beta, p.theta) == pytest.approx((1 / 3, 1 / 3, 1 / 3))
    assert (p.m0, p.m1) == (0.6, 0.5)
    assert (p.k0, p.k, p.k3) == (1.0, 0.2, 0.5)
    assert p.rho == 0.0 and p.newcomer_tau == 0.65
    assert (p.drm_success, p.drm_failure) == (0.01, 0.05)


def test_params_are_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        ReputationParams().k = 0.3  # type: ignore[misc]


def _outside(name: str) -> st.SearchStrategy[float]:
    low, high, low_open, _, _ = _RANGES[name]
    options = []
    if low is not None:
        below = st.floats(
            max_value=low, exclude_max=not low_open, allow_nan=False, allow_infinity=False
        )
        options.append(below.filter(lambda x, lo=low: x < lo or (low_open and x == lo)))
    if high is not None:
        above = st.floats(min_value=high, exclude_min=True, allow_nan=False, allow_infinity=False)
        options.append(above)
    options.append(st.sampled_from([math.nan, math.inf]))
    return st.one_of(options)


@settings(max_examples=60)
@given(st.sampled_from(sorted(_RANGES)).flatmap(lambda n: st.tuples(st.just(n), _outside(n))))
def test_out_of_range_value_names_the_parameter(case):
    name, value = case
    with pytest.raises(SpecError) as info:
        ReputationParams(**{name: value})
    assert info.value.key == name
    assert name in str(info.value)


@settings(max_examples=40)
@given(st.floats(0, 1), st.floats(0, 1), st.floats(0, 1))
def test_weights_must_sum_to_one(a, b, c):
    if abs(a + b + c - 1) <= 1e-6:
        ReputationParams(alpha=a, beta=b, theta=c)
    else:
        with pytest.raises(SpecError, match="alpha \\+ beta \\+ theta"):
            ReputationParams(alpha=a, beta=b, theta=c)


def test_wrong_type_is_an_error():
    with pytest.raises(SpecError) as info:
        ReputationParams(k="fast")  # type: ignore[arg-type]
    assert info.value.key == "k"


def test_table_1_has_eight_types_in_order_of_trust():
    assert list(GROUP_TYPES) == [
        "loyalty",
        "honesty",
        "improvement",
        "randomization",
        "concealment",
        "tricky",
        "corruption",
        "deceivement",
    ]
    groups = list(GROUP_TYPES.values())
    for g in groups:
        assert 0 <= g.m0[0] <= g.m0[1] <= 1 and 0 <= g.m1[0] <= g.m1[1] <= 1
    # from loyalty to deceivement m0 falls and m1 rises
    assert [g.m0_mid for g in groups] == sorted((g.m0_mid for g in groups), reverse=True)
    assert [g.m1_mid for g in groups] == sorted(g.m1_mid for g in groups)


@pytest.mark.parametrize("name", list(GROUP_TYPES))
def test_preset_takes_the_middle_of_the_ranges(name):
    p = ReputationParams.for_group_type(name)
    g = GROUP_TYPES[name]
    assert g.m0[0] <= p.m0 <= g.m0[1] and g.m1[0] <= p.m1 <= g.m1[1]
    assert ReputationParams.for_group_type(name, m0=0.3).m0 == 0.3


def test_table_2_is_the_middle_of_randomization():
    p = ReputationParams.for_group_type("Randomization")
    assert (p.m0, p.m1) == pytest.approx((ReputationParams().m0, ReputationParams().m1))


def test_unknown_group_type():
    with pytest.raises(SpecError, match="unknown group type"):
        ReputationParams.for_group_type("friendly")


def test_mapping_round_trip_and_unknown_key():
    p = ReputationParams(k=0.3, alpha=0.5, beta=0.25, theta=0.25)
    assert ReputationParams.from_mapping(p.to_mapping()) == p
    with pytest.raises(SpecError) as info:
        ReputationParams.from_mapping({"kk": 0.1})
    assert info.value.key == "reputation.kk" and "did you mean 'k'" in str(info.value)


def test_spec_errors_carry_the_line():
    text = 'name = "m"\n[reputation]\nalpha = 0.2\nk3 = 2.0\n[[robots]]\nname = "R1"\nthrust = 1\n'
    mission = parse_mission(text, file="m.toml")
    with pytest.raises(SpecError) as info:
        params_from_mission(mission)
    assert (info.value.file, info.value.line, info.value.key) == ("m.toml", 4, "reputation.k3")
    mission = parse_mission(text.replace("k3 = 2.0", 'group_type = "honesty"'), file="m.toml")
    with pytest.raises(SpecError) as info:  # alpha 0.2 + 1/3 + 1/3 != 1
        params_from_mission(mission)
    assert info.value.line == 3


@pytest.mark.parametrize("value", ["literal", "Paper", 3, True])
def test_dynamics_must_be_calibrated_or_paper(value):
    text = f'name = "m"\n[reputation]\ndynamics = {value!r}\n[[robots]]\nname = "R1"\nthrust = 1\n'
    text = text.replace("True", "true").replace("'", '"')
    mission = parse_mission(text, file="m.toml")
    with pytest.raises(SpecError) as info:
        params_from_mission(mission)
    err = info.value
    assert (err.file, err.line, err.key) == ("m.toml", 3, "reputation.dynamics")
    assert "'calibrated'" in err.message and "'paper'" in err.message


def test_dynamics_round_trips_and_the_new_ranges_hold():
    p = ReputationParams(dynamics="paper", w0=2.0, forgetting=0.9)
    assert ReputationParams.from_mapping(p.to_mapping()) == p and not p.calibrated
    for key, bad in (("w0", 0.0), ("forgetting", 0.0), ("forgetting", 1.5)):
        with pytest.raises(SpecError) as info:
            ReputationParams(**{key: bad})
        assert info.value.key == key
