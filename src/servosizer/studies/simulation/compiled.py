"""The compiled engine's side of a simulation: the grid, the cases' arrays, and the results.

A simulation is one lane of :func:`servosizer.runtime.closed_loop.run_engine`; a batch is many
lanes of the same task in lockstep, each with its own controller, gains, payload, friction and
motors. The plant is integrated by classical RK4 over each control period, in as many substeps as
the stiffest part needs (:mod:`.steps`): the smooth friction near rest (a viscous slope Mt0 / v on a motor of
inertia J, the rate Mt0 / (v J)) and, with continuous control, the servo (2 zeta w + w). The
substep h keeps h times that rate at or below ``STIFFNESS_PER_SUBSTEP`` (docs/simulation.md
gives the error this leaves).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from servosizer.motion.task_motion import TaskMotion
from servosizer.runtime import DriveParameters, DynamicsOptions, Friction, Machine, Result
from servosizer.runtime.closed_loop import CONTROLLER_CODES, Cases, EngineResult, Grid, run_engine
from servosizer.sizing.catalog import Motor

from ...io.errors import InputError
from .common import ControlSettings, Reference, SimulationError, SimulationResult, tracking_errors
from .controllers import Controller, Gains, PlantModel, make_controller
from .steps import refuse_too_many_steps, substeps_for, tick_times


@dataclass(frozen=True)
class Case:
    """One simulation of a batch; None keeps the nominal value (the command's)."""

    controller: str | None = None
    bandwidth_hz: float | None = None
    damping: float | None = None
    payload_kg: float | None = None  # the payload the plant carries (the controller assumes the task's)
    friction_speed_scale_rad_s: float | None = None  # the plant's smooth friction; 0: none
    motors: tuple[str, ...] | None = None


@dataclass
class Nominal:
    """What every case starts from: the controller, gains, motors, drive and friction of the command."""

    controller: str
    gains: Gains
    motors: list[Motor]
    drive: DriveParameters
    friction: Friction


def make_grid(machine: Machine, reference: Reference, ticks: np.ndarray, substeps: int) -> Grid:
    """The reference sampled on the stage grid of these ticks (kept on the reference for the next run)."""
    key = (ticks.size, float(ticks[0]), float(ticks[-1]), substeps, machine.identity)
    if key not in reference.grids:
        reference.grids[key] = _grid(machine, reference, ticks, substeps)
    return reference.grids[key]


def _at_ticks(machine: Machine, reference: Reference, ticks: np.ndarray) -> tuple[np.ndarray, np.ndarray, Result]:
    """The reference's positions and rates at the ticks and their direct kinematics, kept on the
    reference for the next run (a gain edit simulates the same task on the same ticks); read-only."""
    key = ("ticks", ticks.size, float(ticks[0]), float(ticks[-1]), machine.identity)
    if key not in reference.grids:
        q_ref, qd_ref = reference.position(ticks), reference.position(ticks, 1)
        wanted = machine.direct_kinematics(q_ref, check=False)
        for array in (q_ref, qd_ref, wanted.array):
            array.setflags(write=False)
        reference.grids[key] = (q_ref, qd_ref, wanted)
    return reference.grids[key]


def _grid(machine: Machine, reference: Reference, ticks: np.ndarray, substeps: int) -> Grid:
    times = Grid.stage_times(ticks, substeps)
    q_ref = reference.position(times)
    wanted = machine.direct_kinematics(reference.position(ticks), check=False)
    return Grid(
        tick_s=ticks,
        substeps=substeps,
        q_ref=q_ref,
        qd_ref=reference.position(times, 1),
        qdd_ref=reference.position(times, 2),
        payload_kg=reference.payloads_at(times).astype(float),
        tcp_ref_m=wanted.vector("tcp_"),
    )


def friction_rate_per_s(machine: Machine, drive: DriveParameters, friction: Friction, q0: np.ndarray) -> float:
    """The smooth friction's fastest rate near rest, max over motors of Mt0 / (v J) (1/s)."""
    if friction.mode != "smooth":
        return 0.0
    options = DynamicsOptions(drive=drive, friction=Friction.off())
    inertia = np.diag(machine.inertia_matrix(q0[None, :], options, coordinates="motor")[0])
    return float(np.max(np.asarray(drive.friction_torque_nm) / friction.speed_scale_rad_s / inertia))


def peak_curves(motors_per_case: list[list[Motor]]) -> tuple[np.ndarray, np.ndarray]:
    """(n, 6, points) speeds (rad/s) and peak torques (N·m), padded with each curve's last point."""
    curves = [[m.peak_curve for m in motors] for motors in motors_per_case]
    points = max(c.speed_rad_s.size for row in curves for c in row)
    speed = np.empty((len(curves), 6, points))
    torque = np.empty_like(speed)
    for i, row in enumerate(curves):
        for k, curve in enumerate(row):
            m = curve.speed_rad_s.size
            speed[i, k, :m], torque[i, k, :m] = curve.speed_rad_s, curve.torque_nm
            speed[i, k, m:], torque[i, k, m:] = curve.speed_rad_s[-1], curve.torque_nm[-1]
    return speed, torque


def _friction_block(machine: Machine, friction: Friction) -> np.ndarray:
    """The generated dynamics' friction block (one row) for this rule."""
    return DynamicsOptions(friction=friction).input_blocks(machine.model, 1)[1][0]


def _rotor_swap(drive: DriveParameters, nominal: list[Motor], motors: list[Motor]) -> DriveParameters:
    rotors = np.asarray(drive.shaft_inertia_kg_m2) + np.array(
        [b.rotor_inertia_kg_m2 - a.rotor_inertia_kg_m2 for a, b in zip(nominal, motors, strict=True)]
    )
    return drive.with_(shaft_inertia_kg_m2=tuple(rotors))


@dataclass
class _Lane:
    controller: int
    kp: np.ndarray
    kd: np.ndarray
    motor_set: tuple[str, ...]  # the key of its drive and motors (shared by many lanes)
    drive: DriveParameters
    motors: list[Motor]
    plant_payload_kg: float
    plant_friction: Friction
    rate_per_s: float
    describe: dict[str, object]


def _lanes(
    machine: Machine,
    reference: Reference,
    nominal: Nominal,
    cases: list[Case],
    catalog: dict[str, Motor] | None,
    control: ControlSettings,
) -> list[_Lane]:
    """Each case's controller, gains, drive and plant, from the nominal where the case is silent."""
    q0 = reference.position(reference.t[0])
    payload0 = reference.payload_at(reference.t[0])
    lanes = []
    drives: dict[tuple[str, ...], tuple[DriveParameters, list[Motor]]] = {}
    controllers: dict[tuple, Controller] = {}
    rates: dict[tuple, float] = {}
    for index, case in enumerate(cases):
        names = case.motors or tuple(m.name for m in nominal.motors)
        if names not in drives:
            if case.motors is None:
                drives[names] = (nominal.drive, nominal.motors)
            else:
                if catalog is None:
                    raise InputError(f"case {index}: motors need a catalog")
                unknown = [name for name in names if name not in catalog]
                if unknown:
                    raise InputError(
                        f"case {index}: motors: no motor {unknown[0]!r} in the catalog", field="motors", row=index
                    )
                motors = [catalog[name] for name in names]
                drives[names] = (_rotor_swap(nominal.drive, nominal.motors, motors), motors)
        drive, motors = drives[names]
        kind = case.controller or nominal.controller
        if kind not in CONTROLLER_CODES:
            raise InputError(f"case {index}: controller must be one of {sorted(CONTROLLER_CODES)}, got {kind!r}")
        gains = Gains(
            nominal.gains.bandwidth_hz if case.bandwidth_hz is None else case.bandwidth_hz,
            nominal.gains.damping if case.damping is None else case.damping,
        )
        key = (kind, gains, names)
        if kind == "unpowered":
            kp = kd = np.zeros(6)
            describe: dict[str, object] = {"controller": kind}
        else:
            if key not in controllers:
                model = PlantModel(machine, drive, nominal.friction)
                controllers[key] = make_controller(kind, model, gains, q0, payload0)
            made = controllers[key]
            kp, kd = made.engine_gains()
            describe = made.describe()
        if case.friction_speed_scale_rad_s is None:
            plant_friction = nominal.friction
        else:
            plant_friction = Friction.from_speed_scale(case.friction_speed_scale_rad_s, zero_means="off")
        if case.payload_kg is not None and not (case.payload_kg >= 0 and math.isfinite(case.payload_kg)):
            raise InputError(f"case {index}: payload_kg must be finite and >= 0, got {case.payload_kg}")
        rate_key = (names, plant_friction)
        if rate_key not in rates:
            rates[rate_key] = friction_rate_per_s(machine, drive, plant_friction, q0)
        rate = rates[rate_key]
        if not control.discrete and kind != "unpowered":
            rate += (2.0 * gains.damping + 1.0) * gains.omega_rad_s
        lanes.append(
            _Lane(
                CONTROLLER_CODES[kind],
                kp,
                kd,
                names,
                drive,
                motors,
                math.nan if case.payload_kg is None else float(case.payload_kg),
                plant_friction,
                rate,
                describe,
            )
        )
    return lanes


def _cases_arrays(
    machine: Machine, reference: Reference, lanes: list[_Lane], nominal: Nominal, control: ControlSettings
) -> Cases:
    """The engine's per-simulation arrays; what depends on the motors is made once per motor set."""
    n = len(lanes)
    q0, qd0 = reference.position(reference.t[0]), reference.position(reference.t[0], 1)
    first: dict[tuple[str, ...], _Lane] = {}
    for lane in lanes:
        first.setdefault(lane.motor_set, lane)
    sets = list(first)
    position = {key: k for k, key in enumerate(sets)}
    which = np.array([position[lane.motor_set] for lane in lanes])
    speed, torque = peak_curves([first[key].motors for key in sets])
    drive = np.array([first[key].drive.vector() for key in sets])
    motor_from_actuator = np.array([np.linalg.inv(first[key].drive.actuator_from_motor()) for key in sets])
    frictions = {f: _friction_block(machine, f) for f in {lane.plant_friction for lane in lanes} | {nominal.friction}}
    return Cases(
        controller=np.array([lane.controller for lane in lanes], dtype=np.int32),
        kp=np.array([lane.kp for lane in lanes]),
        kd=np.array([lane.kd for lane in lanes]),
        motor_from_actuator=motor_from_actuator[which],
        plant_drive=drive[which],
        plant_payload_kg=np.array([lane.plant_payload_kg for lane in lanes]),
        plant_friction=np.array([frictions[lane.plant_friction] for lane in lanes]),
        model_drive=drive[which],
        model_friction=np.tile(frictions[nominal.friction], (n, 1)),
        current_lag_s=np.full(n, control.current_lag_s if control.discrete else 0.0),
        curve_speed_rad_s=speed[which],
        curve_torque_nm=torque[which],
        saturate=np.ones(n, dtype=np.int32),
        q0=np.tile(q0, (n, 1)),
        qd0=np.tile(qd0, (n, 1)),
    )


@dataclass
class BatchRun:
    """A batch's engine results, per case, with the substeps each case ran at."""

    result: EngineResult
    reference: Reference
    substeps: np.ndarray  # (n,)
    ticks: np.ndarray
    lanes: list[_Lane]
    wall_time_s: float

    def duration_s(self) -> float:
        return float(self.ticks[-1] - self.ticks[0])


def run_cases(
    machine: Machine,
    task: TaskMotion,
    nominal: Nominal,
    cases: list[Case],
    control: ControlSettings,
    *,
    catalog: dict[str, Motor] | None = None,
    substeps: int | None = None,
    history: bool = False,
    threads: int | None = None,
    reference: Reference | None = None,
) -> BatchRun:
    """Every case over ``task`` on the compiled engine; cases that need the same substeps run in lockstep.
    ``reference``: the task's, when the caller keeps it (:meth:`Reference.from_task`) for several runs."""
    if not cases:
        raise InputError("a batch needs at least one case")
    reference = reference or Reference.from_task(task)
    lanes = _lanes(machine, reference, nominal, cases, catalog, control)
    per_case = np.array([substeps or substeps_for(lane.rate_per_s, control.period_s) for lane in lanes])
    rates = np.array([lane.rate_per_s for lane in lanes])
    scales = np.array([lane.plant_friction.speed_scale_rad_s for lane in lanes])
    refuse_too_many_steps(float(reference.t[-1] - reference.t[0]), control, per_case, rates, scales)
    ticks = tick_times(reference.t[0], reference.t[-1], control.period_s)
    arrays = _cases_arrays(machine, reference, lanes, nominal, control)
    n = len(lanes)
    result = EngineResult(
        history=None,
        tcp_error_peak_m=np.zeros(n),
        tcp_error_square_integral=np.zeros(n),
        saturated_s=np.zeros((n, 6)),
        torque_peak_nm=np.zeros((n, 6)),
        failed_tick=np.full(n, -1),
        evaluations=0,
    )
    wall = 0.0
    for count in np.unique(per_case):
        where = np.flatnonzero(per_case == count)
        grid = make_grid(machine, reference, ticks, int(count))
        subset = Cases(**{name: value[where] for name, value in vars(arrays).items()})
        started = time.perf_counter()
        part = run_engine(
            machine.library,
            grid,
            subset,
            discrete=control.discrete,
            delay=control.delay_samples,
            history=history,
            threads=threads,
            model_inputs=machine.model_inputs,
        )
        wall += time.perf_counter() - started
        for name in ("tcp_error_peak_m", "tcp_error_square_integral", "saturated_s", "torque_peak_nm", "failed_tick"):
            getattr(result, name)[where] = getattr(part, name)
        if part.history is not None:
            if result.history is None:
                result.history = {k: np.zeros((ticks.size, n, 6)) for k in part.history}
            for k, v in part.history.items():
                result.history[k][:, where] = v
        result.evaluations = max(result.evaluations, part.evaluations)
    return BatchRun(result, reference, per_case, ticks, lanes, wall)


def simulate_compiled(
    machine: Machine,
    task: TaskMotion,
    nominal: Nominal,
    control: ControlSettings,
    substeps: int | None = None,
    reference: Reference | None = None,
) -> SimulationResult:
    """One simulation on the compiled engine, with its history at every tick."""
    run = run_cases(
        machine, task, nominal, [Case()], control, substeps=substeps, history=True, threads=1, reference=reference
    )
    history = run.result.history
    assert history is not None
    failed = int(run.result.failed_tick[0])
    if failed >= 0:
        raise SimulationError(
            f"at t = {run.ticks[failed]:.4f} s the simulated state leaves the workspace (the loops cannot be "
            f"closed): q = {np.round(history['q'][failed, 0], 5).tolist()}"
        )
    reference = run.reference
    t = run.ticks
    q = history["q"][:, 0]
    q_ref, qd_ref, wanted = _at_ticks(machine, reference, t)
    tcp_error, orientation_error = tracking_errors(machine, q, q_ref, wanted)
    count = int(run.substeps[0])
    return SimulationResult(
        task=task,
        controller=run.lanes[0].describe,
        t=t,
        q=q,
        qd=history["qd"][:, 0],
        q_ref=q_ref,
        qd_ref=qd_ref,
        torque_command_nm=history["command_nm"][:, 0],
        torque_nm=history["torque_nm"][:, 0],
        torque_limit_nm=history["limit_nm"][:, 0],
        motor_speed_rad_s=history["motor_speed_rad_s"][:, 0],
        tcp_error_m=tcp_error,
        orientation_error_rad=orientation_error,
        integrator={
            "engine": "compiled",
            "method": "RK4",
            **control.describe(),
            "substeps": count,
            "step_s": control.period_s / count,
            "stiffest_rate_per_s": run.lanes[0].rate_per_s,
            "rhs_evaluations": run.result.evaluations,
            **friction_record(nominal.friction),
        },
        wall_time_s=run.wall_time_s,
        motors=[m.name for m in nominal.motors],
    )


def friction_record(friction: Friction) -> dict[str, object]:
    """The plant's friction as a simulation's record says it."""
    rule = "smooth: Mt0 w / sqrt(w^2 + v^2)" if friction.mode == "smooth" else friction.mode
    return {"friction": rule, "friction_speed_scale_rad_s": friction.speed_scale_rad_s}
