"""The actuator triangle: actuators 2 and 3 from A and B on the carrier meet at the spherical joint P."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..chain import Chain
from .geometry import ArmParameters, Sign, Z


@dataclass
class TrianglePosition:
    P_C: sp.Matrix  # P in the column frame
    disc: sp.Expr
    d_ab: sp.Expr  # |AB| along the column's y


def triangle_position(chain: Chain, prm: ArmParameters, s2: sp.Expr, s3: sp.Expr, sigma: Sign) -> TrianglePosition:
    """P (column frame) from three spheres: |P - A| = s2, |P - B| = s3, |P - D| = |P_O|."""
    A, B, D, P_O = prm.A, prm.B, prm.D, prm.P_O
    d_ab = B[1] - A[1]
    DA = D - A
    i_d = DA[1]
    perp = sp.Matrix([DA[0], 0, DA[2]])
    j_d = sp.sqrt(perp.dot(perp))
    e1 = sp.Matrix([0, 1, 0])
    e2 = perp / j_d
    e3 = e1.cross(e2)
    rho2 = P_O.dot(P_O)
    x_t = chain.let("tri_x", (s2**2 - s3**2 + d_ab**2) / (2 * d_ab))
    y_t = chain.let("tri_y", (s2**2 - rho2 + i_d**2 + j_d**2 - 2 * i_d * x_t) / (2 * j_d))
    zz_t = chain.let("tri_zz", s2**2 - x_t**2 - y_t**2)
    z_t = chain.let("tri_z", sigma * sp.sqrt(zz_t))
    P_C = chain.let_matrix("P_C", A + x_t * e1 + y_t * e2 + z_t * e3)
    disc = chain.let("tri_disc", zz_t / s2**2)
    return TrianglePosition(P_C, disc, d_ab)


@dataclass
class RodAngles:
    """The rods' directions in the carrier frame: (0, -sin phi, cos phi) s."""

    t_z: sp.Expr
    c_phi2: sp.Expr
    s_phi2: sp.Expr
    c_phi3: sp.Expr
    s_phi3: sp.Expr


def rod_angles(
    chain: Chain, vA: sp.Matrix, c_psi: sp.Expr, s_psi: sp.Expr, d_ab: sp.Expr, s2: sp.Expr, s3: sp.Expr
) -> RodAngles:
    t_z = chain.let("tri_tz", s_psi * vA[0] + c_psi * vA[2])
    return RodAngles(
        t_z,
        chain.let("c_phi2", t_z / s2),
        chain.let("s_phi2", -vA[1] / s2),
        chain.let("c_phi3", t_z / s3),
        chain.let("s_phi3", -(vA[1] - d_ab) / s3),
    )


@dataclass
class TriangleJacobian:
    """d(s2, s3)/d(beta, alpha) and the pieces of P's motion it is made of (column frame)."""

    y_Y: sp.Matrix
    dP_dbeta: sp.Matrix
    dP_dalpha: sp.Matrix
    uA: sp.Matrix
    uB: sp.Matrix
    m11: sp.Expr
    m12: sp.Expr
    m21: sp.Expr
    m22: sp.Expr


def triangle_jacobian(
    chain: Chain, prm: ArmParameters, P_C: sp.Matrix, v: sp.Matrix, c_beta: sp.Expr, s_beta: sp.Expr, s2, s3
) -> TriangleJacobian:
    y_Y = sp.Matrix([-s_beta, c_beta, 0])
    dP_dbeta = Z.cross(v)
    dP_dalpha = (-y_Y).cross(v)
    uA = (P_C - prm.A) / s2
    uB = (P_C - prm.B) / s3
    m11, m12 = chain.let("jac_s2_beta", uA.dot(dP_dbeta)), chain.let("jac_s2_alpha", uA.dot(dP_dalpha))
    m21, m22 = chain.let("jac_s3_beta", uB.dot(dP_dbeta)), chain.let("jac_s3_alpha", uB.dot(dP_dalpha))
    return TriangleJacobian(y_Y, dP_dbeta, dP_dalpha, uA, uB, m11, m12, m21, m22)


