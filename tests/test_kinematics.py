"""Kinematics checked against geometry and calculus that no generated formula wrote."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from servosizer.model.names import BODY_NAMES, Q_NAMES
from servosizer.runtime import Machine
from servosizer.runtime.checks import InvalidInputError, RangeLimitError, SingularityError, UnreachableError
from servosizer.runtime.library import default_threads, kernel_threads

from . import inputs
from .conftest import random_states


def points(machine: Machine) -> dict[str, np.ndarray]:
    p = machine.model.spec.points
    return {k.split("_")[0]: np.array(v) for k, v in p.model_dump().items()}


def test_loop_closure(machine: Machine, states: np.ndarray) -> None:
    """|L - E| = s1, |P - A| = s2, |P - B| = s3, P on the outrigger and in the carrier plane."""
    pts = points(machine)
    poses = machine.body_poses(states)
    R = {b: poses.rotation(f"{b}.") for b in BODY_NAMES}
    o = {b: poses.vector(f"{b}.origin_") for b in BODY_NAMES}
    s1, s2, s3 = states[:, 0], states[:, 1], states[:, 2]
    L_w = np.einsum("nij,j->ni", R["column"], pts["L"])
    P_from_outrigger = o["outrigger"] + np.einsum("nij,j->ni", R["outrigger"], pts["P"])
    tol = 1e-12
    assert np.abs(o["rod1"] - L_w).max() < tol
    assert np.abs(np.linalg.norm(L_w - pts["E"], axis=1) - s1).max() < tol
    assert np.abs(o["cylinder1"] - pts["E"]).max() < tol
    assert np.abs(o["rod2"] - P_from_outrigger).max() < tol
    assert np.abs(o["rod3"] - P_from_outrigger).max() < tol
    assert np.abs(o["cylinder2"] - np.einsum("nij,j->ni", R["column"], pts["A"])).max() < tol
    assert np.abs(o["cylinder3"] - np.einsum("nij,j->ni", R["column"], pts["B"])).max() < tol
    assert np.abs(np.linalg.norm(o["rod2"] - o["cylinder2"], axis=1) - s2).max() < tol
    assert np.abs(np.linalg.norm(o["rod3"] - o["cylinder3"], axis=1) - s3).max() < tol
    # Each rod lies along its cylinder's z axis, rod 1 along cylinder 1's x axis.
    assert np.abs((o["rod2"] - o["cylinder2"]) / s2[:, None] - R["cylinder2"][:, :, 2]).max() < tol
    assert np.abs((o["rod3"] - o["cylinder3"]) / s3[:, None] - R["cylinder3"][:, :, 2]).max() < tol
    assert np.abs((o["rod1"] - o["cylinder1"]) / s1[:, None] - R["cylinder1"][:, :, 0]).max() < tol
    # The triangle is planar: P and both pivots lie in the carrier plane (normal x_T).
    normal = R["carrier"][:, :, 0]
    assert np.abs(np.einsum("ni,ni->n", o["rod2"] - o["carrier"], normal)).max() < tol
    assert np.abs(np.einsum("ni,ni->n", o["cylinder3"] - o["carrier"], normal)).max() < tol
    # The wrist centre and the TCP.
    W = o["outrigger"] + np.einsum("nij,j->ni", R["outrigger"], pts["W"])
    for link in ("link4", "link5", "link6"):
        assert np.abs(o[link] - W).max() < tol
    tcp = machine.direct_kinematics(states)
    assert np.abs(tcp.vector("tcp_") - o["payload"]).max() < tol
    assert np.abs(tcp.rotation() - R["link6"]).max() < tol


def test_joint_axes_and_rotations(machine: Machine, states: np.ndarray) -> None:
    """Every rotation is proper orthonormal and every joint turns about its stated axis."""
    poses = machine.body_poses(states)
    R = {b: poses.rotation(f"{b}.") for b in BODY_NAMES}
    eye = np.eye(3)
    for body, rotation in R.items():
        assert np.abs(np.einsum("nji,njk->nik", rotation, rotation) - eye).max() < 1e-13, body
        assert np.abs(np.linalg.det(rotation) - 1).max() < 1e-13, body
    axes = [  # (parent, child, fixed axis index in both frames)
        ("column", "yoke", 2),
        ("yoke", "outrigger", 1),
        ("column", "carrier", 1),
        ("carrier", "cylinder2", 0),
        ("carrier", "cylinder3", 0),
        ("outrigger", "link4", 0),
        ("link4", "link5", 1),
        ("link5", "link6", 0),
    ]
    for parent, child, k in axes:
        relative = np.einsum("nji,njk->nik", R[parent], R[child])
        assert np.abs(relative[:, :, k] - eye[:, k]).max() < 1e-13, (parent, child)
    assert np.abs(R["column"][:, :, 2] - eye[:, 2]).max() < 1e-15
    assert np.abs(R["cylinder1"][:, :, 2] - eye[:, 2]).max() < 1e-15


def test_home_pose(machine: Machine) -> None:
    """The reference document's home strokes give theta1 = beta = alpha = psi = 0."""
    q = np.array([0.680074, 0.705195, 0.705195, 0.0, np.pi / 2, 0.0])
    r = machine.direct_kinematics(q)
    for name in ("theta1", "beta", "alpha", "psi"):
        assert abs(r[name]) < 1e-5, name


