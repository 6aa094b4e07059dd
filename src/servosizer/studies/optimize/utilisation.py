"""How hard a task works each motor, with the gradient with respect to design variables: the terms
the drive and geometry designs optimise (summed RMS utilisation; peak and speed utilisation).

For one task sampled at times t: the motor torques (N, 6) and speeds (N, 6) and their derivatives
with respect to n design variables (N, 6, n). The RMS utilisation is the RMS torque over the S1
curve at the mean speed; the peak utilisation |M| over the peak curve at the speed, smoothly
maximised over the samples (log-sum-exp); the speed utilisation the largest |w| over the maximum
speed (exact: where it is, it moves smoothly with the design).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from servosizer.sizing.catalog import Motor
from servosizer.sizing.check_result import rms, time_average

#: Sharpness of the smooth maximum over the samples.
SOFT_MAX_SHARPNESS = 200.0


@dataclass(frozen=True)
class MotorTerms:
    """Per motor (6): each utilisation and its gradient (6, n)."""

    rms: np.ndarray
    d_rms: np.ndarray
    peak: np.ndarray
    d_peak: np.ndarray
    speed: np.ndarray
    d_speed: np.ndarray


def motor_terms(
    t: np.ndarray,
    torque: np.ndarray,
    d_torque: np.ndarray,
    speed: np.ndarray,
    d_speed: np.ndarray,
    motors: list[Motor],
) -> MotorTerms:
    """The utilisations of one task's motors and their gradients (see the module)."""
    n = d_torque.shape[2]
    out = {key: np.zeros(6) for key in ("rms", "peak", "speed")} | {
        key: np.zeros((6, n)) for key in ("d_rms", "d_peak", "d_speed")
    }
    duration = float(t[-1] - t[0])
    for i, motor in enumerate(motors):
        tau, w = torque[:, i], speed[:, i]
        dtau, dw = d_torque[:, i, :], d_speed[:, i, :]
        absw = np.abs(w)
        sign_w = np.sign(w)
        tau_rms = rms(t, tau)
        d_tau_rms = np.trapezoid(tau[:, None] * dtau, t, axis=0) / duration / max(tau_rms, 1e-300)
        mean = time_average(t, absw)
        d_mean = np.trapezoid(sign_w[:, None] * dw, t, axis=0) / duration
        s1 = float(motor.continuous_torque_at(np.array([mean]))[0])
        d_s1 = float(motor.continuous_curve.slope_at(np.array([mean]))[0]) * d_mean
        out["rms"][i] = tau_rms / s1
        out["d_rms"][i] = d_tau_rms / s1 - tau_rms * d_s1 / s1**2
        peak = np.maximum(motor.peak_torque_at(w), 1e-9)  # beyond max speed: the speed check binds
        d_peak = motor.peak_curve.slope_at(w)[:, None] * sign_w[:, None] * dw
        u = np.abs(tau) / peak
        du = (np.sign(tau)[:, None] * dtau - u[:, None] * d_peak) / peak[:, None]
        out["peak"][i], out["d_peak"][i] = soft_max(u, du)
        k = int(np.argmax(absw))
        out["speed"][i] = absw[k] / motor.max_speed_rad_s
        out["d_speed"][i] = sign_w[k] * dw[k] / motor.max_speed_rad_s
    return MotorTerms(**out)


def soft_max(u: np.ndarray, du: np.ndarray) -> tuple[float, np.ndarray]:
    """A smooth upper bound of max(u) (log-sum-exp) and its gradient (du: (N, n))."""
    top = float(np.max(u))
    weights = np.exp(SOFT_MAX_SHARPNESS * (u - top))
    total = float(np.sum(weights))
    return top + math.log(total) / SOFT_MAX_SHARPNESS, (weights[:, None] * du).sum(axis=0) / total
