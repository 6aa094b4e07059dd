"""Valid inputs for every generated function, for tests that run them all."""

from __future__ import annotations

import numpy as np

from servosizer.machine import Machine

from .conftest import random_states


def function_inputs(machine: Machine, n: int, seed: int) -> dict[str, tuple[np.ndarray, ...]]:
    """Inputs per generated function name: random valid states, poses, twists and drives."""
    rng = np.random.default_rng(seed)
    q = random_states(machine, n, seed=seed)
    r = machine.direct_kinematics(q)
    pose = np.hstack([r.vector("tcp_"), r.rotation().reshape(-1, 9)])
    joints = np.stack([r["theta1"], r["beta"], r["alpha"], *q[:, 3:].T], axis=1)
    qd, qdd = rng.uniform(-1, 1, (n, 6)), rng.uniform(-5, 5, (n, 6))
    qd[::7] = 0.0  # some drives at rest: the friction rule's other branches
    qdd[::14] = 0.0
    drive, friction = machine.drive_inputs(n, payload_kg=rng.uniform(0, 20, n), friction=rng.integers(0, 2, n))
    smooth_drive, smooth = machine.drive_inputs(n, friction=True, friction_speed_scale_rad_s=2.0)
    dynamics = (q, qd, qdd, np.asarray(drive), friction)
    inputs = {
        "direct_kinematics": (q,),
        "body_poses": (q,),
        "body_motion": (q, qd, qdd),
        "inverse_kinematics": (pose,),
        "inverse_kinematics_motion": (pose, rng.uniform(-1, 1, (n, 6)), rng.uniform(-3, 3, (n, 6))),
        "joint_to_actuator_motion": (joints, rng.uniform(-1, 1, (n, 6)), rng.uniform(-3, 3, (n, 6))),
        "inverse_dynamics": dynamics,
        "inverse_dynamics_paper": dynamics,
        "motor_torques": (q, qd, qdd, np.asarray(smooth_drive), smooth),
    }
    for suffix in ("", "_rates", "_drive"):
        inputs[f"motor_torques_jacobian{suffix}"] = (q, qd, qdd, np.asarray(smooth_drive), smooth)
    torque = rng.uniform(-2, 2, (n, 6)) * np.array([1, 1, 1, 0.1, 0.1, 0.1])
    inputs["forward_dynamics"] = (q, qd, torque, np.asarray(smooth_drive), smooth)
    return inputs
