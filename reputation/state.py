"""The reputation state: everything eqs. 6-13 need, as one immutable value.

Per ordered robot pair (i, j), i rating j: DRM[i][j] (eq. 10, diagonal 1), the time
calibration γ_ij stored at its reference time (used by the ``paper`` dynamics), the
last collaboration time t_ij (NaN: never) and i's latest opinion Γ'(i, j) of j (the
``calibrated`` eq. 8; NaN: none).  Per robot: the individual reputation Ω_j (state,
``docs/reputation.md``), its initial value Ω_j⁰ (eq. 17), its group, and the beta
baseline's evidence (successes r_j, failures s_j, forgotten by λ per second) at
``clock``.  Per ordered
group pair: Ψ(D_a, D_b) and the time it was last reset.

Groups and "units": Ψ and τ work on groups.  A robot without a group (``None``, the
newcomer of Characteristic 4) is treated as a group of its own, its *unit*, named
after the robot; so a group may not share the name of a groupless robot.

A pair that has never collaborated decays from the state's origin ``t0`` with
γ = 1 (``docs/reputation.md``: "γ starts at 1").  The diagonal never decays: γ_ii = 1.

The arrays are read-only copies; :func:`reputation.update.observe` returns a new
state.  Build a fresh one with :meth:`ReputationState.initial`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, fields
from functools import cached_property
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ltlkit.errors import LtlkitError
from reputation.calibration import unit_interval
from reputation.params import ReputationParams

__all__ = ["ReputationState", "DEFAULT_DRM"]

#: Off-diagonal DRM entry for a pair that the spec gives no value for.
DEFAULT_DRM = 0.5

FloatArray = NDArray[np.float64]


def _frozen(a: ArrayLike, shape: tuple[int, ...], name: str) -> FloatArray:
    arr = np.array(a, dtype=float)
    if arr.shape != shape:
        raise LtlkitError(f"reputation state: {name} must have shape {shape}, not {arr.shape}")
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False, kw_only=True)
class ReputationState:
    """The state of the reputation mechanism at time ``clock``.

    ``rounds`` counts the collaboration rounds observed.  Two states are equal when
    all their fields are (NaN equal to NaN).
    """

    params: ReputationParams = field(default_factory=ReputationParams)
    robots: tuple[str, ...]
    groups: tuple[str | None, ...]
    drm: FloatArray
    gamma: FloatArray
    last: FloatArray
    omega: FloatArray
    psi: FloatArray
    psi_time: FloatArray
    # None: filled in by __post_init__ (no opinions yet; the prior is Ω)
    opinion: FloatArray = None  # type: ignore[assignment]
    prior: FloatArray = None  # type: ignore[assignment]
    evidence: FloatArray = None  # type: ignore[assignment]
    t0: float = 0.0
    clock: float = 0.0
    rounds: int = 0

    def __post_init__(self) -> None:
        n = len(self.robots)
        if n == 0:
            raise LtlkitError("reputation state: there must be at least one robot")
        if len(set(self.robots)) != n or not all(isinstance(r, str) and r for r in self.robots):
            raise LtlkitError("reputation state: robot names must be distinct, non-empty strings")
        if len(self.groups) != n:
            raise LtlkitError("reputation state: one group (or None) per robot")
        groupless = {r for r, g in zip(self.robots, self.groups, strict=True) if g is None}
        clash = groupless & {g for g in self.groups if g is not None}
        if clash:
            raise LtlkitError(
                f"reputation state: group '{sorted(clash)[0]}' has the name of a robot "
                "without a group"
            )
        u = len(self.units)
        if self.opinion is None:
            object.__setattr__(self, "opinion", np.full((n, n), np.nan))
        if self.prior is None:
            object.__setattr__(self, "prior", np.array(self.omega, dtype=float))
        if self.evidence is None:
            object.__setattr__(self, "evidence", np.zeros((n, 2)))
        for name, shape in (
            ("drm", (n, n)),
            ("gamma", (n, n)),
            ("last", (n, n)),
            ("omega", (n,)),
            ("psi", (u, u)),
            ("psi_time", (u, u)),
            ("opinion", (n, n)),
            ("prior", (n,)),
            ("evidence", (n, 2)),
        ):
            object.__setattr__(self, name, _frozen(getattr(self, name), shape, name))
        for name in ("drm", "gamma", "omega", "psi", "prior", "opinion"):
            a = getattr(self, name)
            a = a[~np.isnan(a)] if name == "opinion" else a
            if not np.all((a >= 0.0) & (a <= 1.0)):
                raise LtlkitError(f"reputation state: every {name} value must lie in [0, 1]")
        if not np.all(np.isfinite(self.evidence) & (self.evidence >= 0.0)):
            raise LtlkitError("reputation state: beta evidence must be finite and >= 0")
        if not np.all(np.diag(self.drm) == 1.0):
            raise LtlkitError("reputation state: the DRM diagonal must be 1 (eq. 10)")
        if not (math.isfinite(self.t0) and math.isfinite(self.clock) and self.clock >= self.t0):
            raise LtlkitError("reputation state: need finite times with t0 <= clock")
        known = ~np.isnan(self.last)
        if np.any(np.isinf(self.last)) or np.any(self.last[known] > self.clock):
            raise LtlkitError("reputation state: collaboration times must be finite and <= clock")
        if not np.all(np.isfinite(self.psi_time)):
            raise LtlkitError("reputation state: group reputation times must be finite")

    # -- construction

    @classmethod
    def initial(
        cls,
        robots: Sequence[str],
        *,
        groups: Sequence[str | None] | None = None,
        omega: Sequence[float] | None = None,
        drm: ArrayLike | None = None,
        params: ReputationParams | None = None,
        t0: float = 0.0,
    ) -> ReputationState:
        """A state before any collaboration: γ = 1 everywhere, no t_ij, Ω as given
        (eq. 17; default 0.5), DRM as given (eq. 18; default 1 on the diagonal and
        :data:`DEFAULT_DRM` elsewhere), Ψ of each group pair the mean DRM over its
        member pairs (the reset rule of eq. 9, applied at t0).  The prior Ω⁰ is Ω."""
        names = tuple(robots)
        n = len(names)
        grp = tuple(groups) if groups is not None else (None,) * n
        if drm is None:
            d = np.full((n, n), DEFAULT_DRM)
            np.fill_diagonal(d, 1.0)
        else:
            d = np.array(drm, dtype=float)
        om = np.full(n, 0.5) if omega is None else np.array(omega, dtype=float)
        units, unit_of = _units(names, grp)
        return cls(
            params=params or ReputationParams(),
            robots=names,
            groups=grp,
            drm=d,
            gamma=np.ones((n, n)),
            last=np.full((n, n), np.nan),
            omega=om,
            psi=group_means(d, unit_of, len(units)),
            psi_time=np.full((len(units), len(units)), float(t0)),
            t0=float(t0),
            clock=float(t0),
        )

    def evolved(self, **changes: Any) -> ReputationState:
        """This state with ``changes``, for the update functions' own results.

        Those clamp every value and keep every shape, so the checks of
        ``__post_init__`` (a third of an outcome's time) are not run again: the arrays
        passed are frozen as they are, not copied, and the cached values that depend
        only on the robots and their groups are kept.  ``dataclasses.replace`` is the
        checked way, for values from outside (docs/reputation.md, "What both dynamics share").
        """
        fixed = changes.keys() & {"robots", "groups", "params"}
        if fixed:
            raise ValueError(f"evolved() keeps {', '.join(sorted(fixed))}: use replace()")
        new = object.__new__(ReputationState)
        own, into = self.__dict__, new.__dict__
        for name in _FIELDS:
            value = changes[name] if name in changes else own[name]
            if name in changes and isinstance(value, np.ndarray):
                value.setflags(write=False)
            into[name] = value
        for name in _STRUCTURAL:
            if name in own:
                into[name] = own[name]
        return new

    # -- derived values (cached: the state is immutable)

    @cached_property
    def _unit_data(self) -> tuple[tuple[str, ...], NDArray[np.intp]]:
        return _units(self.robots, self.groups)

    @property
    def units(self) -> tuple[str, ...]:
        """Group names, and the names of robots without a group, in first-seen order."""
        return self._unit_data[0]

    @property
    def unit_of(self) -> NDArray[np.intp]:
        """The unit index of each robot."""
        return self._unit_data[1]

    @cached_property
    def membership(self) -> FloatArray:
        """units × robots, 1 where the robot belongs to the unit."""
        m = np.zeros((len(self.units), len(self.robots)))
        m[self.unit_of, np.arange(len(self.robots))] = 1.0
        m.setflags(write=False)
        return m

    @cached_property
    def unit_omega(self) -> FloatArray:
        """Ω_D of each unit: the mean individual reputation of its members (eq. 13)."""
        sums = np.bincount(self.unit_of, weights=self.omega, minlength=len(self.units))
        out = sums / self.membership.sum(axis=1)
        out.setflags(write=False)
        return out

    @cached_property
    def collaborated(self) -> NDArray[np.bool_]:
        """robots × robots, true where the pair has a recorded collaboration either way."""
        known = ~np.isnan(self.last)
        both = known | known.T
        np.fill_diagonal(both, False)
        both.setflags(write=False)
        return both

    @cached_property
    def collaborated_counts(self) -> FloatArray:
        """:attr:`collaborated` as 0.0/1.0, for matrix products (cached)."""
        out = self.collaborated.astype(float)
        out.setflags(write=False)
        return out

    @cached_property
    def _index(self) -> Mapping[str, int]:
        return {name: i for i, name in enumerate(self.robots)}

    def index(self, robot: str) -> int:
        """The position of ``robot``; an :class:`LtlkitError` if it is not in the state."""
        try:
            return self._index[robot]
        except KeyError:
            raise LtlkitError(
                f"unknown robot '{robot}' (the state has {', '.join(self.robots)})"
            ) from None

    def unit_index(self, unit: str) -> int:
        try:
            return self.units.index(unit)
        except ValueError:
            raise LtlkitError(
                f"unknown group '{unit}' (the state has {', '.join(self.units)})"
            ) from None

    # -- comparison

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, ReputationState):
            return NotImplemented
        scalars = ("params", "robots", "groups", "t0", "clock", "rounds")
        arrays = (
            "drm",
            "gamma",
            "last",
            "omega",
            "psi",
            "psi_time",
            "opinion",
            "prior",
            "evidence",
        )
        return all(getattr(self, s) == getattr(other, s) for s in scalars) and all(
            np.array_equal(getattr(self, a), getattr(other, a), equal_nan=True) for a in arrays
        )

    __hash__ = None  # type: ignore[assignment]


#: The fields of a state, in order.
_FIELDS = tuple(f.name for f in fields(ReputationState))
#: The cached values that depend only on the robots and their groups.
_STRUCTURAL = ("_unit_data", "membership", "_index")


def _units(
    robots: Sequence[str], groups: Sequence[str | None]
) -> tuple[tuple[str, ...], NDArray[np.intp]]:
    order: dict[str, int] = {}
    unit_of = []
    for r, g in zip(robots, groups, strict=False):
        key = r if g is None else g
        unit_of.append(order.setdefault(key, len(order)))
    arr = np.array(unit_of, dtype=np.intp)
    arr.setflags(write=False)
    return tuple(order), arr


def group_means(drm: FloatArray, unit_of: NDArray[np.intp], units: int) -> FloatArray:
    """Mean DRM[i][j] over the pairs i ∈ D_a, j ∈ D_b, i ≠ j, for every unit pair;
    1 where there is no such pair (a group of one with itself): the reset value of
    Ψ(D_a, D_b) after a collaboration between the groups (eq. 9, ``docs/reputation.md``)."""
    m = np.zeros((units, len(unit_of)))
    m[unit_of, np.arange(len(unit_of))] = 1.0
    off = np.array(drm, dtype=float)
    np.fill_diagonal(off, 0.0)
    sums = m @ off @ m.T
    counts = m.sum(axis=1)
    pairs = np.outer(counts, counts) - np.diag(counts)
    with np.errstate(invalid="ignore", divide="ignore"):
        means = np.where(pairs > 0, sums / np.maximum(pairs, 1), 1.0)
    return unit_interval(means)
