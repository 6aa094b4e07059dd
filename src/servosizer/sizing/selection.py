"""Motor selection: for every axis the smallest catalog motor that passes every check on all tasks.

A candidate's own rotor inertia goes into the dynamics (a runtime input of the
compiled code: no rebuild); the selection repeats with the chosen motors'
inertias until the choice no longer changes.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..drives import DriveParameters
from ..machine import Machine, Result
from .catalog import Catalog, Motor
from .motor_checks import ADVISORY, AxisDemand, CheckResult, check_motor
from .tasks import TaskMotion

AXES = ("M1", "M2", "M3", "M4", "M5", "M6")


class SizingError(ValueError):
    """A selection that cannot be completed (e.g. it does not settle)."""


@dataclass(frozen=True)
class SizingOptions:
    """Limits and model choices of a sizing run."""

    inertia_ratio_max: float = 10.0
    friction_speed_scale_rad_s: float = 0.0  # 0: the paper's sign rule
    max_iterations: int = 12

    def __post_init__(self) -> None:
        if not self.inertia_ratio_max > 0:
            raise ValueError(f"inertia_ratio_max must be > 0, got {self.inertia_ratio_max}")


@dataclass
class TaskDynamics:
    """One task's inverse dynamics with a given set of rotor inertias."""

    task: TaskMotion
    result: Result
    load_inertia_kg_m2: np.ndarray  # (N, 6): reflected to each motor with the others held, rotor excluded
    held: Result  # the start and end poses held at rest (static torques and friction bands)

    def demand(self, axis: int, torque_nm: np.ndarray | None = None) -> AxisDemand:
        """Axis ``axis``'s demand; ``torque_nm`` replaces the torque (a candidate's own rotor)."""
        r = self.result
        n = str(axis + 1)
        speed = r[f"w{n}"]
        at_rest = (speed == 0.0) & (r[f"wd{n}"] == 0.0)
        worst = np.abs(r[f"M{n}"]) + r[f"band{n}"]
        held = np.abs(self.held[f"M{n}"]) + self.held[f"band{n}"]
        t = self.task.t
        return AxisDemand(
            t_s=self.task.t,
            torque_nm=r[f"M{n}"] if torque_nm is None else torque_nm,
            band_nm=r[f"band{n}"],
            speed_rad_s=speed,
            at_rest=at_rest,
            load_inertia_kg_m2=self.load_inertia_kg_m2[:, axis],
            repeat=self.task.repeat,
            hold_t_s=np.concatenate([t[at_rest], t[[0, -1]]]),
            hold_torque_nm=np.concatenate([worst[at_rest], held]),
        )


@dataclass(frozen=True)
class Candidate:
    """A motor tried on an axis: its checks on every task."""

    motor: Motor
    checks: dict[str, dict[str, CheckResult]]  # task name -> check -> result

    @property
    def failures(self) -> list[tuple[str, CheckResult]]:
        """(task, check) pairs that fail, advisory checks left out."""
        return [
            (task, result)
            for task, results in self.checks.items()
            for result in results.values()
            if not result.passed and not result.advisory
        ]

    @property
    def passed(self) -> bool:
        return not self.failures

    @property
    def binding(self) -> tuple[str, CheckResult]:
        """The deciding (task, check): the highest utilisation among the non-advisory checks."""
        pairs = [
            (task, result)
            for task, results in self.checks.items()
            for result in results.values()
            if not result.advisory
        ]
        return max(pairs, key=lambda pair: pair[1].utilisation)


@dataclass(frozen=True)
class AxisSelection:
    axis: str
    candidates: tuple[Candidate, ...]  # every catalog motor, smallest first

    @property
    def chosen(self) -> Candidate | None:
        return next((c for c in self.candidates if c.passed), None)

    @property
    def runner_up(self) -> Candidate | None:
        passing = [c for c in self.candidates if c.passed]
        return passing[1] if len(passing) > 1 else None

    @property
    def rejected_smaller(self) -> list[Candidate]:
        """Motors smaller than the chosen one, each failing at least one check."""
        chosen = self.chosen
        out = []
        for candidate in self.candidates:
            if candidate is chosen:
                break
            out.append(candidate)
        return out


@dataclass
class Sizing:
    selections: list[AxisSelection]
    dynamics: list[TaskDynamics]  # with the chosen motors' rotor inertias
    drive: DriveParameters  # the drive parameters of the final evaluation
    history: list[tuple[str | None, ...]]  # the choice after each iteration
    catalog: Catalog
    options: SizingOptions

    @property
    def complete(self) -> bool:
        return all(s.chosen is not None for s in self.selections)


def transmission_inertia(machine: Machine) -> np.ndarray:
    drives = machine.model.spec.drives
    return np.array(drives.screws.transmission_inertia_kg_m2 + drives.wrist.transmission_inertia_kg_m2)


def drive_for_motors(machine: Machine, motors: list[Motor], base: DriveParameters | None = None) -> DriveParameters:
    """``base`` (default: the model's drives) with J = transmission + each motor's rotor inertia."""
    base = base or DriveParameters.from_model(machine.model)
    rotors = transmission_inertia(machine) + np.array([m.rotor_inertia_kg_m2 for m in motors])
    return base.with_(rotor_inertia_kg_m2=tuple(rotors))


