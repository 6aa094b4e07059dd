"""The arm's fixed points as chain parameters, the home-pose branch signs and the a cos + b sin = r solve."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import sympy as sp

from servosizer.model import Model
from servosizer.model.parameters import Branches, home_branches

from ..chain import Chain

Z = sp.Matrix([0, 0, 1])
#: A branch sign: +1 or -1 in the baked code, a symbol (an input) in the parametric code.
Sign = int | sp.Expr


def branch_signs(chain: Chain, model: Model) -> Branches:
    """The home-pose branch signs: numbers in the baked code, inputs ``branch_*`` in the parametric code."""
    signs = home_branches(model)
    if not chain.parametric:
        return signs
    return Branches(**{name: chain.parameter(f"branch_{name}", value) for name, value in asdict(signs).items()})


def solve_cos_sin(
    chain: Chain, name: str, a: sp.Expr, b: sp.Expr, r: sp.Expr, sigma: Sign
) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """Solve a cos(x) + b sin(x) = r on a branch: (cos x, sin x, 1 - u^2)."""
    radius = chain.let(f"{name}_R", sp.sqrt(a**2 + b**2))
    u = chain.let(f"{name}_u", r / radius)
    disc = chain.let(f"{name}_disc", 1 - u**2)
    w = chain.let(f"{name}_w", sigma * sp.sqrt(disc))
    c = chain.let(f"c_{name}", (a * u - b * w) / radius)
    s = chain.let(f"s_{name}", (b * u + a * w) / radius)
    return c, s, disc


@dataclass
class ArmParameters:
    """The model's points: E (world), L, D, A, B (column frame), P, W (outrigger frame), the TCP (flange)."""

    E: sp.Matrix
    L: sp.Matrix
    D: sp.Matrix
    A: sp.Matrix
    B: sp.Matrix
    P_O: sp.Matrix
    W_O: sp.Matrix
    TCP: sp.Matrix


def arm_parameters(chain: Chain, model: Model) -> ArmParameters:
    p = model.spec.points
    return ArmParameters(
        E=chain.parameter_vector("E", p.E_world_m),
        L=chain.parameter_vector("L", p.L_column_m),
        D=chain.parameter_vector("D", p.D_column_m),
        A=chain.parameter_vector("A", p.A_column_m),
        B=chain.parameter_vector("B", p.B_column_m),
        P_O=chain.parameter_vector("PO", p.P_outrigger_m),
        W_O=chain.parameter_vector("WO", p.W_outrigger_m),
        TCP=chain.parameter_vector("TCP", p.TCP_flange_m),
    )
