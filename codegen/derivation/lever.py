"""The column's lever mechanism: actuator 1 (E to L) turns the column by theta1 in a horizontal plane."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..chain import Chain
from .geometry import ArmParameters, Sign, Z, solve_cos_sin


@dataclass
class LeverPosition:
    c_theta1: sp.Expr
    s_theta1: sp.Expr
    disc: sp.Expr


def lever_position(chain: Chain, prm: ArmParameters, s1: sp.Expr, sigma: Sign) -> LeverPosition:
    """theta1 from the loop |Rz(theta1) L - E|^2 = s1^2, i.e. a cos + b sin = r."""
    E, L = prm.E, prm.L
    a1 = E[0] * L[0] + E[1] * L[1]
    b1 = E[1] * L[0] - E[0] * L[1]
    r1 = (L.dot(L) + E.dot(E) - s1**2) / 2 - E[2] * L[2]
    return LeverPosition(*solve_cos_sin(chain, "theta1", a1, b1, r1, sigma))


@dataclass
class LeverActuator:
    L_w: sp.Matrix  # the lever pin, world
    EL: sp.Matrix  # E -> L
    c_phi1: sp.Expr
    s_phi1: sp.Expr


def lever_actuator(chain: Chain, prm: ArmParameters, R_C: sp.Matrix, s1: sp.Expr) -> LeverActuator:
    """Actuator 1's direction: horizontal, from E to L."""
    L_w = chain.let_matrix("L_w", R_C * prm.L)
    EL = L_w - prm.E
    return LeverActuator(L_w, EL, chain.let("c_phi1", EL[0] / s1), chain.let("s_phi1", EL[1] / s1))


def lever_jacobian(chain: Chain, actuator: LeverActuator, s1: sp.Expr) -> sp.Expr:
    """d s1 / d theta1 (s1 depends on theta1 alone)."""
    return chain.let("jac_s1_theta1", actuator.EL.dot(Z.cross(actuator.L_w)) / s1)


@dataclass
class LeverRates:
    rate_theta1: sp.Expr
    acc_theta1: sp.Expr
    dL: sp.Matrix
    ddL: sp.Matrix


def lever_rates(chain: Chain, actuator: LeverActuator, j11: sp.Expr, s1: sp.Expr, qd1: sp.Expr, qdd1: sp.Expr):
    """theta1' and theta1'' from s1 s1' = (L - E) . L', L' = theta1' z x L."""
    L_w, EL = actuator.L_w, actuator.EL
    zxL = Z.cross(L_w)
    rate1 = chain.let("rate_theta1", qd1 / j11)
    dL = chain.let_matrix("dL_w", rate1 * zxL)
    ddL_conv = -(rate1**2) * sp.Matrix([L_w[0], L_w[1], 0])
    acc1 = chain.let("acc_theta1", (qdd1 - EL.dot(ddL_conv) / s1 - (dL.dot(dL) - qd1**2) / s1) / j11)
    ddL = chain.let_matrix("ddL_w", acc1 * zxL + ddL_conv)
    return LeverRates(rate1, acc1, dL, ddL)


def actuator1_rates(
    chain: Chain, actuator: LeverActuator, rates: LeverRates, s1: sp.Expr, qd1: sp.Expr
) -> tuple[sp.Expr, sp.Expr]:
    """Cylinder 1's rate and acceleration: phi1 = atan2(EL_y, EL_x)."""
    EL, dL, ddL = actuator.EL, rates.dL, rates.ddL
    rate_phi1 = chain.let("rate_phi1", (EL[0] * dL[1] - EL[1] * dL[0]) / s1**2)
    acc_phi1 = chain.let("acc_phi1", (EL[0] * ddL[1] - EL[1] * ddL[0]) / s1**2 - 2 * rate_phi1 * qd1 / s1)
    return rate_phi1, acc_phi1