def evaluate_task(
    machine: Machine, task: TaskMotion, drive: DriveParameters, options: SizingOptions, transmission: np.ndarray
) -> TaskDynamics:
    """Inverse dynamics of a task and each axis's reflected load inertia (its own rotor left out)."""
    kwargs = {
        "payload_kg": task.payload_kg,
        "friction_speed_scale_rad_s": options.friction_speed_scale_rad_s,
        "check_ranges": False,
    }
    result = machine.inverse_dynamics(task.q, task.qd, task.qdd, drive=drive, **kwargs)
    g = drive.actuator_from_motor()
    load = np.empty((task.t.size, 6))
    rotors = np.asarray(drive.rotor_inertia_kg_m2, dtype=float)
    for axis in range(6):
        # The diagonal of the mass matrix in motor coordinates, the axis's rotor replaced by its
        # transmission alone: the inertia its motor drives with the other motors held.
        without_rotor = rotors.copy()
        without_rotor[axis] = transmission[axis]
        jac = machine.motor_torque_jacobians(
            task.q,
            task.qd,
            task.qdd,
            blocks=("qdd",),
            drive=drive.with_(rotor_inertia_kg_m2=tuple(without_rotor)),
            check=False,
            **kwargs,
        )["qdd"]
        load[:, axis] = jac[:, axis, :] @ g[:, axis]
    ends = [0, -1]
    zero = np.zeros((2, 6))
    held = machine.inverse_dynamics(
        task.q[ends], zero, zero, drive=drive, **{**kwargs, "payload_kg": task.payload_kg[ends]}
    )
    return TaskDynamics(task, result, load, held)


def select_motors(
    machine: Machine,
    tasks: list[TaskMotion],
    catalog: Catalog,
    options: SizingOptions | None = None,
    on_iteration: Callable[[int, tuple[str | None, ...]], None] | None = None,
    base_drive: DriveParameters | None = None,
) -> Sizing:
    """Choose a motor per axis, feeding the choice's rotor inertia back until it settles.

    ``base_drive`` replaces the model's leads, reduction and friction (a drive design under study);
    its rotor inertias are the starting point.
    """
    options = options or SizingOptions()
    base = base_drive or DriveParameters.from_model(machine.model)
    transmission = transmission_inertia(machine)
    model_rotors = np.asarray(base.rotor_inertia_kg_m2, dtype=float)
    rotors = model_rotors.copy()
    history: list[tuple[str | None, ...]] = []
    for iteration in range(options.max_iterations):
        drive = base.with_(rotor_inertia_kg_m2=tuple(rotors))
        dynamics = [evaluate_task(machine, task, drive, options, transmission) for task in tasks]
        selections = [_select_axis(machine, dynamics, catalog, options, drive, transmission, axis) for axis in range(6)]
        choice = tuple(s.chosen.motor.name if s.chosen else None for s in selections)
        if on_iteration is not None:
            on_iteration(iteration, choice)
        if history and choice == history[-1]:
            history.append(choice)
            return Sizing(selections, dynamics, drive, history, catalog, options)
        if choice in history:
            raise SizingError(
                f"the selection does not settle: it returns to {_describe(choice)} after {_describe(history[-1])}"
            )
        history.append(choice)
        rotors = np.array(
            [
                transmission[k] + s.chosen.motor.rotor_inertia_kg_m2 if s.chosen else model_rotors[k]
                for k, s in enumerate(selections)
            ]
        )
    raise SizingError(f"the selection did not settle in {options.max_iterations} iterations: {history}")


def _describe(choice: tuple[str | None, ...]) -> str:
    return ", ".join(f"{axis}={name or 'none'}" for axis, name in zip(AXES, choice, strict=True))


def _select_axis(
    machine: Machine,
    dynamics: list[TaskDynamics],
    catalog: Catalog,
    options: SizingOptions,
    drive: DriveParameters,
    transmission: np.ndarray,
    axis: int,
) -> AxisSelection:
    candidates = []
    for motor in catalog.motors:
        rotors = np.asarray(drive.rotor_inertia_kg_m2, dtype=float).copy()
        rotors[axis] = transmission[axis] + motor.rotor_inertia_kg_m2
        candidate_drive = drive.with_(rotor_inertia_kg_m2=tuple(rotors))
        checks: dict[str, dict[str, CheckResult]] = {}
        for task_dynamics in dynamics:
            task = task_dynamics.task
            torque = machine.motor_torques(
                task.q,
                task.qd,
                task.qdd,
                drive=candidate_drive,
                payload_kg=task.payload_kg,
                friction_speed_scale_rad_s=options.friction_speed_scale_rad_s,
                check=False,
            )[:, axis]
            checks[task.name] = check_motor(motor, task_dynamics.demand(axis, torque), options.inertia_ratio_max)
        candidates.append(Candidate(motor, checks))
    return AxisSelection(AXES[axis], tuple(candidates))


__all__ = ["ADVISORY", "AXES", "AxisSelection", "Candidate", "Sizing", "SizingError", "SizingOptions", "select_motors"]
