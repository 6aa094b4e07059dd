"""A check declared once: its name, titles, the part family it is about, when it is made and its function.

The selection, the summary, the report, the command line's table and the page read the checks
from the one registry these declarations make (:data:`servosizer.sizing.kinds.CHECKS`). A
check's function takes a :class:`CheckContext`, everything one drive train meets on one task.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import TYPE_CHECKING, Any, Literal

from .check_result import AxisDemand, CheckResult, not_checked
from .completion import WithElectricalParts

if TYPE_CHECKING:
    from ..model.schema import Drives
    from ..motion.task_motion import TaskMotion
    from .motor_batch import CheckBatch, MotorBatch
    from .parts import Motor, Part
    from .response import AxisResponse, Losses
    from .transmission import Transmission

#: When a check is made: with the motor and its transmission (candidates are screened by these),
#: or with the amplifier and braking resistor that complete the drive train.
Stage = Literal["mechanical", "electrical"]


@dataclass(frozen=True)
class CheckContext(WithElectricalParts):
    """One drive train on one task: the parts, the axis's demand and response, the model's drive data."""

    motor: Motor
    transmission: Transmission
    response: AxisResponse
    drives: Drives
    inertia_ratio_max: float
    losses: Losses = "preload"
    parts: Mapping[str, Part | None] = field(default_factory=dict)  # the completing parts by family
    catalog_has_amplifiers: bool = False

    def part(self, family: str) -> Part | None:
        """The drive train's completing part of ``family`` (None: none, or not chosen yet)."""
        return self.parts.get(family)

    @cached_property
    def demand(self) -> AxisDemand:
        """The axis's demand on this motor (built when a check first asks)."""
        return self.response.demand(self.motor.rotor_inertia_kg_m2, self.losses)

    @property
    def shared_demand(self) -> AxisDemand:
        """What every motor on this transmission shares of the demand (speeds, rest states, load
        inertia): enough for a check that does not depend on the motor's own torque; its torque is
        that without the rotor."""
        return self.response.shared_demand(self.losses)

    @property
    def task(self) -> TaskMotion:
        return self.response.task

    @property
    def axis(self) -> int:
        return self.transmission.axis

    @cached_property
    def result_key(self) -> tuple:
        """What a check's result on this context depends on besides the response and the check: the
        completing parts' figures and the options (a result kept is found by it with the motor's, for a
        check that reads the motor)."""
        parts = tuple((family, None if part is None else part.digest) for family, part in sorted(self.parts.items()))
        return (parts, self.inertia_ratio_max, self.losses, self.catalog_has_amplifiers)

    @cached_property
    def figures(self) -> dict[str, Any]:
        """Figures several checks of one part share, computed once per context (see the parts' checks)."""
        return {}


@dataclass(frozen=True)
class Check:
    """One check, declared once.

    ``family`` names the part it judges (a catalog family: motor, screw, gearhead, amplifier,
    resistor); where ``part`` is given, the check applies only when the axis's transmission is
    that kind of part, and says why not otherwise. ``cost`` orders the screening of the
    mechanical stage, cheapest first; checks of one cost are made together. An ``advisory`` check
    is reported and never decides. ``batch``, for a motor check that reads no motor's own torque,
    evaluates it for every catalog motor on a transmission at once (the selection reads a
    candidate's result from it; ``evaluate`` gives the same for one motor). A ``motor_free`` check
    reads the transmission and the response alone, never the motor (a screw's critical speed: the
    shaft's speed): the selection decides it once per transmission for every motor on it.
    """

    name: str
    title: str
    short: str
    family: str
    stage: Stage
    cost: int
    evaluate: Callable[[CheckContext], CheckResult]
    part: type | None = None
    advisory: bool = False
    batch: Callable[[MotorBatch], CheckBatch] | None = None
    motor_free: bool = False

    def __post_init__(self) -> None:
        if self.batch is not None and (self.family != "motor" or self.part is not None or self.advisory):
            raise ValueError(f"check {self.name!r}: only a motor check that always applies and decides is batched")
        if self.motor_free and (self.batch is not None or self.advisory or self.stage != "mechanical"):
            raise ValueError(f"check {self.name!r}: a motor-free check is a mechanical one that decides, not batched")

    def run(self, context: CheckContext) -> CheckResult:
        """The check's result on ``context``, marked advisory as declared."""
        if self.part is not None and not isinstance(context.transmission.part, self.part):
            return not_checked(self.name, self.part.absent_reason(context.axis))  # type: ignore[attr-defined]
        result = self.evaluate(context)
        return replace(result, advisory=True) if self.advisory else result


def kept_result(check: Check, context: CheckContext) -> CheckResult:
    """``check`` on ``context``, made once per response, :attr:`CheckContext.result_key` and motor (once
    for every motor, a motor-free check): kept with the response (a task left unedited brings its
    candidates' results to the next sizing)."""
    kept = context.response.__dict__.setdefault("_results", {})
    key = (check.name, None if check.motor_free else context.motor.digest, context.result_key)
    result = kept.get(key)
    if result is None:
        result = kept[key] = check.run(context)
    return result


__all__ = ["Check", "CheckContext", "Stage", "kept_result"]
