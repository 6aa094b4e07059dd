"""Separate code for the tests: mass properties and energies from body velocities (no formula of the
generated dynamics)."""

from __future__ import annotations

import numpy as np

from servosizer.runtime import DriveParameters, Machine


def mass_properties(machine: Machine, payload_kg: float) -> dict[str, tuple[float, np.ndarray]]:
    """Each body's mass and inertia about its centre of mass in body axes, read from the model."""
    spec = machine.model.spec
    out = {}
    for name in ("column", "yoke", "outrigger", "carrier", "link4", "link5", "link6"):
        body = getattr(spec.bodies, name)
        xx, yy, zz = body.inertia_kg_m2
        xy, xz, yz = body.inertia_products_kg_m2
        out[name] = (body.mass_kg, np.array([[xx, -xy, -xz], [-xy, yy, -yz], [-xz, -yz, zz]]))
    for i in ("1", "2", "3"):
        axis = 0 if i == "1" else 2
        for part, body in (("cylinder", spec.actuators.cylinder), ("rod", spec.actuators.rod)):
            inertia = np.full(3, body.inertia_transverse_kg_m2)
            inertia[axis] = body.inertia_axial_kg_m2
            out[f"{part}{i}"] = (body.mass_kg, np.diag(inertia))
    per_kg = np.array(spec.payload.inertia_kg_m2) / spec.payload.mass_kg
    out["payload"] = (payload_kg, np.diag(per_kg * payload_kg))
    return out


#: Each rotor's carrier and the column of the carrier's rotation that is its spin axis.
ROTORS = (("cylinder1", 0), ("cylinder2", 2), ("cylinder3", 2), ("outrigger", 0), ("outrigger", 0), ("outrigger", 0))


def energy_and_rate(
    machine: Machine, q, qd, qdd, payload_kg: float, drive: DriveParameters | None = None, gravity: bool = True
) -> tuple[np.ndarray, np.ndarray]:
    """Kinetic + potential energy (J) and its exact time derivative (W), from the body motion."""
    poses = machine.body_poses(q, check=False)
    motion = machine.body_motion(q, qd, qdd, check=False)
    drive = drive or DriveParameters.from_model(machine.model)
    wm, wdm = drive.motor_rates(qd), drive.motor_rates(qdd)
    g = np.array(machine.model.spec.environment.gravity_m_s2) * (1.0 if gravity else 0.0)
    energy = np.zeros(q.shape[0])
    rate = np.zeros(q.shape[0])
    for name, (mass, inertia_body) in mass_properties(machine, payload_kg).items():
        R = poses.rotation(f"{name}.")
        inertia = np.einsum("nij,jk,nlk->nil", R, inertia_body, R)
        v, a = motion.vector(f"{name}.vc_"), motion.vector(f"{name}.ac_")
        w, wd = motion.vector(f"{name}.omega_"), motion.vector(f"{name}.omegad_")
        c = poses.vector(f"{name}.com_")
        iw = np.einsum("nij,nj->ni", inertia, w)
        energy += 0.5 * mass * np.sum(v * v, axis=1) + 0.5 * np.sum(w * iw, axis=1) - mass * c @ g
        rate += mass * np.sum(v * a, axis=1) + np.sum(w * np.einsum("nij,nj->ni", inertia, wd), axis=1) - mass * v @ g
    for i, (carrier, column) in enumerate(ROTORS):
        axis = poses.rotation(f"{carrier}.")[:, :, column]
        spin = np.sum(axis * motion.vector(f"{carrier}.omega_"), axis=1) + wm[:, i]
        spin_rate = np.sum(axis * motion.vector(f"{carrier}.omegad_"), axis=1) + wdm[:, i]
        rotor_inertia = drive.shaft_inertia_kg_m2[i]
        energy += 0.5 * rotor_inertia * spin**2
        rate += rotor_inertia * spin * spin_rate
    return energy, rate
