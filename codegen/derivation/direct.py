"""Direct kinematics (the paper's ref. [1]): the actuated coordinates q = (s1, s2, s3, th4, th5, th6) give

* theta1 from the planar lever loop |L(theta1) - E| = s1 (``lever``);
* the spherical joint P in the column frame as the intersection of the spheres |P - A| = s2,
  |P - B| = s3 (the actuator triangle) and |P - D| = |P_O| (P on the outrigger) (``triangle``);
* beta, alpha from P - D = Rz(beta) Ry(-alpha) P_O, psi from P lying in the carrier plane
  (``outrigger``); the cylinder angles phi2, phi3 from the rod directions, phi1 from E -> L;
* the wrist's rotations (``wrist``), every body's frame, the joints' rates and accelerations.

No angle is ever taken from a transcendental inverse inside the chain: each joint is carried as a
(cos, sin) pair found algebraically, on the branch that holds the home pose
theta1 = beta = alpha = psi = 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from servosizer.model import Model
from servosizer.model.names import BODY_NAMES, Q_NAMES

from ..chain import Chain, rot_x, rot_y, rot_z
from . import lever, outrigger, triangle, wrist
from .body_tree import Body
from .geometry import ArmParameters, arm_parameters, branch_signs


@dataclass
class DirectKinematics:
    """Everything the direct kinematics derives from q."""

    chain: Chain
    q: sp.Matrix
    qd: sp.Matrix
    qdd: sp.Matrix
    cos_sin: dict[str, tuple[sp.Expr, sp.Expr]]
    bodies: dict[str, Body]
    tcp_position: sp.Matrix
    tcp_rotation: sp.Matrix
    diagnostics: dict[str, sp.Expr]
    rates: dict[str, sp.Expr]
    accelerations: dict[str, sp.Expr]


def _frames(chain: Chain, prm, q, R_C, arm, cpsi, spsi, rods, actuator1, P_C) -> tuple[dict, dict, dict]:
    """Every body's rotation (world axes), the points' world positions, and the wrist's cos and sin."""
    R_C = chain.let_matrix("R_C", R_C)
    R_Y = chain.let_matrix("R_Y", R_C * rot_z(arm.c_beta, arm.s_beta))
    R_O = chain.let_matrix("R_O", R_Y * rot_y(arm.c_alpha, -arm.s_alpha))
    R_T = chain.let_matrix("R_T", R_C * rot_y(cpsi, spsi))
    R_K2 = chain.let_matrix("R_K2", R_T * rot_x(rods.c_phi2, rods.s_phi2))
    R_K3 = chain.let_matrix("R_K3", R_T * rot_x(rods.c_phi3, rods.s_phi3))
    R_K1 = chain.let_matrix("R_K1", rot_z(actuator1.c_phi1, actuator1.s_phi1))
    wrist_cos_sin, R_4, R_5, R_6 = wrist.wrist_rotations(chain, q, R_O)
    rotations = {
        "column": R_C,
        "yoke": R_Y,
        "outrigger": R_O,
        "carrier": R_T,
        "cylinder1": R_K1,
        "rod1": R_K1,
        "cylinder2": R_K2,
        "rod2": R_K2,
        "cylinder3": R_K3,
        "rod3": R_K3,
        "link4": R_4,
        "link5": R_5,
        "link6": R_6,
        "payload": R_6,
    }
    D_w = chain.let_matrix("D_w", R_C * prm.D)
    A_w = chain.let_matrix("A_w", R_C * prm.A)
    B_w = chain.let_matrix("B_w", R_C * prm.B)
    P_w = chain.let_matrix("P_w", R_C * P_C)
    W_w = chain.let_matrix("W_w", D_w + R_O * prm.W_O)
    TCP_w = chain.let_matrix("TCP_w", W_w + R_6 * prm.TCP)
    origins = {"D": D_w, "A": A_w, "B": B_w, "P": P_w, "W": W_w, "TCP": TCP_w}
    return rotations, origins, wrist_cos_sin


