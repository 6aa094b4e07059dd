"""The machine-readable results of a sizing run: summary.json and the table of every sample."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from servosizer import __version__
from servosizer.io.summaries import SizingSummary, summary_record
from servosizer.io.tables import csv_numbers_text
from servosizer.model.names import Q_NAMES
from servosizer.runtime import DriveParameters, Machine
from servosizer.sizing.check_result import CheckResult
from servosizer.sizing.demand import axis_figures
from servosizer.sizing.kinds import CHECKS, TRANSMISSION_KINDS, completing
from servosizer.sizing.motor_checks import NOT_CHECKED
from servosizer.sizing.parts import CURVE_RULE
from servosizer.sizing.selection import LOSS_MODELS, Candidate, Drivetrain, Sizing


@dataclass(frozen=True)
class Sources:
    """Where the inputs came from, for the record."""

    model: str
    tasks: str
    catalog: str


def model_record(machine: Machine, source: str) -> dict[str, str]:
    """The model a result came from: name, file, hash and the code that evaluated it ("baked": the
    model's own generated code, "parametric": the parametric code) (with the version of servosizer,
    every summary.json starts with it)."""
    code = "parametric" if machine.parametric else "baked"
    return {"name": machine.model.name, "source": source, "sha256": machine.model.hash, "code": code}


def _finite(value: float) -> float | None:
    """JSON has no infinity: an unbounded utilisation is written as null."""
    return float(value) if math.isfinite(value) else None


def check_record(result: CheckResult) -> dict[str, Any]:
    return {
        "status": result.status,
        "utilisation": _finite(result.utilisation) if result.checked else None,
        "margin": _finite(result.margin) if result.checked else None,
        "passed": result.passed,
        "advisory": result.advisory,
        "demand": _finite(result.demand),
        "capacity": _finite(result.capacity),
        "unit": result.unit,
        "detail": result.detail,
        **{key: _finite(value) for key, value in result.extra.items()},
    }


def worst_checks(candidate: Candidate) -> dict[str, tuple[str, CheckResult]]:
    """Per check, the task where it is closest to (or beyond) its limit."""
    out: dict[str, tuple[str, CheckResult]] = {}
    for task, results in candidate.checks.items():
        for check, result in results.items():
            if check not in out or _rank(result) > _rank(out[check][1]):
                out[check] = (task, result)
    return out


def _rank(result: CheckResult) -> float:
    return result.utilisation if result.checked else -math.inf


def part_record(part: Any, kind: str, **figures: Any) -> dict[str, Any]:
    """A bill-of-materials line: the part, its vendor, its source and the figures that matter."""
    source = part.source if isinstance(part.source, str) else part.source.model_dump()
    return {
        "kind": kind,
        "name": part.name,
        "vendor": part.vendor,
        "series": part.series,
        "source": source,
        "notes": part.notes,
        **figures,
    }


def drivetrain_record(train: Drivetrain) -> dict[str, Any]:
    """The parts of one axis, each with its source (the model's own drive where the catalog has none)."""
    motor = train.motor
    out: dict[str, Any] = {
        "motor": part_record(
            motor,
            "motor",
            rated_power_w=motor.rated_power_w,
            rotor_inertia_kg_m2=motor.rotor_inertia_kg_m2,
            curves="published" if motor.curves_published else "from ratings",
        )
    }
    transmission, part = train.transmission, train.transmission.part
    for kind in TRANSMISSION_KINDS:
        fitted = part is not None and part.family == kind.family
        out[kind.family] = part_record(part, kind.label, **part.figures(transmission)) if fitted else None
    out["transmission"] = (
        {"kind": "the model's own drive", "inertia_kg_m2": transmission.inertia_kg_m2} if part is None else None
    )
    for kind in completing():
        part_of_kind = train.part(kind.family)
        out[kind.family] = part_record(part_of_kind, kind.label) if part_of_kind else None
    return out


def drive_record(drive: DriveParameters) -> dict[str, Any]:
    """The effective drive parameters the dynamics used: enough to recompute every torque."""
    return {
        "lead_m": list(drive.lead_m),
        "wrist_reduction": [list(row) for row in drive.wrist_reduction],
        "shaft_inertia_kg_m2": list(drive.shaft_inertia_kg_m2),
        "friction_torque_nm": list(drive.friction_torque_nm),
    }


def binding_record(chosen: Candidate) -> dict[str, Any]:
    """The check that decides a drive train: its name, the task and the utilisation."""
    task, binding = chosen.binding
    return {"check": binding.check, "task": task, "utilisation": _finite(binding.utilisation)}


def choice_record(sizing: Sizing, axis: int) -> dict[str, Any]:
    """What one axis's summary record holds of the choice alone (the motor, the axis's figures, the
    drive train, the binding check), known before the runner-up and the candidates tried are looked
    for: the record :func:`~servosizer.report.rows.choice_rows` reads."""
    chosen = sizing.selections[axis].chosen
    return {
        "motor": chosen.motor.name if chosen else None,
        **axis_figures(sizing.dynamics, axis),
        "drivetrain": drivetrain_record(chosen.drivetrain) if chosen else None,
        "binding": binding_record(chosen) if chosen else None,
    }


def choice_records(sizing: Sizing) -> dict[str, dict[str, Any]]:
    """Every axis's :func:`choice_record`, by axis name."""
    return {selection.axis: choice_record(sizing, axis) for axis, selection in enumerate(sizing.selections)}


def axis_record(sizing: Sizing, axis: int) -> dict[str, Any]:
    """One axis of the summary: its drive train and figures, every check on every task, what was rejected."""
    selection = sizing.selections[axis]
    chosen, runner_up = selection.chosen, selection.runner_up
    record: dict[str, Any] = {**choice_record(sizing, axis), "runner_up": runner_up.motor.name if runner_up else None}
    if chosen is not None:
        record["rotor_inertia_kg_m2"] = chosen.motor.rotor_inertia_kg_m2
        record["rated_power_w"] = chosen.motor.rated_power_w
        worst = worst_checks(chosen)
        record["margins"] = {
            check: _finite(worst[check][1].margin) if worst[check][1].checked else None for check in CHECKS
        }
        record["not_checked"] = {check: worst[check][1].detail for check in CHECKS if not worst[check][1].checked}
        record["checks"] = {
            task: {check: check_record(result) for check, result in results.items()}
            for task, results in chosen.checks.items()
        }
    else:
        largest = selection.candidates[-1]
        record["rated_power_w"] = None
        record["margins"] = None
        record["checks"] = None
        record["no_motor_passes"] = [
            {
                "motor": largest.motor.name,
                "task": task,
                "check": result.check,
                "utilisation": _finite(result.utilisation),
            }
            for task, result in largest.failures
        ]
    record["rejected_smaller"] = [
        {
            "motor": candidate.motor.name,
            "transmission": candidate.drivetrain.transmission.name,
            "fails": candidate.failed_checks,
            "screened": candidate.screened,
        }
        for candidate in selection.rejected_smaller
    ]
    record["combinations"] = selection.options_count
    return record


def summary_dict(sizing: Sizing, machine: Machine, sources: Sources) -> dict[str, Any]:
    """The sizing summary as plain JSON data (:func:`sizing_summary`)."""
    return summary_record(sizing_summary(sizing, machine, sources))


def sizing_summary(sizing: Sizing, machine: Machine, sources: Sources) -> SizingSummary:
    """Everything a script needs from a sizing run (SI units, names carry them), validated as it is built."""
    axes = {selection.axis: axis_record(sizing, axis) for axis, selection in enumerate(sizing.selections)}
    return SizingSummary.model_validate(
        {
            "servosizer_version": __version__,
            "complete": sizing.complete,
            "model": model_record(machine, sources.model),
            "catalog": {"name": sizing.catalog.name, "source": sources.catalog, **sizing.catalog.counts()},
            "tasks": [
                {
                    "name": d.task.name,
                    "source": sources.tasks,
                    "duration_s": d.task.duration_s,
                    "samples": int(d.task.t.size),
                    "repeat": d.task.repeat,
                    "required_life_h": d.task.required_life_h,
                    "warnings": d.task.warnings,
                }
                for d in sizing.dynamics
            ],
            "options": {
                "inertia_ratio_max": sizing.options.inertia_ratio_max,
                "friction_speed_scale_rad_s": sizing.options.friction.speed_scale_rad_s,
                "losses": sizing.options.losses,
            },
            "loss_model": LOSS_MODELS[sizing.options.losses],
            "curve_rule": CURVE_RULE,
            "total_rated_power_w": sum(s.chosen.motor.rated_power_w for s in sizing.selections if s.chosen is not None),
            "drive": drive_record(sizing.drive),
            "iterations": [list(choice) for choice in sizing.history],
            "checks": {name: check.title for name, check in CHECKS.items()},
            "not_checked": list(NOT_CHECKED),
            "axes": axes,
        }
    )


SAMPLE_COLUMNS = (
    "task",
    "move",
    "t_s",
    "payload_kg",
    *(f"q_{n}" for n in Q_NAMES),
    *(f"qd_{n}" for n in Q_NAMES),
    *(f"qdd_{n}" for n in Q_NAMES),
    *(f"w{k}_rad_s" for k in range(1, 7)),
    *(f"M{k}_nm" for k in range(1, 7)),
    *(f"band{k}_nm" for k in range(1, 7)),
)


def samples_csv(sizing: Sizing) -> str:
    """Every sample of every task with the chosen motors: state, motor speeds, torques, friction bands."""
    rows = []
    for d in sizing.dynamics:
        task = d.task
        move = np.empty(task.t.size, dtype=object)
        for segment in task.segments:
            move[segment.first : segment.stop] = segment.label
        numbers = np.column_stack(
            [
                task.t,
                task.payload_kg,
                task.q,
                task.qd,
                task.qdd,
                d.result.vector("w", tuple("123456")),
                d.result.vector("M", tuple("123456")),
                d.result.vector("band", tuple("123456")),
            ]
        )
        rows.extend(((task.name, move[k]), values) for k, values in enumerate(numbers.tolist()))
    return csv_numbers_text(SAMPLE_COLUMNS, rows)


__all__ = ["SAMPLE_COLUMNS", "Sources", "samples_csv", "summary_dict"]
