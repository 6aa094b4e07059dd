"""The numbers the interactive figures are drawn from (the workbench's page and the static report):
per task the drawn samples' times, moves and coordinates, per axis the envelopes, operating curves
and checks, and the manipulator's bodies along each task."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from servosizer.model.names import MOTOR_NAMES
from servosizer.motion.task_motion import TaskMotion
from servosizer.runtime import Machine
from servosizer.sizing.envelope import RPM
from servosizer.sizing.kinds import CHECKS
from servosizer.sizing.selection import Sizing

from .rows import selection_rows
from .skeleton import skeletons
from .summary import binding_record, worst_checks

#: Points per task and axis drawn (every sample is used by the checks).
PLOT_POINTS = 800
#: Poses of the manipulator per task for its 3D view.
FRAMES = 120


def check_labels() -> dict[str, dict[str, str]]:
    """Every check's title and short title, as the page and the report label them."""
    return {
        "titles": {name: check.title for name, check in CHECKS.items()},
        "short": {name: check.short for name, check in CHECKS.items()},
    }


def _finite(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def _envelope(points_rpm_nm: list[list[float]]) -> dict[str, list[float]]:
    """A motor envelope in all four quadrants, as one closed polyline (rad/s, N·m)."""
    points = np.asarray(points_rpm_nm, dtype=float)
    speed = np.concatenate([points[:, 0], [points[-1, 0]]]) * RPM
    torque = np.concatenate([points[:, 1], [0.0]])
    x = np.concatenate([speed, -speed[::-1], -speed, speed[::-1]])
    y = np.concatenate([torque, torque[::-1], -torque, -torque[::-1]])
    return {"speed_rad_s": x.tolist(), "torque_nm": y.tolist()}


def motion_frames(machine: Machine, tasks: list[TaskMotion]) -> list[dict[str, Any]]:
    """Per task, the manipulator's bodies at :data:`FRAMES` times (from the compiled body poses)."""
    out = []
    for task in tasks:
        keep = np.unique(np.linspace(0, task.t.size - 1, min(FRAMES, task.t.size)).round().astype(int))
        bodies = skeletons(machine, task.q[keep])
        out.append(
            {
                "task": task.name,
                "t_s": task.t[keep].tolist(),
                "bodies": {name: np.round(points, 4).tolist() for name, points in bodies.items()},  # 0.1 mm
            }
        )
    return out


def plot_data(sizing: Sizing, record: dict[str, Any], histories: bool = True) -> dict[str, Any]:
    """What the page draws: :func:`diagram_data` and the selection table's rows of the summary ``record``."""
    return {**diagram_data(sizing, histories), "selection": [row.model_dump() for row in selection_rows(record)]}


def diagram_data(sizing: Sizing, histories: bool = True) -> dict[str, Any]:
    """The diagrams' numbers: per task the times, moves and actuator coordinates of the drawn samples
    (decimated to about :data:`PLOT_POINTS`), per axis the chosen motor's envelopes, each task's
    operating curve on those samples (with ``histories``, the motor's limits at each sample's speed too),
    and the checks table (worst task per check). The runner-ups are not read: a settled selection's
    diagrams are drawn while they are looked for (:func:`~servosizer.sizing.selection.settle_drivetrains`)."""
    kept = [_plot_samples(d.task.t.size) for d in sizing.dynamics]
    tasks = [
        {
            "task": d.task.name,
            "t_s": _rounded(d.task.t[keep]),
            "q": np.round(d.task.q[keep], 5).tolist(),
            "moves": [s.label for s in d.task.segments],
            "move_index": np.searchsorted([s.stop for s in d.task.segments], keep, side="right").tolist(),
        }
        for d, keep in zip(sizing.dynamics, kept, strict=True)
    ]
    axes = []
    for axis, selection in enumerate(sizing.selections):
        chosen = selection.chosen
        entry: dict[str, Any] = {"axis": MOTOR_NAMES[axis], "motor": chosen.motor.name if chosen else None}
        if chosen is not None:
            motor = chosen.motor
            entry["envelopes"] = {
                "continuous": _envelope(motor.continuous_points_rpm_nm),
                "peak": _envelope(motor.peak_points_rpm_nm),
                "from_ratings": not motor.curves_published,
            }
            worst = worst_checks(chosen)
            entry["checks"] = {
                check: {
                    "status": worst[check][1].status,
                    "utilisation": _finite(worst[check][1].utilisation) if worst[check][1].checked else None,
                    "task": worst[check][0],
                    "detail": worst[check][1].detail,
                }
                for check in CHECKS
            }
            entry["binding"] = binding_record(chosen)
        n = str(axis + 1)
        curves = []
        for d, keep in zip(sizing.dynamics, kept, strict=True):
            speed = d.result[f"w{n}"][keep]
            curve = {
                "task": d.task.name,
                "speed_rad_s": _rounded(speed),
                "torque_nm": _rounded(d.result[f"M{n}"][keep]),
            }
            if chosen is not None and histories:  # the limits at each sample's speed, for the time histories
                curve["s1_at_speed_nm"] = _rounded(chosen.motor.continuous_torque_at(speed))
                curve["peak_at_speed_nm"] = _rounded(chosen.motor.peak_torque_at(speed))
            curves.append(curve)
        if chosen is not None:
            entry["max_speed_rad_s"] = chosen.motor.max_speed_rad_s
        entry["curves"] = curves
        axes.append(entry)
    return {
        "tasks": tasks,
        "axes": axes,
        "checks": list(CHECKS),
        **check_labels(),
    }


def _plot_samples(count: int) -> np.ndarray:
    """The samples drawn: every k-th, and the last (:data:`PLOT_POINTS` or so)."""
    step = max(1, count // PLOT_POINTS)
    return np.unique(np.concatenate([np.arange(0, count, step), [count - 1]]))


def _rounded(values: np.ndarray) -> list[float]:
    """Six significant digits of the array's largest value: what a diagram shows, in a third of the JSON."""
    values = np.asarray(values, dtype=float)
    largest = float(np.abs(values).max()) if values.size else 0.0
    decimals = 6 - int(np.floor(np.log10(largest))) if largest > 0 else 0
    return np.round(values, max(decimals, 0)).tolist()
