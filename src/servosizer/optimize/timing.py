"""Fastest motion along a path for given motors: time-optimal path following and the fastest profile.

The path is cut into N intervals of arc length; the decision variables are the squared path
speeds b_k = ṡ² at the N + 1 nodes (b_0 = b_N = 0, rest to rest). Over interval j the path
acceleration is constant, a_j = (b_{j+1} - b_j) / (2 Δs), and the motor torques are evaluated at
its midpoint with ṡ² = (b_j + b_{j+1}) / 2 by the compiled inverse dynamics; their derivatives
with respect to b come from the compiled Jacobian kernel (d tau / d qd, d tau / d qdd) by the
chain rule, so IPOPT sees exact first derivatives and no finite differences. The cycle time is
sum 2 Δs / (sqrt(b_j) + sqrt(b_{j+1})).

Constraints, for every motor: |tau| within the peak curve at the motor's speed at every interval,
the maximum speed at every node, and the RMS torque over the move within the S1 curve at the
mean speed, each with a margin (``margin`` < 1) that the sizing checks on a densely resampled
trajectory then confirm.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..drives import DriveParameters
from ..machine import Machine
from ..sizing.catalog import RPM, Motor
from .path import LinearPath, PathGeometry

#: Smooth friction in the NLP (its derivatives exist); the checks use the paper's sign rule.
NLP_FRICTION_SCALE_RAD_S = 0.05


class OptimizationError(RuntimeError):
    """An optimisation that did not converge, or whose result fails the checks."""


class PathTorques(ca.Callback):
    """tau at the interval midpoints (6N, interval-major) as a function of b (N+1): compiled code inside."""

    def __init__(self, machine: Machine, path: PathGeometry, ds: float, drive: DriveParameters, payload_kg: float):
        ca.Callback.__init__(self)
        self.machine = machine
        self.path = path
        self.ds = ds
        self.drive = drive
        self.payload_kg = payload_kg
        self.n = path.s_m.size  # intervals
        self.construct("path_torques", {"enable_fd": False})

    def get_n_in(self) -> int:
        return 1

    def get_n_out(self) -> int:
        return 1

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(self.n + 1, 1)

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(6 * self.n, 1)

    def _options(self) -> dict:
        return {
            "drive": self.drive,
            "payload_kg": self.payload_kg,
            "friction_speed_scale_rad_s": NLP_FRICTION_SCALE_RAD_S,
            "check": False,
        }

    def midpoint_states(self, b: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        b = np.maximum(np.asarray(b, dtype=float).ravel(), 0.0)
        b_mid = 0.5 * (b[:-1] + b[1:])
        a = (b[1:] - b[:-1]) / (2.0 * self.ds)
        qd, qdd = self.path.states(np.sqrt(b_mid), a)
        return b_mid, a, qd, qdd

    def torques(self, b: np.ndarray) -> np.ndarray:
        _, _, qd, qdd = self.midpoint_states(b)
        return self.machine.motor_torques(self.path.q, qd, qdd, check_ranges=False, **self._options())

    def eval(self, arg):
        return [ca.DM(self.torques(np.asarray(arg[0])).reshape(-1, 1))]

    def has_jacobian(self, *args) -> bool:
        return True

    def jacobian_blocks(self, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """d tau_j / d b_j and d tau_j / d b_{j+1}, each (N, 6)."""
        b_mid, _, qd, qdd = self.midpoint_states(b)
        jac = self.machine.motor_torque_jacobians(
            self.path.q, qd, qdd, blocks=("qd", "qdd"), check_ranges=False, **self._options()
        )
        dq = self.path.dq_ds
        d2q = self.path.d2q_ds2
        speed = np.sqrt(np.maximum(b_mid, 1e-300))
        via_speed = np.einsum("nij,nj->ni", jac["qd"], dq / (4.0 * speed[:, None]))
        via_curvature = np.einsum("nij,nj->ni", jac["qdd"], 0.5 * d2q)
        via_acceleration = np.einsum("nij,nj->ni", jac["qdd"], dq / (2.0 * self.ds))
        return via_speed + via_curvature - via_acceleration, via_speed + via_curvature + via_acceleration

    def get_jacobian(self, name, inames, onames, opts):
        outer = self

        class Jacobian(ca.Callback):
            def __init__(self) -> None:
                ca.Callback.__init__(self)
                self.construct(name, {**opts, "enable_fd": False})

            def get_n_in(self) -> int:
                return 2

            def get_n_out(self) -> int:
                return 1

            def get_sparsity_in(self, i: int) -> ca.Sparsity:
                return ca.Sparsity.dense(outer.n + 1, 1) if i == 0 else ca.Sparsity(6 * outer.n, 1)

            def get_sparsity_out(self, i: int) -> ca.Sparsity:
                return outer.jacobian_sparsity()

            def eval(self, arg):
                left, right = outer.jacobian_blocks(np.asarray(arg[0]))
                return [outer.jacobian_matrix(left, right)]

        self._jacobian = Jacobian()  # CasADi keeps no reference: we must
        return self._jacobian

    def jacobian_sparsity(self) -> ca.Sparsity:
        rows, cols = self._pattern()
        return ca.Sparsity.triplet(6 * self.n, self.n + 1, rows.tolist(), cols.tolist())

    def _pattern(self) -> tuple[np.ndarray, np.ndarray]:
        j = np.repeat(np.arange(self.n), 6)
        i = np.tile(np.arange(6), self.n)
        rows = np.concatenate([6 * j + i, 6 * j + i])
        cols = np.concatenate([j, j + 1])
        return rows, cols

    def jacobian_matrix(self, left: np.ndarray, right: np.ndarray) -> ca.DM:
        rows, cols = self._pattern()
        values = np.concatenate([left.reshape(-1), right.reshape(-1)])
        return ca.DM.triplet(rows.tolist(), cols.tolist(), values.tolist(), 6 * self.n, self.n + 1)


@dataclass
class TimingProblem:
    """The discretised path, the motors and the constraint data shared by the optimisers."""

    machine: Machine
    path: LinearPath
    motors: list[Motor]
    drive: DriveParameters
    payload_kg: float
    intervals: int
    margin: float

    def __post_init__(self) -> None:
        if not 0.0 < self.margin <= 1.0:
            raise ValueError(f"margin must be in (0, 1], got {self.margin}")
        if self.intervals < 10:
            raise ValueError(f"at least 10 intervals, got {self.intervals}")
        self.ds = self.path.length_m / self.intervals
        self.s_nodes = np.linspace(0.0, self.path.length_m, self.intervals + 1)
        self.midpoints = PathGeometryCache(self.machine, self.path, 0.5 * (self.s_nodes[:-1] + self.s_nodes[1:]))
        self.nodes = self.path.geometry(self.machine, self.s_nodes)
        self.torque = PathTorques(self.machine, self.midpoints.geometry, self.ds, self.drive, self.payload_kg)
        self.motor_per_s_mid = np.abs(self.midpoints.geometry.motor_rates_per_path_speed(self.drive))  # (N, 6) rad/m
        self.motor_per_s_nodes = np.abs(self.nodes.motor_rates_per_path_speed(self.drive))

    def speed_bound_b(self) -> np.ndarray:
        """The largest b at each node that keeps every motor within its maximum speed (times margin)."""
        limit = np.array([m.max_speed_rad_s for m in self.motors]) * self.margin
        with np.errstate(divide="ignore"):
            per_motor = (limit / self.motor_per_s_nodes) ** 2
        return np.min(per_motor, axis=1)

    def duration(self, b: np.ndarray) -> float:
        root = np.sqrt(np.maximum(b, 0.0))
        return float(np.sum(2.0 * self.ds / np.maximum(root[:-1] + root[1:], 1e-300)))

    def constraint_function(self) -> ca.Function:
        """(b, tau) -> (g, T) in SX: g <= 0 scaled to the limits (peak torque per interval and motor,
        RMS per motor); T the duration."""
        n = self.intervals
        b = ca.SX.sym("b", n + 1)
        tau = ca.reshape(ca.SX.sym("tau", 6 * n), 6, n)  # column j: interval j
        speed_mid = ca.sqrt(0.5 * (b[:-1] + b[1:]) + 1e-12)
        root = ca.sqrt(b + 1e-12)
        dt = 2.0 * self.ds / (root[:-1] + root[1:])
        total = ca.sum1(dt)
        g = []
        for i, motor in enumerate(self.motors):
            peak_points = np.asarray(motor.peak_curve_rpm_nm, dtype=float)
            s1_points = np.asarray(motor.continuous_curve_rpm_nm, dtype=float)
            omega = self.motor_per_s_mid[:, i] * speed_mid
            grid, values = ca.DM(peak_points[:, 0] * RPM), ca.DM(peak_points[:, 1])
            peak = ca.vertcat(*[ca.pw_lin(omega[j], grid, values) for j in range(n)]) * self.margin
            g.append(tau[i, :].T / peak - 1.0)
            g.append(-tau[i, :].T / peak - 1.0)
            mean_speed = float(np.sum(self.motor_per_s_mid[:, i]) * self.ds) / total
            s1 = ca.pw_lin(mean_speed, ca.DM(s1_points[:, 0] * RPM), ca.DM(s1_points[:, 1])) * self.margin
            g.append(ca.sum1(tau[i, :].T ** 2 * dt) / total / s1**2 - 1.0)
        tau_flat = ca.reshape(tau, -1, 1)
        return ca.Function("timing_constraints", [b, tau_flat], [ca.vertcat(*g), total], ["b", "tau"], ["g", "T"])

    def constraints(self, b: ca.MX) -> tuple[ca.MX, ca.MX]:
        """g <= 0 and the duration, for symbolic b: the compiled torques inside the SX constraint map."""
        if not hasattr(self, "_constraints"):
            self._constraints = self.constraint_function()
        g, total = self._constraints(b, self.torque(b))
        return g, total


class PathGeometryCache:
    """Geometry at the midpoints, computed once."""

    def __init__(self, machine: Machine, path: LinearPath, s_m: np.ndarray) -> None:
        self.geometry = path.geometry(machine, s_m)


@dataclass
class TimingResult:
    kind: str  # "time-optimal", "trapezoidal", "triangular"
    b_nodes: np.ndarray
    duration_s: float
    parameters: dict[str, float]
    solver: dict[str, object]

    def samples(self, problem: TimingProblem, rate_hz: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Times, s, ṡ, s̈ at ``rate_hz``: constant path acceleration over each interval (exact to the NLP)."""
        b = np.maximum(self.b_nodes, 0.0)
        speed = np.sqrt(b)
        a = (b[1:] - b[:-1]) / (2.0 * problem.ds)
        dt = 2.0 * problem.ds / np.maximum(speed[:-1] + speed[1:], 1e-300)
        t_nodes = np.concatenate([[0.0], np.cumsum(dt)])
        count = max(2, math.ceil(t_nodes[-1] * rate_hz) + 1)
        t = np.linspace(0.0, t_nodes[-1], count)
        j = np.clip(np.searchsorted(t_nodes, t, side="right") - 1, 0, problem.intervals - 1)
        tau = t - t_nodes[j]
        s = problem.s_nodes[j] + speed[j] * tau + 0.5 * a[j] * tau**2
        sd = np.maximum(speed[j] + a[j] * tau, 0.0)
        return t, np.clip(s, 0.0, problem.path.length_m), sd, a[j]


