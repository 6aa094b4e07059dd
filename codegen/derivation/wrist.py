"""The spherical wrist: theta4 about the outrigger's x, theta5 about y, theta6 about x."""

from __future__ import annotations

import sympy as sp

from ..chain import Chain, rot_x, rot_y
from .geometry import Sign


def wrist_rotations(
    chain: Chain, q: sp.Matrix, R_O: sp.Matrix
) -> tuple[dict[str, tuple[sp.Expr, sp.Expr]], sp.Matrix, sp.Matrix, sp.Matrix]:
    """cos and sin of the wrist angles, and the links' rotations R_4, R_5, R_6 (world axes)."""
    c4, s4 = chain.let("c_th4", sp.cos(q[3])), chain.let("s_th4", sp.sin(q[3]))
    c5, s5 = chain.let("c_th5", sp.cos(q[4])), chain.let("s_th5", sp.sin(q[4]))
    c6, s6 = chain.let("c_th6", sp.cos(q[5])), chain.let("s_th6", sp.sin(q[5]))
    R_4 = chain.let_matrix("R_4", R_O * rot_x(c4, s4))
    R_5 = chain.let_matrix("R_5", R_4 * rot_y(c5, s5))
    R_6 = chain.let_matrix("R_6", R_5 * rot_x(c6, s6))
    return {"th4": (c4, s4), "th5": (c5, s5), "th6": (c6, s6)}, R_4, R_5, R_6


def wrist_condition_number(cos_theta5: sp.Expr) -> sp.Expr:
    """The wrist Jacobian's condition number, infinite at theta5 = 0 (axes 4 and 6 aligned)."""
    cos5 = sp.Abs(cos_theta5)
    return sp.sqrt((1 + cos5) / (1 - cos5))


def wrist_inverse(
    chain: Chain, R_O: sp.Matrix, R: sp.Matrix, sigma: Sign
) -> tuple[sp.Expr, sp.Expr, sp.Expr, sp.Matrix]:
    """theta4, theta5, theta6 from Rx(th4) Ry(th5) Rx(th6) = R_O^T R, theta5 with the sign sigma."""
    Rw = chain.let_matrix("Rw", R_O.T * R)
    sin5 = chain.let("sin5", sp.sqrt(Rw[1, 0] ** 2 + Rw[2, 0] ** 2))
    th5 = chain.let("th5", sp.atan2(sigma * sin5, Rw[0, 0]))
    th4 = chain.let("th4", sp.atan2(sigma * Rw[1, 0], -sigma * Rw[2, 0]))
    th6 = chain.let("th6", sp.atan2(sigma * Rw[0, 1], sigma * Rw[0, 2]))
    return th4, th5, th6, Rw
