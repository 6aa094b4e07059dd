"""The model's numbers as the parametric code takes them: points, mass properties, branch signs.

The baked code has these numbers as constants; the parametric code takes them as three input
blocks, named here once (the generator names the symbols of the derivation the same way, and a
test checks that every number of the derivation is one of these, with the same value).
"""

from __future__ import annotations

from dataclasses import astuple, dataclass

import numpy as np

from .names import XYZ
from .schema import Model, ModelError

#: The points of ``[points]``: (prefix of the parameter names, field of the model file).
POINT_FIELDS = (
    ("E", "E_world_m"),
    ("L", "L_column_m"),
    ("D", "D_column_m"),
    ("A", "A_column_m"),
    ("B", "B_column_m"),
    ("PO", "P_outrigger_m"),
    ("WO", "W_outrigger_m"),
    ("TCP", "TCP_flange_m"),
)
POINT_PARAMETER_NAMES = tuple(f"{prefix}_{axis}" for prefix, _ in POINT_FIELDS for axis in XYZ)
#: The rigid bodies whose mass, centre of mass and inertia the dynamics take.
RIGID_BODY_NAMES = ("column", "yoke", "outrigger", "carrier", "link4", "link5", "link6")
_INERTIA_AXES = ("xx", "yy", "zz")
_PRODUCT_AXES = ("xy", "xz", "yz")
MASS_PARAMETER_NAMES = (
    *(f"g_{axis}" for axis in XYZ),
    *(
        name
        for body in RIGID_BODY_NAMES
        for name in (
            f"m_{body}",
            *(f"c_{body}_{axis}" for axis in XYZ),
            *(f"I_{body}_{axes}" for axes in _INERTIA_AXES + _PRODUCT_AXES),
        )
    ),
    "m_cylinder",
    "cyl_com",
    "I_cylinder_transverse",
    "I_cylinder_excess",
    "m_rod",
    "rod_com",
    "I_rod_transverse",
    "I_rod_excess",
)


@dataclass(frozen=True)
class Branches:
    """Signs (+1 or -1) that select the home-pose branch of each closed-form solution."""

    theta1: int
    alpha_from_p: int
    trilateration: int
    psi: int
    alpha_from_w: int
    beta_from_w: int
    theta5: int


BRANCH_PARAMETER_NAMES = tuple(f"branch_{name}" for name in Branches.__dataclass_fields__)


def home_branches(model: Model) -> Branches:
    """Branch signs for which the closed forms pass through the home pose (a singular home pose is
    refused, naming the point that makes it so)."""
    p = model.spec.points

    def sign(value: float, field: str, what: str) -> int:
        if abs(value) < 1e-12:
            raise ModelError(f"{model.source}: invalid model\n  points.{field}: the home pose is singular for {what}")
        return 1 if value > 0 else -1

    e, lever = np.array(p.E_world_m), np.array(p.L_column_m)
    a, b, d = np.array(p.A_column_m), np.array(p.B_column_m), np.array(p.D_column_m)
    p_o, w_o = np.array(p.P_outrigger_m), np.array(p.W_outrigger_m)
    # a c + b s = r is solved as c = (a u - b w)/R, s = (b u + a w)/R with w = sigma sqrt(1-u^2);
    # at angle 0, w = -b/R, so sigma = sign(-b).
    b_theta1 = e[1] * lever[0] - e[0] * lever[1]
    e1 = (b - a) / np.linalg.norm(b - a)
    perp = (d - a) - np.dot(d - a, e1) * e1
    e3 = np.cross(e1, perp / np.linalg.norm(perp))
    p_home = d + p_o
    b_beta = d[1] * w_o[0] - d[0] * w_o[1]
    return Branches(
        theta1=sign(-b_theta1, "L_column_m", "the lever loop (actuator 1 at a dead point)"),
        alpha_from_p=sign(-p_o[0], "P_outrigger_m", "alpha from P"),
        trilateration=sign(float(np.dot(p_home - a, e3)), "P_outrigger_m", "the actuator triangle"),
        psi=sign(float(p_home[2] - a[2]), "P_outrigger_m", "the carrier angle psi"),
        alpha_from_w=sign(-w_o[0], "W_outrigger_m", "alpha from the wrist centre"),
        beta_from_w=sign(-b_beta, "W_outrigger_m", "beta from the wrist centre"),
        theta5=model.spec.branches.wrist_theta5_sign,
    )


def point_values(model: Model) -> np.ndarray:
    """The ``points`` block, in :data:`POINT_PARAMETER_NAMES` order (m)."""
    points = model.spec.points
    return np.array([v for _, field in POINT_FIELDS for v in getattr(points, field)], dtype=float)


def mass_values(model: Model) -> np.ndarray:
    """The ``mass`` block, in :data:`MASS_PARAMETER_NAMES` order (SI)."""
    spec = model.spec
    values = list(spec.environment.gravity_m_s2)
    for name in RIGID_BODY_NAMES:
        body = getattr(spec.bodies, name)
        values += [body.mass_kg, *body.com_m, *body.inertia_kg_m2, *body.inertia_products_kg_m2]
    cylinder, rod = spec.actuators.cylinder, spec.actuators.rod
    for body, com in ((cylinder, cylinder.com_from_pivot_m), (rod, rod.com_behind_tip_m)):
        excess = body.inertia_axial_kg_m2 - body.inertia_transverse_kg_m2
        values += [body.mass_kg, com, body.inertia_transverse_kg_m2, excess]
    return np.array(values, dtype=float)


def branch_values(model: Model) -> np.ndarray:
    """The ``branches`` block, in :data:`BRANCH_PARAMETER_NAMES` order."""
    return np.array(astuple(home_branches(model)), dtype=float)


def parameter_values(model: Model) -> dict[str, float]:
    """Every number of the parametric code by name."""
    names = POINT_PARAMETER_NAMES + MASS_PARAMETER_NAMES + BRANCH_PARAMETER_NAMES
    values = np.concatenate([point_values(model), mass_values(model), branch_values(model)])
    return dict(zip(names, values.tolist(), strict=True))
