"""A ball screw: its catalog entry, what it does to its axis, and its four checks.

Formulas and coefficients as the vendors publish them (docs/sizing.md gives each with its
source): THK's critical speed (eq. 7) and buckling load (eq. 5) with their mounting factors and
safety factors 0.8 and 0.5, the rated life L10 = (Ca / (fw Fm))³ 10⁶ rev with the cubic-mean load
over revolutions (MISUMI, P.1678), and the static safety factor against C0a.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Annotated, Any, ClassVar

import numpy as np
from pydantic import Field, model_validator

from ..check_result import CheckResult, SpeedFigures, integral, not_checked, scalar_ratio
from ..envelope import RPM
from ..registry import Check, CheckContext
from ..transmission import Transmission, required
from .base import Fraction, Positive, TransmissionPart

if TYPE_CHECKING:
    from ...model import Model


class Screw(TransmissionPart):
    """A ball screw: shaft, lead and load ratings."""

    family: ClassVar[str] = "screw"
    label: ClassVar[str] = "ball screw"
    axes: ClassVar[tuple[int, ...]] = (0, 1, 2)
    elsewhere: ClassVar[str] = "a wrist axis"

    nominal_diameter_m: Positive
    root_diameter_m: Positive
    lead_m: Positive
    dynamic_load_n: Positive = Field(description="basic dynamic load rating Ca")
    static_load_n: Positive | None = Field(default=None, description="basic static load rating C0a")
    shaft_inertia_kg_m2_per_m: Positive | None = None
    preload_torque_nm: Annotated[float, Field(ge=0.0)] | None = None
    max_speed_rpm: Positive | None = Field(default=None, description="the nut's limit (DN value)")
    efficiency: Fraction | None = None

    @model_validator(mode="after")
    def _diameters(self) -> Screw:
        if self.root_diameter_m > self.nominal_diameter_m:
            raise ValueError(
                f"root_diameter_m {self.root_diameter_m} exceeds nominal_diameter_m {self.nominal_diameter_m}"
            )
        return self

    @property
    def inertia_per_m(self) -> float:
        """Shaft inertia per metre: the published figure, or a steel cylinder of the nominal diameter."""
        if self.shaft_inertia_kg_m2_per_m is not None:
            return self.shaft_inertia_kg_m2_per_m
        return math.pi * STEEL_DENSITY_KG_M3 * self.nominal_diameter_m**4 / 32.0

    def sort_key(self) -> tuple:
        return (self.nominal_diameter_m, self.lead_m, self.price or math.inf, self.name)

    def allowed(self, model: Model) -> bool:
        screws = model.spec.drives.screws
        lo_lead, hi_lead = screws.lead_range_m
        lo_d, hi_d = screws.nominal_diameter_range_m
        return lo_lead <= self.lead_m <= hi_lead and lo_d <= self.nominal_diameter_m <= hi_d

    def fit(self, model: Model, axis: int) -> Transmission:
        """On screw axis ``axis``: the shaft over the model's screw length, plus the coupling."""
        screws = model.spec.drives.screws
        length = required(screws.screw_length_m, "screws.screw_length_m")[axis]
        coupling = screws.coupling_inertia_kg_m2[axis]
        friction = self.preload_torque_nm if self.preload_torque_nm is not None else screws.friction_torque_nm[axis]
        return Transmission(axis, self, self.inertia_per_m * length + coupling, friction, lead_m=self.lead_m)

    def figures(self, transmission: Transmission) -> dict[str, Any]:
        return {
            "lead_m": self.lead_m,
            "nominal_diameter_m": self.nominal_diameter_m,
            "shaft_inertia_kg_m2": transmission.inertia_kg_m2,
        }


#: Steel, for a screw shaft's inertia where its catalog gives none (J = pi rho d^4 L / 32).
STEEL_DENSITY_KG_M3 = 7.8e3


#: Mounting factors by end fixity: lambda1 of the critical speed, eta1 of the buckling load (THK
#: Ball Screw General Catalog, A15-30 and A15-32; supported-supported buckling 1, HSK's N = 1).
CRITICAL_SPEED_FACTOR = {
    "fixed-free": 1.875,
    "supported-supported": 3.142,
    "fixed-supported": 3.927,
    "fixed-fixed": 4.73,
}
BUCKLING_FACTOR = {"fixed-free": 0.25, "supported-supported": 1.0, "fixed-supported": 2.0, "fixed-fixed": 4.0}
YOUNG_MODULUS_PA = 2.06e11  # THK, E = 2.06e5 N/mm²
SHAFT_DENSITY_KG_M3 = 7.85e3  # THK, gamma = 7.85e-6 kg/mm³
CRITICAL_SPEED_SAFETY = 0.8  # THK and MISUMI: "80 % or less of the critical speed"
BUCKLING_SAFETY = 0.5  # THK: "a safety factor of 0.5 is multiplied"


