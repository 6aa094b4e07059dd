"""Moves: rectilinear TCP moves and synchronized point-to-point moves, rest to rest.

A motion becomes actuator coordinates (q, qd, qdd) through the compiled
inverse kinematics and its exact derivatives (no finite differences).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..io.errors import InputError
from ..model.names import Q_NAMES
from ..runtime import Machine, Result
from .profiles import Profile, sample_times, synchronized_profile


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
    jerk_m_s3: float | None = None  # None: the trapezoid (or triangle); a value: the S-curve

    @property
    def length_m(self) -> float:
        return float(np.linalg.norm(np.subtract(self.end_m, self.start_m)))

    @property
    def profile(self) -> Profile:
        return Profile(self.length_m, self.acceleration_m_s2, self.speed_m_s, self.jerk_m_s3)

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
        pose[-1, :3] = end  # the target itself, not start + length x direction: the next move starts from the same
        # pose, to the last bit, whatever this move's profile (a task edited in one move keeps the others' samples)
        pose[:, 3:] = np.asarray(self.rotation, dtype=float).reshape(9)
        twist = np.zeros((t.size, 6))
        twist[:, :3] = sd[:, None] * direction
        rate = np.zeros((t.size, 6))
        rate[:, :3] = sdd[:, None] * direction
        return t, pose, twist, rate

    def actuator_motion(
        self, machine: Machine, rate_hz: float, check_ranges: bool = True, previous_q: np.ndarray | None = None
    ) -> ActuatorMotion:
        """The move in actuator coordinates; ``previous_q``: where the last move ended, theta4 and theta6
        then shifted by whole turns to start there (see :func:`unwrap_wrist`)."""
        t, pose, twist, rate = self.tcp_samples(rate_hz)
        result = machine.inverse_kinematics_motion(pose, twist, rate, check_ranges=check_ranges)
        end = machine.inverse_kinematics_motion(pose[-1:], twist[-1:], rate[-1:], check_ranges=False)
        q, qd, qdd = _with_end(result, end)
        unwrap_wrist(q, previous_q)
        return ActuatorMotion(t, q, qd, qdd)


def unwrap_wrist(q: np.ndarray, previous_q: np.ndarray | None = None) -> None:
    """Make theta4 and theta6 continuous along a motion (the IK returns them in (-pi, pi]) and, with
    ``previous_q``, start at its turn. Each sample is shifted by a whole number of turns added once: a
    sample's value then depends on its own pose alone (np.unwrap's running sum of corrections, or a
    second shift, rounds differently with the path before it), so a move starts from the same bits
    whatever the profile of the one before."""
    for k in (3, 5):
        turns = np.round((np.unwrap(q[:, k]) - q[:, k]) / (2.0 * np.pi))
        if previous_q is not None:
            turns += round((previous_q[k] - (q[0, k] + 2.0 * np.pi * turns[0])) / (2.0 * np.pi))
        q[:, k] += 2.0 * np.pi * turns


@dataclass(frozen=True)
class PointToPointMove:
    """A synchronized rest-to-rest move in joint space (theta1, beta, alpha, th4..th6) or actuator space (q)."""

    start: tuple[float, ...]
    end: tuple[float, ...]
    speed_limits: tuple[float, ...]
    acceleration_limits: tuple[float, ...]
    space: str = "actuator"
    jerk_limits: tuple[float, ...] | None = None  # None: trapezoidal; six values: the S-curve

    def __post_init__(self) -> None:
        if self.space not in ("actuator", "joint"):
            raise InputError(f"space must be 'actuator' or 'joint', got {self.space!r}")
        for name in ("start", "end", "speed_limits", "acceleration_limits", "jerk_limits"):
            if getattr(self, name) is not None and len(getattr(self, name)) != 6:
                raise InputError(f"{name} must have 6 values")

    @property
    def profile(self) -> Profile:
        """The unit-distance profile every coordinate follows (scaled by its own travel)."""
        delta = np.subtract(self.end, self.start)
        jerk = None if self.jerk_limits is None else np.asarray(self.jerk_limits)
        return synchronized_profile(delta, np.asarray(self.speed_limits), np.asarray(self.acceleration_limits), jerk)

    def actuator_motion(self, machine: Machine, rate_hz: float, check_ranges: bool = True) -> ActuatorMotion:
        start, end = np.asarray(self.start, dtype=float), np.asarray(self.end, dtype=float)
        delta = end - start
        profile = self.profile
        t = sample_times(profile.duration, rate_hz)
        s, sd, sdd = profile.evaluate(t)
        x = start + s[:, None] * delta
        x[-1] = end  # the target itself (see LinearMove.tcp_samples)
        xd = sd[:, None] * delta
        xdd = sdd[:, None] * delta
        if self.space == "actuator":
            machine.direct_kinematics(x, check_ranges=check_ranges)
            return ActuatorMotion(t, x, xd, xdd)
        result = machine.joint_to_actuator_motion(x, xd, xdd, check_ranges=check_ranges)
        end = machine.joint_to_actuator_motion(x[-1:], xd[-1:], xdd[-1:], check_ranges=False)
        return ActuatorMotion(t, *_with_end(result, end))


def _with_end(result: Result, end: Result) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """q, qd, qdd of ``result`` with its last sample as ``end`` (that sample evaluated on its own): the
    compiled kernels' vector and scalar paths round a sample's last bit differently, so the batch's last
    sample would depend on the move's sample count; evaluated alone, a move's end is the same bits
    whatever its profile, and so is every sample of the next move (an edit of one move then leaves the
    others' samples, and their responses in a server's cache, as they were)."""
    out = []
    for prefix in ("q_", "qd_", "qdd_"):
        values = result.vector(prefix, Q_NAMES)
        values[-1] = end.vector(prefix, Q_NAMES)[0]
        out.append(values)
    return out[0], out[1], out[2]


#: The tool pointing down: F6 axes = Ry(90 deg) in world axes.
TOOL_DOWN = ((0.0, 0.0, 1.0), (0.0, 1.0, 0.0), (-1.0, 0.0, 0.0))
