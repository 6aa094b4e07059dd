"""The outrigger on its double joint D (beta about z, alpha about the yoke's -y) and the carrier
(psi about the column's y at A), both placed by the triangle's vertex P."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..chain import Chain
from .geometry import ArmParameters, Sign, solve_cos_sin


@dataclass
class OutriggerAngles:
    c_alpha: sp.Expr
    s_alpha: sp.Expr
    disc_alpha: sp.Expr
    c_beta: sp.Expr
    s_beta: sp.Expr


def outrigger_angles(chain: Chain, P_O: sp.Matrix, v: sp.Matrix, sigma_alpha: Sign) -> OutriggerAngles:
    """alpha, beta from P - D = v = Rz(beta) Ry(-alpha) P_O."""
    ca_, sa_, disc_alpha = solve_cos_sin(chain, "alpha", P_O[2], P_O[0], v[2], sigma_alpha)
    r_xy = chain.let("beta_rx", P_O[0] * ca_ - P_O[2] * sa_)
    n_xy = chain.let("beta_n", r_xy**2 + P_O[1] ** 2)
    cb = chain.let("c_beta", (v[0] * r_xy + v[1] * P_O[1]) / n_xy)
    sb = chain.let("s_beta", (v[1] * r_xy - v[0] * P_O[1]) / n_xy)
    return OutriggerAngles(ca_, sa_, disc_alpha, cb, sb)


def carrier_angle(chain: Chain, prm: ArmParameters, P_C: sp.Matrix, sigma: Sign) -> tuple[sp.Matrix, sp.Expr, sp.Expr]:
    """vA = P - A, and psi from P - A having no x component in the carrier frame T = C Ry(psi)."""
    vA = P_C - prm.A
    n_psi = chain.let("psi_n", sp.sqrt(vA[0] ** 2 + vA[2] ** 2))
    cpsi = chain.let("c_psi", sigma * vA[2] / n_psi)
    spsi = chain.let("s_psi", sigma * vA[0] / n_psi)
    return vA, cpsi, spsi


@dataclass
class CarrierRates:
    rate_psi: sp.Expr
    acc_psi: sp.Expr
    dt_z: sp.Expr  # the rods' in-plane length t_z, its rate and acceleration
    ddt_z: sp.Expr


def carrier_rates(
    chain: Chain, cpsi: sp.Expr, spsi: sp.Expr, t_z: sp.Expr, dP: sp.Matrix, ddP: sp.Matrix
) -> CarrierRates:
    """(P - A) . x_T(psi) = 0 with x_T = (c, 0, -s), z_T = (s, 0, c) in the column frame."""
    x_T = sp.Matrix([cpsi, 0, -spsi])
    z_T = sp.Matrix([spsi, 0, cpsi])
    dP_xT, dP_zT = chain.let("dP_xT", dP.dot(x_T)), chain.let("dP_zT", dP.dot(z_T))
    rate_psi = chain.let("rate_psi", dP_xT / t_z)
    acc_psi = chain.let("acc_psi", (ddP.dot(x_T) - 2 * rate_psi * dP_zT) / t_z)
    # t_z' = P' . z_T, t_z'' = P'' . z_T + psi' P' . x_T
    ddt_z = chain.let("ddt_z", ddP.dot(z_T) + rate_psi * dP_xT)
    return CarrierRates(rate_psi, acc_psi, dP_zT, ddt_z)
