"""Forward dynamics: the inertia matrix two ways, inverse after forward, and energy in free motion."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from servosizer.runtime import DriveParameters, DynamicsOptions, Friction

from .conftest import random_states
from .energy import energy_and_rate


def test_inertia_matrix_two_ways_symmetric_positive_definite(machine):
    q = random_states(machine, 300, seed=21)
    for coordinates in ("actuator", "motor"):
        jacobian = machine.inertia_matrix(q, coordinates=coordinates, method="jacobian")
        orin_walker = machine.inertia_matrix(q, coordinates=coordinates, method="orin_walker")
        scale = np.abs(jacobian).max(axis=(1, 2))[:, None, None]
        assert np.abs(jacobian - orin_walker).max() <= 1e-10 * scale.max()
        assert (np.abs(jacobian - orin_walker) <= 1e-10 * scale).all()
        assert (np.abs(jacobian - jacobian.transpose(0, 2, 1)) <= 1e-10 * scale).all()
        assert (np.linalg.eigvalsh(0.5 * (jacobian + jacobian.transpose(0, 2, 1)))[:, 0] > 0).all()


def test_inertia_matrix_payload_and_rotor_enter(machine):
    q = random_states(machine, 5, seed=2)
    empty = machine.inertia_matrix(q, DynamicsOptions(payload_kg=0.0))
    loaded = machine.inertia_matrix(q, DynamicsOptions(payload_kg=10.0))
    assert (np.linalg.eigvalsh(loaded - empty)[:, -1] > 0).all()
    drive = DriveParameters.from_model(machine.model)
    heavier = drive.with_(shaft_inertia_kg_m2=tuple(np.array(drive.shaft_inertia_kg_m2) + 1e-4))
    motor = machine.inertia_matrix(q, DynamicsOptions(drive=drive), coordinates="motor")
    motor_heavier = machine.inertia_matrix(q, DynamicsOptions(drive=heavier), coordinates="motor")
    added = motor_heavier - motor
    # a wrist rotor adds exactly its axial inertia on its motor's diagonal (its carrier, the outrigger,
    # stays still when a wrist motor turns); a screw rotor spins with its pivoting cylinder too
    np.testing.assert_allclose(np.diagonal(added, axis1=1, axis2=2)[:, 3:], 1e-4, rtol=1e-9)
    np.testing.assert_allclose(np.diagonal(added, axis1=1, axis2=2)[:, :3], 1e-4, rtol=1e-2)
    assert (np.linalg.eigvalsh(added)[:, 0] > -1e-12).all()


def test_inverse_after_forward_returns_the_torques(machine):
    q = random_states(machine, 200, seed=8)
    rng = np.random.default_rng(8)
    qd = rng.uniform(-0.5, 0.5, q.shape)
    qd[:10] = 0.0  # at rest too: the smooth friction is defined there
    torque = rng.uniform(-3, 3, q.shape) * np.array([1, 1, 1, 0.1, 0.1, 0.1])
    options = DynamicsOptions(payload_kg=7.0, friction=Friction.smooth(0.5))
    qdd = machine.forward_dynamics(q, qd, torque, options)
    again = machine.motor_torques(q, qd, qdd, options, check_ranges=False)
    assert np.abs(again - torque).max() <= 1e-9 * np.abs(torque).max()


def test_compiled_forward_dynamics_equals_the_solved_jacobian(machine):
    q = random_states(machine, 300, seed=9)
    rng = np.random.default_rng(9)
    qd = rng.uniform(-1, 1, q.shape)
    torque = rng.uniform(-2, 2, q.shape) * np.array([1, 1, 1, 0.1, 0.1, 0.1])
    for options in (
        DynamicsOptions(friction=Friction.off()),
        DynamicsOptions(payload_kg=4.0, friction=Friction.smooth(0.3)),
    ):
        compiled = machine.forward_dynamics(q, qd, torque, options)
        a, b = machine.inertia_and_bias(q, qd, options)
        solved = np.linalg.solve(a, (torque - b)[..., None])[..., 0]
        scale = np.abs(solved).max(axis=1, keepdims=True)
        assert (np.abs(compiled - solved) <= 1e-10 * scale).all()


def test_sign_rule_friction_is_refused(machine):
    q = random_states(machine, 2, seed=1)
    with pytest.raises(ValueError, match="sign rule"):
        machine.forward_dynamics(q, np.zeros_like(q), np.zeros_like(q), DynamicsOptions())
    with pytest.raises(ValueError, match="sample 0: input M1 of torque is nan"):
        machine.forward_dynamics(
            q, np.zeros_like(q), np.full_like(q, np.nan), DynamicsOptions(friction=Friction.smooth())
        )


def _free_motion(machine, q0, qd0, duration_s, gravity_compensated: bool):
    """Integrate with no friction and no control (or only the torque that cancels gravity)."""
    options = DynamicsOptions(payload_kg=10.0, friction=Friction.off())

    def rhs(_t, y):
        q, qd = y[:6][None, :], y[6:][None, :]
        torque = machine.bias_torques(q, np.zeros_like(q), options, check=False) if gravity_compensated else 0.0
        qdd = machine.forward_dynamics(q, qd, np.zeros((1, 6)) + torque, options, check=False)[0]
        return np.concatenate([y[6:], qdd])

    t = np.linspace(0.0, duration_s, 41)
    solution = solve_ivp(
        rhs, (0.0, duration_s), np.concatenate([q0, qd0]), method="DOP853", t_eval=t, rtol=1e-11, atol=1e-12
    )
    assert solution.success
    q, qd = solution.y[:6].T, solution.y[6:].T
    qdd = np.array([rhs(0.0, y)[6:] for y in solution.y.T])
    return q, qd, qdd


def test_energy_is_conserved_in_free_motion(machine):
    q0 = machine.random_states(1, seed=5)[0]
    qd0 = np.array([0.02, -0.03, 0.025, 0.6, -0.4, 0.9])
    # gravity cancelled by the motors (the torque that holds the machine at rest): kinetic energy only
    q, qd, qdd = _free_motion(machine, q0, qd0, 2.0, gravity_compensated=True)
    kinetic, _ = energy_and_rate(machine, q, qd, qdd, 10.0, gravity=False)
    assert np.ptp(kinetic) <= 1e-8 * kinetic[0]
    assert np.ptp(q[:, 5]) > 0.5  # it really moved
    # under gravity, unpowered: kinetic plus potential energy
    q, qd, qdd = _free_motion(machine, q0, qd0, 0.25, gravity_compensated=False)
    energy, _ = energy_and_rate(machine, q, qd, qdd, 10.0)
    kinetic0, _ = energy_and_rate(machine, q[:1], qd[:1], qdd[:1], 10.0, gravity=False)
    assert np.ptp(energy) <= 1e-8 * max(kinetic0[0], np.ptp(energy_and_rate(machine, q, 0 * qd, qdd, 10.0)[0]))
    assert np.linalg.norm(q[-1, :3] - q[0, :3]) > 1e-3  # it fell