def critical_speed_rpm(root_diameter_m: float, free_length_m: float, fixity: str) -> float:
    """Permissible speed from the shaft's first bending mode, times 0.8 (THK eq. 7)."""
    lam = CRITICAL_SPEED_FACTOR[fixity]
    # sqrt(E I / (rho A)) with I = pi d^4 / 64, A = pi d^2 / 4
    wave = 0.25 * root_diameter_m * math.sqrt(YOUNG_MODULUS_PA / SHAFT_DENSITY_KG_M3)
    return CRITICAL_SPEED_SAFETY * 60.0 * lam**2 / (2.0 * math.pi * free_length_m**2) * wave


def buckling_load_n(root_diameter_m: float, free_length_m: float, fixity: str) -> float:
    """Permissible compressive load: Euler's load with the mounting factor, times 0.5 (THK eq. 5)."""
    area_moment_m4 = math.pi * root_diameter_m**4 / 64.0
    return BUCKLING_SAFETY * BUCKLING_FACTOR[fixity] * math.pi**2 * YOUNG_MODULUS_PA * area_moment_m4 / free_length_m**2


def cubic_mean_load_n(
    t_s: np.ndarray,
    force_n: np.ndarray,
    speed_rad_s: np.ndarray,
    travel_rad: float | None = None,
    intervals_s: np.ndarray | None = None,
) -> float:
    """Fm = (∫|F|³ |n| dt / ∫|n| dt)^(1/3): the load weighted by revolutions (0 if the screw never turns;
    ``travel_rad``: ∫|n| dt, when known; ``intervals_s``: np.diff(t_s), when kept)."""
    speed = np.abs(speed_rad_s)
    revolutions = integral(speed, t_s, intervals_s) if travel_rad is None else travel_rad
    if revolutions <= 0.0:
        return 0.0
    force = np.abs(force_n)
    return (integral(force * force * force * speed, t_s, intervals_s) / revolutions) ** (1.0 / 3.0)


def rated_life_h(dynamic_load_n: float, mean_load_n: float, mean_speed_rpm: float, load_factor: float) -> float:
    """L10 in hours: (Ca / (fw Fm))³ 10⁶ revolutions at the mean speed (MISUMI, P.1678)."""
    if mean_load_n <= 0.0 or mean_speed_rpm <= 0.0:
        return math.inf
    return (dynamic_load_n / (load_factor * mean_load_n)) ** 3 * 1e6 / (60.0 * mean_speed_rpm)


@dataclass(frozen=True)
class ScrewDuty(SpeedFigures):
    """What a screw's checks need of one task: its speed and axial force, and the model's mounting."""

    t_s: np.ndarray
    speed_rad_s: np.ndarray
    axial_force_n: np.ndarray  # > 0 pushes the rod out (the screw in compression)
    free_length_m: float | None
    fixity: str | None
    load_factor: float
    static_safety_factor: float
    required_life_h: float
    repeat: bool

    @classmethod
    def of(cls, context: CheckContext) -> ScrewDuty:
        """The duty of ``context``'s screw (computed once per context)."""
        if "screw_duty" not in context.figures:
            screws, task, rotor = context.drives.screws, context.task, context.motor.rotor_inertia_kg_m2
            context.figures["screw_duty"] = cls(
                t_s=task.t,
                speed_rad_s=context.demand.speed_rad_s,
                axial_force_n=context.response.axial_force(rotor),  # type: ignore[arg-type]
                free_length_m=screws.free_length_m[context.axis] if screws.free_length_m else None,
                fixity=screws.end_fixity,
                load_factor=screws.load_factor,
                static_safety_factor=screws.static_safety_factor,
                required_life_h=task.required_life_h,
                repeat=task.repeat,
            )
            context.figures["screw_duty"].share_speed_figures(context.shared_demand)  # every motor's on it
        return context.figures["screw_duty"]


def _unmounted(check: str, duty: ScrewDuty) -> CheckResult | None:
    if duty.free_length_m is None or duty.fixity is None:
        missing = "free_length_m" if duty.free_length_m is None else "end_fixity"
        return not_checked(check, f"the model gives no drives.screws.{missing}")
    return None


def critical_speed_check(screw: Screw, duty: ScrewDuty) -> CheckResult:
    """The peak shaft speed against 0.8 x the critical speed, or the nut's limit where lower."""
    if (absent := _unmounted("screw_critical_speed", duty)) is not None:
        return absent
    critical = critical_speed_rpm(screw.root_diameter_m, duty.free_length_m, duty.fixity) * RPM  # type: ignore[arg-type]
    limit, which = critical, f"0.8 x critical speed, free length {duty.free_length_m:g} m, {duty.fixity}"
    if screw.max_speed_rpm is not None and screw.max_speed_rpm * RPM < critical:
        limit, which = screw.max_speed_rpm * RPM, "the nut's maximum speed"
    result = _peak("screw_critical_speed", duty.abs_speed_rad_s, limit, "rad/s", duty.t_s, f"limit: {which}")
    return replace(result, extra={"critical_speed_x_0_8_rad_s": critical})


