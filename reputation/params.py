"""The parameters of the reputation mechanism (§3.2), validated and immutable.

Defaults are Table 2 of the seed (α = β = θ = 1/3, m0 = 0.6, m1 = 0.5) and, where
the paper gives no number, the values that ``docs/reputation.md`` fixes (k0 = 1, k = 0.2,
k3 = 0.5: the "natural attenuation curve" of Characteristic 2; ρ = 0; newcomer
τ = 0.65; DRM steps +0.01 / −0.05 of §4.1).  The reward and penalty coefficients
k1, k2, r⁺, r⁻ and the period T of eq. 11 are not given by the paper: they are
chosen once here (k1 = k2 = 1, r⁺ = r⁻ = 1, T = 30 s, the window of Table 2) and
never tuned.  Times are in seconds, so k is in 1/s.

``dynamics`` chooses how eqs. 8 and 11 are read (``docs/reputation.md``):
``"calibrated"`` (the default: γ is the freshness of a pair's information, outcomes
move the DRM, Ω is a confidence-weighted mean with the prior's weight ``w0``) or
``"paper"`` (the literal reading, whose products collapse every reputation towards 0).
``forgetting`` is the factor λ per second of age of the beta baseline's evidence
(Jøsang & Ismail 2002; chosen once: 0.999, a half-life of about 11.5 minutes, the
length of a seven-robot mission).

Table 1's eight group types are :data:`GROUP_TYPES`, each with its m0/m1 ranges;
``ReputationParams.for_group_type("honesty")`` takes the middle of the ranges.
(Table 2's m0 = 0.6, m1 = 0.5 is the middle of "randomization".)
"""

from __future__ import annotations

import dataclasses
import difflib
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

from ltlkit.errors import LtlkitError, SpecError
from ltlkit.spec.schema import check_choice, check_number, plain_error

__all__ = ["ReputationParams", "GroupType", "GROUP_TYPES", "SUM_TOLERANCE", "DYNAMICS"]

#: The two readings of eqs. 8 and 11 (``[reputation] dynamics``); the first is the default.
DYNAMICS = ("calibrated", "paper")

#: How far α + β + θ may be from 1 (eq. 6) before it is an error.
SUM_TOLERANCE = 1e-6


@dataclass(frozen=True)
class GroupType:
    """One column of Table 1: a group type and its ranges of m0 and m1 (eq. 13)."""

    name: str
    m0: tuple[float, float]
    m1: tuple[float, float]

    @property
    def m0_mid(self) -> float:
        return (self.m0[0] + self.m0[1]) / 2

    @property
    def m1_mid(self) -> float:
        return (self.m1[0] + self.m1[1]) / 2


#: Table 1, "typical group parameters", from the most to the least trustworthy.
#: (The paper spells the last one "Deceivment".)
GROUP_TYPES: Mapping[str, GroupType] = MappingProxyType(
    {
        g.name: g
        for g in (
            GroupType("loyalty", m0=(0.9, 0.99), m1=(0.0, 0.1)),
            GroupType("honesty", m0=(0.8, 0.9), m1=(0.1, 0.2)),
            GroupType("improvement", m0=(0.7, 0.8), m1=(0.2, 0.3)),
            GroupType("randomization", m0=(0.5, 0.7), m1=(0.4, 0.6)),
            GroupType("concealment", m0=(0.4, 0.5), m1=(0.6, 0.7)),
            GroupType("tricky", m0=(0.2, 0.3), m1=(0.7, 0.8)),
            GroupType("corruption", m0=(0.1, 0.2), m1=(0.8, 0.9)),
            GroupType("deceivement", m0=(0.0, 0.1), m1=(0.9, 0.99)),
        )
    }
)

# name -> (low, high, low_open, high_open, meaning); None = unbounded
_RANGES: dict[str, tuple[float | None, float | None, bool, bool, str]] = {
    "alpha": (0.0, 1.0, False, False, "weight of direct reputation Θ (eq. 6)"),
    "beta": (0.0, 1.0, False, False, "weight of individual reputation Ω (eq. 6)"),
    "theta": (0.0, 1.0, False, False, "weight of group reputation Ψ (eq. 6)"),
    "k0": (0.0, 1.0, True, False, "history experience coefficient (eq. 11)"),
    "k1": (0.0, 1.0, True, False, "reward coefficient (eq. 11)"),
    "k2": (0.0, 1.0, True, False, "penalty coefficient (eq. 11)"),
    "k3": (0.0, 1.0, True, False, "attenuation coefficient (eq. 11)"),
    "k": (0.0, None, True, False, "rate of the correction operator e^(-kΔ), 1/s (eq. 11)"),
    "T": (0.0, None, True, False, "period of the reward and penalty ratios, s (eq. 11)"),
    "r_plus": (0.0, 1.0, False, False, "incentive ratio r⁺ in time T (eq. 11)"),
    "r_minus": (0.0, 1.0, False, False, "penalty ratio r⁻ in time T (eq. 11)"),
    "m0": (0.0, 1.0, True, False, "positive coefficient of group calibration (eq. 13)"),
    "m1": (0.0, 1.0, True, False, "negative coefficient of group calibration (eq. 13)"),
    "newcomer_tau": (0.5, 0.8, False, False, "τ when a group reputation is NULL (eq. 13)"),
    "rho": (-1.0, 1.0, False, False, "offset ρ inside S(ρ + Γ) (eq. 8)"),
    "drm_success": (0.0, 1.0, False, False, "DRM step after a success (§4.1)"),
    "drm_failure": (0.0, 1.0, False, False, "DRM step down after a failure (§4.1)"),
    "w0": (0.0, None, True, False, "weight of the initial Ω in the calibrated eq. 8"),
    "forgetting": (0.0, 1.0, True, False, "beta baseline: evidence kept per second of age"),
}


