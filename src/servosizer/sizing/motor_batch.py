"""The motor checks that read no motor's own torque, for every catalog motor on one axis response at once.

The speeds, the rest states and the load inertia are the same for every motor on a transmission
(its shared demand); what differs from motor to motor is a rating or two. Each such check is
therefore one array operation over the motors, and a candidate's result is read from it by index.
The single-motor checks are these batches of one, so the two cannot drift apart.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .check_result import AxisDemand, CheckResult
from .parts import Motor


@dataclass(frozen=True, eq=False)
class MotorTable:
    """The ratings of a set of motors that the batched checks read, as arrays in the motors' order."""

    motors: tuple[Motor, ...]

    @cached_property
    def key(self) -> bytes:
        """The motors in order by their figures (:attr:`Part.digest`), hashed: a kept batch is found by it."""
        return hashlib.blake2b(b"".join(motor.digest for motor in self.motors), digest_size=16).digest()

    @cached_property
    def index(self) -> dict[str, int]:
        """Each motor's position by name."""
        return {motor.name: k for k, motor in enumerate(self.motors)}

    @cached_property
    def rotor_inertia_kg_m2(self) -> np.ndarray:
        return np.array([motor.rotor_inertia_kg_m2 for motor in self.motors], dtype=float)

    @cached_property
    def max_speed_rad_s(self) -> np.ndarray:
        return np.array([motor.max_speed_rad_s for motor in self.motors], dtype=float)

    @cached_property
    def rotor_inertia_text(self) -> list[str]:
        """Each rotor inertia as the checks' details print it."""
        return [f"{rotor:.3g}" for rotor in self.rotor_inertia_kg_m2.tolist()]

    @cached_property
    def stall_torque_nm(self) -> np.ndarray:
        """The S1 torque at standstill."""
        return np.array([float(motor.continuous_torque_at(np.zeros(1))[0]) for motor in self.motors], dtype=float)


@dataclass(frozen=True)
class MotorBatch:
    """The motors of a table on one shared demand (speeds, rest states, load inertia of one transmission)."""

    table: MotorTable
    demand: AxisDemand
    inertia_ratio_max: float


@dataclass(frozen=True)
class CheckBatch:
    """One check's utilisation for each motor of a batch, and the full result of motor ``i`` built when asked."""

    utilisation: np.ndarray
    build: Callable[[int], CheckResult]

    def result(self, i: int) -> CheckResult:
        """Motor ``i``'s result (built once)."""
        built = self.__dict__.setdefault("_built", {})
        if i not in built:
            built[i] = self.build(i)
        return built[i]


def speed_batch(batch: MotorBatch) -> CheckBatch:
    """The peak |speed| against each motor's maximum speed."""
    demand = batch.demand
    speed = demand.abs_speed_rad_s
    k = int(np.argmax(speed))
    peak = float(speed[k])
    limit = batch.table.max_speed_rad_s
    utilisation = peak / limit
    return _one_demand_batch("speed", utilisation, peak, limit, "rad/s", k, f"at t = {demand.t_s[k]:.3f} s")


def holding_batch(batch: MotorBatch) -> CheckBatch:
    """The worst torque in every rest state against each motor's S1 torque at standstill."""
    demand = batch.demand
    stall = batch.table.stall_torque_nm
    if not demand.hold_torque_nm.size:
        zero = np.zeros(stall.size)
        return CheckBatch(
            zero,
            lambda i: CheckResult("holding", 0.0, 0.0, float(stall[i]), "N·m", None, "the axis is never at rest"),
        )
    k = int(np.argmax(demand.hold_torque_nm))
    held = float(demand.hold_torque_nm[k])
    utilisation = held / stall
    detail = f"at rest, t = {demand.hold_t_s[k]:.3f} s"
    return _one_demand_batch("holding", utilisation, held, stall, "N·m", None, detail)


def _one_demand_batch(
    name: str,
    utilisation: np.ndarray,
    demand: float,
    limit: np.ndarray,
    unit: str,
    sample: int | None,
    detail: str,
) -> CheckBatch:
    """A check whose demand is one figure of the axis, against each motor's own limit."""
    uses, limits = utilisation.tolist(), limit.tolist()

    def build(i: int) -> CheckResult:
        return CheckResult(name, uses[i], demand, limits[i], unit, sample, detail)

    return CheckBatch(utilisation, build)


def inertia_ratio_batch(batch: MotorBatch) -> CheckBatch:
    """The peak reflected load inertia over each motor's rotor inertia, against the limit."""
    demand, limit = batch.demand, batch.inertia_ratio_max
    k, load = demand.peak_load_inertia
    rotor = batch.table.rotor_inertia_kg_m2
    ratio = load / rotor
    utilisation = ratio / limit
    at = f"load {load:.3g} kg·m² (max, at t = {demand.t_s[k]:.3f} s) over rotor "
    uses, ratios, rotors = utilisation.tolist(), ratio.tolist(), batch.table.rotor_inertia_text

    def build(i: int) -> CheckResult:
        return CheckResult("inertia_ratio", uses[i], ratios[i], limit, "", k, f"{at}{rotors[i]} kg·m²")

    return CheckBatch(utilisation, build)


def one_motor(function: Callable[[MotorBatch], CheckBatch]) -> Callable[[Motor, AxisDemand, float], CheckResult]:
    """The check of one motor on a demand: the batch of that motor alone."""

    def check(motor: Motor, demand: AxisDemand, inertia_ratio_max: float) -> CheckResult:
        return function(MotorBatch(MotorTable((motor,)), demand, inertia_ratio_max)).result(0)

    check.__doc__ = function.__doc__
    return check
