"""The time-optimal motion along the path with a continuous path acceleration and a bounded jerk.

The path is cut into N intervals of arc length Δs, as for the unlimited time-optimal motion, but
the path acceleration s̈ is continuous: linear in s over every interior interval, from a_k to
a_{k+1}, so that b = ṡ² is quadratic there and b_{k+1} = b_k + Δs (a_k + a_{k+1}) exactly. The
first and the last interval are a constant-jerk start from rest and stop to rest (s = j t³/6:
from rest, an acceleration linear in s would take forever). The jerk d s̈/dt = (da/ds) ṡ is
bounded by ``max_jerk`` at the start, middle and end of every interval, where the motor torques
are bounded by the motors' peak curves too (the same constraints as the unlimited problem: peak
torque, maximum speed, RMS torque, each with the margin).

Decision variables: the start and stop jerks j₀, j_N, and b_k, a_k at the interior nodes. The
torques at the points are a CasADi callback around the compiled inverse dynamics, their
derivatives with respect to (ṡ², s̈) at each point from the compiled Jacobian kernel; CasADi's
chain rule does the rest: IPOPT sees exact first derivatives.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca
import numpy as np

from servosizer.runtime import DynamicsOptions

from ...io.errors import InputError
from .nlp import KernelFunction, solve_nlp
from .path_torques import NLP_FRICTION, POINT_WEIGHTS
from .timing import OptimizationError, TimingProblem, TimingResult

#: The path jerk bound when neither the task's move (jerk_m_s3) nor the command line gives one (m/s³).
DEFAULT_MAX_JERK_M_S3 = 100.0
#: Sub-intervals per interval when the motion is integrated in time for sampling.
_FINE = 200


class PointTorques:
    """tau (6P) at the problem's points as a function of (ṡ², s̈) at each point (2P: all b, then all a)."""

    def __init__(self, problem: TimingProblem) -> None:
        self.problem = problem
        self.path = problem.points
        self.count = self.path.s_m.size
        self.options = DynamicsOptions(drive=problem.drive, payload_kg=problem.payload_kg, friction=NLP_FRICTION)
        rows = np.repeat(np.arange(6 * self.count), 2)
        point = rows // 6
        cols = np.stack([point[::2], point[::2] + self.count], axis=1).reshape(-1)
        self._rows, self._cols = rows, cols
        sparsity = ca.Sparsity.triplet(6 * self.count, 2 * self.count, rows.tolist(), cols.tolist())
        self.function = KernelFunction(
            "point_torques",
            2 * self.count,
            6 * self.count,
            lambda v: self.torques(v).reshape(-1),
            self.jacobian,
            sparsity,
            curvature_free=True,
        )

    def states(self, values: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        b = np.maximum(np.asarray(values, dtype=float).ravel()[: self.count], 0.0)
        a = np.asarray(values, dtype=float).ravel()[self.count :]
        qd, qdd = self.path.states(np.sqrt(b), a)
        return b, qd, qdd

    def torques(self, values: np.ndarray) -> np.ndarray:
        _, qd, qdd = self.states(values)
        machine = self.problem.machine
        return machine.motor_torques(self.path.q, qd, qdd, self.options, check=False, check_ranges=False)

    def jacobian(self, values: np.ndarray) -> ca.DM:
        b, qd, qdd = self.states(values)
        jac = self.problem.machine.motor_torque_jacobians(
            self.path.q, qd, qdd, self.options, blocks=("qd", "qdd"), check=False, check_ranges=False
        )
        dq, d2q = self.path.dq_ds, self.path.d2q_ds2
        moving = b > 0.0
        per_b = np.where(moving[:, None], dq / (2.0 * np.sqrt(np.where(moving, b, 1.0)))[:, None], 0.0)
        d_b = np.einsum("nij,nj->ni", jac["qd"], per_b) + np.einsum("nij,nj->ni", jac["qdd"], d2q)
        d_a = np.einsum("nij,nj->ni", jac["qdd"], dq)
        values_ = np.stack([d_b.reshape(-1), d_a.reshape(-1)], axis=1).reshape(-1)
        return ca.DM.triplet(self._rows.tolist(), self._cols.tolist(), values_.tolist(), 6 * self.count, 2 * self.count)


@dataclass
class JerkLimitedResult(TimingResult):
    """A jerk-limited time-optimal motion: b and a at the nodes, the start and stop jerks."""

    a_nodes: np.ndarray | None = None
    jerks: tuple[float, float] = (0.0, 0.0)
    max_jerk_m_s3: float = 0.0

    def samples(self, problem: TimingProblem, rate_hz: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Times, s, ṡ, s̈ at ``rate_hz``: the motion integrated in time over a fine grid in s."""
        s_fine, t_fine, b_fine, a_fine = _fine_motion(problem, self)
        count = max(2, math.ceil(t_fine[-1] * rate_hz) + 1)
        t = np.linspace(0.0, t_fine[-1], count)
        s = np.interp(t, t_fine, s_fine)
        # the start and stop segments analytically (s ∝ t³ there: interpolation in t is coarse)
        ds = problem.ds
        j0, jn = self.jerks
        tau0, taun = (6.0 * ds / j0) ** (1 / 3), (6.0 * ds / jn) ** (1 / 3)
        start, stop = t <= tau0, t >= t_fine[-1] - taun
        s[start] = j0 * t[start] ** 3 / 6.0
        u = t_fine[-1] - t[stop]
        s[stop] = problem.path.length_m - jn * u**3 / 6.0
        sd = np.sqrt(np.maximum(np.interp(s, s_fine, b_fine), 0.0))
        sdd = np.interp(s, s_fine, a_fine)
        sd[start], sdd[start] = j0 * t[start] ** 2 / 2.0, j0 * t[start]
        sd[stop], sdd[stop] = jn * u**2 / 2.0, -jn * u
        return t, np.clip(s, 0.0, problem.path.length_m), sd, sdd


def _point_states(problem: TimingProblem, x: ca.SX, n: int) -> tuple[ca.SX, ca.SX, ca.SX]:
    """(b, a) at every point and the time over every interval, for the variables x = [j0, jN, b_1..b_{N-1},
    a_1..a_{N-1}]."""
    ds = problem.ds
    j0, jn = x[0], x[1]
    b_nodes = x[2 : 2 + n - 1]  # nodes 1..N-1
    a_nodes = x[2 + n - 1 :]
    tau0 = (6.0 * ds / j0) ** (1.0 / 3.0)
    taun = (6.0 * ds / jn) ** (1.0 / 3.0)
    b_points, a_points, dt = [], [], []
    for k in range(n):
        for w in POINT_WEIGHTS:
            if k == 0:  # s = j t³ / 6 from rest: at s = w Δs, t = τ w^(1/3)
                t = tau0 * w ** (1.0 / 3.0)
                b_points.append((j0 * t**2 / 2.0) ** 2)
                a_points.append(j0 * t)
            elif k == n - 1:  # the mirror image, to rest
                t = taun * (1.0 - w) ** (1.0 / 3.0)
                b_points.append((jn * t**2 / 2.0) ** 2)
                a_points.append(-jn * t)
            else:
                bk, ak, ak1 = b_nodes[k - 1], a_nodes[k - 1], a_nodes[k]
                b_points.append(bk + 2.0 * ds * (ak * w + (ak1 - ak) * w**2 / 2.0))
                a_points.append(ak + (ak1 - ak) * w)
        if k == 0:
            dt.append(tau0)
        elif k == n - 1:
            dt.append(taun)
        else:
            roots = [ca.sqrt(b_points[-3 + i] + 1e-12) for i in range(3)]
            dt.append(ds / 6.0 * (1.0 / roots[0] + 4.0 / roots[1] + 1.0 / roots[2]))
    return ca.vertcat(*b_points), ca.vertcat(*a_points), ca.vertcat(*dt)


def jerk_limited_time_optimal(
    problem: TimingProblem, max_jerk_m_s3: float, start: TimingResult | None = None
) -> JerkLimitedResult:
    """The fastest motion along the path with |d s̈/dt| <= ``max_jerk_m_s3`` and a continuous s̈."""
    if not (max_jerk_m_s3 > 0 and math.isfinite(max_jerk_m_s3)):
        raise InputError(f"max_jerk must be a positive number of m/s³, got {max_jerk_m_s3}")
    n = problem.intervals
    states = _state_function(problem, max_jerk_m_s3)
    x = ca.MX.sym("x", 2 + 2 * (n - 1))
    b_points, a_points, dt, jerk, equalities = states(x)
    torques = PointTorques(problem)
    tau = torques.function(ca.vertcat(b_points, a_points))
    g = _torque_constraints(problem, b_points, dt, tau)
    upper_b = problem.speed_bound_b()[1:-1]
    x0 = _initial_guess(problem, start, max_jerk_m_s3)
    lbx = np.concatenate([[1e-3, 1e-3], np.full(n - 1, 1e-8), np.full(n - 1, -np.inf)])
    ubx = np.concatenate([[max_jerk_m_s3, max_jerk_m_s3], upper_b, np.full(n - 1, np.inf)])
    constraints = ca.vertcat(g, jerk, equalities)
    lbg = np.concatenate([np.full(g.numel(), -np.inf), np.full(jerk.numel(), -1.0), np.zeros(n - 2 + 4)])
    ubg = np.concatenate([np.zeros(g.numel()), np.full(jerk.numel(), 1.0), np.zeros(n - 2 + 4)])
    nlp = {"x": x, "f": ca.sum1(dt), "g": constraints}

    options = {
        "ipopt.tol": 1e-6,
        "ipopt.acceptable_tol": 1e-4,
        "ipopt.acceptable_iter": 5,
        "ipopt.max_iter": 500,
        "ipopt.hessian_approximation": "limited-memory",
    }
    description = (
        "IPOPT (CasADi): exact first derivatives, limited-memory Hessian; "
        "s̈ continuous, piecewise linear in s, constant-jerk start and stop"
    )
    solution, record, _ = solve_nlp(
        "jerk_limited", nlp, options, description, x0=x0, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg
    )
    if not record["success"]:
        raise OptimizationError(f"the jerk-limited time-optimal NLP did not converge: {record['status']}")
    values = np.asarray(solution["x"]).ravel()
    b = np.concatenate([[0.0], values[2 : 2 + n - 1], [0.0]])
    a = np.concatenate([[0.0], values[2 + n - 1 :], [0.0]])
    result = JerkLimitedResult(
        "time-optimal",
        b,
        0.0,
        {"max_jerk_m_s3": max_jerk_m_s3},
        record,
        a_nodes=a,
        jerks=(float(values[0]), float(values[1])),
        max_jerk_m_s3=max_jerk_m_s3,
    )
    result.duration_s = float(_fine_motion(problem, result)[1][-1])
    return result


def _state_function(problem: TimingProblem, max_jerk_m_s3: float) -> ca.Function:
    """x -> (b and s̈ at the points, the time over every interval, the jerks over their bound, the
    equalities: b_{k+1} = b_k + Δs (a_k + a_{k+1}) and the start and stop segments' joins), in SX."""
    n, ds = problem.intervals, problem.ds
    x = ca.SX.sym("x", 2 + 2 * (n - 1))
    b_points, a_points, dt = _point_states(problem, x, n)
    b_nodes, a_nodes = x[2 : 2 + n - 1], x[2 + n - 1 :]
    jerk = []
    for k in range(1, n - 1):
        slope = (a_nodes[k] - a_nodes[k - 1]) / ds
        for i in range(len(POINT_WEIGHTS)):
            jerk.append(slope * ca.sqrt(b_points[3 * k + i] + 1e-12) / max_jerk_m_s3)
    continuity = [b_nodes[k] - b_nodes[k - 1] - ds * (a_nodes[k - 1] + a_nodes[k]) for k in range(1, n - 1)]
    # the start and stop segments end where the interior begins: b and s̈ continuous at nodes 1 and N-1
    tau0, taun = (6.0 * ds / x[0]) ** (1.0 / 3.0), (6.0 * ds / x[1]) ** (1.0 / 3.0)
    joins = [
        b_nodes[0] - (x[0] * tau0**2 / 2.0) ** 2,
        a_nodes[0] - x[0] * tau0,
        b_nodes[-1] - (x[1] * taun**2 / 2.0) ** 2,
        a_nodes[-1] + x[1] * taun,
    ]
    outputs = [b_points, a_points, dt, ca.vertcat(*jerk), ca.vertcat(*continuity, *joins)]
    return ca.Function("jerk_limited_states", [x], outputs)


def _torque_constraints(problem: TimingProblem, b_points: ca.MX, dt: ca.MX, tau: ca.MX) -> ca.MX:
    """The timing problem's limits (peak and RMS torque) in SX, called on the MX expressions."""
    points = len(POINT_WEIGHTS) * problem.intervals
    b_sx, dt_sx, tau_sx = ca.SX.sym("b", points), ca.SX.sym("dt", problem.intervals), ca.SX.sym("tau", 6 * points)
    g = problem.limit_constraints(b_sx, dt_sx, tau_sx)
    return ca.Function("jerk_limited_constraints", [b_sx, dt_sx, tau_sx], [g])(b_points, dt, tau)


def _initial_guess(problem: TimingProblem, start: TimingResult | None, max_jerk: float) -> np.ndarray:
    """From a slower copy of the unlimited optimum (or a sine), its accelerations made continuous."""
    n, ds = problem.intervals, problem.ds
    upper = problem.speed_bound_b()
    if start is not None and start.b_nodes.size == n + 1:
        b = 0.6 * np.minimum(start.b_nodes, upper)
    else:
        b = 0.1 * upper * np.sin(np.linspace(0, np.pi, n + 1))
    a = np.gradient(b, ds) / 2.0
    j = 0.5 * max_jerk
    tau = (6.0 * ds / j) ** (1 / 3)
    b[1], a[1] = (j * tau**2 / 2.0) ** 2, j * tau
    b[-2], a[-2] = (j * tau**2 / 2.0) ** 2, -j * tau
    return np.concatenate([[j, j], b[1:-1], a[1:-1]])


def _fine_motion(problem: TimingProblem, result: JerkLimitedResult) -> tuple[np.ndarray, ...]:
    """s, t, b, a on a fine grid along the path: the interior integrated in time (trapezoids of 1/ṡ)."""
    n, ds = problem.intervals, problem.ds
    j0, jn = result.jerks
    tau0, taun = (6.0 * ds / j0) ** (1 / 3), (6.0 * ds / jn) ** (1 / 3)
    b, a = result.b_nodes, result.a_nodes
    s_parts, b_parts, a_parts = [np.array([0.0])], [np.array([0.0])], [np.array([0.0])]
    # the start: s = j t³/6 on a fine grid in t
    t_start = np.linspace(0.0, tau0, _FINE + 1)[1:]
    s_parts.append(j0 * t_start**3 / 6.0)
    b_parts.append((j0 * t_start**2 / 2.0) ** 2)
    a_parts.append(j0 * t_start)
    times = [np.array([0.0]), t_start]
    clock = tau0
    sigma = np.linspace(0.0, 1.0, _FINE + 1)[1:]
    for k in range(1, n - 1):
        bk, ak, ak1 = b[k], a[k], a[k + 1]
        b_fine = np.maximum(bk + 2.0 * ds * (ak * sigma + (ak1 - ak) * sigma**2 / 2.0), 1e-300)
        previous = np.concatenate([[max(bk, 1e-300)], b_fine[:-1]])
        dt = 0.5 * (1.0 / np.sqrt(previous) + 1.0 / np.sqrt(b_fine)) * ds / _FINE
        t_fine = clock + np.cumsum(dt)
        clock = float(t_fine[-1])
        s_parts.append(problem.s_nodes[k] + sigma * ds)
        b_parts.append(b_fine)
        a_parts.append(ak + (ak1 - ak) * sigma)
        times.append(t_fine)
    u = np.linspace(taun, 0.0, _FINE + 1)[1:]
    s_parts.append(problem.path.length_m - jn * u**3 / 6.0)
    b_parts.append((jn * u**2 / 2.0) ** 2)
    a_parts.append(-jn * u)
    times.append(clock + (taun - u))
    return tuple(np.concatenate(parts) for parts in (s_parts, times, b_parts, a_parts))
