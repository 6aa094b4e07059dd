"""Names shared by the build step and the runtime: coordinates, bodies, drive parameters.

The generated code's inputs and outputs are named with these; the manifest records them.
"""

#: Actuated coordinates, in order: the three actuator lengths (m) and the wrist angles (rad).
Q_NAMES = ("s1", "s2", "s3", "th4", "th5", "th6")
#: The serial joints of the arm and wrist (rad).
JOINT_NAMES = ("theta1", "beta", "alpha", "th4", "th5", "th6")
#: Passive joints of the loops (rad).
PASSIVE_NAMES = ("theta1", "beta", "alpha", "psi", "phi1", "phi2", "phi3")
#: TCP pose columns: position (m) and rotation, row-major, world axes.
POSE_NAMES = ("tcp_x", "tcp_y", "tcp_z", "r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33")
#: Every rigid body. rod2 and rod3 are the paper's rods 7 and 8.
BODY_NAMES = (
    "column",
    "yoke",
    "outrigger",
    "carrier",
    "cylinder1",
    "rod1",
    "cylinder2",
    "rod2",
    "cylinder3",
    "rod3",
    "link4",
    "link5",
    "link6",
    "payload",
)
#: The generated dynamics' "drive" input block (runtime parameters, SI).
DRIVE_PARAMETER_NAMES = (
    "payload_kg",
    "payload_Ixx_per_kg",
    "payload_Iyy_per_kg",
    "payload_Izz_per_kg",
    "lead1_m",
    "lead2_m",
    "lead3_m",
    *(f"K{i}{j}" for i in range(1, 4) for j in range(1, 4)),
    *(f"J{i}_kg_m2" for i in range(1, 7)),
    *(f"Mt0_{i}_nm" for i in range(1, 7)),
)
#: The generated dynamics' "friction" input block: on/off and the smooth rule's speed scale.
FRICTION_PARAMETER_NAMES = ("friction_on", "friction_speed_scale_rad_s")