@dataclass(frozen=True, kw_only=True)
class ReputationParams:
    """Every coefficient of eqs. 6-13; invalid values raise :class:`SpecError` naming
    the parameter (its ``key``).  Build variants with :func:`dataclasses.replace`."""

    alpha: float = 1 / 3
    beta: float = 1 / 3
    theta: float = 1 / 3
    k0: float = 1.0
    k1: float = 1.0
    k2: float = 1.0
    k3: float = 0.5
    k: float = 0.2
    T: float = 30.0
    r_plus: float = 1.0
    r_minus: float = 1.0
    m0: float = 0.6
    m1: float = 0.5
    newcomer_tau: float = 0.65
    rho: float = 0.0
    drm_success: float = 0.01
    drm_failure: float = 0.05
    w0: float = 1.0
    forgetting: float = 0.999
    dynamics: str = "calibrated"

    def __post_init__(self) -> None:
        check_choice(self.dynamics, "dynamics", DYNAMICS, plain_error)
        for name, (low, high, low_open, high_open, meaning) in _RANGES.items():
            value = check_number(getattr(self, name), name, plain_error, low=low, high=high,
                                 low_open=low_open, high_open=high_open, what=meaning)
            object.__setattr__(self, name, value)
        total = self.alpha + self.beta + self.theta
        if abs(total - 1.0) > SUM_TOLERANCE:
            raise SpecError(f"alpha + beta + theta must be 1 (eq. 6), not {total:.9g}", key="alpha")

    @classmethod
    def for_group_type(cls, name: str, **overrides: Any) -> ReputationParams:
        """Parameters with m0, m1 at the middle of Table 1's ranges for ``name``."""
        group = GROUP_TYPES.get(name.lower())
        if group is None:
            raise SpecError(
                f"unknown group type '{name}'; Table 1 has {', '.join(GROUP_TYPES)}",
                key="group_type",
            )
        values: dict[str, Any] = {"m0": group.m0_mid, "m1": group.m1_mid}
        values.update(overrides)
        return cls(**values)

    @classmethod
    def from_mapping(
        cls,
        mapping: Mapping[str, Any],
        *,
        prefix: str = "reputation",
        error: Callable[[str, str], LtlkitError] | None = None,
    ) -> ReputationParams:
        """Parameters from a spec table (the raw ``[reputation]`` of a mission).

        Keys are the field names plus ``group_type`` (a Table 1 preset for m0, m1 that
        explicit ``m0``/``m1`` override).  ``error(message, key_path)`` builds the
        exception, so a mission can add file and line (``Mission.spec_error``).
        """
        make = error or (lambda message, key: SpecError(message, key=key))
        fields = {f.name for f in dataclasses.fields(cls)}
        values: dict[str, Any] = {}
        preset = None
        for key, value in mapping.items():
            if key == "group_type":
                if not isinstance(value, str):
                    raise make(
                        "group_type must be a string naming a Table 1 type", f"{prefix}.{key}"
                    )
                preset = value
            elif key in fields:
                values[key] = value
            else:
                close = difflib.get_close_matches(key, sorted(fields | {"group_type"}), n=1)
                hint = f"; did you mean '{close[0]}'?" if close else ""
                raise make(f"unknown reputation parameter '{key}'{hint}", f"{prefix}.{key}")
        try:
            if preset is not None:
                return cls.for_group_type(preset, **values)
            return cls(**values)
        except SpecError as exc:
            raise make(exc.message, f"{prefix}.{exc.key}") from None

    @property
    def calibrated(self) -> bool:
        """True for the default dynamics, false for the paper's literal reading."""
        return self.dynamics == "calibrated"

    def to_mapping(self) -> dict[str, float | str]:
        """The parameters as a plain mapping (``from_mapping`` inverts it)."""
        return dataclasses.asdict(self)

