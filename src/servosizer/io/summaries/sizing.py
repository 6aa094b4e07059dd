"""The summary.json of ``servosizer size`` (and of ``POST /api/size``)."""

from __future__ import annotations

from typing import Literal

from pydantic import ConfigDict, Field

from .common import DriveRecord, ModelRecord, PartRecord, Record


class CheckRecord(Record):
    """One check's outcome on one task; a check's further figures (SI, named) besides."""

    model_config = ConfigDict(extra="allow")
    __pydantic_extra__: dict[str, float | None]

    status: Literal["passed", "failed", "not checked"]
    utilisation: float | None = Field(description="demand / capacity; null when not checked or unbounded")
    margin: float | None = Field(description="1 - utilisation")
    passed: bool
    advisory: bool = Field(description="reported, never deciding")
    demand: float | None
    capacity: float | None
    unit: str
    detail: str


class OwnDriveRecord(Record):
    """The model's own drive, where the catalog has no part of the axis's kind."""

    kind: str
    inertia_kg_m2: float


class DrivetrainRecord(Record):
    """One axis's parts, each with its source; the transmission's part under its family's key (screw, gearhead)."""

    model_config = ConfigDict(extra="allow")
    __pydantic_extra__: dict[str, PartRecord | None]

    motor: PartRecord
    transmission: OwnDriveRecord | None
    amplifier: PartRecord | None
    resistor: PartRecord | None


class BindingRecord(Record):
    """The deciding check: the highest utilisation among the checks made (advisory ones left out)."""

    check: str
    task: str
    utilisation: float | None


class RejectedRecord(Record):
    """A smaller drive train tried before the chosen one, and the checks it fails."""

    motor: str
    transmission: str
    fails: list[str]
    screened: bool = Field(description="rejected at its first failing check group: the later ones were not made")


class FailureRecord(Record):
    """A check the largest candidate fails, on an axis where no drive train passes."""

    motor: str
    task: str
    check: str
    utilisation: float | None


class AxisRecord(Record):
    """One axis: its drive train, its figures over the tasks, every check on every task."""

    motor: str | None
    runner_up: str | None = Field(description="the next passing candidate with a larger motor")
    peak_torque_nm: float
    peak_torque_with_band_nm: float
    rms_torque_nm: float
    peak_speed_rad_s: float
    rotor_inertia_kg_m2: float | None = None
    rated_power_w: float | None
    drivetrain: DrivetrainRecord | None
    binding: BindingRecord | None
    margins: dict[str, float | None] | None = Field(description="per check, the margin on its worst task")
    not_checked: dict[str, str] | None = None
    checks: dict[str, dict[str, CheckRecord]] | None = Field(description="task -> check -> outcome")
    no_motor_passes: list[FailureRecord] | None = None
    rejected_smaller: list[RejectedRecord]
    combinations: int = Field(description="motor x transmission combinations the catalog offers the axis")


class CatalogRecord(Record):
    """The catalog: its name, its file, and how many parts of each family (motors, screws, ...)."""

    model_config = ConfigDict(extra="allow")
    __pydantic_extra__: dict[str, int]

    name: str
    source: str


class TaskRecord(Record):
    """A task as sampled."""

    name: str
    source: str
    duration_s: float
    samples: int
    repeat: bool
    required_life_h: float
    warnings: list[str]


class SizingOptionsRecord(Record):
    inertia_ratio_max: float
    friction_speed_scale_rad_s: float | None
    losses: Literal["preload", "efficiency"]


class SizingSummary(Record):
    """Everything a script needs from a sizing run (SI units; the names carry them)."""

    servosizer_version: str
    complete: bool = Field(description="every axis has a passing drive train")
    model: ModelRecord
    catalog: CatalogRecord
    tasks: list[TaskRecord]
    options: SizingOptionsRecord
    loss_model: str
    curve_rule: str
    total_rated_power_w: float
    drive: DriveRecord
    iterations: list[list[list[str | None] | None]] = Field(description="the choice after each iteration")
    checks: dict[str, str] = Field(description="every check's title, in report order")
    not_checked: list[str] = Field(description="what the checks leave out")
    axes: dict[str, AxisRecord]


__all__ = ["AxisRecord", "CheckRecord", "DrivetrainRecord", "SizingSummary"]