def derive_direct(model: Model, parametric: bool = False) -> DirectKinematics:
    """Derive the direct kinematics, every body's frame, and the passive joints' rates and accelerations."""
    chain = Chain(parametric)
    branches = branch_signs(chain, model)
    prm = arm_parameters(chain, model)
    q, qd, qdd = chain.motion_inputs(Q_NAMES, "qd", "qdd")
    s1, s2, s3 = q[0], q[1], q[2]

    # Positions: the lever, the triangle, the outrigger, the carrier and the rods, actuator 1.
    column = lever.lever_position(chain, prm, s1, branches.theta1)
    R_C = rot_z(column.c_theta1, column.s_theta1)
    tri = triangle.triangle_position(chain, prm, s2, s3, branches.trilateration)
    v = tri.P_C - prm.D
    arm = outrigger.outrigger_angles(chain, prm.P_O, v, branches.alpha_from_p)
    vA, cpsi, spsi = outrigger.carrier_angle(chain, prm, tri.P_C, branches.psi)
    rods = triangle.rod_angles(chain, vA, cpsi, spsi, tri.d_ab, s2, s3)
    actuator1 = lever.lever_actuator(chain, prm, R_C, s1)

    # Rotations (world axes), then the origins.
    rotations, origins, wrist_cos_sin = _frames(chain, prm, q, R_C, arm, cpsi, spsi, rods, actuator1, tri.P_C)
    TCP_w, R_6 = origins["TCP"], rotations["link6"]

    # The loop Jacobian, then the joints' rates and accelerations from the loops' velocity and
    # acceleration equations (linear in the unknowns; their matrices are the loop Jacobian).
    j11 = lever.lever_jacobian(chain, actuator1, s1)
    tri_jac = triangle.triangle_jacobian(chain, prm, tri.P_C, v, arm.c_beta, arm.s_beta, s2, s3)
    column_rates = lever.lever_rates(chain, actuator1, j11, s1, qd[0], qdd[0])
    arm_rates = triangle.triangle_rates(chain, tri_jac, v, s2, s3, qd[1], qd[2], qdd[1], qdd[2])
    carrier = outrigger.carrier_rates(chain, cpsi, spsi, rods.t_z, arm_rates.dP, arm_rates.ddP)
    rates_phi, accs_phi = triangle.rod_rates(
        chain, rods, vA, tri.d_ab, arm_rates.dP, arm_rates.ddP, carrier.dt_z, carrier.ddt_z, s2, s3, qd[1], qd[2]
    )
    rate_phi1, acc_phi1 = lever.actuator1_rates(chain, actuator1, column_rates, s1, qd[0])
    rates = {
        "theta1": column_rates.rate_theta1,
        "beta": arm_rates.rate_beta,
        "alpha": arm_rates.rate_alpha,
        "psi": carrier.rate_psi,
        "phi1": rate_phi1,
        "phi2": rates_phi[0],
        "phi3": rates_phi[1],
    }
    accelerations = {
        "theta1": column_rates.acc_theta1,
        "beta": arm_rates.acc_beta,
        "alpha": arm_rates.acc_alpha,
        "psi": carrier.acc_psi,
        "phi1": acc_phi1,
        "phi2": accs_phi[0],
        "phi3": accs_phi[1],
    }

    bodies = _bodies(chain, model, prm, rotations, origins, s1)
    cos_sin = {
        "theta1": (column.c_theta1, column.s_theta1),
        "beta": (arm.c_beta, arm.s_beta),
        "alpha": (arm.c_alpha, arm.s_alpha),
        "psi": (cpsi, spsi),
        "phi1": (actuator1.c_phi1, actuator1.s_phi1),
        "phi2": (rods.c_phi2, rods.s_phi2),
        "phi3": (rods.c_phi3, rods.s_phi3),
        **wrist_cos_sin,
    }
    diagnostics = {
        "cond_arm": triangle.arm_condition_number(chain, j11, tri_jac),
        "cond_wrist": wrist.wrist_condition_number(wrist_cos_sin["th5"][0]),
        "disc_lever": column.disc,
        "disc_triangle": tri.disc,
        "disc_alpha": arm.disc_alpha,
    }
    return DirectKinematics(chain, q, qd, qdd, cos_sin, bodies, TCP_w, R_6, diagnostics, rates, accelerations)


def _bodies(
    chain: Chain,
    model: Model,
    prm: ArmParameters,
    rotations: dict[str, sp.Matrix],
    origins: dict[str, sp.Matrix],
    s1: sp.Expr,
) -> dict[str, Body]:
    """Every body's frame: its rotation, its origin and its centre of mass (from the model)."""
    spec = model.spec
    cyl, rod = spec.actuators.cylinder, spec.actuators.rod

    def body_com(name: str) -> sp.Matrix:
        return chain.parameter_vector(f"c_{name}", getattr(spec.bodies, name).com_m)

    cyl_com = chain.parameter("cyl_com", cyl.com_from_pivot_m)
    rod_com = chain.parameter("rod_com", rod.com_behind_tip_m)
    along_z, along_x = sp.Matrix([0, 0, 1]), sp.Matrix([1, 0, 0])
    zero = sp.zeros(3, 1)
    E, R_K1 = prm.E, rotations["cylinder1"]
    D_w, A_w, B_w, P_w, W_w = (origins[k] for k in ("D", "A", "B", "P", "W"))
    placement = {
        "column": (zero, body_com("column")),
        "yoke": (D_w, body_com("yoke")),
        "outrigger": (D_w, body_com("outrigger")),
        "carrier": (A_w, body_com("carrier")),
        "cylinder1": (E, cyl_com * along_x),
        "rod1": (E + R_K1 * (s1 * along_x), -rod_com * along_x),
        "cylinder2": (A_w, cyl_com * along_z),
        "rod2": (P_w, -rod_com * along_z),
        "cylinder3": (B_w, cyl_com * along_z),
        "rod3": (P_w, -rod_com * along_z),
        "link4": (W_w, body_com("link4")),
        "link5": (W_w, body_com("link5")),
        "link6": (W_w, body_com("link6")),
        "payload": (origins["TCP"], zero),
    }
    bodies = {}
    for name in BODY_NAMES:
        R = rotations[name]
        origin, local = placement[name]
        origin = chain.let_matrix(f"o_{name}", origin)
        bodies[name] = Body(R, origin, chain.let_matrix(f"com_{name}", origin + R * local))
    return bodies