def wrap(angle: np.ndarray) -> np.ndarray:
    return (angle + np.pi) % (2 * np.pi) - np.pi


def test_inverse_of_direct_over_workspace_grid(machine: Machine) -> None:
    """IK(FK(q)) = q to 1e-10 over a grid of strokes and wrist angles (theta5 > 0 branch)."""
    limits = machine.limits
    grids = [np.linspace(*limits[n], 7)[1:-1] for n in ("s1", "s2", "s3")]
    wrist = [np.linspace(-2.5, 2.5, 3), np.linspace(0.3, 1.9, 3), np.linspace(-2.8, 2.8, 3)]
    mesh = np.stack(np.meshgrid(*grids, *wrist, indexing="ij"), axis=-1).reshape(-1, 6)
    r = machine.direct_kinematics(mesh, check=False)
    ok = np.isfinite(r.array).all(axis=1) & (r["cond_arm"] < 1e3)
    for name in ("theta1", "beta", "alpha"):
        ok &= (r[name] > limits[name][0]) & (r[name] < limits[name][1])
    q = mesh[ok]
    assert q.shape[0] > 200, "the grid should cover a good part of the workspace"
    pose = np.hstack([r.vector("tcp_")[ok], r.rotation()[ok].reshape(-1, 9)])
    back = machine.inverse_kinematics(pose).vector("", Q_NAMES)
    assert np.abs(back[:, :3] - q[:, :3]).max() < 1e-10
    assert np.abs(wrap(back[:, 3:] - q[:, 3:])).max() < 1e-10


def test_other_wrist_branch_gives_the_same_pose(machine: Machine, states: np.ndarray) -> None:
    """For theta5 < 0 the IK returns the other wrist solution, and it reaches the same pose."""
    q = states.copy()
    q[:, 4] = -np.abs(q[:, 4])
    r = machine.direct_kinematics(q)
    pose = np.hstack([r.vector("tcp_"), r.rotation().reshape(-1, 9)])
    # theta4 moves by pi on the other branch and may leave its range: ranges are not the point here.
    back = machine.inverse_kinematics(pose, check_ranges=False).vector("", Q_NAMES)
    assert (back[:, 4] > 0).all()
    assert np.abs(wrap(back[:, 4] + q[:, 4])).max() < 1e-10
    assert np.abs(wrap(back[:, 3] - q[:, 3] - np.pi)).max() < 1e-10
    again = machine.direct_kinematics(back, check_ranges=False)
    assert np.abs(again.vector("tcp_") - r.vector("tcp_")).max() < 1e-10
    assert np.abs(again.rotation() - r.rotation()).max() < 1e-10


def skew_vee(m: np.ndarray) -> np.ndarray:
    return np.stack([m[..., 2, 1] - m[..., 1, 2], m[..., 0, 2] - m[..., 2, 0], m[..., 1, 0] - m[..., 0, 1]], -1) / 2


