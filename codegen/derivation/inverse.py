"""Inverse kinematics: the actuated coordinates from the TCP pose, back through the same geometry
from the wrist centre; and the actuator coordinates from the serial joint angles."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from servosizer.model import Model
from servosizer.model.names import JOINT_NAMES

from ..chain import Chain, rot_y, rot_z
from .geometry import arm_parameters, branch_signs, solve_cos_sin
from .wrist import wrist_condition_number, wrist_inverse


@dataclass
class InverseKinematics:
    chain: Chain
    pose: sp.Matrix
    q: sp.Matrix
    joints: sp.Matrix
    diagnostics: dict[str, sp.Expr]
    twist: list[sp.Symbol]  # (v, omega) and its rate (a, omegad): inputs with motion only
    twist_rate: list[sp.Symbol]


def _pose_inputs(chain: Chain) -> tuple[sp.Matrix, sp.Matrix]:
    p = chain.inputs_vector(["tcp_x", "tcp_y", "tcp_z"])
    R = sp.Matrix(3, 3, [chain.input(f"r{i}{j}") for i in range(1, 4) for j in range(1, 4)])
    return p, R


def derive_inverse(model: Model, with_motion: bool, parametric: bool = False) -> InverseKinematics:
    """Derive q from the TCP pose; with motion, the pose's rates are inputs too."""
    chain = Chain(parametric)
    branches = branch_signs(chain, model)
    prm = arm_parameters(chain, model)
    p, R = _pose_inputs(chain)
    twist: list[sp.Symbol] = []
    twist_rate: list[sp.Symbol] = []
    if with_motion:
        v = chain.inputs_vector(["v_x", "v_y", "v_z"])
        w = chain.inputs_vector(["omega_x", "omega_y", "omega_z"])
        a = chain.inputs_vector(["a_x", "a_y", "a_z"])
        wd = chain.inputs_vector(["omegad_x", "omegad_y", "omegad_z"])
        Rdot = w.cross(R[:, 0]).row_join(w.cross(R[:, 1])).row_join(w.cross(R[:, 2]))
        for i in range(3):
            chain.set_derivative(p[i], v[i])
            chain.set_derivative(v[i], a[i])
            chain.set_derivative(w[i], wd[i])
            for j in range(3):
                chain.set_derivative(R[i, j], Rdot[i, j])
        twist, twist_rate = [*v, *w], [*a, *wd]
    E, L, D, A, B, P_O, W_O = prm.E, prm.L, prm.D, prm.A, prm.B, prm.P_O, prm.W_O

    W = chain.let_matrix("W", p - R * prm.TCP)
    # alpha from the wrist centre's height: (Ry(-alpha) W_O)_z = W_z - D_z.
    ca_, sa_, disc_alpha = solve_cos_sin(chain, "alpha", W_O[2], W_O[0], W[2] - D[2], branches.alpha_from_w)
    r = chain.let("r_w", W_O[0] * ca_ - W_O[2] * sa_)
    # beta from the horizontal distance: |D_xy + Rz(beta) (r, w_y)| = |W_xy|.
    a_b = D[0] * r + D[1] * W_O[1]
    b_b = D[1] * r - D[0] * W_O[1]
    rhs = (W[0] ** 2 + W[1] ** 2 - D[0] ** 2 - D[1] ** 2 - r**2 - W_O[1] ** 2) / 2
    cb, sb, disc_beta = solve_cos_sin(chain, "beta", a_b, b_b, rhs, branches.beta_from_w)
    # theta1 turns V = D_xy + Rz(beta)(r, w_y) onto W_xy.
    Vx = chain.let("V_x", D[0] + cb * r - sb * W_O[1])
    Vy = chain.let("V_y", D[1] + sb * r + cb * W_O[1])
    nV = chain.let("V_n", Vx**2 + Vy**2)
    c1 = chain.let("c_theta1", (W[0] * Vx + W[1] * Vy) / nV)
    s1 = chain.let("s_theta1", (W[1] * Vx - W[0] * Vy) / nV)
    R_C = rot_z(c1, s1)
    R_CYO = chain.let_matrix("R_CYO", rot_z(cb, sb) * rot_y(ca_, -sa_))
    P_C = chain.let_matrix("P_C", D + R_CYO * P_O)
    L_w = R_C * L
    q_s1 = chain.let("s1", sp.sqrt((L_w - E).dot(L_w - E)))
    q_s2 = chain.let("s2", sp.sqrt((P_C - A).dot(P_C - A)))
    q_s3 = chain.let("s3", sp.sqrt((P_C - B).dot(P_C - B)))
    R_O = chain.let_matrix("R_O", R_C * R_CYO)
    th4, th5, th6, Rw = wrist_inverse(chain, R_O, R, branches.theta5)
    q = sp.Matrix([q_s1, q_s2, q_s3, th4, th5, th6])
    joints = sp.Matrix([sp.atan2(s1, c1), sp.atan2(sb, cb), sp.atan2(sa_, ca_)])
    diagnostics = {"disc_alpha": disc_alpha, "disc_beta": disc_beta, "cond_wrist": wrist_condition_number(Rw[0, 0])}
    pose = p.col_join(R.reshape(9, 1))
    return InverseKinematics(chain, pose, q, joints, diagnostics, twist, twist_rate)


@dataclass
class JointToActuator:
    chain: Chain
    joints: sp.Matrix
    joints_d: sp.Matrix
    joints_dd: sp.Matrix
    q: sp.Matrix


def derive_joint_to_actuator(model: Model, parametric: bool = False) -> JointToActuator:
    """Actuator coordinates from the serial joint angles (theta1, beta, alpha, th4, th5, th6)."""
    chain = Chain(parametric)
    prm = arm_parameters(chain, model)
    j, jd, jdd = chain.motion_inputs(JOINT_NAMES, "jd", "jdd")
    c1, s1 = chain.let("c_theta1", sp.cos(j[0])), chain.let("s_theta1", sp.sin(j[0]))
    cb, sb = chain.let("c_beta", sp.cos(j[1])), chain.let("s_beta", sp.sin(j[1]))
    ca_, sa_ = chain.let("c_alpha", sp.cos(j[2])), chain.let("s_alpha", sp.sin(j[2]))
    L_w = chain.let_matrix("L_w", rot_z(c1, s1) * prm.L)
    P_C = chain.let_matrix("P_C", prm.D + rot_z(cb, sb) * rot_y(ca_, -sa_) * prm.P_O)
    q = sp.Matrix(
        [
            chain.let("s1", sp.sqrt((L_w - prm.E).dot(L_w - prm.E))),
            chain.let("s2", sp.sqrt((P_C - prm.A).dot(P_C - prm.A))),
            chain.let("s3", sp.sqrt((P_C - prm.B).dot(P_C - prm.B))),
            j[3],
            j[4],
            j[5],
        ]
    )
    return JointToActuator(chain, j, jd, jdd, q)
