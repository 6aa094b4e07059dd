"""What each axis asks of its motor over a task: the inverse dynamics turned into axis demands.

The one place an :class:`AxisDemand` is assembled from the compiled dynamics' columns.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from ..motion.task_motion import TaskMotion
from ..runtime import DriveParameters, DynamicsOptions, Friction, Machine, Result
from .catalog import Motor
from .check_result import AxisDemand, rms

if TYPE_CHECKING:
    from .response_cache import ResponseCache


def axis_demand(
    result: Result,
    axis: int,
    t_s: np.ndarray,
    *,
    torque_nm: np.ndarray | None = None,
    load_inertia_kg_m2: np.ndarray | None = None,
    repeat: bool = False,
    held: Result | None = None,
    hold_scale: float = 1.0,
) -> AxisDemand:
    """Axis ``axis``'s demand from an inverse-dynamics result over the times ``t_s``.

    ``torque_nm`` replaces the torque (a candidate motor's own rotor); ``held`` adds the states
    held at rest (the task's start and end poses) to the rest samples of the holding check;
    ``hold_scale`` multiplies the torques at rest (1 / efficiency with the efficiency loss model).
    """
    n = str(axis + 1)
    speed = result[f"w{n}"]
    at_rest = (speed == 0.0) & (result[f"wd{n}"] == 0.0)
    worst = np.abs(result[f"M{n}"]) + result[f"band{n}"]
    hold_t, hold_torque = t_s[at_rest], worst[at_rest]
    if held is not None:
        hold_t = np.concatenate([hold_t, t_s[[0, -1]]])
        hold_torque = np.concatenate([hold_torque, np.abs(held[f"M{n}"]) + held[f"band{n}"]])
    return AxisDemand(
        t_s=t_s,
        torque_nm=result[f"M{n}"] if torque_nm is None else torque_nm,
        band_nm=result[f"band{n}"],
        speed_rad_s=speed,
        at_rest=at_rest,
        load_inertia_kg_m2=np.zeros(t_s.size) if load_inertia_kg_m2 is None else load_inertia_kg_m2,
        repeat=repeat,
        hold_t_s=hold_t,
        hold_torque_nm=hold_torque * hold_scale,
    )


@dataclass
class TaskDynamics:
    """One task's inverse dynamics with a given set of rotor inertias."""

    task: TaskMotion
    result: Result
    load_inertia_kg_m2: np.ndarray  # (N, 6): reflected to each motor with the others held, rotor excluded
    held: Result  # the start and end poses held at rest (static torques and friction bands)

    def demand(self, axis: int, torque_nm: np.ndarray | None = None) -> AxisDemand:
        """Axis ``axis``'s demand; ``torque_nm`` replaces the torque (a candidate's own rotor)."""
        return axis_demand(
            self.result,
            axis,
            self.task.t,
            torque_nm=torque_nm,
            load_inertia_kg_m2=self.load_inertia_kg_m2[:, axis],
            repeat=self.task.repeat,
            held=self.held,
        )

    def options(self, drive: DriveParameters, friction: Friction) -> DynamicsOptions:
        """The dynamics options of this task's samples: the drive, the payload per sample, the friction."""
        return DynamicsOptions(drive=drive, payload_kg=self.task.payload_kg, friction=friction, motion=True)


def transmission_inertia(machine: Machine) -> np.ndarray:
    """Each drive's inertia at the motor shaft without the motor's rotor (kg·m²)."""
    drives = machine.model.spec.drives
    return np.array(drives.screws.transmission_inertia_kg_m2 + drives.wrist.transmission_inertia_kg_m2)


def drive_for_motors(machine: Machine, motors: list[Motor], base: DriveParameters | None = None) -> DriveParameters:
    """``base`` (default: the model's drives) with J = transmission + each motor's rotor inertia."""
    base = base or DriveParameters.from_model(machine.model)
    rotors = transmission_inertia(machine) + np.array([m.rotor_inertia_kg_m2 for m in motors])
    return base.with_(shaft_inertia_kg_m2=tuple(rotors))


def evaluate_task(
    machine: Machine,
    task: TaskMotion,
    drive: DriveParameters,
    friction: Friction,
    transmission: np.ndarray,
    load_inertia_kg_m2: np.ndarray | None = None,
) -> TaskDynamics:
    """Inverse dynamics of a task and each axis's reflected load inertia (its own rotor left out);
    ``load_inertia_kg_m2`` (N, 6), when already known, is taken as it is."""
    options = DynamicsOptions(drive=drive, payload_kg=task.payload_kg, friction=friction, motion=True)
    result = machine.inverse_dynamics(task.q, task.qd, task.qdd, options, check_ranges=False)
    g = drive.actuator_from_motor()
    load = np.empty((task.t.size, 6)) if load_inertia_kg_m2 is None else load_inertia_kg_m2
    rotors = np.asarray(drive.shaft_inertia_kg_m2, dtype=float)
    for axis in range(6 if load_inertia_kg_m2 is None else 0):
        # The diagonal of the mass matrix in motor coordinates, the axis's rotor replaced by its
        # transmission alone: the inertia its motor drives with the other motors held.
        without_rotor = rotors.copy()
        without_rotor[axis] = transmission[axis]
        jac = machine.motor_torque_jacobians(
            task.q,
            task.qd,
            task.qdd,
            options.with_(drive=drive.with_(shaft_inertia_kg_m2=tuple(without_rotor))),
            blocks=("qdd",),
            check=False,
            check_ranges=False,
        )["qdd"]
        load[:, axis] = jac[:, axis, :] @ g[:, axis]
    ends = [0, -1]
    zero = np.zeros((2, 6))
    held = machine.inverse_dynamics(
        task.q[ends], zero, zero, options.with_(payload_kg=task.payload_kg[ends], motion=False), check_ranges=False
    )
    return TaskDynamics(task, result, load, held)


def kept_task_dynamics(
    cache: ResponseCache,
    machine: Machine,
    task: TaskMotion,
    task_digest: bytes,
    drive: DriveParameters,
    friction: Friction,
    transmission: np.ndarray,
    load_inertia_kg_m2: np.ndarray | None,
) -> TaskDynamics:
    """:func:`evaluate_task`, kept in ``cache`` by all it depends on (the task's samples by ``task_digest``,
    the drive, friction, transmission and load inertias): a task left unedited is evaluated once. The
    result is shared with the cache, never to be changed in place."""

    def compute() -> TaskDynamics:
        return evaluate_task(machine, task, drive, friction, transmission, load_inertia_kg_m2)

    if load_inertia_kg_m2 is None:
        return compute()
    load = np.ascontiguousarray(load_inertia_kg_m2, dtype=np.float64)
    key = (
        "task dynamics",
        machine.identity,
        task_digest,
        drive,
        friction,
        np.asarray(transmission, dtype=np.float64).tobytes(),
        hashlib.blake2b(load.tobytes(), digest_size=16).digest(),
    )
    kept: TaskDynamics = cache.value(key, compute, _dynamics_bytes)  # type: ignore[assignment]
    return replace(kept, task=task, load_inertia_kg_m2=load_inertia_kg_m2)


def _dynamics_bytes(dynamics: object) -> int:
    d: TaskDynamics = dynamics  # type: ignore[assignment]
    return d.result.array.nbytes + d.load_inertia_kg_m2.nbytes + d.held.array.nbytes


def axis_figures(dynamics: list[TaskDynamics], axis: int) -> dict[str, float]:
    """Peak |torque|, RMS torque (worst task) and peak |speed| of an axis over the tasks."""
    n = str(axis + 1)
    peak_torque = max(float(np.abs(d.result[f"M{n}"]).max()) for d in dynamics)
    peak_worst = max(float((np.abs(d.result[f"M{n}"]) + d.result[f"band{n}"]).max()) for d in dynamics)
    rms_torque = max(rms(d.task.t, d.result[f"M{n}"]) for d in dynamics)
    peak_speed = max(float(np.abs(d.result[f"w{n}"]).max()) for d in dynamics)
    return {
        "peak_torque_nm": peak_torque,
        "peak_torque_with_band_nm": peak_worst,
        "rms_torque_nm": rms_torque,
        "peak_speed_rad_s": peak_speed,
    }
