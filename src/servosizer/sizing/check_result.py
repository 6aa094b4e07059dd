"""What a check works on and what it answers: an axis's demand over one task, and a check's result.

Utilisation is demand / capacity (1.0 = at the limit); margin = 1 - utilisation. Every check
works on the samples of a task: integrals by the trapezoidal rule over the sample times.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Mapping
from dataclasses import dataclass, field, replace
from functools import cached_property
from types import MappingProxyType
from typing import Protocol

import numpy as np


class SpeedFigures:
    """What a check reads of a speed over time (``speed_rad_s`` at the times ``t_s``), each computed once."""

    t_s: np.ndarray
    speed_rad_s: np.ndarray

    @cached_property
    def abs_speed_rad_s(self) -> np.ndarray:
        """|speed| at each sample."""
        return np.abs(self.speed_rad_s)

    @cached_property
    def t_intervals_s(self) -> np.ndarray:
        """The intervals between the samples, np.diff(t_s): every integral over these times reads them."""
        return np.diff(self.t_s)

    @cached_property
    def travel_rad(self) -> float:
        """The integral of |speed| over time: the angle turned through, either way."""
        return integral(self.abs_speed_rad_s, self.t_s, self.t_intervals_s)

    @cached_property
    def mean_abs_speed_rad_s(self) -> float:
        """The time-mean |speed|."""
        return time_average(self.t_s, self.abs_speed_rad_s, self.travel_rad)

    def curve_at(self, curve: SpeedCurve) -> np.ndarray:
        """``curve`` (a motor's S1 or peak envelope) at each sample's |speed|, kept per curve: every
        transmission of these speeds reads a motor's envelopes at them."""
        kept = self.__dict__.setdefault("_curves", {})
        values = kept.get(curve.key)  # by its points: the same motor in the next request's catalog finds it
        if values is None:
            values = kept[curve.key] = curve.at(self.abs_speed_rad_s)
        return values

    def share_speed_figures(self, other: SpeedFigures) -> None:
        """Take ``other``'s figures, computed there once (the same speeds at the same times)."""
        for name in ("t_intervals_s", "abs_speed_rad_s", "travel_rad", "mean_abs_speed_rad_s"):
            self.__dict__[name] = getattr(other, name)
        self.__dict__["_curves"] = other.__dict__.setdefault("_curves", {})


class SpeedCurve(Protocol):
    """A torque over |speed| (:class:`~servosizer.sizing.envelope.TorqueSpeedCurve`)."""

    key: Hashable  # its points

    def at(self, speed_rad_s: np.ndarray) -> np.ndarray: ...


@dataclass(frozen=True)
class AxisDemand(SpeedFigures):
    """What one axis asks of its motor over one task (motor side, SI)."""

    t_s: np.ndarray
    torque_nm: np.ndarray  # signed motor torque, friction by the sign rule where the motor moves
    band_nm: np.ndarray  # friction band half-width where the drive is at rest (0 elsewhere)
    speed_rad_s: np.ndarray
    at_rest: np.ndarray  # bool: speed and acceleration zero
    load_inertia_kg_m2: np.ndarray  # inertia the axis reflects to its motor shaft, other motors held
    repeat: bool  # the task is a cycle repeated without end
    hold_t_s: np.ndarray  # times of the task's rest states: rest samples, and the start and end poses held
    hold_torque_nm: np.ndarray  # worst-end |torque| (friction band included) in those rest states
    peak_load_sample: int | None = None  # where load_inertia_kg_m2 peaks, when known (shared on one transmission)

    @property
    def peak_load_inertia(self) -> tuple[int, float]:
        """The sample where the reflected load inertia peaks, and its value (kg·m²)."""
        k = int(np.argmax(self.load_inertia_kg_m2)) if self.peak_load_sample is None else self.peak_load_sample
        return k, float(self.load_inertia_kg_m2[k])

    @cached_property
    def worst_torque_nm(self) -> np.ndarray:
        """|torque| at the worst end of the friction band."""
        return np.abs(self.torque_nm) + self.band_nm

    def with_torque(self, torque_nm: np.ndarray) -> AxisDemand:
        """This demand with another motor's torque; what does not depend on the torque computed once for both."""
        demand = replace(self, torque_nm=torque_nm)
        demand.share_speed_figures(self)
        return demand

    @property
    def duration_s(self) -> float:
        return float(self.t_s[-1] - self.t_s[0])


#: The further figures of a check that has none (one shared, read-only mapping).
NO_EXTRA: Mapping[str, float] = MappingProxyType({})


@dataclass(frozen=True, slots=True)
class CheckResult:
    """One check's outcome; ``sample`` is where the utilisation peaks (None for a cycle integral)."""

    check: str
    utilisation: float
    demand: float
    capacity: float
    unit: str
    sample: int | None
    detail: str
    extra: Mapping[str, float] = field(default_factory=lambda: NO_EXTRA)  # further figures (SI, named)
    checked: bool = True  # False: a figure it needs is not published (or it does not apply); see detail
    advisory: bool = False  # reported, never deciding (set from the check's declaration in the registry)

    @property
    def margin(self) -> float:
        return 1.0 - self.utilisation

    @property
    def passed(self) -> bool:
        """True when within its limit; a check that could not be made does not fail."""
        return not self.checked or self.utilisation <= 1.0

    @property
    def status(self) -> str:
        if self.checked:
            return "passed" if self.passed else "failed"
        return "not checked"


def not_checked(check: str, reason: str) -> CheckResult:
    """A check that cannot be made, saying why (e.g. "not published: the motor's k_t")."""
    nan = float("nan")
    return CheckResult(check, nan, nan, nan, "", None, f"not checked: {reason}", checked=False)


def integral(values: np.ndarray, t_s: np.ndarray, intervals_s: np.ndarray | None = None) -> float:
    """The integral of ``values`` over ``t_s`` by the trapezoidal rule (``intervals_s``: np.diff(t_s), when
    kept; the sum is then NumPy's own formula, to the bit)."""
    if intervals_s is None:
        return float(np.trapezoid(values, t_s))
    values = np.asarray(values)
    return float((intervals_s * (values[1:] + values[:-1]) / 2.0).sum())


def time_average(
    t_s: np.ndarray, values: np.ndarray, known: float | None = None, intervals_s: np.ndarray | None = None
) -> float:
    """The mean of ``values`` over time (trapezoidal rule; ``known``: their integral, when known)."""
    duration = float(t_s[-1] - t_s[0])
    if duration <= 0.0:
        return float(np.mean(values))
    return float((integral(values, t_s, intervals_s) if known is None else known) / duration)


def rms(t_s: np.ndarray, values: np.ndarray, intervals_s: np.ndarray | None = None) -> float:
    """The root mean square of ``values`` over time."""
    return math.sqrt(time_average(t_s, np.asarray(values) ** 2, intervals_s=intervals_s))


def scalar_ratio(demand: float, capacity: float) -> float:
    """demand / capacity, infinite where a positive demand meets no capacity."""
    return demand / capacity if capacity > 0 else (math.inf if demand > 0 else 0.0)


def ratio(demand: np.ndarray, capacity: np.ndarray) -> np.ndarray:
    """demand / capacity, infinite where a positive demand meets no capacity."""
    demand, capacity = np.broadcast_arrays(np.asarray(demand, dtype=float), np.asarray(capacity, dtype=float))
    if capacity.size and capacity.min() > 0:  # a capacity everywhere: the plain quotient, the same numbers
        return demand / capacity
    return np.divide(demand, capacity, out=np.where(demand > 0, np.inf, 0.0), where=capacity > 0)
