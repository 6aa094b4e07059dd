"""The model file: schema, loading, validation and the model hash.

A model is a TOML file (the default one ships as ``data/reference.toml``).
Loading it validates every field; a malformed model raises
:class:`ModelError` naming the file, the field and the reason.
"""

from __future__ import annotations

import hashlib
import json
import math
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import Field, field_validator, model_validator

from ..io.errors import InputError
from ..io.toml_input import StrictModel, parse_toml, read_text, validate
from .names import COORDINATES

Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]
Range = Annotated[list[float], Field(min_length=2, max_length=2)]
Triple = Annotated[list[float], Field(min_length=3, max_length=3)]

#: Fields that are runtime inputs of the generated code: they do not enter the model hash.
RUNTIME_SECTIONS = ("meta", "drives", "payload", "ranges", "singularity")


class ModelError(InputError):
    """A model file that cannot be used, with the field and the reason."""


def _finite(values: list[float]) -> list[float]:
    for value in values:
        if not math.isfinite(value):
            raise ValueError(f"must be finite, got {value}")
    return values


def check_inertia(diagonal: list[float], products: list[float]) -> None:
    """Refuse an inertia tensor that is not positive definite or breaks the triangle inequality."""
    xx, yy, zz = diagonal
    xy, xz, yz = products
    tensor = np.array([[xx, -xy, -xz], [-xy, yy, -yz], [-xz, -yz, zz]])
    principal = np.linalg.eigvalsh(tensor)
    if principal[0] <= 0.0:
        raise ValueError(f"inertia is not positive definite (principal moments {principal.tolist()})")
    tolerance = 1e-12 * principal.sum()
    a, b, c = principal
    if a + b < c - tolerance:
        raise ValueError(
            f"inertia breaks the triangle inequality: principal moments {principal.tolist()} have I1 + I2 < I3"
        )


class Meta(StrictModel):
    name: str = Field(pattern=r"^[A-Za-z][A-Za-z0-9_]*$")
    description: str = ""


class Environment(StrictModel):
    gravity_m_s2: Vec3

    _finite = field_validator("gravity_m_s2")(_finite)


class Points(StrictModel):
    E_world_m: Vec3
    L_column_m: Vec3
    D_column_m: Vec3
    A_column_m: Vec3
    B_column_m: Vec3
    P_outrigger_m: Vec3
    W_outrigger_m: Vec3
    TCP_flange_m: Vec3

    @field_validator("*")
    @classmethod
    def _all_finite(cls, value: list[float]) -> list[float]:
        return _finite(value)


class RigidBody(StrictModel):
    mass_kg: float = Field(gt=0.0)
    com_m: Vec3
    inertia_kg_m2: Triple
    inertia_products_kg_m2: Triple = Field(default_factory=lambda: [0.0, 0.0, 0.0])

    @model_validator(mode="after")
    def _inertia(self) -> RigidBody:
        _finite(self.com_m)
        _finite(self.inertia_kg_m2 + self.inertia_products_kg_m2)
        check_inertia(self.inertia_kg_m2, self.inertia_products_kg_m2)
        return self


class Bodies(StrictModel):
    column: RigidBody
    yoke: RigidBody
    outrigger: RigidBody
    carrier: RigidBody
    link4: RigidBody
    link5: RigidBody
    link6: RigidBody


class AxisymmetricBody(StrictModel):
    mass_kg: float = Field(gt=0.0)
    inertia_axial_kg_m2: float = Field(gt=0.0)
    inertia_transverse_kg_m2: float = Field(gt=0.0)

    @model_validator(mode="after")
    def _inertia(self) -> AxisymmetricBody:
        t, a = self.inertia_transverse_kg_m2, self.inertia_axial_kg_m2
        check_inertia([a, t, t], [0.0, 0.0, 0.0])
        return self


class Cylinder(AxisymmetricBody):
    com_from_pivot_m: float = Field(ge=0.0)


class Rod(AxisymmetricBody):
    com_behind_tip_m: float = Field(ge=0.0)


class Actuators(StrictModel):
    cylinder: Cylinder
    rod: Rod


class Payload(StrictModel):
    mass_kg: float = Field(gt=0.0)
    inertia_kg_m2: Triple

    @model_validator(mode="after")
    def _inertia(self) -> Payload:
        check_inertia(self.inertia_kg_m2, [0.0, 0.0, 0.0])
        return self


NonNegative3 = Annotated[list[Annotated[float, Field(ge=0.0)]], Field(min_length=3, max_length=3)]


