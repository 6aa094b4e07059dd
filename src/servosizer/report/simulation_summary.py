"""The machine-readable results of a simulation: summary.json content and the table of every sample."""

from __future__ import annotations

from typing import Any

import numpy as np

from servosizer import __version__
from servosizer.io.summaries import SimulationSummary
from servosizer.io.tables import csv_text
from servosizer.model.names import Q_NAMES
from servosizer.runtime import DriveParameters, Machine
from servosizer.sizing.check_result import rms
from servosizer.studies.simulation.simulate import SimulationResult

from .summary import drive_record, model_record


def simulation_record(result: SimulationResult) -> dict[str, Any]:
    """One task's figures: tracking errors, motor torques, saturation time, integrator statistics."""
    t = result.t
    error = result.q_ref - result.q
    duration = float(t[-1] - t[0])
    saturation = result.saturation_time_s()
    events = result.saturation_events()
    return {
        "task": result.task.name,
        "duration_s": duration,
        "samples": int(t.size),
        "tcp_error_peak_m": float(result.tcp_error_m.max()),
        "tcp_error_rms_m": rms(t, result.tcp_error_m),
        "orientation_error_peak_rad": float(result.orientation_error_rad.max()),
        "coordinate_error_peak": {name: float(np.abs(error[:, k]).max()) for k, name in enumerate(Q_NAMES)},
        "motors": {
            f"M{k + 1}": {
                "motor": result.motors[k],
                "peak_torque_nm": float(np.abs(result.torque_nm[:, k]).max()),
                "rms_torque_nm": rms(t, result.torque_nm[:, k]),
                "peak_speed_rad_s": float(np.abs(result.motor_speed_rad_s[:, k]).max()),
                "saturation_time_s": float(saturation[k]),
                "saturation_events_s": [list(event) for event in events[k]],
            }
            for k in range(6)
        },
        "wall_time_s": result.wall_time_s,
        "simulated_s_per_wall_s": duration / result.wall_time_s if result.wall_time_s > 0 else None,
        "integrator": result.integrator,
    }


def simulation_summary(
    results: list[SimulationResult], machine: Machine, sources: dict[str, str], drive: DriveParameters
) -> SimulationSummary:
    """A simulation's summary.json: per task the tracking errors and each motor's torques and saturation."""
    return SimulationSummary.model_validate(
        {
            "servosizer_version": __version__,
            "model": model_record(machine, sources["model"]),
            "task_file": sources["tasks"],
            "motors_from": sources["motors"],
            "controller": results[0].controller,
            "tasks": [simulation_record(r) for r in results],
            "drive": drive_record(drive),
        }
    )


SIMULATION_COLUMNS = (
    "task",
    "t_s",
    *(f"q_{n}" for n in Q_NAMES),
    *(f"qd_{n}" for n in Q_NAMES),
    *(f"q_ref_{n}" for n in Q_NAMES),
    "tcp_error_m",
    "orientation_error_rad",
    *(f"w{k}_rad_s" for k in range(1, 7)),
    *(f"M{k}_command_nm" for k in range(1, 7)),
    *(f"M{k}_nm" for k in range(1, 7)),
    *(f"M{k}_limit_nm" for k in range(1, 7)),
)


def simulation_csv(results: list[SimulationResult]) -> str:
    """Every integrator sample of every task: state, reference, tracking errors, motor speeds and torques."""
    rows = []
    for r in results:
        numbers = np.column_stack(
            [
                r.t,
                r.q,
                r.qd,
                r.q_ref,
                r.tcp_error_m,
                r.orientation_error_rad,
                r.motor_speed_rad_s,
                r.torque_command_nm,
                r.torque_nm,
                r.torque_limit_nm,
            ]
        )
        rows.extend([r.task.name, *map(repr, values)] for values in numbers.tolist())
    return csv_text(SIMULATION_COLUMNS, rows)
