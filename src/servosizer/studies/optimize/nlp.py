"""The CasADi pieces the optimisations share: functions evaluated by the compiled kernels (a value
callback with its Jacobian callback), torque-speed curves in CasADi, and IPOPT's solve with its record.

IPOPT sees exact first derivatives from the compiled Jacobian kernels; CasADi keeps no
reference to the nested callbacks, so each object holds on to the one it creates.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import casadi as ca
import numpy as np

from servosizer.sizing.envelope import TorqueSpeedCurve

Value = Callable[[np.ndarray], np.ndarray]
Jacobian = Callable[[np.ndarray], ca.DM | np.ndarray]


class _Callback(ca.Callback):
    """A CasADi callback of fixed input and output sparsities, never differentiated by finite differences."""

    def __init__(self, name: str, opts: dict, inputs: list[ca.Sparsity], outputs: list[ca.Sparsity]) -> None:
        ca.Callback.__init__(self)
        self._inputs, self._outputs = inputs, outputs
        self.construct(name, {**opts, "enable_fd": False})

    def get_n_in(self) -> int:
        return len(self._inputs)

    def get_n_out(self) -> int:
        return len(self._outputs)

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return self._inputs[i]

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return self._outputs[i]


class KernelFunction(_Callback):
    """x (n_x) -> y (n_y) = ``value(x)``, with dy/dx = ``jacobian(x)`` of the given sparsity.

    ``curvature_free``: the Jacobian's own derivative is zero (IPOPT's "exact" Hessian then keeps
    the curvature of everything around this function but not of it: a Gauss-Newton-like model).
    Without it the Jacobian has no derivative: use a quasi-Newton Hessian.
    """

    def __init__(
        self,
        name: str,
        n_x: int,
        n_y: int,
        value: Value,
        jacobian: Jacobian,
        jacobian_sparsity: ca.Sparsity | None = None,
        curvature_free: bool = False,
    ) -> None:
        self.n_x, self.n_y = n_x, n_y
        self.value, self.jacobian = value, jacobian
        self.jacobian_sparsity = jacobian_sparsity if jacobian_sparsity is not None else ca.Sparsity.dense(n_y, n_x)
        self.curvature_free = curvature_free
        super().__init__(name, {}, [ca.Sparsity.dense(n_x, 1)], [ca.Sparsity.dense(n_y, 1)])

    def eval(self, arg):
        return [ca.DM(np.asarray(self.value(np.asarray(arg[0]).ravel())).reshape(-1, 1))]

    def has_jacobian(self, *args) -> bool:
        return True

    def get_jacobian(self, name, inames, onames, opts):
        self._jacobian_function = _JacobianFunction(self, name, opts)
        return self._jacobian_function

    # The Jacobian's sparsity, told to CasADi: without it a callback counts as dense, and so would
    # every constraint row that depends on it.
    def has_jac_sparsity(self, *args) -> bool:
        return True

    def get_jac_sparsity(self, *args) -> ca.Sparsity:
        return self.jacobian_sparsity


class _JacobianFunction(_Callback):
    """(x, y nominal) -> dy/dx: the Jacobian CasADi asks a :class:`KernelFunction` for."""

    def __init__(self, outer: KernelFunction, name: str, opts: dict) -> None:
        self.outer = outer
        inputs = [ca.Sparsity.dense(outer.n_x, 1), ca.Sparsity(outer.n_y, 1)]
        super().__init__(name, opts, inputs, [outer.jacobian_sparsity])

    def eval(self, arg):
        return [ca.DM(self.outer.jacobian(np.asarray(arg[0]).ravel()))]

    def has_jacobian(self, *args) -> bool:
        return self.outer.curvature_free

    def get_jacobian(self, name, inames, onames, opts):
        outer = self.outer
        inputs = [*self._inputs, ca.Sparsity(outer.jacobian_sparsity.size1(), outer.jacobian_sparsity.size2())]
        rows = outer.n_y * outer.n_x
        self._zero = _ZeroFunction(name, opts, inputs, [ca.Sparsity(rows, outer.n_x), ca.Sparsity(rows, outer.n_y)])
        return self._zero


class _ZeroFunction(_Callback):
    """The derivative of a curvature-free Jacobian: zero with respect to x and to the nominal y."""

    def eval(self, arg):
        return [ca.DM(sparsity, 0.0) for sparsity in self._outputs]


def casadi_curve(curve: TorqueSpeedCurve, speed_rad_s: ca.SX | ca.MX | float) -> ca.SX | ca.MX:
    """A torque-speed curve (N·m) at a symbolic speed (rad/s), linear between its points."""
    return ca.pw_lin(speed_rad_s, ca.DM(curve.speed_rad_s), ca.DM(curve.torque_nm))


def solve_nlp(
    name: str, nlp: dict, options: dict, description: str, **arguments: object
) -> tuple[dict, dict[str, object], ca.Function]:
    """IPOPT on ``nlp`` (quiet, ``options`` added): the solution, the solve's record, the solver."""
    solver = ca.nlpsol(name, "ipopt", nlp, {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", **options})
    started = time.perf_counter()
    solution = solver(**arguments)
    seconds = time.perf_counter() - started
    stats = solver.stats()
    record = {
        "solver": description,
        "status": stats["return_status"],
        "success": bool(stats["success"]),
        "iterations": int(stats["iter_count"]),
        "wall_time_s": seconds,
    }
    return solution, record, solver
