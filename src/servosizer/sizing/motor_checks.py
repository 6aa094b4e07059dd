"""The checks of one motor against one axis's demand over one task, each with its margin.

Utilisation is demand / capacity (1.0 = at the limit); margin = 1 - utilisation.
Every check works on the samples of a task: torque and speed at each sample,
integrals by the trapezoidal rule over the sample times.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .catalog import Motor

#: Checks in report order; "advisory" ones are reported but do not decide a selection.
CHECKS = ("peak_torque", "speed", "rms_torque", "thermal", "holding", "inertia_ratio", "regeneration")
ADVISORY = frozenset({"regeneration"})
CHECK_TITLES = {
    "peak_torque": "peak torque vs peak curve at the same speed",
    "speed": "maximum speed",
    "rms_torque": "RMS torque vs S1 at the mean speed",
    "thermal": "winding temperature rise (thermal model)",
    "holding": "holding torque at rest, with the friction band",
    "inertia_ratio": "load inertia / rotor inertia",
    "regeneration": "regenerated energy vs amplifier absorption",
}

CHECK_SHORT = {
    "peak_torque": "peak torque",
    "speed": "speed",
    "rms_torque": "RMS torque",
    "thermal": "thermal",
    "holding": "holding",
    "inertia_ratio": "inertia ratio",
    "regeneration": "regeneration",
}

#: What the checks leave out (said in every report).
NOT_CHECKED = (
    "the amplifier's current and voltage limits other than through the motor's peak curve, and the amplifier's "
    "own rating",
    "holding brakes, encoders and resolution, bandwidth and mechanical resonance",
    "the ball screws' critical speed, buckling and life; gearbox and bearing ratings",
    "ambient-temperature and altitude derating (the catalog's S1 curves are taken as given)",
    "friction in the manipulator's joints (the paper's model: only the drives' preload friction Mt0)",
    "torque peaks between samples (checks see the task's samples only; raise rate_hz to sample finer)",
)


@dataclass(frozen=True)
class AxisDemand:
    """What one axis asks of its motor over one task (motor side, SI)."""

    t_s: np.ndarray
    torque_nm: np.ndarray  # signed motor torque, friction by the sign rule where the motor moves
    band_nm: np.ndarray  # friction band half-width where the drive is at rest (0 elsewhere)
    speed_rad_s: np.ndarray
    at_rest: np.ndarray  # bool: speed and acceleration zero
    load_inertia_kg_m2: np.ndarray  # inertia the axis reflects to its motor shaft, other motors held
    repeat: bool  # the task is a cycle repeated without end
    hold_t_s: np.ndarray  # times of the task's rest states: rest samples, and the start and end poses held
    hold_torque_nm: np.ndarray  # worst-end |torque| (friction band included) in those rest states

    @property
    def worst_torque_nm(self) -> np.ndarray:
        """|torque| at the worst end of the friction band."""
        return np.abs(self.torque_nm) + self.band_nm

    @property
    def duration_s(self) -> float:
        return float(self.t_s[-1] - self.t_s[0])


@dataclass(frozen=True)
class CheckResult:
    """One check's outcome; ``sample`` is where the utilisation peaks (None for a cycle integral)."""

    check: str
    utilisation: float
    demand: float
    capacity: float
    unit: str
    sample: int | None
    detail: str
    extra: dict[str, float] = field(default_factory=dict)  # further figures of the check (SI, named)

    @property
    def margin(self) -> float:
        return 1.0 - self.utilisation

    @property
    def passed(self) -> bool:
        return self.utilisation <= 1.0

    @property
    def advisory(self) -> bool:
        return self.check in ADVISORY


def time_average(t_s: np.ndarray, values: np.ndarray) -> float:
    """The mean of ``values`` over time (trapezoidal rule)."""
    duration = float(t_s[-1] - t_s[0])
    if duration <= 0.0:
        return float(np.mean(values))
    return float(np.trapezoid(values, t_s) / duration)


def rms(t_s: np.ndarray, values: np.ndarray) -> float:
    """The root mean square of ``values`` over time."""
    return math.sqrt(time_average(t_s, np.asarray(values) ** 2))


def thermal_rise(t_s: np.ndarray, heating: np.ndarray, time_constant_s: float, periodic: bool) -> np.ndarray:
    """Winding temperature rise as a fraction of its rise in rated S1 operation, at each sample.

    First order: tau x' = u - x, u = (torque / S1 torque at the speed)^2 (copper loss relative to
    S1). Each interval is integrated exactly with u held at its mean over the interval. From cold
    (x = 0) for a single run; for a cycle, the periodic steady state of endless repetition.
    """
    dt = np.diff(t_s)
    decay = np.exp(-dt / time_constant_s)
    drive = 0.5 * (heating[1:] + heating[:-1])
    x = np.empty_like(heating, dtype=float)
    x[0] = 0.0
    for k in range(dt.size):
        x[k + 1] = decay[k] * x[k] + (1.0 - decay[k]) * drive[k]
    if periodic:
        total_decay = float(np.prod(decay))
        if total_decay < 1.0:
            start = x[-1] / (1.0 - total_decay)
            x = x + start * np.concatenate([[1.0], np.cumprod(decay)])
    return x


