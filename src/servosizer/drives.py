"""Drive transmissions: actuator coordinates to motor angles (the paper's k and K)."""

from __future__ import annotations

import numpy as np

from .model import Model


def screw_ratio_m_rad(model: Model) -> np.ndarray:
    """k = lead / 2 pi for each ball-screw drive: s = k theta_m."""
    return np.asarray(model.spec.drives.screws.lead_m) / (2.0 * np.pi)


def wrist_reduction(model: Model) -> np.ndarray:
    """K with q_wrist = K theta_m (rows theta4, theta5, theta6)."""
    return np.asarray(model.spec.drives.wrist.reduction, dtype=float)


def motor_rates(model: Model, qd: np.ndarray) -> np.ndarray:
    """Motor speeds (rad/s), or accelerations from qdd, for actuator rates (N, 6)."""
    qd = np.asarray(qd, dtype=float)
    out = np.empty_like(qd)
    out[..., :3] = qd[..., :3] / screw_ratio_m_rad(model)
    out[..., 3:] = np.linalg.solve(wrist_reduction(model), qd[..., 3:].T).T
    return out