def _solve(problem: TimingProblem, x: ca.MX, b: ca.MX, x0: np.ndarray, lbx, ubx, extra_g=None) -> tuple:
    g, total = problem.constraints(b)
    constraints = [g] if extra_g is None else [g, extra_g]
    gg = ca.vertcat(*constraints)
    nlp = {"x": x, "f": total, "g": gg}
    options = {
        "ipopt.print_level": 0,
        "print_time": False,
        "ipopt.hessian_approximation": "limited-memory",
        "ipopt.tol": 1e-7,
        "ipopt.acceptable_tol": 1e-5,
        "ipopt.acceptable_iter": 10,
        "ipopt.max_iter": 1000,
        "ipopt.sb": "yes",
    }
    solver = ca.nlpsol("timing", "ipopt", nlp, options)
    started = time.perf_counter()
    solution = solver(x0=x0, lbx=lbx, ubx=ubx, lbg=-np.inf, ubg=0.0)
    seconds = time.perf_counter() - started
    stats = solver.stats()
    info = {
        "solver": "IPOPT (CasADi), limited-memory Hessian, exact first derivatives",
        "status": stats["return_status"],
        "success": bool(stats["success"]),
        "iterations": int(stats["iter_count"]),
        "wall_time_s": seconds,
    }
    return solution, info, solver