def check_motor(motor: Motor, demand: AxisDemand, rotor_inertia_max_ratio: float) -> dict[str, CheckResult]:
    """Every check of ``motor`` on ``demand``."""
    t = demand.t_s
    speed = np.abs(demand.speed_rad_s)
    torque = demand.worst_torque_nm
    results: dict[str, CheckResult] = {}

    peak_capacity = motor.peak_torque_at(speed)
    ratio = _ratio(torque, peak_capacity)
    k = int(np.argmax(ratio))
    results["peak_torque"] = CheckResult(
        "peak_torque",
        float(ratio[k]),
        float(torque[k]),
        float(peak_capacity[k]),
        "N·m",
        k,
        f"at t = {t[k]:.3f} s, {speed[k]:.1f} rad/s",
    )

    k = int(np.argmax(speed))
    results["speed"] = CheckResult(
        "speed",
        float(speed[k]) / motor.max_speed_rad_s,
        float(speed[k]),
        motor.max_speed_rad_s,
        "rad/s",
        k,
        f"at t = {t[k]:.3f} s",
    )

    torque_rms = rms(t, torque)
    mean_speed = time_average(t, speed)
    s1_at_mean = float(motor.continuous_torque_at(np.array([mean_speed]))[0])
    results["rms_torque"] = CheckResult(
        "rms_torque",
        float(_ratio(np.array([torque_rms]), np.array([s1_at_mean]))[0]),
        torque_rms,
        s1_at_mean,
        "N·m",
        None,
        f"mean speed {mean_speed:.1f} rad/s over {'the cycle' if demand.repeat else 'the task'}",
    )

    s1 = motor.continuous_torque_at(speed)
    heating = _ratio(torque, s1) ** 2
    rise = thermal_rise(t, heating, motor.thermal_time_constant_s, demand.repeat)
    k = int(np.argmax(rise))
    above = torque > s1
    time_above = float(np.trapezoid(above.astype(float), t))
    results["thermal"] = CheckResult(
        "thermal",
        float(rise[k]),
        float(rise[k]),
        1.0,
        "of rated rise",
        k,
        f"peak at t = {t[k]:.3f} s, {time_above:.3f} s above S1, tau = {motor.thermal_time_constant_s:g} s, "
        + ("periodic steady state" if demand.repeat else "from cold"),
        {"time_above_s1_s": time_above, "peak_time_s": float(t[k])},
    )

    stall = float(motor.continuous_torque_at(np.zeros(1))[0])
    if demand.hold_torque_nm.size:
        k = int(np.argmax(demand.hold_torque_nm))
        held = float(demand.hold_torque_nm[k])
        results["holding"] = CheckResult(
            "holding", held / stall, held, stall, "N·m", None, f"at rest, t = {demand.hold_t_s[k]:.3f} s"
        )
    else:
        results["holding"] = CheckResult("holding", 0.0, 0.0, stall, "N·m", None, "the axis is never at rest")

    k = int(np.argmax(demand.load_inertia_kg_m2))
    load = float(demand.load_inertia_kg_m2[k])
    results["inertia_ratio"] = CheckResult(
        "inertia_ratio",
        load / motor.rotor_inertia_kg_m2 / rotor_inertia_max_ratio,
        load / motor.rotor_inertia_kg_m2,
        rotor_inertia_max_ratio,
        "",
        k,
        f"load {load:.3g} kg·m² (max, at t = {t[k]:.3f} s) over rotor {motor.rotor_inertia_kg_m2:.3g} kg·m²",
    )

    energy = regenerated_energy_j(motor, demand)
    capacity = motor.amplifier_absorb_j
    results["regeneration"] = CheckResult(
        "regeneration",
        energy / capacity if capacity > 0 else (math.inf if energy > 0 else 0.0),
        energy,
        capacity,
        "J",
        None,
        f"per {'cycle' if demand.repeat else 'task'}; above the amplifier's absorption a braking resistor is needed",
    )
    return results


def regenerated_energy_j(motor: Motor, demand: AxisDemand) -> float:
    """Energy the motor returns to the amplifier's bus: the integral of max(0, -(M w + copper loss))."""
    mechanical_w = demand.torque_nm * demand.speed_rad_s
    electrical_w = mechanical_w + motor.copper_loss_w(demand.torque_nm)
    returned = np.maximum(0.0, -electrical_w)
    return float(np.trapezoid(returned, demand.t_s))


def _ratio(demand: np.ndarray, capacity: np.ndarray) -> np.ndarray:
    """demand / capacity, infinite where a positive demand meets no capacity."""
    demand = np.asarray(demand, dtype=float)
    capacity = np.asarray(capacity, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = np.where(capacity > 0, demand / np.where(capacity > 0, capacity, 1.0), np.where(demand > 0, np.inf, 0.0))
    return out
