"""A servomotor catalog entry: ratings, torque-speed envelopes and the constants the checks use (SI answers)."""

from __future__ import annotations

import math
from functools import cached_property
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, field_validator, model_validator

from ..envelope import RPM, TorqueSpeedCurve
from .base import Curve, Part, Positive

#: How the envelopes of a motor without published curve points are built (said in the report).
CURVE_RULE = (
    "built from the published ratings (not the vendor's curve): S1 = rated torque from 0 to the rated "
    "speed, falling linearly to rated torque x rated/max speed at the maximum speed; peak = peak torque "
    "from 0 to the rated speed, falling linearly to peak torque x rated/max speed at the maximum speed"
)


def _check_curve(points: list[list[float]]) -> list[list[float]]:
    array = np.asarray(points, dtype=float)
    if not np.isfinite(array).all():
        raise ValueError("curve points must be finite")
    speed, torque = array[:, 0], array[:, 1]
    if speed[0] != 0.0:
        raise ValueError(f"a curve starts at 0 rpm, this one at {speed[0]} rpm")
    if np.any(np.diff(speed) <= 0):
        k = int(np.flatnonzero(np.diff(speed) <= 0)[0]) + 1
        raise ValueError(f"speeds must increase: point {k} ({speed[k]} rpm) follows {speed[k - 1]} rpm")
    if np.any(np.diff(torque) > 0):
        k = int(np.flatnonzero(np.diff(torque) > 0)[0]) + 1
        raise ValueError(
            f"torque must not rise with speed: point {k} ({torque[k]} N·m at {speed[k]} rpm) "
            f"exceeds {torque[k - 1]} N·m at {speed[k - 1]} rpm"
        )
    if np.any(torque <= 0):
        raise ValueError("torques must be > 0 up to the maximum speed")
    return points