def time_optimal(problem: TimingProblem, start: TimingResult | None = None) -> TimingResult:
    """The time-optimal speed profile along the path (b at every node free, rest to rest)."""
    n = problem.intervals
    b = ca.MX.sym("b", n + 1)
    upper = problem.speed_bound_b()
    upper[0] = upper[-1] = 0.0
    x0 = np.minimum(start.b_nodes, upper) if start is not None else 0.1 * upper * np.sin(np.linspace(0, np.pi, n + 1))
    solution, info, _ = _solve(problem, b, b, x0, np.zeros(n + 1), upper)
    values = np.asarray(solution["x"]).ravel()
    return TimingResult("time-optimal", values, problem.duration(values), {}, info)


def profile_b(problem: TimingProblem, acceleration, speed=None):
    """b at the nodes for a trapezoid (or a triangle with ``speed=None``) over the path."""
    s = problem.s_nodes
    length = problem.path.length_m
    if isinstance(acceleration, ca.MX):
        rise = 2.0 * acceleration * s
        fall = 2.0 * acceleration * (length - s)
        b = ca.fmin(rise, fall)
        return b if speed is None else ca.fmin(b, speed**2)
    b = np.minimum(2.0 * acceleration * s, 2.0 * acceleration * (length - s))
    return b if speed is None else np.minimum(b, speed**2)


