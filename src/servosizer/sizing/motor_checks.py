"""The checks of one motor against one axis's demand over one task, each with its margin, and their
declarations (:data:`CHECKS`).

Utilisation is demand / capacity (1.0 = at the limit); margin = 1 - utilisation.
Every check works on the samples of a task: torque and speed at each sample,
integrals by the trapezoidal rule over the sample times.
"""

from __future__ import annotations

import math

import numpy as np

from .check_result import AxisDemand, CheckResult, integral, not_checked, ratio, rms, scalar_ratio
from .motor_batch import holding_batch, inertia_ratio_batch, one_motor, speed_batch
from .parts import Motor
from .registry import Check, CheckContext

#: What the checks leave out (said in every report).
NOT_CHECKED = (
    "the amplifier's voltage limit other than through the motor's peak curve",
    "holding brakes, encoders and resolution, bandwidth and mechanical resonance",
    "the screws' and gearheads' bearings, radial loads and tilting moments; the screws' preload and nut rigidity",
    "ambient-temperature and altitude derating (the catalog's S1 curves are taken as given)",
    "friction in the manipulator's joints (the paper's model: only the drives' preload friction Mt0)",
    "torque peaks between samples (checks see the task's samples only; raise rate_hz to sample finer)",
)


def thermal_rise(
    t_s: np.ndarray, heating: np.ndarray, time_constant_s: float, periodic: bool, intervals_s: np.ndarray | None = None
) -> np.ndarray:
    """Winding temperature rise as a fraction of its rise in rated S1 operation, at each sample.

    First order: tau x' = u - x, u = (torque / S1 torque at the speed)^2 (copper loss relative to
    S1). Each interval is integrated exactly with u held at its mean over the interval. From cold
    (x = 0) for a single run; for a cycle, the periodic steady state of endless repetition
    (``intervals_s``: np.diff(t_s), when kept).
    """
    dt = np.diff(t_s) if intervals_s is None else intervals_s
    exponent = dt / time_constant_s
    decay = np.exp(-exponent)
    gain = -np.expm1(-exponent) * 0.5 * (heating[1:] + heating[:-1])
    x = np.empty_like(heating, dtype=float)
    x[0] = 0.0
    # x[k+1] = decay[k] x[k] + gain[k], solved in closed form over stretches whose total decay
    # stays above e^-30 (so the running factors neither under- nor overflow).
    total = np.concatenate([[0.0], np.cumsum(exponent)])
    start, last = 0, heating.size - 1
    while start < last:
        stop = min(max(int(np.searchsorted(total, total[start] + 30.0, side="right")) - 1, start + 1), last)
        if stop == start + 1:
            x[stop] = decay[start] * x[start] + gain[start]
        else:
            e = total[start + 1 : stop + 1] - total[start]
            x[start + 1 : stop + 1] = np.exp(-e) * (x[start] + np.cumsum(gain[start:stop] * np.exp(e)))
        start = stop
    if periodic:
        total_decay = float(np.prod(decay))
        if total_decay < 1.0:
            initial = x[-1] / (1.0 - total_decay)
            x = x + initial * np.concatenate([[1.0], np.cumprod(decay)])
    return x


def peak_torque_check(motor: Motor, demand: AxisDemand, inertia_ratio_max: float) -> CheckResult:
    """|M| + band at each sample against the peak curve at that sample's speed."""
    t, speed, torque = demand.t_s, demand.abs_speed_rad_s, demand.worst_torque_nm
    peak_capacity = demand.curve_at(motor.peak_curve)
    use = ratio(torque, peak_capacity)
    k = int(np.argmax(use))
    return CheckResult(
        "peak_torque",
        float(use[k]),
        float(torque[k]),
        float(peak_capacity[k]),
        "N·m",
        k,
        f"at t = {t[k]:.3f} s, {speed[k]:.1f} rad/s",
    )


def rms_torque_check(motor: Motor, demand: AxisDemand, inertia_ratio_max: float) -> CheckResult:
    """The RMS torque against the S1 torque at the time-mean speed."""
    torque_rms = rms(demand.t_s, demand.worst_torque_nm, demand.t_intervals_s)
    mean_speed = demand.mean_abs_speed_rad_s
    s1_at_mean = float(motor.continuous_torque_at(np.array([mean_speed]))[0])
    return CheckResult(
        "rms_torque",
        scalar_ratio(torque_rms, s1_at_mean),
        torque_rms,
        s1_at_mean,
        "N·m",
        None,
        f"mean speed {mean_speed:.1f} rad/s over {'the cycle' if demand.repeat else 'the task'}",
    )


def thermal_check(motor: Motor, demand: AxisDemand, inertia_ratio_max: float) -> CheckResult:
    """The winding temperature rise of the first-order model; not checked without a published tau."""
    if motor.thermal_time_constant_s is None:
        return not_checked("thermal", "not published: the motor's thermal time constant")
    s1 = demand.curve_at(motor.continuous_curve)
    return _thermal(demand, s1, motor.thermal_time_constant_s)