class Motor(Part):
    """One servomotor: ratings, torque-speed envelopes and the constants the checks use."""

    rated_power_w: Positive
    rated_torque_nm: Positive
    peak_torque_nm: Positive
    rated_speed_rpm: Positive
    max_speed_rpm: Positive
    rotor_inertia_kg_m2: Positive
    frame_mm: Positive | None = Field(default=None, description="flange size, the second sort key")
    rated_current_a: Positive | None = None
    peak_current_a: Positive | None = None
    thermal_time_constant_s: Positive | None = Field(default=None, description="winding thermal time constant")
    torque_constant_nm_per_a: Positive | None = Field(default=None, description="per A rms of phase current")
    resistance_ohm: Positive | None = Field(default=None, description="winding resistance")
    resistance_between: Literal["line", "phase"] = "line"
    amplifier_absorb_j: Annotated[float, Field(ge=0.0)] | None = Field(
        default=None, description="energy the matched amplifier's bus absorbs (catalogs without amplifiers)"
    )
    continuous_curve_rpm_nm: Curve | None = Field(default=None, description="S1 torque over speed")
    peak_curve_rpm_nm: Curve | None = Field(default=None, description="peak torque over speed")

    @field_validator("continuous_curve_rpm_nm", "peak_curve_rpm_nm")
    @classmethod
    def _monotone(cls, points: list[list[float]] | None) -> list[list[float]] | None:
        return None if points is None else _check_curve(points)

    @model_validator(mode="after")
    def _consistent(self) -> Motor:
        if self.rated_speed_rpm > self.max_speed_rpm:
            raise ValueError(f"rated_speed_rpm {self.rated_speed_rpm} exceeds max_speed_rpm {self.max_speed_rpm}")
        if self.peak_torque_nm < self.rated_torque_nm:
            raise ValueError(f"peak_torque_nm {self.peak_torque_nm} is below rated_torque_nm {self.rated_torque_nm}")
        if (self.continuous_curve_rpm_nm is None) != (self.peak_curve_rpm_nm is None):
            raise ValueError("give both continuous_curve_rpm_nm and peak_curve_rpm_nm, or neither")
        if self.continuous_curve_rpm_nm is None:
            return self
        for field in ("continuous_curve_rpm_nm", "peak_curve_rpm_nm"):
            end = getattr(self, field)[-1][0]
            if not math.isclose(end, self.max_speed_rpm, rel_tol=1e-9):
                raise ValueError(f"{field} ends at {end} rpm, not at max_speed_rpm {self.max_speed_rpm}")
        peak_start = self.peak_curve_rpm_nm[0][1]  # type: ignore[index]
        if not math.isclose(peak_start, self.peak_torque_nm, rel_tol=1e-6):
            raise ValueError(
                f"peak_curve_rpm_nm starts at {peak_start} N·m, not at peak_torque_nm {self.peak_torque_nm}"
            )
        rated = float(np.interp(self.rated_speed_rpm, *np.asarray(self.continuous_curve_rpm_nm).T))
        if not math.isclose(rated, self.rated_torque_nm, rel_tol=0.02):
            raise ValueError(
                f"continuous_curve_rpm_nm gives {rated:.4g} N·m at the rated speed, rated_torque_nm is "
                f"{self.rated_torque_nm} (more than 2 % apart)"
            )
        grid = np.union1d(np.asarray(self.continuous_curve_rpm_nm)[:, 0], np.asarray(self.peak_curve_rpm_nm)[:, 0])
        below = self.peak_torque_at(grid * RPM) < self.continuous_torque_at(grid * RPM) * (1 - 1e-12)
        if below.any():
            raise ValueError(f"the peak curve falls below the continuous curve at {grid[below][0]} rpm")
        return self

    # -- envelopes in SI ------------------------------------------------------------------
    @property
    def curves_published(self) -> bool:
        """False when the envelopes are built from the ratings by :data:`CURVE_RULE`."""
        return self.continuous_curve_rpm_nm is not None

    def _rule_curve(self, torque_nm: float) -> list[list[float]]:
        if self.rated_speed_rpm >= self.max_speed_rpm:
            return [[0.0, torque_nm], [self.max_speed_rpm, torque_nm]]
        end = torque_nm * self.rated_speed_rpm / self.max_speed_rpm
        return [[0.0, torque_nm], [self.rated_speed_rpm, torque_nm], [self.max_speed_rpm, end]]

    @property
    def continuous_points_rpm_nm(self) -> list[list[float]]:
        return self.continuous_curve_rpm_nm or self._rule_curve(self.rated_torque_nm)

    @property
    def peak_points_rpm_nm(self) -> list[list[float]]:
        return self.peak_curve_rpm_nm or self._rule_curve(self.peak_torque_nm)

    @property
    def max_speed_rad_s(self) -> float:
        return self.max_speed_rpm * RPM

    @property
    def rated_speed_rad_s(self) -> float:
        return self.rated_speed_rpm * RPM

    @cached_property
    def continuous_curve(self) -> TorqueSpeedCurve:
        """The S1 torque over speed (made once per motor: the entry is frozen)."""
        return TorqueSpeedCurve(self.continuous_points_rpm_nm)

    @cached_property
    def peak_curve(self) -> TorqueSpeedCurve:
        """The peak torque over speed (made once per motor)."""
        return TorqueSpeedCurve(self.peak_points_rpm_nm)

    def continuous_torque_at(self, speed_rad_s: np.ndarray) -> np.ndarray:
        """S1 torque (N·m) at |speed|, linear between the points; 0 beyond max speed."""
        return self.continuous_curve.at(speed_rad_s)

    def peak_torque_at(self, speed_rad_s: np.ndarray) -> np.ndarray:
        """Peak torque (N·m) at |speed|; 0 beyond max speed."""
        return self.peak_curve.at(speed_rad_s)

    @property
    def phase_resistance_ohm(self) -> float | None:
        if self.resistance_ohm is None:
            return None
        return self.resistance_ohm / 2.0 if self.resistance_between == "line" else self.resistance_ohm

    def copper_loss_w(self, torque_nm: np.ndarray) -> np.ndarray:
        """Winding loss 3 I² R_phase with I = T / k_t; zero where k_t or R is not published."""
        if self.torque_constant_nm_per_a is None or self.phase_resistance_ohm is None:
            return np.zeros_like(np.asarray(torque_nm, dtype=float))
        current_a = np.asarray(torque_nm) / self.torque_constant_nm_per_a
        return 3.0 * self.phase_resistance_ohm * current_a**2

    def sort_key(self) -> tuple:
        """The documented order: rated power, then frame, then price, then rated torque and inertia."""
        return (
            self.rated_power_w,
            self.frame_mm if self.frame_mm is not None else math.inf,
            self.price if self.price is not None else math.inf,
            self.rated_torque_nm,
            self.rotor_inertia_kg_m2,
            self.name,
        )
