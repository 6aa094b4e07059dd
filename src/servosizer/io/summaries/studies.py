"""The summary.json of the studies: a simulation, a batch of simulations, an optimisation, a sweep."""

from __future__ import annotations

from typing import Any

from pydantic import ConfigDict, Field

from .common import DriveRecord, ModelRecord, Record


class ControllerRecord(Record):
    model_config = ConfigDict(extra="allow")

    controller: str
    bandwidth_hz: float
    damping: float


class MotorRunRecord(Record):
    motor: str
    peak_torque_nm: float
    rms_torque_nm: float
    peak_speed_rad_s: float
    saturation_time_s: float
    saturation_events_s: list[list[float]] = Field(description="[start, end] of each stretch at the peak curve")


class SimulationTaskRecord(Record):
    """One task simulated: tracking errors, each motor's torques and saturation, the integrator."""

    task: str
    duration_s: float
    samples: int
    tcp_error_peak_m: float
    tcp_error_rms_m: float
    orientation_error_peak_rad: float
    coordinate_error_peak: dict[str, float]
    motors: dict[str, MotorRunRecord]
    wall_time_s: float
    simulated_s_per_wall_s: float | None
    integrator: dict[str, Any]


class SimulationSummary(Record):
    """The summary.json of ``servosizer simulate``."""

    servosizer_version: str
    model: ModelRecord
    task_file: str
    motors_from: str
    controller: ControllerRecord
    tasks: list[SimulationTaskRecord]
    drive: DriveRecord


class BestCaseRecord(Record):
    case: int
    controller: str
    bandwidth_hz: float
    damping: float
    tcp_error_peak_m: float


class BatchSummary(Record):
    """The summary.json of ``servosizer simulate --batch``."""

    servosizer_version: str
    model: ModelRecord
    task_file: str
    motors_from: str
    cases_file: str
    cases: int
    failed_cases: list[int]
    settings: dict[str, Any]
    simulated_s_per_case: float
    steps_per_case: int
    wall_time_s: float
    best_cases: list[BestCaseRecord]


class OptimizationSummary(Record):
    """The summary.json of ``servosizer optimize``: a study's record, or null where it was not run."""

    servosizer_version: str
    model: ModelRecord
    task_file: str
    motors_from: str
    drive: DriveRecord
    timing: dict[str, Any] | None
    drives: dict[str, Any] | None
    motions: dict[str, Any] | None
    geometry: dict[str, Any] | None


class InfeasibleRecord(Record):
    variant: str | int
    assignments: dict[str, Any]
    reason: str


class SweepSummary(Record):
    """The summary.json of ``servosizer sweep``."""

    sweep: str
    variants: int
    feasible: int
    infeasible: list[InfeasibleRecord]
    run: dict[str, Any]
    time_share: dict[str, float | None]
    time_s: dict[str, float]
    best_power: str | int | None


__all__ = ["BatchSummary", "OptimizationSummary", "SimulationSummary", "SweepSummary"]