#: The checks that read no motor's own torque, as one motor's batch (:mod:`.motor_batch`).
speed_check = one_motor(speed_batch)
holding_check = one_motor(holding_batch)
inertia_ratio_check = one_motor(inertia_ratio_batch)


def _thermal(demand: AxisDemand, s1: np.ndarray, tau_s: float) -> CheckResult:
    t, torque, periodic, intervals = demand.t_s, demand.worst_torque_nm, demand.repeat, demand.t_intervals_s
    heating = ratio(torque, s1) ** 2
    rise = thermal_rise(t, heating, tau_s, periodic, intervals)
    k = int(np.argmax(rise))
    time_above = integral((torque > s1).astype(float), t, intervals)
    return CheckResult(
        "thermal",
        float(rise[k]),
        float(rise[k]),
        1.0,
        "of rated rise",
        k,
        f"peak at t = {t[k]:.3f} s, {time_above:.3f} s above S1, tau = {tau_s:g} s, "
        + ("periodic steady state" if periodic else "from cold"),
        {"time_above_s1_s": time_above, "peak_time_s": float(t[k])},
    )


def regeneration_check(motor: Motor, demand: AxisDemand, amplifier_absorb_j: float | None) -> CheckResult:
    """Regenerated energy per task or cycle against what the amplifier's bus absorbs (advisory)."""
    energy = regenerated_energy_j(motor, demand)
    if amplifier_absorb_j is None:
        return not_checked("regeneration", "not published: the energy the amplifier's bus absorbs (see braking)")
    capacity = amplifier_absorb_j
    return CheckResult(
        "regeneration",
        energy / capacity if capacity > 0 else (math.inf if energy > 0 else 0.0),
        energy,
        capacity,
        "J",
        None,
        f"per {'cycle' if demand.repeat else 'task'}; above the amplifier's absorption a braking resistor is needed",
    )


def returned_power_w(motor: Motor, demand: AxisDemand) -> np.ndarray:
    """Power the motor returns to the amplifier's bus at each sample: max(0, -(M w + copper loss))
    (kept on the demand per motor: the braking and regeneration checks of every amplifier read it)."""
    cache = demand.__dict__.setdefault("_returned_power_w", {})
    if motor.name not in cache:
        electrical_w = demand.torque_nm * demand.speed_rad_s + motor.copper_loss_w(demand.torque_nm)
        cache[motor.name] = np.maximum(0.0, -electrical_w)
    return cache[motor.name]


def regenerated_energy_j(motor: Motor, demand: AxisDemand) -> float:
    """Energy the motor returns to the amplifier's bus: the integral of max(0, -(M w + copper loss))."""
    return integral(returned_power_w(motor, demand), demand.t_s, demand.t_intervals_s)


def _motor_check(name: str, title: str, short: str, cost: int, function, batch) -> Check:
    """A motor check; one batched over the motors (it reads no motor's own torque) takes the demand they share."""

    def evaluate(context: CheckContext) -> CheckResult:
        demand = context.demand if batch is None else context.shared_demand
        return function(context.motor, demand, context.inertia_ratio_max)

    return Check(name, title, short, family="motor", stage="mechanical", cost=cost, evaluate=evaluate, batch=batch)


def _regeneration(context: CheckContext) -> CheckResult:
    amplifier = context.amplifier
    absorb = amplifier.absorbable_energy_j if amplifier is not None else context.motor.amplifier_absorb_j
    return regeneration_check(context.motor, context.demand, absorb)


#: The motor's own checks in report order: name, title, short title, cost (the order a selection
#: screens candidates in, the cheapest first), function, and its batch over the motors where it reads
#: no motor's own torque (the speed, the torques at rest and the load inertia are the same for every
#: motor on a transmission).
_MOTOR_CHECKS = (
    ("peak_torque", "peak torque vs peak curve at the same speed", "peak torque", 4, peak_torque_check, None),
    ("speed", "maximum speed", "speed", 2, speed_check, speed_batch),
    ("rms_torque", "RMS torque vs S1 at the mean speed", "RMS torque", 5, rms_torque_check, None),
    ("thermal", "winding temperature rise (thermal model)", "thermal", 6, thermal_check, None),
    ("holding", "holding torque at rest, with the friction band", "holding", 3, holding_check, holding_batch),
    ("inertia_ratio", "load inertia / rotor inertia", "inertia ratio", 1, inertia_ratio_check, inertia_ratio_batch),
)

#: The motor's checks, in report order. Regeneration is made with the amplifier, whose bus takes the energy.
CHECKS = (
    *(_motor_check(*row) for row in _MOTOR_CHECKS),
    Check(
        "regeneration",
        "regenerated energy vs amplifier absorption",
        "regeneration",
        family="motor",
        stage="electrical",
        cost=20,
        evaluate=_regeneration,
        advisory=True,
    ),
)


def check_motor(motor: Motor, demand: AxisDemand, inertia_ratio_max: float) -> dict[str, CheckResult]:
    """Every check of ``motor`` alone on ``demand``, in report order (regeneration needs its amplifier:
    :func:`regeneration_check`)."""
    return {row[0]: row[4](motor, demand, inertia_ratio_max) for row in _MOTOR_CHECKS}
