"""Controllers for the simulation: independent-joint PD, PD with feed-forward, computed torque.

All act on the motors: they return motor torques (N·m) for a batch of states (k, 6) at one time,
given the reference (q, qd, qdd) at that time. Gains come from one bandwidth and damping ratio:
per motor Kp = J w^2, Kd = 2 zeta w J in motor angles with J the motor-space inertia at the start
(PD), or Kp = w^2, Kd = 2 zeta w on the error dynamics (computed torque).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from servosizer.runtime import DriveParameters, DynamicsOptions, Friction, Machine

from ...io.errors import InputError

CONTROLLERS = ("pd", "pd-ff", "computed-torque")


@dataclass(frozen=True)
class Gains:
    bandwidth_hz: float = 10.0
    damping: float = 1.0

    def __post_init__(self) -> None:
        if not self.bandwidth_hz > 0 or not math.isfinite(self.bandwidth_hz):
            raise InputError(f"controller bandwidth must be > 0 Hz, got {self.bandwidth_hz}")
        if not self.damping > 0:
            raise InputError(f"controller damping ratio must be > 0, got {self.damping}")

    @property
    def omega_rad_s(self) -> float:
        return 2.0 * math.pi * self.bandwidth_hz


@dataclass
class PlantModel:
    """What a model-based controller knows: the machine, drive, payload and friction it assumes."""

    machine: Machine
    drive: DriveParameters
    friction: Friction

    def options(self, payload_kg: float | np.ndarray) -> DynamicsOptions:
        return DynamicsOptions(drive=self.drive, payload_kg=payload_kg, friction=self.friction)


class Controller:
    """Base: ``torque(q, qd, q_ref, qd_ref, qdd_ref, payload_kg, a, b)``; a, b = the plant's A(q), b(q, qd)."""

    name = "base"
    uses_model = False

    def __init__(self, model: PlantModel, gains: Gains, q_start: np.ndarray, payload_kg: float) -> None:
        self.model = model
        self.gains = gains
        drive = model.drive
        self.motor_from_actuator = np.linalg.inv(drive.actuator_from_motor())
        inertia = model.machine.inertia_matrix(q_start[None, :], model.options(payload_kg), coordinates="motor")[0]
        w = gains.omega_rad_s
        self.motor_inertia_kg_m2 = np.diag(inertia).copy()
        self.kp_motor = self.motor_inertia_kg_m2 * w**2
        self.kd_motor = 2.0 * gains.damping * w * self.motor_inertia_kg_m2

    def describe(self) -> dict[str, object]:
        return {
            "controller": self.name,
            "bandwidth_hz": self.gains.bandwidth_hz,
            "damping": self.gains.damping,
            "kp_nm_per_rad": self.kp_motor.tolist(),
            "kd_nm_s_per_rad": self.kd_motor.tolist(),
        }

    def engine_gains(self) -> tuple[np.ndarray, np.ndarray]:
        """(Kp, Kd) per axis as the compiled engine takes them: on the motor angles (N·m/rad, N·m·s/rad)."""
        return self.kp_motor, self.kd_motor

    def _pd(self, q, qd, q_ref, qd_ref) -> np.ndarray:
        error = (q_ref - q) @ self.motor_from_actuator.T
        error_rate = (qd_ref - qd) @ self.motor_from_actuator.T
        return self.kp_motor * error + self.kd_motor * error_rate

    def torque(self, q, qd, q_ref, qd_ref, qdd_ref, payload_kg, a, b) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError


class PD(Controller):
    """Independent-joint PD on the motor angles, no model."""

    name = "pd"

    def torque(self, q, qd, q_ref, qd_ref, qdd_ref, payload_kg, a, b) -> np.ndarray:
        return self._pd(q, qd, q_ref, qd_ref)


class PDFeedForward(Controller):
    """PD plus the inverse dynamics of the reference (the model's torque for the planned motion)."""

    name = "pd-ff"

    def torque(self, q, qd, q_ref, qd_ref, qdd_ref, payload_kg, a, b) -> np.ndarray:
        model = self.model
        feed_forward = model.machine.motor_torques(
            q_ref[None, :], qd_ref[None, :], qdd_ref[None, :], model.options(payload_kg), check=False
        )
        return feed_forward + self._pd(q, qd, q_ref, qd_ref)


class ComputedTorque(Controller):
    """tau = A(q) (qdd_ref + Kd e' + Kp e) + b(q, qd): exact linearisation with the plant's own model."""

    name = "computed-torque"
    uses_model = True

    def describe(self) -> dict[str, object]:
        w = self.gains.omega_rad_s
        return {
            "controller": self.name,
            "bandwidth_hz": self.gains.bandwidth_hz,
            "damping": self.gains.damping,
            "kp_1_per_s2": w**2,
            "kd_1_per_s": 2.0 * self.gains.damping * w,
        }

    def engine_gains(self) -> tuple[np.ndarray, np.ndarray]:
        """(Kp, Kd) per axis on the error dynamics (1/s², 1/s)."""
        w = self.gains.omega_rad_s
        return np.full(6, w**2), np.full(6, 2.0 * self.gains.damping * w)

    def torque(self, q, qd, q_ref, qd_ref, qdd_ref, payload_kg, a, b) -> np.ndarray:
        w = self.gains.omega_rad_s
        command = qdd_ref + 2.0 * self.gains.damping * w * (qd_ref - qd) + w**2 * (q_ref - q)
        return np.einsum("kij,kj->ki", a, command) + b


def make_controller(name: str, model: PlantModel, gains: Gains, q_start: np.ndarray, payload_kg: float) -> Controller:
    classes = {"pd": PD, "pd-ff": PDFeedForward, "computed-torque": ComputedTorque}
    if name not in classes:
        raise InputError(f"controller must be one of {CONTROLLERS}, got {name!r}")
    return classes[name](model, gains, q_start, payload_kg)
