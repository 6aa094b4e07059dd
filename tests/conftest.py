"""Shared fixtures: the reference machine, random valid workspace states."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from servosizer.machine import Machine

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def machine() -> Machine:
    return Machine.load()


def random_states(machine: Machine, n: int, seed: int = 0) -> np.ndarray:
    """Random q inside the ranges (theta5 > 0) whose passive joints are in range and well conditioned."""
    rng = np.random.default_rng(seed)
    limits = machine.limits
    names = ("s1", "s2", "s3", "theta4", "theta5", "theta6")
    lo = np.array([limits[k][0] for k in names])
    hi = np.array([limits[k][1] for k in names])
    out = np.empty((0, 6))
    while out.shape[0] < n:
        q = lo + (hi - lo) * rng.uniform(0.05, 0.95, (4 * n, 6))
        q[:, 4] = np.maximum(np.abs(q[:, 4]), 0.2)  # the IK branch of the reference model: theta5 > 0
        r = machine.direct_kinematics(q, check=False)
        ok = np.isfinite(r.array).all(axis=1) & (r["cond_arm"] < 200) & (r["cond_wrist"] < 200)
        for name in ("theta1", "beta", "alpha"):
            ok &= (r[name] > limits[name][0]) & (r[name] < limits[name][1])
        out = np.vstack([out, q[ok]])
    return out[:n]


@pytest.fixture(scope="session")
def states(machine: Machine) -> np.ndarray:
    return random_states(machine, 400)
