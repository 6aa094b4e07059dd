"""Motions: velocity profiles, rectilinear TCP moves and point-to-point moves.

A motion becomes actuator coordinates (q, qd, qdd) through the compiled
inverse kinematics and its exact derivatives (no finite differences).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .machine import Q_NAMES, Machine


@dataclass(frozen=True)
class Profile:
    """A trapezoidal (or triangular) profile over ``distance`` from rest to rest.

    ``speed=None`` gives the triangular profile; a cruise speed the distance
    cannot reach also degenerates to a triangle.
    """

    distance: float
    acceleration: float
    speed: float | None = None

    def __post_init__(self) -> None:
        if not self.distance >= 0.0 or not math.isfinite(self.distance):
            raise ValueError(f"profile distance must be finite and >= 0, got {self.distance}")
        if not self.acceleration > 0.0 or not math.isfinite(self.acceleration):
            raise ValueError(f"profile acceleration must be > 0, got {self.acceleration}")
        if self.speed is not None and not self.speed > 0.0:
            raise ValueError(f"profile cruise speed must be > 0, got {self.speed}")

    @property
    def peak_speed(self) -> float:
        triangle = math.sqrt(self.distance * self.acceleration)
        return triangle if self.speed is None else min(self.speed, triangle)

    @property
    def is_triangular(self) -> bool:
        return self.speed is None or self.speed >= math.sqrt(self.distance * self.acceleration)

    @property
    def accel_time(self) -> float:
        return self.peak_speed / self.acceleration

    @property
    def duration(self) -> float:
        if self.distance == 0.0:
            return 0.0
        return 2.0 * self.accel_time + (self.distance - self.peak_speed * self.accel_time) / self.peak_speed

    def evaluate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Path length (m or rad), its rate and acceleration at times ``t`` (clipped to the move)."""
        t = np.clip(np.asarray(t, dtype=np.float64), 0.0, self.duration)
        a, ta, total = self.acceleration, self.accel_time, self.duration
        v = self.peak_speed
        s = np.empty_like(t)
        sd = np.empty_like(t)
        sdd = np.empty_like(t)
        rise = t < ta
        fall = t > total - ta
        cruise = ~rise & ~fall
        s[rise] = 0.5 * a * t[rise] ** 2
        sd[rise] = a * t[rise]
        sdd[rise] = a
        s[cruise] = 0.5 * a * ta**2 + v * (t[cruise] - ta)
        sd[cruise] = v
        sdd[cruise] = 0.0
        left = total - t[fall]
        s[fall] = self.distance - 0.5 * a * left**2
        sd[fall] = a * left
        sdd[fall] = -a
        return s, sd, sdd


def sample_times(duration: float, rate_hz: float) -> np.ndarray:
    """Times from 0 to ``duration`` inclusive at ``rate_hz`` (the end is always a sample)."""
    if not rate_hz > 0:
        raise ValueError(f"sample rate must be > 0 Hz, got {rate_hz}")
    count = max(2, math.ceil(duration * rate_hz - 1e-9) + 1)
    return np.linspace(0.0, duration, count)


@dataclass(frozen=True)
class ActuatorMotion:
    """Sampled actuator coordinates and their exact derivatives."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray


@dataclass(frozen=True)
class LinearMove:
    """A rectilinear TCP move at constant orientation, rest to rest."""

    start_m: tuple[float, float, float]
    end_m: tuple[float, float, float]
    rotation: tuple[tuple[float, float, float], ...]
    acceleration_m_s2: float
    speed_m_s: float | None = None

    @property
    def length_m(self) -> float:
        return float(np.linalg.norm(np.subtract(self.end_m, self.start_m)))

    @property
    def profile(self) -> Profile:
        return Profile(self.length_m, self.acceleration_m_s2, self.speed_m_s)

    def tcp_samples(self, rate_hz: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Times, poses (N, 12), twists (N, 6) and twist rates (N, 6)."""
        profile = self.profile
        t = sample_times(profile.duration, rate_hz)
        s, sd, sdd = profile.evaluate(t)
        start, end = np.asarray(self.start_m, dtype=float), np.asarray(self.end_m, dtype=float)
        length = self.length_m
        direction = (end - start) / length if length > 0 else np.zeros(3)
        pose = np.empty((t.size, 12))
        pose[:, :3] = start + s[:, None] * direction
        pose[:, 3:] = np.asarray(self.rotation, dtype=float).reshape(9)
        twist = np.zeros((t.size, 6))
        twist[:, :3] = sd[:, None] * direction
        rate = np.zeros((t.size, 6))
        rate[:, :3] = sdd[:, None] * direction
        return t, pose, twist, rate

    def actuator_motion(self, machine: Machine, rate_hz: float, check_ranges: bool = True) -> ActuatorMotion:
        t, pose, twist, rate = self.tcp_samples(rate_hz)
        result = machine.inverse_kinematics_motion(pose, twist, rate, check_ranges=check_ranges)
        q = result.vector("q_", Q_NAMES)
        _unwrap_wrist(q)
        return ActuatorMotion(t, q, result.vector("qd_", Q_NAMES), result.vector("qdd_", Q_NAMES))


