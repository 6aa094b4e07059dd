"""The two optimisation studies behind ``servosizer optimize``: fastest motion and drive design.

Each runs the optimisers, confirms the optimum independently (sizing checks on a dense resample,
a brute-force grid, finite differences of the reported gradients) and returns a plain record.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from ..machine import Machine
from ..sizing.catalog import Catalog, Motor
from ..sizing.selection import drive_for_motors, select_motors
from ..sizing.tasks import TaskMotion
from ..trajectory import Profile
from .drive_design import DesignProblem, optimise_drives
from .path import LinearPath
from .timing import TimingProblem, TimingResult, fastest_profile, time_optimal
from .verify import GridSearch, grid_search, verify


def gradient_check(function, x: np.ndarray, jacobian: np.ndarray, step: float = 1e-6) -> float:
    """Largest |analytic - central difference| over the largest |analytic| entry."""
    fd = np.zeros_like(jacobian)
    for k in range(x.size):
        h = step * max(abs(x[k]), 1e-3)
        e = np.zeros_like(x)
        e[k] = h
        fd[:, k] = (function(x + e) - function(x - e)) / (2 * h)
    return float(np.abs(jacobian - fd).max() / max(np.abs(jacobian).max(), 1e-300))


@dataclass
class TimingStudy:
    problem: TimingProblem
    given: TimingResult
    triangular: TimingResult
    trapezoidal: TimingResult
    optimal: TimingResult
    grid: GridSearch
    verification: dict[str, object]
    gradient_error: float
    wall_time_s: dict[str, float] = field(default_factory=dict)

    @property
    def best_profile(self) -> TimingResult:
        return min(self.trapezoidal, self.triangular, key=lambda r: r.duration_s)

    def record(self) -> dict[str, object]:
        def one(result: TimingResult, key: str) -> dict[str, object]:
            check = self.verification[key]
            return {
                "duration_s": result.duration_s,
                "parameters": result.parameters,
                "solver": result.solver,
                "verified": check.passed,
                "worst_utilisation": check.worst,
                "utilisation": check.utilisation,
            }

        best = self.best_profile
        return {
            "path": {
                "start_m": self.problem.path.start_m.tolist(),
                "end_m": self.problem.path.end_m.tolist(),
                "length_m": self.problem.path.length_m,
            },
            "motors": [m.name for m in self.problem.motors],
            "payload_kg": self.problem.payload_kg,
            "intervals": self.problem.intervals,
            "margin": self.problem.margin,
            "given": one(self.given, "given"),
            "triangular": one(self.triangular, "triangular"),
            "trapezoidal": one(self.trapezoidal, "trapezoidal"),
            "time_optimal": one(self.optimal, "time_optimal"),
            "time_optimal_gain_over_best_profile": 1.0 - self.optimal.duration_s / best.duration_s,
            "grid_search": {
                "evaluated": self.grid.evaluated,
                "feasible": self.grid.feasible,
                "best_duration_s": self.grid.best.duration_s if self.grid.best else None,
                "best_parameters": self.grid.best.parameters if self.grid.best else None,
                "wall_time_s": self.grid.wall_time_s,
            },
            "gradient_check_relative_error": self.gradient_error,
            "wall_time_s": self.wall_time_s,
        }


def timing_study(
    machine: Machine,
    task: TaskMotion,
    path: LinearPath,
    given: tuple[float, float | None],
    motors: list[Motor],
    intervals: int = 60,
    margin: float = 0.97,
    grid_points: int = 12,
) -> TimingStudy:
    """Fastest triangle, trapezoid and time-optimal profile along ``path`` for ``motors``."""
    payload = float(task.payload_kg[0])
    problem = TimingProblem(machine, path, motors, drive_for_motors(machine, motors), payload, intervals, margin)
    walls: dict[str, float] = {}
    started = time.perf_counter()
    triangular = fastest_profile(problem, "triangular")
    walls["triangular"] = time.perf_counter() - started
    started = time.perf_counter()
    trapezoidal = fastest_profile(problem, "trapezoidal", triangle=triangular)
    walls["trapezoidal"] = time.perf_counter() - started
    best = min(trapezoidal, triangular, key=lambda r: r.duration_s)
    started = time.perf_counter()
    optimal = time_optimal(problem, best)
    walls["time_optimal"] = time.perf_counter() - started
    acceleration, speed = given
    length = path.length_m
    given_result = TimingResult(
        "trapezoidal" if speed else "triangular",
        np.zeros(0),
        Profile(length, acceleration, speed).duration,
        {"acceleration_m_s2": acceleration, **({"speed_m_s": speed} if speed else {})},
        {"solver": "as given in the task"},
    )
    # the grid spans the optimiser's region of the same two parameters
    a_best = trapezoidal.parameters["acceleration_m_s2"]
    v_top = np.sqrt(a_best * length) * 1.2
    grid = grid_search(
        problem, np.linspace(0.3 * a_best, 1.5 * a_best, grid_points), np.linspace(0.2 * v_top, v_top, grid_points)
    )
    verification = {
        "given": verify(problem, given_result),
        "triangular": verify(problem, triangular),
        "trapezoidal": verify(problem, trapezoidal),
        "time_optimal": verify(problem, optimal),
    }
    # the callback's Jacobian (compiled Jacobian kernel, chain rule) against central differences,
    # with respect to the free nodes (b_0 = b_N = 0 are fixed by the bounds)
    torque = problem.torque
    b = np.maximum(optimal.b_nodes, 0.0)
    b[1:-1] = np.maximum(b[1:-1], 1e-3)
    left, right = torque.jacobian_blocks(b)
    dense = np.asarray(ca.densify(torque.jacobian_matrix(left, right)))[:, 1:-1]

    def interior(x: np.ndarray) -> np.ndarray:
        return torque.torques(np.concatenate([[0.0], x, [0.0]])).reshape(-1)

    error = gradient_check(interior, b[1:-1], dense)
    return TimingStudy(problem, given_result, triangular, trapezoidal, optimal, grid, verification, error, walls)


@dataclass
class DesignStudy:
    problem: DesignProblem
    result: object
    motors_before: list[str]
    motors_after: list[str | None]
    gradient_error: float
    wall_time_s: float

    def record(self) -> dict[str, object]:
        r = self.result
        return {
            "objective": "summed RMS utilisation of the given motors, mean over the tasks",
            "start": {"design": r.describe(self.problem, r.start), "value": r.objective["start"]},
            "continuous": {"design": r.describe(self.problem, r.continuous), "value": r.objective["continuous"]},
            "snapped": {"design": r.describe(self.problem, r.snapped), "value": r.objective["snapped"]},
            "feasible": r.feasible,
            "solver": r.solver,
            "motors_before": self.motors_before,
            "motors_after_with_snapped_design": self.motors_after,
            "gradient_check_relative_error": self.gradient_error,
            "wall_time_s": self.wall_time_s,
        }


def design_study(machine: Machine, tasks: list[TaskMotion], catalog: Catalog, motors: list[Motor]) -> DesignStudy:
    """Leads and wrist ratios minimising the summed RMS utilisation of ``motors``; then select again."""
    started = time.perf_counter()
    problem = DesignProblem(machine, tasks, motors, drive_for_motors(machine, motors))
    result = optimise_drives(problem)
    _, jacobian = problem.evaluate(result.continuous)
    error = gradient_check(lambda p: problem.evaluate(p, derivatives=False)[0], result.continuous, jacobian)
    snapped = problem.drive(result.snapped)
    resized = select_motors(machine, tasks, catalog, base_drive=snapped)
    after = [s.chosen.motor.name if s.chosen else None for s in resized.selections]
    return DesignStudy(problem, result, [m.name for m in motors], after, error, time.perf_counter() - started)