class _DriveInertia(StrictModel):
    rotor_inertia_kg_m2: NonNegative3
    transmission_inertia_kg_m2: NonNegative3 = Field(default_factory=lambda: [0.0, 0.0, 0.0])

    @model_validator(mode="after")
    def _split(self) -> _DriveInertia:
        pairs = zip(self.rotor_inertia_kg_m2, self.transmission_inertia_kg_m2, strict=True)
        for k, (total, transmission) in enumerate(pairs):
            if transmission > total:
                raise ValueError(
                    f"transmission_inertia_kg_m2[{k}] = {transmission} exceeds rotor_inertia_kg_m2[{k}] = {total}, "
                    "which includes it"
                )
        return self


Positive3 = Annotated[list[Annotated[float, Field(gt=0.0)]], Field(min_length=3, max_length=3)]
EndFixity = Literal["fixed-free", "supported-supported", "fixed-supported", "fixed-fixed"]


def _ordered_range(value: list[float]) -> list[float]:
    _finite(value)
    if value[0] > value[1]:
        raise ValueError(f"lower limit {value[0]} is above upper limit {value[1]}")
    return value


class ScrewDrives(_DriveInertia):
    lead_m: Positive3
    friction_torque_nm: NonNegative3
    # What fitting a catalog screw needs (sizing only; the compiled dynamics takes leads and inertias):
    screw_length_m: Positive3 | None = None  # the shaft, for its inertia
    free_length_m: Positive3 | None = None  # bearing to nut at the longest stroke
    end_fixity: EndFixity | None = None
    coupling_inertia_kg_m2: NonNegative3 = Field(default_factory=lambda: [0.0, 0.0, 0.0])
    lead_range_m: Range = Field(default_factory=lambda: [0.0, 1.0])
    nominal_diameter_range_m: Range = Field(default_factory=lambda: [0.0, 1.0])
    load_factor: float = Field(default=1.2, ge=1.0)  # fw of the life calculation
    static_safety_factor: float = Field(default=1.0, ge=1.0)  # C0a / peak |Q| required

    @field_validator("lead_range_m", "nominal_diameter_range_m")
    @classmethod
    def _range(cls, value: list[float]) -> list[float]:
        return _ordered_range(value)


class WristDrive(_DriveInertia):
    reduction: Annotated[list[Triple], Field(min_length=3, max_length=3)]
    friction_torque_nm: NonNegative3
    # What fitting a catalog gearhead as the first stage needs:
    first_stage_ratio: Annotated[list[Annotated[float, Field(gt=1.0)]], Field(min_length=3, max_length=3)] | None = (
        None  # the first stage's ratio inside `reduction`
    )
    first_stage_ratio_range: Range = Field(default_factory=lambda: [1.0, 1000.0])
    downstream_inertia_kg_m2: NonNegative3 = Field(default_factory=lambda: [0.0, 0.0, 0.0])

    @field_validator("first_stage_ratio_range")
    @classmethod
    def _range(cls, value: list[float]) -> list[float]:
        return _ordered_range(value)

    @field_validator("reduction")
    @classmethod
    def _invertible(cls, value: list[list[float]]) -> list[list[float]]:
        matrix = np.array(value)
        if not np.all(np.isfinite(matrix)):
            raise ValueError("must be finite")
        scale = float(np.abs(matrix).max())
        if scale == 0.0 or abs(np.linalg.det(matrix)) < 1e-12 * scale**3:
            raise ValueError("reduction matrix is singular: the motors cannot drive the wrist")
        return value


class Drives(StrictModel):
    screws: ScrewDrives
    wrist: WristDrive


class Ranges(StrictModel):
    theta1_deg: Range
    beta_deg: Range
    alpha_deg: Range
    s1_m: Range
    s2_m: Range
    s3_m: Range
    theta4_deg: Range
    theta5_deg: Range
    theta6_deg: Range

    @field_validator("*")
    @classmethod
    def _ordered(cls, value: list[float]) -> list[float]:
        _finite(value)
        if value[0] >= value[1]:
            raise ValueError(f"lower limit {value[0]} is not below upper limit {value[1]}")
        return value


class Branches(StrictModel):
    wrist_theta5_sign: int

    @field_validator("wrist_theta5_sign")
    @classmethod
    def _sign(cls, value: int) -> int:
        if value not in (-1, 1):
            raise ValueError("must be +1 (theta5 > 0) or -1 (theta5 < 0)")
        return value


class Singularity(StrictModel):
    condition_number_max: float = Field(gt=1.0)


class ModelSpec(StrictModel):
    """The validated content of a model file."""

    meta: Meta
    environment: Environment
    points: Points
    bodies: Bodies
    actuators: Actuators
    payload: Payload
    drives: Drives
    ranges: Ranges
    branches: Branches
    singularity: Singularity


class Model:
    """A validated model with its geometry checked for assembly at the home pose."""

    def __init__(self, spec: ModelSpec, source: str) -> None:
        self.spec = spec
        self.source = source
        check_geometry(spec, source)

    @property
    def name(self) -> str:
        return self.spec.meta.name

    @property
    def hash(self) -> str:
        """SHA-256 of the parts of the model that are baked into generated code."""
        return model_hash(self.spec)

    def limits(self) -> dict[str, tuple[float, float]]:
        """Coordinate limits in SI units (rad, m), keyed by coordinate name."""
        return limits_si(self.spec.ranges)