def _unwrap_wrist(q: np.ndarray) -> None:
    """Make theta4 and theta6 continuous along a motion (the IK returns them in (-pi, pi])."""
    for k in (3, 5):
        q[:, k] = np.unwrap(q[:, k])


def synchronized_profile(delta: np.ndarray, speed_limits: np.ndarray, acceleration_limits: np.ndarray) -> Profile:
    """A unit-distance profile that moves every coordinate within its limits, all arriving together."""
    delta = np.abs(np.asarray(delta, dtype=float))
    moving = delta > 0
    if not moving.any():
        return Profile(0.0, 1.0, 1.0)
    speed = float(np.min(np.asarray(speed_limits, dtype=float)[moving] / delta[moving]))
    accel = float(np.min(np.asarray(acceleration_limits, dtype=float)[moving] / delta[moving]))
    return Profile(1.0, accel, speed)


@dataclass(frozen=True)
class PointToPointMove:
    """A synchronized rest-to-rest move in joint space (theta1, beta, alpha, th4..th6) or actuator space (q)."""

    start: tuple[float, ...]
    end: tuple[float, ...]
    speed_limits: tuple[float, ...]
    acceleration_limits: tuple[float, ...]
    space: str = "actuator"

    def __post_init__(self) -> None:
        if self.space not in ("actuator", "joint"):
            raise ValueError(f"space must be 'actuator' or 'joint', got {self.space!r}")
        for name in ("start", "end", "speed_limits", "acceleration_limits"):
            if len(getattr(self, name)) != 6:
                raise ValueError(f"{name} must have 6 values")

    @property
    def profile(self) -> Profile:
        """The unit-distance profile every coordinate follows (scaled by its own travel)."""
        delta = np.subtract(self.end, self.start)
        return synchronized_profile(delta, np.asarray(self.speed_limits), np.asarray(self.acceleration_limits))

    def actuator_motion(self, machine: Machine, rate_hz: float, check_ranges: bool = True) -> ActuatorMotion:
        start, end = np.asarray(self.start, dtype=float), np.asarray(self.end, dtype=float)
        delta = end - start
        profile = self.profile
        t = sample_times(profile.duration, rate_hz)
        s, sd, sdd = profile.evaluate(t)
        x = start + s[:, None] * delta
        xd = sd[:, None] * delta
        xdd = sdd[:, None] * delta
        if self.space == "actuator":
            machine.direct_kinematics(x, check_ranges=check_ranges)
            return ActuatorMotion(t, x, xd, xdd)
        result = machine.joint_to_actuator_motion(x, xd, xdd, check_ranges=check_ranges)
        return ActuatorMotion(
            t, result.vector("q_", Q_NAMES), result.vector("qd_", Q_NAMES), result.vector("qdd_", Q_NAMES)
        )


#: The tool pointing down: F6 axes = Ry(90 deg) in world axes.
TOOL_DOWN = ((0.0, 0.0, 1.0), (0.0, 1.0, 0.0), (-1.0, 0.0, 0.0))


def reference_task() -> dict[str, LinearMove]:
    """The paper's example on the reference machine: one line, trapezoidal and triangular profiles."""
    start, end = (0.95, -0.15, 0.70), (0.80, 0.95, 1.10)
    return {
        "trapezoidal": LinearMove(start, end, TOOL_DOWN, 4.0, 1.2),
        "triangular": LinearMove(start, end, TOOL_DOWN, 4.0, None),
    }
