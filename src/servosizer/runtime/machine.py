"""The runtime API: a model with its compiled code, evaluated over batches of samples.

>>> machine = Machine.load()                 # the shipped reference model
>>> result = machine.direct_kinematics(q)    # q: (N, 6) array
>>> result["tcp_x"], result.array           # named columns, or the (N, m) array

Every method checks its samples (NaN, ranges, reachability, conditioning)
unless ``check=False``, and raises a :class:`~servosizer.runtime.checks.KinematicsError`
that names the first bad sample.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping, Sequence
from functools import cached_property
from pathlib import Path
from types import MappingProxyType

import numpy as np

from ..io.errors import InputError
from ..model import Model, load_model
from ..model.names import (
    JOINT_NAMES,
    POSE_NAMES,
    Q_NAMES,
    TWIST_NAMES,
    TWIST_RATE_NAMES,
    rate_names,
)
from ..model.parameters import branch_values, mass_values, point_values
from . import checks
from .drives import DriveParameters
from .forward import ForwardDynamics
from .jacobians import TorqueJacobians
from .library import CompiledFunction, ModelLibrary, load_library, load_parametric_library
from .options import DynamicsOptions, friction_speeds, report_rest_speeds
from .point_jacobians import PointJacobians
from .result import Result, as_samples
from .variants import per_drive

#: The compiled inverse dynamics of each form.
DYNAMICS_FUNCTIONS = {"exact": "inverse_dynamics", "paper": "inverse_dynamics_paper"}
#: The compiled functions of (q, qd, qdd, drive, friction).
DYNAMICS_KERNELS = (
    *DYNAMICS_FUNCTIONS.values(),
    "motor_torques",
    "motor_torques_jacobian_points",
    "motor_torques_jacobian",
    "motor_torques_jacobian_rates",
    "motor_torques_jacobian_drive",
)


class Machine(ForwardDynamics, TorqueJacobians, PointJacobians):
    """A validated model and its compiled library, immutable; forward dynamics in :class:`ForwardDynamics`, the
    parametric code's point Jacobians and variants in :class:`PointJacobians`."""

    def __init__(
        self, model: Model, library: ModelLibrary, model_inputs: Mapping[str, np.ndarray] | None = None
    ) -> None:
        self.model = model
        self.library = library
        self.limits = model.limits()
        self.condition_max = model.spec.singularity.condition_number_max
        #: The parametric code's model blocks (points, mass properties, branch signs): the model's own,
        #: or those given (:meth:`with_points`); read-only.
        inputs: dict[str, np.ndarray] = {}
        if library.parametric:
            inputs = {"points": point_values(model), "mass": mass_values(model), "branches": branch_values(model)}
            inputs |= {name: np.array(values, dtype=float) for name, values in (model_inputs or {}).items()}
        for values in inputs.values():
            values.setflags(write=False)
        self.model_inputs: Mapping[str, np.ndarray] = MappingProxyType(inputs)
        self._frozen = True

    def __setattr__(self, name: str, value: object) -> None:
        if getattr(self, "_frozen", False):
            raise AttributeError(
                f"a Machine is immutable: {name} cannot be set (with_points and for_model make new ones)"
            )
        super().__setattr__(name, value)

    @property
    def parametric(self) -> bool:
        return self.library.parametric

    @classmethod
    def load(
        cls, model_path: str | Path | None = None, code_dir: str | Path | None = None, parametric: bool = False
    ) -> Machine:
        """Load a model file (default: the shipped reference) and its compiled code; ``parametric``:
        the parametric code (shipped, or in ``code_dir``), which takes the model's numbers as inputs."""
        model = load_model(model_path)
        if parametric:
            return cls(model, load_parametric_library(code_dir))
        if code_dir is None and model_path is not None:
            candidate = default_code_dir(Path(model_path))
            # A copy of the shipped model needs no code of its own.
            if candidate.exists() or not _matches_bundled(model):
                code_dir = candidate
        return cls(model, load_library(model, code_dir))

    @cached_property
    def identity(self) -> str:
        """A digest of everything the compiled results depend on besides their inputs: the library, the
        model file's contents and the parametric code's model inputs (a cache's key)."""
        digest = hashlib.sha256(str(self.library.path).encode())
        digest.update(self.model.spec.model_dump_json().encode())
        for name in sorted(self.model_inputs):
            digest.update(name.encode() + np.ascontiguousarray(self.model_inputs[name], dtype=float).tobytes())
        return digest.hexdigest()

    def random_states(self, n: int, seed: int = 0, condition_max: float = 200.0) -> np.ndarray:
        """n random q (N, 6) inside the ranges, theta5 on the model's wrist branch, passive joints in
        range, well conditioned."""
        rng = np.random.default_rng(seed)
        branch = self.model.spec.branches.wrist_theta5_sign
        lo = np.array([self.limits[k][0] for k in Q_NAMES])
        hi = np.array([self.limits[k][1] for k in Q_NAMES])
        out = np.empty((0, 6))
        while out.shape[0] < n:
            q = lo + (hi - lo) * rng.uniform(0.05, 0.95, (4 * n, 6))
            q[:, 4] = branch * np.maximum(np.abs(q[:, 4]), 0.2)
            r = self.direct_kinematics(q, check=False)
            ok = np.isfinite(r.array).all(axis=1) & (r["cond_arm"] < condition_max) & (r["cond_wrist"] < condition_max)
            for name in ("theta1", "beta", "alpha"):
                ok &= (r[name] > self.limits[name][0]) & (r[name] < self.limits[name][1])
            out = np.vstack([out, q[ok]])
        return out[:n]

    def function(self, name: str) -> CompiledFunction:
        return self.library[name]

    def run(
        self, function: CompiledFunction, *inputs: np.ndarray, threads: int | None = None, out: np.ndarray | None = None
    ) -> np.ndarray:
        """``function`` over the samples (into ``out`` when given); the parametric code's model blocks are
        added, one row for all."""
        if len(inputs) < len(function.info.inputs):
            single = all(np.ndim(x) == 1 for x in inputs)
            n = None if single else np.shape(inputs[0])[0]
            inputs = (*inputs, *function.rows_after(len(inputs), self.model_inputs, n))
        return function(*inputs, threads=threads, out=out)

    def _evaluate(self, name: str, *inputs: np.ndarray, threads: int | None = None, guard: str | None = None) -> Result:
        """One compiled function over the samples, as named columns; ``guard`` names it when any output
        is not finite (the last check after the specific ones)."""
        function = self.library[name]
        result = Result(self.run(function, *inputs, threads=threads), function.info.outputs)
        if guard is not None:
            checks.check_outputs_finite(guard, result.array, result.names)
        return result

    # -- direct kinematics ---------------------------------------------------------
    def direct_kinematics(
        self, q: np.ndarray, check: bool = True, threads: int | None = None, check_ranges: bool = True
    ) -> Result:
        """Passive joints (rad), TCP position (m) and rotation, conditioning, from q (N, 6).

        ``check_ranges=False`` keeps every other check but lets coordinates
        leave their ranges (see :meth:`range_violations`).
        """
        q = as_samples(q, 6, "q")
        if check:
            checks.check_finite("q", q, rate_names("q"))
            if check_ranges:
                checks.check_ranges({n: q[:, k] for k, n in enumerate(Q_NAMES)}, self.limits)
        result = self._evaluate("direct_kinematics", q, threads=threads)
        if check:
            self.check_direct(result, check_ranges)
        return result

    def range_violations(self, q: np.ndarray) -> list[checks.RangeLimitError]:
        """Every actuated and passive coordinate that leaves its range along q (N, 6)."""
        q = as_samples(q, 6, "q")
        result = self.direct_kinematics(q, check=False)
        values = {n: q[:, k] for k, n in enumerate(Q_NAMES)}
        values.update({n: result[n] for n in ("theta1", "beta", "alpha")})
        return checks.range_violations(values, self.limits)

    def check_direct(self, result: Result, check_ranges: bool = True) -> None:
        checks.check_discriminants(
            {
                "disc_lever": (result["disc_lever"], "stroke s1 cannot reach the lever pin L"),
                "disc_triangle": (
                    result["disc_triangle"],
                    "strokes s2, s3 cannot be assembled: the spheres about A, B and D do not meet",
                ),
                "disc_alpha": (result["disc_alpha"], "the outrigger cannot reach the triangle vertex P"),
            }
        )
        if check_ranges:
            checks.check_ranges({n: result[n] for n in ("theta1", "beta", "alpha")}, self.limits)
        checks.check_conditioning(
            {
                "cond_arm": (result["cond_arm"], "the arm's loop Jacobian d(s1,s2,s3)/d(theta1,beta,alpha)"),
                "cond_wrist": (result["cond_wrist"], "the wrist Jacobian (theta5 near 0)"),
            },
            self.condition_max,
        )
        checks.check_outputs_finite("direct kinematics", result.array, result.names)

    def body_poses(self, q: np.ndarray, check: bool = True, threads: int | None = None) -> Result:
        """Every body's rotation, origin and centre of mass (world), from q (N, 6)."""
        q = as_samples(q, 6, "q")
        if check:
            self.direct_kinematics(q, threads=threads)
        return self._evaluate("body_poses", q, threads=threads)

    def body_motion(
        self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, check: bool = True, threads: int | None = None
    ) -> Result:
        """Every body's angular velocity and acceleration, origin and centre-of-mass velocity and acceleration."""
        q, qd, qdd = self._checked_state(q, qd, qdd, check, threads, check_ranges=True)
        return self._evaluate("body_motion", q, qd, qdd, threads=threads)

    def _checked_state(
        self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, check: bool, threads: int | None, check_ranges: bool
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q, qd, qdd) as (N, 6) arrays, checked for NaN and, through the kinematics, for reach."""
        q, qd, qdd = (as_samples(x, 6, n) for x, n in ((q, "q"), (qd, "qd"), (qdd, "qdd")))
        if check:
            checks.check_finite("qd", qd, rate_names("qd"))
            checks.check_finite("qdd", qdd, rate_names("qdd"))
            self.direct_kinematics(q, threads=threads, check_ranges=check_ranges)
        return q, qd, qdd

    # -- inverse kinematics --------------------------------------------------------
    def inverse_kinematics(
        self, pose: np.ndarray, check: bool = True, threads: int | None = None, check_ranges: bool = True
    ) -> Result:
        """q on the model's branch from TCP poses (N, 12): position, rotation row-major.

        The wrist's two solutions differ in the sign of theta5; the one with
        the sign of ``branches.wrist_theta5_sign`` is returned, theta4 and
        theta6 in (-pi, pi].
        """
        pose = as_samples(pose, 12, "pose")
        if check:
            self._check_pose(pose)
        result = self._evaluate("inverse_kinematics", pose, threads=threads)
        if check:
            self._check_inverse(result, check_ranges)
        return result

    def _check_pose(self, pose: np.ndarray) -> None:
        checks.check_finite("pose", pose, POSE_NAMES)
        checks.check_rotations(pose[:, 3:].reshape(-1, 3, 3))

    def _check_inverse(self, result: Result, check_ranges: bool) -> None:
        checks.check_discriminants(
            {
                "disc_alpha": (result["disc_alpha"], "the wrist centre is out of the outrigger's height reach"),
                "disc_beta": (result["disc_beta"], "the wrist centre is out of the arm's horizontal reach"),
            }
        )
        checks.check_conditioning(
            {"cond_wrist": (result["cond_wrist"], "the wrist Jacobian (theta5 near 0)")}, self.condition_max
        )
        q = result.vector("", Q_NAMES)
        if check_ranges:
            checks.check_ranges({n: result[n] for n in ("theta1", "beta", "alpha")}, self.limits)
            checks.check_ranges({n: q[:, k] for k, n in enumerate(Q_NAMES)}, self.limits)
        self.check_direct(self.direct_kinematics(q, check=False), check_ranges)

    def inverse_kinematics_motion(
        self,
        pose: np.ndarray,
        twist: np.ndarray,
        twist_rate: np.ndarray,
        check: bool = True,
        threads: int | None = None,
        check_ranges: bool = True,
    ) -> Result:
        """(q, qd, qdd) from TCP pose (N, 12), twist (v, omega) and its rate (a, omegad), world axes."""
        pose = as_samples(pose, 12, "pose")
        twist = as_samples(twist, 6, "twist")
        twist_rate = as_samples(twist_rate, 6, "twist_rate")
        if check:
            self._check_pose(pose)
            checks.check_finite("twist", twist, TWIST_NAMES)
            checks.check_finite("twist rate", twist_rate, TWIST_RATE_NAMES)
            self.inverse_kinematics(pose, threads=threads, check_ranges=check_ranges)
        guard = "inverse kinematics" if check else None
        return self._evaluate("inverse_kinematics_motion", pose, twist, twist_rate, threads=threads, guard=guard)

    # -- inverse dynamics --------------------------------------------------------------
    def inverse_dynamics(
        self,
        q: np.ndarray,
        qd: np.ndarray,
        qdd: np.ndarray,
        options: DynamicsOptions | None = None,
        *,
        form: str = "exact",
        check: bool = True,
        check_ranges: bool = True,
        threads: int | None = None,
    ) -> Result:
        """Motor torques M1..M6 (N m), friction bands, motor speeds, screw forces Q1..Q3 (N), wrist
        joint moments Q4..Q6 (N m), column moment, f_P and loop loads (N, world) per sample.

        ``form="paper"`` evaluates the paper's eqs. (13) and (15) as printed (no carrier
        acceleration in the rotor term, no rod inertia in the screw force).
        """
        if form not in DYNAMICS_FUNCTIONS:
            raise InputError(f"form must be one of {sorted(DYNAMICS_FUNCTIONS)}, got {form!r}")
        return self._dynamics(
            DYNAMICS_FUNCTIONS[form], q, qd, qdd, options, check=check, check_ranges=check_ranges, threads=threads
        )

    def motor_torques(
        self,
        q: np.ndarray,
        qd: np.ndarray,
        qdd: np.ndarray,
        options: DynamicsOptions | None = None,
        *,
        check: bool = True,
        check_ranges: bool = True,
        threads: int | None = None,
    ) -> np.ndarray:
        """The six motor torques alone (N, 6), exact form: the fastest call."""
        return self._dynamics(
            "motor_torques", q, qd, qdd, options, check=check, check_ranges=check_ranges, threads=threads
        ).array

    def dynamics_per_drive(
        self,
        function_name: str,
        q: np.ndarray,
        qd: np.ndarray,
        qdd: np.ndarray,
        options: DynamicsOptions,
        drives: Sequence[DriveParameters],
        qdd_per_drive: Sequence[np.ndarray] | None = None,
        columns: Sequence[Sequence[str]] | None = None,
    ) -> list[Result]:
        """A compiled dynamics function of the same samples for each of ``drives`` (see
        :func:`~servosizer.runtime.variants.per_drive`). The samples are not checked: the caller has."""
        if function_name not in DYNAMICS_KERNELS:
            raise InputError(f"dynamics_per_drive runs one of {DYNAMICS_KERNELS}, not {function_name!r}")
        q, qd, qdd = self._checked_state(q, qd, qdd, False, None, False)
        return per_drive(self, self.library[function_name], (q, qd, qdd), options, drives, qdd_per_drive, columns)

    def _dynamics(
        self,
        function_name: str,
        q: np.ndarray,
        qd: np.ndarray,
        qdd: np.ndarray,
        options: DynamicsOptions | None,
        *,
        check: bool = True,
        check_ranges: bool = True,
        threads: int | None = None,
    ) -> Result:
        q, qd, qdd = self._checked_state(q, qd, qdd, check, threads, check_ranges)
        drive_block, friction_block = (options or DynamicsOptions()).input_blocks(self.model, q.shape[0])
        guard = "inverse dynamics" if check else None
        qd, changed = friction_speeds(qd, options)
        result = self._evaluate(function_name, q, qd, qdd, drive_block, friction_block, threads=threads, guard=guard)
        report_rest_speeds(result.array, result.names, changed)
        return result

    def joint_to_actuator_motion(
        self,
        joints: np.ndarray,
        joints_d: np.ndarray,
        joints_dd: np.ndarray,
        check: bool = True,
        check_ranges: bool = True,
    ) -> Result:
        """(q, qd, qdd) from the serial joints (theta1, beta, alpha, th4, th5, th6) and their derivatives."""
        arrays = [
            as_samples(x, 6, n) for x, n in ((joints, "joints"), (joints_d, "joints_d"), (joints_dd, "joints_dd"))
        ]
        if check:
            for array, prefix in zip(arrays, ("", "jd_", "jdd_"), strict=True):
                checks.check_finite("joints", array, tuple(prefix + n for n in JOINT_NAMES))
            if check_ranges:
                checks.check_ranges({n: arrays[0][:, k] for k, n in enumerate(JOINT_NAMES)}, self.limits)
        result = self._evaluate("joint_to_actuator_motion", *arrays, guard="joint to actuator map" if check else None)
        if check:
            q = result.vector("q_", Q_NAMES)
            self.direct_kinematics(q, check_ranges=check_ranges)
        return result


def _matches_bundled(model: Model) -> bool:
    return load_model(None).hash == model.hash  # the shipped model: its code is the installed one


def default_code_dir(model_path: Path) -> Path:
    """Where ``servosizer generate --model FILE`` puts a user model's code by default."""
    return model_path.with_name(model_path.stem + ".generated")
