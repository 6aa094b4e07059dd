"""The generated functions: which chain outputs each compiled function returns, under which names."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import casadi as ca
import sympy as sp

from servosizer.model import Model
from servosizer.model.names import (
    BODY_NAMES,
    DRIVE_PARAMETER_NAMES,
    FRICTION_PARAMETER_NAMES,
    PASSIVE_NAMES,
    POSE_NAMES,
    Q_NAMES,
    ROTATION_NAMES,
    XYZ,
)
from servosizer.model.parameters import BRANCH_PARAMETER_NAMES, MASS_PARAMETER_NAMES, POINT_PARAMETER_NAMES

from .chain import Chain
from .derivation.direct import derive_direct
from .derivation.dynamics import Dynamics, derive_dynamics
from .derivation.inverse import derive_inverse, derive_joint_to_actuator
from .derivation.motion import derive_motion


@dataclass
class FunctionSpec:
    """One compiled function: named input blocks and named scalar outputs.

    ``jacobian = (k, blocks)`` appends, after the outputs, the Jacobian of the first ``k``
    outputs with respect to the named input blocks (CasADi's AD), row-major.

    ``solve = (unknown, symbols, rhs)``: the outputs are expressions affine in the ``symbols`` of
    a block ``unknown`` that is not an input; the function returns the solution x of
    outputs(x) = input block ``rhs`` (forward dynamics: tau(qdd) = torque).
    """

    name: str
    doc: str
    chain: Chain
    inputs: list[tuple[str, list[sp.Symbol]]]
    outputs: list[tuple[str, sp.Expr]] = field(default_factory=list)
    jacobian: tuple[int, tuple[str, ...]] | None = None
    solve: tuple[str, list[sp.Symbol], str] | None = None
    output_labels: list[str] | None = None  # names of a solve's results (the outputs name the equations)
    scalar_only: bool = False  # emit CasADi's scalar C alone, no batched kernel (a huge kernel: compile time)

    def output_names(self) -> list[str]:
        if self.output_labels is not None:
            return list(self.output_labels)
        names = [name for name, _ in self.outputs]
        if self.jacobian is None:
            return names
        count, blocks = self.jacobian
        wrt = [s.name for block, symbols in self.inputs if block in blocks for s in symbols]
        return names + [f"d{names[i]}_d{w}" for i in range(count) for w in wrt]

    def add(self, name: str, expr: sp.Expr) -> None:
        self.outputs.append((name, expr))

    def add_vector(self, prefix: str, vector: sp.Matrix, names: tuple[str, ...] = XYZ) -> None:
        for name, value in zip(names, list(vector), strict=True):
            self.add(f"{prefix}{name}", value)


def _rotation_row_major(R: sp.Matrix) -> list[sp.Expr]:
    return [R[i, j] for i in range(3) for j in range(3)]


def kinematics_functions(model: Model, parametric: bool = False) -> list[FunctionSpec]:
    """Direct and inverse kinematics and body motion, as compiled functions."""
    dk = derive_direct(model, parametric)
    chain = dk.chain
    q_block = [("q", list(dk.q))]
    motion_blocks = [*q_block, ("qd", list(dk.qd)), ("qdd", list(dk.qdd))]

    direct = FunctionSpec(
        "direct_kinematics",
        "q -> passive joint angles (rad), TCP position (m) and rotation (row-major), conditioning",
        chain,
        q_block,
    )
    for name in PASSIVE_NAMES:
        c, s = dk.cos_sin[name]
        direct.add(name, sp.atan2(s, c))
    direct.add_vector("tcp_", dk.tcp_position)
    for name, value in zip(ROTATION_NAMES, _rotation_row_major(dk.tcp_rotation), strict=True):
        direct.add(name, value)
    for name, value in dk.diagnostics.items():
        direct.add(name, value)

    poses = FunctionSpec(
        "body_poses",
        "q -> every body's rotation (row-major, world axes), origin and centre of mass (m)",
        chain,
        q_block,
    )
    for body in BODY_NAMES:
        frame = dk.bodies[body]
        for name, value in zip(ROTATION_NAMES, _rotation_row_major(frame.rotation), strict=True):
            poses.add(f"{body}.{name}", value)
        poses.add_vector(f"{body}.origin_", frame.origin)
        poses.add_vector(f"{body}.com_", frame.com)

    motion = FunctionSpec(
        "body_motion",
        "(q, qd, qdd) -> every body's angular velocity and acceleration, origin and centre-of-mass "
        "velocity and acceleration (world axes, SI), and the passive joints' rates",
        chain,
        motion_blocks,
    )
    body_motion = derive_motion(dk)
    for body in BODY_NAMES:
        m = body_motion.bodies[body]
        motion.add_vector(f"{body}.omega_", m.omega)
        motion.add_vector(f"{body}.omegad_", m.omegad)
        motion.add_vector(f"{body}.v_", m.v_origin)
        motion.add_vector(f"{body}.a_", m.a_origin)
        motion.add_vector(f"{body}.vc_", m.v_com)
        motion.add_vector(f"{body}.ac_", m.a_com)
    for name in PASSIVE_NAMES:
        motion.add(f"{name}_rate", dk.rates[name])
        motion.add(f"{name}_acc", body_motion.accelerations[name])

    ik = derive_inverse(model, with_motion=False, parametric=parametric)
    pose_block = [("pose", [s for s in ik.pose])]
    inverse = FunctionSpec(
        "inverse_kinematics",
        "TCP pose (position m, rotation row-major) -> q on the model's branch, arm joints, conditioning",
        ik.chain,
        pose_block,
    )
    inverse.add_vector("", ik.q, Q_NAMES)
    inverse.add_vector("", ik.joints, ("theta1", "beta", "alpha"))
    for name, value in ik.diagnostics.items():
        inverse.add(name, value)

    ikm = derive_inverse(model, with_motion=True, parametric=parametric)
    inverse_motion = _motion_function(
        "inverse_kinematics_motion",
        "TCP pose, twist (v, omega) and its rate (a, omegad), world axes -> (q, qd, qdd)",
        ikm.chain,
        [("pose", list(ikm.pose)), ("twist", ikm.twist), ("twist_rate", ikm.twist_rate)],
        ikm.q,
    )
    for name, value in ikm.diagnostics.items():
        inverse_motion.add(name, value)

    ja = derive_joint_to_actuator(model, parametric)
    joint = _motion_function(
        "joint_to_actuator_motion",
        "serial joint angles (theta1, beta, alpha, th4, th5, th6), rates, accelerations -> (q, qd, qdd)",
        ja.chain,
        [("joints", list(ja.joints)), ("joints_d", list(ja.joints_d)), ("joints_dd", list(ja.joints_dd))],
        ja.q,
    )
    return [direct, poses, motion, inverse, inverse_motion, joint]


def _motion_function(
    name: str, doc: str, chain: Chain, inputs: list[tuple[str, list[sp.Symbol]]], q: sp.Matrix
) -> FunctionSpec:
    """A function returning q and its exact first and second time derivatives (chain rule)."""
    spec = FunctionSpec(name, doc, chain, inputs)
    qd = chain.let_matrix("qd", chain.dt(q))
    spec.add_vector("q_", q, Q_NAMES)
    spec.add_vector("qd_", qd, Q_NAMES)
    spec.add_vector("qdd_", chain.dt(qd), Q_NAMES)
    return spec


def dynamics_functions(model: Model, parametric: bool = False) -> list[FunctionSpec]:
    """Inverse dynamics (exact and the paper's form), lean motor torques, and their Jacobian."""
    specs = []
    for form, name in (("exact", "inverse_dynamics"), ("paper", "inverse_dynamics_paper")):
        dyn = derive_dynamics(model, form, parametric)
        blocks = _dynamics_blocks(dyn)
        spec = FunctionSpec(
            name,
            f"({', '.join(b for b, _ in blocks)}) -> motor torques (N m), friction bands, motor speeds and "
            f"accelerations (rad/s, rad/s^2), screw forces (N), wrist joint moments (N m), column moment, "
            f"f_P and loop loads (N, world): the {form} form",
            dyn.chain,
            blocks,
        )
        for key, value in dyn.outputs.items():
            spec.add(key, value)
        specs.append(spec)
        if form == "exact":
            lean = FunctionSpec("motor_torques", "the six motor torques alone (N m), exact form", dyn.chain, blocks)
            for i, torque in enumerate(dyn.motor_torques):
                lean.add(f"M{i + 1}", torque)
            specs.append(lean)
            # The full Jacobian in one kernel (the passes share the torques and each other's
            # intermediates: 19k operations against 27k in three), and the two subsets that the
            # simulator, the timing NLP and the drive design ask for alone.
            for suffix, wrt in (("", ("q", "qd", "qdd", "drive")), ("_rates", ("qd", "qdd")), ("_drive", ("drive",))):
                jac = FunctionSpec(
                    f"motor_torques_jacobian{suffix}",
                    f"motor torques and their Jacobian with respect to {', '.join(wrt)}",
                    dyn.chain,
                    blocks,
                    jacobian=(6, wrt),
                )
                for i, torque in enumerate(dyn.motor_torques):
                    jac.add(f"M{i + 1}", torque)
                specs.append(jac)
            torque_block = [sp.Symbol(f"torque_M{i + 1}") for i in range(6)]
            forward_blocks = [(b, s) if b != "qdd" else ("torque", torque_block) for b, s in blocks]
            forward = FunctionSpec(
                "forward_dynamics",
                "(q, qd, motor torques, drive, friction) -> qdd solving A(q) qdd + b(q, qd) = torque "
                "(friction off or smooth; the sign rule depends on qdd at rest)",
                dyn.chain,
                forward_blocks,
                solve=("qdd", list(dyn.kinematics.qdd), "torque"),
                output_labels=[f"qdd_{n}" for n in Q_NAMES],
            )
            for i, torque in enumerate(dyn.motor_torques):
                forward.add(f"M{i + 1}", torque)
            specs.append(forward)
    return specs


def _dynamics_blocks(dyn: Dynamics) -> list[tuple[str, list[sp.Symbol]]]:
    dk = dyn.kinematics
    return [
        ("q", list(dk.q)),
        ("qd", list(dk.qd)),
        ("qdd", list(dk.qdd)),
        ("drive", list(dyn.drive)),
        ("friction", list(dyn.switches)),
    ]


#: What ``servosizer size`` calls of a model's code (the sizing and its report): what a model of another
#: geometry compiles to be sized.
SIZE_FUNCTIONS = (
    "direct_kinematics",
    "body_poses",
    "inverse_kinematics",
    "inverse_kinematics_motion",
    "joint_to_actuator_motion",
    "inverse_dynamics",
    "motor_torques",
    "motor_torques_jacobian_rates",
)

#: The parametric library's functions: those a geometry or mass variant's sizing, report and
#: simulation call (a sweep's), and the motor torques' Jacobian with respect to the points (the
#: geometry study's).
PARAMETRIC_FUNCTIONS = (
    *SIZE_FUNCTIONS,
    "forward_dynamics",
    "motor_torques_jacobian_points",
    "task_torques_jacobian_points",
)
#: The model's numbers as input blocks of the parametric code, named as the runtime names them.
MODEL_BLOCKS = (
    ("points", POINT_PARAMETER_NAMES),
    ("mass", MASS_PARAMETER_NAMES),
    ("branches", BRANCH_PARAMETER_NAMES),
)


def parametric_functions(model: Model) -> list[FunctionSpec | ComposedSpec]:
    """:data:`PARAMETRIC_FUNCTIONS` with the points, mass properties and branch signs as inputs.

    The derivation is the baked one; the model's numbers are its symbols, here made input blocks
    (``points``, ``mass``, ``branches``, every function the same three) instead of constants.
    """
    specs = {spec.name: spec for spec in kinematics_functions(model, True) + dynamics_functions(model, True)}
    lean = specs["motor_torques"]
    specs["motor_torques_jacobian_points"] = FunctionSpec(
        "motor_torques_jacobian_points",
        "motor torques and their Jacobian with respect to the points at given (q, qd, qdd) (N m per m)",
        lean.chain,
        list(lean.inputs),
        list(lean.outputs),
        jacobian=(6, ("points",)),
        scalar_only=True,
    )
    out: list[FunctionSpec | ComposedSpec] = []
    for name in PARAMETRIC_FUNCTIONS:
        if name == "task_torques_jacobian_points":
            out.append(task_torques_spec())
            continue
        spec = specs[name]
        blocks = [(block, [sp.Symbol(n, real=True) for n in names]) for block, names in MODEL_BLOCKS]
        declared = {symbol.name for symbol in spec.chain.parameters}
        missing = declared - {n for _, names in MODEL_BLOCKS for n in names}
        if missing:
            raise ValueError(f"{name}: model numbers {sorted(missing)} are in no input block of the parametric code")
        spec.inputs = [*spec.inputs, *blocks]
        out.append(spec)
    return out


@dataclass
class ComposedSpec:
    """A compiled function that composes other functions' CasADi graphs (not one SymPy chain).

    ``compose`` takes the parts' CasADi functions by name and returns the SX inputs (one per block
    of ``inputs``) and the outputs, Jacobian entries included, as one column.
    """

    name: str
    doc: str
    parts: tuple[str, ...]
    inputs: list[tuple[str, list[str]]]
    names: list[str]
    compose: Callable[[dict[str, ca.Function]], tuple[list[ca.SX], ca.SX]]
    scalar_only: bool = True

    def output_names(self) -> list[str]:
        return list(self.names)


#: What the task function returns beside the torques (from the inverse kinematics), and what of it
#: it differentiates: the motion in actuator space and the reach and conditioning diagnostics.
_TASK_OUTPUTS = (
    *(f"M{k}" for k in range(1, 7)),
    *(f"q_{n}" for n in Q_NAMES),
    *(f"qd_{n}" for n in Q_NAMES),
    "disc_alpha",
    "disc_beta",
    "cond_wrist",
)


def task_torques_spec() -> ComposedSpec:
    """The motor torques of a TCP motion (pose, twist, twist rate) and their Jacobian with respect to
    the points, through the inverse kinematics: the task stays where it is in space, the machine moves.
    The actuator accelerations come along (not differentiated) for a caller that re-evaluates.

    The torques' Jacobian is CasADi's reverse mode through both graphs (6 rows); that of q, qd and
    the diagnostics is taken apart (15 rows): together 43 000 operations against 112 000 in one.
    """
    motion_blocks = [
        ("pose", list(POSE_NAMES)),
        ("twist", [f"v_{a}" for a in XYZ] + [f"omega_{a}" for a in XYZ]),
        ("twist_rate", [f"a_{a}" for a in XYZ] + [f"omegad_{a}" for a in XYZ]),
        ("drive", list(DRIVE_PARAMETER_NAMES)),
        ("friction", list(FRICTION_PARAMETER_NAMES)),
        *[(block, list(names)) for block, names in MODEL_BLOCKS],
    ]

    def compose(parts: dict[str, ca.Function]) -> tuple[list[ca.SX], ca.SX]:
        sx = {block: ca.SX.sym(block, len(names)) for block, names in motion_blocks}
        model = [sx[block] for block, _ in MODEL_BLOCKS]
        ik = parts["inverse_kinematics_motion"](sx["pose"], sx["twist"], sx["twist_rate"], *model)
        q, qd, qdd = ik[0:6], ik[6:12], ik[12:18]
        torque = parts["motor_torques"](q, qd, qdd, sx["drive"], sx["friction"], *model)
        rest = ca.vertcat(q, qd, ik[18:21])
        d_torque = ca.densify(ca.jacobian(torque, sx["points"]))
        d_rest = ca.densify(ca.jacobian(rest, sx["points"]))
        out = ca.vertcat(torque, rest, qdd, ca.reshape(d_torque.T, -1, 1), ca.reshape(d_rest.T, -1, 1))
        return [sx[block] for block, _ in motion_blocks], out

    names = [
        *_TASK_OUTPUTS,
        *(f"qdd_{n}" for n in Q_NAMES),
        *(f"d{o}_d{p}" for o in _TASK_OUTPUTS for p in POINT_PARAMETER_NAMES),
    ]
    return ComposedSpec(
        "task_torques_jacobian_points",
        "TCP pose, twist and its rate (world axes) -> motor torques (N m), q, qd, reach and conditioning, and "
        "their Jacobian with respect to the points through the inverse kinematics (the task fixed in space)",
        ("inverse_kinematics_motion", "motor_torques"),
        motion_blocks,
        names,
        compose,
    )