@dataclass
class TriangleRates:
    rate_beta: sp.Expr
    rate_alpha: sp.Expr
    acc_beta: sp.Expr
    acc_alpha: sp.Expr
    dP: sp.Matrix
    ddP: sp.Matrix


def triangle_rates(chain: Chain, jac: TriangleJacobian, v: sp.Matrix, s2, s3, qd2, qd3, qdd2, qdd3) -> TriangleRates:
    """(s2', s3') = M (beta', alpha'), P' = w_r x v with w_r = beta' z - alpha' y_Y (column frame)."""
    m11, m12, m21, m22 = jac.m11, jac.m12, jac.m21, jac.m22
    y_Y, uA, uB = jac.y_Y, jac.uA, jac.uB
    det_m = chain.let("jac_tri_det", m11 * m22 - m12 * m21)
    rate_b = chain.let("rate_beta", (qd2 * m22 - m12 * qd3) / det_m)
    rate_a = chain.let("rate_alpha", (m11 * qd3 - m21 * qd2) / det_m)
    w_r = chain.let_matrix("w_rel", rate_b * Z - rate_a * y_Y)
    dP = chain.let_matrix("dP_C", w_r.cross(v))
    dy_Y = rate_b * Z.cross(y_Y)
    h = chain.let_matrix("ddP_conv", -rate_a * dy_Y.cross(v) + w_r.cross(dP))
    rhs2 = chain.let("tri_rhs2", qdd2 - uA.dot(h) - (dP.dot(dP) - qd2**2) / s2)
    rhs3 = chain.let("tri_rhs3", qdd3 - uB.dot(h) - (dP.dot(dP) - qd3**2) / s3)
    acc_b = chain.let("acc_beta", (rhs2 * m22 - m12 * rhs3) / det_m)
    acc_a = chain.let("acc_alpha", (m11 * rhs3 - m21 * rhs2) / det_m)
    ddP = chain.let_matrix("ddP_C", acc_b * jac.dP_dbeta + acc_a * jac.dP_dalpha + h)
    return TriangleRates(rate_b, rate_a, acc_b, acc_a, dP, ddP)


def rod_rates(
    chain: Chain, rods: RodAngles, vA: sp.Matrix, d_ab, dP: sp.Matrix, ddP: sp.Matrix, dt_z, ddt_z, s2, s3, qd2, qd3
) -> tuple[list[sp.Expr], list[sp.Expr]]:
    """Cylinders 2, 3: phi = atan2(-(P - pivot)_y, t_z); their rates and accelerations."""
    t_z = rods.t_z
    rates_phi, accs_phi = [], []
    for name, y_rel, length, dlength in (("phi2", vA[1], s2, qd2), ("phi3", vA[1] - d_ab, s3, qd3)):
        rate = chain.let(f"rate_{name}", (-t_z * dP[1] + y_rel * dt_z) / length**2)
        acc = chain.let(f"acc_{name}", (-t_z * ddP[1] + y_rel * ddt_z) / length**2 - 2 * rate * dlength / length)
        rates_phi.append(rate)
        accs_phi.append(acc)
    return rates_phi, accs_phi


def arm_condition_number(chain: Chain, j11: sp.Expr, jac: TriangleJacobian) -> sp.Expr:
    """The arm's loop Jacobian d(s1, s2, s3)/d(theta1, beta, alpha) is block diagonal: its condition
    number from |j11| and the 2x2 block's singular values in closed form, Q + R and |Q - R|."""
    m11, m12, m21, m22 = jac.m11, jac.m12, jac.m21, jac.m22
    q_sv = chain.let("jac_tri_q", sp.sqrt(((m11 + m22) / 2) ** 2 + ((m21 - m12) / 2) ** 2))
    r_sv = chain.let("jac_tri_r", sp.sqrt(((m11 - m22) / 2) ** 2 + ((m21 + m12) / 2) ** 2))
    sig_max = q_sv + r_sv
    sig_min = sp.Abs(q_sv - r_sv)
    abs_j11 = sp.Abs(j11)
    return sp.Max(abs_j11, sig_max) / sp.Min(abs_j11, sig_min)