def limits_si(ranges: Ranges) -> dict[str, tuple[float, float]]:
    """Coordinate limits in SI units (rad, m), keyed by coordinate name (``names.COORDINATES``)."""
    values = ranges.model_dump()
    out: dict[str, tuple[float, float]] = {}
    for name, coordinate in COORDINATES.items():
        lo, hi = values[coordinate.range_field]
        scale = math.pi / 180.0 if coordinate.range_field.endswith("_deg") else 1.0
        out[name] = (lo * scale, hi * scale)
    return out


def model_hash(spec: ModelSpec) -> str:
    """Hash of the baked-in part of a model: canonical JSON, runtime sections left out."""
    data = spec.model_dump()
    for key in RUNTIME_SECTIONS:
        data.pop(key)
    text = json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode()).hexdigest()


def parse_model(data: dict[str, Any], source: str = "<model>") -> Model:
    """Validate a model given as a nested dict (as read from TOML)."""
    return Model(validate(ModelSpec, data, source, "model", ModelError), source)


def load_model(path: str | Path | None = None) -> Model:
    """Load and validate a model file; ``None`` loads the shipped reference model."""
    if path is None:
        text = resources.files("servosizer.data").joinpath("reference.toml").read_text()
        source = "reference.toml (shipped)"
    else:
        source = str(path)
        text = read_text(path, ModelError, "model file")
    return parse_model(parse_toml(text, source, ModelError), source)


def _rz(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def check_geometry(spec: ModelSpec, source: str) -> None:
    """Refuse geometry that does not fit the architecture or cannot be assembled at home."""
    p = spec.points
    e, lever = np.array(p.E_world_m), np.array(p.L_column_m)
    a, b, d = np.array(p.A_column_m), np.array(p.B_column_m), np.array(p.D_column_m)
    p_o, w_o = np.array(p.P_outrigger_m), np.array(p.W_outrigger_m)
    scale = max(1.0, float(np.abs(np.concatenate([e, lever, a, b, d, p_o, w_o])).max()))
    tol = 1e-9 * scale

    def fail(field: str, reason: str) -> None:
        raise ModelError(f"{source}: invalid model\n  {field}: {reason}")

    if abs(lever[2] - e[2]) > tol:
        fail(
            "points.L_column_m",
            f"the lever mechanism must be planar: L's height {lever[2]} differs from "
            f"E's height {e[2]} (points.E_world_m)",
        )
    if math.hypot(lever[0], lever[1]) < tol:
        fail("points.L_column_m", "the lever pin lies on the column axis: actuator 1 cannot turn it")
    if abs(b[0] - a[0]) > tol or abs(b[2] - a[2]) > tol or b[1] - a[1] <= tol:
        fail(
            "points.B_column_m",
            "the carrier axis AB must run along +y of the column frame (same x and z as A, larger y)",
        )
    if np.linalg.norm(p_o) < tol:
        fail("points.P_outrigger_m", "P coincides with the double-joint centre D")
    if np.linalg.norm(w_o) < tol:
        fail("points.W_outrigger_m", "W coincides with the double-joint centre D")
    # Home pose theta1 = beta = alpha = psi = 0.
    p_home = d + p_o
    if abs(p_home[0] - a[0]) > tol:
        fail(
            "points.P_outrigger_m",
            f"at the home pose P lies {p_home[0] - a[0]:+.6g} m off the carrier plane x = {a[0]} "
            "of the column frame: the triangle loop cannot be assembled with psi = 0",
        )
    limits = limits_si(spec.ranges)
    strokes = {
        "s1": float(np.linalg.norm(_rz(0.0) @ lever - e)),
        "s2": float(np.linalg.norm(p_home - a)),
        "s3": float(np.linalg.norm(p_home - b)),
    }
    for name, value in strokes.items():
        lo, hi = limits[name]
        if not lo <= value <= hi:
            fail(
                f"ranges.{name}_m",
                f"the home pose needs {name} = {value:.6f} m, outside the stroke range [{lo}, {hi}]",
            )
    for name in ("theta1", "beta", "alpha"):
        lo, hi = limits[name]
        if not lo < 0.0 < hi:
            fail(f"ranges.{name}_deg", "the range must contain the home pose 0")
    # The trilateration of P must not be degenerate at home (P in the plane of A, B, D).
    normal = np.cross(b - a, d - a)
    if abs(np.dot(p_home - a, normal)) < 1e-6 * np.linalg.norm(normal) * scale:
        fail(
            "points.P_outrigger_m", "at the home pose P lies in the plane of A, B and D: the triangle loop is singular"
        )
