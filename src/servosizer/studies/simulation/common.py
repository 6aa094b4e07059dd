"""What both simulation engines share: the reference as a function of time, the drive's control
settings, the result of one simulation and the tracking errors."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import BPoly

from servosizer.motion.task_motion import TaskMotion
from servosizer.runtime import Machine, Result

from ...io.errors import InputError


class SimulationError(RuntimeError):
    """An integration that cannot go on (the state leaves the workspace, the solver gives up)."""


@dataclass(frozen=True)
class ControlSettings:
    """How the drive runs its loop: discrete (sampled, one sample of delay, zero-order-hold torque,
    an optional first-order current-loop lag) or continuous (the command at every instant)."""

    discrete: bool = True
    sample_rate_hz: float = 1000.0
    delay_samples: int = 1
    current_loop_hz: float | None = None

    def __post_init__(self) -> None:
        if not (self.sample_rate_hz > 0 and math.isfinite(self.sample_rate_hz)):
            raise InputError(f"the control sample rate must be > 0 Hz, got {self.sample_rate_hz}")
        if self.delay_samples not in (0, 1):
            raise InputError(f"the control delay must be 0 or 1 sample, got {self.delay_samples}")
        if self.current_loop_hz is not None and not (self.current_loop_hz > 0 and math.isfinite(self.current_loop_hz)):
            raise InputError(f"the current loop's bandwidth must be > 0 Hz, got {self.current_loop_hz}")
        if not self.discrete and (self.current_loop_hz is not None or self.delay_samples != 1):
            raise InputError("the current-loop lag and the delay belong to the discrete control")

    @property
    def period_s(self) -> float:
        return 1.0 / self.sample_rate_hz

    @property
    def current_lag_s(self) -> float:
        """The current loop's time constant (s), 0 without one."""
        return 0.0 if self.current_loop_hz is None else 1.0 / (2.0 * math.pi * self.current_loop_hz)

    def describe(self) -> dict[str, object]:
        if not self.discrete:
            return {"control": "continuous"}
        return {
            "control": "discrete",
            "sample_rate_hz": self.sample_rate_hz,
            "delay_samples": self.delay_samples,
            "current_loop_hz": self.current_loop_hz,
        }


def quintic_hermite(t: np.ndarray, data: np.ndarray) -> BPoly:
    """The C2 piecewise quintic through (value, first, second derivative) at each time: ``data`` (N, 3, ...).

    The interpolant of ``BPoly.from_derivatives(t, data)``, its Bernstein coefficients written at once
    for every interval (scipy builds them interval by interval, 0.2-0.5 s for a 3.6 s cycle at 1 kHz):
    with h the interval, c0 = y0, c1 = y0 + h y0'/5, c2 = y0 + 2h y0'/5 + h² y0''/20, and c5..c3 the same
    from the interval's end with -h (the end derivatives of a degree-5 Bernstein polynomial).
    """
    h = np.diff(t).reshape(-1, *([1] * (data.ndim - 2)))
    y0, d0, a0 = data[:-1, 0], data[:-1, 1], data[:-1, 2]
    y1, d1, a1 = data[1:, 0], data[1:, 1], data[1:, 2]
    coefficients = [
        y0,
        y0 + h * d0 / 5,
        y0 + 2 * h * d0 / 5 + h**2 * a0 / 20,
        y1 - 2 * h * d1 / 5 + h**2 * a1 / 20,
        y1 - h * d1 / 5,
        y1,
    ]
    return BPoly(np.stack(coefficients), t)


@dataclass
class Reference:
    """The task's motion as a C2 function of time; ``grids`` keeps it sampled on the engine's grids
    (by ticks and substeps) for the next simulation of the same task."""

    t: np.ndarray
    position: BPoly
    payload_t: np.ndarray
    payload_kg: np.ndarray
    grids: dict = field(default_factory=dict, repr=False, compare=False)

    @classmethod
    def from_task(cls, task: TaskMotion) -> Reference:
        keep = np.concatenate([[True], np.diff(task.t) > 0])  # one sample per time (boundaries appear twice)
        t = task.t[keep]
        data = np.stack([task.q[keep], task.qd[keep], task.qdd[keep]], axis=1)
        starts = np.array([s.start_s for s in task.segments])
        payloads = np.array([s.payload_kg for s in task.segments])
        return cls(t, quintic_hermite(t, data), starts, payloads)

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return self.position(t), self.position(t, 1), self.position(t, 2)

    def payload_at(self, t: float) -> float:
        k = int(np.searchsorted(self.payload_t, t, side="right")) - 1
        return float(self.payload_kg[max(k, 0)])

    def payloads_at(self, t: np.ndarray) -> np.ndarray:
        """The task's payload (kg) at each time."""
        k = np.searchsorted(self.payload_t, t, side="right") - 1
        return self.payload_kg[np.maximum(k, 0)]


@dataclass
class SimulationResult:
    task: TaskMotion
    controller: dict[str, object]
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    q_ref: np.ndarray
    qd_ref: np.ndarray
    torque_command_nm: np.ndarray
    torque_nm: np.ndarray
    torque_limit_nm: np.ndarray
    motor_speed_rad_s: np.ndarray
    tcp_error_m: np.ndarray
    orientation_error_rad: np.ndarray
    integrator: dict[str, object]
    wall_time_s: float
    motors: list[str] = field(default_factory=list)

    @property
    def saturated(self) -> np.ndarray:
        return np.abs(self.torque_command_nm) > self.torque_limit_nm * (1 + 1e-12)

    def saturation_events(self) -> list[list[tuple[float, float]]]:
        """Per motor, the (start, end) times (s) of each run of saturated samples."""
        events: list[list[tuple[float, float]]] = []
        for k in range(6):
            mask = self.saturated[:, k].astype(int)
            edges = np.flatnonzero(np.diff(np.concatenate([[0], mask, [0]])))
            events.append(
                [(float(self.t[a]), float(self.t[b - 1])) for a, b in zip(edges[::2], edges[1::2], strict=True)]
            )
        return events

    def saturation_time_s(self) -> np.ndarray:
        """Per motor, the time the command exceeds the motor's envelope (trapezoidal over the samples)."""
        return np.trapezoid(self.saturated.astype(float), self.t, axis=0)


def tracking_errors(
    machine: Machine, q: np.ndarray, q_ref: np.ndarray, wanted: Result | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """The TCP position error (m) and orientation error angle (rad) of q against q_ref, per sample
    (``wanted``: q_ref's direct kinematics, when kept)."""
    actual = machine.direct_kinematics(q, check=False)
    wanted = machine.direct_kinematics(q_ref, check=False) if wanted is None else wanted
    tcp_error = np.linalg.norm(actual.vector("tcp_") - wanted.vector("tcp_"), axis=1)
    relative = np.einsum("nji,njk->nik", wanted.rotation(), actual.rotation())
    skew = relative - relative.transpose(0, 2, 1)
    sin_angle = 0.5 * np.linalg.norm(np.stack([skew[:, 2, 1], skew[:, 0, 2], skew[:, 1, 0]], axis=1), axis=1)
    cos_angle = 0.5 * (np.trace(relative, axis1=1, axis2=2) - 1.0)
    return tcp_error, np.arctan2(sin_angle, cos_angle)
