"""Forward dynamics of the closed-loop machine: inertia matrix, bias torques, accelerations from torques.

The motor torques are affine in the accelerations, tau = A(q) qdd + b(q, qd), as long as the friction
does not depend on qdd (friction off, or the smooth rule; the paper's sign rule at rest does):

- ``A = d tau / d qdd`` comes from the compiled Jacobian kernel, or, as the paper's program did after
  Orin and Walker, column by column from the compiled inverse dynamics with unit accelerations, zero
  velocity and the gravity and bias removed: ``A e_j = tau(q, 0, e_j) - tau(q, 0, 0)``;
- ``b = tau(q, qd, 0)`` is the inverse dynamics with zero acceleration;
- the symmetric inertia matrices are ``M_q = G^-T A`` in actuated coordinates (generalized forces
  G^-T tau) and ``M_m = A G`` in motor angles, with qd = G theta_m_dot.

Every method is batched over samples: (N, 6) states in, (N, 6) or (N, 6, 6) out. They are the
forward-dynamics methods of :class:`~servosizer.runtime.machine.Machine`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..io.errors import InputError
from ..model.names import MOTOR_NAMES, rate_names
from . import checks
from .drives import DriveParameters
from .options import DynamicsOptions, Friction

if TYPE_CHECKING:
    from .machine import Machine

COORDINATES = ("motor_torque", "actuator", "motor")


def _affine_in_acceleration(options: DynamicsOptions) -> DynamicsOptions:
    if options.friction.depends_on_acceleration:
        raise InputError(
            "forward dynamics needs friction that does not depend on the acceleration: Friction.off() or "
            "Friction.smooth(scale); the paper's sign rule takes the sign of the acceleration at rest"
        )
    return options


class ForwardDynamics:
    """Inertia matrix, bias torques and forward dynamics, from the compiled inverse dynamics."""

    def inertia_and_bias(
        self: Machine, q: np.ndarray, qd: np.ndarray, options: DynamicsOptions, *, check: bool = True
    ) -> tuple[np.ndarray, np.ndarray]:
        """A = d tau / d qdd (N, 6, 6) and b = tau(q, qd, 0) (N, 6), from one call of the compiled Jacobian."""
        q = np.asarray(q, dtype=float)
        jac = self.motor_torque_jacobians(
            q, qd, np.zeros_like(q), _affine_in_acceleration(options), blocks=("qdd",), check=check, check_ranges=False
        )
        return jac["qdd"], jac["torque"]

    def torque_inertia_orin_walker(
        self: Machine, q: np.ndarray, options: DynamicsOptions | None = None, *, check: bool = True
    ) -> np.ndarray:
        """A = d tau / d qdd (N, 6, 6) by columns from the inverse dynamics (Orin and Walker's method)."""
        options = (options or DynamicsOptions()).with_(friction=Friction.off())
        q = np.atleast_2d(np.asarray(q, dtype=float))
        n = q.shape[0]
        states = np.tile(q, (7, 1))
        accelerations = np.zeros_like(states)
        for j in range(6):
            accelerations[(j + 1) * n : (j + 2) * n, j] = 1.0
        if options.payload_kg is not None and np.ndim(options.payload_kg) > 0:
            options = options.with_(payload_kg=np.tile(options.payload_kg, 7))
        torque = self.motor_torques(
            states, np.zeros_like(states), accelerations, options, check=check, check_ranges=False
        ).reshape(7, n, 6)
        return (torque[1:] - torque[0]).transpose(1, 2, 0)

    def inertia_matrix(
        self: Machine,
        q: np.ndarray,
        options: DynamicsOptions | None = None,
        *,
        coordinates: str = "actuator",
        method: str = "jacobian",
        check: bool = True,
    ) -> np.ndarray:
        """The inertia matrix (N, 6, 6), motors and rotors included (friction plays no part).

        ``coordinates``: "actuator" (symmetric, for q = s1, s2, s3, th4, th5, th6), "motor" (symmetric, for
        the motor angles) or "motor_torque" (A = d tau / d qdd, not symmetric). ``method``: "jacobian" (the
        compiled Jacobian kernel) or "orin_walker" (columns from the compiled inverse dynamics).
        """
        if coordinates not in COORDINATES:
            raise InputError(f"coordinates must be one of {COORDINATES}, got {coordinates!r}")
        options = (options or DynamicsOptions()).with_(friction=Friction.off())
        drive = options.drive or DriveParameters.from_model(self.model)
        q = np.atleast_2d(np.asarray(q, dtype=float))
        if method == "jacobian":
            a, _ = self.inertia_and_bias(q, np.zeros_like(q), options, check=check)
        elif method == "orin_walker":
            a = self.torque_inertia_orin_walker(q, options, check=check)
        else:
            raise InputError(f"method must be 'jacobian' or 'orin_walker', got {method!r}")
        g = drive.actuator_from_motor()
        if coordinates == "motor_torque":
            return a
        if coordinates == "motor":
            return a @ g
        return np.linalg.solve(g.T, a)

    def bias_torques(
        self: Machine, q: np.ndarray, qd: np.ndarray, options: DynamicsOptions, *, check: bool = True
    ) -> np.ndarray:
        """b = tau(q, qd, 0) (N, 6): gravity, velocity terms and friction, from the inverse dynamics."""
        q = np.atleast_2d(np.asarray(q, dtype=float))
        return self.motor_torques(
            q, qd, np.zeros_like(q), _affine_in_acceleration(options), check=check, check_ranges=False
        )

    def forward_dynamics(
        self: Machine,
        q: np.ndarray,
        qd: np.ndarray,
        torque_nm: np.ndarray,
        options: DynamicsOptions,
        *,
        check: bool = True,
        threads: int | None = None,
    ) -> np.ndarray:
        """The accelerations qdd (N, 6) the motor torques (N, 6) produce: A(q) qdd = tau - b(q, qd).

        One compiled kernel per batch (A and b by AD, solved by CasADi's symbolic QR inside the C).
        """
        _affine_in_acceleration(options)
        q = np.atleast_2d(np.asarray(q, dtype=float))
        qd = np.atleast_2d(np.asarray(qd, dtype=float))
        torque_nm = np.atleast_2d(np.asarray(torque_nm, dtype=float))
        for name, array in (("q", q), ("qd", qd), ("torque_nm", torque_nm)):
            if array.ndim != 2 or array.shape[1] != 6 or array.shape[0] != q.shape[0]:
                raise InputError(f"{name} must have shape ({q.shape[0]}, 6), got {array.shape}")
        if check:
            checks.check_finite("qd", qd, rate_names("qd"))
            checks.check_finite("torque", torque_nm, MOTOR_NAMES)
            self.direct_kinematics(q, check_ranges=False)
        drive_block, friction_block = options.input_blocks(self.model, q.shape[0])
        function = self.library["forward_dynamics"]
        qdd = self.run(function, q, qd, torque_nm, drive_block, friction_block, threads=threads)
        if check:
            checks.check_outputs_finite("forward dynamics", qdd, function.info.outputs)
        return qdd