@pytest.mark.parametrize("start", [0, 7, 19])
def test_body_motion_against_finite_differences(machine: Machine, states: np.ndarray, start: int) -> None:
    """omega, omega-dot, origin and centre-of-mass velocities and accelerations against central differences."""
    h = 1e-4
    t = np.array([0.3 - h, 0.3, 0.3 + h])
    q0 = states[start] - inputs.smooth_motion(np.zeros(6), np.array([0.3]), "kinematics")[0][0]
    q, qd, qdd = inputs.smooth_motion(q0, t, "kinematics")
    poses = machine.body_poses(q)
    motion = machine.body_motion(q, qd, qdd)
    for body in BODY_NAMES:
        R = poses.rotation(f"{body}.")
        omega_fd = skew_vee((R[2] - R[0]) / (2 * h) @ R[1].T)
        omega = motion.vector(f"{body}.omega_")
        assert np.abs(omega[1] - omega_fd).max() < 1e-6 * (1 + np.abs(omega_fd).max()), body
        omegad_fd = (omega[2] - omega[0]) / (2 * h)
        assert np.abs(motion.vector(f"{body}.omegad_")[1] - omegad_fd).max() < 1e-5 * (1 + np.abs(omegad_fd).max())
        for point, vel, acc in (("origin_", "v_", "a_"), ("com_", "vc_", "ac_")):
            x = poses.vector(f"{body}.{point}")
            v_fd = (x[2] - x[0]) / (2 * h)
            a_fd = (x[2] - 2 * x[1] + x[0]) / h**2
            v = motion.vector(f"{body}.{vel}")[1]
            a = motion.vector(f"{body}.{acc}")[1]
            assert np.abs(v - v_fd).max() < 1e-6 * (1 + np.abs(v_fd).max()), (body, vel)
            assert np.abs(a - a_fd).max() < 1e-4 * (1 + np.abs(a_fd).max()), (body, acc)
    angles = machine.direct_kinematics(q)
    for name in ("theta1", "beta", "alpha", "psi", "phi1", "phi2", "phi3"):
        rate_fd = (angles[name][2] - angles[name][0]) / (2 * h)
        assert abs(motion[f"{name}_rate"][1] - rate_fd) < 1e-6 * (1 + abs(rate_fd)), name
        acc_fd = (motion[f"{name}_rate"][2] - motion[f"{name}_rate"][0]) / (2 * h)
        assert abs(motion[f"{name}_acc"][1] - acc_fd) < 1e-5 * (1 + abs(acc_fd)), name


def test_arm_condition_number_against_numerical_jacobian(machine: Machine, states: np.ndarray) -> None:
    """cond_arm equals the condition number of d(s1, s2, s3)/d(theta1, beta, alpha) by finite differences."""
    sample = states[:25]
    r = machine.direct_kinematics(sample)
    joints = np.stack([r["theta1"], r["beta"], r["alpha"], *sample[:, 3:].T], axis=1)
    h = 1e-6
    zeros = np.zeros_like(joints)
    jac = np.empty((sample.shape[0], 3, 3))
    for k in range(3):
        step = np.zeros(6)
        step[k] = h
        plus = machine.joint_to_actuator_motion(joints + step, zeros, zeros, check=False).vector("q_", Q_NAMES)
        minus = machine.joint_to_actuator_motion(joints - step, zeros, zeros, check=False).vector("q_", Q_NAMES)
        jac[:, :, k] = (plus[:, :3] - minus[:, :3]) / (2 * h)
    assert np.allclose(r["cond_arm"], np.linalg.cond(jac), rtol=1e-6)
    # The wrist: axes x4, y5, x6 with x4 . x6 = cos(theta5).
    R = machine.body_poses(sample)
    wrist_axes = np.stack(
        [R.rotation("link4.")[:, :, 0], R.rotation("link5.")[:, :, 1], R.rotation("link6.")[:, :, 0]], axis=2
    )
    assert np.allclose(r["cond_wrist"], np.linalg.cond(wrist_axes), rtol=1e-9)


def test_inverse_motion_against_body_motion(machine: Machine) -> None:
    """q-dot, q-double-dot from the IK give back the TCP twist and its rate through the direct kinematics."""
    rng = np.random.default_rng(3)
    q = random_states(machine, 50, seed=5)
    r = machine.direct_kinematics(q)
    pose = np.hstack([r.vector("tcp_"), r.rotation().reshape(-1, 9)])
    twist = rng.uniform(-1, 1, (50, 6))
    twist_rate = rng.uniform(-3, 3, (50, 6))
    ik = machine.inverse_kinematics_motion(pose, twist, twist_rate)
    q_ik = ik.vector("q_", Q_NAMES)
    assert np.abs(wrap(q_ik - q)).max() < 1e-10
    motion = machine.body_motion(q_ik, ik.vector("qd_", Q_NAMES), ik.vector("qdd_", Q_NAMES))
    assert np.abs(motion.vector("payload.v_") - twist[:, :3]).max() < 1e-9
    assert np.abs(motion.vector("payload.omega_") - twist[:, 3:]).max() < 1e-9
    assert np.abs(motion.vector("payload.a_") - twist_rate[:, :3]).max() < 1e-8
    assert np.abs(motion.vector("payload.omegad_") - twist_rate[:, 3:]).max() < 1e-8


