"""Torque-speed curves: a catalog's piecewise-linear S1 and peak envelopes, evaluated in SI."""

from __future__ import annotations

import math

import numpy as np

RPM = 2.0 * math.pi / 60.0  # rad/s per rpm


class TorqueSpeedCurve:
    """Torque (N·m) against |speed|, linear between a catalog's [rpm, N·m] points, 0 beyond the last."""

    def __init__(self, points_rpm_nm: list[list[float]]) -> None:
        array = np.asarray(points_rpm_nm, dtype=float)
        self.speed_rpm = array[:, 0]
        self.torque_nm = array[:, 1]
        self.key = (self.speed_rpm.tobytes(), self.torque_nm.tobytes())  # the curve by its points

    @property
    def speed_rad_s(self) -> np.ndarray:
        """The curve's corner speeds (rad/s)."""
        return self.speed_rpm * RPM

    @property
    def max_speed_rad_s(self) -> float:
        return float(self.speed_rpm[-1] * RPM)

    def at(self, speed_rad_s: np.ndarray) -> np.ndarray:
        """The torque at |speed| (N·m); 0 beyond the curve's last speed."""
        speed_rpm = np.abs(np.asarray(speed_rad_s, dtype=float)) / RPM
        torque = np.interp(speed_rpm, self.speed_rpm, self.torque_nm)
        return np.where(speed_rpm > self.speed_rpm[-1] * (1 + 1e-12), 0.0, torque)

    def slope_at(self, speed_rad_s: np.ndarray) -> np.ndarray:
        """d torque / d |speed| (N·m per rad/s) of the segment that holds |speed|."""
        grid = self.speed_rad_s
        slope = np.diff(self.torque_nm) / np.diff(grid)
        k = np.clip(np.searchsorted(grid, np.abs(speed_rad_s), side="right") - 1, 0, slope.size - 1)
        return slope[k]
