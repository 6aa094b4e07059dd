"""Inverse dynamics down to the six motor torques, in the paper's order (eqs. 1-16).

The derivation follows Mianowski, Nazarczuk and Slomkowski (1992), section 3:

1. every body's inertia wrench, gravity included (eqs. 1-3);
2. Newton-Euler backwards along the wrist, the payload as f_{n+1}, n_{n+1}
   (eqs. 4-6), giving the wrist joint moments M4..M6;
3. the reaction f_P at the spherical joint P from the three passive joints
   beta, alpha, psi, the actuator triangle taken as one link "12" with all its
   inertia (eqs. 7-8);
4. the planar actuator loop cut at the joint of rods 7 and 8: the in-plane
   force f_8' from the passive pivots A and B (eqs. 9-12), then the axial
   forces of actuators 2 and 3;
5. the column moment M1 = n1 . z0 from the whole machine, then the lever
   mechanism's kinetostatics giving actuator 1's force;
6. motor torques of the ball-screw drives (eq. 13) and of the wrist drive
   through the coupling matrix (eqs. 15-16), with the friction rule (eq. 14).

The paper's f_P: eqs. (9)-(10) and the text ("upon link 12 in P force -f_P is
acting") make f_P the force that the triangle (rod 8) exerts on the
outrigger; eq. (7) is written with the opposite sign. Here f_P is the force
on the outrigger, and eq. (7) reads f_3 = F_3 + f_4 - f_P.

**Exact versus the paper.** The exact form adds two terms the paper's eqs.
(13) and (15) drop: the rotor's carrier acceleration J (axis . omega_dot_carrier)
in the motor torque, and the rod's own axial inertia and weight in the screw
force (the paper's Q is the axial force at the rod tip alone). Everything
else (every body's inertia, the rotors' gyroscopic moments on their
carriers) is in both forms. ``form="paper"`` builds the paper's special case.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from servosizer.model import Model
from servosizer.model.names import DRIVE_PARAMETER_NAMES, FRICTION_PARAMETER_NAMES

from ..chain import Chain
from .body_tree import BODY_TREE, RIGID_BODIES
from .direct import DirectKinematics, derive_direct
from .motion import Motion, derive_motion


def _cross(u: sp.Matrix, v: sp.Matrix) -> sp.Matrix:
    return u.cross(v)


def _inverse3(chain: Chain, name: str, m: sp.Matrix) -> sp.Matrix:
    """Inverse of a 3x3 matrix by its adjugate, as named intermediates."""
    adj = chain.let_matrix(f"{name}_adj", m.adjugate())
    det = chain.let(f"{name}_det", (m.row(0) * adj.col(0))[0])
    return adj / det


def _body_frame_rates(dk: DirectKinematics, motion: Motion) -> dict[str, tuple[sp.Matrix, sp.Matrix]]:
    """Angular velocity and acceleration of the rigid bodies in their own axes, joint by joint.

    w_child = R_rel^T w_parent + rate e and w_dot_child = R_rel^T w_dot_parent + acc e +
    (R_rel^T w_parent) x (rate e): an elementary rotation per joint instead of a full R^T w.
    """
    chain = dk.chain
    out: dict[str, tuple[sp.Matrix, sp.Matrix]] = {}
    zero = sp.zeros(3, 1)
    for name in RIGID_BODIES:
        link = BODY_TREE[name]
        parent, joint = link.parent, link.joint
        w_p, wd_p = out[parent] if parent else (zero, zero)
        if joint is None:
            out[name] = (w_p, wd_p)
            continue
        c, s = dk.cos_sin[joint]
        turn = link.elementary_rotation(c, s).T
        e = link.unit_axis()
        carried = chain.let_matrix(f"wbp_{name}", turn * w_p)
        rate, acc = motion.rates[joint], motion.accelerations[joint]
        w = chain.let_matrix(f"wb_{name}", carried + rate * e)
        wd = chain.let_matrix(f"wdb_{name}", turn * wd_p + acc * e + _cross(carried, rate * e))
        out[name] = (w, wd)
    return out


@dataclass
class Wrench:
    """An inertia wrench: force, and moment about the centre of mass (eqs. 1-2)."""

    force: sp.Matrix
    moment: sp.Matrix
    point: sp.Matrix

    def moment_about(self, origin: sp.Matrix) -> sp.Matrix:
        return self.moment + _cross(self.point - origin, self.force)


@dataclass
class Dynamics:
    chain: Chain
    kinematics: DirectKinematics
    drive: sp.Matrix
    switches: sp.Matrix
    outputs: dict[str, sp.Expr]
    motor_torques: list[sp.Expr]


def derive_dynamics(model: Model, form: str = "exact", parametric: bool = False) -> Dynamics:
    """Motor torques and joint loads from (q, qd, qdd) and the runtime drive parameters, section by
    section of the paper (each step one method of :class:`_Derivation`, in program order)."""
    if form not in ("exact", "paper"):
        raise ValueError(f"form must be 'exact' or 'paper', got {form!r}")
    derivation = _Derivation(model, form == "exact", parametric)
    derivation.body_wrenches()
    derivation.drive_rotors()
    derivation.wrist()
    derivation.reaction_at_p()
    derivation.planar_loop()
    derivation.column_and_lever()
    derivation.screw_forces()
    derivation.friction()
    return derivation.result()


class _Derivation:
    """The inverse dynamics as it is derived, from the bodies' inertia wrenches inwards: each step
    names its intermediates in the chain and keeps what the later steps use (named as the paper does)."""

    def __init__(self, model: Model, exact: bool, parametric: bool) -> None:
        self.exact = exact
        self.dk = dk = derive_direct(model, parametric)
        self.chain = chain = dk.chain
        self.spec = model.spec
        self.drive = chain.inputs_vector(DRIVE_PARAMETER_NAMES)
        self.switches = chain.inputs_vector(FRICTION_PARAMETER_NAMES)
        self.p = dict(zip(DRIVE_PARAMETER_NAMES + FRICTION_PARAMETER_NAMES, [*self.drive, *self.switches], strict=True))
        self.g = chain.parameter_vector("g", self.spec.environment.gravity_m_s2)
        self.qd, self.qdd = dk.qd, dk.qdd
        self.B = dk.bodies

    # -- eqs. (1)-(3): inertia wrenches, gravity entering as an acceleration --------------
    def body_wrenches(self) -> None:
        kinematic_motion = derive_motion(self.dk)
        self.motion = kinematic_motion.bodies
        self.body_rates = _body_frame_rates(self.dk, kinematic_motion)
        W = {name: self._rigid(name) for name in ("column", "yoke", "outrigger", "carrier", "link4", "link5", "link6")}
        W["cylinder1"], W["rod1"] = self._axisymmetric("cylinder1", "cylinder", 0), self._axisymmetric("rod1", "rod", 0)
        for n in ("2", "3"):
            W[f"cylinder{n}"] = self._axisymmetric(f"cylinder{n}", "cylinder", 2)
            W[f"rod{n}"] = self._axisymmetric(f"rod{n}", "rod", 2)
        p = self.p
        payload_inertia = p["payload_kg"] * sp.diag(
            p["payload_Ixx_per_kg"], p["payload_Iyy_per_kg"], p["payload_Izz_per_kg"]
        )
        W["payload"] = self._wrench("payload", p["payload_kg"], payload_inertia)
        self.W = W

    def _wrench(self, name: str, mass: sp.Expr, inertia_local: sp.Matrix) -> Wrench:
        chain, body = self.chain, self.B[name]
        force = chain.let_matrix(f"F_{name}", mass * (self.motion[name].a_com - self.g))
        # I omega_dot + omega x I omega in body axes, then turned to world axes: R N_b.
        w_b, wd_b = self.body_rates[name]
        moment_b = inertia_local * wd_b + _cross(w_b, inertia_local * w_b)
        moment = chain.let_matrix(f"N_{name}", body.rotation * moment_b)
        return Wrench(force, moment, body.com)

    def _rigid(self, name: str) -> Wrench:
        chain, body = self.chain, getattr(self.spec.bodies, name)
        xx, yy, zz = (
            chain.parameter(f"I_{name}_{a}", v) for a, v in zip(("xx", "yy", "zz"), body.inertia_kg_m2, strict=True)
        )
        xy, xz, yz = (
            chain.parameter(f"I_{name}_{a}", v)
            for a, v in zip(("xy", "xz", "yz"), body.inertia_products_kg_m2, strict=True)
        )
        inertia = sp.Matrix([[xx, -xy, -xz], [-xy, yy, -yz], [-xz, -yz, zz]])
        return self._wrench(name, chain.parameter(f"m_{name}", body.mass_kg), inertia)

    def _axisymmetric(self, name: str, which: str, axis: int) -> Wrench:
        # I = I_t 1 + (I_a - I_t) a a^T in world axes: I w' + w x I w with no change of frame.
        chain, motion = self.chain, self.motion
        body = getattr(self.spec.actuators, which)
        transverse = chain.parameter(f"I_{which}_transverse", body.inertia_transverse_kg_m2)
        excess = chain.parameter(f"I_{which}_excess", body.inertia_axial_kg_m2 - body.inertia_transverse_kg_m2)
        a = self.B[name].rotation[:, axis]
        omega, omegad = motion[name].omega, motion[name].omegad
        spin = chain.let(f"spin_{name}", a.dot(omega))
        spin_rate = chain.let(f"spinrate_{name}", a.dot(omegad))
        moment = transverse * omegad + excess * spin_rate * a + excess * spin * omega.cross(a)
        mass = chain.parameter(f"m_{which}", body.mass_kg)
        force = chain.let_matrix(f"F_{name}", mass * (motion[name].a_com - self.g))
        return Wrench(force, chain.let_matrix(f"N_{name}", moment), self.B[name].com)

    # -- drives: motor angles, rotor wrenches --------------------------------------------
    def drive_rotors(self) -> None:
        chain, p, qd, qdd, B, motion = self.chain, self.p, self.qd, self.qdd, self.B, self.motion
        lead = [p[f"lead{i}_m"] for i in (1, 2, 3)]
        self.k = k = [chain.let(f"k{i + 1}", lead[i] / (2 * sp.pi)) for i in range(3)]
        self.K = K = sp.Matrix(3, 3, [p[f"K{i}{j}"] for i in range(1, 4) for j in range(1, 4)])
        K_inv = _inverse3(chain, "Kinv", K)
        J = [p[f"J{i}_kg_m2"] for i in range(1, 7)]
        motor_speed = [chain.let(f"wm{i + 1}", qd[i] / k[i]) for i in range(3)]
        motor_accel = [chain.let(f"wdm{i + 1}", qdd[i] / k[i]) for i in range(3)]
        wrist_speed = chain.let_matrix("wm_wrist", K_inv * qd[3:, 0])
        wrist_accel = chain.let_matrix("wdm_wrist", K_inv * qdd[3:, 0])
        motor_speed += list(wrist_speed)
        motor_accel += list(wrist_accel)
        # Rotor i spins about its carrier's axis: the cylinders' pivot->tip line, the outrigger's +x.
        carriers = [
            ("cylinder1", 0),
            ("cylinder2", 2),
            ("cylinder3", 2),
            ("outrigger", 0),
            ("outrigger", 0),
            ("outrigger", 0),
        ]
        rotor_axial = []  # J (theta_m_ddot + axis . omega_dot_carrier): the torque the rotor's own inertia takes
        rotor_moment = []  # d/dt of the rotor's angular momentum: its whole wrench on the carrier
        for i, (carrier, column) in enumerate(carriers):
            axis = B[carrier].rotation[:, column]
            omega, omegad = motion[carrier].omega, motion[carrier].omegad
            spin = chain.let(f"rotor{i + 1}_spin", axis.dot(omega) + motor_speed[i])
            axial_accel = chain.let(f"rotor{i + 1}_acc", axis.dot(omegad) + motor_accel[i])
            rotor_axial.append(chain.let(f"rotor{i + 1}_axial", J[i] * (axial_accel if self.exact else motor_accel[i])))
            rotor_moment.append(
                chain.let_matrix(f"rotor{i + 1}_dH", J[i] * (axial_accel * axis + spin * _cross(omega, axis)))
            )
        self.motor_speed, self.motor_accel = motor_speed, motor_accel
        self.rotor_axial, self.rotor_moment = rotor_axial, rotor_moment

    def _moment_sum(self, names: list[str], rotors: list[int], origin: sp.Matrix) -> sp.Matrix:
        total = sp.zeros(3, 1)
        for name in names:
            total += self.W[name].moment_about(origin)
        for i in rotors:
            total += self.rotor_moment[i]
        return total

    # -- eqs. (4)-(6): the wrist, from the payload inwards --------------------------------
    def wrist(self) -> None:
        chain, B, W = self.chain, self.B, self.W
        self.Wc = Wc = B["link4"].origin
        tcp = B["payload"].origin
        f7 = W["payload"].force
        n7 = W["payload"].moment  # about the TCP (the payload's centre of mass)
        f6 = chain.let_matrix("f6", W["link6"].force + f7)
        n6 = chain.let_matrix("n6", W["link6"].moment_about(Wc) + n7 + _cross(tcp - Wc, f7))
        f5 = chain.let_matrix("f5", W["link5"].force + f6)
        n5 = chain.let_matrix("n5", W["link5"].moment_about(Wc) + n6)
        self.f4 = chain.let_matrix("f4", W["link4"].force + f5)
        self.n4 = n4 = chain.let_matrix("n4", W["link4"].moment_about(Wc) + n5)
        R_O, R_4, R_5 = B["outrigger"].rotation, B["link4"].rotation, B["link5"].rotation
        self.M4 = chain.let("M4_joint", R_O[:, 0].dot(n4))
        self.M5 = chain.let("M5_joint", R_4[:, 1].dot(n5))
        self.M6 = chain.let("M6_joint", R_5[:, 0].dot(n6))

    # -- eqs. (7)-(8): f_P from the passive joints alpha, beta, psi ----------------------
    def reaction_at_p(self) -> None:
        chain, B, W, Wc = self.chain, self.B, self.W, self.Wc
        self.D = D = B["outrigger"].origin
        self.A = A = B["carrier"].origin
        self.P = P = B["rod2"].origin
        y_Y = B["yoke"].rotation[:, 1]
        self.z_C = z_C = sp.Matrix([0, 0, 1])
        y_C = B["column"].rotation[:, 1]
        # n3 = n3_0 - (P - D) x f_P: moment about D on the outrigger from the yoke (wrist rotors' gyros in N3).
        n3_0 = chain.let_matrix(
            "n3_0", self._moment_sum(["outrigger"], [3, 4, 5], D) + self.n4 + _cross(Wc - D, self.f4)
        )
        # n2 = N2 + n3 + (c2 - D) x F2 (the yoke's origin is D, so f3 has no arm).
        self.n2_0 = n2_0 = chain.let_matrix("n2_0", W["yoke"].moment_about(D) + n3_0)
        # Link 12 (carrier, both cylinders, both rods, their rotors) about A: n12 = n12_0 + (P - A) x f_P,
        # assembled from the two actuators' own sums (S_A about A, S_B about B) and the carrier.
        self.Bp = Bp = B["cylinder3"].origin
        self.S_A = S_A = chain.let_matrix("S_A", self._moment_sum(["cylinder2", "rod2"], [1], A))
        self.S_B = S_B = chain.let_matrix("S_B", self._moment_sum(["cylinder3", "rod3"], [2], Bp))
        self.F_act7 = chain.let_matrix("F_act7", W["cylinder2"].force + W["rod2"].force)
        self.F_act8 = F_act8 = chain.let_matrix("F_act8", W["cylinder3"].force + W["rod3"].force)
        self.n12_0 = n12_0 = chain.let_matrix(
            "n12_0", W["carrier"].moment_about(A) + S_A + S_B + _cross(Bp - A, F_act8)
        )
        # axis . (r x f) = (axis x r) . f: three linear equations M_alpha = M_beta = M_psi = 0.
        rows = sp.Matrix.vstack(
            (-_cross(-y_Y, P - D)).T,
            (-_cross(z_C, P - D)).T,
            _cross(y_C, P - A).T,
        )
        rhs = -sp.Matrix([(-y_Y).dot(n3_0), z_C.dot(n2_0), y_C.dot(n12_0)])
        self.fP = chain.let_matrix("fP", _inverse3(chain, "fP_rows", chain.let_matrix("fP_A", rows)) * rhs)

    # -- eqs. (9)-(12): the planar loop cut at the joint of rods 7 and 8 ------------------
    def planar_loop(self) -> None:
        chain, B, A, P, Bp, fP = self.chain, self.B, self.A, self.P, self.Bp, self.fP
        x_T = B["carrier"].rotation[:, 0]
        y_T, z_T = B["carrier"].rotation[:, 1], B["carrier"].rotation[:, 2]
        # Actuator 7 about A: x_T . (S_A + (P - A) x f8) = 0.
        # Actuator 8 about B: x_T . (S_B - (P - B) x (f8 - fP)) = 0.
        a_row = _cross(x_T, P - A)
        b_row = _cross(x_T, P - Bp)
        # f8' = u y_T + v z_T (in the triangle's plane; its normal part is hyperstatic and irrelevant).
        m11, m12 = chain.let("loop_m11", a_row.dot(y_T)), chain.let("loop_m12", a_row.dot(z_T))
        m21, m22 = chain.let("loop_m21", -b_row.dot(y_T)), chain.let("loop_m22", -b_row.dot(z_T))
        r1 = chain.let("loop_r1", -x_T.dot(self.S_A))
        r2 = chain.let("loop_r2", -x_T.dot(self.S_B) - b_row.dot(fP))
        det = chain.let("loop_det", m11 * m22 - m12 * m21)
        u = chain.let("loop_u", (r1 * m22 - m12 * r2) / det)
        v = chain.let("loop_v", (m11 * r2 - m21 * r1) / det)
        self.f8 = f8 = chain.let_matrix("f78", u * y_T + v * z_T)
        self.x7 = x7 = B["cylinder2"].rotation[:, 2]
        self.x8 = x8 = B["cylinder3"].rotation[:, 2]
        # Axial load at each rod tip, positive when it pushes the rod in (the paper's Q is its negative).
        self.q_tip2 = chain.let("Qtip2", f8.dot(x7))
        self.q_tip3 = chain.let("Qtip3", (fP - f8).dot(x8))

    # -- the column moment M1 = n1 . z0 and the lever mechanism ----------------------------
    def column_and_lever(self) -> None:
        chain, B, W, fP, A, D, P, z_C = self.chain, self.B, self.W, self.fP, self.A, self.D, self.P, self.z_C
        # n1 = N1 + c1 x F1 + (n2 + D x f2) + (n12 + A x f12): the column with its two children, the
        # yoke at D and link 12 at A, whose joint loads are now known (moments about the world origin).
        f3 = chain.let_matrix("f3", W["outrigger"].force + self.f4 - fP)  # eq. (7), f_P on the outrigger
        f2 = chain.let_matrix("f2", W["yoke"].force + f3)
        n2 = self.n2_0 - _cross(P - D, fP)
        f12 = chain.let_matrix("f12", W["carrier"].force + self.F_act7 + self.F_act8 + fP)
        n12 = self.n12_0 + _cross(P - A, fP)
        n1 = W["column"].moment_about(sp.zeros(3, 1)) + n2 + _cross(D, f2) + n12 + _cross(A, f12)
        self.M_column = M_column = chain.let("M_column", z_C.dot(n1))
        E = B["cylinder1"].origin
        L = B["rod1"].origin
        S_E = chain.let("S_E", z_C.dot(self._moment_sum(["cylinder1", "rod1"], [0], E)))
        # f: force of rod 1 on the column at L (horizontal).  Column: z . (L x f) = M_column.
        # Actuator 1 about the vertical through E: z . ((L - E) x (-f)) = S_E.
        EL = L - E
        l11, l12 = -L[1], L[0]
        l21, l22 = EL[1], -EL[0]
        det_l = chain.let("lever_det", l11 * l22 - l12 * l21)
        self.fL_x = fL_x = chain.let("fL_x", (M_column * l22 - l12 * S_E) / det_l)
        self.fL_y = fL_y = chain.let("fL_y", (l11 * S_E - l21 * M_column) / det_l)
        self.x1 = x1 = B["cylinder1"].rotation[:, 0]
        self.q_tip1 = chain.let("Qtip1", fL_x * x1[0] + fL_y * x1[1])

    # -- eq. (13): screw forces and ball-screw motor torques -------------------------------
    def screw_forces(self) -> None:
        self.q_tip = q_tip = [self.q_tip1, self.q_tip2, self.q_tip3]
        rod_axis = [self.x1, self.x7, self.x8]
        self.screw_force = []
        for i in range(3):
            rod_inertia = self.W[f"rod{i + 1}"].force.dot(rod_axis[i])  # m (a_c - g) . x
            self.screw_force.append(self.chain.let(f"Q{i + 1}", q_tip[i] + rod_inertia if self.exact else q_tip[i]))

    # -- eq. (14): friction, with the band at rest; a smooth option for gradients ---------
    def friction(self) -> None:
        chain, p = self.chain, self.p
        on = p["friction_on"]
        scale = p["friction_speed_scale_rad_s"]
        smooth = sp.Piecewise((1, sp.Gt(scale, 0)), (0, True))
        self.friction_torque, self.band = [], []
        for i in range(6):
            Mt0 = p[f"Mt0_{i + 1}_nm"]
            w, wd = self.motor_speed[i], self.motor_accel[i]
            at_rest = sp.Piecewise((1, sp.Eq(w, 0)), (0, True))
            sign_rule = sp.sign(w) + at_rest * sp.sign(wd)
            # w / sqrt(w^2 + scale^2): a smooth sign with the stated velocity scale (no libm call).
            smooth_rule = w / sp.sqrt(w**2 + (scale + 1 - smooth) ** 2)
            self.friction_torque.append(
                chain.let(f"Mt{i + 1}", on * Mt0 * (smooth * smooth_rule + (1 - smooth) * sign_rule))
            )
            both_zero = at_rest * sp.Piecewise((1, sp.Eq(wd, 0)), (0, True))
            self.band.append(chain.let(f"band{i + 1}", on * Mt0 * (1 - smooth) * both_zero))

    # -- eqs. (15)-(16): the wrist drive through K ---------------------------------------
    def result(self) -> Dynamics:
        chain, k, friction = self.chain, self.k, self.friction_torque
        joint_moments = sp.Matrix([self.M4, self.M5, self.M6])
        wrist_load = self.K.T * joint_moments
        rotor_axial, screw_force = self.rotor_axial, self.screw_force
        torques = [chain.let(f"M{i + 1}", rotor_axial[i] + k[i] * screw_force[i] + friction[i]) for i in range(3)]
        torques += [chain.let(f"M{i + 4}", rotor_axial[i + 3] + wrist_load[i] + friction[i + 3]) for i in range(3)]
        return Dynamics(chain, self.dk, self.drive, self.switches, self._outputs(torques), torques)

    def _outputs(self, torques: list[sp.Expr]) -> dict[str, sp.Expr]:
        """The compiled functions' outputs by name."""
        outputs: dict[str, sp.Expr] = {f"M{i + 1}": torques[i] for i in range(6)}
        outputs.update({f"band{i + 1}": self.band[i] for i in range(6)})
        outputs.update({f"w{i + 1}": self.motor_speed[i] for i in range(6)})
        outputs.update({f"wd{i + 1}": self.motor_accel[i] for i in range(6)})
        outputs.update({f"Q{i + 1}": self.screw_force[i] for i in range(3)})
        outputs.update({"Q4": self.M4, "Q5": self.M5, "Q6": self.M6})
        outputs.update({f"Qtip{i + 1}": self.q_tip[i] for i in range(3)})
        outputs["M_column"] = self.M_column
        outputs.update({f"fP_{a}": self.fP[j] for j, a in enumerate("xyz")})
        outputs.update({"fL_x": self.fL_x, "fL_y": self.fL_y})
        outputs.update({f"f78_{a}": self.f8[j] for j, a in enumerate("xyz")})
        outputs.update({f"Mt{i + 1}": self.friction_torque[i] for i in range(6)})
        return outputs