def test_joint_to_actuator_motion(machine: Machine, states: np.ndarray) -> None:
    """Joint-space motion maps to q whose direct kinematics returns the joints and their rates."""
    rng = np.random.default_rng(4)
    r = machine.direct_kinematics(states)
    joints = np.stack([r["theta1"], r["beta"], r["alpha"], *states[:, 3:].T], axis=1)
    jd = rng.uniform(-1, 1, joints.shape)
    jdd = rng.uniform(-4, 4, joints.shape)
    out = machine.joint_to_actuator_motion(joints, jd, jdd)
    assert np.abs(out.vector("q_", Q_NAMES) - states).max() < 1e-12
    motion = machine.body_motion(out.vector("q_", Q_NAMES), out.vector("qd_", Q_NAMES), out.vector("qdd_", Q_NAMES))
    for k, name in enumerate(("theta1", "beta", "alpha")):
        assert np.abs(motion[f"{name}_rate"] - jd[:, k]).max() < 1e-10
        assert np.abs(motion[f"{name}_acc"] - jdd[:, k]).max() < 1e-9


def test_layouts_and_threads_agree_exactly(machine: Machine) -> None:
    """Row-major, column-major, strided inputs and one or two threads give identical bits."""
    q = random_states(machine, 30_000, seed=11)
    f = machine.function("direct_kinematics")
    reference = f(np.asfortranarray(q), threads=1)
    for variant in (np.ascontiguousarray(q), np.hstack([q, q])[:, :6], q[::-1][::-1]):
        assert np.array_equal(f(variant, threads=1), reference)
    assert np.array_equal(f(q[:-13], threads=2), f(q[:-13], threads=1))
    # A lone sample runs the loop's scalar remainder (libm rather than libmvec): ulps apart at most.
    assert np.allclose(f(q[0]), reference[0], rtol=1e-14, atol=1e-14)


def test_a_threads_own_kernel_threads_hold_in_its_block_alone(machine: Machine) -> None:
    """kernel_threads(1) runs the calling thread's kernels on one thread (the same bits as two), inside
    its block only, and not another thread's."""
    q = random_states(machine, 30_000, seed=12)
    f = machine.function("direct_kinematics")
    both = default_threads()
    seen: list[int] = []
    with kernel_threads(1):
        assert default_threads() == 1
        one = f(q)
        other = threading.Thread(target=lambda: seen.append(default_threads()))
        other.start()
        other.join()
    assert seen == [both] and default_threads() == both
    assert np.array_equal(one, f(q))


def test_bad_samples_are_named() -> None:
    machine = Machine.load()
    q = np.tile([0.68, 0.705, 0.705, 0.0, 1.5, 0.0], (10, 1))
    bad = q.copy()
    bad[6, 2] = np.nan
    with pytest.raises(InvalidInputError, match=r"sample 6: input q_s3 of q is nan") as info:
        machine.direct_kinematics(bad)
    assert info.value.sample == 6
    bad = q.copy()
    bad[3, 1] = 1.2
    with pytest.raises(RangeLimitError, match=r"sample 3: s2 = 1.200000 m, outside the stroke range.*ranges.s2_m"):
        machine.direct_kinematics(bad)
    bad = q.copy()
    bad[4, 1:3] = [0.52, 1.04]
    with pytest.raises(UnreachableError, match=r"sample 4: unreachable: strokes s2, s3 cannot be assembled"):
        machine.direct_kinematics(bad)
    bad = q.copy()
    bad[8, 4] = 1e-7
    with pytest.raises(SingularityError, match=r"sample 8: near a singularity: the wrist Jacobian.*condition number"):
        machine.direct_kinematics(bad)


def test_bad_poses_are_named(machine: Machine) -> None:
    q = random_states(machine, 5, seed=2)
    r = machine.direct_kinematics(q)
    pose = np.hstack([r.vector("tcp_"), r.rotation().reshape(-1, 9)])
    far = pose.copy()
    far[2, :3] = [3.0, 0.0, 1.0]
    with pytest.raises(UnreachableError, match=r"sample 2: unreachable"):
        machine.inverse_kinematics(far)
    skewed = pose.copy()
    skewed[1, 3] += 0.1
    with pytest.raises(InvalidInputError, match=r"sample 1: r11..r33 is not a rotation matrix"):
        machine.inverse_kinematics(skewed)
    high = pose.copy()
    high[4, 2] += 2.0
    with pytest.raises(UnreachableError, match=r"sample 4: unreachable: the wrist centre is out of the outrigger"):
        machine.inverse_kinematics(high)