def buckling_check(screw: Screw, duty: ScrewDuty) -> CheckResult:
    """The peak compressive force against 0.5 x Euler's load with the mounting factor."""
    if (absent := _unmounted("screw_buckling", duty)) is not None:
        return absent
    buckling = buckling_load_n(screw.root_diameter_m, duty.free_length_m, duty.fixity)  # type: ignore[arg-type]
    detail = (
        f"0.5 x Euler load, root diameter {1e3 * screw.root_diameter_m:g} mm, "
        f"free length {duty.free_length_m:g} m, {duty.fixity}"
    )
    return _peak("screw_buckling", np.maximum(duty.axial_force_n, 0.0), buckling, "N", duty.t_s, detail)


def _peak(check: str, demand: np.ndarray, limit: float, unit: str, t_s: np.ndarray, detail: str) -> CheckResult:
    """The sample where ``demand`` peaks, against a fixed ``limit``."""
    k = int(np.argmax(demand))
    peak = float(demand[k])
    return CheckResult(check, scalar_ratio(peak, limit), peak, limit, unit, k, f"at t = {t_s[k]:.3f} s; {detail}")


def life_check(screw: Screw, duty: ScrewDuty) -> CheckResult:
    """The required life against L10 from the cubic-mean load at the mean speed."""
    mean_load = cubic_mean_load_n(
        duty.t_s, duty.axial_force_n, duty.abs_speed_rad_s, duty.travel_rad, duty.t_intervals_s
    )
    mean_speed_rpm = duty.mean_abs_speed_rad_s / RPM
    life = rated_life_h(screw.dynamic_load_n, mean_load, mean_speed_rpm, duty.load_factor)
    return CheckResult(
        "screw_life",
        duty.required_life_h / life if math.isfinite(life) else 0.0,
        duty.required_life_h,
        life,
        "h",
        None,
        f"L10 with cubic-mean load {mean_load:.0f} N, mean speed {mean_speed_rpm:.0f} rpm over "
        f"{'the cycle' if duty.repeat else 'the task'}, fw = {duty.load_factor:g}, Ca = {screw.dynamic_load_n:g} N",
        {"cubic_mean_load_n": mean_load, "mean_speed_rpm": mean_speed_rpm},
    )


def static_check(screw: Screw, duty: ScrewDuty) -> CheckResult:
    """The safety factor times the peak |axial force| against C0a."""
    if screw.static_load_n is None:
        return not_checked("screw_static", "not published: the screw's C0a")
    force = np.abs(duty.axial_force_n)
    j = int(np.argmax(force))
    factor = duty.static_safety_factor
    return CheckResult(
        "screw_static",
        factor * float(force[j]) / screw.static_load_n,
        factor * float(force[j]),
        screw.static_load_n,
        "N",
        j,
        f"{factor:g} x peak |Q| at t = {duty.t_s[j]:.3f} s against C0a",
    )


_SCREW_CHECK_FUNCTIONS = {
    "screw_critical_speed": critical_speed_check,
    "screw_buckling": buckling_check,
    "screw_life": life_check,
    "screw_static": static_check,
}


def screw_checks(
    screw: Screw,
    t_s: np.ndarray,
    speed_rad_s: np.ndarray,
    axial_force_n: np.ndarray,
    *,
    free_length_m: float | None,
    fixity: str | None,
    load_factor: float,
    static_safety_factor: float,
    required_life_h: float,
    repeat: bool,
) -> dict[str, CheckResult]:
    """The four checks of ``screw`` on one task's speed and axial force (> 0: the screw in compression)."""
    duty = ScrewDuty(
        t_s,
        speed_rad_s,
        axial_force_n,
        free_length_m,
        fixity,
        load_factor,
        static_safety_factor,
        required_life_h,
        repeat,
    )
    return {name: check(screw, duty) for name, check in _SCREW_CHECK_FUNCTIONS.items()}


def _declare(name: str, title: str, short: str, motor_free: bool = False) -> Check:
    function = _SCREW_CHECK_FUNCTIONS[name]
    return Check(
        name,
        title,
        short,
        family="screw",
        stage="mechanical",
        cost=10,
        evaluate=lambda context: function(context.transmission.part, ScrewDuty.of(context)),  # type: ignore[arg-type]
        part=Screw,
        motor_free=motor_free,
    )


#: The screw's checks, in report order.
CHECKS = (
    _declare(
        "screw_critical_speed",
        "screw speed vs 0.8 x critical speed (and the nut's limit)",
        "screw critical speed",
        motor_free=True,  # the shaft's speed and the screw's mounting: no motor's figure
    ),
    _declare("screw_buckling", "peak compressive axial force vs 0.5 x Euler buckling load", "screw buckling"),
    _declare("screw_life", "required life vs L10 from the cubic-mean load", "screw life"),
    _declare("screw_static", "safety factor x peak |axial force| vs C0a", "screw static load"),
)