def fastest_profile(
    problem: TimingProblem, kind: str = "trapezoidal", x0: tuple[float, ...] | None = None
) -> TimingResult:
    """The acceleration (and cruise speed) of the fastest feasible trapezoid (or triangle)."""
    if kind not in ("trapezoidal", "triangular"):
        raise ValueError(f"kind must be 'trapezoidal' or 'triangular', got {kind!r}")
    upper = problem.speed_bound_b()
    v_max = float(np.sqrt(np.min(upper[1:-1])))
    if kind == "trapezoidal":
        x = ca.MX.sym("x", 2)
        b = profile_b(problem, x[0], x[1])
        start = np.array(x0 if x0 is not None else (1.0, 0.5 * v_max))
        lbx, ubx = [1e-3, 1e-3], [1e3, 1e2]
    else:
        x = ca.MX.sym("x", 1)
        b = profile_b(problem, x[0])
        start = np.array(x0 if x0 is not None else (1.0,))
        lbx, ubx = [1e-3], [1e3]
    speed_g = b[1:-1] - upper[1:-1]  # max speed at the nodes
    solution, info, _ = _solve(problem, x, b, start, lbx, ubx, extra_g=speed_g)
    values = np.asarray(solution["x"]).ravel()
    b_values = profile_b(problem, *values)
    parameters = {"acceleration_m_s2": float(values[0])}
    if kind == "trapezoidal":
        parameters["speed_m_s"] = float(values[1])
    return TimingResult(kind, b_values, problem.duration(b_values), parameters, info)
